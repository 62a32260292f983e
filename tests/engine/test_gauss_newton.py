"""The one Gauss-Newton driver (adjust/engine/backends/gauss_newton.py): ``iterate`` on stacks of
independent problems, and the single path's backend as its stack of one."""

import numpy as np
import pytest

from adjust import Adjustment, ConvergenceError, Model, ObservationGroup, ParameterBlock
from adjust.engine import termination
from adjust.engine.backends.gauss_newton import NO_DECREASE, NOT_CONVERGED, UNUSABLE, gauss_newton, iterate


class CircleStack:
    """B circle fits as a stack: ρ_ij = ‖P_j − C_i‖ − R_i observed as 0 with σ = ``sigma``, core (x, y, R).

    ``wrong`` (B,) flips the sign of a problem's Jacobian (its step climbs the cost: no decreasing step);
    ``singular`` (B,) makes a problem's linearisation unusable.
    """

    def __init__(self, points, sigma, wrong, singular):
        self.points, self.sigma = points, sigma
        self.wrong, self.singular = np.asarray(wrong), np.asarray(singular)

    def residuals(self, core):
        d = self.points[None] - core[:, None, :2]
        return (np.linalg.norm(d, axis=2) - core[:, 2:3]) / self.sigma, d

    def cost(self, idx, core, landmarks):
        e, _ = self.residuals(core)
        return (e * e).sum(axis=1)

    def linearize(self, idx, core, landmarks):
        rows = np.arange(len(core)) if idx is None else idx
        e, d = self.residuals(core)
        design = np.concatenate([-d / np.linalg.norm(d, axis=2)[..., None], -np.ones(e.shape + (1,))], axis=2)
        design = design / self.sigma * np.where(self.wrong[rows], -1.0, 1.0)[:, None, None]
        return Linearization(design, -e, ~self.singular[rows])


class Linearization:
    """Dense normal equations of each problem: δ = −(AᵀA)⁻¹Aᵀe, σ_i = √(AᵀA)⁻¹_ii."""

    def __init__(self, design, misclosure, usable):
        self.design, self.misclosure, self.usable = design, misclosure, usable
        self.inverse = np.linalg.inv(np.swapaxes(design, 1, 2) @ design)

    def step(self):
        gradient = (np.swapaxes(self.design, 1, 2) @ self.misclosure[..., None])[..., 0]
        return (self.inverse @ gradient[..., None])[..., 0], np.zeros((len(gradient), 0, 1))

    def step_ratio(self, core_step, landmark_step, rows=None):
        sigma = np.sqrt(np.einsum("bii->bi", self.inverse))
        return np.max(np.abs(core_step) / (sigma if rows is None else sigma[rows]), axis=1)

    def predicted(self, core_step, landmark_step):
        change = (self.design @ core_step[..., None])[..., 0]
        return (change * change).sum(axis=1)


POINTS = 5 * np.column_stack([np.cos(np.linspace(0, 6, 7)), np.sin(np.linspace(0, 6, 7))]) + [1.0, 2.0]


def _run(starts, wrong=None, singular=None, **options):
    count = len(starts)
    model = CircleStack(POINTS, 0.01, np.zeros(count, bool) if wrong is None else wrong,
                        np.zeros(count, bool) if singular is None else singular)
    core = np.array(starts, dtype=float)
    run = iterate(model, core, np.zeros((count, 0, 1)), **options)
    return run, core


def test_each_problem_of_a_stack_iterates_as_if_alone():
    """Problems share the arrays, not the decisions: a stack's iterations, statuses and estimates equal each
    problem's run alone, bit for bit, whatever else (diverging, unusable) is in the stack."""
    starts = [[0.0, 0.0, 1.0], [1.5, 2.5, 4.0], [3.0, -1.0, 9.0], [0.0, 0.0, 1.0], [1.0, 1.0, 1.0]]
    wrong, singular = np.array([False, False, False, True, False]), np.array([False, False, False, False, True])
    run, core = _run(starts, wrong, singular)
    for b in range(len(starts)):
        alone, alone_core = _run(starts[b:b + 1], wrong[b:b + 1], singular[b:b + 1])
        assert run.iterations[b] == alone.iterations[0] and run.status[b] == alone.status[0]
        assert run.failure[b] == alone.failure[0]
        np.testing.assert_array_equal(core[b], alone_core[0])
    np.testing.assert_allclose(core[:3], [[1.0, 2.0, 5.0]] * 3, atol=1e-9)     # the circle through POINTS
    assert list(run.failure) == [0, 0, 0, NO_DECREASE, UNUSABLE] and list(run.failed) == [False] * 3 + [True] * 2
    assert set(run.status[:3]) <= {termination.STEP_BELOW_XTOL, termination.COST_BELOW_FTOL}


def test_a_problem_out_of_iterations_is_given_up_with_its_last_step():
    run, core = _run([[0.0, 0.0, 1.0], [1.0, 2.0, 5.0]], max_iterations=2)
    assert run.failure[0] == NOT_CONVERGED and run.iterations[0] == 2 and run.ratio[0] > termination.XTOL
    assert run.failure[1] == 0 and run.status[1] > 0          # started at the solution: stops at once


def test_the_observer_sees_every_step_taken():
    """``observe`` gets the problems that moved, their new cost and the step taken: the costs fall and the
    steps add up to the estimate's change."""
    seen = []
    starts = np.array([[0.0, 0.0, 1.0], [3.0, -1.0, 9.0]])
    run, core = _run(starts, observe=lambda rows, it, cost, ratio, step, _: seen.append((rows.copy(), cost.copy(),
                                                                                        step.copy())))
    for b in range(2):
        costs = [c[list(r).index(b)] for r, c, _ in seen if b in r]
        steps = sum(s[list(r).index(b)] for r, _, s in seen if b in r)
        assert len(costs) == run.iterations[b]
        assert all(later <= earlier * (1 + 1e-12) for earlier, later in zip(costs, costs[1:]))
        np.testing.assert_allclose(starts[b] + steps, core[b], rtol=1e-12)


class Circle(Model):
    """ρ_i = ‖P_i − C‖ − R + ``offset`` (NaN: the step is NaN) with its Jacobian times ``sign`` (−1: a wrong one)."""

    def __init__(self, points, sign=1.0, offset=0.0):
        self.points, self.sign, self.offset = np.asarray(points, float), sign, offset

    def predict(self, centre, radius):
        return np.linalg.norm(self.points - centre, axis=1) - radius[0] + self.offset

    def jacobian(self, centre, radius):
        d = self.points - centre
        return [self.sign * -d / np.linalg.norm(d, axis=1)[:, None], self.sign * -np.ones((len(d), 1))]


def _circle_adjustment(sign=1.0, offset=0.0, start=(0.0, 0.0, 1.0)):
    group = ObservationGroup("circle", Circle(POINTS, sign, offset), ("c", "R"), np.zeros(len(POINTS)),
                             1e-4 * np.eye(len(POINTS)), tuple("abcdefg"))
    return Adjustment([ParameterBlock("c", list(start[:2]), ("x", "y")), ParameterBlock("R", [start[2]], ("R",))],
                      [group])


def test_the_single_path_is_the_driver_on_a_stack_of_one():
    """gauss_newton of an adjustment: the driver's iterations, estimate and costs, and its final linearisation."""
    run = gauss_newton(_circle_adjustment())
    stack, core = _run([[0.0, 0.0, 1.0]])
    assert run.iterations == stack.iterations[0]
    assert run.message == termination.MESSAGES[int(stack.status[0])]
    np.testing.assert_allclose(run.x, core[0], rtol=1e-12)
    assert run.cost_history[0] > run.cost_history[-1] and len(run.cost_history) == run.iterations + 1
    misclosure, _ = run.linearization
    assert float(misclosure @ misclosure) == pytest.approx(run.cost_history[-1], rel=1e-9)


def test_the_single_path_says_why_it_gave_up():
    """Each failure of the driver is the single path's ConvergenceError, with the iteration and step."""
    with pytest.raises(ConvergenceError, match=r"no step reduces the cost at iteration 1 \(cost .*, step .* σ\)"):
        gauss_newton(_circle_adjustment(sign=-1.0))
    with pytest.raises(ConvergenceError, match=r"no convergence in 2 iterations \(last step .* σ"):
        gauss_newton(_circle_adjustment(), max_iterations=2)
    with pytest.raises(ConvergenceError, match="the iteration produced a non-finite step at iteration 1"):
        gauss_newton(_circle_adjustment(offset=np.nan))


def test_progress_is_called_after_each_step_with_the_cost_after_it():
    seen = []
    run = gauss_newton(_circle_adjustment(), progress=lambda *row: seen.append(row))
    assert [row[0] for row in seen] == list(range(1, run.iterations + 1))
    assert [row[1] for row in seen] == list(run.cost_history[1:])


class Arctangent(Model):
    """atan(x) observed as 0, twice: Gauss-Newton from |x| > 1.39 overshoots to the other side each step."""

    def predict(self, x):
        return np.full(2, np.arctan(x[0]))

    def jacobian(self, x):
        return [np.full((2, 1), 1 / (1 + x[0] ** 2))]


def test_the_diagnosis_gets_the_last_two_steps():
    """Out of iterations while each step reverses the last: the diagnosis is given both and names a two-cycle
    (with one step only it could not); with enough iterations the relaxed steps converge."""
    adjustment = Adjustment([ParameterBlock("a", [10.0], ("x",))],
                            [ObservationGroup("g", Arctangent(), ("a",), np.zeros(2), 1e-4 * np.eye(2), ("1", "2"))])
    with pytest.raises(ConvergenceError, match=r"no convergence in 3 iterations .*a two-cycle, cos -1\.000\) in a"):
        gauss_newton(adjustment, max_iterations=3)
    assert gauss_newton(adjustment).converged
