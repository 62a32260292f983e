"""Gauss-Newton for a stack of one-photo problems of the same shape, vectorised with numpy.

B problems, each one horizontal photo (:class:`~adjust.models.HorizontalPhoto`)
of n landmarks: u_i = u0 + c·tan(κ − θ_i), with the station (x, y) and κ free,
the interior (c, u0) free (projective) or fixed (calibrated), and each
landmark stochastic (an a-priori position ℓ̄_i with covariance Σ_i) or fixed
(Σ_i = 0).  The image coordinates have a full covariance Σ_u.

Reduction.  The landmarks enter one image coordinate each, through
g_i = ∂u_i/∂ℓ_i (a 2-vector), so they are eliminated exactly (the Schur
complement of the landmark block of the normal matrix, in Woodbury form):
with the core unknowns p = (x, y, κ[, c, u0]), A = ∂u/∂p (n × k),
e_u = u − f(x), e_i = ℓ̄_i − ℓ_i, and ::

    y = e_u − (g_i · e_i)_i,     C = Σ_u + diag(g_iᵀ Σ_i g_i),     K = C⁻¹,
    N = Aᵀ K A,   δp = N⁻¹ Aᵀ K y,   δℓ_i = e_i + Σ_i g_i (K (y − A δp))_i,

which is the step of the full normal equations (station, camera and all
landmarks) to rounding; Q_pp = N⁻¹ is their inverse's (p, p) block.  The
normal matrix is solved column-equilibrated (D = √diag N), as
:class:`adjust.engine.linalg.NormalEquations` does.  With Z = K − K A Q_pp Aᵀ K,

    Q_ℓℓ,ii = Σ_i − Z_ii (Σ_i g_i)(Σ_i g_i)ᵀ,
    r_u = diag(Σ_u Z)              (redundancy numbers of the image coordinates),
    r_ℓi = Z_ii (Σ_i g_i) ⊙ g_i    (those of the landmark pseudo-observations),

and Σ r = tr(C Z) = n − k.  The iteration is the single path's driver,
:func:`adjust.engine.backends.gauss_newton.iterate`, with its line search and
stopping rule (:mod:`adjust.engine.termination`) — per problem; converged
problems leave the active set.  The predicted decrease
‖Ã δ‖² of the full step is the whitened norm of the linear change of the
observations, image coordinates A δp + (g_i · δℓ_i)_i and landmarks δℓ_i, as
the single path computes it (a sum of squares: no cancellation).  A problem that fails (no decreasing step, no convergence, a
condition number of the equilibrated reduced normal matrix above
``CONDITION_LIMIT``, a non-finite value) is flagged, not raised: the caller
sends it to the single-problem path, which gives the authoritative answer or
error.  The reduced matrix's condition is a lower bound on the full one's (its
inverse is a principal block of the full inverse), so it is checked against
``CONDITION_LIMIT`` / 10⁴ to leave the borderline cases to that path.

Reference: Förstner & Wrobel, *Photogrammetric Computer Vision*, Springer
2016, §4.2.6 (reduction of the normal equations); Björck 1996, §9.2.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cached_property

import numpy as np

from adjust.engine import termination
from adjust.engine.backends.gauss_newton import iterate
from adjust.engine.linalg import CONDITION_LIMIT, inverse_2x2, spd_inverse, well_conditioned
from adjust.models.photo1d import core_design, image_coordinates, jacobian_terms

__all__ = ["PhotoStack", "StackSolution", "solve_stack", "BATCH_MARGIN", "BATCH_CONDITION_LIMIT",
           "reduced_solution", "StackLinearization", "step_in_sigma",
           "HorizontalModel", "HorizontalLinearization", "weighted_norm", "take_rows"]

#: The stacks accept a condition of the reduced normal matrix up to CONDITION_LIMIT / BATCH_MARGIN and leave
#: the borderline cases to the single-problem path (see the module docstring): the margin of
#: :func:`adjust.engine.linalg.well_conditioned` on every stack, and the limit the compiled kernels compare with.
BATCH_MARGIN = 1e4
BATCH_CONDITION_LIMIT = CONDITION_LIMIT / BATCH_MARGIN


@dataclass
class PhotoStack:
    """B one-photo problems of one shape (n landmarks, one camera type), as arrays.

    ``landmarks`` are the a-priori (or fixed) map positions in the photo's order,
    ``landmark_covariance`` Σ_i (zero for fixed landmarks); ``station``,
    ``kappa``, ``interior`` the initial values; ``interior_free`` says whether
    (c, u0) are estimated (projective) or fixed (calibrated).
    """

    u: np.ndarray                      # (B, n)
    u_covariance: np.ndarray           # (B, n, n)
    landmarks: np.ndarray              # (B, n, 2)
    landmark_covariance: np.ndarray    # (B, n, 2, 2)
    station: np.ndarray                # (B, 2)
    kappa: np.ndarray                  # (B,)
    interior: np.ndarray               # (B, 2)
    interior_free: bool
    three_ray: np.ndarray | None = None   # (B,) whether the start is a three-ray resection (else chasles, xy0)

    @cached_property
    def stochastic(self):
        """(B, n) whether each landmark is stochastic (Σ_i ≠ 0)."""
        return np.any(self.landmark_covariance != 0, axis=(2, 3))

    @cached_property
    def u_weight(self):
        """(B, n, n) Σ_u⁻¹."""
        return spd_inverse(self.u_covariance)

    @cached_property
    def landmark_weight(self):
        """(B, n, 2, 2) Σ_i⁻¹ = adj(Σ_i)/det Σ_i; zero for a fixed landmark (Σ_i = 0)."""
        with np.errstate(all="ignore"):
            return np.where(self.stochastic[..., None, None], inverse_2x2(self.landmark_covariance), 0.0)

    @property
    def n_core(self):
        """k: unknowns left after eliminating the landmarks (x, y, κ and c, u0 if free)."""
        return 5 if self.interior_free else 3


@dataclass
class StackSolution:
    """Estimates and statistics of a :class:`PhotoStack`, one row per problem.

    Covariances are a priori (σ0² Q, in the units of the data); ``core`` is
    (x, y, κ[, c, u0]).  Rows with ``failed`` set are not valid.
    """

    station: np.ndarray                 # (B, 2)
    kappa: np.ndarray                   # (B,)
    interior: np.ndarray                # (B, 2)
    landmarks: np.ndarray               # (B, n, 2) adjusted
    core_covariance: np.ndarray         # (B, k, k)
    landmark_covariance: np.ndarray     # (B, n, 2, 2)
    chi2: np.ndarray                    # (B,) vᵀ Σ⁻¹ v
    u_residuals: np.ndarray             # (B, n) v = f(x̂) − u
    landmark_residuals: np.ndarray      # (B, n, 2) ℓ̂ − ℓ̄
    u_redundancy: np.ndarray            # (B, n)
    landmark_redundancy: np.ndarray     # (B, n, 2)
    iterations: np.ndarray              # (B,)
    status: np.ndarray                  # (B,) a key of MESSAGES
    failed: np.ndarray                  # (B,) bool
    condition: np.ndarray               # (B,) 1-norm condition of the equilibrated reduced N


def take_rows(array, idx):
    """The rows ``idx`` of ``array`` (all of them, without a copy, for None)."""
    return array if idx is None else array[idx]


def reduced_solution(design, k_design, k_reduced):
    """The equilibrated reduced normal equations of a stack: N = Aᵀ K A solved column-equilibrated
    (D = √diag N, as :class:`adjust.engine.linalg.NormalEquations`), over B problems.

    ``design`` A (B, m, k), ``k_design`` K A (B, m, k), ``k_reduced`` K y (B, m).  Returns Q = N⁻¹ (B, k, k), the
    gradient Aᵀ K y (B, k) and the 1-norm condition of the equilibrated N (B,).
    """
    normal = np.swapaxes(design, 1, 2) @ k_design
    scale = np.sqrt(np.einsum("bii->bi", normal))
    outer = scale[:, :, None] * scale[:, None, :]
    inverse_scaled = spd_inverse(normal / outer)
    condition = (np.abs(normal / outer).sum(axis=1).max(axis=1) * np.abs(inverse_scaled).sum(axis=1).max(axis=1))
    gradient = (np.swapaxes(design, 1, 2) @ k_reduced[..., None])[..., 0]
    return inverse_scaled / outer, gradient, condition


def step_in_sigma(core, sigma_core, landmarks, landmark_sd, stochastic):
    """max_i |δ_i|/σ_i of each problem's step (B,): over the core unknowns (B, k) and the stochastic landmark
    coordinates (B, n, d) (the others count 0); NaN propagates (a row with one is no step to stop on)."""
    count, size = len(core), int(np.prod(landmarks.shape[1:]))     # explicit: count may be 0
    with np.errstate(divide="ignore", invalid="ignore"):
        landmark_ratio = np.where(stochastic, np.abs(landmarks) / landmark_sd, 0.0).reshape(count, size)
        return np.maximum(np.max(np.abs(core) / sigma_core, axis=1), landmark_ratio.max(axis=1, initial=0.0))


class StackLinearization:
    """What :func:`~adjust.engine.backends.gauss_newton.iterate` asks of a stack's linearisation besides its
    step and predicted decrease: σ of the unknowns, the step in σ, the singularity rule.

    A subclass sets ``q_core`` (B, k, k), ``condition`` (B,) and ``stochastic`` (B, n, d), and gives
    ``landmark_variances()`` (B, n, d), the diagonal of the landmarks' cofactor.
    """

    @cached_property
    def deviations(self):
        """(σ of the core unknowns (B, k), σ of the landmark coordinates (B, n, d))."""
        return np.sqrt(np.einsum("bii->bi", self.q_core)), np.sqrt(self.landmark_variances())

    def step_ratio(self, core_step, landmark_step, rows=None):
        """max_i |δ_i|/σ_i of each problem (of its ``rows``; :func:`step_in_sigma`)."""
        sigma_core, landmark_sd = self.deviations
        return step_in_sigma(core_step, take_rows(sigma_core, rows), landmark_step, take_rows(landmark_sd, rows),
                             take_rows(self.stochastic, rows))

    @property
    def usable(self):
        """Whether each problem's equilibrated reduced normal matrix passes the singularity rule with the
        stacks' margin (:func:`adjust.engine.linalg.well_conditioned`, :data:`BATCH_MARGIN`)."""
        return well_conditioned(1.0 / self.condition, BATCH_MARGIN)


class HorizontalLinearization(StackLinearization):
    """The reduced normal equations of a horizontal-photo stack at one point (see the module docstring)."""

    def __init__(self, s, idx, station, kappa, interior, landmarks, full=False):
        # the photo model's Jacobian: g_i = ∂u_i/∂ℓ_i, ∂u/∂station = −g, ∂u/∂κ = c sec²(κ − θ)
        self.s, self.idx = s, idx
        tangent, c_secant2, g = jacobian_terms(station, kappa, interior[:, 0], landmarks)
        gx, gy = g[..., 0], g[..., 1]
        design = core_design(tangent, c_secant2, g, s.interior_free)                      # (b, n, k)
        e_u = take_rows(s.u, idx) - (interior[:, 1:2] + interior[:, 0:1] * tangent)
        e_l = take_rows(s.landmarks, idx) - landmarks
        cov = take_rows(s.landmark_covariance, idx)
        sgx = cov[..., 0, 0] * gx + cov[..., 0, 1] * gy                                   # Σ_i g_i
        sgy = cov[..., 1, 0] * gx + cov[..., 1, 1] * gy
        c_matrix = take_rows(s.u_covariance, idx).copy()          # a copy: the diagonal is added to
        diagonal = np.arange(gx.shape[1])
        c_matrix[:, diagonal, diagonal] += gx * sgx + gy * sgy
        reduced = e_u - (gx * e_l[..., 0] + gy * e_l[..., 1])
        k_matrix = spd_inverse(c_matrix)
        k_design = k_matrix @ design
        k_reduced = (k_matrix @ reduced[..., None])[..., 0]
        q_core, self.gradient, self.condition = reduced_solution(design, k_design, k_reduced)
        # Z = K − K A Q Aᵀ K (symmetric); its diagonal gives the landmark cofactors
        k_design_q = k_design @ q_core
        self.z_diag = np.einsum("bii->bi", k_matrix) - (k_design_q * k_design).sum(axis=2)
        self.z = k_matrix - k_design_q @ np.swapaxes(k_design, 1, 2) if full else None
        self.design, self.e_u, self.e_l, self.g = design, e_u, e_l, np.stack([gx, gy], -1)
        self.sigma_g, self.k_design, self.k_reduced, self.q_core = np.stack([sgx, sgy], -1), k_design, k_reduced, q_core
        self.stochastic = np.broadcast_to(take_rows(s.stochastic, idx)[..., None], landmarks.shape)

    def step(self):
        """(δp, δℓ): δp = (δstation, δκ[, δinterior]), δℓ the landmarks' step."""
        step = np.einsum("bkl,bl->bk", self.q_core, self.gradient)
        misfit = self.k_reduced - np.einsum("bnk,bk->bn", self.k_design, step)        # K (y − A δp)
        return step, self.e_l + self.sigma_g * misfit[..., None]

    def landmark_variances(self):
        """diag Q_ℓℓ,ii = diag Σ_i − Z_ii (Σ_i g_i)² (B, n, 2)."""
        return (np.einsum("bnii->bni", take_rows(self.s.landmark_covariance, self.idx))
                - self.z_diag[..., None] * self.sigma_g ** 2)

    def predicted(self, step, d_landmarks):
        """‖Ã δ‖²: the whitened linear change of the image coordinates A δp + (g_i · δℓ_i)_i and landmarks δℓ_i."""
        linear_change = np.einsum("bnk,bk->bn", self.design, step) + (self.g * d_landmarks).sum(axis=2)
        return weighted_norm(self.s, self.idx, linear_change, d_landmarks)


class HorizontalModel:
    """A :class:`PhotoStack` as :func:`iterate` sees it: core (x, y, κ[, c, u0]), landmarks (x, y)."""

    def __init__(self, s):
        self.s = s

    def unpack(self, idx, core):
        """(station, κ, interior) of the core unknowns of the problems ``idx``."""
        interior = core[:, 3:5] if self.s.interior_free else take_rows(self.s.interior, idx)
        return core[:, :2], core[:, 2], interior

    def cost(self, idx, core, landmarks):
        return _cost(self.s, idx, *self.unpack(idx, core), landmarks)

    def linearize(self, idx, core, landmarks, full=False):
        return HorizontalLinearization(self.s, idx, *self.unpack(idx, core), landmarks, full)


def _cost(s, idx, station, kappa, interior, landmarks):
    """χ² = e_uᵀ Σ_u⁻¹ e_u + Σ e_iᵀ Σ_i⁻¹ e_i of the problems ``idx`` (no Jacobian)."""
    e_u = take_rows(s.u, idx) - image_coordinates(station, kappa, interior[:, 0], interior[:, 1], landmarks)
    return weighted_norm(s, idx, e_u, take_rows(s.landmarks, idx) - landmarks)


def weighted_norm(s, idx, e_u, e_l):
    """e_uᵀ Σ_u⁻¹ e_u + Σ e_iᵀ Σ_i⁻¹ e_i of the problems ``idx`` (fixed landmarks weigh nothing)."""
    w = take_rows(s.landmark_weight, idx)
    ex, ey = e_l[..., 0], e_l[..., 1]
    prior = (w[..., 0, 0] * ex * ex + (w[..., 0, 1] + w[..., 1, 0]) * ex * ey + w[..., 1, 1] * ey * ey).sum(axis=1)
    return ((take_rows(s.u_weight, idx) @ e_u[..., None])[..., 0] * e_u).sum(axis=1) + prior


def solve_stack(s, *, max_iterations=termination.MAX_ITERATIONS, xtol=termination.XTOL, ftol=termination.FTOL):
    """Iterate every problem of ``s`` to its least-squares solution; returns a :class:`StackSolution`."""
    model = HorizontalModel(s)
    core = np.column_stack([s.station, s.kappa, s.interior]).astype(float)[:, :s.n_core].copy()
    landmarks = s.landmarks.astype(float).copy()
    run = iterate(model, core, landmarks, max_iterations=max_iterations, xtol=xtol, ftol=ftol)
    iterations, status, failed = run.iterations, run.status, run.failed
    station, kappa, interior = model.unpack(None, core)
    with np.errstate(all="ignore"):
        return _statistics(s, station.copy(), kappa.copy(), interior.astype(float).copy(), landmarks, iterations,
                           status, failed)


def _statistics(s, station, kappa, interior, landmarks, iterations, status, failed):
    """Covariances, residuals and redundancy numbers at the final estimates (one linearisation)."""
    lin = HorizontalLinearization(s, None, station, kappa, interior, landmarks, full=True)
    z_diag = lin.z_diag
    sigma_g = lin.sigma_g
    landmark_covariance = s.landmark_covariance - z_diag[..., None, None] * sigma_g[..., :, None] * sigma_g[..., None, :]
    chi2 = _cost(s, None, station, kappa, interior, landmarks)
    u_redundancy = np.einsum("bij,bji->bi", s.u_covariance, lin.z)
    landmark_redundancy = z_diag[..., None] * sigma_g * lin.g
    failed = failed | ~np.isfinite(chi2) | ~lin.usable \
        | ~np.all(np.isfinite(lin.q_core), axis=(1, 2))
    return StackSolution(station=station, kappa=kappa, interior=interior, landmarks=landmarks,
                         core_covariance=lin.q_core, landmark_covariance=landmark_covariance, chi2=chi2,
                         u_residuals=-lin.e_u, landmark_residuals=-lin.e_l, u_redundancy=u_redundancy,
                         landmark_redundancy=landmark_redundancy, iterations=iterations, status=status,
                         failed=failed, condition=lin.condition)
