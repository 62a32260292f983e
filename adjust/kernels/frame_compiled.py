"""Calibrated frame photos in stacks, compiled: :mod:`adjust.kernels.frame` one problem at a time (numba).

The arithmetic of :mod:`adjust.kernels.frame` — the start rule of
:func:`~adjust.kernels.frame.frame_initial_values` (Grunert's resection of each
photo's triples, the widest in the image first, the first pose passing the start
rule), the reduced normal equations of :class:`~adjust.kernels.frame.FrameLinearization`
and the iteration of :func:`adjust.engine.backends.gauss_newton.iterate` — written out for
one problem and looped over the stack.  The formulas have one home each (the
tilted photo's :func:`adjust.models.tilted.image_terms`, the rotation vector of
:mod:`adjust.models.rotation`, Grunert's quartic and its polish in
:mod:`adjust.models.space_resection`, the rule's median and comparison in
:mod:`adjust.kernels.acceptance`); numba compiles none of their broadcasting, so
the scalar copies here are each paired with their home in :data:`COMPILED_HOMES`
and checked against it by ``tests/kernels/test_compiled.py``.  The line search, the
stopping rule and the relaxation are :mod:`adjust.engine.termination`'s own
functions, compiled.

A photo whose triples give no accepted pose (or a quartic whose first or last
coefficient is zero, which numpy.roots treats apart) is left to the numpy start
(``start_found`` False): the consensus of all triples against the DLT.
"""

from __future__ import annotations

import numpy as np

from adjust.engine import termination
from adjust.kernels.compiled import (at_cost_floor, equilibrated_inverse, finite_median_of, jit, relaxation,
                                     run_parts, step_accepted, termination_status)
from adjust.kernels import frame
from adjust.kernels.gauss_newton import BATCH_CONDITION_LIMIT
from adjust.kernels.search import subsets
from adjust.models.space_resection import unit_rays
from adjust.models.resection import NEGLIGIBLE
from adjust.models.rotation import SMALL_ANGLE
from adjust.models.space_resection import POLISH_STEPS

__all__ = ["frame_initial_values", "solve_frame_stack", "COMPILED_HOMES"]

#: Every compiled function of this module and its home (as :data:`adjust.kernels.compiled.COMPILED_HOMES`).
COMPILED_HOMES = {
    "_exp_rotation": "adjust.models.rotation:exp_rotation",
    "_right_jacobian": "adjust.models.rotation:right_jacobian",
    "_axes": "adjust.models.rotation:rotation_vector_axes",
    "_point_terms": "adjust.models.tilted:image_terms",
    "_three_point_poses": "adjust.models.space_resection:three_point_pose_stack",
    "_pose_accepted": "adjust.kernels.frame:pose_accepted",
    "_initial_kernel": "adjust.kernels.frame:frame_initial_values",
    "_linearize": "adjust.kernels.frame:FrameLinearization",
    "_cost": "adjust.kernels.frame:FrameModel.cost",
    "_step": "adjust.kernels.frame:FrameLinearization.step",
    "_predicted": "adjust.kernels.frame:FrameLinearization.predicted",
    "_in_sigma": "adjust.kernels.gauss_newton:step_in_sigma",
    "_solve3": "numpy:linalg.solve",
    "_triad": "adjust.models.space_resection:triads",
    "_workspace": "adjust.kernels.frame:FrameLinearization",
    "_mul3": "numpy:matmul",
    "_solve_kernel": "adjust.kernels.frame:solve_frame_stack",
}


# --------------------------------------------------------------------------- the rotation vector

@jit
def _exp_rotation(theta, out):
    """exp([θ]×) into ``out`` (3, 3): Rodrigues' formula, its series below SMALL_ANGLE."""
    x, y, z = theta[0], theta[1], theta[2]
    t2 = x * x + y * y + z * z
    if t2 < SMALL_ANGLE ** 2:
        a, b = 1 - t2 / 6, 0.5 - t2 / 24
    else:
        t = np.sqrt(t2)
        a, b = np.sin(t) / t, (1 - np.cos(t)) / t2
    k = ((0.0, -z, y), (z, 0.0, -x), (-y, x, 0.0))
    v = (x, y, z)
    for i in range(3):
        for j in range(3):      # [θ]×² = θθᵀ − |θ|² I
            out[i, j] = (1.0 if i == j else 0.0) + a * k[i][j] + b * (v[i] * v[j] - (t2 if i == j else 0.0))


@jit
def _right_jacobian(theta, out):
    """J_r(θ) into ``out`` (3, 3)."""
    x, y, z = theta[0], theta[1], theta[2]
    t2 = x * x + y * y + z * z
    if t2 < SMALL_ANGLE ** 2:
        a, b = 0.5 - t2 / 24, 1 / 6 - t2 / 120
    else:
        t = np.sqrt(t2)
        a, b = (1 - np.cos(t)) / t2, (t - np.sin(t)) / (t2 * t)
    k = ((0.0, -z, y), (z, 0.0, -x), (-y, x, 0.0))
    v = (x, y, z)
    for i in range(3):
        for j in range(3):      # [θ]×² = θθᵀ − |θ|² I
            out[i, j] = (1.0 if i == j else 0.0) - a * k[i][j] + b * (v[i] * v[j] - (t2 if i == j else 0.0))


@jit
def _axes(reference, theta, rotation, axes, d_axes, scratch):
    """R = R₀ exp([θ]×) into ``rotation``; (f, r, w) into ``axes`` (3, 3) rows; ∂(f, r, w)/∂θ_k into
    ``d_axes`` (3, 3, 3): [axis, k, component] (∂R/∂θ_k = R [J_r e_k]×)."""
    _exp_rotation(theta, scratch)
    _mul3(reference, scratch, rotation)
    _right_jacobian(theta, scratch)
    for i in range(3):
        axes[0, i], axes[1, i], axes[2, i] = -rotation[i, 2], rotation[i, 0], rotation[i, 1]
    for k in range(3):
        x, y, z = scratch[0, k], scratch[1, k], scratch[2, k]
        for i in range(3):               # row i of R [j_k]×: columns (r_i2 z − ... ) written out
            r0, r1, r2 = rotation[i, 0], rotation[i, 1], rotation[i, 2]
            d0, d1, d2 = r1 * z - r2 * y, -r0 * z + r2 * x, r0 * y - r1 * x
            d_axes[0, k, i], d_axes[1, k, i], d_axes[2, k, i] = -d2, d0, d1


# --------------------------------------------------------------------------- the tilted photo, k₁ = 0

@jit
def _point_terms(point, centre, axes, d_axes, c, u0, v0, curvature, uv, d_point, d_attitude, derivatives):
    """(u, v) of one landmark into ``uv`` (2,), and with ``derivatives`` ∂(u, v)/∂L (2, 3) and ∂(u, v)/∂θ
    (2, 3): the scalar copy of :func:`adjust.models.tilted.image_terms` without distortion.  Returns the
    depth a = f·Δ."""
    dx, dy = point[0] - centre[0], point[1] - centre[1]
    dz = point[2] - centre[2] - curvature * (dx * dx + dy * dy)
    a = dx * axes[0, 0] + dy * axes[0, 1] + dz * axes[0, 2]
    b = dx * axes[1, 0] + dy * axes[1, 1] + dz * axes[1, 2]
    e = dx * axes[2, 0] + dy * axes[2, 1] + dz * axes[2, 2]
    s, t = b / a, e / a
    uv[0], uv[1] = u0 + c * s, v0 + c * t
    if derivatives:
        a2 = a * a
        for m in range(3):
            ds = (axes[1, m] * a - b * axes[0, m]) / a2
            dt = (axes[2, m] * a - e * axes[0, m]) / a2
            d_point[0, m], d_point[1, m] = c * ds, c * dt
        for row in range(2):
            for m in range(2):
                d_point[row, m] -= 2 * curvature * d_point[row, 2] * (dx if m == 0 else dy)
        for k in range(3):
            da = dx * d_axes[0, k, 0] + dy * d_axes[0, k, 1] + dz * d_axes[0, k, 2]
            db = dx * d_axes[1, k, 0] + dy * d_axes[1, k, 1] + dz * d_axes[1, k, 2]
            de = dx * d_axes[2, k, 0] + dy * d_axes[2, k, 1] + dz * d_axes[2, k, 2]
            d_attitude[0, k] = c * (db * a - b * da) / a2
            d_attitude[1, k] = c * (de * a - e * da) / a2
    return a


# --------------------------------------------------------------------------- the start

@jit
def _solve3(m, r, out):
    """out = m⁻¹ r (3 × 3) by Gaussian elimination with partial pivoting; False when m is singular."""
    a = m.copy()
    x = r.copy()
    for col in range(3):
        pivot = col
        for row in range(col + 1, 3):
            if abs(a[row, col]) > abs(a[pivot, col]):
                pivot = row
        if a[pivot, col] == 0.0:
            return False
        if pivot != col:
            for j in range(3):
                a[col, j], a[pivot, j] = a[pivot, j], a[col, j]
            x[col], x[pivot] = x[pivot], x[col]
        for row in range(col + 1, 3):
            f = a[row, col] / a[col, col]
            for j in range(col, 3):
                a[row, j] -= f * a[col, j]
            x[row] -= f * x[col]
    for row in range(2, -1, -1):
        s = x[row]
        for j in range(row + 1, 3):
            s -= a[row, j] * out[j]
        out[row] = s / a[row, row]
    return True


@jit
def _triad(p0, p1, p2, out):
    """The right-handed orthonormal frame (columns) of a triangle; False when it has none (collinear)."""
    e1 = p1 - p0
    e3 = np.cross(e1, p2 - p0)
    n1, n3 = np.sqrt(np.sum(e1 * e1)), np.sqrt(np.sum(e3 * e3))
    if not (n1 > 0 and n3 > 0):
        return False
    e1, e3 = e1 / n1, e3 / n3
    e2 = np.cross(e3, e1)
    for i in range(3):
        out[i, 0], out[i, 1], out[i, 2] = e1[i], e2[i], e3[i]
    return True


@jit
def _three_point_poses(points, rays, rotations, centres):
    """Grunert's poses of one triple (points, rays (3, 3)) into rotations (4, 3, 3), centres (4, 3), as
    :func:`adjust.models.space_resection.three_point_pose_stack`; returns (valid (4,) bool, regular): regular
    False when the quartic's first or last coefficient is 0 (numpy.roots' other path: the numpy start's)."""
    valid = np.zeros(4, dtype=np.bool_)
    p, j = points, rays
    a2 = np.sum((p[1] - p[2]) ** 2)
    b2 = np.sum((p[0] - p[2]) ** 2)
    c2 = np.sum((p[0] - p[1]) ** 2)
    ca, cb, cg = np.sum(j[1] * j[2]), np.sum(j[0] * j[2]), np.sum(j[0] * j[1])
    if (min(a2, b2, c2) < NEGLIGIBLE * max(a2, b2, c2) or not max(a2, b2, c2) > 0
            or max(abs(ca), abs(cb), abs(cg)) > 1 - NEGLIGIBLE):
        return valid, True
    e, f = (a2 - c2) / b2, (a2 + c2) / b2
    q0 = (e - 1) ** 2 - 4 * c2 / b2 * ca ** 2
    q1 = 4 * (e * (1 - e) * cb - (1 - f) * ca * cg + 2 * c2 / b2 * ca ** 2 * cb)
    q2 = 2 * (e ** 2 - 1 + 2 * e ** 2 * cb ** 2 + 2 * (b2 - c2) / b2 * ca ** 2
              - 4 * f * ca * cb * cg + 2 * (b2 - a2) / b2 * cg ** 2)
    q3 = 4 * (-e * (1 + e) * cb + 2 * a2 / b2 * cg ** 2 * cb - (1 - f) * ca * cg)
    q4 = (1 + e) ** 2 - 4 * a2 / b2 * cg ** 2
    if q0 == 0.0 or q4 == 0.0 or not np.isfinite(q0 + q1 + q2 + q3 + q4):
        return valid, False
    companion = np.zeros((4, 4))
    companion[0, 0], companion[0, 1], companion[0, 2], companion[0, 3] = -q1 / q0, -q2 / q0, -q3 / q0, -q4 / q0
    companion[1, 0] = companion[2, 1] = companion[3, 2] = 1.0
    roots = np.linalg.eigvals(companion.astype(np.complex128))
    squares, cosines = np.array([a2, b2, c2]), np.array([ca, cb, cg])
    pairs = ((1, 2), (0, 2), (0, 1))
    s, g, jac, step = np.empty(3), np.empty(3), np.empty((3, 3)), np.empty(3)
    camera, world = np.empty((3, 3)), np.empty((3, 3))
    for root in range(4):
        v, imag = roots[root].real, roots[root].imag
        if not (abs(imag) <= 1e-6 * max(1.0, abs(v)) and v > 0):
            continue
        denominator = 2 * (cg - v * ca)
        if not abs(denominator) >= NEGLIGIBLE:
            continue
        u = ((-1 + e) * v ** 2 - 2 * e * cb * v + 1 + e) / denominator
        q = 1 + v ** 2 - 2 * v * cb
        s1 = np.sqrt(b2 / q) if q > 0 else np.nan
        s[0], s[1], s[2] = s1, u * s1, v * s1
        if not np.all(np.isfinite(s)):
            continue
        for _ in range(POLISH_STEPS):                  # Newton on the three distance equations
            for i in range(3):
                a, b = pairs[i]
                g[i] = s[a] ** 2 + s[b] ** 2 - 2 * s[a] * s[b] * cosines[i] - squares[i]
                jac[i, 0] = jac[i, 1] = jac[i, 2] = 0.0
                jac[i, a], jac[i, b] = 2 * s[a] - 2 * s[b] * cosines[i], 2 * s[b] - 2 * s[a] * cosines[i]
            if not _solve3(jac, g, step):
                break
            s -= step
        if not (np.all(np.isfinite(s)) and np.all(s > 0)):
            continue
        cam = s.reshape(3, 1) * j
        if not (_triad(cam[0], cam[1], cam[2], camera) and _triad(p[0], p[1], p[2], world)):
            continue
        rotation = world @ camera.T
        cc = (cam[0] + cam[1] + cam[2]) / 3
        cw = (p[0] + p[1] + p[2]) / 3
        rotations[root] = rotation
        centres[root] = cw - rotation @ cc
        valid[root] = np.all(np.isfinite(rotation)) and np.all(np.isfinite(centres[root]))
    return valid, True


@jit
def _pose_accepted(rotation, centre, uv, uv_covariance, points, point_covariance, c, u0, v0, curvature, mapped,
                   triple, limit, errors, variances, work, design):
    """(accepted, rms) of one pose (:func:`adjust.kernels.frame.pose_accepted`): none behind and the median
    ‖(u, v) − (û, v̂)‖ over the points not in ``triple`` (3,) within √ of their median of
    σ_u² + σ_v² + tr(G Σ Gᵀ) + tr(A Q₃ Aᵀ), Q₃ the pose's covariance from its three points (its equilibrated
    condition below ``limit``); the rms error over all the points (inf if not finite).  ``design`` (n, 2, 6)
    is scratch."""
    n = points.shape[0]
    axes, d_axes, r, scratch = np.empty((3, 3)), np.empty((3, 3, 3)), np.empty((3, 3)), np.empty((3, 3))
    _axes(rotation, np.zeros(3), r, axes, d_axes, scratch)
    predicted, g, d_attitude = np.empty(2), np.empty((2, 3)), np.empty((2, 3))
    normal, q, m6 = np.zeros((6, 6)), np.empty((6, 6)), np.empty((6, 6))
    behind, total = 0, 0.0
    for i in range(n):
        depth = _point_terms(points[i], centre, axes, d_axes, c, u0, v0, curvature, predicted, g, d_attitude, True)
        if not depth > 0:
            behind += 1
        e2 = (uv[i, 0] - predicted[0]) ** 2 + (uv[i, 1] - predicted[1]) ** 2
        total += e2
        gs = g @ point_covariance[i]
        mapped_i = gs @ g.T                                    # G Σ Gᵀ
        for row in range(2):
            for m in range(3):
                design[i, row, m], design[i, row, 3 + m] = -g[row, m], d_attitude[row, m]
        own = i == triple[0] or i == triple[1] or i == triple[2]
        if own:                                                # a point the pose was computed from: in N₃
            cm = uv_covariance[i] + mapped_i
            det = cm[0, 0] * cm[1, 1] - cm[0, 1] * cm[1, 0]
            k = np.array([[cm[1, 1], -cm[0, 1]], [-cm[1, 0], cm[0, 0]]]) / det
            normal += design[i].T @ (k @ design[i])
            errors[i] = variances[i] = np.nan
            continue
        errors[i] = np.sqrt(e2)
        variances[i] = uv_covariance[i, 0, 0] + uv_covariance[i, 1, 1] + (mapped_i[0, 0] + mapped_i[1, 1] if mapped
                                                                          else 0.0)
    rms = np.sqrt(total / n)
    rms = rms if np.isfinite(rms) else np.inf
    if behind or not (np.isfinite(centre[0]) and np.isfinite(centre[1]) and np.isfinite(centre[2])):
        return False, rms
    condition = equilibrated_inverse(normal, 6, q, m6, np.empty((6, 6)), np.zeros((6, 6)), np.zeros((6, 6)),
                                      np.empty(6))
    if not condition < limit:
        return False, rms
    for i in range(n):                                         # the pose's uncertainty at each check point
        if np.isnan(variances[i]):
            continue
        dq = design[i] @ q
        variances[i] += np.sum(dq * design[i])
    error = finite_median_of(errors, n, work)
    expected = np.sqrt(finite_median_of(variances, n, work))
    return error <= expected, rms


@jit
def _initial_kernel(curvature, limit, uv, uv_covariance, points, point_covariance, interior, order, rotation, centre,
                    found):
    """The start of each photo: Grunert's poses of its triples in ``order`` (B, T, 3), of the first triple with
    a pose that passes the start rule (:func:`_pose_accepted`) the passing one of least rms error, into
    rotation, centre; ``found`` False where none does (or a quartic takes numpy.roots' other path): the numpy
    start takes those rows."""
    count, n = points.shape[:2]
    rotations, centres = np.empty((4, 3, 3)), np.empty((4, 3))
    rays, tp, tr = np.empty((n, 3)), np.empty((3, 3)), np.empty((3, 3))
    errors, variances, work, design = np.empty(n), np.empty(n), np.empty(n), np.empty((n, 2, 6))
    for b in range(count):
        c, u0, v0 = interior[b, 0], interior[b, 1], interior[b, 2]
        mapped = np.any(point_covariance[b] != 0)
        for i in range(n):
            x, y, z = uv[b, i, 0] - u0, uv[b, i, 1] - v0, -c
            norm = np.sqrt(x * x + y * y + z * z)
            rays[i, 0], rays[i, 1], rays[i, 2] = x / norm, y / norm, z / norm
        found[b] = False
        for t in range(order.shape[1]):
            for m in range(3):
                tp[m] = points[b, order[b, t, m]]
                tr[m] = rays[order[b, t, m]]
            valid, regular = _three_point_poses(tp, tr, rotations, centres)
            if not regular:
                break                                  # numpy.roots' other path: the numpy start's
            best = np.inf
            for root in range(4):                      # of the triple's passing poses, the least rms error
                if not valid[root]:
                    continue
                ok, rms = _pose_accepted(rotations[root], centres[root], uv[b], uv_covariance[b], points[b],
                                         point_covariance[b], c, u0, v0, curvature, mapped, order[b, t], limit,
                                         errors, variances, work, design)
                if ok and (not found[b] or rms < best):
                    rotation[b], centre[b], found[b], best = rotations[root], centres[root], True, rms
            if found[b]:
                break


def frame_initial_values(uv, uv_covariance, points, point_covariance, interior, curvature=0.0, threads=1):
    """:func:`adjust.kernels.frame.frame_initial_values`, compiled: (R₀ (B, 3, 3), S₀ (B, 3), source (B,)).

    The search over each photo's triples (:func:`adjust.kernels.frame.triple_order`) runs here; a photo it
    does not start (no pose passes, fewer than :data:`~adjust.kernels.frame.MIN_CHECKS` check points, or a
    quartic on numpy.roots' other path) is started by the numpy rule itself.
    """
    count, n = np.shape(points)[:2]
    rotation, centre = np.full((count, 3, 3), np.nan), np.full((count, 3), np.nan)
    found = np.zeros(count, dtype=np.bool_)
    if n - 3 >= frame.MIN_CHECKS:
        order = frame.triple_order(unit_rays(np.asarray(uv, dtype=float), np.asarray(interior, dtype=float)),
                                   np.asarray(subsets(n, 3), dtype=int))
        rows = [np.ascontiguousarray(a, dtype=float) for a in (uv, uv_covariance, points, point_covariance, interior)]
        run_parts(_initial_kernel, (float(curvature), BATCH_CONDITION_LIMIT),
                  rows + [np.ascontiguousarray(order, dtype=np.int64), rotation, centre, found], threads)
    source = np.where(found, 1, 0)
    rest = np.flatnonzero(~found)
    if rest.size:
        rotation[rest], centre[rest], source[rest] = frame.frame_initial_values(
            *(np.asarray(a, dtype=float)[rest] for a in (uv, uv_covariance, points, point_covariance, interior)),
            curvature)
    return rotation, centre, source


# --------------------------------------------------------------------------- Gauss-Newton

@jit
def _mul3(a, b, out):
    """out = a b of 3 × 3 matrices (loops: BLAS for a 3 × 3 product costs more than the product)."""
    for i in range(3):
        for j in range(3):
            out[i, j] = a[i, 0] * b[0, j] + a[i, 1] * b[1, j] + a[i, 2] * b[2, j]


@jit
def _linearize(uv, uv_covariance, prior, point_covariance, interior, reference, core, points, curvature, w):
    """The reduced normal equations at (S, θ, L) into the workspace ``w``; returns the condition of the
    equilibrated N (:class:`adjust.kernels.frame.FrameLinearization`)."""
    n = points.shape[0]
    design, g, sigma_gt, k_matrix, k_design = w[0], w[1], w[2], w[3], w[4]
    k_reduced, e_uv, e_l, z = w[5], w[6], w[7], w[8]
    normal, q_core, gradient = w[9], w[10], w[11]
    rotation, axes, d_axes, scratch = w[12], w[13], w[14], w[15]
    scaled, inverse, chol, inv = w[16], w[17], w[18], w[19]
    _axes(reference, core[3:], rotation, axes, d_axes, scratch)
    c, u0, v0 = interior[0], interior[1], interior[2]
    predicted, d_point, d_attitude = np.empty(2), np.empty((2, 3)), np.empty((2, 3))
    for p in range(6):
        gradient[p] = 0.0
        for q in range(6):
            normal[p, q] = 0.0
    for i in range(n):
        _point_terms(points[i], core[:3], axes, d_axes, c, u0, v0, curvature, predicted, d_point, d_attitude, True)
        for m in range(3):
            e_l[i, m] = prior[i, m] - points[i, m]
        reduced0, reduced1 = uv[i, 0] - predicted[0], uv[i, 1] - predicted[1]
        e_uv[i, 0], e_uv[i, 1] = reduced0, reduced1
        for row in range(2):
            for m in range(3):
                g[i, row, m] = d_point[row, m]
                design[i, row, m], design[i, row, 3 + m] = -d_point[row, m], d_attitude[row, m]
        for m in range(3):                                     # Σ_i G_iᵀ
            for row in range(2):
                sigma_gt[i, m, row] = (point_covariance[i, m, 0] * g[i, row, 0] + point_covariance[i, m, 1]
                                       * g[i, row, 1] + point_covariance[i, m, 2] * g[i, row, 2])
        for m in range(3):
            reduced0 -= g[i, 0, m] * e_l[i, m]
            reduced1 -= g[i, 1, m] * e_l[i, m]
        c00 = uv_covariance[i, 0, 0] + g[i, 0, 0] * sigma_gt[i, 0, 0] + g[i, 0, 1] * sigma_gt[i, 1, 0] + g[i, 0, 2] * sigma_gt[i, 2, 0]
        c01 = uv_covariance[i, 0, 1] + g[i, 0, 0] * sigma_gt[i, 0, 1] + g[i, 0, 1] * sigma_gt[i, 1, 1] + g[i, 0, 2] * sigma_gt[i, 2, 1]
        c10 = uv_covariance[i, 1, 0] + g[i, 1, 0] * sigma_gt[i, 0, 0] + g[i, 1, 1] * sigma_gt[i, 1, 0] + g[i, 1, 2] * sigma_gt[i, 2, 0]
        c11 = uv_covariance[i, 1, 1] + g[i, 1, 0] * sigma_gt[i, 0, 1] + g[i, 1, 1] * sigma_gt[i, 1, 1] + g[i, 1, 2] * sigma_gt[i, 2, 1]
        det = c00 * c11 - c01 * c10
        k00, k01, k10, k11 = c11 / det, -c01 / det, -c10 / det, c00 / det
        k_matrix[i, 0, 0], k_matrix[i, 0, 1], k_matrix[i, 1, 0], k_matrix[i, 1, 1] = k00, k01, k10, k11
        k_reduced[i, 0], k_reduced[i, 1] = k00 * reduced0 + k01 * reduced1, k10 * reduced0 + k11 * reduced1
        for p in range(6):
            k_design[i, 0, p] = k00 * design[i, 0, p] + k01 * design[i, 1, p]
            k_design[i, 1, p] = k10 * design[i, 0, p] + k11 * design[i, 1, p]
        for p in range(6):
            gradient[p] += design[i, 0, p] * k_reduced[i, 0] + design[i, 1, p] * k_reduced[i, 1]
            for q in range(p + 1):
                normal[p, q] += design[i, 0, p] * k_design[i, 0, q] + design[i, 1, p] * k_design[i, 1, q]
    for p in range(6):
        for q in range(p):
            normal[q, p] = normal[p, q]
    condition = equilibrated_inverse(normal, 6, q_core, scaled, inverse, chol, inv, w[20])
    kaq = w[21]
    for i in range(n):                                         # Z_i = K_i − K_i A_i Q A_iᵀ K_i
        for row in range(2):
            for q in range(6):
                t = 0.0
                for p in range(6):
                    t += k_design[i, row, p] * q_core[p, q]
                kaq[row, q] = t
        for row in range(2):
            for col in range(2):
                t = 0.0
                for q in range(6):
                    t += kaq[row, q] * k_design[i, col, q]
                z[i, row, col] = k_matrix[i, row, col] - t
    return condition


@jit
def _cost(uv, uv_weight, prior, point_weight, interior, reference, core, points, curvature, w):
    """Σ e_iᵀ Σ_uv,i⁻¹ e_i + Σ ε_iᵀ Σ_i⁺ ε_i at (S, θ, L) (:meth:`adjust.kernels.frame.FrameModel.cost`)."""
    n = points.shape[0]
    rotation, axes, d_axes, scratch = w[12], w[13], w[14], w[15]
    _exp_rotation(core[3:], scratch)
    _mul3(reference, scratch, rotation)
    for i in range(3):
        axes[0, i], axes[1, i], axes[2, i] = -rotation[i, 2], rotation[i, 0], rotation[i, 1]
    predicted, unused = w[22], w[23]
    total = 0.0
    for i in range(n):
        _point_terms(points[i], core[:3], axes, d_axes, interior[0], interior[1], interior[2], curvature, predicted,
                     unused, unused, False)
        e0, e1 = uv[i, 0] - predicted[0], uv[i, 1] - predicted[1]
        wi = uv_weight[i]
        total += wi[0, 0] * e0 * e0 + (wi[0, 1] + wi[1, 0]) * e0 * e1 + wi[1, 1] * e1 * e1
        for a in range(3):
            ea = prior[i, a] - points[i, a]
            for b in range(3):
                total += ea * point_weight[i, a, b] * (prior[i, b] - points[i, b])
    return total


@jit
def _step(point_covariance, w, step, d_points, core_sd, point_sd):
    """δp, δL, σ of the core unknowns and of the landmarks' coordinates from the last linearisation
    (:meth:`adjust.kernels.frame.FrameLinearization.step`)."""
    sigma_gt, k_design, k_reduced, e_l, z = w[2], w[4], w[5], w[7], w[8]
    q_core, gradient = w[10], w[11]
    n = e_l.shape[0]
    for p in range(6):
        t = 0.0
        for q in range(6):
            t += q_core[p, q] * gradient[q]
        step[p] = t
        core_sd[p] = np.sqrt(q_core[p, p])
    for i in range(n):
        m0, m1 = k_reduced[i, 0], k_reduced[i, 1]
        for p in range(6):
            m0 -= k_design[i, 0, p] * step[p]
            m1 -= k_design[i, 1, p] * step[p]
        for m in range(3):
            d_points[i, m] = e_l[i, m] + sigma_gt[i, m, 0] * m0 + sigma_gt[i, m, 1] * m1
            # Q_LL,i[m, m] = Σ_i[m, m] − (Σ_i G_iᵀ Z_i G_i Σ_i)[m, m]
            zs0 = z[i, 0, 0] * sigma_gt[i, m, 0] + z[i, 0, 1] * sigma_gt[i, m, 1]
            zs1 = z[i, 1, 0] * sigma_gt[i, m, 0] + z[i, 1, 1] * sigma_gt[i, m, 1]
            point_sd[i, m] = np.sqrt(point_covariance[i, m, m] - (sigma_gt[i, m, 0] * zs0 + sigma_gt[i, m, 1] * zs1))


@jit
def _predicted(w, uv_weight, point_weight, step, d_points):
    """‖Ã δ‖² (:meth:`adjust.kernels.frame.FrameLinearization.predicted`)."""
    design, g = w[0], w[1]
    total = 0.0
    for i in range(d_points.shape[0]):
        ch0, ch1 = 0.0, 0.0
        for p in range(6):
            ch0 += design[i, 0, p] * step[p]
            ch1 += design[i, 1, p] * step[p]
        for m in range(3):
            ch0 += g[i, 0, m] * d_points[i, m]
            ch1 += g[i, 1, m] * d_points[i, m]
        wi = uv_weight[i]
        total += wi[0, 0] * ch0 * ch0 + (wi[0, 1] + wi[1, 0]) * ch0 * ch1 + wi[1, 1] * ch1 * ch1
        for a in range(3):
            for b in range(3):
                total += d_points[i, a] * point_weight[i, a, b] * d_points[i, b]
    return total


@jit
def _in_sigma(core, points, core_sd, point_sd, stochastic):
    """max |δ|/σ over the core unknowns and the stochastic landmark coordinates, NaN kept
    (:func:`adjust.kernels.gauss_newton.step_in_sigma` of one problem)."""
    out = 0.0
    for p in range(core.shape[0]):
        r = abs(core[p]) / core_sd[p]
        if r > out or np.isnan(r):
            out = r
    for i in range(points.shape[0]):
        for m in range(3):
            if stochastic[i, m]:
                r = abs(points[i, m]) / point_sd[i, m]
                if r > out or np.isnan(r):
                    out = r
    return out


@jit
def _workspace(n):
    """The scratch arrays of one problem: design, G, Σ Gᵀ, K, K A (by landmark), K y, e, ε, Z, N, Q, the
    gradient; R, the axes and their derivatives, a 3 × 3; the equilibrated N, its inverse and the Cholesky's
    two; the scale, K A Q, (û, v̂) and a 2 × 3."""
    return (np.empty((n, 2, 6)), np.empty((n, 2, 3)), np.empty((n, 3, 2)), np.empty((n, 2, 2)), np.empty((n, 2, 6)),
            np.empty((n, 2)), np.empty((n, 2)), np.empty((n, 3)), np.empty((n, 2, 2)), np.empty((6, 6)),
            np.empty((6, 6)), np.empty(6), np.empty((3, 3)), np.empty((3, 3)), np.zeros((3, 3, 3)), np.empty((3, 3)),
            np.empty((6, 6)), np.empty((6, 6)), np.zeros((6, 6)), np.zeros((6, 6)), np.empty(6), np.empty((2, 6)),
            np.empty(2), np.empty((2, 3)))


@jit
def _solve_kernel(max_iterations, xtol, ftol, limit, curvature, uv, uv_covariance, uv_weight, prior, point_covariance,
                  point_weight, stochastic, interior, reference, centre, core_out, rotation_out, points_out,
                  core_covariance, point_cov_out, chi2, uv_residuals, point_residuals, uv_redundancy,
                  point_redundancy, iterations, status, failed, condition):
    """:func:`adjust.engine.backends.gauss_newton.iterate` and the statistics of
    :func:`adjust.kernels.frame.solve_frame_stack`, one problem at a time (the same rules, in the same order)."""
    count, n = prior.shape[:2]
    w = _workspace(n)
    step, d_points, core_sd, point_sd = np.empty(6), np.empty((n, 3)), np.empty(6), np.empty((n, 3))
    taken_core, taken_points = np.empty(6), np.empty((n, 3))
    trial_core, trial_points, spacing_core, spacing_points = np.empty(6), np.empty((n, 3)), np.empty(6), np.empty((n, 3))
    scratch = np.empty((3, 3))
    for b in range(count):
        core = np.zeros(6)
        core[:3] = centre[b]
        points = prior[b].copy()
        cost = _cost(uv[b], uv_weight[b], prior[b], point_weight[b], interior[b], reference[b], core, points, curvature,
                     w)
        cond = _linearize(uv[b], uv_covariance[b], prior[b], point_covariance[b], interior[b], reference[b], core,
                          points, curvature, w)
        relax = 1.0
        taken_core[:] = 0.0
        taken_points[:] = 0.0
        status[b], failed[b], converged = 0, False, False
        for iteration in range(1, max_iterations + 1):
            iterations[b] = iteration
            _step(point_covariance[b], w, step, d_points, core_sd, point_sd)
            dot = np.sum(step * taken_core) + np.sum(d_points * taken_points)
            norms = (np.sqrt(np.sum(step * step) + np.sum(d_points * d_points))
                     * np.sqrt(np.sum(taken_core * taken_core) + np.sum(taken_points * taken_points)))
            relax = relaxation(dot, norms, relax)
            for p in range(6):
                step[p] *= relax
            for i in range(n):
                for m in range(3):
                    d_points[i, m] *= relax
            predicted = _predicted(w, uv_weight[b], point_weight[b], step, d_points)
            ratio = _in_sigma(step, d_points, core_sd, point_sd, stochastic[b]) / relax
            bad = not np.isfinite(ratio) or not (cond / limit < 1)
            accepted, factor, trial_cost = False, 1.0, np.nan
            if not bad:
                for halving in range(termination.HALVINGS + 1):
                    factor = 0.5 ** halving
                    for p in range(6):
                        trial_core[p] = core[p] + factor * step[p]
                    for i in range(n):
                        for m in range(3):
                            trial_points[i, m] = points[i, m] + factor * d_points[i, m]
                    trial_cost = _cost(uv[b], uv_weight[b], prior[b], point_weight[b], interior[b], reference[b],
                                       trial_core, trial_points, curvature, w)
                    if step_accepted(trial_cost, cost, predicted, halving):
                        accepted = True
                        break
            if not accepted:
                if not bad and at_cost_floor(ratio):
                    status[b], converged = termination.COST_AT_FLOOR, True
                else:
                    failed[b] = True
                break
            for p in range(6):
                taken_core[p] = factor * step[p]
                core[p] += taken_core[p]
                spacing_core[p] = termination.SPACING * core[p]
            for i in range(n):
                for m in range(3):
                    taken_points[i, m] = factor * d_points[i, m]
                    points[i, m] += taken_points[i, m]
                    spacing_points[i, m] = termination.SPACING * points[i, m]
            previous, cost = cost, trial_cost
            resolution = _in_sigma(spacing_core, spacing_points, core_sd, point_sd, stochastic[b])
            done = termination_status(ratio, resolution, previous, cost, xtol, ftol)
            if done:
                status[b], converged = done, True
                break
            cond = _linearize(uv[b], uv_covariance[b], prior[b], point_covariance[b], interior[b], reference[b],
                              core, points, curvature, w)
        if not converged:
            failed[b] = True
        # the statistics at the final estimates
        cond = _linearize(uv[b], uv_covariance[b], prior[b], point_covariance[b], interior[b], reference[b], core,
                          points, curvature, w)
        condition[b] = cond
        chi2[b] = _cost(uv[b], uv_weight[b], prior[b], point_weight[b], interior[b], reference[b], core, points,
                        curvature, w)
        _exp_rotation(core[3:], scratch)
        rotation = reference[b] @ scratch
        g, sigma_gt, e_uv, e_l, z, q_core = w[1], w[2], w[6], w[7], w[8], w[10]
        finite = np.isfinite(chi2[b]) and cond < limit and np.all(np.isfinite(q_core))
        for i in range(n):
            depth = -np.sum((points[i] - core[:3]) * rotation[:, 2])
            finite = finite and depth > 0
            cofactor = point_covariance[b, i] - sigma_gt[i] @ z[i] @ sigma_gt[i].T
            gzg = g[i].T @ z[i] @ g[i]
            for m in range(3):
                point_residuals[b, i, m] = -e_l[i, m]
                point_redundancy[b, i, m] = np.sum(point_covariance[b, i, m, :] * gzg[:, m])
            point_cov_out[b, i] = cofactor
            for row in range(2):
                uv_residuals[b, i, row] = -e_uv[i, row]
                uv_redundancy[b, i, row] = np.sum(uv_covariance[b, i, row, :] * z[i, :, row])
        failed[b] = failed[b] or not finite
        core_out[b], rotation_out[b], points_out[b], core_covariance[b] = core, rotation, points, q_core


def solve_frame_stack(s, *, max_iterations=termination.MAX_ITERATIONS, xtol=termination.XTOL, ftol=termination.FTOL,
                      threads=1):
    """:func:`adjust.kernels.frame.solve_frame_stack`, compiled: the same iteration, estimates and statistics."""
    from adjust.kernels.frame import FrameSolution

    count, n = s.uv.shape[:2]
    out = dict(core=np.empty((count, 6)), rotation=np.empty((count, 3, 3)), landmarks=np.empty((count, n, 3)),
               core_covariance=np.empty((count, 6, 6)), landmark_covariance=np.empty((count, n, 3, 3)),
               chi2=np.empty(count), uv_residuals=np.empty((count, n, 2)), landmark_residuals=np.empty((count, n, 3)),
               uv_redundancy=np.empty((count, n, 2)), landmark_redundancy=np.empty((count, n, 3)),
               iterations=np.zeros(count, dtype=np.int64), status=np.zeros(count, dtype=np.int64),
               failed=np.zeros(count, dtype=np.bool_), condition=np.empty(count))
    rows = [np.ascontiguousarray(a, dtype=float) for a in
            (s.uv, s.uv_covariance, s.uv_weight, s.landmarks, s.landmark_covariance, s.landmark_weight)]
    rows += [np.ascontiguousarray(s.stochastic), np.ascontiguousarray(s.interior, dtype=float),
             np.ascontiguousarray(s.reference, dtype=float), np.ascontiguousarray(s.centre, dtype=float)]
    run_parts(_solve_kernel, (int(max_iterations), float(xtol), float(ftol), BATCH_CONDITION_LIMIT,
                              float(s.curvature)), rows + list(out.values()), threads)
    return FrameSolution(**out)
