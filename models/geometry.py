"""Small planar helpers shared by the models."""

import numpy as np

__all__ = ["wedge", "perp", "COINCIDENT"]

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
