"""When a start is accepted: the rule of the single path's search and of both kernel stacks.

A candidate station, with the camera fitted linearly there
(:func:`adjust.models.resection.fit_cameras`), is scored by the landmarks behind
the camera and the median absolute reprojection error of all the photo's
landmarks (the median: one blunder does not decide; a landmark whose error is
not finite — one at the candidate itself — is left out).  It is accepted when
no landmark is behind and the median error is within its expected size: the
median σ of u_i − û_i from the image noise, the map noise carried into the
image and the candidate's own uncertainty,

    σ_i² = Σ_u,ii + g_iᵀ Σ_P,i g_i + a_iᵀ Q_S a_i,

g_i = ∂u_i/∂P_i (a landmark 3 m off at 500 m moves ~9 units in a photo of
c = 1500), a_i the row of ∂u_i/∂(x, y, κ[, c, u0]) and Q_S the covariance of
those unknowns from the subset S of landmarks the candidate was computed from
(:func:`candidate_variances`; Förstner & Wrobel 2016, §4.2.4: the variance of
a prediction from an estimate).  A candidate from five noisy landmarks is
uncertain by itself: at ~200 m with 6 m map noise its predictions scatter ~6
times the noise of one observation, so without the last term three in four
correct starts of eight landmarks were refused (``benchmarks/redundant_start.py``).
The term is counted only where the candidate is precise enough for that
linear prediction to hold: a candidate is excused most exactly where it is least
trustworthy, so a subset whose normal matrix fails the singularity rule, or one
whose station is too uncertain against the landmarks' distances, adds nothing
(:func:`linear_prediction_holds`; a weak five-subset near the danger conic,
7.9 km from the truth on landmarks 0.7–2.5 km away, was otherwise excused).

Everything is vectorised over a stack of B photos of n landmarks; the single
path (:func:`adjust.location.initial.initial_station`) calls it with B = 1.
"""

from __future__ import annotations

import numpy as np

from adjust.engine.linalg import spd_inverse, well_conditioned
from adjust.kernels.gauss_newton import reduced_solution
from adjust.models.photo1d import camera_faults, core_design, image_coordinates, jacobian_terms

__all__ = ["finite_median", "reprojection_scores", "LINEAR_PREDICTION_LIMIT", "linear_prediction_holds",
           "candidate_variances", "expected_errors", "accepts"]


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


#: Largest σ_S / d of a candidate whose own prediction variance counts (:func:`linear_prediction_holds`).
LINEAR_PREDICTION_LIMIT = 1.0 / 9.0


def linear_prediction_holds(q_xx, q_xy, q_yy, nearest):
    """The candidate's station is precise enough for its predictions to be linear: σ_S ≤ d / 9.

    σ_S² = λ_max of the station's 2 × 2 block (q_xx, q_xy; q_xy, q_yy) of Q_S, d the distance from the
    candidate to the nearest landmark.  A displacement δ of the station turns the direction to a landmark
    at d by δ⊥/d, and by a second-order term ~ (|δ|/d)² more; at a 3σ displacement that term,
    c·(3σ_S/d)², is at most the first-order 1σ allowance c·σ_S/d when σ_S/d ≤ 1/9.  False where d or
    Q_S is not finite.  Scalars or arrays (the compiled copy's arithmetic, :mod:`adjust.kernels.compiled`).
    """
    half_trace, half_gap = 0.5 * (q_xx + q_yy), 0.5 * (q_xx - q_yy)
    largest = half_trace + np.sqrt(half_gap * half_gap + q_xy * q_xy)
    limit = LINEAR_PREDICTION_LIMIT * nearest
    return largest <= limit * limit


def candidate_variances(station, kappa, principal_distance, landmarks, subset, u_covariance,
                        landmark_covariance, interior_free):
    """a_iᵀ Q_S a_i (B, n): the variance of each landmark's image coordinate predicted from the candidate.

    ``subset`` (B, s) the landmarks the candidate station was computed from; the rows a_i =
    ∂u_i/∂(x, y, κ[, c, u0]) (:func:`adjust.models.photo1d.core_design`, the interior's columns when
    ``interior_free``) at the station and the camera fitted there; Q_S = (A_Sᵀ C_S⁻¹ A_S)⁻¹ with C_S = Σ_u,SS +
    diag(g_iᵀ Σ_P,i g_i)_S (:func:`adjust.kernels.gauss_newton.reduced_solution`).  ``u_covariance`` (B, n, n),
    ``landmark_covariance`` (B, n, 2, 2) or None (fixed).  Zero for a problem whose subset fails the singularity
    rule (:func:`adjust.engine.linalg.well_conditioned`) or whose station is too uncertain for a linear
    prediction (:func:`linear_prediction_holds`).
    """
    subset = np.asarray(subset)
    count = len(subset)
    with np.errstate(all="ignore"):
        tangent, c_secant2, g = jacobian_terms(station, kappa, principal_distance, landmarks)
        design = core_design(tangent, c_secant2, g, interior_free)                       # (B, n, k)
        spread = (np.zeros(tangent.shape) if landmark_covariance is None
                  else np.einsum("bni,bnij,bnj->bn", g, landmark_covariance, g))
        rows = np.take_along_axis(design, subset[..., None], axis=1)                     # (B, s, k)
        own = np.arange(count)[:, None]
        c_matrix = np.asarray(u_covariance, dtype=float)[own[..., None], subset[..., None], subset[:, None, :]]
        diagonal = np.arange(subset.shape[1])
        c_matrix[:, diagonal, diagonal] += np.take_along_axis(spread, subset, axis=1)
        q, _, condition = reduced_solution(rows, spd_inverse(c_matrix) @ rows, np.zeros(subset.shape))
        variances = np.einsum("bnk,bkl,bnl->bn", design, q, design)
        distance = np.hypot(*np.moveaxis(np.asarray(landmarks, float) - np.asarray(station, float)[:, None], -1, 0))
        nearest = np.min(np.where(np.isfinite(distance), distance, np.inf), axis=1)
        usable = well_conditioned(1.0 / condition) & linear_prediction_holds(q[:, 0, 0], q[:, 0, 1], q[:, 1, 1],
                                                                             nearest)
        return np.where(usable[:, None], variances, 0.0)


def expected_errors(station, kappa, principal_distance, landmarks, u_variance, landmark_covariance=None,
                    own_variance=None):
    """√ of the median (over the finite ones) of σ_i² = Σ_u,ii + g_iᵀ Σ_P,i g_i + a_iᵀ Q_S a_i (B,); 0 where
    none is finite.

    ``u_variance`` (B, n) the image variances Σ_u,ii; ``landmark_covariance`` (B, n, 2, 2) Σ_P,i (None:
    the landmarks are fixed); ``own_variance`` (B, n) the candidate's a_iᵀ Q_S a_i (:func:`candidate_variances`;
    None: not counted).
    """
    variance = np.asarray(u_variance, dtype=float)
    with np.errstate(all="ignore"):
        if landmark_covariance is not None:
            _, _, g = jacobian_terms(station, kappa, principal_distance, landmarks)
            variance = variance + np.einsum("bni,bnij,bnj->bn", g, landmark_covariance, g)
        if own_variance is not None:
            variance = variance + own_variance
        median = finite_median(variance)
        return np.where(np.isfinite(median), np.sqrt(median), 0.0)


def accepts(behind, error, expected):
    """The start is accepted: no landmark behind the camera and the median error within its expected size."""
    return (np.asarray(behind) == 0) & (np.asarray(error) <= np.asarray(expected))
