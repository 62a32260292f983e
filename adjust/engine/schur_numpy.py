"""The kernels of the Schur path in numpy and scipy, for an install without numba (the ``fast`` extra).

The same two functions as :mod:`adjust.engine.schur_compiled`, with the same results to rounding
(``tests/engine/test_schur.py`` checks both against the scipy products): S = N_CC − N_ECᵀ W formed with scipy's
sparse products, then densified.  Correct but heavier: the product and the dense copy are two |C|² arrays
where the compiled kernel writes S in place (docs/benchmarks.md).
"""

from __future__ import annotations

import numpy as np

__all__ = ["reduced_camera_system", "symmetric_one_norm"]


def reduced_camera_system(n_cc, n_ec, w):
    """S = N_CC − N_ECᵀ W from scipy's products: the array of :func:`adjust.engine.schur_compiled.reduced_camera_system`
    (lower triangle, Fortran order), from the same CSR matrices."""
    lower = (n_cc - n_ec.T @ w).toarray(order="F")
    lower[np.triu_indices_from(lower, 1)] = 0.0
    return lower


def symmetric_one_norm(lower):
    """‖S‖₁ = max_j Σ_i |S_ij| of the symmetric S whose lower triangle is ``lower`` (LAPACK ``dlansy``'s '1').

    Column j of S is column j of the lower triangle below the diagonal and row j of it before:
    Σ_i |S_ij| = Σ_i |L_ij| + Σ_i |L_ji| − |L_jj|.
    """
    if not lower.size:
        return 0.0
    magnitude = np.abs(np.tril(lower))
    return float((magnitude.sum(axis=0) + magnitude.sum(axis=1) - np.diag(magnitude)).max())
