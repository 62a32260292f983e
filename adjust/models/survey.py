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
* :class:`HeightDifferences` — Δh = z_B − z_A (levelling), on the points' height blocks.

An observed position (a GNSS fix of a station or a landmark, with a full
covariance) is :class:`adjust.Identity` on the point's block.
"""

from __future__ import annotations

import numpy as np

from adjust.engine.model import Model
from adjust.errors import ProblemError

__all__ = ["Directions", "Angles", "Azimuths", "Distances", "CoordinateDifferences", "HeightDifferences", "wrap",
           "bearing"]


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
