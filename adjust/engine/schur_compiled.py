"""Compiled kernels of the Schur path (numba): the reduced camera system accumulated in place.

S = N_CC − N_CE N_EE⁻¹ N_EC is dense (|C|² numbers: 360 MB for the
2,000-photo benchmark's 6,726 camera and station columns) but each of its
terms is small: an eliminated block e (a landmark) adds −N_ceᵀ W_e to the
|c_e| × |c_e| sub-matrix of the columns it couples to, W_e = N_ee⁻¹ N_ec.
Summed row by row of N_EC this is

    S = N_CC − Σ_r N_EC[r, :]ᵀ W[r, :]        (r over the rows of E, W = N_EE⁻¹ N_EC)

and only the rows of block e have non-zeros on c_e, so the sum adds the
block products of Triggs et al. (2000, §6.1) one row of the block at a time.
Written straight into S, it costs |c_e|² multiply-adds per row and no
temporary: the scipy formula ``N_CC.toarray() − (N_ECᵀ W).toarray()``,
symmetrised, allocates and walks four dense |C|² arrays and took ~20× longer.

Only the lower triangle (i ≥ j) is formed: the Cholesky factorisation
(``potrf``, lower), its condition estimate (``pocon``) and the eigenvalue
diagnosis (``eigh``, lower) read no other entry.  S is Fortran-ordered, so that
LAPACK factorises it in place, and the inner loops run down its columns.

Loaded on first use (``import adjust`` does not import numba); compiled once
per installation and cached on disk (``cache=True``), as
:mod:`adjust.kernels.compiled`.
"""

from __future__ import annotations

import numpy as np
from numba import njit

__all__ = ["reduced_camera_system", "symmetric_one_norm"]

_jit = njit(cache=True, error_model="numpy", nogil=True)


#: Every compiled function of this module and its home, as in :data:`adjust.kernels.compiled.COMPILED_HOMES`
#: (tests/kernels/test_compiled.py; the pair's check is tests/engine/test_schur.py, both kernels against scipy's products).
COMPILED_HOMES = {
    "_reduce_lower": "adjust.engine.schur_numpy:reduced_camera_system",
    "symmetric_one_norm": "adjust.engine.schur_numpy:symmetric_one_norm",
}


@_jit
def _reduce_lower(lower, cc_indptr, cc_indices, cc_data, ec_indptr, ec_indices, ec_data,
                  w_indptr, w_indices, w_data):
    """lower[i, j] = N_CC[i, j] − Σ_r N_EC[r, i] W[r, j] for i ≥ j, from the CSR arrays of N_CC, N_EC, W."""
    for row in range(cc_indptr.size - 1):
        for p in range(cc_indptr[row], cc_indptr[row + 1]):
            col = cc_indices[p]
            if col <= row:
                lower[row, col] += cc_data[p]
    for r in range(ec_indptr.size - 1):
        for q in range(w_indptr[r], w_indptr[r + 1]):
            j = w_indices[q]
            w = w_data[q]
            for p in range(ec_indptr[r], ec_indptr[r + 1]):
                i = ec_indices[p]
                if i >= j:
                    lower[i, j] -= ec_data[p] * w


def reduced_camera_system(n_cc, n_ec, w):
    """The lower triangle of S = N_CC − N_ECᵀ W (dense, Fortran order; the strict upper triangle is zero).

    Parameters
    ----------
    n_cc : scipy.sparse.csr_matrix (|C|, |C|)
    n_ec, w : scipy.sparse.csr_matrix (|E|, |C|)
        N_EC and W = N_EE⁻¹ N_EC.
    """
    size = n_cc.shape[0]
    lower = np.zeros((size, size), order="F")
    _reduce_lower(lower, n_cc.indptr, n_cc.indices, n_cc.data, n_ec.indptr, n_ec.indices, n_ec.data,
                  w.indptr, w.indices, w.data)
    return lower


@_jit
def symmetric_one_norm(lower):
    """‖S‖₁ = max_j Σ_i |S_ij| of the symmetric S whose lower triangle is ``lower`` (LAPACK ``dlansy``'s '1')."""
    size = lower.shape[0]
    sums = np.zeros(size)
    for j in range(size):          # column j of the lower triangle is column j and row j of S
        column = abs(lower[j, j])
        for i in range(j + 1, size):
            value = abs(lower[i, j])
            column += value
            sums[i] += value
        sums[j] += column
    return sums.max() if size else 0.0
