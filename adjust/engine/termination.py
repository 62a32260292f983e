"""When a Gauss-Newton iteration takes a step and when it stops: one rule for every path.

The single path (:mod:`adjust.engine.backends.gauss_newton`), the numpy stack
(:mod:`adjust.kernels.gauss_newton`) and the compiled stack
(:mod:`adjust.kernels.compiled`, which compiles these very functions with
``numba.njit``) call the predicates below, as scipy's ``_lsq/common.py`` gives
its solvers one ``check_termination``.  They are written in plain Python with
numpy's element-wise operations only (``&``, ``|``, ``np.maximum``, a sum of
exclusive cases for a code), so one function takes Python or numba scalars
and numpy arrays of problems alike; this module imports no numba.

Relaxation.  A step that reverses the one taken before it (a two-cycle) is halved, and doubled back
towards the full Gauss-Newton step once it no longer does (:func:`relaxation`).

Line search.  A trial x + 2⁻ʰ δ (h = 0 … :data:`HALVINGS`) is accepted when
its cost ẽᵀẽ is finite and not above the current cost (to
:data:`COST_SLACK`), or — for the full step only — when the decrease the
linear model predicts, ‖Ã δ‖², is below the cost's rounding noise
(:data:`COST_RESOLUTION` · cost): the comparison of costs then decides
nothing, and the (accurate) step is taken untested.

Stopping.  After an accepted step of max_i |δ_i|/σ_i = ``ratio`` (σ_i the
a-priori standard deviations; on the sparse path an upper bound):

1. the step is negligible: ``ratio < max(xtol, resolution)``, with
   ``resolution`` the float spacing :data:`SPACING` · |x_i| of the parameters
   in σ — a smaller step is rounding;
2. the cost no longer changes: ``|Δcost| ≤ ftol · cost`` while the step is
   already below :data:`FLAT_STEP` σ.  The default ftol (:data:`FTOL`) is the
   cost's rounding resolution: a relative change below it is noise, and a
   threshold there (1e-14 once, for a cost rounded to ~3e-14) fires by chance,
   on one BLAS kernel and not on another.  With ``ftol = 0`` only a cost
   unchanged to the last bit stops by this rule.

When no trial is accepted and the step is below :data:`FLAT_STEP` σ, the
iteration is at the numerical floor of the minimum (converged, code 3);
otherwise it has failed.

Reference: Å. Björck, *Numerical Methods for Least Squares Problems*, SIAM
1996, §9.2 (Gauss-Newton with line search).
"""

from __future__ import annotations

import numpy as np

__all__ = ["TWO_CYCLE", "relaxation", "FLAT_STEP", "COST_RESOLUTION", "COST_SLACK", "ZERO_COST", "HALVINGS", "SPACING", "XTOL", "FTOL",
           "MAX_ITERATIONS", "NOT_CONVERGED", "STEP_BELOW_XTOL", "COST_BELOW_FTOL", "COST_AT_FLOOR", "MESSAGES",
           "step_accepted", "termination_status", "at_cost_floor"]

#: A step (in σ) small enough to stop at once the cost no longer changes.  The cost cannot see
#: steps below √(ε·cost) σ ≈ 1e-7 σ, but the Gauss-Newton step itself is accurate to ~ε·√κ·‖ẽ‖
#: (1e-10 σ for κ = 1e10), so iterating on to 1e-8 σ costs one iteration and makes two
#: linear solvers (dense, Schur) agree to that level.
FLAT_STEP = 1e-8
#: Relative size of the cost's rounding noise: a predicted decrease below it is not tested by the line
#: search, and a relative change below it is not a change.  Residuals of angles near 2π or of coordinates
#: of 10⁶ m with σ of millimetres carry relative errors of 1e-16·|l|/σ ≈ 1e-10 into each term of ẽᵀẽ.
COST_RESOLUTION = 1e-10
#: A trial cost this much (relative) above the current one still counts as no increase: the two costs,
#: summed in different orders at points a step apart, differ by rounding.
COST_SLACK = 1e-12
#: An absolute allowance that lets a zero cost accept a zero (or denormal) trial cost.
ZERO_COST = 1e-300
#: The line search tries the steps 2⁻ʰ δ, h = 0 … HALVINGS.
HALVINGS = 30
#: A parameter is known to its float spacing: 4ε|x| (a step below it is rounding; coordinates of 10⁵ m with
#: σ of a millimetre: 4ε|x|/σ ≈ 1e-7 σ, above xtol).
SPACING = 4 * np.finfo(float).eps
#: Default tolerances and iteration limit of the Gauss-Newton paths: the step in σ; the relative cost
#: change, no finer than the cost's rounding resolution (a finer one decides by the last bits of the sums).
XTOL = 1e-10
FTOL = COST_RESOLUTION
MAX_ITERATIONS = 50

#: How an iteration ended, by code (``StackSolution.status``) and message.
NOT_CONVERGED, STEP_BELOW_XTOL, COST_BELOW_FTOL, COST_AT_FLOOR = 0, 1, 2, 3
MESSAGES = {NOT_CONVERGED: "not converged",
            STEP_BELOW_XTOL: "converged (parameter change below xtol·σ)",
            COST_BELOW_FTOL: "converged (relative cost change below ftol)",
            COST_AT_FLOOR: "converged (cost at its numerical floor)"}


#: Cosine between a Gauss-Newton step and the step taken before it below which the two are a two-cycle.
TWO_CYCLE = -0.9


def relaxation(dot, norms, factor):
    """The factor α of the next Gauss-Newton step δ (element-wise): ``factor`` halved when δ reverses the step
    taken before it, δ·δ₋ < :data:`TWO_CYCLE` |δ||δ₋| (``dot`` = δ·δ₋, ``norms`` = |δ||δ₋|, 0 when there is
    no step before), else doubled up to 1, the plain Gauss-Newton step.

    Where the Gauss-Newton map's local contraction factor ρ is −1 or below (large residuals along a weakly
    determined direction: the second-order term of the Hessian that Gauss-Newton drops is as large as the
    part it keeps), x + δ jumps across the minimum and back for ever while the cost does not rise; x + αδ
    has the factor 1 + α(ρ − 1), which halving α brings inside (−1, 1) (relaxation; Björck 1996, §9.2.1).
    The steps are compared in the parameters' own units, on every path alike; the stopping rules judge
    the full step δ, not αδ (a halved step is no sign of convergence).
    """
    reverses = (norms > 0) & (dot < TWO_CYCLE * norms)
    return reverses * (0.5 * factor) + (1 - reverses) * np.minimum(1.0, 2.0 * factor)


def step_accepted(trial_cost, cost, predicted, halving):
    """Whether the line search takes the trial x + 2⁻ʰ δ of cost ``trial_cost`` (element-wise).

    ``predicted`` is ‖Ã δ‖², the decrease of the cost the linear model predicts for the full step
    (h = ``halving`` = 0).
    """
    return np.isfinite(trial_cost) & ((trial_cost <= cost * (1 + COST_SLACK) + ZERO_COST)
                                      | ((halving == 0) & (predicted <= COST_RESOLUTION * cost)))


def termination_status(ratio, resolution, previous_cost, cost, xtol, ftol):
    """The code after an accepted step (element-wise): STEP_BELOW_XTOL, COST_BELOW_FTOL or NOT_CONVERGED.

    ``ratio`` max |δ_i|/σ_i of the step taken, ``resolution`` max SPACING·|x_i|/σ_i at the new point,
    the costs before and after the step.
    """
    limit = np.maximum(xtol, resolution)
    flat = (np.abs(previous_cost - cost) <= ftol * cost) & (ratio < FLAT_STEP)
    return STEP_BELOW_XTOL * (ratio < limit) + COST_BELOW_FTOL * (flat & (ratio >= limit))   # exclusive cases


def at_cost_floor(ratio):
    """Whether an iteration whose line search accepted no trial is at the numerical floor of the minimum."""
    return ratio < FLAT_STEP
