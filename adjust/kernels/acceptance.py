"""When a start is accepted: the rule of the single path's search and of both kernel stacks.

A candidate station, with the camera fitted linearly there
(:func:`adjust.models.resection.fit_cameras`), is scored by the landmarks behind
the camera and the median absolute reprojection error of all the photo's
landmarks (the median: one blunder does not decide; a landmark whose error is
not finite — one at the candidate itself — is left out).  It is accepted when
no landmark is behind and the median error is within its expected size,
√median σ_i² (and at least √median Σ_u,ii, the image noise alone), σ_i² the
variance of the very residual tested, u_i − û_i, to first order
(:func:`candidate_variances`): with e the image noise and the map noise carried
into the image (covariance C = Σ_u + diag g_iᵀ Σ_P,i g_i, g_i = ∂u_i/∂P_i: a
landmark 3 m off at 500 m moves ~9 units in a photo of c = 1500), the candidate
station moves by δ = H e_S, H the station rows of the subset's solution, and the
camera refitted there from all the landmarks leaves

    r = P (I − B H J_S) e,    Var r = P (C − B K − Kᵀ Bᵀ + B Q_S,xy Bᵀ) Pᵀ,  K = H C_S·,

B = ∂u/∂(x, y), P = I − A (AᵀWA)⁻¹ AᵀW the projector of the camera's linear
refit (A = ∂u/∂(κ[, c, u0]), W the weights of :func:`adjust.models.resection.fit_cameras`'
homogeneous system or ``fit_orientations``' circular mean to first order: :func:`refit_weights`).
A candidate from five noisy landmarks is uncertain by itself: with 6 m of map
noise at ~200 m its station scatters ~26 m, and the residuals of the other
landmarks with it; without counting that, three in four correct starts of an
eight-landmark photo were refused (``benchmarks/redundant_start.py``).  The
linear propagation is used only where the candidate is regular (its normal
matrix passes the singularity rule) and precise enough for it
(:func:`linear_prediction_holds`) — a candidate's own uncertainty would excuse
most exactly where it is least trustworthy (a weak five-subset near the danger
conic, 7.9 km from the truth, passed an earlier form of this rule); elsewhere
σ_i² = C_ii, the rule without it.  A calibrated photo's Chasles candidate (a projective closed form) is
uncertain as the projective solution of its five is (``subset_interior_free``).
The search's start is the accepted candidate itself, not an earlier refused one
of smaller error: each candidate's expected size is its own.

Everything is vectorised over a stack of B photos of n landmarks; the single
path (:func:`adjust.location.initial.initial_station`) calls it with B = 1.
"""

from __future__ import annotations

import numpy as np

from adjust.engine.linalg import spd_inverse, well_conditioned
from adjust.kernels.gauss_newton import reduced_solution
from adjust.models.photo1d import camera_faults, core_design, image_coordinates, jacobian_terms

__all__ = ["finite_median", "reprojection_scores", "LINEAR_PREDICTION_LIMIT", "linear_reach", "linear_prediction_holds",
           "refit_weights", "candidate_variances", "expected_errors", "accepts"]


def finite_median(values):
    """Median of the finite entries of each row of ``values`` (B, n); NaN for a row with none."""
    values = np.asarray(values, dtype=float)
    ordered = np.sort(np.where(np.isfinite(values), values, np.nan), axis=1)      # NaN sorts last
    count = np.sum(np.isfinite(values), axis=1)
    rows = np.arange(len(values))
    low = ordered[rows, np.maximum(count - 1, 0) // 2]
    high = ordered[rows, np.minimum(count // 2, values.shape[1] - 1)]
    return np.where(count > 0, np.where(count % 2 == 1, high, 0.5 * (low + high)), np.nan)


def reprojection_scores(station, kappa, principal_distance, principal_point, landmarks, u):
    """(landmarks behind the camera (B,) int, median |u − û| over the finite errors (B,), NaN if none).

    "Behind": :func:`adjust.models.photo1d.camera_faults` (not a·d > 0: a landmark on the image plane, or an
    undefined direction, counts as behind).
    """
    _, behind = camera_faults(station, kappa, principal_distance, landmarks)
    with np.errstate(all="ignore"):
        predicted = image_coordinates(station, kappa, principal_distance, principal_point, landmarks)
        error = finite_median(np.abs(np.asarray(u, dtype=float) - predicted))
    return np.sum(behind, axis=1), error


#: Largest σ_S / ρ of a candidate whose own uncertainty counts: the variance its linear propagation neglects at
#: most a tenth of the one it gives, 2 (σ_S/ρ)² ≤ 0.1 (:func:`linear_prediction_holds`).
LINEAR_PREDICTION_LIMIT = 1.0 / np.sqrt(20.0)


def linear_reach(distance, tangent):
    """ρ = min_i d_i / (½ + |tan φ_i|) (B,): the distance that scales u's second-order terms in the station
    (:func:`linear_prediction_holds`); d_i the distances from the candidate, tan φ_i = tan(κ − θ_i) the
    landmarks' image tangents (∞ where none is finite)."""
    reach = np.abs(np.asarray(distance, dtype=float)) / (0.5 + np.abs(np.asarray(tangent, dtype=float)))
    return np.min(np.where(np.isfinite(reach), reach, np.inf), axis=-1)


def linear_prediction_holds(q_xx, q_xy, q_yy, reach):
    """The candidate's station is precise enough for the first-order propagation of its uncertainty: σ_S ≤ ρ/√20.

    σ_S² = λ_max of the station's 2 × 2 block (q_xx, q_xy; q_xy, q_yy) of Q_S, ρ = :func:`linear_reach`.  A
    station displaced by δ turns the direction to a landmark at d by δθ ≈ δ⊥/d, with a second-order part of at
    most ½(|δ|/d)²; u = u0 + c tan φ adds c sec²φ tan φ δθ², so u_i = J δ + ½ δᵀ H δ with |J| = c sec²φ / d and
    |H| ≤ 2 c sec²φ (½ + |tan φ|)/d².  For δ ~ N(0, Q) the variance is J Q Jᵀ + ½ tr(HQHQ) (exact for a
    quadratic: Var ½δᵀHδ = ½ tr(HQHQ) for a Gaussian δ, uncorrelated with J δ, its odd moments vanishing); along
    the major axis the neglected part is 2 (σ_S/ρ)² of the linear one, at most 0.1 when σ_S ≤ ρ/√20 for every
    landmark.  False where Q_S or ρ is NaN.  Scalars or
    arrays (the compiled copy's arithmetic, :mod:`adjust.kernels.compiled`).
    """
    half_trace, half_gap = 0.5 * (q_xx + q_yy), 0.5 * (q_xx - q_yy)
    largest = half_trace + np.sqrt(half_gap * half_gap + q_xy * q_xy)
    limit = LINEAR_PREDICTION_LIMIT * reach
    return largest <= limit * limit


def refit_weights(tangent, interior_free):
    """The weights W_ii in u of the camera's linear refit at a candidate, to first order: cos²φ_i for the
    projective fit (:func:`adjust.models.resection.fit_cameras` minimises Σ (ũ_i q·d_i − p·d_i)², q·d_i ∝ cos φ_i),
    cos⁴φ_i for the calibrated one (``fit_orientations`` averages the angles θ_i + atan((u_i − u0)/c), whose
    derivative in u_i is cos²φ_i / c); tan φ_i = ``tangent``.  Scalars or arrays."""
    cos2 = 1.0 / (1.0 + tangent * tangent)
    return cos2 if interior_free else cos2 * cos2


def candidate_variances(station, kappa, principal_distance, landmarks, subset, u_covariance,
                        landmark_covariance, interior_free, subset_interior_free=None):
    """σ_i² (B, n): the first-order variance of u_i − û_i at a candidate computed from the landmarks ``subset``.

    ``subset`` (B, s); the candidate solved from it in its own model: with c and u0 among the unknowns if
    ``subset_interior_free`` (None: as ``interior_free``) — δ = H e_S, H the station rows of (A_Sᵀ W_S A_S)⁻¹ A_Sᵀ
    W_S, W_S = C_SS⁻¹, Q_S = (A_Sᵀ W_S A_S)⁻¹ (:func:`adjust.kernels.gauss_newton.reduced_solution`); the camera
    refitted at the candidate from all the landmarks — κ, and c, u0 when ``interior_free`` — by linear least
    squares weighted as the fits are (:func:`refit_weights`); then Var r = P (C − B K − Kᵀ Bᵀ + B Q_S,xy Bᵀ) Pᵀ,
    K = H C[S, :] (module docstring; rows from :func:`adjust.models.photo1d.core_design` at the station and the
    camera fitted there).
    ``u_covariance`` (B, n, n), ``landmark_covariance`` (B, n, 2, 2) or None (fixed).  Where the subset fails
    the singularity rule (:func:`adjust.engine.linalg.well_conditioned`) or the candidate is too uncertain for
    the propagation (:func:`linear_prediction_holds`): C_ii = Σ_u,ii + g_iᵀ Σ_P,i g_i.
    """
    subset = np.asarray(subset)
    n = np.shape(landmarks)[1]
    solved_free = interior_free if subset_interior_free is None else subset_interior_free
    with np.errstate(all="ignore"):
        tangent, c_secant2, g = jacobian_terms(station, kappa, principal_distance, landmarks)
        design = core_design(tangent, c_secant2, g, True)                                # (B, n, 5)
        spread = (np.zeros(tangent.shape) if landmark_covariance is None
                  else np.einsum("bni,bnij,bnj->bn", g, landmark_covariance, g))
        c_matrix = np.array(u_covariance, dtype=float)
        c_matrix[:, np.arange(n), np.arange(n)] += spread
        plain = np.einsum("bii->bi", c_matrix).copy()
        rows = np.take_along_axis(design[..., :5 if solved_free else 3], subset[..., None], axis=1)   # (B, s, k_S)
        c_rows = np.take_along_axis(c_matrix, subset[..., None], axis=1)                 # C[S, :] (B, s, n)
        weight = spd_inverse(np.take_along_axis(c_rows, subset[:, None, :], axis=2))     # W_S
        q, _, condition = reduced_solution(rows, weight @ rows, np.zeros(subset.shape))
        h = (q @ np.swapaxes(rows, 1, 2) @ weight)[:, :2]                                # (B, 2, s)
        station_rows = design[..., :2]                                                   # B (B, n, 2)
        bk = station_rows @ (h @ c_rows)
        v = c_matrix - bk - np.swapaxes(bk, 1, 2) + station_rows @ q[:, :2, :2] @ np.swapaxes(station_rows, 1, 2)
        camera = design[..., 2:5 if interior_free else 3]                                # A (B, n, k_c)
        weighted = np.swapaxes(camera, 1, 2) * refit_weights(tangent, interior_free)[:, None, :]   # Aᵀ W
        fit = spd_inverse(weighted @ camera) @ weighted                                  # G = (AᵀWA)⁻¹ AᵀW
        projector = np.eye(n) - camera @ fit
        variances = np.einsum("bij,bjk,bik->bi", projector, v, projector)
        distance = np.hypot(*np.moveaxis(np.asarray(landmarks, float) - np.asarray(station, float)[:, None], -1, 0))
        usable = well_conditioned(1.0 / condition) & linear_prediction_holds(
            q[:, 0, 0], q[:, 0, 1], q[:, 1, 1], linear_reach(distance, tangent))
        return np.where(usable[:, None], variances, plain)


def expected_errors(station, kappa, principal_distance, landmarks, u_variance, landmark_covariance=None,
                    candidate_variance=None):
    """The expected size of a start's median |u − û| (B,): max(√median σ_i², √median Σ_u,ii) over the finite
    ones; 0 where none is finite.

    σ_i² = ``candidate_variance`` (B, n) where given (:func:`candidate_variances`), else Σ_u,ii + g_iᵀ Σ_P,i g_i
    (``u_variance`` (B, n) the image variances Σ_u,ii; ``landmark_covariance`` (B, n, 2, 2) Σ_P,i, None: the
    landmarks are fixed).  The image noise is the floor: a candidate whose residuals are within it is not refused
    (a five-point candidate fits its five exactly, σ_i² → 0).
    """
    image = np.asarray(u_variance, dtype=float)
    with np.errstate(all="ignore"):
        if candidate_variance is not None:
            variance = np.asarray(candidate_variance, dtype=float)
        elif landmark_covariance is not None:
            _, _, g = jacobian_terms(station, kappa, principal_distance, landmarks)
            variance = image + np.einsum("bni,bnij,bnj->bn", g, landmark_covariance, g)
        else:
            variance = image
        median = np.fmax(finite_median(variance), finite_median(image))
        return np.where(np.isfinite(median), np.sqrt(median), 0.0)


def accepts(behind, error, expected):
    """The start is accepted: no landmark behind the camera and the median error within its expected size."""
    return (np.asarray(behind) == 0) & (np.asarray(error) <= np.asarray(expected))
