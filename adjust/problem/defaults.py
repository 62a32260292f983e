"""The σ a problem gets when it gives none: measured on real pairings, stated in every answer.

A photo without ``sigma``/``cov`` and a landmark without ``sigma``/``cov``/``fixed`` are not refused:
they get the σ of a photo paired by hand with landmarks read off a web map, as measured on the real
photos of ``examples/real_photos`` (``python benchmarks/real_photos.py --measure``, docs/validation.md,
"The default σ"):

* **an image point**: :data:`IMAGE_SIGMA_ARCMIN` of angle — the median, over the nine photos, of the
  rms scatter of the directions when a camera is fitted at the stated camera position (rounded up to a
  whole arcminute). An angle, not pixels: the nine photos range from 800 to 4032 px wide and their
  scatter in angle does not follow their resolution. In pixels σ_u = c · σ_θ with c the principal
  distance: given (``focal``, EXIF), else that of the photo's closed-form resection (the 1-D DLT at
  five landmarks or more, the 3-D DLT for a frame photo unless its c would spread the landmarks over a
  wider view than any lens has, :data:`FIELD_OF_VIEW_DEG`) — a provisional scale only.
* **a map point**: :data:`MAP_SIGMA_M` metres on the ground in each coordinate (a point clicked on a web
  map; the real photos cannot separate it from the angular part, which dominates at their distances).

These are defaults for a newcomer, not a calibration: the answer lists which σ were defaults, and with
redundancy the a-posteriori σ̂0 checks them (docs/statistics.md, "The stated region").
"""

from __future__ import annotations

import math

import numpy as np

__all__ = ["IMAGE_SIGMA_ARCMIN", "IMAGE_SIGMA_RAD", "MAP_SIGMA_M", "FIELD_OF_VIEW_DEG",
           "provisional_principal_distance", "default_image_sigma"]

#: σ of a hand-paired image point as an angle [arcmin] (module docstring: measured, rounded up).
IMAGE_SIGMA_ARCMIN = 10.0
IMAGE_SIGMA_RAD = math.radians(IMAGE_SIGMA_ARCMIN / 60.0)
#: σ of a landmark read off a web map [m on the ground, per coordinate].
MAP_SIGMA_M = 5.0
#: Fields of view [deg] across an image that ordinary lenses have (a fisheye aside): a camera whose c and
#: image size give a view outside them is no real camera (the caveat of :mod:`adjust.location.caveats`),
#: and a closed-form c that spreads the landmarks wider than the upper bound is not a scale for σ.
FIELD_OF_VIEW_DEG = (1.0, 140.0)


def provisional_principal_distance(points, u, v=None):
    """|c| [units of u] of a photo's closed-form resection, for the default σ only; None when there is none.

    1-D photos (``v`` None): the 1-D DLT station (:func:`adjust.models.resection.dlt_resection`, ≥ 5
    landmarks) and the camera fitted there; frame photos: the 3-D DLT's interior orientation
    (:func:`adjust.models.space_resection.dlt_frame`, ≥ 6 landmarks not on one plane) unless at its c the
    landmarks span more than :data:`FIELD_OF_VIEW_DEG` (2 atan(extent / 2c), the extent the larger of
    their u and v ranges), else the 1-D DLT of their u alone.
    """
    with np.errstate(all="ignore"):
        if v is None:
            from adjust.models.resection import dlt_resection, fit_camera
            points = np.asarray(points, dtype=float)
            if len(points) < 5:
                return None
            station = dlt_resection(points, u)
            c = None if station is None else fit_camera(station, points, u)[1]
        else:
            from adjust.models.space_resection import dlt_frame
            found = dlt_frame(np.asarray(points, dtype=float), np.column_stack([u, v]))
            c = None if found is None else found[2][0]
            if c is not None and np.isfinite(c) and c != 0:       # the landmarks' spread in view at that c
                extent = max(np.ptp(u), np.ptp(v))
                if math.degrees(2 * math.atan(extent / (2 * abs(c)))) > FIELD_OF_VIEW_DEG[1]:
                    c = None
            if c is None or not np.isfinite(c) or c == 0:      # five landmarks, on one plane, or no lens: u alone
                return provisional_principal_distance(np.asarray(points, dtype=float)[:, :2], u)
    return abs(float(c)) if c is not None and np.isfinite(c) and c != 0 else None


def default_image_sigma(principal_distance):
    """σ_u = c · σ_θ [units of u] of an image point, c the (provisional) principal distance."""
    return principal_distance * IMAGE_SIGMA_RAD
