"""Gauss-Newton iteration with a backtracking safeguard: one driver for one adjustment and for stacks.

:func:`iterate` runs the iteration on a stack of B problems, each to its own solution; :func:`gauss_newton`
is the single path's backend, the same driver on a stack of one (:class:`AdjustmentModel`).  Each iteration
solves the linearised, whitened problem for the step δ and takes the largest step x + 2⁻ᵏ δ the line search
of :mod:`adjust.engine.termination` accepts (no increase of the cost ẽᵀẽ, or a predicted decrease ‖Ã δ‖²
below the cost's rounding noise), and stops by that module's rules: the step negligible against the
precision of the parameters, ``max_i |δ_i| / σ_i < xtol`` with σ_i the a-priori standard deviations
(scale-free: it compares a change with the uncertainty of the same quantity; or below the float spacing of
the parameters, when that is larger) — on the sparse path its upper bound ‖Ã δ‖ = √(δᵀ N δ) ≥ |δ_i|/σ_i
(Cauchy-Schwarz), which needs no diagonal of N⁻¹ — or the cost no longer changing,
``|Δcost| ≤ ftol · cost``, while the step is already below :data:`~adjust.engine.termination.FLAT_STEP` σ.
A step that reverses the last one is relaxed (:func:`~adjust.engine.termination.relaxation`).

Reference: Å. Björck, *Numerical Methods for Least Squares Problems*, SIAM 1996, §9.2 (Gauss-Newton with
line search); the shared driver after GTSAM's ``NonlinearOptimizer::defaultOptimize``.
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np

from adjust.errors import ConvergenceError
from adjust.engine import termination
from adjust.engine.backends.diagnosis import non_convergence
from adjust.engine.backends.run import SolverRun

__all__ = ["gauss_newton", "iterate", "Iteration", "AdjustmentModel", "UNUSABLE", "NO_DECREASE", "NOT_CONVERGED"]


#: the options :func:`gauss_newton` takes (a misspelt one is refused by name, not by a TypeError)
OPTIONS = ("max_iterations", "xtol", "ftol", "progress")

#: why :func:`iterate` gave a problem up (``Iteration.failure``; 0: it did not): a step not finite or a
#: linearisation the model calls unusable (singular), no decreasing step, no convergence in max_iterations
UNUSABLE, NO_DECREASE, NOT_CONVERGED = 1, 2, 3


class Iteration(NamedTuple):
    """What :func:`iterate` did with each problem of its stack (arrays of B)."""

    iterations: np.ndarray      # the iterations run
    status: np.ndarray          # the stopping rule met, a key of termination.MESSAGES (0: none)
    failed: np.ndarray          # given up (failure ≠ 0)
    failure: np.ndarray         # why: UNUSABLE, NO_DECREASE, NOT_CONVERGED (0: not failed)
    ratio: np.ndarray           # the last full step's max |δ_i|/σ_i


def iterate(model, core, landmarks, *, max_iterations=termination.MAX_ITERATIONS, xtol=termination.XTOL,
            ftol=termination.FTOL, observe=None):
    """The Gauss-Newton iteration of a stack of problems, each to its least-squares solution.

    ``core`` (B, k) the unknowns kept and ``landmarks`` (B, n, d) those a stack eliminates, both updated in
    place.  ``model`` gives ``cost(idx, core, landmarks)`` (B,) and ``linearize(idx, core, landmarks)``,
    whose result gives ``step()`` → (δcore, δlandmarks) (the full Gauss-Newton step), ``step_ratio(δcore,
    δlandmarks, rows=None)`` → max_i |δ_i|/σ_i of each problem (of its ``rows``), ``predicted(δcore,
    δlandmarks)`` → ‖Ã δ‖² and ``usable`` (B,) bool (well conditioned); ``idx`` None means every problem.
    ``observe(rows, iteration, cost, ratio, δcore, δlandmarks)``, if given, is called after each iteration
    with the problems that moved (when any did), their new cost, their full step's ratio and the step taken.

    Returns an :class:`Iteration`; a problem that fails (unusable, no decreasing step, not converging, not
    finite) is flagged, not raised.
    """
    count, k = core.shape
    iterations = np.zeros(count, dtype=int)
    status = np.zeros(count, dtype=int)
    failure = np.zeros(count, dtype=int)
    last_ratio = np.full(count, np.nan)
    active = np.arange(count)
    # the step taken last (core unknowns, landmarks) and the relaxation factor of each problem
    taken_core, taken_landmarks = np.zeros((count, k)), np.zeros_like(landmarks)
    relax = np.ones(count)
    with np.errstate(all="ignore"):
        cost = model.cost(None, core, landmarks)
        lin = model.linearize(None, core, landmarks)
        for iteration in range(1, max_iterations + 1):
            if not active.size:
                break
            iterations[active] = iteration
            step, d_landmarks = lin.step()
            ratio = lin.step_ratio(step, d_landmarks)             # of the full step: what stops the iteration
            last_ratio[active] = ratio
            before_core, before_landmarks = taken_core[active], taken_landmarks[active]
            dot = (step * before_core).sum(axis=1) + (d_landmarks * before_landmarks).sum(axis=(1, 2))
            norms = (np.sqrt((step * step).sum(axis=1) + (d_landmarks * d_landmarks).sum(axis=(1, 2)))
                     * np.sqrt((before_core * before_core).sum(axis=1) + (before_landmarks ** 2).sum(axis=(1, 2))))
            relax[active] = termination.relaxation(dot, norms, relax[active])
            step, d_landmarks = relax[active][:, None] * step, relax[active][:, None, None] * d_landmarks
            predicted = lin.predicted(step, d_landmarks)          # ‖Ã δ‖², the decrease the linear model predicts
            bad = ~np.isfinite(ratio) | ~np.all(np.isfinite(step), axis=1) | ~lin.usable
            # line search: the largest 2⁻ʰ step that does not increase the cost, problem by problem
            accepted = np.zeros(len(active), dtype=bool)
            new_cost = np.full(len(active), np.nan)
            factor = np.ones(len(active))
            for halving in range(termination.HALVINGS + 1):
                todo = np.flatnonzero(~accepted & ~bad)
                if not todo.size:
                    break
                f = 0.5 ** halving
                t = active[todo]
                trial = model.cost(t, core[t] + f * step[todo], landmarks[t] + f * d_landmarks[todo])
                ok = termination.step_accepted(trial, cost[t], predicted[todo], halving)
                accepted[todo[ok]] = True
                new_cost[todo[ok]] = trial[ok]
                factor[todo[ok]] = f
            floor = ~accepted & ~bad & termination.at_cost_floor(ratio)
            status[active[floor]] = termination.COST_AT_FLOOR
            failure[active[~accepted & ~floor & bad]] = UNUSABLE
            failure[active[~accepted & ~floor & ~bad]] = NO_DECREASE
            move = np.flatnonzero(accepted)
            m, f = active[move], factor[move][:, None]
            core[m] += f * step[move]
            landmarks[m] += f[:, :, None] * d_landmarks[move]
            taken_core[m], taken_landmarks[m] = f * step[move], f[:, :, None] * d_landmarks[move]
            previous, cost[m] = cost[m], new_cost[move]
            if observe is not None and m.size:
                observe(m, iteration, cost[m], ratio[move], taken_core[m], taken_landmarks[m])
            # the float spacing of the parameters, in σ: a step below it is rounding
            resolution = lin.step_ratio(termination.SPACING * np.abs(core[m]),
                                        termination.SPACING * np.abs(landmarks[m]), rows=move)
            done = termination.termination_status(ratio[move], resolution, previous, cost[m], xtol, ftol)
            status[m[done > 0]] = done[done > 0]
            active = m[done == 0]
            if active.size:
                lin = model.linearize(active, core[active], landmarks[active])
        failure[active] = NOT_CONVERGED
    return Iteration(iterations, status, failure != 0, failure, last_ratio)


class AdjustmentModel:
    """One :class:`~adjust.engine.adjustment.Adjustment` as :func:`iterate` sees it: a stack of one, its
    parameter vector the core (1, u), nothing eliminated; the normal equations are the adjustment's (dense,
    Schur or sparse), their singularity raised there, naming the parameters."""

    def __init__(self, adjustment):
        self.adjustment = adjustment
        self.point = None           # (x, misclosure, design) of the last linearisation
        self.normal = None          # the normal equations of the last step solved (for the diagnosis)

    def linearization_at(self, x):
        """(misclosure, design) at ``x``, once per point."""
        if self.point is None or not np.array_equal(self.point[0], x):
            self.point = (x.copy(), *self.adjustment.linearize(x))
        return self.point[1:]

    def cost(self, idx, core, landmarks):
        """ẽᵀẽ (1,); at the start (``idx`` None) from the linearisation the driver asks for next."""
        if idx is None:
            misclosure, _ = self.linearization_at(core[0])
            return np.array([float(misclosure @ misclosure)])
        return np.array([self.adjustment.cost(x) for x in core])

    def linearize(self, idx, core, landmarks):
        return _AdjustmentLinearization(self, *self.linearization_at(core[0]))


class _AdjustmentLinearization:
    """The adjustment's whitened linearisation at one point, its normal equations formed on first use."""

    usable = np.array([True])       # a singular matrix raises in its solve, naming the parameters

    def __init__(self, model, misclosure, design):
        self.model, self.misclosure, self.design = model, misclosure, design
        self.normal = None

    def step(self):
        self.normal = self.model.normal = self.model.adjustment.normal_equations(self.design)
        return self.normal.solve(self.misclosure)[None, :], np.zeros((1, 0, 1))

    def step_ratio(self, core_step, landmark_step, rows=None):
        return np.array([self.normal.step_ratio(step) for step in core_step])      # of none or one

    def predicted(self, core_step, landmark_step):
        return np.array([float(np.linalg.norm(self.design @ step)) ** 2 for step in core_step])


def gauss_newton(adjustment, *, max_iterations=termination.MAX_ITERATIONS, xtol=termination.XTOL,
                 ftol=termination.FTOL, progress=None):
    """Solve ``adjustment`` by Gauss-Newton (:func:`iterate` on a stack of one); returns a
    :class:`~adjust.engine.backends.run.SolverRun`, or raises :class:`~adjust.errors.ConvergenceError` saying why.

    ``progress``: called as ``progress(iteration, cost, step)`` after each step taken (the cost vᵀΣ⁻¹v after
    it, the full step's size in σ), e.g. the command line's line on stderr; None: nothing is called.
    """
    model = AdjustmentModel(adjustment)
    x = np.array(adjustment.start_vector(), dtype=float)[None, :]
    history, ratios, taken = [], [], []     # the costs, every step's size and the last two steps taken

    def observe(rows, iteration, cost, ratio, step, _):
        history.append(float(cost[0]))
        ratios.append(float(ratio[0]))
        taken[:] = [*taken[-1:], step[0].copy()]
        if progress is not None:
            progress(iteration, float(cost[0]), float(ratio[0]))

    history.append(float(model.cost(None, x, None)[0]))
    run = iterate(model, x, np.zeros((1, 0, 1)), max_iterations=max_iterations, xtol=xtol, ftol=ftol,
                  observe=observe)
    iteration, ratio, failure, x = int(run.iterations[0]), float(run.ratio[0]), int(run.failure[0]), x[0]
    if failure == UNUSABLE:
        raise ConvergenceError(f"the iteration produced a non-finite step at iteration {iteration}")
    if failure == NO_DECREASE:
        raise ConvergenceError(
            f"no step reduces the cost at iteration {iteration} (cost {history[-1]:.6g}, "
            f"step {ratio:.3g} σ): the initial values are too far from a solution")
    if failure == NOT_CONVERGED:
        raise non_convergence(adjustment, model.normal, x, taken, ratios, history,
                              f"no convergence in {max_iterations} iterations (last step {ratio:.3g} σ, "
                              f"cost {history[-1]:.6g})")
    return SolverRun(x, iteration, True, termination.MESSAGES[int(run.status[0])], tuple(history),
                     linearization=model.linearization_at(x))
