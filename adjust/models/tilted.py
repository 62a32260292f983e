"""A tilted terrestrial photo in three dimensions: both image coordinates, heights, distortion.

The one-dimensional model (:mod:`.photo1d`) assumes a vertical image plane and
ignores heights (the article's factor a).  Here the camera at S = (x, y, z)
looks along

    f = (cos τ cos κ, cos τ sin κ, sin τ)

with heading κ (counter-clockwise from +x, as the 1-D κ) and pitch τ (up
positive); its image axes are r₀ = (sin κ, −cos κ, 0) (to the right) and
w₀ = r₀ × f (up), turned by the roll ρ about f:
r = cos ρ r₀ + sin ρ w₀, w = −sin ρ r₀ + cos ρ w₀.  With Δ = L − S,

    s = (r·Δ)/(f·Δ),  t = (w·Δ)/(f·Δ),  g = 1 + k₁ (s² + t²),
    u = u₀ + c s g,   v = v₀ + c t g,

u to the right and v **up**, c the principal distance and k₁ the radial
distortion (dimensionless: radius measured in units of c).

Earth curvature and refraction: over the horizontal distance d = |L_xy − S_xy| a landmark
stands lower, seen from S, by (1 − k) d² / 2R (R the Earth's radius, k the coefficient of
terrestrial refraction), so the model takes Δ_z = z_L − z_S − κ d², κ = ``curvature`` [1/m]
(:data:`EARTH_CURVATURE` for a terrestrial photo: 6.8e-8 /m, 6.8 m at 10 km, 61 m at 30 km;
0 for a plane world, as aerial photogrammetry's textbook cases are computed): the
correction of trigonometric heighting, with k = 0.13 (Gauss's value, the standard daytime
coefficient).  For τ = ρ = k₁ = 0
the u equation is exactly the 1-D model u = u₀ + c tan(κ − θ).  The heading /
pitch / roll parametrisation has no gimbal lock for near-horizontal views, where
the ω-φ-κ of aerial photogrammetry (:mod:`.collinearity`) has one.

Given a ``reference`` rotation R₀ (camera → world, columns r, w, −f: see
:mod:`.rotation`), the attitude block is instead the rotation vector θ of
R = R₀ exp([θ]×), with ∂R/∂θ_k = R [J_r(θ) e_k]× (J_r the right Jacobian):
no gimbal lock in any direction of view while |θ| < 2π.  Problem files use
this form for every frame photo, R₀ its start rotation.
"""

from __future__ import annotations

import numpy as np

from adjust.engine.model import Model

from .rotation import camera_axes, rotation_vector_axes

__all__ = ["TiltedPhoto", "image_terms", "camera_axes", "EARTH_CURVATURE", "EARTH_RADIUS", "REFRACTION"]

#: Mean radius of the Earth [m] (IUGG) and the coefficient of terrestrial refraction (Gauss, k = 0.13).
EARTH_RADIUS = 6_371_000.0
REFRACTION = 0.13
#: κ = (1 − k)/2R [1/m]: a landmark at horizontal distance d appears κ d² lower than a flat Earth would have it.
EARTH_CURVATURE = (1.0 - REFRACTION) / (2.0 * EARTH_RADIUS)


class TiltedPhoto(Model):
    """Image coordinates (u₁, v₁, u₂, v₂, …) of n landmarks in one tilted photo.

    Parameter blocks, in order: ``station`` (x, y), ``station height`` (z),
    ``attitude`` (κ, τ, ρ) [rad] or the rotation vector θ [rad] about ``reference``, ``interior`` (c, u₀, v₀), ``distortion`` (k₁),
    then for each landmark its (x, y) and its (z) block.  Heights are separate
    blocks so that the same station and landmarks can also be seen by
    one-dimensional photos, which know nothing of heights.
    """

    kind = "image point"

    def __init__(self, n_landmarks, reference=None, curvature=0.0):
        self.n_landmarks = int(n_landmarks)
        #: κ [1/m] of the curvature and refraction term −κ d² in Δ_z (module docstring; 0: a plane world)
        self.curvature = float(curvature)
        #: R₀ of the rotation-vector attitude (None: the attitude is heading, pitch, roll)
        self.reference = None if reference is None else np.array(reference, dtype=float).reshape(3, 3)

    def axes(self, attitude):
        """(f, r, w) and their derivatives (rows: the three attitude parameters), as :func:`camera_axes`."""
        if self.reference is None:
            return camera_axes(*attitude)
        return rotation_vector_axes(self.reference, attitude)

    def evaluate(self, station, height, attitude, interior, distortion, *landmarks):
        n = self.n_landmarks
        points = np.column_stack([np.vstack(landmarks[0::2]), np.concatenate(landmarks[1::2])])
        axes, d_axes = self.axes(attitude)
        terms = image_terms(np.r_[station, height][None], [a[None] for a in axes], [d[None] for d in d_axes],
                            np.asarray(interior, dtype=float)[None], np.asarray(distortion, dtype=float)[None, 0],
                            points[None], self.curvature)
        uv, d_point, d_attitude, d_interior, d_k1 = (t[0].reshape((2 * n,) + t.shape[3:]) for t in terms)
        jacobians = [-d_point[:, :2], -d_point[:, 2:], d_attitude, d_interior, d_k1[:, None]]
        for i in range(n):
            block = np.zeros((2 * n, 3))
            block[2 * i:2 * i + 2] = d_point[2 * i:2 * i + 2]
            jacobians += [block[:, :2], block[:, 2:]]
        return uv, jacobians


def image_terms(centre, axes, d_axes, interior, k1, points, curvature, derivatives=True):
    """The tilted photo's image coordinates and their derivatives, over stacks of B photos of n points.

    Parameters
    ----------
    centre : (B, 3) S;  axes : (f, r, w), each (B, 3);  d_axes : (df, dr, dw), each (B, 3, 3), row k the
    derivative by the k-th attitude parameter;  interior : (B, 3) (c, u₀, v₀);  k1 : (B,);
    points : (B, n, 3) L;  curvature : κ [1/m] (the module docstring).

    Returns
    -------
    uv : (B, n, 2);  d_point : (B, n, 2, 3) ∂(u, v)/∂L (through Δ_xy also by −κ d²; ∂/∂S = −∂/∂L);
    d_attitude : (B, n, 2, 3);  d_interior : (B, n, 2, 3);  d_k1 : (B, n, 2).
    With ``derivatives`` False: uv alone (``d_axes`` unused: may be None).
    """
    f, r, w = axes
    delta = points - centre[:, None, :]
    delta[..., 2] -= curvature * (delta[..., 0] ** 2 + delta[..., 1] ** 2)   # the Earth's curve, refracted
    c, u0, v0 = interior[:, 0:1], interior[:, 1:2], interior[:, 2:3]
    k1 = k1[:, None]
    a, b, e = np.moveaxis(delta @ np.stack([f, r, w], axis=-1), -1, 0)                # (B, n) each
    s, t = b / a, e / a
    radius2 = s * s + t * t
    g = 1 + k1 * radius2
    uv = np.stack([u0 + c * s * g, v0 + c * t * g], axis=-1)
    if not derivatives:
        return uv
    df, dr, dw = d_axes
    # chain: (u, v) ← (s, t) ← (a, b, e) ← Δ and the axes
    du_ds, du_dt = c * (g + 2 * k1 * s * s), c * 2 * k1 * s * t
    dv_ds, dv_dt = du_dt, c * (g + 2 * k1 * t * t)
    a2 = (a * a)[..., None]
    ds_dd = (r[:, None, :] * a[..., None] - b[..., None] * f[:, None, :]) / a2      # (B, n, 3)
    dt_dd = (w[:, None, :] * a[..., None] - e[..., None] * f[:, None, :]) / a2
    da, db, de = (delta @ np.swapaxes(d, 1, 2) for d in (df, dr, dw))               # (B, n, 3) per parameter
    ds_dang = (db * a[..., None] - b[..., None] * da) / a2
    dt_dang = (de * a[..., None] - e[..., None] * da) / a2

    def pair(ds, dt):
        return np.stack([du_ds[..., None] * ds + du_dt[..., None] * dt, dv_ds[..., None] * ds + dv_dt[..., None] * dt],
                        axis=-2)

    d_point = pair(ds_dd, dt_dd)
    # ∂(u, v)/∂L_xy: through Δ_xy and through Δ_z's −κ d² (∂/∂L_xy = −2κ Δ_xy)
    d_point[..., :2] -= 2 * curvature * d_point[..., 2:] * delta[..., None, :2]
    ones, zeros = np.ones_like(s), np.zeros_like(s)
    d_interior = np.stack([np.stack([s * g, ones, zeros], -1), np.stack([t * g, zeros, ones], -1)], -2)
    d_k1 = np.stack([c * s * radius2, c * t * radius2], -1)
    return uv, d_point, pair(ds_dang, dt_dang), d_interior, d_k1
