"""Gauss-Newton iteration with a backtracking safeguard.

Each iteration solves the linearised, whitened problem for the step δ and
takes the largest step x + 2⁻ᵏ δ the line search of
:mod:`adjust.engine.termination` accepts (no increase of the cost ẽᵀẽ, or a
predicted decrease ‖Ã δ‖² below the cost's rounding noise), and stops by that
module's rules: the step negligible against the precision of the parameters,
``max_i |δ_i| / σ_i < xtol`` with σ_i the a-priori standard deviations
(scale-free: it compares a change with the uncertainty of the same quantity;
or below the float spacing of the parameters, when that is larger) — on the
sparse path its upper bound ‖Ã δ‖ = √(δᵀ N δ) ≥ |δ_i|/σ_i (Cauchy-Schwarz),
which needs no diagonal of N⁻¹ — or the cost no longer changing,
``|Δcost| ≤ ftol · cost``, while the step is already below
:data:`~adjust.engine.termination.FLAT_STEP` σ.

Reference: Å. Björck, *Numerical Methods for Least Squares Problems*, SIAM
1996, §9.2 (Gauss-Newton with line search).
"""

from __future__ import annotations

import numpy as np

from adjust.errors import ConvergenceError
from adjust.engine import termination
from adjust.engine.backends.diagnosis import non_convergence
from adjust.engine.backends.run import SolverRun

__all__ = ["gauss_newton"]


#: the options :func:`gauss_newton` takes (a misspelt one is refused by name, not by a TypeError)
OPTIONS = ("max_iterations", "xtol", "ftol", "progress")


def gauss_newton(adjustment, *, max_iterations=termination.MAX_ITERATIONS, xtol=termination.XTOL,
                 ftol=termination.FTOL, progress=None):
    """Solve ``adjustment`` by Gauss-Newton; returns a :class:`~adjust.engine.backends.run.SolverRun`.

    ``progress``: called as ``progress(iteration, cost, step)`` after each step taken (the cost vᵀΣ⁻¹v after
    it, the full step's size in σ), e.g. the command line's line on stderr; None: nothing is called.
    """
    x = adjustment.start_vector()
    misclosure, design = adjustment.linearize(x)
    cost = float(misclosure @ misclosure)
    history = [cost]
    taken, ratios = [], []      # the last two steps taken and every step's size, to say why it did not converge
    relax = 1.0                 # the factor of the step, below 1 while it would run a two-cycle (termination.relaxation)
    for iteration in range(1, max_iterations + 1):
        normal = adjustment.normal_equations(design)
        step = normal.solve(misclosure)
        if not np.all(np.isfinite(step)):
            raise ConvergenceError(f"the iteration produced a non-finite step at iteration {iteration}")
        before = taken[-1] if taken else np.zeros_like(step)
        relax = float(termination.relaxation(float(step @ before), float(np.linalg.norm(step) * np.linalg.norm(before)),
                                             relax))
        ratio = normal.step_ratio(step)     # of the full Gauss-Newton step: what stops the iteration
        step = relax * step
        ratios.append(ratio)
        predicted = float(np.linalg.norm(design @ step)) ** 2    # ‖Ã δ‖², the linear model's decrease
        for halving in range(termination.HALVINGS + 1):
            trial = x + step * 0.5 ** halving
            trial_cost = adjustment.cost(trial)
            if termination.step_accepted(trial_cost, cost, predicted, halving):
                break
        else:
            if termination.at_cost_floor(ratio):
                status = termination.COST_AT_FLOOR
                return SolverRun(x, iteration, True, termination.MESSAGES[status], tuple(history),
                                 linearization=(misclosure, design))
            raise ConvergenceError(
                f"no step reduces the cost at iteration {iteration} (cost {cost:.6g}, "
                f"step {ratio:.3g} σ): the initial values are too far from a solution")
        taken = [taken[-1], trial - x] if taken else [trial - x]
        x = trial
        previous, cost = cost, trial_cost
        history.append(cost)
        if progress is not None:
            progress(iteration, cost, ratio)
        misclosure, design = adjustment.linearize(x)
        resolution = normal.step_ratio(termination.SPACING * np.abs(x))
        status = int(termination.termination_status(ratio, resolution, previous, cost, xtol, ftol))
        if status:
            return SolverRun(x, iteration, True, termination.MESSAGES[status], tuple(history),
                             linearization=(misclosure, design))
    raise non_convergence(adjustment, normal, x, taken, ratios, history,
                          f"no convergence in {max_iterations} iterations (last step {ratio:.3g} σ, cost {cost:.6g})")

