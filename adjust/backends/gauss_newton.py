"""Gauss-Newton iteration with a backtracking safeguard.

Each iteration solves the linearised, whitened problem for the step δ and
accepts the largest step x + 2⁻ᵏ δ (k = 0 … 30) that does not increase the cost
ẽᵀẽ.  Convergence is declared when

* the step is negligible against the precision of the parameters,
  ``max_i |δ_i| / σ_i < xtol`` with σ_i the a-priori standard deviations
  (scale-free: it compares a change with the uncertainty of the same
  quantity), or
* the cost no longer decreases, ``|Δcost| ≤ ftol · cost``, while the step is
  already below 10⁻⁶ σ.

Reference: Å. Björck, *Numerical Methods for Least Squares Problems*, SIAM
1996, §9.2 (Gauss-Newton with line search).
"""

from __future__ import annotations

import numpy as np

from ..errors import ConvergenceError
from ..linalg import NormalEquations
from . import Solution

__all__ = ["gauss_newton"]


def gauss_newton(adjustment, *, max_iterations=50, xtol=1e-10, ftol=1e-14):
    """Solve ``adjustment`` by Gauss-Newton; returns a :class:`Solution`."""
    labels = adjustment.parameter_labels
    x = adjustment.start_vector()
    misclosure, design = adjustment.linearize(x)
    cost = float(misclosure @ misclosure)
    history = [cost]
    for iteration in range(1, max_iterations + 1):
        normal = NormalEquations(design, labels)
        step = normal.solve(misclosure)
        sigma = np.sqrt(np.diag(normal.inverse()))
        ratio = float(np.max(np.abs(step) / sigma)) if step.size else 0.0
        if not np.all(np.isfinite(step)):
            raise ConvergenceError(f"the iteration produced a non-finite step at iteration {iteration}")
        for halving in range(31):
            trial = x + step * 0.5 ** halving
            trial_cost = adjustment.cost(trial)
            if np.isfinite(trial_cost) and trial_cost <= cost * (1 + 1e-12) + 1e-300:
                break
        else:
            if ratio < 1e-6:  # already at the numerical floor of the minimum
                return Solution(x, iteration, True, "converged (cost at its numerical floor)", tuple(history))
            raise ConvergenceError(
                f"no step reduces the cost at iteration {iteration} (cost {cost:.6g}, "
                f"step {ratio:.3g} σ): the initial values are too far from a solution")
        x = trial
        previous, cost = cost, trial_cost
        history.append(cost)
        misclosure, design = adjustment.linearize(x)
        if ratio < xtol:
            return Solution(x, iteration, True, "converged (parameter change below xtol·σ)", tuple(history))
        if abs(previous - cost) <= ftol * cost and ratio < 1e-6:
            return Solution(x, iteration, True, "converged (relative cost change below ftol)", tuple(history))
    raise ConvergenceError(
        f"no convergence in {max_iterations} iterations (last step {ratio:.3g} σ, cost {cost:.6g})")
