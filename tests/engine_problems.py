"""Small adjustment problems without any photo model, for the engine's own tests.

A straight line, parallel lines with a common slope (a block to eliminate), a levelling network and a
circle: each built from fixed-seed data as an :class:`adjust.Adjustment` of tiny :class:`adjust.Model`
subclasses, so that the engine is checked against numpy and scipy alone.  Used by
tests/engine/test_engine_fits.py (Gauss-Newton) and tests/engine/test_backends_ceres.py (Ceres, in its child process).
"""

import numpy as np
from scipy.optimize import least_squares

from adjust import Adjustment, Model, ObservationGroup, ParameterBlock


class Line(Model):
    """y = a + b t at the abscissae ``t``, one block (a, b)."""

    kind = "line"

    def __init__(self, t):
        self.t = np.asarray(t, dtype=float)

    def evaluate(self, ab):
        return ab[0] + ab[1] * self.t, [np.column_stack([np.ones_like(self.t), self.t])]


class Intercept(Model):
    """y = a + b t with the intercept a and the slope b in two blocks (a, then b)."""

    kind = "line"

    def __init__(self, t):
        self.t = np.asarray(t, dtype=float)

    def evaluate(self, a, b):
        return a[0] + b[0] * self.t, [np.ones((self.t.size, 1)), self.t[:, None]]


class HeightDifference(Model):
    """Δh = H_to − H_from, the observation of one levelling line (blocks: from, to)."""

    kind = "levelling"

    def evaluate(self, start, end):
        return end - start, [-np.ones((1, 1)), np.ones((1, 1))]


class Distance(Model):
    """The distance ‖p_to − p_from‖ between two plane points (blocks: from, to)."""

    kind = "distance"

    def evaluate(self, start, end):
        d = end - start
        length = np.hypot(*d)
        return np.array([length]), [-(d / length)[None, :], (d / length)[None, :]]


class CircleDistance(Model):
    """‖p_i − c‖ − R of the points p_i (blocks: centre c, radius R), each observed as 0."""

    kind = "circle"

    def __init__(self, points):
        self.points = np.asarray(points, dtype=float)

    def evaluate(self, centre, radius):
        d = self.points - centre
        length = np.hypot(d[:, 0], d[:, 1])
        return length - radius[0], [-d / length[:, None], -np.ones((len(d), 1))]


def line_data(n=12, seed=1):
    """(t, y, σ): a line y = 2 + 0.5 t with noise of varying σ."""
    rng = np.random.default_rng(seed)
    t = np.linspace(0.0, 10.0, n)
    sigma = 0.05 + 0.1 * rng.random(n)
    return t, 2.0 + 0.5 * t + sigma * rng.standard_normal(n), sigma


def line_adjustment(t, y, sigma, linear_solver="dense"):
    block = ParameterBlock("line", [0.0, 0.0], ("a", "b"))
    group = ObservationGroup("y", Line(t), ("line",), y, np.diag(sigma ** 2), tuple(f"y{i}" for i in range(len(t))))
    return Adjustment([block], [group], linear_solver=linear_solver)


def parallel_lines(lines=4, n=6, seed=2, linear_solver="dense"):
    """Lines y_k = a_k + b t with one slope b: (adjustment, design A, observations l, σ).

    Each intercept a_k is seen by its own line only, so the Schur path can eliminate every a_k.
    """
    rng = np.random.default_rng(seed)
    t = np.linspace(-3.0, 4.0, n)
    blocks = [ParameterBlock(f"a{k}", [0.0], ("a",)) for k in range(lines)] + [ParameterBlock("b", [0.0], ("b",))]
    groups, rows, values, sigmas = [], [], [], []
    for k in range(lines):
        sigma = 0.1 * (1 + k) * np.ones(n)
        y = 1.0 + k - 0.7 * t + sigma * rng.standard_normal(n)
        groups.append(ObservationGroup(f"line{k}", Intercept(t), (f"a{k}", "b"), y, np.diag(sigma ** 2),
                                       tuple(f"y{i}" for i in range(n))))
        a = np.zeros((n, lines + 1))
        a[:, k], a[:, lines] = 1.0, t
        rows.append(a)
        values.append(y)
        sigmas.append(sigma)
    adjustment = Adjustment(blocks, groups, linear_solver=linear_solver, eliminate=[f"a{k}" for k in range(lines)])
    return adjustment, np.vstack(rows), np.concatenate(values), np.concatenate(sigmas)


#: A levelling network: bench mark A (H = 100 m, held) and points B, C, D; each line
#: (from, to, Δh [m], length [km]) with σ = 1 mm/√km.
LEVELLING_LINES = (("A", "B", 2.512, 1.2), ("B", "C", -1.030, 0.8), ("C", "D", 3.254, 1.5), ("D", "A", -4.733, 2.0),
                   ("A", "C", 1.485, 1.6), ("B", "D", 2.220, 1.1))
LEVELLING_POINTS = ("B", "C", "D")
BENCH_MARK = 100.0


def levelling_adjustment(linear_solver="dense", fixed=True):
    """The levelling network of :data:`LEVELLING_LINES`; ``fixed=False``: A is a free point too."""
    blocks = [ParameterBlock("A", [BENCH_MARK], ("H",), status="fixed" if fixed else "free")]
    blocks += [ParameterBlock(p, [BENCH_MARK], ("H",)) for p in LEVELLING_POINTS]
    groups = [ObservationGroup(f"{a}-{b}", HeightDifference(), (a, b), [dh], [[(0.001 ** 2) * km]], ("dh",))
              for a, b, dh, km in LEVELLING_LINES]
    return Adjustment(blocks, groups, linear_solver=linear_solver)


def circle_data(n=15, seed=3):
    """(points, σ): points near the circle of centre (3, −1) and radius 5 on an arc of 240°, σ = 0.02."""
    rng = np.random.default_rng(seed)
    angle = np.linspace(0.0, 4 * np.pi / 3, n)
    radial = 5.0 + 0.02 * rng.standard_normal(n)
    return np.column_stack([3.0 + radial * np.cos(angle), -1.0 + radial * np.sin(angle)]), 0.02


def circle_adjustment(points, sigma, linear_solver="dense"):
    blocks = [ParameterBlock("centre", [2.0, 0.0], ("x", "y")), ParameterBlock("radius", [4.0], ("R",))]
    group = ObservationGroup("circle", CircleDistance(points), ("centre", "radius"), np.zeros(len(points)),
                             sigma ** 2 * np.eye(len(points)), tuple(f"p{i}" for i in range(len(points))))
    return Adjustment(blocks, [group], linear_solver=linear_solver)


def circle_residuals(points, sigma):
    """The whitened residual function of the circle fit, for scipy.optimize.least_squares."""
    def residuals(x):
        return (np.hypot(points[:, 0] - x[0], points[:, 1] - x[1]) - x[2]) / sigma
    return residuals


#: A free plane network: five points (approximate coordinates [m]) and all ten distances between them.
NETWORK_POINTS = {"P1": (0.0, 0.0), "P2": (100.0, 5.0), "P3": (130.0, 90.0), "P4": (40.0, 120.0), "P5": (-20.0, 60.0)}


def distance_network(seed=4, sigma=0.003):
    """(adjustment, {(from, to): observed distance}, σ) of :data:`NETWORK_POINTS`, no point held.

    The distances are those of the approximate coordinates moved by a few centimetres, with noise σ;
    the start is the approximate coordinates (so x̂ − x₀ is a few centimetres).
    """
    rng = np.random.default_rng(seed)
    names = list(NETWORK_POINTS)
    truth = {n: np.array(NETWORK_POINTS[n]) + 0.05 * rng.standard_normal(2) for n in names}
    pairs = [(a, b) for i, a in enumerate(names) for b in names[i + 1:]]
    observed = {(a, b): float(np.hypot(*(truth[b] - truth[a])) + sigma * rng.standard_normal()) for a, b in pairs}
    blocks = [ParameterBlock(n, NETWORK_POINTS[n], ("x", "y")) for n in names]
    groups = [ObservationGroup(f"{a}-{b}", Distance(), (a, b), [d], [[sigma ** 2]], ("d",))
              for (a, b), d in observed.items()]
    return Adjustment(blocks, groups), observed, sigma


def circle_jacobian(points, sigma):
    """The Jacobian of :func:`circle_residuals` (analytic, so that the covariance compares to rounding)."""
    def jacobian(x):
        d = points - x[:2]
        length = np.hypot(d[:, 0], d[:, 1])
        return np.column_stack([-d / length[:, None], -np.ones(len(d))]) / sigma
    return jacobian


def scipy_circle_fit():
    """scipy's fit of :func:`circle_data`: (x = centre and radius, covariance (JᵀJ)⁻¹ σ̂0², σ̂0²)."""
    points, sigma = circle_data()
    fit = least_squares(circle_residuals(points, sigma), [2.0, 0.0, 4.0], jac=circle_jacobian(points, sigma),
                        method="lm", xtol=1e-15, ftol=1e-15, gtol=1e-15)
    variance_factor = 2 * fit.cost / (len(points) - 3)
    return fit.x, variance_factor * np.linalg.inv(fit.jac.T @ fit.jac), variance_factor
