"""Where a solution's stations are on the Earth: the JSON's ``georeference`` section.

The problem's :class:`~adjust.problem.crs.Georeference` knows the plane and its transformations; the
solution knows the stations, cameras and landmarks.  This module, above both, reads the one with the other:
each station in the input CRS with its covariance carried by ∂(CRS)/∂(plane), lon/lat, the scale factor,
the meridian convergence, and the first-order bound of what the plane's arc-to-chord corrections could move
it by (:func:`station_shift_bound`).
"""

from __future__ import annotations

import math

import numpy as np

from adjust.engine.covariance import smallest_variance
from adjust.models.photo1d import jacobian_terms
from adjust.problem.crs import arc_to_chord

__all__ = ["station_report", "station_shift_bound"]


def station_report(georeference, solution):
    """The ``georeference`` section of the JSON: the plane, and each station in the input CRS."""
    stations = {}
    for sid, estimate in solution.stations.items():
        jac = georeference.jacobian_from_plane(estimate.xy)
        entry = {"xy_crs": georeference.from_plane(estimate.xy)[0].tolist(),
                 "lonlat": georeference.lonlat(estimate.xy)[0].tolist(),
                 "cov_crs": (jac @ estimate.covariance @ jac.T).tolist(),
                 "cov_post_crs": None if estimate.covariance_posterior is None else
                 (jac @ estimate.covariance_posterior @ jac.T).tolist(),
                 "scale_factor": float(georeference.scale(estimate.xy)[0]),
                 "convergence_deg": georeference.convergence_deg(estimate.xy)}
        entry.update(station_shift_bound(solution, sid, georeference.radius2))
        stations[sid] = entry
    return {"crs": georeference.crs, "projection": georeference.projection,
            "origin_lonlat": list(georeference.origin), "ellipsoid": georeference.ellipsoid,
            "scale_error": georeference.scale_error, "sigma_units": "metres on the ground (plane covariance k²·Σ)",
            "stations": stations}


def station_shift_bound(solution, station, radius2, false_easting=0.0, k0=1.0):
    """First-order bound [m] of the station's displacement by the rays' arc-to-chord corrections.

    The solution's plane is a transverse Mercator with ``false_easting`` [m] and
    scale ``k0`` on its central meridian (the local plane: 0 and 1; a UTM grid
    used as a plane: 500 000 and 0.9996).  A ray turned by δ moves u by ∂u/∂κ · δ (the photo model's
    ∂u/∂κ = c sec²(κ − θ), :func:`adjust.models.photo1d.jacobian_terms`), so the station by at most
    a·‖Δu‖/√λmin(Σ_u), a the semi-major axis of its 1σ ellipse.

    ``{"ray_distortion_rad": max |δ|, "projection_shift_bound_m": that bound}``; the bound is None for
    frame photos (not a horizontal direction).
    """
    problem = solution.problem
    estimate = solution.stations[station]
    shifts, variances, deltas = [], [], []
    for photo in problem.photos_of(station):
        points = np.array([solution.landmark_estimates[k].xy for k in photo.landmarks])
        offset = np.array([false_easting, 0.0])
        delta = arc_to_chord(np.broadcast_to(estimate.xy - offset, points.shape), points - offset, radius2, k0)
        deltas.append(np.abs(delta))
        camera = solution.cameras[photo.id]
        if photo.camera == "frame" or camera.kappa is None:
            shifts = None
            continue
        if shifts is None:
            continue
        _, du_dkappa, _ = jacobian_terms(estimate.xy[None], np.array([camera.kappa]),
                                         np.array([camera.principal_distance]), points[None])
        shifts.append(np.abs(du_dkappa[0]) * delta)
        variances.append(smallest_variance(photo.u_covariance))
    out = {"ray_distortion_rad": float(np.max(np.concatenate(deltas))) if deltas else 0.0,
           "projection_shift_bound_m": None}
    if shifts:
        du = np.linalg.norm(np.concatenate(shifts))
        out["projection_shift_bound_m"] = float(estimate.ellipse["semi_major"] * du / math.sqrt(min(variances)))
    return out
