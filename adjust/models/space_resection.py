"""Closed-form space resections of a frame photo: the exterior orientation without a start.

The camera of :mod:`.tilted` (and :mod:`.rotation`): R = (r w −f) camera → world,
centre S, principal distance c, principal point (u₀, v₀), u to the right, v up,

    u = u₀ + c (r·Δ)/(f·Δ),   v = v₀ + c (w·Δ)/(f·Δ),   Δ = X − S,

a point being in front of the camera when its depth f·Δ > 0.

* :func:`dlt_frame` — the direct linear transformation (≥ 6 points not on one
  plane): the 3×4 camera matrix P by SVD with Hartley's normalisation, its
  centre (the null vector) and, by an RQ decomposition P₃ₓ₃ = K M, the interior
  orientation and R (Hartley & Zisserman 2003, §7.1 and §6.2.4).
* :func:`three_point_poses` — Grunert's three-point resection of a calibrated
  photo (Grunert 1841; the quartic as in Haralick, Lee, Ottenberg & Nölle 1994,
  §2.1): up to four poses, each polished by Newton's method on the three
  distance equations and turned into (R, S) by the absolute orientation of
  Arun, Huang & Blostein (1987).
"""

from __future__ import annotations

import itertools

import numpy as np

from .resection import NEGLIGIBLE

__all__ = ["depths", "project", "pose_score", "dlt_frame", "three_point_poses", "best_pose"]

#: The second-smallest singular value of the DLT system, relative to the largest, below which the points do
#: not determine P (coplanar points: a pencil of solutions).
DLT_DEGENERATE = 1e-8
#: Newton steps that polish each root of Grunert's quartic (quadratic convergence from a close root).
POLISH_STEPS = 3


def depths(rotation, centre, points):
    """f·(X − S) of each point (n,) [m]: positive in front of the camera."""
    return (np.asarray(points, dtype=float) - centre) @ -np.asarray(rotation)[:, 2]


def project(rotation, centre, interior, points):
    """(u, v) (n, 2) of points seen by the camera (R, S, (c, u₀, v₀)), and their depths (n,)."""
    c, u0, v0 = interior
    q = (np.asarray(points, dtype=float) - centre) @ np.asarray(rotation)       # rows: Rᵀ Δ
    with np.errstate(divide="ignore", invalid="ignore"):
        return np.column_stack([u0 - c * q[:, 0] / q[:, 2], v0 - c * q[:, 1] / q[:, 2]]), -q[:, 2]


def pose_score(rotation, centre, interior, points, uv):
    """(points behind the camera, rms reprojection error ‖(u, v) − (û, v̂)‖ over the points; inf if undefined)."""
    predicted, depth = project(rotation, centre, interior, points)
    error = float(np.sqrt(np.mean(np.sum((predicted - uv) ** 2, axis=1))))
    return int(np.sum(~(depth > 0))), error if np.isfinite(error) else np.inf


def _normalisation(x):
    """The similarity T taking points x (n, d) to centroid 0 and rms distance √d (Hartley)."""
    centre = x.mean(axis=0)
    spread = np.sqrt(np.mean(np.sum((x - centre) ** 2, axis=1)))
    scale = np.sqrt(x.shape[1]) / max(spread, NEGLIGIBLE)
    t = np.eye(x.shape[1] + 1)
    t[:-1, :-1] *= scale
    t[:-1, -1] = -scale * centre
    return t


def dlt_frame(points, uv):
    """Exterior and interior orientation of a frame photo from ≥ 6 points by the DLT.

    Returns
    -------
    (rotation (3, 3), centre (3,), interior (c, u₀, v₀)) or None
        None when the points do not determine the camera (fewer than six, all on one plane or line,
        the centre at infinity).  ``c`` is the mean of the two focal lengths of K; its skew is dropped.
    """
    points, uv = np.asarray(points, dtype=float), np.asarray(uv, dtype=float)
    n = len(points)
    if n < 6:
        return None
    tx, tu = _normalisation(points), _normalisation(uv)
    xh = np.column_stack([points, np.ones(n)]) @ tx.T
    uh = np.column_stack([uv, np.ones(n)]) @ tu.T
    system = np.zeros((2 * n, 12))
    system[0::2, 0:4], system[0::2, 8:12] = xh, -uh[:, 0:1] * xh
    system[1::2, 4:8], system[1::2, 8:12] = xh, -uh[:, 1:2] * xh
    _, sv, vt = np.linalg.svd(system)
    if sv[-2] < DLT_DEGENERATE * sv[0]:
        return None
    camera = np.linalg.solve(tu, vt[-1].reshape(3, 4) @ tx)
    null = np.linalg.svd(camera)[2][-1]
    if abs(null[3]) < NEGLIGIBLE * np.linalg.norm(null):
        return None
    centre = null[:3] / null[3]
    # the sign that puts most points in front: λ (u, v, 1) = P X̃ with λ = depth > 0
    lam = np.column_stack([points, np.ones(n)]) @ camera[2]
    if np.sum(lam > 0) < n / 2:
        camera = -camera
    k, m = _rq(camera[:, :3])
    k = k / k[2, 2]
    # λ (u, v, 1)ᵀ = K M Δ with M's rows (r, w, f) (a left-handed triad: det M = −1); R = (r w −f)
    rotation = np.column_stack([m[0], m[1], -m[2]])
    if np.linalg.det(rotation) < 0:            # a mirrored fit: the nearest rotation keeps it a start
        u, _, vt2 = np.linalg.svd(rotation)
        rotation = u @ np.diag([1.0, 1.0, -1.0]) @ vt2
    return rotation, centre, (0.5 * (k[0, 0] + k[1, 1]), k[0, 2], k[1, 2])


def _rq(a):
    """A = K Q with K upper triangular of positive diagonal and Q orthogonal (via numpy's QR)."""
    flip = np.eye(3)[::-1]
    q, r = np.linalg.qr((flip @ a).T)
    k, m = flip @ r.T @ flip, flip @ q.T
    signs = np.diag(np.sign(np.diag(k)))
    return k @ signs, signs @ m


def three_point_poses(points, rays):
    """The poses (R, S) of a camera that sees three points along three unit rays (camera frame).

    Parameters
    ----------
    points : array_like (3, 3)
        World coordinates.
    rays : array_like (3, 3)
        Unit rays in the camera frame of R (x right, y up, z back: (u − u₀, v − v₀, −c)/‖·‖).

    Returns
    -------
    list of (rotation (3, 3), centre (3,)), up to four; empty for collinear points or coincident rays.
    """
    p, j = np.asarray(points, dtype=float), np.asarray(rays, dtype=float)
    a2, b2, c2 = (np.sum((p[1] - p[2]) ** 2), np.sum((p[0] - p[2]) ** 2), np.sum((p[0] - p[1]) ** 2))
    ca, cb, cg = j[1] @ j[2], j[0] @ j[2], j[0] @ j[1]
    if min(a2, b2, c2) < NEGLIGIBLE * max(a2, b2, c2) or max(abs(ca), abs(cb), abs(cg)) > 1 - NEGLIGIBLE:
        return []
    # s₂ = u s₁, s₃ = v s₁ (s_i the distances to the points); the quartic in v (Haralick et al. 1994, eq. 9)
    e, f = (a2 - c2) / b2, (a2 + c2) / b2
    coefficients = [
        (e - 1) ** 2 - 4 * c2 / b2 * ca ** 2,
        4 * (e * (1 - e) * cb - (1 - f) * ca * cg + 2 * c2 / b2 * ca ** 2 * cb),
        2 * (e ** 2 - 1 + 2 * e ** 2 * cb ** 2 + 2 * (b2 - c2) / b2 * ca ** 2
             - 4 * f * ca * cb * cg + 2 * (b2 - a2) / b2 * cg ** 2),
        4 * (-e * (1 + e) * cb + 2 * a2 / b2 * cg ** 2 * cb - (1 - f) * ca * cg),
        (1 + e) ** 2 - 4 * a2 / b2 * cg ** 2]
    poses = []
    for v in np.roots(coefficients):
        if abs(v.imag) > 1e-6 * max(1.0, abs(v.real)) or v.real <= 0:
            continue
        v = v.real
        denominator = 2 * (cg - v * ca)
        if abs(denominator) < NEGLIGIBLE:
            continue
        u = ((-1 + e) * v ** 2 - 2 * e * cb * v + 1 + e) / denominator
        s1 = np.sqrt(b2 / (1 + v ** 2 - 2 * v * cb)) if 1 + v ** 2 - 2 * v * cb > 0 else np.nan
        s = _polish(np.array([s1, u * s1, v * s1]), (a2, b2, c2), (ca, cb, cg))
        if s is None or np.any(s <= 0):
            continue
        poses.append(_absolute_orientation(s[:, None] * j, p))
    return poses


def _polish(s, squares, cosines):
    """Newton's method on s_j² + s_k² − 2 s_j s_k cos θ_jk = d_jk² (pairs (1,2), (0,2), (0,1))."""
    if not np.all(np.isfinite(s)):
        return None
    pairs = ((1, 2), (0, 2), (0, 1))
    for _ in range(POLISH_STEPS):
        g = np.array([s[j] ** 2 + s[k] ** 2 - 2 * s[j] * s[k] * c - d
                      for (j, k), c, d in zip(pairs, cosines, squares)])
        jac = np.zeros((3, 3))
        for row, ((j, k), c) in enumerate(zip(pairs, cosines)):
            jac[row, j], jac[row, k] = 2 * s[j] - 2 * s[k] * c, 2 * s[k] - 2 * s[j] * c
        try:
            s = s - np.linalg.solve(jac, g)
        except np.linalg.LinAlgError:
            break
    return s


def _absolute_orientation(camera_points, world_points):
    """(R, S) with world = S + R camera, R a rotation, least squares (Arun et al. 1987)."""
    cc, cw = camera_points.mean(axis=0), world_points.mean(axis=0)
    h = (camera_points - cc).T @ (world_points - cw)
    u, _, vt = np.linalg.svd(h)
    d = np.sign(np.linalg.det(vt.T @ u.T))
    rotation = vt.T @ np.diag([1.0, 1.0, d]) @ u.T
    return rotation, cw - rotation @ cc


def best_pose(points, uv, interior, triples=None):
    """The three-point pose that all points agree with best: (rotation, centre, behind, rms error) or None.

    Each triple of points (all of them, or those given) gives up to four poses; each is scored by the
    points behind the camera, then by the rms reprojection error of all the points.
    """
    points, uv = np.asarray(points, dtype=float), np.asarray(uv, dtype=float)
    c, u0, v0 = interior
    rays = np.column_stack([uv[:, 0] - u0, uv[:, 1] - v0, -c * np.ones(len(uv))])
    rays /= np.linalg.norm(rays, axis=1)[:, None]
    best = None
    for triple in triples if triples is not None else itertools.combinations(range(len(points)), 3):
        idx = list(triple)
        for rotation, centre in three_point_poses(points[idx], rays[idx]):
            score = pose_score(rotation, centre, interior, points, uv)
            if best is None or score < best[2:]:
                best = (rotation, centre, *score)
    return best
