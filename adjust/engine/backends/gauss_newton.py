"""Gauss-Newton iteration with a backtracking safeguard.

Each iteration solves the linearised, whitened problem for the step δ and
accepts the largest step x + 2⁻ᵏ δ (k = 0 … 30) that does not increase the cost
ẽᵀẽ — unless the decrease the linear model predicts, ‖Ã δ‖², is below the cost's
rounding noise (:data:`COST_RESOLUTION`), when the full step is taken untested.  Convergence is declared when

* the step is negligible against the precision of the parameters,
  ``max_i |δ_i| / σ_i < xtol`` with σ_i the a-priori standard deviations
  (scale-free: it compares a change with the uncertainty of the same
  quantity; or below the float spacing 4ε|x_i| of the parameters, when that is
  larger) — on the sparse path its upper bound ‖Ã δ‖ = √(δᵀ N δ) ≥
  |δ_i|/σ_i (Cauchy-Schwarz), which needs no diagonal of N⁻¹ — or
* the cost no longer decreases, ``|Δcost| ≤ ftol · cost``, while the step is
  already below :data:`FLAT_STEP` σ.

Reference: Å. Björck, *Numerical Methods for Least Squares Problems*, SIAM
1996, §9.2 (Gauss-Newton with line search).
"""

from __future__ import annotations

import numpy as np

from adjust.errors import ConvergenceError
from adjust.engine.backends.run import SolverRun

__all__ = ["gauss_newton", "FLAT_STEP", "COST_RESOLUTION"]

#: A step (in σ) small enough to stop at once the cost no longer changes.  The cost cannot see
#: steps below √(ε·cost) σ ≈ 1e-7 σ, but the Gauss-Newton step itself is accurate to ~ε·√κ·‖ẽ‖
#: (1e-10 σ for κ = 1e10), so iterating on to 1e-8 σ costs one iteration and makes two
#: linear solvers (dense, Schur) agree to that level.
FLAT_STEP = 1e-8
#: Relative size of the cost's rounding noise: a predicted decrease below it is not tested by the line
#: search.  Residuals of angles near 2π or of coordinates of 10⁶ m with σ of millimetres carry relative
#: errors of 1e-16·|l|/σ ≈ 1e-10 into each term of ẽᵀẽ.
COST_RESOLUTION = 1e-10


def gauss_newton(adjustment, *, max_iterations=50, xtol=1e-10, ftol=1e-14):
    """Solve ``adjustment`` by Gauss-Newton; returns a :class:`~adjust.engine.backends.run.SolverRun`."""
    x = adjustment.start_vector()
    misclosure, design = adjustment.linearize(x)
    cost = float(misclosure @ misclosure)
    history = [cost]
    for iteration in range(1, max_iterations + 1):
        normal = adjustment.normal_equations(design)
        step = normal.solve(misclosure)
        if not np.all(np.isfinite(step)):
            raise ConvergenceError(f"the iteration produced a non-finite step at iteration {iteration}")
        ratio = normal.step_ratio(step)
        # the Gauss-Newton model's decrease of the cost, ‖Ã δ‖²; below the cost's rounding noise the
        # comparison of costs decides nothing, and the (accurate) step is taken as it is
        predicted = float(np.linalg.norm(design @ step)) ** 2
        for halving in range(31):
            trial = x + step * 0.5 ** halving
            trial_cost = adjustment.cost(trial)
            if np.isfinite(trial_cost) and (trial_cost <= cost * (1 + 1e-12) + 1e-300
                                            or (halving == 0 and predicted <= COST_RESOLUTION * cost)):
                break
        else:
            if ratio < FLAT_STEP:  # already at the numerical floor of the minimum
                return SolverRun(x, iteration, True, "converged (cost at its numerical floor)", tuple(history))
            raise ConvergenceError(
                f"no step reduces the cost at iteration {iteration} (cost {cost:.6g}, "
                f"step {ratio:.3g} σ): the initial values are too far from a solution")
        x = trial
        previous, cost = cost, trial_cost
        history.append(cost)
        misclosure, design = adjustment.linearize(x)
        # a parameter is known only to its float spacing: a step below 4ε|x| is rounding (coordinates of
        # 10⁵ m with σ of a millimetre: 4ε|x|/σ ≈ 1e-7 σ, above xtol)
        resolution = normal.step_ratio(4 * np.finfo(float).eps * np.abs(x))
        if ratio < max(xtol, resolution):
            return SolverRun(x, iteration, True, "converged (parameter change below xtol·σ)", tuple(history))
        if abs(previous - cost) <= ftol * cost and ratio < FLAT_STEP:
            return SolverRun(x, iteration, True, "converged (relative cost change below ftol)", tuple(history))
    raise ConvergenceError(
        f"no convergence in {max_iterations} iterations (last step {ratio:.3g} σ, cost {cost:.6g})")
