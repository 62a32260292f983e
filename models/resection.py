"""Initial values for a photo: its camera given the station, and resections.

* :func:`fit_camera` — κ, c, u0 of a projective photo whose station is known,
  from the linear form u (a·d) = u0 (a·d) + c (d ∧ a) of
  ``u = u0 + c tan(κ − θ)`` (exact for five points, least squares beyond).
* :func:`fit_orientation` — κ of a calibrated photo: κ = θ + atan((u − u0)/c),
  averaged on the circle.
* :func:`dlt_resection` — the 1-D direct linear transformation: the 2×3 camera
  matrix from ≥ 5 landmarks and its centre (Hartley & Zisserman 2003, §7.1,
  in one dimension less).
* :func:`three_ray_resection` — station of a calibrated photo from three rays
  (Cassini's construction: two circles through a common landmark, Snellius–
  Pothenot problem).
"""

from __future__ import annotations

import numpy as np

from .geometry import COINCIDENT, perp

#: A unit-free figure (a normalised spread, a relative component, the sine of an angle) below which it counts
#: as zero: the configuration is degenerate.
NEGLIGIBLE = 1e-12

__all__ = ["fit_camera", "fit_orientation", "dlt_resection", "three_ray_resection",
           "camera_bearings"]


def fit_camera(station, landmarks, u):
    """κ [rad], c and u0 of a projective photo taken from ``station``.

    With a = (cos κ, sin κ), b = (sin κ, −cos κ) and unit rays d_i, the model
    is u_i (q·d_i) = p·d_i with q = λa, p = λ(u0 a + c b): a homogeneous linear
    system in (q, p), solved by SVD.  The sign of λ puts the landmarks in front
    of the camera (a·d_i > 0 for most of them).
    """
    d = np.asarray(landmarks, dtype=float) - np.asarray(station, dtype=float)
    d = d / np.linalg.norm(d, axis=1)[:, None]
    u = np.asarray(u, dtype=float)
    shift, scale = np.mean(u), max(np.ptp(u), 1.0)
    uu = (u - shift) / scale
    _, _, vt = np.linalg.svd(np.hstack([uu[:, None] * d, -d]))
    q, p = vt[-1][:2], vt[-1][2:]
    if np.sum(d @ q > 0) < d.shape[0] / 2:
        q, p = -q, -p
    lam = np.linalg.norm(q)
    a = q / lam
    b = np.array([a[1], -a[0]])
    kappa = float(np.arctan2(a[1], a[0]))
    return kappa, float(p @ b / lam) * scale, float(p @ a / lam) * scale + shift


def camera_bearings(u, principal_distance, principal_point):
    """Angle κ − θ of each ray from the optical axis: atan((u − u0)/c)."""
    return np.arctan((np.asarray(u, dtype=float) - principal_point) / principal_distance)


def fit_orientation(station, landmarks, u, principal_distance, principal_point):
    """κ [rad] of a calibrated photo: circular mean of θ_i + atan((u_i − u0)/c)."""
    d = np.asarray(landmarks, dtype=float) - np.asarray(station, dtype=float)
    theta = np.arctan2(d[:, 1], d[:, 0])
    kappa = theta + camera_bearings(u, principal_distance, principal_point)
    return float(np.arctan2(np.mean(np.sin(kappa)), np.mean(np.cos(kappa))))


def dlt_resection(landmarks, u):
    """Station of a projective photo by the 1-D DLT (≥ 5 landmarks).

    Solves u_i (p₂·L̃_i) − p₁·L̃_i = 0 for the 2×3 camera matrix P = (p₁; p₂)
    with Hartley's normalisation; the station is the right null vector of P.
    Returns None when the centre is at infinity.
    """
    pts = np.asarray(landmarks, dtype=float)
    u = np.asarray(u, dtype=float)
    centre, spread = pts.mean(axis=0), np.sqrt(np.mean(np.sum((pts - pts.mean(axis=0)) ** 2, axis=1)))
    q = (pts - centre) / spread
    uc, us = np.mean(u), max(np.std(u), NEGLIGIBLE)
    uu = (u - uc) / us
    homog = np.column_stack([q, np.ones(len(q))])
    system = np.hstack([-homog, uu[:, None] * homog])
    _, _, vt = np.linalg.svd(system)
    camera = vt[-1].reshape(2, 3)
    null = np.cross(camera[0], camera[1])
    if abs(null[2]) < NEGLIGIBLE * np.linalg.norm(null):
        return None
    return centre + spread * null[:2] / null[2]


def three_ray_resection(landmarks, ray_angles):
    """Station seeing three landmarks under given ray directions (up to a rotation).

    Parameters
    ----------
    landmarks : array_like (3, 2)
    ray_angles : array_like (3,)
        Direction of each ray in any common frame (θ_i − κ), counter-clockwise.

    Returns
    -------
    ndarray (2,) or None
        None when the station is on the circle through the three landmarks
        (the danger circle) or the rays are parallel.

    Notes
    -----
    The chord L_i L_j is seen under γ = θ_j − θ_i, so X lies on the circle
    with centre m + ½ cot γ · perp(L_j − L_i) (m the midpoint).  The circles
    (1,2) and (1,3) meet at L_1 and at X, the mirror image of L_1 in the line
    of centres.
    """
    l1, l2, l3 = np.asarray(landmarks, dtype=float)
    t = np.asarray(ray_angles, dtype=float)

    def centre(a, b, gamma):
        s = np.sin(gamma)
        if abs(s) < NEGLIGIBLE:
            return None
        return (a + b) / 2 + 0.5 * np.cos(gamma) / s * perp(b - a)

    o12, o13 = centre(l1, l2, t[1] - t[0]), centre(l1, l3, t[2] - t[0])
    if o12 is None or o13 is None:
        return None
    axis = o13 - o12
    length2 = axis @ axis
    if length2 < 1e-18 * max(np.sum((l2 - l1) ** 2), np.sum((l3 - l1) ** 2)):
        return None
    foot = o12 + ((l1 - o12) @ axis) / length2 * axis
    x = 2 * foot - l1
    if np.linalg.norm(x - l1) < COINCIDENT * np.linalg.norm(l2 - l1):
        return None
    return x

