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

and Σ r = tr(C Z) = n − k.  The iteration is that of
:mod:`adjust.engine.backends.gauss_newton`, with its line search and stopping
rule (:mod:`adjust.engine.termination`, the same predicates on arrays) — per
problem; converged problems leave the active set.  The predicted decrease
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
from adjust.engine.linalg import CONDITION_LIMIT, spd_inverse
from adjust.models.photo1d import image_coordinates, jacobian_terms

__all__ = ["PhotoStack", "StackSolution", "solve_stack"]

#: Borderline conditions are left to the single-problem path (see the module docstring).
BATCH_CONDITION_LIMIT = CONDITION_LIMIT / 1e4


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
        cov = self.landmark_covariance
        det = cov[..., 0, 0] * cov[..., 1, 1] - cov[..., 0, 1] * cov[..., 1, 0]
        with np.errstate(all="ignore"):
            adjugate = np.stack([np.stack([cov[..., 1, 1], -cov[..., 0, 1]], -1),
                                 np.stack([-cov[..., 1, 0], cov[..., 0, 0]], -1)], -2)
            return np.where(self.stochastic[..., None, None], adjugate / det[..., None, None], 0.0)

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


def _take(array, idx):
    """The rows ``idx`` of ``array`` (all of them, without a copy, for None)."""
    return array if idx is None else array[idx]


def _linearize(s, idx, station, kappa, interior, landmarks, full=False):
    """Reduced normal equations of the problems ``idx`` (None: all) at the given values (a dict of arrays).

    ``full``: also Z = K − K A Q Aᵀ K itself (the statistics); the iteration needs only its diagonal.
    """
    # the photo model's Jacobian: g_i = ∂u_i/∂ℓ_i, ∂u/∂station = −g, ∂u/∂κ = c sec²(κ − θ)
    tangent, c_secant2, g = jacobian_terms(station, kappa, interior[:, 0], landmarks)
    gx, gy = g[..., 0], g[..., 1]
    columns = [-gx, -gy, c_secant2]
    if s.interior_free:
        columns += [tangent, np.ones_like(tangent)]
    design = np.stack(columns, axis=-1)                                               # (b, n, k)
    e_u = _take(s.u, idx) - (interior[:, 1:2] + interior[:, 0:1] * tangent)
    e_l = _take(s.landmarks, idx) - landmarks
    cov = _take(s.landmark_covariance, idx)
    sgx = cov[..., 0, 0] * gx + cov[..., 0, 1] * gy                                   # Σ_i g_i
    sgy = cov[..., 1, 0] * gx + cov[..., 1, 1] * gy
    c_matrix = _take(s.u_covariance, idx).copy()          # a copy: the diagonal is added to
    diagonal = np.arange(gx.shape[1])
    c_matrix[:, diagonal, diagonal] += gx * sgx + gy * sgy
    reduced = e_u - (gx * e_l[..., 0] + gy * e_l[..., 1])
    k_matrix = spd_inverse(c_matrix)
    k_design = k_matrix @ design
    k_reduced = (k_matrix @ reduced[..., None])[..., 0]
    normal = np.swapaxes(design, 1, 2) @ k_design
    scale = np.sqrt(np.einsum("bii->bi", normal))
    outer = scale[:, :, None] * scale[:, None, :]
    inverse_scaled = spd_inverse(normal / outer)
    condition = (np.abs(normal / outer).sum(axis=1).max(axis=1) * np.abs(inverse_scaled).sum(axis=1).max(axis=1))
    q_core = inverse_scaled / outer
    # Z = K − K A Q Aᵀ K (symmetric); its diagonal gives the landmark cofactors
    k_design_q = k_design @ q_core
    z_diag = np.einsum("bii->bi", k_matrix) - (k_design_q * k_design).sum(axis=2)
    z_matrix = k_matrix - k_design_q @ np.swapaxes(k_design, 1, 2) if full else None
    return {"design": design, "reduced": reduced, "e_u": e_u, "e_l": e_l, "g": np.stack([gx, gy], -1),
            "sigma_g": np.stack([sgx, sgy], -1), "k_design": k_design, "z_diag": z_diag,
            "k_reduced": k_reduced, "q_core": q_core, "z": z_matrix, "condition": condition,
            "gradient": (np.swapaxes(design, 1, 2) @ k_reduced[..., None])[..., 0]}


def _cost(s, idx, station, kappa, interior, landmarks):
    """χ² = e_uᵀ Σ_u⁻¹ e_u + Σ e_iᵀ Σ_i⁻¹ e_i of the problems ``idx`` (no Jacobian)."""
    e_u = _take(s.u, idx) - image_coordinates(station, kappa, interior[:, 0], interior[:, 1], landmarks)
    return _weighted_norm(s, idx, e_u, _take(s.landmarks, idx) - landmarks)


def _weighted_norm(s, idx, e_u, e_l):
    """e_uᵀ Σ_u⁻¹ e_u + Σ e_iᵀ Σ_i⁻¹ e_i of the problems ``idx`` (fixed landmarks weigh nothing)."""
    w = _take(s.landmark_weight, idx)
    ex, ey = e_l[..., 0], e_l[..., 1]
    prior = (w[..., 0, 0] * ex * ex + (w[..., 0, 1] + w[..., 1, 0]) * ex * ey + w[..., 1, 1] * ey * ey).sum(axis=1)
    return ((_take(s.u_weight, idx) @ e_u[..., None])[..., 0] * e_u).sum(axis=1) + prior


def _step(s, lin):
    """(δp, δℓ, σ of the core unknowns, diag Z) from one linearisation; δp = (δstation, δκ[, δinterior])."""
    step = np.einsum("bkl,bl->bk", lin["q_core"], lin["gradient"])
    misfit = lin["k_reduced"] - np.einsum("bnk,bk->bn", lin["k_design"], step)        # K (y − A δp)
    d_landmarks = lin["e_l"] + lin["sigma_g"] * misfit[..., None]
    sigma_core = np.sqrt(np.einsum("bii->bi", lin["q_core"]))
    return step, d_landmarks, sigma_core, lin["z_diag"]


def solve_stack(s, *, max_iterations=termination.MAX_ITERATIONS, xtol=termination.XTOL, ftol=termination.FTOL):
    """Iterate every problem of ``s`` to its least-squares solution; returns a :class:`StackSolution`."""
    count, n = s.u.shape
    k = s.n_core
    station, kappa = s.station.astype(float).copy(), s.kappa.astype(float).copy()
    interior, landmarks = s.interior.astype(float).copy(), s.landmarks.astype(float).copy()
    iterations = np.zeros(count, dtype=int)
    status = np.zeros(count, dtype=int)
    failed = np.zeros(count, dtype=bool)
    active = np.arange(count)
    # the step taken last (core unknowns, landmarks) and the relaxation factor of each problem
    taken_core, taken_landmarks = np.zeros((count, k)), np.zeros_like(landmarks)
    relax = np.ones(count)
    with np.errstate(all="ignore"):
        cost = _cost(s, None, station, kappa, interior, landmarks)
        lin = _linearize(s, None, station, kappa, interior, landmarks)
        for iteration in range(1, max_iterations + 1):
            if not active.size:
                break
            iterations[active] = iteration
            step, d_landmarks, sigma_core, z_diag = _step(s, lin)
            before_core, before_landmarks = taken_core[active], taken_landmarks[active]
            dot = (step * before_core).sum(axis=1) + (d_landmarks * before_landmarks).sum(axis=(1, 2))
            norms = (np.sqrt((step * step).sum(axis=1) + (d_landmarks * d_landmarks).sum(axis=(1, 2)))
                     * np.sqrt((before_core * before_core).sum(axis=1) + (before_landmarks ** 2).sum(axis=(1, 2))))
            relax[active] = termination.relaxation(dot, norms, relax[active])
            step, d_landmarks = relax[active][:, None] * step, relax[active][:, None, None] * d_landmarks
            # ‖Ã δ‖², the decrease the linear model predicts
            linear_change = np.einsum("bnk,bk->bn", lin["design"], step) + (lin["g"] * d_landmarks).sum(axis=2)
            predicted = _weighted_norm(s, active, linear_change, d_landmarks)
            landmark_sd = np.sqrt(np.einsum("bnii->bni", s.landmark_covariance[active])
                                  - z_diag[..., None] * lin["sigma_g"] ** 2)
            ratio = np.max(np.abs(step) / sigma_core, axis=1)
            landmark_ratio = np.where(s.stochastic[active][..., None], np.abs(d_landmarks) / landmark_sd, 0.0)
            ratio = np.maximum(ratio, landmark_ratio.reshape(len(active), 2 * n).max(axis=1, initial=0.0))
            ratio = ratio / relax[active]      # of the full Gauss-Newton step, as the single path's
            bad = ~np.isfinite(ratio) | ~(lin["condition"] / BATCH_CONDITION_LIMIT < 1)
            # line search: the largest 2⁻ʰ step that does not increase the cost, problem by problem
            accepted = np.zeros(len(active), dtype=bool)
            new_cost = np.full(len(active), np.nan)
            factor = np.ones(len(active))
            for halving in range(termination.HALVINGS + 1):
                todo = np.flatnonzero(~accepted & ~bad)
                if not todo.size:
                    break
                f = 0.5 ** halving
                t = active[todo]
                trial = _cost(s, t, station[t] + f * step[todo, :2], kappa[t] + f * step[todo, 2],
                              interior[t] + f * step[todo, 3:5] if k == 5 else interior[t],
                              landmarks[t] + f * d_landmarks[todo])
                ok = termination.step_accepted(trial, cost[t], predicted[todo], halving)
                accepted[todo[ok]] = True
                new_cost[todo[ok]] = trial[ok]
                factor[todo[ok]] = f
            floor = ~accepted & ~bad & termination.at_cost_floor(ratio)
            status[active[floor]] = termination.COST_AT_FLOOR
            failed[active[~accepted & ~floor]] = True
            move = np.flatnonzero(accepted)
            m, f = active[move], factor[move][:, None]
            station[m] += f * step[move, :2]
            kappa[m] += f[:, 0] * step[move, 2]
            if k == 5:
                interior[m] += f * step[move, 3:5]
            landmarks[m] += f[:, :, None] * d_landmarks[move]
            taken_core[m], taken_landmarks[m] = f * step[move], f[:, :, None] * d_landmarks[move]
            previous, cost[m] = cost[m], new_cost[move]
            # the float spacing of the parameters, in σ: a step below it is rounding
            core = np.column_stack([station[m], kappa[m], interior[m]])[:, :k]
            spacing = termination.SPACING
            resolution = np.maximum(
                (spacing * np.abs(core) / sigma_core[move]).max(axis=1),
                np.where(s.stochastic[m][..., None], spacing * np.abs(landmarks[m]) / landmark_sd[move], 0.0)
                .reshape(len(m), 2 * n).max(axis=1, initial=0.0))   # n explicit: m may be empty
            done = termination.termination_status(ratio[move], resolution, previous, cost[m], xtol, ftol)
            status[m[done > 0]] = done[done > 0]
            active = m[done == 0]
            if active.size:
                lin = _linearize(s, active, station[active], kappa[active], interior[active], landmarks[active])
        failed[active] = True                                   # no convergence in max_iterations
        return _statistics(s, station, kappa, interior, landmarks, iterations, status, failed)


def _statistics(s, station, kappa, interior, landmarks, iterations, status, failed):
    """Covariances, residuals and redundancy numbers at the final estimates (one linearisation)."""
    lin = _linearize(s, None, station, kappa, interior, landmarks, full=True)
    z_diag = lin["z_diag"]
    sigma_g = lin["sigma_g"]
    landmark_covariance = s.landmark_covariance - z_diag[..., None, None] * sigma_g[..., :, None] * sigma_g[..., None, :]
    chi2 = _cost(s, None, station, kappa, interior, landmarks)
    u_redundancy = np.einsum("bij,bji->bi", s.u_covariance, lin["z"])
    landmark_redundancy = z_diag[..., None] * sigma_g * lin["g"]
    failed = failed | ~np.isfinite(chi2) | ~(lin["condition"] < BATCH_CONDITION_LIMIT) \
        | ~np.all(np.isfinite(lin["q_core"]), axis=(1, 2))
    return StackSolution(station=station, kappa=kappa, interior=interior, landmarks=landmarks,
                         core_covariance=lin["q_core"], landmark_covariance=landmark_covariance, chi2=chi2,
                         u_residuals=-lin["e_u"], landmark_residuals=-lin["e_l"], u_redundancy=u_redundancy,
                         landmark_redundancy=landmark_redundancy, iterations=iterations, status=status,
                         failed=failed, condition=lin["condition"])
