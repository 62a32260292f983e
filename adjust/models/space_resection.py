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
  distance equations and turned into (R, S) by the absolute orientation of the
  two congruent triangles (their triads: Horn 1987).
"""

from __future__ import annotations

import itertools

import numpy as np

from .resection import NEGLIGIBLE

__all__ = ["depths", "project", "pose_score", "pose_scores", "dlt_frame", "dlt_frames", "three_point_poses",
           "three_point_pose_stack", "best_pose", "best_poses", "calibrated_starts", "unit_rays", "triads"]

#: The second-smallest singular value of the DLT system, relative to the largest, below which the points do
#: not determine P (coplanar points: a pencil of solutions).
DLT_DEGENERATE = 1e-8
#: Newton steps that polish each root of Grunert's quartic (quadratic convergence from a close root).
POLISH_STEPS = 3


def depths(rotation, centre, points):
    """f·(X − S) of each point (n,) [m]: positive in front of the camera; over stacks, R (..., 3, 3), S (..., 3),
    X (..., n, 3) → (..., n)."""
    delta = np.asarray(points, dtype=float) - np.asarray(centre, dtype=float)[..., None, :]
    return np.einsum("...ni,...i->...n", delta, -np.asarray(rotation, dtype=float)[..., :, 2])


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
    """:func:`pose_score` of P poses at once, over stacks of photos: rotations (..., P, 3, 3), centres (..., P, 3),
    interior (..., 3), points (..., n, 3), uv (..., n, 2); returns (behind (..., P), rms error (..., P))."""
    interior, points, uv = (np.asarray(x, dtype=float) for x in (interior, points, uv))
    c, u0, v0 = (interior[..., i, None, None] for i in range(3))
    q = (points[..., None, :, :] - centres[..., :, None, :]) @ rotations                 # rows: Rᵀ Δ
    with np.errstate(divide="ignore", invalid="ignore"):
        du = u0 - c * q[..., 0] / q[..., 2] - uv[..., None, :, 0]
        dv = v0 - c * q[..., 1] / q[..., 2] - uv[..., None, :, 1]
        error = np.sqrt(np.mean(du ** 2 + dv ** 2, axis=-1))
    return np.sum(~(-q[..., 2] > 0), axis=-1), np.where(np.isfinite(error), error, np.inf)


def _normalisation(x):
    """The similarities T (B, d + 1, d + 1) taking points x (B, n, d) to centroid 0 and rms distance √d (Hartley)."""
    centre = x.mean(axis=1)
    spread = np.sqrt(np.mean(np.sum((x - centre[:, None]) ** 2, axis=2), axis=1))
    scale = np.sqrt(x.shape[2]) / np.maximum(spread, NEGLIGIBLE)
    d = x.shape[2]
    t = np.zeros((len(x), d + 1, d + 1))
    t[:, np.arange(d), np.arange(d)] = scale[:, None]
    t[:, :-1, -1] = -scale[:, None] * centre
    t[:, -1, -1] = 1.0
    return t


def dlt_frame(points, uv):
    """Exterior and interior orientation of a frame photo from ≥ 6 points by the DLT.

    Returns
    -------
    (rotation (3, 3), centre (3,), interior (c, u₀, v₀)) or None
        None when the points do not determine the camera (fewer than six, all on one plane or line,
        the centre at infinity).  ``c`` is the mean of the two focal lengths of K; its skew is dropped.
        (The stack of one of :func:`dlt_frames`.)
    """
    rotation, centre, interior, found = dlt_frames(np.asarray(points, dtype=float)[None],
                                                   np.asarray(uv, dtype=float)[None])
    return (rotation[0], centre[0], tuple(float(x) for x in interior[0])) if found[0] else None


def dlt_frames(points, uv):
    """:func:`dlt_frame` of B photos of n points at once: points (B, n, 3), uv (B, n, 2).

    Returns rotation (B, 3, 3), centre (B, 3), interior (B, 3) and found (B,): False where the points do not
    determine the camera (the other values then NaN).
    """
    points, uv = np.asarray(points, dtype=float), np.asarray(uv, dtype=float)
    count, n = points.shape[:2]
    rotation, centre, interior = np.full((count, 3, 3), np.nan), np.full((count, 3), np.nan), np.full((count, 3), np.nan)
    found = np.zeros(count, dtype=bool)
    if n < 6 or count == 0:
        return rotation, centre, interior, found
    tx, tu = _normalisation(points), _normalisation(uv)
    ones = np.ones((count, n, 1))
    xh = np.concatenate([points, ones], axis=2) @ np.swapaxes(tx, 1, 2)
    uh = np.concatenate([uv, ones], axis=2) @ np.swapaxes(tu, 1, 2)
    system = np.zeros((count, 2 * n, 12))
    system[:, 0::2, 0:4], system[:, 0::2, 8:12] = xh, -uh[..., 0:1] * xh
    system[:, 1::2, 4:8], system[:, 1::2, 8:12] = xh, -uh[..., 1:2] * xh
    _, sv, vt = np.linalg.svd(system)
    regular = ~(sv[:, -2] < DLT_DEGENERATE * sv[:, 0])
    with np.errstate(invalid="ignore", divide="ignore"):
        camera = np.linalg.solve(tu, vt[:, -1].reshape(count, 3, 4) @ tx)
        null = np.linalg.svd(camera)[2][:, -1]
        regular &= ~(np.abs(null[:, 3]) < NEGLIGIBLE * np.linalg.norm(null, axis=1))
        centre_all = null[:, :3] / null[:, 3:4]
    # the sign that puts most points in front: λ (u, v, 1) = P X̃ with λ = depth > 0
    lam = np.einsum("bni,bi->bn", np.concatenate([points, ones], axis=2), camera[:, 2])
    camera = np.where((np.sum(lam > 0, axis=1) < n / 2)[:, None, None], -camera, camera)
    rows = np.flatnonzero(regular)
    if rows.size:
        k, m = _rq(camera[rows, :, :3])
        k = k / k[:, 2:3, 2:3]
        # λ (u, v, 1)ᵀ = K M Δ with M's rows (r, w, f) (a left-handed triad: det M = −1); R = (r w −f)
        fitted = np.stack([m[:, 0], m[:, 1], -m[:, 2]], axis=2)
        mirrored = np.linalg.det(fitted) < 0      # a mirrored fit: the nearest rotation keeps it a start
        if np.any(mirrored):
            u, _, vt2 = np.linalg.svd(fitted[mirrored])
            fitted[mirrored] = u @ np.diag([1.0, 1.0, -1.0]) @ vt2
        rotation[rows], centre[rows] = fitted, centre_all[rows]
        interior[rows] = np.column_stack([0.5 * (k[:, 0, 0] + k[:, 1, 1]), k[:, 0, 2], k[:, 1, 2]])
        found[rows] = True
    return rotation, centre, interior, found


def _rq(a):
    """A = K Q with K upper triangular of positive diagonal and Q orthogonal (via numpy's QR), of a stack
    (B, 3, 3)."""
    flip = np.eye(3)[::-1]
    q, r = np.linalg.qr(np.swapaxes(flip @ a, 1, 2))
    k, m = flip @ np.swapaxes(r, 1, 2) @ flip, flip @ np.swapaxes(q, 1, 2)
    signs = np.sign(np.diagonal(k, axis1=1, axis2=2))
    return k * signs[:, None, :], signs[:, :, None] * m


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
    list of (rotation (3, 3), centre (3,)), up to four; empty for coincident or collinear points or coincident
    rays.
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
        order.  A triple of coincident or collinear points, or of coincident rays, has none.
    """
    p, j = points, rays
    t = len(p)
    a2, b2, c2 = (np.sum((p[:, 1] - p[:, 2]) ** 2, axis=1), np.sum((p[:, 0] - p[:, 2]) ** 2, axis=1),
                  np.sum((p[:, 0] - p[:, 1]) ** 2, axis=1))
    ca, cb, cg = (np.sum(j[:, 1] * j[:, 2], axis=1), np.sum(j[:, 0] * j[:, 2], axis=1),
                  np.sum(j[:, 0] * j[:, 1], axis=1))
    sides, cosines = np.column_stack([a2, b2, c2]), np.column_stack([ca, cb, cg])
    usable = ((sides.min(axis=1) >= NEGLIGIBLE * sides.max(axis=1)) & (sides.max(axis=1) > 0)
              & (np.abs(cosines).max(axis=1) <= 1 - NEGLIGIBLE))          # coincident points: no triangle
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
    with np.errstate(invalid="ignore", divide="ignore"):
        rotation, centre = _absolute_orientation(s[:, :, None] * j[triple], p[triple])
    rotations[triple, root], centres[triple, root] = rotation, centre
    valid[triple, root] = np.all(np.isfinite(rotation), axis=(1, 2)) & np.all(np.isfinite(centre), axis=1)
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


def triads(points):
    """The right-handed orthonormal frames (K, 3, 3) of triangles (K, 3, 3): columns the first edge, the
    in-plane normal to it, the triangle's normal."""
    e1, e3 = points[:, 1] - points[:, 0], np.cross(points[:, 1] - points[:, 0], points[:, 2] - points[:, 0])
    e1 = e1 / np.linalg.norm(e1, axis=1)[:, None]
    e3 = e3 / np.linalg.norm(e3, axis=1)[:, None]
    return np.stack([e1, np.cross(e3, e1), e3], axis=2)


def _absolute_orientation(camera_points, world_points):
    """(R, S) with world = S + R camera of K pairs of congruent triangles (K, 3, 3) at once: R the rotation
    that takes one's triad to the other's (Horn 1987, §2; for three points whose distances agree, as the
    polished ones do, the least-squares rotation of Arun, Huang & Blostein 1987 is the same)."""
    rotation = triads(world_points) @ np.swapaxes(triads(camera_points), 1, 2)
    return rotation, world_points.mean(axis=1) - np.einsum("kij,kj->ki", rotation, camera_points.mean(axis=1))


def best_pose(points, uv, interior, triples=None):
    """The three-point pose that all points agree with best: (rotation, centre, behind, rms error) or None.

    Each triple of points (all of them, or those given) gives up to four poses (:func:`three_point_pose_stack`,
    all triples at once); each is scored by the points behind the camera, then by the rms reprojection error
    of all the points (:func:`pose_score`); of equal scores the first (in the order of the triples, then of
    the roots) is taken.  (The stack of one of :func:`best_poses`.)
    """
    points = np.asarray(points, dtype=float)
    if triples is None:
        triples = list(itertools.combinations(range(len(points)), 3))
    rotation, centre, behind, error = best_poses(points[None], np.asarray(uv, dtype=float)[None],
                                                 np.asarray(interior, dtype=float)[None], triples)
    return None if behind[0] < 0 else (rotation[0], centre[0], int(behind[0]), float(error[0]))


#: Poses × points scored per chunk of :func:`best_poses` (a bound on its memory: 8 bytes × 3 × this).
SCORE_CHUNK = 2_000_000


def unit_rays(uv, interior):
    """The unit rays (B, n, 3) of image points (B, n, 2) in the camera frame of interiors (B, 3) (c, u₀, v₀):
    (u − u₀, v − v₀, −c)/‖·‖."""
    count, n = uv.shape[:2]
    rays = np.concatenate([uv - interior[:, None, 1:], -interior[:, None, :1] * np.ones((count, n, 1))], axis=2)
    return rays / np.linalg.norm(rays, axis=2)[..., None]


def best_poses(points, uv, interior, triples):
    """:func:`best_pose` of B photos of n points at once, on the same triples (T, 3) of their points.

    Returns rotation (B, 3, 3), centre (B, 3), behind (B,) and error (B,); behind is −1 (and the rest NaN)
    for a photo no triple gives a pose.
    """
    points, uv, interior = (np.asarray(x, dtype=float) for x in (points, uv, interior))
    count, n = points.shape[:2]
    index = np.asarray(triples, dtype=int).reshape(-1, 3)
    rotation, centre = np.full((count, 3, 3), np.nan), np.full((count, 3), np.nan)
    behind, error = np.full(count, -1), np.full(count, np.nan)
    if len(index) == 0:
        return rotation, centre, behind, error
    rays = unit_rays(uv, interior)
    poses = 4 * len(index)
    step = max(1, SCORE_CHUNK // (poses * n))
    for first in range(0, count, step):
        rows = slice(first, min(count, first + step))
        b = rows.stop - rows.start
        rotations, centres, valid = three_point_pose_stack(points[rows][:, index].reshape(-1, 3, 3),
                                                           rays[rows][:, index].reshape(-1, 3, 3))
        rotations, centres, valid = (rotations.reshape(b, poses, 3, 3), centres.reshape(b, poses, 3),
                                     valid.reshape(b, poses))
        seen, score = pose_scores(rotations, centres, interior[rows], points[rows], uv[rows])
        seen = np.where(valid, seen, n + 1)              # no pose: after every pose, even one all behind
        best = np.lexsort((np.broadcast_to(np.arange(poses), seen.shape), score, seen), axis=-1)[:, 0]
        photo = np.arange(b)
        has = valid[photo, best]
        rotation[rows] = np.where(has[:, None, None], rotations[photo, best], np.nan)
        centre[rows] = np.where(has[:, None], centres[photo, best], np.nan)
        behind[rows] = np.where(has, seen[photo, best], -1)
        error[rows] = np.where(has, score[photo, best], np.nan)
    return rotation, centre, behind, error


def calibrated_starts(points, uv, interior, triples):
    """The closed-form pose of B calibrated photos (the start of :func:`adjust.location.frame_photos.closed_form_start`):
    of Grunert's consensus (:func:`best_poses`) and, from six points, the DLT's pose (:func:`dlt_frames`)
    scored at the known interior, the one with fewer points behind, then the smaller rms error (the consensus
    on a tie).

    Returns rotation (B, 3, 3), centre (B, 3), source (B,) — 0 none (NaN pose), 1 the three-point
    resection, 2 the DLT.
    """
    points, uv, interior = (np.asarray(x, dtype=float) for x in (points, uv, interior))
    rotation, centre, behind, error = best_poses(points, uv, interior, triples)
    source = np.where((behind >= 0) & np.isfinite(error), 1, 0)     # a consensus of no finite error is none
    dlt_rotation, dlt_centre, _, found = dlt_frames(points, uv)
    if np.any(found):
        seen, score = pose_scores(dlt_rotation[:, None], dlt_centre[:, None], interior, points, uv)
        seen, score = seen[:, 0], score[:, 0]
        better = found & np.isfinite(score) & ((source == 0) | (seen < behind) | ((seen == behind) & (score < error)))
        rotation[better], centre[better], source[better] = dlt_rotation[better], dlt_centre[better], 2
    return rotation, centre, source
