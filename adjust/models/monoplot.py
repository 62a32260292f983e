"""Monoplotting: from a posed frame photo back to the map, a ray through an image point meeting the terrain.

A frame camera (:class:`~adjust.models.tilted.TiltedPhoto`: centre S, axes f, r, w, interior (c, u₀, v₀),
radial distortion k₁) sees the point L when (u, v) = P(L; pose).  The image point (u, v) undistorted,

    s g = (u − u₀)/c,   t g = (v − v₀)/c,   g = 1 + k₁ (s² + t²),

lies on the ray Δ(λ) = λ d, d = f + s r + t w (then r·Δ/f·Δ = s and w·Δ/f·Δ = t, the model's own
ratios); with the model's curvature term Δ_z = z_L − z_S − κ d_h² the ray is the curve

    L(λ) = (S_x + λ d_x,  S_y + λ d_y,  S_z + λ d_z + κ λ² (d_x² + d_y²)),

and the ground point is its first meeting with the terrain z = s(x, y) + e (``e`` the DEM's error):
h(λ) = L_z(λ) − s(L_x, L_y) changes sign, found by marching and refined by bisection — the first
meeting, because a ray sees the surface nearest the camera.

Its covariance is first order through the implicit function theorem on the collinearity equations
themselves (the photo model's home, no second ray formula): with F(x, y) = P(x, y, s(x, y) + e; p) − (u, v),

    A = ∂P/∂L_xy + ∂P/∂L_z ∇sᵀ  (2 × 2),     dL_xy = −A⁻¹ (∂P/∂p dp − d(u, v) + ∂P/∂L_z de),
    dL_z = ∇s · dL_xy + de,

so Σ_L = G Σ_in Gᵀ for the inputs (pose p, the click (u, v), the DEM's e) with their covariance
(Kraus, *Photogrammetry* vol. 1, 2nd ed., §4.2: the monoplot as a collinearity intersection with the DEM;
the propagation is the general law of error propagation through an implicit function, Mikhail &
Ackermann, *Observations and Least Squares*, 1976, §4.4).  Where A is near singular the ray grazes the
terrain and the first order no longer describes the point: :func:`grazing_sine` gives sin of the angle
between the ray and the surface.
"""

from __future__ import annotations

import numpy as np

__all__ = ["undistort", "ray_directions", "ray_points", "first_hits", "ground_jacobians", "grazing_sine",
           "HIT_TOLERANCE_M", "MARCH_STEPS_PER_CELL", "JACOBIAN_CHUNK"]

#: bisection stops when the bracket of λ is shorter than this many metres along the ray
HIT_TOLERANCE_M = 1e-6
#: points linearised in one call of the photo model (its Jacobian of m points holds m blocks of 2m rows)
JACOBIAN_CHUNK = 32
#: marching steps per DEM cell: a hill narrower than half a cell is no feature of a bilinear DEM
MARCH_STEPS_PER_CELL = 2


def undistort(x, y, k1):
    """(s, t) with (s, t)·(1 + k₁(s² + t²)) = (x, y): the radius ρ from ρ(1 + k₁ρ²) = ρ′ by Newton's method."""
    x, y = np.asarray(x, dtype=float), np.asarray(y, dtype=float)
    if k1 == 0:
        return x, y
    radius = np.hypot(x, y)
    rho = radius.copy()
    for _ in range(50):
        step = (rho + k1 * rho ** 3 - radius) / (1 + 3 * k1 * rho ** 2)
        rho = rho - step
        if np.all(np.abs(step) <= 1e-15 * (1 + rho)):
            break
    factor = np.where(radius > 0, 1.0 / (1 + k1 * rho ** 2), 1.0)
    return x * factor, y * factor


def ray_directions(model, attitude, interior, distortion, uv):
    """Unit directions d (n, 3) of the rays of image points ``uv`` (n, 2) of the camera ``model`` (a
    :class:`~adjust.models.tilted.TiltedPhoto`) at attitude, interior (c, u₀, v₀) and distortion (k₁)."""
    (f, r, w), _ = model.axes(np.asarray(attitude, dtype=float))
    c, u0, v0 = (float(v) for v in interior)
    uv = np.atleast_2d(np.asarray(uv, dtype=float))
    s, t = undistort((uv[:, 0] - u0) / c, (uv[:, 1] - v0) / c, float(np.asarray(distortion).ravel()[0]))
    d = f[None, :] + s[:, None] * r[None, :] + t[:, None] * w[None, :]
    return d / np.linalg.norm(d, axis=1)[:, None]


def ray_points(centres, directions, lengths, curvature):
    """L(λ) (n, 3) of the rays at ``lengths`` λ (n,): the module docstring's curve."""
    lam = np.asarray(lengths, dtype=float)[:, None]
    points = centres + lam * directions
    points[:, 2] += curvature * lam[:, 0] ** 2 * (directions[:, 0] ** 2 + directions[:, 1] ** 2)
    return points


def first_hits(centres, directions, heights, *, step, max_range, curvature=0.0, offsets=None):
    """λ (n,) of each ray's first meeting with the terrain; NaN where it meets none within ``max_range`` m
    or leaves the DEM first (``heights`` NaN), or where it starts below the terrain.

    ``heights(xy (n, 2)) → z (n,)`` (NaN outside the DEM), raised by ``offsets`` (n,) [m] per ray when given
    (the DEM's error e); ``step`` [m] the horizontal marching step
    (a fraction of a DEM cell: :data:`MARCH_STEPS_PER_CELL`).  Marching in λ with horizontal steps of
    ``step`` (vertical rays: steps of 10 ``step`` along the ray), then bisection to :data:`HIT_TOLERANCE_M`.
    """
    centres = np.atleast_2d(np.asarray(centres, dtype=float))
    directions = np.atleast_2d(np.asarray(directions, dtype=float))
    n = len(directions)
    offsets = np.zeros(n) if offsets is None else np.asarray(offsets, dtype=float)
    horizontal = np.hypot(directions[:, 0], directions[:, 1])
    dlam = step / np.maximum(horizontal, 0.1)

    def gap(lam, rows):
        points = ray_points(centres[rows], directions[rows], lam, curvature)
        return points[:, 2] - heights(points[:, :2]) - offsets[rows]

    low = np.zeros(n)
    g_low = gap(low, np.arange(n))
    lam_hit = np.full(n, np.nan)
    active = np.flatnonzero(np.isfinite(g_low) & (g_low > 0))      # above the terrain at the camera
    high = np.full(n, np.nan)
    while active.size:
        trial = low[active] + dlam[active]
        g = gap(trial, active)
        hit = np.isfinite(g) & (g <= 0)
        lost = ~np.isfinite(g) | (trial > max_range)
        high[active[hit]] = trial[hit]
        low[active[~hit & ~lost]] = trial[~hit & ~lost]
        active = active[~hit & ~lost]
    bracketed = np.flatnonzero(np.isfinite(high))
    lo, hi = low[bracketed], high[bracketed]
    while bracketed.size and np.max(hi - lo) > HIT_TOLERANCE_M:
        mid = 0.5 * (lo + hi)
        g = gap(mid, bracketed)
        below = ~(g > 0)                 # a void met inside the last step counts as ground: it is inside it
        hi, lo = np.where(below, mid, hi), np.where(below, lo, mid)
    lam_hit[bracketed] = 0.5 * (lo + hi)
    return lam_hit


def ground_jacobians(model, pose, points, gradients):
    """∂(L_x, L_y, L_z)/∂(pose, click, e) of ground points ``points`` (n, 3) with terrain gradients (n, 2).

    ``pose``: the model's first five blocks (station xy, station z, attitude, interior, distortion).
    Returns ``(G_pose (n, 3, 10), G_click (n, 3, 2), G_dem (n, 3), sines (n,))``: the module docstring's
    G, one 3 × · block per point, and :func:`grazing_sine` of each.
    """
    points = np.atleast_2d(np.asarray(points, dtype=float))
    gradients = np.atleast_2d(np.asarray(gradients, dtype=float))
    n = len(points)
    d_pose, d_xy, d_z = np.empty((n, 2, 10)), np.empty((n, 2, 2)), np.empty((n, 2))
    for start in range(0, n, JACOBIAN_CHUNK):
        chunk = points[start:start + JACOBIAN_CHUNK]
        m = len(chunk)
        model_m = type(model)(m, reference=model.reference, curvature=model.curvature)
        blocks = []
        for p in chunk:
            blocks += [p[:2], p[2:]]
        _, jac = model_m.evaluate(*pose, *blocks)
        d_pose[start:start + m] = np.hstack(jac[:5]).reshape(m, 2, 10)
        for i in range(m):
            d_xy[start + i] = jac[5 + 2 * i][2 * i:2 * i + 2]
            d_z[start + i] = jac[6 + 2 * i][2 * i:2 * i + 2, 0]
    a_inv = np.linalg.inv(d_xy + d_z[:, :, None] * gradients[:, None, :])         # (n, 2, 2)
    dxy_dpose = -a_inv @ d_pose
    dxy_de = -np.einsum("nij,nj->ni", a_inv, d_z)
    g_pose = np.concatenate([dxy_dpose, np.einsum("ni,nij->nj", gradients, dxy_dpose)[:, None, :]], axis=1)
    g_click = np.concatenate([a_inv, np.einsum("ni,nij->nj", gradients, a_inv)[:, None, :]], axis=1)
    g_dem = np.column_stack([dxy_de, np.sum(gradients * dxy_de, axis=1) + 1.0])
    return g_pose, g_click, g_dem, grazing_sine(model, pose, points, gradients)


def grazing_sine(model, pose, points, gradients):
    """sin of the angle between each ray (camera → point) and the terrain's tangent plane there (n,):
    1 for a ray along the surface normal, 0 for one that grazes the surface."""
    centre = np.r_[np.asarray(pose[0], dtype=float), np.asarray(pose[1], dtype=float)]
    ray = np.atleast_2d(points) - centre
    ray /= np.linalg.norm(ray, axis=1)[:, None]
    normal = np.column_stack([-np.atleast_2d(gradients), np.ones(len(ray))])
    normal /= np.linalg.norm(normal, axis=1)[:, None]
    return np.abs(np.sum(ray * normal, axis=1))
