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

__all__ = ["depths", "project", "pose_score", "pose_scores", "dlt_frame", "three_point_poses",
           "three_point_pose_stack", "best_pose"]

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
    behind, error = pose_scores(np.asarray(rotation, dtype=float)[None], np.asarray(centre, dtype=float)[None],
                                interior, points, uv)
    return int(behind[0]), float(error[0])


def pose_scores(rotations, centres, interior, points, uv):
    """:func:`pose_score` of P poses (P, 3, 3), (P, 3) at once: (behind (P,), rms error (P,))."""
    c, u0, v0 = interior
    q = (np.asarray(points, dtype=float)[None] - centres[:, None, :]) @ rotations      # rows: Rᵀ Δ
    with np.errstate(divide="ignore", invalid="ignore"):
        du, dv = u0 - c * q[..., 0] / q[..., 2] - uv[:, 0], v0 - c * q[..., 1] / q[..., 2] - uv[:, 1]
        error = np.sqrt(np.mean(du ** 2 + dv ** 2, axis=1))
    return np.sum(~(-q[..., 2] > 0), axis=1), np.where(np.isfinite(error), error, np.inf)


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
    (The stack of one of :func:`three_point_pose_stack`.)
    """
    rotations, centres, valid = three_point_pose_stack(np.asarray(points, dtype=float)[None],
                                                       np.asarray(rays, dtype=float)[None])
    return [(rotations[0, k], centres[0, k]) for k in np.flatnonzero(valid[0])]


def _quartic_roots(coefficients):
    """The four complex roots (T, 4) of quartics (T, 5), highest power first, as :func:`numpy.roots` finds
    them (the eigenvalues of the same companion matrix); a quartic whose first or last coefficient is 0 goes
    through numpy.roots itself (its roots after the finite ones: NaN)."""
    t = len(coefficients)
    roots = np.full((t, 4), np.nan, dtype=complex)
    regular = (coefficients[:, 0] != 0) & (coefficients[:, 4] != 0) & np.all(np.isfinite(coefficients), axis=1)
    if np.any(regular):
        companion = np.zeros((int(regular.sum()), 4, 4))
        companion[:, 0, :] = -coefficients[regular, 1:] / coefficients[regular, :1]
        companion[:, 1, 0] = companion[:, 2, 1] = companion[:, 3, 2] = 1.0
        roots[regular] = np.linalg.eigvals(companion)
    for i in np.flatnonzero(~regular):
        found = np.roots(coefficients[i]) if np.all(np.isfinite(coefficients[i])) else np.array([])
        roots[i, :len(found)] = found
    return roots


def three_point_pose_stack(points, rays):
    """Grunert's three-point resection of T triples at once: up to four poses each.

    Parameters
    ----------
    points : ndarray (T, 3, 3)
        World coordinates of each triple's points.
    rays : ndarray (T, 3, 3)
        Their unit rays in the camera frame (see :func:`three_point_poses`).

    Returns
    -------
    rotations (T, 4, 3, 3), centres (T, 4, 3), valid (T, 4)
        The k-th root of triple t gives a pose where ``valid[t, k]``; the roots in :func:`numpy.roots`'
        order.  A triple of collinear points or coincident rays has none.
    """
    p, j = points, rays
    t = len(p)
    a2, b2, c2 = (np.sum((p[:, 1] - p[:, 2]) ** 2, axis=1), np.sum((p[:, 0] - p[:, 2]) ** 2, axis=1),
                  np.sum((p[:, 0] - p[:, 1]) ** 2, axis=1))
    ca, cb, cg = (np.sum(j[:, 1] * j[:, 2], axis=1), np.sum(j[:, 0] * j[:, 2], axis=1),
                  np.sum(j[:, 0] * j[:, 1], axis=1))
    sides, cosines = np.column_stack([a2, b2, c2]), np.column_stack([ca, cb, cg])
    usable = ((sides.min(axis=1) >= NEGLIGIBLE * sides.max(axis=1))
              & (np.abs(cosines).max(axis=1) <= 1 - NEGLIGIBLE))
    b2 = np.where(usable, b2, 1.0)
    # s₂ = u s₁, s₃ = v s₁ (s_i the distances to the points); the quartic in v (Haralick et al. 1994, eq. 9)
    e, f = (a2 - c2) / b2, (a2 + c2) / b2
    coefficients = np.column_stack([
        (e - 1) ** 2 - 4 * c2 / b2 * ca ** 2,
        4 * (e * (1 - e) * cb - (1 - f) * ca * cg + 2 * c2 / b2 * ca ** 2 * cb),
        2 * (e ** 2 - 1 + 2 * e ** 2 * cb ** 2 + 2 * (b2 - c2) / b2 * ca ** 2
             - 4 * f * ca * cb * cg + 2 * (b2 - a2) / b2 * cg ** 2),
        4 * (-e * (1 + e) * cb + 2 * a2 / b2 * cg ** 2 * cb - (1 - f) * ca * cg),
        (1 + e) ** 2 - 4 * a2 / b2 * cg ** 2])
    roots = np.full((t, 4), np.nan, dtype=complex)
    roots[usable] = _quartic_roots(coefficients[usable])
    with np.errstate(invalid="ignore", divide="ignore"):
        v = roots.real
        real = (np.abs(roots.imag) <= 1e-6 * np.maximum(1.0, np.abs(v))) & (v > 0)
        denominator = 2 * (cg[:, None] - v * ca[:, None])
        real &= np.abs(denominator) >= NEGLIGIBLE
        u = (((-1 + e[:, None]) * v ** 2 - 2 * e[:, None] * cb[:, None] * v + 1 + e[:, None])
             / np.where(real, denominator, 1.0))
        q = 1 + v ** 2 - 2 * v * cb[:, None]
        s1 = np.where(q > 0, np.sqrt(b2[:, None] / np.where(q > 0, q, 1.0)), np.nan)
    triple, root = np.nonzero(real)
    s = _polish(np.column_stack([s1[triple, root], u[triple, root] * s1[triple, root], v[triple, root]
                                 * s1[triple, root]]), sides[triple], cosines[triple])
    good = np.all(np.isfinite(s), axis=1) & np.all(s > 0, axis=1)
    triple, root, s = triple[good], root[good], s[good]
    rotations, centres = np.full((t, 4, 3, 3), np.nan), np.full((t, 4, 3), np.nan)
    valid = np.zeros((t, 4), dtype=bool)
    rotations[triple, root], centres[triple, root] = _absolute_orientation(s[:, :, None] * j[triple], p[triple])
    valid[triple, root] = True
    return rotations, centres, valid


#: The pairs (j, k) of the three distance equations s_j² + s_k² − 2 s_j s_k cos θ_jk = d_jk².
PAIRS = ((1, 2), (0, 2), (0, 1))


def _polish(s, squares, cosines):
    """Newton's method on s_j² + s_k² − 2 s_j s_k cos θ_jk = d_jk² (pairs :data:`PAIRS`), K rows (K, 3) at once.

    A row whose start is not finite is returned as NaN; a row whose Jacobian is exactly singular keeps the
    distances of its last step."""
    s = np.where(np.all(np.isfinite(s), axis=1)[:, None], s, np.nan)
    active = np.all(np.isfinite(s), axis=1)
    rows = np.arange(len(s))
    for _ in range(POLISH_STEPS):
        g = np.column_stack([s[:, j] ** 2 + s[:, k] ** 2 - 2 * s[:, j] * s[:, k] * cosines[:, i] - squares[:, i]
                             for i, (j, k) in enumerate(PAIRS)])
        jac = np.zeros((len(s), 3, 3))
        for i, (j, k) in enumerate(PAIRS):
            jac[:, i, j], jac[:, i, k] = 2 * s[:, j] - 2 * s[:, k] * cosines[:, i], 2 * s[:, k] - 2 * s[:, j] * cosines[:, i]
        step = np.zeros_like(s)
        try:
            step[active] = np.linalg.solve(jac[active], g[active][:, :, None])[:, :, 0]
        except np.linalg.LinAlgError:          # a row exactly singular: stop that row, solve the others one by one
            for r in rows[active]:
                try:
                    step[r] = np.linalg.solve(jac[r], g[r])
                except np.linalg.LinAlgError:
                    active[r] = False
        s = np.where(active[:, None], s - step, s)
    return s


def _absolute_orientation(camera_points, world_points):
    """(R, S) with world = S + R camera, R a rotation, least squares (Arun et al. 1987), K pairs of point sets
    (K, m, 3) at once."""
    cc, cw = camera_points.mean(axis=1), world_points.mean(axis=1)
    h = np.swapaxes(camera_points - cc[:, None], 1, 2) @ (world_points - cw[:, None])
    u, _, vt = np.linalg.svd(h)
    v, ut = np.swapaxes(vt, 1, 2), np.swapaxes(u, 1, 2)
    d = np.sign(np.linalg.det(v @ ut))
    rotation = v * np.stack([np.ones_like(d), np.ones_like(d), d], axis=1)[:, None, :] @ ut
    return rotation, cw - np.einsum("kij,kj->ki", rotation, cc)


def best_pose(points, uv, interior, triples=None):
    """The three-point pose that all points agree with best: (rotation, centre, behind, rms error) or None.

    Each triple of points (all of them, or those given) gives up to four poses (:func:`three_point_pose_stack`,
    all triples at once); each is scored by the points behind the camera, then by the rms reprojection error
    of all the points (:func:`pose_score`); of equal scores the first (in the order of the triples, then of
    the roots) is taken.
    """
    points, uv = np.asarray(points, dtype=float), np.asarray(uv, dtype=float)
    c, u0, v0 = interior
    rays = np.column_stack([uv[:, 0] - u0, uv[:, 1] - v0, -c * np.ones(len(uv))])
    rays /= np.linalg.norm(rays, axis=1)[:, None]
    index = np.array(list(triples if triples is not None else itertools.combinations(range(len(points)), 3)),
                     dtype=int).reshape(-1, 3)
    if len(index) == 0:
        return None
    rotations, centres, valid = three_point_pose_stack(points[index], rays[index])
    rotations, centres = rotations[valid], centres[valid]
    if len(rotations) == 0:
        return None
    behind, error = pose_scores(rotations, centres, interior, points, uv)
    best = np.lexsort((np.arange(len(error)), error, behind))[0]
    return rotations[best], centres[best], int(behind[best]), float(error[best])
