"""Initial values for a stack of one-photo problems, vectorised over the problems.

* the article's closed form (the fourth intersection of the two Chasles conics) in the given
  labelling: :func:`adjust.models.chasles.closed_form_stations`, which
  :func:`adjust.models.chasles_station` also calls;
* :func:`fit_cameras` — κ, c, u0 at a known station (:func:`adjust.models.resection.fit_cameras`, or κ
  of :func:`adjust.models.resection.fit_orientations` for a calibrated photo), with the score
  :func:`adjust.location.initial.initial_station` accepts a start by (:mod:`adjust.kernels.acceptance`):
  all landmarks in front, and the median absolute reprojection error.

A problem whose labelling is degenerate gets NaN: the caller falls back to the
single path's search (:func:`adjust.location.initial.initial_station`).
"""

from __future__ import annotations

import numpy as np

from adjust.models.chasles import closed_form_stations
from adjust.models.resection import fit_cameras as fit_projective, fit_orientations

from adjust.kernels.acceptance import accepts, candidate_variances, expected_errors, reprojection_scores

__all__ = ["closed_form_stations", "fit_cameras", "initial_values"]


def _cameras(landmarks, u, station, focal, principal_point):
    """κ, c, u0 (B,) at the given stations: projective if ``focal`` is None, else calibrated."""
    if focal is None:
        return fit_projective(station, landmarks, u)
    c, u0 = np.asarray(focal, float), np.asarray(principal_point, float)
    return fit_orientations(station, landmarks, u, c, u0), c, u0


def fit_cameras(landmarks, u, station, focal=None, principal_point=None):
    """κ, c, u0 at the given stations, and the start's score (all in front, median |error|; ∞ if none finite).

    ``focal`` None: projective (:func:`adjust.models.resection.fit_cameras`); otherwise calibrated, κ the
    circular mean of θ_i + atan((u_i − u0)/c) (:func:`adjust.models.resection.fit_orientations`).
    """
    kappa, c, u0 = _cameras(landmarks, u, station, focal, principal_point)
    behind, error = reprojection_scores(station, kappa, c, u0, landmarks, u)
    return kappa, c, u0, behind == 0, np.where(np.isfinite(error), error, np.inf)


def initial_values(u, u_covariance, landmarks, landmark_covariance, xy0=None, focal=None, principal_point=None):
    """(station, κ, interior (c, u0), accepted, three_ray) of :func:`adjust.batch.many.prepare_stack`, vectorised
    with numpy (``three_ray`` all False: the three-ray resections are the single path's search's).

    Stations: ``xy0`` where finite, else the closed form on the first five landmarks; the camera from
    :func:`fit_cameras`; accepted: given, or by :func:`adjust.kernels.acceptance.accepts` (all landmarks
    in front with a median reprojection error within :func:`adjust.kernels.acceptance.expected_errors`, the
    five's own uncertainty counted).
    """
    count, n = u.shape
    station = np.full((count, 2), np.nan) if xy0 is None else np.array(xy0, dtype=float)
    given = np.all(np.isfinite(station), axis=1)
    todo = np.flatnonzero(~given)
    if n >= 5 and todo.size:
        station[todo] = closed_form_stations(landmarks[todo, :5], u[todo, :5])
    kappa, c, u0 = _cameras(landmarks, u, station, focal, principal_point)
    behind, error = reprojection_scores(station, kappa, c, u0, landmarks, u)
    first_five = np.broadcast_to(np.arange(min(n, 5)), (count, min(n, 5)))
    own = candidate_variances(station, kappa, c, landmarks, first_five, u_covariance, landmark_covariance,
                              focal is None, subset_interior_free=True)            # the Chasles closed form
    noise = expected_errors(station, kappa, c, landmarks, np.einsum("bii->bi", u_covariance), landmark_covariance,
                            candidate_variance=own)
    return station, kappa, np.column_stack([c, u0]), given | accepts(behind, error, noise), np.zeros(count, dtype=bool)
