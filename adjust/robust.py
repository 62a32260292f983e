"""Robust adjustment by iteratively reweighted least squares.

An observation whose standardised residual u_i is large gets the weight
ω_i = ψ(u_i)/u_i < 1, i.e. its variance is inflated to σ_i²/ω_i, and the
adjustment is repeated until the weights no longer change.  The standardised
residual uses the a-priori σ_i and the redundancy number r_i of the plain
least-squares solution, u_i = v_i / (σ_i √r_i) (Koch 1999, §3.8; Niemeier
2008, ch. 13.5); observations with r_i below
:data:`adjust.diagnostics.UNCONTROLLED` keep ω = 1 (their residuals say nothing).

Estimators:

``huber``    ω = 1 for |u| ≤ k, k/|u| beyond (k = 1.5) — monotone: converges from
             the least-squares start;
``tukey``    ω = (1 − (u/c)²)² for |u| < c, 0 beyond (c = 4.685) — redescending:
             a gross error ends with weight 0; started from the Huber solution,
             as redescending estimators need a robust start.

A weight of 0 is applied as 10⁻⁸ (variance × 10⁸), which removes the
observation from the solution without making Σ singular.
"""

from __future__ import annotations

import numpy as np

from .diagnostics import UNCONTROLLED
from .errors import ConvergenceError

__all__ = ["ESTIMATORS", "robust_adjustment"]

MIN_WEIGHT = 1e-8


def _huber(u, k=1.5):
    a = np.abs(u)
    return np.where(a <= k, 1.0, k / np.maximum(a, 1e-300))


def _tukey(u, c=4.685):
    return np.where(np.abs(u) < c, (1 - (u / c) ** 2) ** 2, 0.0)


ESTIMATORS = {"huber": _huber, "tukey": _tukey}


def robust_adjustment(adjustment, estimator="huber", *, tol=1e-6, max_iterations=100, **options):
    """Iteratively reweighted least squares.

    Returns
    -------
    result : AdjustmentResult
        The final, reweighted adjustment.
    weights : dict
        ``{group name: array of final weights ω_i}``.
    iterations : int
    """
    if estimator not in ESTIMATORS:
        raise ValueError(f"unknown robust estimator {estimator!r}; choose one of {sorted(ESTIMATORS)}")
    plain = adjustment.solve(**options)
    groups = [g.name for g in adjustment.all_groups]
    sigma = {g: np.sqrt(np.diag(plain.group(g).covariance)) for g in groups}
    numbers = {g: plain.redundancy_numbers(g) for g in groups}
    stages = ["huber"] if estimator == "huber" else ["huber", estimator]
    weights = {g: np.ones(len(sigma[g])) for g in groups}
    result, total = plain, 0
    for stage in stages:
        function = ESTIMATORS[stage]
        for _ in range(max_iterations):
            total += 1
            new = {}
            for g in groups:
                controlled = numbers[g] >= UNCONTROLLED
                u = np.zeros_like(sigma[g])
                u[controlled] = result.residuals(g)[controlled] / (sigma[g][controlled] *
                                                                   np.sqrt(numbers[g][controlled]))
                new[g] = np.where(controlled, np.maximum(function(u), MIN_WEIGHT), 1.0)
            change = max(float(np.max(np.abs(new[g] - weights[g]))) for g in groups)
            weights = new
            result = adjustment.rescaled({g: 1.0 / weights[g] for g in groups},
                                         start=result.values).solve(**options)
            if change < tol:
                break
        else:
            raise ConvergenceError(f"the robust ({stage}) reweighting did not converge in {max_iterations} "
                                   f"iterations")
    return result, weights, total
