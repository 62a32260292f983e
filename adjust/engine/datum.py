"""Free survey networks: the inner-constraint (minimum-trace) datum.

A network without fixed or stochastic points has a singular normal matrix N; its
datum defect is spanned by the motions G of :func:`plane_motions`
(A G = 0).  The inner constraints Cᵀ(x − x₀) = 0, C = G restricted to the point
coordinates, pick the solution closest to the start coordinates x₀ over all
points, and give the coordinates the covariance of minimum trace.

The engine is used unchanged: the conditions enter as k pseudo-observations
Cᵀx = Cᵀx₀ with any weight W.  They can be met exactly by a motion of the whole
network, which changes no residual of the observations, so the estimate, vᵀPv,
the redundancy r = n − (u − k) and every residual statistic are those of the free
network.  Only the parameter covariance of the engine, M⁻¹ = (N + C W Cᵀ)⁻¹,
carries a term along G: with S = I − G (CᵀG)⁻¹ Cᵀ,

    Q_C = S M⁻¹ Sᵀ,

since M⁻¹ = Q_C + G (CᵀG)⁻¹ W⁻¹ (GᵀC)⁻¹ Gᵀ and S G = 0, Cᵀ Q_C = 0 (the
S-transformation of Baarda, 1973; Niemeier, "Ausgleichungsrechnung", 2nd ed. 2008,
free networks).  For C = G over all parameters Q_C is the pseudo-inverse N⁺.
The conditions are linearised at the solution (a second solve from it), so that
A G = 0 holds where the statistics are computed.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cached_property

import numpy as np

from adjust.errors import ProblemError, SingularConfigurationError
from adjust.engine.model import Model, ObservationGroup
from adjust.engine.result import AdjustmentResult

__all__ = ["DatumChoiceError", "NetworkBlocks", "plane_motions", "DatumConditions", "InnerConstraintResult", "solve_inner_constraints",
           "DATUM_MOTIONS"]

DATUM_GROUP = "datum:inner"


class DatumChoiceError(ProblemError):
    """The chosen datum points do not remove the network's defect (an input error: exit 2)."""

#: the motions of a plane network that observations may leave free (its datum defect)
DATUM_MOTIONS = ("translation in x", "translation in y", "rotation", "scale", "translation in z")
#: a singular value of A·G below this share of ‖A‖₂ counts as a motion the observations do not see
DATUM_NULL = 1e-9
#: a motion whose share in the null space is below this does not count as free
MOTION_SHARE = 1e-6


@dataclass(frozen=True)
class NetworkBlocks:
    """The blocks of a plane network that its datum motions move, by name.

    points : 2-D positions (x, y) [m], translated, rotated and scaled about their centroid;
    orientations : 1-D orientation unknowns of direction sets [rad], turned by −ω with a rotation ω
    (bearings are clockwise); scales : 1-D instrument scale factors m, which absorb a change of scale;
    heights : 1-D heights z [m], moved by a translation in z;
    constrained : the point and height blocks whose minimum norm Σ dx² + dy² (+ dz²) is the datum (None: all).
    """

    points: tuple = ()
    orientations: tuple = ()
    scales: tuple = ()
    #: 1-D height blocks z [m], moved by a translation in z (a levelling network's one defect)
    heights: tuple = ()
    #: the points of the inner constraints (GNU Gama's "constrained" points); None: all of ``points``
    constrained: tuple | None = None


def plane_motions(adjustment, x, network):
    """The network's motions G (u × k, orthonormal columns) that leave every observation unchanged.

    A free network's normal matrix N = AᵀPA is singular because A g = 0 for the motions g of its
    datum defect (the free networks of Niemeier, "Ausgleichungsrechnung", 2nd ed. 2008): the
    translations of all estimated points, their rotation (which also turns every set orientation by −ω,
    bearings being clockwise), and a change of scale (absorbed by a free instrument scale
    m → m/(1 + s)).  Fixed points do not move and stochastic ones meet their pseudo-observations, so
    they remove the motions they resist; a rotation about a held point is a rotation about the centroid
    plus a translation, hence the null space of A·T (T = the four motions as columns), not single
    columns.

    Parameters
    ----------
    adjustment : Adjustment
    x : ndarray
        Where to linearise.
    network : NetworkBlocks
        Which blocks are points, orientations and scales.

    Heights (``network.heights``) add a translation in z, which a levelling network without a held or
    stochastic height leaves free; it is disjoint from the plane motions (other blocks).

    Returns
    -------
    G : ndarray (u, k)
        Orthonormal basis of the undetermined motions (k = 0: the network has a datum).
    free : list of str
        "rotation", "scale" and "translation in z" if the null space reaches them, then one "translation"
        per remaining dimension of the plane ("translation in x and y" for two).
    """
    _, design = adjustment.linearize(x)
    values = adjustment.block_values(x)
    points = [n for n in network.points if n in adjustment.columns]
    heights = [n for n in network.heights if n in adjustment.columns]
    if not points and not heights:
        return np.zeros((adjustment.n_parameters, 0)), []
    centre = np.mean([values[n] for n in points], axis=0) if points else np.zeros(2)
    motions = np.zeros((adjustment.n_parameters, len(DATUM_MOTIONS)))
    for n in heights:
        motions[adjustment.columns[n], 4] = 1.0
    for n in points:
        cols = adjustment.columns[n]
        dx, dy = values[n] - centre
        motions[cols, 0] = [1.0, 0.0]
        motions[cols, 1] = [0.0, 1.0]
        motions[cols, 2] = [-dy, dx]          # counter-clockwise by ω: bearings turn by −ω
        motions[cols, 3] = [dx, dy]
    for n in network.orientations:
        if n in adjustment.columns:
            motions[adjustment.columns[n], 2] = -1.0
    for n in network.scales:
        if n in adjustment.columns:
            motions[adjustment.columns[n], 3] = -values[n]
    used = np.linalg.norm(motions, axis=0) > 0
    motions = motions[:, used] / np.linalg.norm(motions[:, used], axis=0)
    names = [m for m, u in zip(DATUM_MOTIONS, used) if u]
    _, singular, rows = np.linalg.svd(design @ motions)
    singular = np.concatenate([singular, np.zeros(len(rows) - len(singular))])   # fewer rows than motions
    null = rows[singular <= DATUM_NULL * np.linalg.norm(design, 2)]
    if not len(null):
        return np.zeros((adjustment.n_parameters, 0)), []
    free = [m for m in ("rotation", "scale", "translation in z")
            if m in names and np.linalg.norm(null[:, names.index(m)]) > MOTION_SHARE]
    translations = len(null) - len(free)
    free += {0: [], 1: ["translation in one direction"], 2: ["translation in x and y"]}[translations]
    return np.linalg.qr(motions @ null.T)[0], free


class DatumConditions(Model):
    """Linear conditions c = Σ_b C_bᵀ (x_b − x₀_b) over point blocks (the inner constraints).

    Taken from the start x₀ so that no large coordinates cancel in the sum.
    """

    kind = "datum condition"

    def __init__(self, matrices, origins):
        self.matrices = [np.asarray(m, dtype=float) for m in matrices]   # one (k, 2) per block
        self.origins = [np.asarray(o, dtype=float) for o in origins]

    def evaluate(self, *points):
        return (sum(m @ (p - o) for m, p, o in zip(self.matrices, points, self.origins)),
                [m.copy() for m in self.matrices])


class InnerConstraintResult(AdjustmentResult):
    """An :class:`~adjust.engine.result.AdjustmentResult` whose parameter covariances are S M⁻¹ Sᵀ."""

    def __init__(self, adjustment, solution, motions, conditions, free=()):
        super().__init__(adjustment, solution)
        self.motions, self.conditions = motions, conditions
        #: the motions the observations left free, which the conditions fix (:func:`plane_motions`)
        self.free = tuple(free)

    @cached_property
    def covariance_inner(self):
        """Σ_C = S Σ_M Sᵀ, S = I − G (CᵀG)⁻¹ Cᵀ: the covariance of the inner-constraint datum (σ0² Q_C)."""
        g, c = self.motions, self.conditions
        s = np.eye(len(g)) - g @ np.linalg.solve(c.T @ g, c.T)
        return s @ self.covariance_prior @ s.T

    def prior_block(self, rows, cols):
        """Σ_C[rows, cols]: :meth:`AdjustmentResult.covariance` in the inner-constraint datum."""
        return self.covariance_inner[np.ix_(rows, cols)]


def _conditions(adjustment, x, network):
    """G (all parameters) and C (G on the constrained points' coordinates only) at x, and the condition group.

    The conditions remove the defect only if CᵀG (k × k) is regular: the constrained points must see every
    free motion (two points for a rotation, one for a translation).
    """
    motions, free = plane_motions(adjustment, x, network)
    if motions.shape[1] == 0:
        raise SingularConfigurationError("datum = 'inner' is for a network without datum, but this one has one "
                                         "(held or stochastic points): remove the datum line")
    points = [n for n in network.points + network.heights if n in adjustment.columns
              and (network.constrained is None or n in network.constrained)]
    conditions = np.zeros_like(motions)
    for n in points:
        conditions[adjustment.columns[n]] = motions[adjustment.columns[n]]
    singular = np.linalg.svd(conditions.T @ motions, compute_uv=False)
    if singular.min() <= DATUM_NULL * max(singular.max(), 1.0):
        names = ", ".join(dict.fromkeys(n.split(":")[1] for n in points)) or "none"
        raise DatumChoiceError(f"the datum points ({names}) do not fix the network's {', '.join(free)}: "
                               f"name points that the observations tie to every free motion (two or more)")
    values = adjustment.block_values(x)
    matrices = [conditions[adjustment.columns[n]].T for n in points]
    target = np.zeros(motions.shape[1])
    # σ of the conditions: any positive value gives the same solution; 1/‖Ã‖₂ keeps N + C W Cᵀ well scaled
    _, design = adjustment.linearize(x)
    sigma = 1.0 / np.linalg.norm(design, 2)
    group = ObservationGroup(DATUM_GROUP, DatumConditions(matrices, [values[n] for n in points]), tuple(points), target,
                             sigma ** 2 * np.eye(len(target)), tuple(f"c{i}" for i in range(len(target))))
    return motions, conditions, group, free


def solve_inner_constraints(adjustment, network, backend="gauss-newton", **options):
    """Solve a network without datum in the inner-constraint datum at its start values.

    ``network`` (:class:`NetworkBlocks`) names the points, orientations and scales the datum motions move;
    ``backend`` and ``options`` are those of :meth:`~adjust.engine.adjustment.Adjustment.solve`.

    Returns
    -------
    InnerConstraintResult
        Estimates closest to the start over all points (Cᵀ(x̂ − x₀) = 0), the statistics of the free
        network, covariances of minimum trace.
    """
    from adjust.engine.adjustment import Adjustment

    x0 = adjustment.start_vector()
    _, _, group, _ = _conditions(adjustment, x0, network)
    first = Adjustment(list(adjustment.blocks.values()), adjustment.groups + [group],
                       sigma0=adjustment.sigma0).solve(backend, **options)
    # again from the solution, the conditions linearised there (they hold: the estimate does not move)
    start = {name: first.value(name) for name in first.adjustment.columns}
    at_solution = adjustment.rescaled(start=start)
    x1 = at_solution.start_vector()
    motions, conditions, group, free = _conditions(at_solution, x1, network)
    final = Adjustment(list(at_solution.blocks.values()), at_solution.groups + [group], sigma0=adjustment.sigma0)
    from adjust.engine.backends import get_backend
    return InnerConstraintResult(final, get_backend(backend)(final, **options), motions, conditions, free)
