"""Sparse normal equations, reduced by the Schur complement on uncoupled parameter blocks.

For problems with thousands of parameters the whitened design matrix Ã is
sparse (each observation touches a station, a camera and a landmark).  Its
columns are equilibrated as in :mod:`adjust.engine.linalg` (N_s = D⁻¹ ÃᵀÃ D⁻¹, unit
diagonal) and split into

* **E**, parameter blocks no two of which share a row of Ã (an independent set
  of the block graph of N, so that N_EE is block diagonal — the landmarks of a
  bundle adjustment), and
* **C**, the rest (stations and cameras),

    N_s = | N_EE  N_EC |        S = N_CC − N_CE N_EE⁻¹ N_EC   (dense, Cholesky)
          | N_CE  N_CC |

Solutions and any block of the cofactor matrix Q = N_s⁻¹ follow without its
dense inverse: with W = N_EE⁻¹ N_EC and G = [−W; I] (u × |C|, sparse),

    Q[I, J] = G_I S⁻¹ G_Jᵀ + (N_EE⁻¹)[I, J]        (the last term on E × E only)

so a 2×2 station block or the block of one observation group costs a few
sparse rows times S⁻¹.  S⁻¹ (|C|² numbers) is formed once, on demand — the
covariance of all stations and cameras, which the statistics need anyway; the
u × u inverse of N never is.

S is dense in practice (every camera sees landmarks that other cameras see):
its lower triangle is accumulated in place, eliminated row by eliminated row,
by :mod:`adjust.engine.schur_compiled`, and factorised in the same memory.  The
choice of E depends only on the sparsity pattern of Ã, which Gauss-Newton
iterations share: it is computed once per pattern (:func:`_ordering`).

References: B. Triggs, P. McLauchlan, R. Hartley, A. Fitzgibbon, "Bundle
adjustment — a modern synthesis", LNCS 1883, 2000, §6.1 and §9 (covariance);
S. Agarwal, K. Mierle et al., Ceres Solver, "Solving Non-linear Least Squares:
DENSE_SCHUR" (the independent-set ordering, ``ComputeSchurOrdering``).
"""

from __future__ import annotations

from collections import namedtuple
from functools import cached_property, lru_cache

import numpy as np
import scipy.sparse as sp
from scipy.linalg import cho_factor, cho_solve
from scipy.linalg.lapack import dpotri
from scipy.sparse.linalg import LinearOperator, eigsh

from adjust.engine.dense import rcond_spd
from adjust.engine.linalg import column_norms, diagnose, singular_error, weakest_labels, well_conditioned
from adjust.engine.numba_cache import announce_compilation
from adjust.engine.threads import blas_threads
from adjust.about import has_extra

__all__ = ["SchurNormalEquations", "EquilibratedSolves", "DesignPattern", "reduced_size", "independent_blocks",
           "schur_kernels", "MAX_ELIMINATED_SIZE"]

#: Largest parameter block put in the eliminated set E (its N_EE block is inverted explicitly).
MAX_ELIMINATED_SIZE = 6
#: Numbers in one chunk of rows of T S⁻¹ (:meth:`SchurNormalEquations.hat_diagonal`): 16 MB.
CHUNK = 2 ** 21


@lru_cache(maxsize=None)
def schur_kernels():
    """The module that forms S: :mod:`adjust.engine.schur_compiled` (numba, the ``fast`` extra) when installed,
    else :mod:`adjust.engine.schur_numpy` (the same functions, heavier on memory)."""
    if has_extra("fast"):
        announce_compilation("adjust.engine.schur_compiled", "the numba kernels of the Schur path")
        from adjust.engine import schur_compiled   # compiles, or loads the cached kernels, on first use
        return schur_compiled
    from adjust.engine import schur_numpy
    return schur_numpy


def independent_blocks(pairs, sizes, candidates):
    """A maximal set of blocks no two of which are coupled, greedily by increasing degree.

    Parameters
    ----------
    pairs : ndarray (p, 2) of int
        Coupled block pairs (i ≠ j), each in either or both orders.
    sizes : sequence of int
        Number of columns of every block.
    candidates : sequence of int
        Blocks that may be eliminated, in order of preference (ties of degree
        keep this order).
    """
    neighbours = [[] for _ in sizes]
    for i, j in pairs:
        neighbours[i].append(j)
        neighbours[j].append(i)
    degree = [len(set(n)) for n in neighbours]
    chosen, excluded = [], np.zeros(len(sizes), dtype=bool)
    for block in sorted((b for b in candidates if sizes[b] <= MAX_ELIMINATED_SIZE), key=lambda b: degree[b]):
        if not excluded[block]:
            chosen.append(block)
            excluded[block] = True
            excluded[neighbours[block]] = True
    return chosen


def _compact_rows(matrix, rows):
    """(K, M): the sorted columns K where the CSR ``matrix``'s ``rows`` have entries, and those rows on K.

    Read from indptr/indices/data directly: scipy's fancy indexing costs ~0.3 ms a call, the
    statistics of a large problem make ten thousand such calls.  ``matrix`` must be canonical.
    """
    starts, lengths = matrix.indptr[rows], matrix.indptr[rows + 1] - matrix.indptr[rows]
    owner = np.repeat(np.arange(rows.size), lengths)
    take = np.repeat(starts - np.concatenate([[0], np.cumsum(lengths)[:-1]]), lengths) + np.arange(owner.size)
    support, where = np.unique(matrix.indices[take], return_inverse=True)
    out = np.zeros((rows.size, support.size))
    out[owner, where] = matrix.data[take]
    return support, out


def _submatrix(matrix, rows, cols):
    """matrix[rows][:, cols] as a dense array, for a canonical CSR ``matrix`` (see :func:`_compact_rows`)."""
    support, values = _compact_rows(matrix, rows)
    out = np.zeros((rows.size, cols.size))
    if support.size:
        at = np.minimum(np.searchsorted(support, cols), support.size - 1)
        present = support[at] == cols
        out[:, present] = values[:, at[present]]
    return out


class DesignPattern:
    """The sparsity pattern of a design matrix and its parameter blocks: a cache key, compared exactly.

    The eliminated set depends on nothing else, and the pattern does not change
    between Gauss-Newton iterations (unless a Jacobian entry becomes exactly zero).
    """

    def __init__(self, design, blocks, eliminate):
        self.shape = design.shape
        self.indptr, self.indices = design.indptr.copy(), design.indices.copy()
        self.indptr.flags.writeable = self.indices.flags.writeable = False     # a key must not change
        self.blocks = tuple((name, cols.start, cols.stop) for name, cols in blocks)
        self.eliminate = None if eliminate is None else tuple(eliminate)
        self._hash = hash((self.shape, self.blocks, self.eliminate, self.indptr.tobytes(), self.indices.tobytes()))

    def __hash__(self):
        return self._hash

    def __eq__(self, other):
        return (self._hash == other._hash and self.shape == other.shape and self.blocks == other.blocks
                and self.eliminate == other.eliminate and np.array_equal(self.indptr, other.indptr)
                and np.array_equal(self.indices, other.indices))


#: The eliminated blocks of one size k: their positions among the eliminated blocks (``slot_blocks``) and
#: the slot of every eliminated block in the stack of k × k matrices (``slot``, −1 for the other sizes).
_SizeGroup = namedtuple("_SizeGroup", "size slot_blocks slot")

#: The split of the columns into E and C, and where the entries of N_EE⁻¹ go (read-only arrays).
_Ordering = namedtuple("_Ordering", "eliminated_blocks e_cols c_cols in_e position owner offset size_groups "
                                    "inverse_rows inverse_cols")


@lru_cache(maxsize=4)
def _ordering(pattern):
    """The eliminated set E and the column split of a :class:`DesignPattern` (computed once per pattern).

    Two blocks are coupled when a row of Ã has non-zeros in both, i.e. when
    their block of N = ÃᵀÃ is structurally non-zero.
    """
    u = pattern.shape[1]
    names = [name for name, _, _ in pattern.blocks]
    sizes = [stop - start for _, start, stop in pattern.blocks]
    block_of = np.empty(u, dtype=np.intp)
    for b, (_, start, stop) in enumerate(pattern.blocks):
        block_of[start:stop] = b
    # the block graph: blocks sharing a row of Ã (positive counts, so no cancellation)
    incidence = sp.csr_matrix((np.ones(pattern.indices.size), block_of[pattern.indices], pattern.indptr),
                              shape=(pattern.shape[0], len(names)), copy=True)
    incidence.sum_duplicates()
    graph = (incidence.T @ incidence).tocoo()
    off = graph.row != graph.col
    pairs = np.stack([graph.row[off], graph.col[off]], axis=1)
    index = {name: b for b, name in enumerate(names)}
    order = range(len(names)) if pattern.eliminate is None else [index[n] for n in pattern.eliminate if n in index]
    chosen = independent_blocks(pairs, sizes, order)

    eliminated = np.zeros(len(names), dtype=bool)
    eliminated[chosen] = True
    e_cols = (np.concatenate([np.arange(*pattern.blocks[b][1:]) for b in chosen]) if chosen
              else np.empty(0, dtype=np.intp))
    c_cols = np.flatnonzero(~eliminated[block_of])
    in_e = np.zeros(u, dtype=bool)
    in_e[e_cols] = True
    position = np.empty(u, dtype=np.intp)           # of every column in E or in C
    position[e_cols] = np.arange(e_cols.size)
    position[c_cols] = np.arange(c_cols.size)

    chosen_sizes = np.array([sizes[b] for b in chosen], dtype=np.intp)
    starts = np.concatenate([[0], np.cumsum(chosen_sizes)]).astype(np.intp)
    owner = np.repeat(np.arange(len(chosen)), chosen_sizes)          # eliminated block of each E position
    offset = np.arange(e_cols.size) - starts[owner]                  # column within its block
    groups, rows, cols = [], [], []
    for k in np.unique(chosen_sizes):
        which = np.flatnonzero(chosen_sizes == k)
        slot = np.full(len(chosen), -1)
        slot[which] = np.arange(which.size)
        groups.append(_SizeGroup(int(k), which, slot))
        positions = starts[which][:, None] + np.arange(k)               # the k × k block of N_EE⁻¹, row-major
        rows.append(np.repeat(positions, k, axis=1).ravel())
        cols.append(np.tile(positions, (1, k)).ravel())
    inverse_rows, inverse_cols = ((np.concatenate(rows), np.concatenate(cols)) if rows
                                  else (np.empty(0, dtype=np.intp), np.empty(0, dtype=np.intp)))
    for array in (e_cols, c_cols, in_e, position, owner, offset, inverse_rows, inverse_cols,
                  *(array for group in groups for array in (group.slot_blocks, group.slot))):
        array.flags.writeable = False                                   # shared by every iteration
    ordering = _Ordering(tuple(names[b] for b in chosen), e_cols, c_cols, in_e, position, owner, offset,
                         tuple(groups), inverse_rows, inverse_cols)
    return ordering


def reduced_size(design, blocks, eliminate=None):
    """|C|, the order of the reduced camera system S the Schur path would factorise densely (cached per pattern)."""
    return int(_ordering(DesignPattern(sp.csr_matrix(design), blocks, eliminate)).c_cols.size)


class EquilibratedSolves:
    """What the sparse paths share, given ``_solve_scaled`` (N_s⁻¹ b), ``scale`` (D), ``design`` (Ã),
    ``_normal`` (N_s, sparse) and ``labels``."""

    def apply_inverse(self, rhs):
        """(ÃᵀÃ)⁻¹ b for a vector or matrix b (u × k)."""
        rhs = np.asarray(rhs, dtype=float)
        scale = self.scale if rhs.ndim == 1 else self.scale[:, None]
        return self._solve_scaled(rhs / scale) / scale

    def solve(self, misclosure):
        """Least-squares step δ = (ÃᵀÃ)⁻¹ Ãᵀ ẽ."""
        return self.apply_inverse(self.design.T @ misclosure)

    def step_ratio(self, step):
        """‖Ã δ‖ = √(δᵀ N δ), an upper bound of max_i |δ_i|/σ_i (Cauchy-Schwarz)."""
        return float(np.linalg.norm(self.design @ step))

    def weakest(self, count=4):
        """Labels of the parameters along the weakest direction of the equilibrated N (shift-invert Lanczos)."""
        u = self.scale.size
        operator = LinearOperator((u, u), matvec=self._solve_scaled, dtype=float)
        _, vectors = eigsh(self._normal, k=1, sigma=0, which="LM", OPinv=operator)
        return weakest_labels(vectors[:, 0], self.labels, count)


class SchurNormalEquations(EquilibratedSolves):
    """Factorised normal equations of a sparse whitened design matrix (Schur complement on E).

    The same interface as :class:`adjust.engine.linalg.NormalEquations`: ``solve``,
    ``apply_inverse``, ``selected``, ``inverse``, ``step_ratio``, ``weakest``,
    ``condition_number``.

    Parameters
    ----------
    design : scipy.sparse matrix (n, u)
        Whitened design matrix Ã.
    labels : list of str
        Parameter labels (for the diagnosis of a singular matrix).
    blocks : list of (name, slice)
        The parameter blocks and their columns.
    eliminate : sequence of str, optional
        Blocks to prefer for elimination (default: every block, by increasing
        degree).

    Notes
    -----
    ``condition_number`` is the larger of the condition numbers of S and of
    the N_EE blocks (equilibrated): N is singular exactly when S or an N_EE
    block is, but the figure is an estimate of κ(N), not κ(N) itself.
    """

    #: the linear solver, as the ``made_by`` record of an output names it (:mod:`adjust.about`)
    kind = "schur"

    def __init__(self, design, labels, blocks, eliminate=None):
        kernels = schur_kernels()
        design = sp.csr_matrix(design)
        self.labels = list(labels)
        self.design = design
        norms = column_norms(design.multiply(design).sum(axis=0), self.labels)
        self.scale = norms
        scaled = sp.csr_matrix((design.data / norms[design.indices], design.indices, design.indptr),
                               shape=design.shape)                       # Ã D⁻¹, on Ã's pattern
        normal = (scaled.T @ scaled).tocsr()
        self._normal = normal
        ordering = _ordering(DesignPattern(design, blocks, eliminate))
        self.eliminated_blocks = list(ordering.eliminated_blocks)
        e_cols, c_cols = ordering.e_cols, ordering.c_cols
        self._e_cols, self._c_cols = e_cols, c_cols
        self._in_e, self._position = ordering.in_e, ordering.position

        # N_EE⁻¹, block by block (batched over the blocks of each size)
        n_ee = normal[e_cols][:, e_cols].tocoo()
        owner, offset = ordering.owner[n_ee.row], ordering.offset[n_ee.row]
        inverses, worst = [], 1.0
        for group in ordering.size_groups:
            entries = group.slot[owner] >= 0
            stack = np.zeros((group.slot_blocks.size, group.size, group.size))
            stack[group.slot[owner[entries]], offset[entries], ordering.offset[n_ee.col[entries]]] = \
                n_ee.data[entries]
            eigenvalues = np.linalg.eigvalsh(stack)
            condition = eigenvalues[:, -1] / np.maximum(eigenvalues[:, 0], np.finfo(float).tiny)
            bad = np.flatnonzero((eigenvalues[:, 0] <= 0) | ~well_conditioned(1.0 / condition))
            if bad.size:
                raise singular_error(np.inf if eigenvalues[bad[0], 0] <= 0 else condition[bad[0]],
                                     [ordering.eliminated_blocks[group.slot_blocks[bad[0]]]])
            worst = max(worst, float(condition.max()))
            inverses.append(np.linalg.inv(stack).ravel())
        self._inverse_ee = sp.csr_matrix(
            (np.concatenate(inverses) if inverses else np.empty(0), (ordering.inverse_rows, ordering.inverse_cols)),
            shape=(e_cols.size, e_cols.size))
        self._inverse_ee.sum_duplicates()          # canonical, for _submatrix
        self._w = (self._inverse_ee @ normal[e_cols][:, c_cols].tocsr()).tocsr()   # W = N_EE⁻¹ N_EC

        schur = self._reduced_camera_system()
        norm = kernels.symmetric_one_norm(schur) if c_cols.size else 1.0
        try:   # factorised in place (S is |C|² numbers); rebuilt only to diagnose a singular one
            with blas_threads(c_cols.size):
                self._factor = cho_factor(schur, lower=True, overwrite_a=True, check_finite=False)
            rcond = rcond_spd(self._solve_reduced, norm, c_cols.size) if c_cols.size else 1.0
            singular = not well_conditioned(rcond)           # also NaN
        except np.linalg.LinAlgError:
            singular, rcond = True, 0.0
        if singular:
            diagnose(self._reduced_camera_system(), [self.labels[c] for c in self._c_cols])
        self.condition_number = max(1.0 / rcond, worst)

    @property
    def parts(self):
        """(N, E, C, W) of the reduction: the equilibrated normal matrix, the columns eliminated and kept, and
        W = N_EE⁻¹ N_EC (sparse), from which the reduced camera system S = N_CC − N_ECᵀ W is formed."""
        return self._normal, self._e_cols, self._c_cols, self._w

    def _reduced_camera_system(self):
        """The lower triangle of S = N_CC − N_CE W (dense, Fortran order), by :func:`schur_kernels`."""
        e_cols, c_cols = self._e_cols, self._c_cols
        return schur_kernels().reduced_camera_system(self._normal[c_cols][:, c_cols].tocsr(),
                                                    self._normal[e_cols][:, c_cols].tocsr(), self._w)

    @cached_property
    def _g(self):
        """G = [−W; I], one row per column of Ã (in its order): built when a covariance block is asked."""
        stacked = sp.vstack([sp.csr_matrix(-self._w), sp.identity(self._c_cols.size, format="csr")]).tocsr()
        permutation = np.concatenate([self._e_cols, self._c_cols])
        inverse_perm = np.empty(permutation.size, dtype=int)
        inverse_perm[permutation] = np.arange(permutation.size)
        g = stacked[inverse_perm]
        g.sum_duplicates()          # canonical CSR: each (row, column) once, columns sorted
        return g

    # ------------------------------------------------------------ solutions
    def _solve_reduced(self, rhs):
        """S⁻¹ b through the Cholesky factor of the reduced camera system."""
        return cho_solve(self._factor, rhs, check_finite=False)

    def _solve_scaled(self, rhs):
        """N_s⁻¹ b by block elimination: y_C = S⁻¹ (b_C − Wᵀ b_E), y_E = N_EE⁻¹ b_E − W y_C."""
        b_e, b_c = rhs[self._e_cols], rhs[self._c_cols]
        y_c = self._solve_reduced(b_c - self._w.T @ b_e) if b_c.size else b_c
        y_e = self._inverse_ee @ b_e - self._w @ y_c
        out = np.empty_like(rhs)
        out[self._e_cols], out[self._c_cols] = y_e, y_c
        return out

    # ---------------------------------------------------------- covariances
    @cached_property
    def _schur_inverse(self):
        """S⁻¹ (dense, |C| × |C|), from the Cholesky factor by LAPACK dpotri."""
        if not self._c_cols.size:
            return np.zeros((0, 0))
        with blas_threads(self._c_cols.size):
            inverse, info = dpotri(self._factor[0], lower=1)
        lower = np.tril(inverse)
        return lower + np.tril(lower, -1).T

    def selected(self, rows, cols):
        """The sub-matrix ((ÃᵀÃ)⁻¹)[rows, cols]: G_I S⁻¹ G_Jᵀ + (N_EE⁻¹)[I, J], unscaled.

        G_I has non-zeros in a few columns K of C only (a landmark's row of W: the cameras that see
        it), so G_I S⁻¹ G_Jᵀ = G_I[:, K] S⁻¹[K, K'] G_J[:, K']ᵀ, a product of small dense matrices.
        """
        rows, cols = np.asarray(rows, dtype=np.intp), np.asarray(cols, dtype=np.intp)
        if self._c_cols.size:
            row_support, g_rows = _compact_rows(self._g, rows)
            same = rows.shape == cols.shape and np.array_equal(rows, cols)     # a block's own covariance
            col_support, g_cols = (row_support, g_rows) if same else _compact_rows(self._g, cols)
            block = g_rows @ self._schur_inverse[np.ix_(row_support, col_support)] @ g_cols.T
        else:
            block = np.zeros((rows.size, cols.size))
        e_rows, e_cols = self._in_e[rows], self._in_e[cols]
        if np.any(e_rows) and np.any(e_cols):
            block[np.ix_(e_rows, e_cols)] += _submatrix(self._inverse_ee, self._position[rows[e_rows]],
                                                        self._position[cols[e_cols]])
        return block / np.outer(self.scale[rows], self.scale[cols])

    def selected_blocks(self, blocks):
        """[((ÃᵀÃ)⁻¹)[I, I] for I in blocks], unscaled: many small diagonal blocks at once.

        The same sum as :meth:`selected`, G_I S⁻¹ G_Iᵀ + (N_EE⁻¹)[I, I], vectorised over blocks of
        one size (a landmark's 2 × 2 among thousands) in chunks of bounded memory.
        """
        blocks = [np.asarray(b, dtype=np.intp) for b in blocks]
        out = [None] * len(blocks)
        for size in sorted({b.size for b in blocks}):
            which = [i for i, b in enumerate(blocks) if b.size == size]
            rows = np.concatenate([blocks[i] for i in which]) if which else np.empty(0, dtype=np.intp)
            result = np.zeros((len(which), size, size))
            if self._c_cols.size and size:
                chunk = max(1, CHUNK // (size * self._c_cols.size))     # blocks per chunk
                for start in range(0, len(which), chunk):
                    part = rows[start * size:(start + chunk) * size]
                    g = self._g[part].toarray()                                  # |part| × |C|
                    gs = g @ self._schur_inverse
                    n = part.size // size
                    result[start:start + n] = np.einsum("bic,bjc->bij", gs.reshape(n, size, -1),
                                                        g.reshape(n, size, -1))
            in_e = self._in_e[rows].reshape(len(which), size)
            if np.any(in_e):
                positions = np.where(in_e, self._position[rows].reshape(len(which), size), 0)
                i, j = np.broadcast_arrays(positions[:, :, None], positions[:, None, :])
                values = np.asarray(self._inverse_ee[i.ravel(), j.ravel()]).reshape(i.shape)
                result += np.where(in_e[:, :, None] & in_e[:, None, :], values, 0.0)
            scale = self.scale[rows].reshape(len(which), size)
            result /= scale[:, :, None] * scale[:, None, :]
            for k, i in enumerate(which):
                out[i] = result[k]
        return out

    def selected_rows(self, rows):
        """((ÃᵀÃ)⁻¹)[rows, :], all columns, in O(u·|rows| + |C|·|rows|) memory (never u × |C|).

        (G_I S⁻¹) Gᵀ is taken as G (G_I S⁻¹)ᵀ, a sparse product row by row, so that every entry is
        the same whatever else is asked with it.
        """
        rows = np.asarray(rows, dtype=np.intp)
        u = self.scale.size
        if self._c_cols.size:
            row_support, g_rows = _compact_rows(self._g, rows)
            block = np.asarray(self._g @ (g_rows @ self._schur_inverse[row_support]).T).T
        else:
            block = np.zeros((rows.size, u))
        e_rows = self._in_e[rows]
        if np.any(e_rows):
            block[np.flatnonzero(e_rows)[:, None], self._e_cols] += \
                self._inverse_ee[self._position[rows[e_rows]]].toarray()
        return block / np.outer(self.scale[rows], self.scale)

    def hat_diagonal(self):
        """h_i = (Ã (ÃᵀÃ)⁻¹ Ãᵀ)_ii for every row of Ã, in O(nnz(Ã)·|C|) time and O(n + |C|²) memory.

        With X = Ã D⁻¹ and Q_s = G S⁻¹ Gᵀ + N_EE⁻¹ (on E × E), h_i = t_i S⁻¹ t_iᵀ + x_i,E N_EE⁻¹ x_i,Eᵀ,
        t_i the row i of T = X G (the rows of X seen from the reduced system): the n × n hat matrix,
        and the u × u cofactor matrix, are never formed.  T S⁻¹ is taken in chunks of rows of at
        most :data:`CHUNK` numbers.
        """
        design = self.design
        scaled = sp.csr_matrix((design.data / self.scale[design.indices], design.indices, design.indptr),
                               shape=design.shape)
        e_part = scaled[:, self._e_cols]
        out = np.asarray(e_part.multiply(e_part @ self._inverse_ee).sum(axis=1)).ravel()
        if self._c_cols.size:
            reduced = (scaled @ self._g).tocsr()                          # T = X G (n × |C|, sparse)
            step = max(1, CHUNK // self._c_cols.size)
            for start in range(0, reduced.shape[0], step):
                rows = reduced[start:start + step]
                out[start:start + step] += np.asarray(rows.multiply(rows @ self._schur_inverse).sum(axis=1)).ravel()
        return out

    def inverse(self):
        """The full (ÃᵀÃ)⁻¹ (u × u, dense): for small problems and tests only."""
        everything = np.arange(self.scale.size)
        return self.selected(everything, everything)

