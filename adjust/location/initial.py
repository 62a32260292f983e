"""Initial values of stations and cameras from closed forms.

A station is started, in order of preference, from its ``xy0``; from the
article's closed form (two Chasles conics) on a well-conditioned five of the
landmarks of one of its photos; or, for a calibrated photo, from the three-ray
resection.  For more landmarks than the closed form takes, candidate subsets
are scored by the median absolute reprojection error of *all* the photo's
landmarks with the camera fitted linearly at the candidate station (fewer
landmarks behind the camera first); the search stops at the first candidate
with every landmark in front and the median error at its expected size (the
first-order variance of those residuals: the image noise, the map noise carried
into the image and the candidate's own uncertainty from its subset,
:mod:`adjust.kernels.acceptance`) — that candidate is the start — and otherwise
keeps the best — so one blunder does not spoil the start.
"""

from __future__ import annotations

import numpy as np

from adjust.models import (HorizontalPhoto, chasles_station, fit_camera, fit_orientation, three_ray_resection)
from adjust.models.photo1d import image_coordinates
from adjust.models.resection import camera_bearings

from adjust.errors import SingularConfigurationError, SolveError
from adjust.kernels.acceptance import accepts, candidate_variances, expected_errors, reprojection_scores
from adjust.kernels.search import subsets

__all__ = ["initial_station", "initial_camera", "start_camera", "subsets"]

def _score(photo, points, station, subset, source, map_covariances=None):
    """(landmarks behind the camera, median absolute reprojection error, its expected size) of the
    camera fitted at ``station``, a candidate computed from the landmarks ``subset`` by ``source`` (the rule of
    :mod:`adjust.kernels.acceptance`, for one photo: the Chasles closed form solves for c and u0 too); None if
    no reprojection error is finite.
    """
    kappa, c, u0 = (np.array([value]) for value in initial_camera(photo, points, station))
    landmarks, at = points[None], np.asarray(station, dtype=float)[None]
    behind, error = reprojection_scores(at, kappa, c, u0, landmarks, photo.u[None])
    if not np.isfinite(error[0]):
        return None
    step = 2 if photo.camera == "frame" else 1                          # frame: u₁, v₁, …
    u_covariance = photo.covariance[::step, ::step][None]
    map_covariance = None if map_covariances is None else map_covariances[None]
    own = candidate_variances(at, kappa, c, landmarks, np.array([subset]), u_covariance, map_covariance,
                              photo.focal is None, subset_interior_free=source == "chasles")
    expected = expected_errors(at, kappa, c, landmarks, photo.variances[::step][None], map_covariance,
                               candidate_variance=own)
    return int(behind[0]), float(error[0]), float(expected[0])


def _candidates(photo, points):
    n = len(photo.landmarks)
    if n >= 5:
        for subset in subsets(n, 5):
            idx = list(subset)
            try:
                yield chasles_station(points[idx], photo.u[idx]).station, "chasles", idx
            except SingularConfigurationError:
                continue
    if photo.focal is not None and n >= 3:           # calibrated, or a calibrated frame photo
        rays = -camera_bearings(photo.u, photo.focal, photo.principal_point)
        for subset in subsets(n, 3):
            idx = list(subset)
            x = three_ray_resection(points[idx], rays[idx])
            if x is not None:
                yield x, "three-ray resection", idx


def initial_station(problem, station_id):
    """Initial position and its source for one station.

    Raises
    ------
    SolveError
        If no photo of the station yields a closed-form position (then the
        file should give ``xy0``).
    """
    station = problem.stations[station_id]
    if station.xy0 is not None:
        return station.xy0.copy(), "xy0"
    best = None
    for photo in sorted(problem.photos_of(station_id), key=lambda p: -len(p.landmarks)):
        points = np.array([problem.landmarks[k].xy for k in photo.landmarks])
        map_covariances = np.array([np.zeros((2, 2)) if problem.landmarks[k].fixed
                                    else problem.landmarks[k].covariance for k in photo.landmarks])
        for x, source, subset in _candidates(photo, points):
            score = _score(photo, points, x, subset, source, map_covariances)
            if score is None:
                continue
            if best is None or score[:2] < best[0]:
                best = (score[:2], x, f"{source} (photo {photo.id})")
            if accepts(*score):                 # all in front, median error within its own expected size: done
                return x, f"{source} (photo {photo.id})"
    if best is None:
        calibrated = any(p.camera == "calibrated" for p in problem.photos_of(station_id))
        hint = (" — for a calibrated photo the station may lie on the circle through its landmarks (the danger "
                "circle, where resection is undetermined)" if calibrated else "")
        raise SolveError(f"station {station_id!r}: no closed-form initial value (no five landmarks of one "
                         f"photo, or three of a calibrated photo, in a determined configuration{hint}); "
                         f"give [[stations]] xy0")
    return best[1], best[2]


def initial_camera(photo, points, station):
    """(κ, c, u0) of a photo at a known station (c, u0 as given for a calibrated camera)."""
    if photo.focal is not None:
        kappa = fit_orientation(station, points, photo.u, photo.focal, photo.principal_point)
        return kappa, photo.focal, photo.principal_point
    return fit_camera(station, points, photo.u)


def start_camera(photo, points, station):
    """(κ, c, u0) to start a photo's camera from: :func:`initial_camera`, if that is a camera at all.

    The linear fit of a projective camera is any homography of the pencil of rays: at a station
    some metres off (a start from another photo of the station) and with rays bunched in a few
    degrees it can come out with c ≤ 0 or its pole among the landmarks (a landmark behind the
    camera), from where Gauss-Newton goes to a spurious solution (the 1,200-photo benchmark,
    photo P0700: c −43, κ 75° off).  Then the camera is the best, by median absolute error over
    all landmarks, of the exact fits to three of them that pass :meth:`HorizontalPhoto.check
    <adjust.models.HorizontalPhoto.check>` (c > 0, every landmark in front), if it fits better than
    the linear fit; otherwise the linear fit as it is (a mirrored image, c < 0 with every landmark in
    front and the error at the noise level, stays mirrored and is reported so).
    """
    camera = initial_camera(photo, points, station)
    model = HorizontalPhoto(len(points))
    if photo.focal is not None or not model.check(station, camera[:1], camera[1:], *points):
        return camera
    with np.errstate(all="ignore"):
        linear = np.abs(photo.u - image_coordinates(station, camera[0], camera[1], camera[2], points))
    best = (float(np.median(linear)) if np.all(np.isfinite(linear)) else np.inf, camera)
    with np.errstate(all="ignore"):
        for subset in subsets(len(points), 3):
            idx = list(subset)
            kappa, c, u0 = fit_camera(station, points[idx], photo.u[idx])
            if model.check(station, [kappa], [c, u0], *points):
                continue
            error = float(np.median(np.abs(photo.u - image_coordinates(station, kappa, c, u0, points))))
            if np.isfinite(error) and error < best[0]:
                best = (error, (kappa, c, u0))
    return best[1]
