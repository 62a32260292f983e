"""Sparse normal equations: a supernodal Cholesky of the whole normal matrix, without a Schur step.

The equilibrated normal matrix N_s = D⁻¹ ÃᵀÃ D⁻¹ (as in :mod:`adjust.engine.linalg`) is factorised
as P N_s Pᵀ = L Lᵀ with an approximate-minimum-degree ordering P by CHOLMOD's supernodal Cholesky
(dense BLAS on each supernode; cvxopt's build).  In a bundle of photos spread over a plane the
ordering interleaves landmarks, cameras and stations, and L stays far sparser than the dense
Cholesky of the reduced camera system of :mod:`adjust.engine.schur`.

Covariance blocks come from the *projected inverse*: the entries of Q_s = N_s⁻¹ on the pattern of
L + Lᵀ, by the Takahashi recursion run backwards over the supernodes (chompack's multifrontal
factor and ``projected_inverse``, made once, when a covariance is first asked; normal equations made
with ``covariances=True``, those of a result, factorise with chompack first and take the condition
number from that factor, and CHOLMOD's factor, which makes every solve, only when a solve is asked),

    Q_s[R, j] = −Q_s[R, R] L[R, j] / L[j, j],   Q_s[j, j] = 1/L[j, j]² − Q_s[R, j]ᵀ L[R, j] / L[j, j]

(R the rows below j in column j of L).  The pattern holds every pair of columns that share a row
of Ã, so a parameter block's covariance, an observation group's block and the hat diagonal are
read from it; an entry outside it (two blocks no observation links) is found by solves with the
columns it needs.

cvxopt and chompack are an optional dependency: without them
:meth:`adjust.engine.adjustment.Adjustment.normal_equations` takes the Schur path.

References: K. Takahashi, J. Fagan, M.-S. Chen, "Formation of a sparse bus impedance matrix and its
application to short circuit study", PICA 1973; M. S. Andersen, J. Dahl, L. Vandenberghe,
"Logarithmic barriers for sparse matrix cones", Optim. Methods Softw. 28 (2013), §4 (the
multifrontal Cholesky and projected inverse of chompack); P. R. Amestoy, T. A. Davis, I. S. Duff,
"An approximate minimum degree ordering algorithm", SIAM J. Matrix Anal. Appl. 17 (1996).
"""

from __future__ import annotations

from functools import cached_property, lru_cache

import numpy as np
import scipy.sparse as sp

from adjust.engine.dense import rcond_spd
from adjust.engine.linalg import column_norms, singular_error, well_conditioned
from adjust.engine.schur import DesignPattern, EquilibratedSolves, SchurNormalEquations

__all__ = ["SparseNormalEquations", "available"]


def available():
    """True when chompack and cvxopt (CHOLMOD) can be imported."""
    try:
        import chompack  # noqa: F401
        from cvxopt import cholmod  # noqa: F401
    except ImportError:
        return False
    return True


#: chompack merges a supernode into its parent while the two have at most this many columns or the
#: merge adds at most this many zero rows (``merge_size_fill``): fewer, larger dense blocks.  At 2,000
#: photos 4,473 supernodes become 851, L's blocks grow by 8 % and its Cholesky and Takahashi sweep
#: take 5.0 s instead of 5.4 s.
MERGE = (16, 4)


class _Symbolic:
    """The ordering and supernodal structure of one pattern of N, and where each entry of L is stored.

    chompack keeps supernode k (columns snptr[k] … snptr[k+1] − 1 of P N Pᵀ, consecutive) as a dense
    column-major block of nj_k rows, the sorted row indices snrowidx[sncolptr[k] …], at blkptr[k].
    chompack is handed N already in the AMD order (``order``: N[order][:, order]), permuted here by
    scipy rather than by cvxopt's indexing; its own supernodal postorder follows.
    """

    def __init__(self, pattern):
        import chompack
        from cvxopt import amd, spmatrix

        u = pattern.shape[1]
        design = sp.csr_matrix((np.ones(pattern.indices.size), pattern.indices, pattern.indptr), shape=pattern.shape)
        lower = sp.tril(design.T @ design).tocoo()
        self.order = np.array(amd.order(spmatrix(1.0, lower.row.tolist(), lower.col.tolist(), (u, u))),
                              dtype=np.int64).ravel()
        position = np.empty(u, dtype=np.int64)
        position[self.order] = np.arange(u)
        row, col = position[lower.row], position[lower.col]
        self.symbolic = s = chompack.symbolic(
            spmatrix(1.0, np.maximum(row, col).tolist(), np.minimum(row, col).tolist(), (u, u)),
            merge_function=chompack.merge_size_fill(*MERGE))
        snptr, self.sncolptr, self.blkptr = (np.array(a, dtype=np.int64).ravel()
                                             for a in (s.snptr, s.sncolptr, s.blkptr))
        rows = np.array(s.snrowidx, dtype=np.int64).ravel()
        self.supernode = np.repeat(np.arange(s.Nsn), np.diff(snptr))           # of every permuted column
        self.local_column = np.arange(u) - snptr[self.supernode]
        owner = np.repeat(np.arange(s.Nsn), np.diff(self.sncolptr))
        self.keys = owner * u + rows                   # sorted: by supernode, then row
        self.size = int(self.blkptr[-1])
        self.inverse_permutation = np.array(s.ip, dtype=np.int64).ravel()[position]   # original → permuted
        self.u = u

    def find(self, rows, cols):
        """(slots, found) of the entries (rows, cols) (original indices, any shape) in the stored lower L."""
        pr, pc = self.inverse_permutation[rows], self.inverse_permutation[cols]
        row, col = np.maximum(pr, pc), np.minimum(pr, pc)
        k = self.supernode[col]
        key = k * self.u + row
        at = np.minimum(np.searchsorted(self.keys, key), self.keys.size - 1)
        height = self.sncolptr[k + 1] - self.sncolptr[k]
        slots = self.blkptr[k] + height * self.local_column[col] + (at - self.sncolptr[k])
        return slots, self.keys[at] == key


@lru_cache(maxsize=2)
def _symbolic(pattern):
    return _Symbolic(pattern)


class SparseNormalEquations(EquilibratedSolves):
    """Factorised normal equations of a sparse whitened design matrix (supernodal Cholesky of all of N).

    The interface and the parameters of :class:`adjust.engine.schur.SchurNormalEquations`
    (``blocks`` and ``eliminate`` serve the pattern's cache and the diagnosis of a singular matrix).

    Notes
    -----
    ``condition_number`` is ‖N_s‖₁ times the estimate of ‖N_s⁻¹‖₁ LAPACK ``dpocon`` makes
    (:func:`~adjust.engine.dense.rcond_spd`, a few solves), as on the dense paths.  A
    singular matrix is handed to the Schur path, which names the parameters it leaves undetermined.
    """

    #: the linear solver, as the ``made_by`` record of an output names it (CHOLMOD and chompack: GPL-3.0-or-later)
    kind = "sparse"

    def __init__(self, design, labels, blocks, eliminate=None, covariances=False):
        design = sp.csr_matrix(design)
        design.sort_indices()
        self.labels = list(labels)
        self.design = design
        self.scale = column_norms(design.multiply(design).sum(axis=0), self.labels)
        scaled = sp.csr_matrix((design.data / self.scale[design.indices], design.indices, design.indptr),
                               shape=design.shape)
        self._scaled = scaled
        self._normal = (scaled.T @ scaled).tocsr()
        self._pattern = DesignPattern(design, blocks, None)
        u = self.scale.size
        self._multifrontal = None
        #: the symbolic analysis of N's pattern (the supernodes of L, chompack's): made with the factor of the
        #: covariances; None before
        self.symbolic = None
        try:
            if covariances:   # chompack's factor, which the projected inverse needs anyway, gives the condition
                self._multifrontal = self._chompack_factor()
                solve = self._solve_multifrontal
            else:
                self._factor
                solve = self._solve_scaled
            rcond = rcond_spd(solve, float(abs(self._normal).sum(axis=0).max()), u)
            singular = not well_conditioned(rcond)           # also NaN
            condition = 1.0 / rcond if rcond > 0 else np.inf
        except ArithmeticError:
            singular, condition = True, np.inf
        if singular:   # the Schur path names what is undetermined
            SchurNormalEquations(design, labels, blocks, eliminate)
            raise singular_error(condition, self.weakest(6) if np.isfinite(condition) else ["(undiagnosed)"])
        self.condition_number = condition

    # ------------------------------------------------------------ solutions
    @cached_property
    def _factor(self):
        """CHOLMOD's supernodal factor of N_s (AMD, postordered: O(nnz), no caching needed); it makes every solve."""
        from cvxopt import cholmod, matrix, spmatrix

        u = self.scale.size
        lower = sp.tril(self._normal).tocoo()
        lower = spmatrix(matrix(lower.data), matrix(lower.row.astype(np.int64)),
                         matrix(lower.col.astype(np.int64)), (u, u))
        factor = cholmod.symbolic(lower)
        cholmod.numeric(lower, factor)
        return factor

    def _solve_scaled(self, rhs):
        """N_s⁻¹ b through CHOLMOD's factor (for a vector or the columns of a matrix)."""
        from cvxopt import cholmod, matrix

        rhs = np.asarray(rhs, dtype=float)
        b = matrix(np.asfortranarray(rhs.reshape(rhs.shape[0], -1)))
        cholmod.solve(self._factor, b)
        return np.array(b).reshape(rhs.shape)

    def _solve_multifrontal(self, rhs):
        """N_s⁻¹ b through chompack's factor, before the projected inverse overwrites it (the condition only)."""
        import chompack
        from cvxopt import matrix

        rhs = np.asarray(rhs, dtype=float)
        order = self.symbolic.order                   # chompack's factor is of N[order][:, order]
        b = matrix(np.asfortranarray(rhs.reshape(rhs.shape[0], -1)[order]))
        chompack.trsm(self._multifrontal, b)
        chompack.trsm(self._multifrontal, b, trans="T")
        out = np.empty(rhs.shape[:1] + (b.size[1],))
        out[order] = np.asarray(b)
        return out.reshape(rhs.shape)

    # ---------------------------------------------------------- covariances
    def _chompack_factor(self):
        """chompack's multifrontal Cholesky factor of N_s, on the supernodes of the pattern's symbolic analysis."""
        import chompack
        from cvxopt import matrix

        self.symbolic = symbolic = _symbolic(self._pattern)
        lower = sp.tril(self._normal).tocoo()
        slots, found = symbolic.find(lower.row, lower.col)
        factor = chompack.cspmatrix(symbolic.symbolic, blkval=matrix(0.0, (symbolic.size, 1)))
        np.asarray(factor.blkval)[slots[found], 0] = lower.data[found]     # N lies on the pattern of L
        chompack.cholesky(factor)
        return factor

    @cached_property
    def _projected_inverse(self):
        """Q_s on the pattern of L (chompack's block values, permuted order), by the Takahashi recursion."""
        import chompack

        # in place, on the factor made with covariances=True (else on one of its own): solves are CHOLMOD's
        inverse = self._multifrontal if self._multifrontal is not None else self._chompack_factor()
        self._multifrontal = None
        chompack.projected_inverse(inverse)
        self._inverse_factor = inverse                 # owns the values viewed below
        return np.asarray(inverse.blkval)[:, 0]

    def _entries(self, rows, cols):
        """Q_s[rows, cols] (equilibrated; arrays of one shape), NaN where the pair is off the pattern."""
        values = self._projected_inverse
        slots, found = self.symbolic.find(rows, cols)
        return np.where(found, values[slots], np.nan)

    def selected(self, rows, cols):
        """((ÃᵀÃ)⁻¹)[rows, cols]: from the projected inverse, or by |cols| solves off its pattern."""
        rows, cols = np.asarray(rows, dtype=np.intp), np.asarray(cols, dtype=np.intp)
        i, j = np.meshgrid(rows, cols, indexing="ij")
        block = self._entries(i, j)
        if np.isnan(block).any():
            unit = np.zeros((self.scale.size, cols.size))
            unit[cols, np.arange(cols.size)] = 1.0
            block = self._solve_scaled(unit)[rows]
        return block / np.outer(self.scale[rows], self.scale[cols])

    def selected_blocks(self, blocks):
        """[((ÃᵀÃ)⁻¹)[I, I] for I in blocks], unscaled, read from the projected inverse all at once."""
        blocks = [np.asarray(b, dtype=np.intp) for b in blocks]
        out = [None] * len(blocks)
        for size in sorted({b.size for b in blocks}):
            which = [i for i, b in enumerate(blocks) if b.size == size]
            index = np.array([blocks[i] for i in which]).reshape(len(which), size)
            values = self._entries(index[:, :, None], index[:, None, :])
            scale = self.scale[index]
            values /= scale[:, :, None] * scale[:, None, :]
            for k, i in enumerate(which):
                out[i] = values[k] if not np.isnan(values[k]).any() else self.selected(blocks[i], blocks[i])
        return out

    def selected_rows(self, rows):
        """((ÃᵀÃ)⁻¹)[rows, :], all columns, by |rows| solves (O(u·|rows|) memory)."""
        rows = np.asarray(rows, dtype=np.intp)
        unit = np.zeros((self.scale.size, rows.size))
        unit[rows, np.arange(rows.size)] = 1.0
        return (self._solve_scaled(unit).T / self.scale) / self.scale[rows][:, None]

    def hat_diagonal(self):
        """h_i = x_i Q_s x_iᵀ for every row x_i of X = Ã D⁻¹: the columns of a row are pairs on the pattern.

        Rows are taken by their number of entries k, each as k × k products with entries of Q_s.
        """
        scaled = self._scaled
        counts = np.diff(scaled.indptr)
        out = np.zeros(scaled.shape[0])
        for k in np.unique(counts[counts > 0]):
            rows = np.flatnonzero(counts == k)
            take = scaled.indptr[rows][:, None] + np.arange(k)
            index, values = scaled.indices[take], scaled.data[take]
            q = self._entries(index[:, :, None], index[:, None, :])
            missing = np.isnan(q).any(axis=(1, 2))
            for m in np.flatnonzero(missing):     # a pair no other row links (not met in practice)
                q[m] = self.selected(index[m], index[m]) * np.outer(self.scale[index[m]], self.scale[index[m]])
            out[rows] = np.einsum("mi,mij,mj->m", values, q, values)
        return out

    def inverse(self):
        """The full (ÃᵀÃ)⁻¹ (u × u, dense): for small problems and tests only."""
        return self._solve_scaled(np.eye(self.scale.size)) / np.outer(self.scale, self.scale)

