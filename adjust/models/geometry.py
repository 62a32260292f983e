"""Small planar helpers shared by the models."""

import numpy as np

__all__ = ["wedge", "perp", "compass_bearing", "axis_bearing", "ring_area", "COINCIDENT"]

#: Relative size (a distance or a width against the extent of the points) below which points count as
#: coincident or exactly collinear.
COINCIDENT = 1e-9


def wedge(u, v):
    """Exterior product u ∧ v = u_x v_y − u_y v_x (the article's ∧, Grassmann), vectorised."""
    u = np.asarray(u, dtype=float)
    v = np.asarray(v, dtype=float)
    return u[..., 0] * v[..., 1] - u[..., 1] * v[..., 0]


def perp(u):
    """u rotated by +90°: (−u_y, u_x)."""
    u = np.asarray(u, dtype=float)
    return np.stack([-u[..., 1], u[..., 0]], axis=-1)


def compass_bearing(angle_rad, convergence_deg=0.0):
    """Compass bearing [°] in [0, 360) of a direction given counter-clockwise from +x (east) [rad].

    β = 90° − κ (clockwise from the plane's +y, grid north), then α = β + γ with γ the meridian
    convergence (the angle from grid north to true north, positive east of the central meridian).
    """
    bearing = (90.0 - np.degrees(angle_rad) + convergence_deg) % 360.0
    return 0.0 if bearing >= 360.0 else float(bearing)     # -1e-15 % 360 rounds to 360.0


def axis_bearing(angle_deg, convergence_deg=0.0):
    """Bearing [°] in [0, 180) of an axis (an ellipse's major axis) given ccw from +x [°]."""
    bearing = (90.0 - angle_deg + convergence_deg) % 180.0
    return 0.0 if bearing >= 180.0 else float(bearing)


def ring_area(xy):
    """Signed area of a ring (n, 2) by the shoelace formula, A = ½ Σ (x_i y_{i+1} − x_{i+1} y_i), counter-clockwise
    positive, and its gradient ∂A/∂(x_i, y_i) = ½ (y_{i+1} − y_{i−1}, x_{i−1} − x_{i+1}) (n, 2)."""
    xy = np.asarray(xy, dtype=float)
    x, y = xy[:, 0], xy[:, 1]
    xn, yn, xp, yp = np.roll(x, -1), np.roll(y, -1), np.roll(x, 1), np.roll(y, 1)
    return 0.5 * float(np.sum(x * yn - xn * y)), 0.5 * np.column_stack([yn - yp, xp - xn])
