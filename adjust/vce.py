"""Variance component estimation (Förstner's iterative estimator).

Each component k scales the a-priori covariance of a set of observation groups,
Σ_k = f_k · Σ_k⁽⁰⁾.  At every iteration, with the current scaling,

    σ̂_k² = Ω_k / r_k,     Ω_k = Σ_{g∈k} v_gᵀ Σ_g⁻¹ v_g,     r_k = Σ_{i∈k} r_i,

and f_k ← f_k · σ̂_k², until every σ̂_k² is 1 within ``tol``.  The partial
redundancies r_k add up to r.  At convergence this is the same fixed point as
Helmert's estimator; its standard deviation is approximated by
σ(f_k) ≈ f_k √(2 / r_k).

References: W. Förstner, "Ein Verfahren zur Schätzung von Varianz- und
Kovarianzkomponenten", AVN 86 (1979) 446–453; K.-R. Koch, *Parameter
Estimation and Hypothesis Testing in Linear Models*, 2nd ed., Springer 1999,
§3.6.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .errors import ConvergenceError, SolveError

__all__ = ["VarianceComponent", "estimate_variance_components"]


@dataclass(frozen=True)
class VarianceComponent:
    """One estimated variance factor f_k (Σ_k = f_k Σ_k⁽⁰⁾)."""

    name: str
    groups: tuple
    factor: float
    sigma: float          # ≈ f_k √(2 / r_k)
    redundancy: float     # r_k, the component's share of r

    def to_dict(self):
        return {"factor": self.factor, "sigma": self.sigma, "redundancy": self.redundancy,
                "groups": list(self.groups)}


def estimate_variance_components(adjustment, components, *, tol=1e-6, max_iterations=50, **options):
    """Estimate one variance factor per component by iterated re-adjustment.

    Parameters
    ----------
    adjustment : Adjustment
    components : dict
        ``{name: [group names]}``; groups of stochastic blocks are ``"prior:<block>"``.
    tol : float
        Stop when |σ̂_k² − 1| < tol for every component.
    **options
        Passed to :meth:`Adjustment.solve`.

    Returns
    -------
    result : AdjustmentResult
        The adjustment with the estimated covariances.
    components : list of VarianceComponent
    iterations : int

    Raises
    ------
    SolveError
        If a component has (almost) no redundancy: its factor cannot be estimated.
    """
    factors = {name: 1.0 for name in components}
    current = adjustment
    result = current.solve(**options)
    for iteration in range(1, max_iterations + 1):
        estimates = {}
        for name, groups in components.items():
            share = sum(float(np.sum(result.redundancy_numbers(g))) for g in groups)
            if share < 0.5:
                raise SolveError(f"variance component {name!r} cannot be estimated: its observations have a "
                                 f"redundancy of {share:.2f} (add observations of that group)")
            omega = 0.0
            for g in groups:
                v = result.residuals(g)
                omega += float(v @ np.linalg.solve(result.group(g).covariance, v))
            estimates[name] = (omega / share, share)
        for name, (estimate, _) in estimates.items():
            factors[name] *= estimate
        scaled = {g: factors[name] for name, groups in components.items() for g in groups}
        current = adjustment.rescaled(scaled, start=result.values)
        result = current.solve(**options)
        if all(abs(e - 1) < tol for e, _ in estimates.values()):
            out = [VarianceComponent(name, tuple(groups), factors[name],
                                     factors[name] * float(np.sqrt(2 / estimates[name][1])), estimates[name][1])
                   for name, groups in components.items()]
            return result, out, iteration
    raise ConvergenceError(f"variance component estimation did not converge in {max_iterations} iterations")
