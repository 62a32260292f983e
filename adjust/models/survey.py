"""Survey observations in the plane: directions, angles, azimuths, distances, coordinate differences.

Conventions of surveying, stated once: directions, angles and azimuths are
measured **clockwise from north** (grid north, +y), in radians inside the engine
(problem files may declare gon or degrees); the bearing of the line from A to B
is t_AB = atan2(x_B − x_A, y_B − y_A).  (Photo models use counter-clockwise
angles from +x; nothing here is shared with them but the points.)

All models are vectorised over their observations; each observation joins
points given by index into the model's point blocks, so one model instance can
hold a whole set of observations of the same kind.

* :class:`Directions` — a set of horizontal directions at a station with an
  unknown orientation o of the set: r_i = t_{S,T_i} − o (Niemeier 2008, §7.1.2);
* :class:`Angles` — α = t_{S,B} − t_{S,A}, clockwise from A to B;
* :class:`Azimuths` — t_AB (e.g. from a sun observation or a gyro);
* :class:`Distances` — d = m·|B − A| + k with blocks for the scale m and the
  additive constant k of the instrument (fixed at 1 and 0 for plain distances);
* :class:`CoordinateDifferences` — (Δx, Δy) = B − A (a GNSS baseline in the plane);
* :class:`HeightDifferences` — Δh = z_B − z_A (levelling), on the points' height blocks;
* :class:`SlopeDistances`, :class:`ZenithAngles` and :class:`Vectors` — the line from A to B in space
  (s = |B − A|, ζ from the zenith, (Δx, Δy, Δz) = B − A), on each point's plane and height blocks, with
  the instrument's and the target's heights above their marks; :class:`SpacePosition` — an observed (x, y, z)
  of one point (a GNSS fix in space) on its two blocks.

An observed position (a GNSS fix of a station or a landmark, with a full
covariance) is :class:`adjust.Identity` on the point's block.
"""

from __future__ import annotations

import numpy as np

from adjust.engine.model import Model
from adjust.errors import ProblemError

__all__ = ["Directions", "Angles", "Azimuths", "Distances", "CoordinateDifferences", "HeightDifferences",
           "SlopeDistances", "ZenithAngles", "Vectors", "SpacePosition", "wrap", "bearing"]


def wrap(angle):
    """Angle reduced to (−π, π]."""
    return np.pi - np.mod(np.pi - np.asarray(angle, dtype=float), 2 * np.pi)


def bearing(d):
    """Clockwise-from-north direction of the vectors d = B − A, and its gradient w.r.t. B (n, 2)."""
    d = np.atleast_2d(d)
    rho2 = np.einsum("ij,ij->i", d, d)
    return np.arctan2(d[:, 0], d[:, 1]), np.column_stack([d[:, 1], -d[:, 0]]) / rho2[:, None]


class _PointModel(Model):
    """Observations between points given by index pairs into the model's point blocks."""

    def __init__(self, pairs, n_points):
        self.pairs = np.asarray(pairs, dtype=int).reshape(-1, 2)
        self.n_points = int(n_points)
        if self.pairs.size and (self.pairs.min() < 0 or self.pairs.max() >= n_points):
            raise ProblemError("point index out of range")

    def _vectors(self, points):
        p = np.vstack(points)
        return p[self.pairs[:, 1]] - p[self.pairs[:, 0]]

    def _scatter(self, grad):
        """Per-point Jacobian blocks (m, 2) from ∂f/∂B (m, 2) of B = pairs[:, 1]; ∂f/∂A = −∂f/∂B."""
        blocks = [np.zeros((len(self.pairs), 2)) for _ in range(self.n_points)]
        for row, (a, b) in enumerate(self.pairs):
            blocks[b][row] += grad[row]
            blocks[a][row] -= grad[row]
        return blocks

    def residual(self, observed, predicted):
        return observed - predicted


class Directions(_PointModel):
    """Directions r_i = t(S → T_i) − o of one set at one station.

    Blocks: ``orientation`` (o) [rad], then the point blocks (x, y); ``pairs``
    are (station index, target index) into the points.
    """

    kind = "direction"

    def evaluate(self, orientation, *points):
        t, grad = bearing(self._vectors(points))
        return wrap(t - orientation[0]), [-np.ones((len(t), 1))] + self._scatter(grad)

    def residual(self, observed, predicted):
        return wrap(observed - predicted)


class Azimuths(_PointModel):
    """Azimuths t_AB (clockwise from north) of the lines (A, B) = pairs."""

    kind = "azimuth"

    def evaluate(self, *points):
        t, grad = bearing(self._vectors(points))
        return wrap(t), self._scatter(grad)

    def residual(self, observed, predicted):
        return wrap(observed - predicted)


class Angles(Model):
    """Horizontal angles at S from A to B, clockwise: α = t_SB − t_SA, in [0, 2π).

    ``triples`` are (S, A, B) indices into the point blocks.
    """

    kind = "angle"

    def __init__(self, triples, n_points):
        self.triples = np.asarray(triples, dtype=int).reshape(-1, 3)
        self.n_points = int(n_points)

    def evaluate(self, *points):
        p = np.vstack(points)
        s, a, b = self.triples.T
        ta, ga = bearing(p[a] - p[s])
        tb, gb = bearing(p[b] - p[s])
        blocks = [np.zeros((len(s), 2)) for _ in range(self.n_points)]
        for row in range(len(s)):
            blocks[b[row]][row] += gb[row]
            blocks[a[row]][row] -= ga[row]
            blocks[s[row]][row] += ga[row] - gb[row]
        return np.mod(tb - ta, 2 * np.pi), blocks

    def residual(self, observed, predicted):
        return wrap(observed - predicted)


class Distances(_PointModel):
    """Horizontal distances d = m·|B − A| + k of one instrument.

    Blocks: ``scale`` (m, dimensionless) and ``constant`` (k, the additive constant [m]) — fix them at 1
    and 0 for plain distances, make either free or stochastic to estimate it (the usual calibration
    model of an EDM: a scale error and a zero/prism constant shared by all the distances of one
    instrument) — then the points.
    """

    kind = "distance"

    def evaluate(self, scale, constant, *points):
        d = self._vectors(points)
        length = np.sqrt(np.einsum("ij,ij->i", d, d))
        unit = d / length[:, None]
        return scale[0] * length + constant[0], [length[:, None], np.ones((len(length), 1))] + \
            self._scatter(scale[0] * unit)


class CoordinateDifferences(_PointModel):
    """Coordinate differences (Δx, Δy) = B − A, interleaved per pair."""

    kind = "coordinate difference"

    def evaluate(self, *points):
        d = self._vectors(points)
        m = len(self.pairs)
        blocks = [np.zeros((2 * m, 2)) for _ in range(self.n_points)]
        for row, (a, b) in enumerate(self.pairs):
            blocks[b][2 * row:2 * row + 2] += np.eye(2)
            blocks[a][2 * row:2 * row + 2] -= np.eye(2)
        return d.ravel(), blocks


class HeightDifferences(_PointModel):
    """Levelled height differences Δh = z_B − z_A of the pairs (A, B), on 1-D height blocks z [m].

    (Orthometric or normal heights as the levelling gives them; no curvature or refraction term: a levelling
    line's sights are short and balanced.)
    """

    kind = "height difference"

    def evaluate(self, *heights):
        z = np.concatenate(heights)
        m = len(self.pairs)
        blocks = [np.zeros((m, 1)) for _ in range(self.n_points)]
        for row, (a, b) in enumerate(self.pairs):
            blocks[b][row, 0] += 1.0
            blocks[a][row, 0] -= 1.0
        return z[self.pairs[:, 1]] - z[self.pairs[:, 0]], blocks


class _SpaceModel(_PointModel):
    """Observations between points in space: each point is two blocks, its plane position (x, y) and its
    height z, in the order (xy₀, z₀, xy₁, z₁, …); ``pairs`` index the points.  ``offsets`` (m, one per pair):
    the target's height above its mark minus the instrument's above its mark, h_t − h_i, so that the line
    measured runs from A + (0, 0, h_i) to B + (0, 0, h_t).
    """

    def __init__(self, pairs, n_points, offsets=None):
        super().__init__(pairs, n_points)
        self.offsets = np.zeros(len(self.pairs)) if offsets is None else np.asarray(offsets, dtype=float)

    def _lines(self, blocks):
        """(Δx, Δy) (m, 2) and Δz (m) of each pair's line, offsets included."""
        xy, z = np.vstack(blocks[0::2]), np.concatenate(blocks[1::2])
        a, b = self.pairs.T
        return xy[b] - xy[a], z[b] - z[a] + self.offsets

    def _scatter_space(self, grad_xy, grad_z):
        """Blocks (m, 2) and (m, 1) per point from ∂f/∂B; ∂f/∂A = −∂f/∂B."""
        m = len(self.pairs)
        blocks = []
        for _ in range(self.n_points):
            blocks += [np.zeros((m, 2)), np.zeros((m, 1))]
        for row, (a, b) in enumerate(self.pairs):
            blocks[2 * b][row] += grad_xy[row]
            blocks[2 * a][row] -= grad_xy[row]
            blocks[2 * b + 1][row, 0] += grad_z[row]
            blocks[2 * a + 1][row, 0] -= grad_z[row]
        return blocks


class SlopeDistances(_SpaceModel):
    """Slope distances s = √(Δx² + Δy² + Δz²) of the lines (A, B), Δz = z_B − z_A + h_t − h_i [m]."""

    kind = "slope distance"

    def evaluate(self, *blocks):
        dxy, dz = self._lines(blocks)
        s = np.sqrt(np.einsum("ij,ij->i", dxy, dxy) + dz ** 2)
        return s, self._scatter_space(dxy / s[:, None], dz / s)


class ZenithAngles(_SpaceModel):
    """Zenith angles ζ = atan2(d, Δz) in [0, π] of the lines (A, B), d = √(Δx² + Δy²) [rad]: 0 at the zenith.

    ∂ζ/∂(Δx, Δy) = Δz (Δx, Δy) / (d s²), ∂ζ/∂Δz = −d / s² (s² = d² + Δz²).  A local network: no
    curvature of the Earth and no refraction (as GNU Gama's gama-local).
    """

    kind = "zenith angle"

    def evaluate(self, *blocks):
        dxy, dz = self._lines(blocks)
        d2 = np.einsum("ij,ij->i", dxy, dxy)
        d, s2 = np.sqrt(d2), d2 + dz ** 2
        return np.arctan2(d, dz), self._scatter_space(dz[:, None] * dxy / (d * s2)[:, None], -d / s2)

    def residual(self, observed, predicted):
        return wrap(observed - predicted)


class Vectors(_SpaceModel):
    """3-D coordinate differences (Δx, Δy, Δz) = B − A (a GNSS baseline), interleaved per pair [m]."""

    kind = "vector"

    def evaluate(self, *blocks):
        dxy, dz = self._lines(blocks)
        m = len(self.pairs)
        out = []
        for _ in range(self.n_points):
            out += [np.zeros((3 * m, 2)), np.zeros((3 * m, 1))]
        for row, (a, b) in enumerate(self.pairs):
            for point, sign in ((b, 1.0), (a, -1.0)):
                out[2 * point][3 * row:3 * row + 2] += sign * np.eye(2)
                out[2 * point + 1][3 * row + 2, 0] += sign
        return np.column_stack([dxy, dz]).ravel(), out


class SpacePosition(Model):
    """An observed position in space (x, y, z) of one point, on its plane block (x, y) and its height z [m]."""

    kind = "space position"

    def evaluate(self, xy, z):
        return np.concatenate([xy, z]), [np.eye(3)[:, :2], np.eye(3)[:, 2:]]
