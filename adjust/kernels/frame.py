"""Calibrated frame photos in stacks: space resections of B photos at once, with numpy.

B problems, each one calibrated frame photo (:class:`~adjust.models.tilted.TiltedPhoto`: c, u₀, v₀
held, no distortion) of n landmarks with heights, the centre S = (x, y, z) and the attitude θ
(the rotation vector about the start rotation R₀, as the single path's attitude block) free, each
landmark coordinate stochastic (a prior with covariance Σ_i, 3 × 3: (x, y) and z) or held (its rows
and columns of Σ_i zero).  The image coordinates of a landmark, (u_i, v_i), have a 2 × 2
covariance Σ_uv,i of their own (no correlation between landmarks).

Reduction.  Landmark i enters its two image coordinates through G_i = ∂(u_i, v_i)/∂L_i
(2 × 3), so it is eliminated exactly, as in the horizontal stack (:mod:`.gauss_newton`, in
Woodbury form): with the core unknowns p = (S, θ), A_i = ∂(u_i, v_i)/∂p = (−G_i, ∂/∂θ),
e_i = (u_i, v_i) − f_i(x), ε_i = L̄_i − L_i, ::

    y_i = e_i − G_i ε_i,    C_i = Σ_uv,i + G_i Σ_i G_iᵀ,    K_i = C_i⁻¹,
    N = Σ A_iᵀ K_i A_i,   δp = N⁻¹ Σ A_iᵀ K_i y_i,   δL_i = ε_i + Σ_i G_iᵀ K_i (y_i − A_i δp),

and with Z_i = K_i − K_i A_i Q_pp A_iᵀ K_i (the diagonal blocks of Z = K − K A Q Aᵀ K),

    Q_LL,i = Σ_i − Σ_i G_iᵀ Z_i G_i Σ_i,   r_uv,i = diag(Σ_uv,i Z_i),   r_L,i = diag(Σ_i G_iᵀ Z_i G_i),

Σ r = 2n − 6.  The iteration is :func:`adjust.engine.backends.gauss_newton.iterate` (the single path's
driver); the reduced normal equations are solved by :func:`.gauss_newton.reduced_solution`.
A problem that fails (singular, no decreasing step, not converging, not finite, a landmark behind
the camera at the end) is flagged for the single-problem path, which gives the authoritative
answer or error.

The start is the single path's (:func:`frame_initial_values`, its home): the first three-point pose that
passes the start rule, else the better of Grunert's consensus and the DLT.

Reference: Förstner & Wrobel, *Photogrammetric Computer Vision*, Springer 2016, §4.2.6 and §12.2.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cached_property

import numpy as np

from adjust.engine import termination
from adjust.kernels.acceptance import accepts, finite_median
from adjust.engine.linalg import inverse_2x2, well_conditioned
from adjust.engine.backends.gauss_newton import iterate
from adjust.kernels.gauss_newton import BATCH_MARGIN, StackLinearization, reduced_solution, take_rows
from adjust.kernels.search import subsets
from adjust.models.rotation import exp_rotation, rotation_axes, rotation_vector_axes
from adjust.models.space_resection import calibrated_starts, depths, three_point_pose_stack, unit_rays
from adjust.models.tilted import image_terms

__all__ = ["FrameStack", "FrameSolution", "frame_initial_values", "pose_accepted", "solve_frame_stack", "TRIPLE_CHUNK",
           "FrameModel", "FrameLinearization", "triple_order"]


@dataclass
class FrameStack:
    """B calibrated frame photos of n landmarks each, as arrays (see the module docstring).

    ``landmark_covariance`` Σ_i (zero rows and columns for held coordinates); ``reference`` R₀ and
    ``centre`` the start; ``curvature`` κ of the photos' model (one value for the stack).
    """

    uv: np.ndarray                     # (B, n, 2) observed (u, v)
    uv_covariance: np.ndarray          # (B, n, 2, 2) Σ_uv,i
    landmarks: np.ndarray              # (B, n, 3) a-priori (or held) positions
    landmark_covariance: np.ndarray    # (B, n, 3, 3)
    interior: np.ndarray               # (B, 3) (c, u₀, v₀), held
    reference: np.ndarray              # (B, 3, 3) R₀, camera → world
    centre: np.ndarray                 # (B, 3) start of S
    curvature: float = 0.0

    @cached_property
    def stochastic(self):
        """(B, n, 3) whether each landmark coordinate is an unknown (its variance > 0)."""
        return np.einsum("bnii->bni", self.landmark_covariance) > 0

    @cached_property
    def uv_weight(self):
        """(B, n, 2, 2) Σ_uv,i⁻¹."""
        return inverse_2x2(self.uv_covariance)

    @cached_property
    def landmark_weight(self):
        """(B, n, 3, 3) Σ_i⁺: the inverse over the stochastic coordinates, zero on the held ones."""
        mask = self.stochastic.astype(float)
        held = (1.0 - mask)[..., None] * np.eye(3)
        with np.errstate(all="ignore"):
            inverse = np.linalg.inv(self.landmark_covariance + held)
        return inverse * mask[..., :, None] * mask[..., None, :]


@dataclass
class FrameSolution:
    """Estimates and statistics of a :class:`FrameStack`, one row per problem (covariances a priori).

    ``core`` is (x, y, z, θ₁, θ₂, θ₃), θ the rotation vector of R = R₀ exp([θ]×).  Rows with ``failed``
    set are not valid.
    """

    core: np.ndarray                    # (B, 6)
    rotation: np.ndarray                # (B, 3, 3) R
    landmarks: np.ndarray               # (B, n, 3) adjusted
    core_covariance: np.ndarray         # (B, 6, 6)
    landmark_covariance: np.ndarray     # (B, n, 3, 3)
    chi2: np.ndarray                    # (B,) vᵀ Σ⁻¹ v
    uv_residuals: np.ndarray            # (B, n, 2) v = f(x̂) − (u, v)
    landmark_residuals: np.ndarray      # (B, n, 3) L̂ − L̄
    uv_redundancy: np.ndarray           # (B, n, 2)
    landmark_redundancy: np.ndarray     # (B, n, 3)
    iterations: np.ndarray              # (B,)
    status: np.ndarray                  # (B,) a key of termination.MESSAGES
    failed: np.ndarray                  # (B,) bool
    condition: np.ndarray               # (B,)


#: Triples a photo's start search tries first, at a time (then twice as many each time).  The pose taken is the
#: first accepted one in the photo's order of triples (:func:`frame_initial_values`) whatever the chunks: a
#: photo stops at the first chunk that holds one.
TRIPLE_CHUNK = 2
#: Check points a three-point pose must be judged on (n − 3) for the search to stop at it: with fewer, a wrong
#: pose fits them within their noise too often (two points: found by tests/kernels/test_frame.py's property
#: test), and all C(n, 3) ≤ 10 triples are cheap; the consensus decides.
MIN_CHECKS = 3


def frame_initial_values(uv, uv_covariance, landmarks, landmark_covariance, interior, curvature=0.0):
    """(R₀ (B, 3, 3), S₀ (B, 3), source (B,)) of calibrated photos: the closed-form start of the single path
    and the stack alike.

    Grunert's resection of the triples of :func:`adjust.kernels.search.subsets`, the widest in the image first
    (the area of the rays' triangle; ties in the order of subsets), stopping at the first triple with a pose
    that passes the start rule of :mod:`adjust.kernels.acceptance` in two dimensions on the other points
    (:func:`pose_accepted`) — of its passing poses the one of least rms error over all the points, whatever
    the order of the quartic's roots (only with :data:`MIN_CHECKS` such points or more); a photo none passes takes the better scored of Grunert's consensus of all the
    triples and the DLT (:func:`~adjust.models.space_resection.calibrated_starts`).  ``uv_covariance``
    (B, n, 2, 2) each landmark's (u, v), ``landmark_covariance`` (B, n, 3, 3); source 1: three-point
    resection, 2: the DLT, 0: none (the row cannot be started).
    """
    uv, uv_covariance, landmarks, interior = (np.asarray(x, dtype=float)
                                              for x in (uv, uv_covariance, landmarks, interior))
    uv_variance = np.einsum("bnii->bni", uv_covariance)
    count, n = landmarks.shape[:2]
    triples = np.asarray(subsets(n, 3), dtype=int).reshape(-1, 3)
    rays = unit_rays(uv, interior)
    rotation, centre, source = np.full((count, 3, 3), np.nan), np.full((count, 3), np.nan), np.zeros(count, dtype=int)
    order = triple_order(rays, triples)
    searching, first, chunk = np.arange(count), 0, TRIPLE_CHUNK
    if n - 3 < MIN_CHECKS:
        first = len(triples)                          # too few points to judge a pose by: the consensus
    while searching.size and first < len(triples):
        index = order[searching, first:first + chunk]                                   # (b, t, 3)
        first, chunk = first + chunk, 2 * chunk       # the photos still searching are few: larger chunks
        b, poses = len(searching), 4 * index.shape[1]
        pick_points = np.arange(b)[:, None, None]
        rotations, centres, valid = three_point_pose_stack(landmarks[searching][pick_points, index].reshape(-1, 3, 3),
                                                           rays[searching][pick_points, index].reshape(-1, 3, 3))
        rotations, centres, valid = (rotations.reshape(b, poses, 3, 3), centres.reshape(b, poses, 3),
                                     valid.reshape(b, poses))
        ok, rms = pose_accepted(rotations, centres, uv[searching], uv_variance[searching], landmarks[searching],
                                landmark_covariance[searching], interior[searching], curvature,
                                uv_covariance[searching], np.repeat(index, 4, axis=1))
        ok = (valid & ok).reshape(b, -1, 4)
        # the first triple with an accepted pose; of its accepted poses the one of least rms error
        found, triple = np.any(ok, axis=(1, 2)), np.argmax(np.any(ok, axis=2), axis=1)
        photo = np.arange(b)
        pick = 4 * triple + np.argmin(np.where(ok[photo, triple], rms.reshape(b, -1, 4)[photo, triple], np.inf), axis=1)
        rows, photo = searching[found], photo[found]
        rotation[rows], centre[rows], source[rows] = rotations[photo, pick[found]], centres[photo, pick[found]], 1
        searching = searching[~found]
    if searching.size:
        rotation[searching], centre[searching], source[searching] = calibrated_starts(
            landmarks[searching], uv[searching], interior[searching], triples)
    return rotation, centre, source


def triple_order(rays, triples):
    """Each photo's triples (B, T, 3), the widest in the image first (the area of the rays' triangle: the best
    conditioned; ties in the order of ``triples``)."""
    corners = rays[:, triples]                                                          # (B, T, 3, 3)
    width = np.linalg.norm(np.cross(corners[:, :, 1] - corners[:, :, 0], corners[:, :, 2] - corners[:, :, 0]), axis=2)
    return triples[np.argsort(-width, axis=1, kind="stable")]


def pose_accepted(rotation, centre, uv, uv_variance, landmarks, landmark_covariance, interior, curvature=0.0,
                  uv_covariance=None, triples=None):
    """Whether poses pass the start rule, and their rms image error over all the points.

    The rule (:func:`adjust.kernels.acceptance.accepts`, in two dimensions): no landmark behind the camera and
    the median ‖(u, v) − (û, v̂)‖ over the check points within its expected size, √ of their median of
    σ_u² + σ_v² + tr(G_i Σ_i G_iᵀ) + tr(A_i Q₃ A_iᵀ): the image noise, the map's carried into the image, and
    the pose's own uncertainty carried to the point (A_i = ∂(u_i, v_i)/∂(S, θ); Q₃ = (Σ_j A_jᵀ K_j A_j)⁻¹ over
    the three points j the pose was computed from, K_j = (Σ_uv,j + G_j Σ_j G_jᵀ)⁻¹).  ``triples`` (B, P, 3)
    names each pose's three points, which are then no check points (they fit it exactly and say nothing); a
    pose whose Q₃ fails the singularity rule (:func:`adjust.engine.linalg.well_conditioned`, the stacks'
    margin) is not accepted.  ``triples`` None: every point checks, with no pose term.

    P poses of each of B photos: rotation (B, P, 3, 3), centre (B, P, 3); the photos' uv (B, n, 2),
    uv_variance (B, n, 2), landmarks (B, n, 3), landmark_covariance (B, n, 3, 3), interior (B, 3),
    uv_covariance (B, n, 2, 2) (needed with ``triples``).  Returns accepted (B, P) bool and rms (B, P)
    (inf where not finite).
    """
    b, poses, n = rotation.shape[0], rotation.shape[1], landmarks.shape[1]

    def spread(x):
        return np.repeat(x, poses, axis=0)

    r, c = rotation.reshape(-1, 3, 3), centre.reshape(-1, 3)
    m = len(r)
    axes, d_axes = rotation_vector_axes(np.where(np.isfinite(r), r, 0.0), np.zeros((m, 3)))
    mapped = np.any(landmark_covariance != 0)                   # the map's noise enters through G_i
    derivatives = mapped or triples is not None
    with np.errstate(all="ignore"):
        terms = image_terms(np.where(np.isfinite(c), c, 0.0), axes, d_axes, spread(interior), np.zeros(m),
                            spread(landmarks), curvature, derivatives=derivatives)
        predicted = terms[0] if derivatives else terms
        norm = np.sqrt(np.sum((spread(uv) - predicted) ** 2, axis=2))
        variance = spread(uv_variance).sum(axis=2)
        if mapped:
            variance = variance + np.einsum("bnij,bnjk,bnik->bn", terms[1], spread(landmark_covariance), terms[1])
        judged, usable = np.ones((m, n), dtype=bool), np.ones(m, dtype=bool)
        if triples is not None:
            three = np.asarray(triples).reshape(m, 3)
            judged = ~np.any(np.arange(n) == three[..., None], axis=1)
            design = np.concatenate([-terms[1], terms[2]], axis=-1)                       # (m, n, 2, 6)
            g = terms[1]
            k = inverse_2x2(spread(uv_covariance) + g @ spread(landmark_covariance) @ np.swapaxes(g, -1, -2))
            rows = np.arange(m)[:, None]
            own, own_k = design[rows, three].reshape(m, 6, 6), (k[rows, three] @ design[rows, three]).reshape(m, 6, 6)
            q, _, condition = reduced_solution(own, own_k, np.zeros((m, 6)))
            usable = well_conditioned(1.0 / condition, BATCH_MARGIN)
            variance = variance + np.einsum("bnik,bkl,bnil->bn", design, q, design)
        error = finite_median(np.where(judged, norm, np.nan))
        expected = np.sqrt(finite_median(np.where(judged, variance, np.nan)))
        behind = np.sum(~(depths(r, c, spread(landmarks)) > 0), axis=1)
        rms = np.sqrt(np.mean(norm ** 2, axis=1))
    accepted = (accepts(behind, error, expected) & usable).reshape(b, poses) & np.all(np.isfinite(centre), axis=2)
    return accepted, np.where(np.isfinite(rms), rms, np.inf).reshape(b, poses)


class FrameLinearization(StackLinearization):
    """The reduced normal equations of a frame stack at one point (the module docstring)."""

    def __init__(self, s, idx, core, landmarks):
        self.s, self.idx = s, idx
        b, n = landmarks.shape[:2]
        axes, d_axes = rotation_vector_axes(take_rows(s.reference, idx), core[:, 3:])
        uv, g, d_attitude, _, _ = image_terms(core[:, :3], axes, d_axes, take_rows(s.interior, idx), np.zeros(b),
                                              landmarks, s.curvature)
        design = np.concatenate([-g, d_attitude], axis=-1)                            # (b, n, 2, 6)
        self.e_uv = take_rows(s.uv, idx) - uv
        self.e_l = take_rows(s.landmarks, idx) - landmarks
        cov = take_rows(s.landmark_covariance, idx)
        sigma_gt = cov @ np.swapaxes(g, -1, -2)                                        # Σ_i G_iᵀ (b, n, 3, 2)
        k_matrix = inverse_2x2(take_rows(s.uv_covariance, idx) + g @ sigma_gt)
        reduced = self.e_uv - (g @ self.e_l[..., None])[..., 0]
        k_design = k_matrix @ design
        self.k_reduced = (k_matrix @ reduced[..., None])[..., 0]                       # (b, n, 2)
        flat = design.reshape(b, 2 * n, 6)
        self.q_core, self.gradient, self.condition = reduced_solution(flat, k_design.reshape(b, 2 * n, 6),
                                                                      self.k_reduced.reshape(b, 2 * n))
        kaq = k_design @ self.q_core[:, None]                                          # K_i A_i Q (b, n, 2, 6)
        self.z = k_matrix - kaq @ np.swapaxes(k_design, -1, -2)                        # Z_i (b, n, 2, 2)
        self.g, self.design, self.k_design, self.sigma_gt, self.cov = g, design, k_design, sigma_gt, cov
        self.stochastic = take_rows(s.stochastic, idx)

    def landmark_cofactor(self):
        """Q_LL,i = Σ_i − Σ_i G_iᵀ Z_i G_i Σ_i (b, n, 3, 3)."""
        return self.cov - self.sigma_gt @ self.z @ np.swapaxes(self.sigma_gt, -1, -2)

    def step(self):
        step = np.einsum("bkl,bl->bk", self.q_core, self.gradient)
        misfit = self.k_reduced - np.einsum("bnik,bk->bni", self.k_design, step)       # K_i (y_i − A_i δp)
        return step, self.e_l + (self.sigma_gt @ misfit[..., None])[..., 0]

    def landmark_variances(self):
        """diag Q_LL,i (b, n, 3)."""
        return np.einsum("bnii->bni", self.landmark_cofactor())

    def predicted(self, step, d_landmarks):
        """‖Ã δ‖²: the whitened linear change of the image coordinates A_i δp + G_i δL_i and landmarks δL_i."""
        change = np.einsum("bnik,bk->bni", self.design, step) + (self.g @ d_landmarks[..., None])[..., 0]
        return _weighted_norm(self.s, self.idx, change, d_landmarks)


def _weighted_norm(s, idx, e_uv, e_l):
    """Σ e_iᵀ Σ_uv,i⁻¹ e_i + Σ ε_iᵀ Σ_i⁺ ε_i of the problems ``idx`` (held coordinates weigh nothing)."""
    image = np.einsum("bni,bnij,bnj->b", e_uv, take_rows(s.uv_weight, idx), e_uv)
    return image + np.einsum("bni,bnij,bnj->b", e_l, take_rows(s.landmark_weight, idx), e_l)


class FrameModel:
    """A :class:`FrameStack` as :func:`~adjust.engine.backends.gauss_newton.iterate` sees it."""

    def __init__(self, s):
        self.s = s

    def cost(self, idx, core, landmarks):
        s = self.s
        axes = rotation_axes(take_rows(s.reference, idx) @ exp_rotation(core[:, 3:]))
        uv = image_terms(core[:, :3], axes, None, take_rows(s.interior, idx), np.zeros(len(core)), landmarks,
                         s.curvature, derivatives=False)
        return _weighted_norm(s, idx, take_rows(s.uv, idx) - uv, take_rows(s.landmarks, idx) - landmarks)

    def linearize(self, idx, core, landmarks):
        return FrameLinearization(self.s, idx, core, landmarks)


def solve_frame_stack(s, *, max_iterations=termination.MAX_ITERATIONS, xtol=termination.XTOL,
                      ftol=termination.FTOL):
    """Iterate every problem of ``s`` to its least-squares solution; returns a :class:`FrameSolution`."""
    model = FrameModel(s)
    core = np.concatenate([s.centre, np.zeros((len(s.centre), 3))], axis=1).astype(float)
    landmarks = s.landmarks.astype(float).copy()
    run = iterate(model, core, landmarks, max_iterations=max_iterations, xtol=xtol, ftol=ftol)
    iterations, status, failed = run.iterations, run.status, run.failed
    with np.errstate(all="ignore"):
        lin = FrameLinearization(s, None, core, landmarks)
        rotation = s.reference @ exp_rotation(core[:, 3:])
        chi2 = model.cost(None, core, landmarks)
        behind = np.any(~(depths(rotation, core[:, :3], landmarks) > 0), axis=1)
        failed = (failed | behind | ~np.isfinite(chi2) | ~lin.usable
                  | ~np.all(np.isfinite(lin.q_core), axis=(1, 2)))
        gzg = np.swapaxes(lin.g, -1, -2) @ lin.z @ lin.g                                  # G_iᵀ Z_i G_i
        return FrameSolution(
            core=core, rotation=rotation, landmarks=landmarks, core_covariance=lin.q_core,
            landmark_covariance=lin.landmark_cofactor(), chi2=chi2, uv_residuals=-lin.e_uv,
            landmark_residuals=-lin.e_l, uv_redundancy=np.einsum("bnij,bnji->bni", s.uv_covariance, lin.z),
            landmark_redundancy=np.einsum("bnij,bnji->bni", s.landmark_covariance, gzg), iterations=iterations,
            status=status, failed=failed, condition=lin.condition)

