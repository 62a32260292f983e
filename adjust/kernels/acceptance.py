"""When a start is accepted: the rule of the single path's search and of both kernel stacks.

A candidate station, with the camera fitted linearly there
(:func:`adjust.models.resection.fit_cameras`), is scored by the landmarks behind
the camera and the median absolute reprojection error of all the photo's
landmarks (the median: one blunder does not decide; a landmark whose error is
not finite — one at the candidate itself — is left out).  It is accepted when
no landmark is behind and the median error is within its expected size: the
median σ of u_i − û_i from the image noise and the map noise carried into the
image, σ_i² = Σ_u,ii + g_iᵀ Σ_P,i g_i, g_i = ∂u_i/∂P_i (a landmark 3 m off at
500 m moves ~9 units in a photo of c = 1500).

Everything is vectorised over a stack of B photos of n landmarks; the single
path (:func:`adjust.location.initial.initial_station`) calls it with B = 1.
"""

from __future__ import annotations

import numpy as np

from adjust.models.photo1d import camera_faults, image_coordinates, jacobian_terms

__all__ = ["finite_median", "reprojection_scores", "expected_errors", "accepts"]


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


def expected_errors(station, kappa, principal_distance, landmarks, u_variance, landmark_covariance=None):
    """√ of the median (over the finite ones) of σ_i² = Σ_u,ii + g_iᵀ Σ_P,i g_i (B,); 0 where none is finite.

    ``u_variance`` (B, n) the image variances Σ_u,ii; ``landmark_covariance`` (B, n, 2, 2) Σ_P,i (None:
    the landmarks are fixed, σ_i² = Σ_u,ii).
    """
    variance = np.asarray(u_variance, dtype=float)
    with np.errstate(all="ignore"):
        if landmark_covariance is not None:
            _, _, g = jacobian_terms(station, kappa, principal_distance, landmarks)
            variance = variance + np.einsum("bni,bnij,bnj->bn", g, landmark_covariance, g)
        median = finite_median(variance)
        return np.where(np.isfinite(median), np.sqrt(median), 0.0)


def accepts(behind, error, expected):
    """The start is accepted: no landmark behind the camera and the median error within its expected size."""
    return (np.asarray(behind) == 0) & (np.asarray(error) <= np.asarray(expected))
