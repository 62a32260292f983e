"""A camera on the ground: its height above a terrain surface as an observation.

A photographer stands on the terrain, a little above it (the eye height, a terrace, a tower): with a
digital elevation model s(x, y) the station's height is no free unknown but

    h = z_S − s(x_S, y_S),        h observed (the height above the ground) with its σ,

a pseudo-observation that ties the height to the position — on a slope a station moved along its
weak direction must climb or descend, which the photo's v then see.  The surface is a callable
``surface(xy (n, 2)) → (z (n,), ∇z (n, 2))`` (:class:`adjust.problem.dem.PlaneSurface` for a DEM file);
∂h/∂(x_S, y_S) = −∇s, ∂h/∂z_S = 1.
"""

from __future__ import annotations

import numpy as np

from adjust.engine.model import Model

__all__ = ["HeightAboveSurface"]


class HeightAboveSurface(Model):
    """h = z − s(x, y) of one station: blocks ``station`` (x, y) [m] and ``station height`` (z) [m]."""

    kind = "height above the terrain"

    def __init__(self, surface):
        self.surface = surface

    def evaluate(self, station, height):
        value, gradient = self.surface(np.asarray(station, dtype=float)[None])
        return np.array([height[0] - value[0]]), [-gradient[:1], np.ones((1, 1))]

    def check(self, station, height):
        value, _ = self.surface(np.asarray(station, dtype=float)[None])
        return [] if np.isfinite(value[0]) else [(None, "the station has left the DEM (or stands on a void)")]
