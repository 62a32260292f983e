"""Tilted 3-D ("frame") photos in the photo-location problem: blocks, initial values, the group.

A frame photo observes both image coordinates (u right, v up) of landmarks with
heights, through :class:`~adjust.models.tilted.TiltedPhoto`.  Heights are blocks
of their own (``station:<id>:z``, ``landmark:<id>:z``), so one-dimensional photos
of the same station and landmarks share the horizontal blocks.

Initial values: the station's (x, y) and the heading κ, c, u₀ come from the
one-dimensional machinery applied to u (the closed form, the linear camera fit);
then, with the pitch set to 0 and small angles, v_i ≈ A − c (z_S − z_i)/d_i with
d_i the horizontal distance, which is linear in (A, z_S): A is v₀ (free
interior) or v₀ − c τ (calibrated), z_S the station height unless it is given.
"""

from __future__ import annotations

import numpy as np

from adjust.models import fit_camera, fit_orientation
from adjust.models.tilted import TiltedPhoto

from adjust.engine.model import ObservationGroup
from adjust.engine.parameters import FIXED, FREE, STOCHASTIC, ParameterBlock

__all__ = ["height_blocks", "frame_photo", "initial_height_and_level"]


def height_blocks(problem, heights):
    """Blocks for the heights of the landmarks that have one, and of the stations in ``heights``.

    ``heights``: ``{station id: (z, fixed)}``.
    """
    blocks = []
    for lid, landmark in problem.landmarks.items():
        if landmark.z is not None:
            status = FIXED if landmark.z_variance is None else STOCHASTIC
            blocks.append(ParameterBlock(f"landmark:{lid}:z", [landmark.z], ("z",), status,
                                         None if status == FIXED else [[landmark.z_variance]]))
    for sid, (z, fixed) in heights.items():
        blocks.append(ParameterBlock(f"station:{sid}:z", [z], ("z",), FIXED if fixed else FREE))
    return blocks


def initial_height_and_level(photo, points, heights, station_xy, c, station_z=None):
    """(z_S, A) from v_i ≈ A − c (z_S − z_i)/d_i by linear least squares (z_S given: A only)."""
    d = np.linalg.norm(points - station_xy, axis=1)
    rhs = photo.v - c * heights / d
    if station_z is not None:
        return station_z, float(np.mean(rhs + c * station_z / d))
    design = np.column_stack([np.ones_like(d), -c / d])
    (level, z), *_ = np.linalg.lstsq(design, rhs, rcond=None)
    return float(z), float(level)


def frame_photo(problem, photo, station_xy, station_z):
    """Parameter blocks and the observation group of one frame photo.

    Returns ``(blocks, group)``; ``station_z`` is the (initial) height of its station.
    """
    points = np.array([problem.landmarks[k].xy for k in photo.landmarks])
    heights = np.array([problem.landmarks[k].z for k in photo.landmarks])
    calibrated = photo.focal is not None
    if calibrated:
        c, u0, v0 = photo.focal, photo.principal_point, photo.principal_point_v
        kappa = fit_orientation(station_xy, points, photo.u, c, u0)
        _, level = initial_height_and_level(photo, points, heights, station_xy, c, station_z)
        pitch = (v0 - level) / c
    else:
        kappa, c, u0 = fit_camera(station_xy, points, photo.u)
        _, v0 = initial_height_and_level(photo, points, heights, station_xy, c, station_z)
        pitch = 0.0
    pid = photo.id
    blocks = [ParameterBlock(f"photo:{pid}:attitude", [kappa, pitch, 0.0], ("heading", "pitch", "roll")),
              ParameterBlock(f"photo:{pid}:interior", [c, u0, v0],
                             ("principal_distance", "principal_point_u", "principal_point_v"),
                             FIXED if calibrated else FREE),
              ParameterBlock(f"photo:{pid}:distortion", [0.0], ("k1",), FREE if photo.distortion else FIXED)]
    names = (f"station:{photo.station}", f"station:{photo.station}:z", f"photo:{pid}:attitude",
             f"photo:{pid}:interior", f"photo:{pid}:distortion")
    for k in photo.landmarks:
        names += (f"landmark:{k}", f"landmark:{k}:z")
    values = np.column_stack([photo.u, photo.v]).ravel()
    labels = tuple(f"{k}.{axis}" for k in photo.landmarks for axis in "uv")
    return blocks, ObservationGroup(f"photo:{pid}", TiltedPhoto(len(points)), names, values, photo.covariance, labels)
