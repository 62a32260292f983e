"""Initial values for a photo: its camera given the station, and resections.

* :func:`fit_cameras` (one photo: :func:`fit_camera`) — κ, c, u0 of projective
  photos whose stations are known, from the linear form u (a·d) = u0 (a·d) + c (d ∧ a)
  of ``u = u0 + c tan(κ − θ)`` (exact for five points, least squares beyond),
  vectorised over a stack of photos;
* :func:`fit_orientations` (one photo: :func:`fit_orientation`) — κ of calibrated
  photos: κ = θ + atan((u − u0)/c), averaged on the circle.
* :func:`dlt_resection` — the 1-D direct linear transformation: the 2×3 camera
  matrix from ≥ 5 landmarks and its centre (Hartley & Zisserman 2003, §7.1,
  in one dimension less).
* :func:`three_ray_resection` — station of a calibrated photo from three rays
  (Cassini's construction: two circles through a common landmark, Snellius–
  Pothenot problem).
"""

from __future__ import annotations

import numpy as np

from adjust.engine.linalg import spd_inverse

from .geometry import COINCIDENT, perp

#: A unit-free figure (a normalised spread, a relative component, the sine of an angle) below which it counts
#: as zero: the configuration is degenerate.
NEGLIGIBLE = 1e-12
#: The shift δ = NULL_SHIFT·trace(G) added to the Gram matrix G of the camera fit, so that G + δI stays
#: positive definite when the data are exactly consistent (λ₁ = 0).
NULL_SHIFT = 1e-14
#: Change of the unit null vector between two inverse iterations below which it has settled.
SETTLED = 1e-12
#: Most inverse iterations of the camera fit: each shrinks the distance to the null vector by λ₁/λ₂, so a
#: ratio up to 0.1 settles to SETTLED within them (a noisy redundant photo: 1e-3 typically, 4–7 iterations);
#: beyond, LAPACK's ``eigh``.
NULL_ITERATIONS = 12

__all__ = ["fit_camera", "fit_cameras", "fit_orientation", "fit_orientations", "camera_system",
           "dlt_resection", "three_ray_resection", "camera_bearings"]


def camera_system(station, landmarks, u):
    """The homogeneous system of the camera fit at known stations, vectorised over a stack (B, …).

    With unit rays d_i = (L_i − S)/ρ_i and u scaled as ũ_i = (u_i − ū)/s (s = max(ptp u, 1)), the model
    u = u0 + c tan(κ − θ) reads ũ_i (q·d_i) = p·d_i, q = λa, p = λ(ũ0 a + c̃ b), a = (cos κ, sin κ),
    b = (sin κ, −cos κ): the rows (ũ_i d_i, −d_i) of M (B, n, 4) times (q, p) vanish.

    Returns
    -------
    system (B, n, 4), rays (B, n, 2), scaled ũ (B, n), shift ū (B,), scale s (B,)
    """
    d = np.asarray(landmarks, dtype=float) - np.asarray(station, dtype=float)[:, None, :]
    rays = d / np.linalg.norm(d, axis=2)[..., None]
    u = np.asarray(u, dtype=float)
    shift = u.mean(axis=1)
    scale = np.maximum(np.ptp(u, axis=1), 1.0)
    uu = (u - shift[:, None]) / scale[:, None]
    return np.concatenate([uu[..., None] * rays, -rays], axis=2), rays, uu, shift, scale


def fit_cameras(station, landmarks, u):
    """κ [rad], c and u0 (each (B,)) of projective photos taken from known stations (B, 2); NaN if undetermined.

    The null vector (q, p) of :func:`camera_system` M, i.e. the eigenvector of the Gram matrix G = MᵀM
    of its smallest eigenvalue λ₁: the linear fit with q = a0 + μ a0⊥ (a0 the mean ray; the landmarks
    are in front, q·a0 = λ > 0), then inverse iterations with G, each of which shrinks the distance
    to that eigenvector by λ₁/λ₂ ≪ 1, until it moves by less than SETTLED (at most NULL_ITERATIONS; the
    linear fit is not a unit vector, so at least two); where it has not settled (λ₁/λ₂ not small: an
    inconsistent start), LAPACK's ``eigh``.  The sign of λ puts the landmarks in front of the camera
    (a·d_i > 0 for most of them).  Exact for five landmarks, least squares beyond.
    """
    landmarks = np.asarray(landmarks, dtype=float)
    with np.errstate(all="ignore"):
        system, rays, uu, shift, scale = camera_system(station, landmarks, u)
        mean = rays.mean(axis=1)
        mean = mean / np.linalg.norm(mean, axis=1)[:, None]
        rx, ry = rays[..., 0], rays[..., 1]
        on_axis = rx * mean[:, 0:1] + ry * mean[:, 1:2]
        off_axis = ry * mean[:, 0:1] - rx * mean[:, 1:2]                    # d·a0⊥, a0⊥ = (−a0_y, a0_x)
        linear = np.stack([uu * off_axis, -rx, -ry], axis=-1)                               # (B, n, 3)
        solution = (spd_inverse(np.swapaxes(linear, 1, 2) @ linear)
                    @ (np.swapaxes(linear, 1, 2) @ (-uu * on_axis)[..., None]))[..., 0]
        null = np.concatenate([mean + solution[:, 0:1] * np.column_stack([-mean[:, 1], mean[:, 0]]),
                               solution[:, 1:]], axis=1)
        gram = np.swapaxes(system, 1, 2) @ system
        # a tiny shift keeps G + δI positive definite when the data are exactly consistent (λ₁ = 0)
        inverse = spd_inverse(gram + NULL_SHIFT * np.einsum("bii->b", gram)[:, None, None] * np.eye(4))
        unsettled = np.arange(len(null))
        for _ in range(NULL_ITERATIONS):
            previous = null[unsettled]
            moved = (inverse[unsettled] @ previous[..., None])[..., 0]
            moved = moved / np.linalg.norm(moved, axis=1)[:, None]
            null[unsettled] = moved = moved * np.sign(np.einsum("bi,bi->b", moved, previous))[:, None]
            unsettled = unsettled[~(np.linalg.norm(moved - previous, axis=1) < SETTLED)]
            if not unsettled.size:
                break
        if unsettled.size:
            finite_gram = np.where(np.isfinite(gram[unsettled]), gram[unsettled], 0.0)
            null[unsettled] = np.linalg.eigh(finite_gram)[1][..., 0]
        finite = np.all(np.isfinite(null), axis=1) & np.all(np.isfinite(gram), axis=(1, 2))
        q, p = null[:, :2], null[:, 2:]
        flip = np.sum(np.einsum("bni,bi->bn", rays, q) > 0, axis=1) < landmarks.shape[1] / 2
        q[flip], p[flip] = -q[flip], -p[flip]
        lam = np.linalg.norm(q, axis=1)
        axis = q / lam[:, None]
        across = np.column_stack([axis[:, 1], -axis[:, 0]])
        kappa = np.arctan2(axis[:, 1], axis[:, 0])
        c = np.einsum("bi,bi->b", p, across) / lam * scale
        u0 = np.einsum("bi,bi->b", p, axis) / lam * scale + shift
    kappa[~finite] = c[~finite] = u0[~finite] = np.nan
    return kappa, c, u0


def fit_camera(station, landmarks, u):
    """κ [rad], c and u0 of one projective photo taken from ``station``: :func:`fit_cameras` of a stack of one."""
    kappa, c, u0 = fit_cameras(np.asarray(station, dtype=float)[None], np.asarray(landmarks, dtype=float)[None],
                               np.asarray(u, dtype=float)[None])
    return float(kappa[0]), float(c[0]), float(u0[0])


def camera_bearings(u, principal_distance, principal_point):
    """Angle κ − θ of each ray from the optical axis: atan((u − u0)/c)."""
    return np.arctan((np.asarray(u, dtype=float) - principal_point) / principal_distance)


def fit_orientations(station, landmarks, u, principal_distance, principal_point):
    """κ [rad] (B,) of calibrated photos (c, u0 (B,)) at stations (B, 2): circular mean of θ_i + atan((u_i − u0)/c)."""
    d = np.asarray(landmarks, dtype=float) - np.asarray(station, dtype=float)[:, None, :]
    principal_distance = np.asarray(principal_distance, dtype=float)[:, None]
    principal_point = np.asarray(principal_point, dtype=float)[:, None]
    with np.errstate(all="ignore"):
        theta = np.arctan2(d[..., 1], d[..., 0]) + camera_bearings(u, principal_distance, principal_point)
        return np.arctan2(np.mean(np.sin(theta), axis=1), np.mean(np.cos(theta), axis=1))


def fit_orientation(station, landmarks, u, principal_distance, principal_point):
    """κ [rad] of one calibrated photo: :func:`fit_orientations` of a stack of one."""
    return float(fit_orientations(np.asarray(station, dtype=float)[None], np.asarray(landmarks, dtype=float)[None],
                                  np.asarray(u, dtype=float)[None], [principal_distance], [principal_point])[0])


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

