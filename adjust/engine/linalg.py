"""Normal equations: factorisation, solution, inverse, and a singularity diagnosis.

The whitened design matrix Ã is column-equilibrated (D = diag of its column
norms) before the normal matrix is formed, so that parameters of very different
units — a principal distance of ~2000 units and an angle in radians — do not
spoil the condition number: N_s = D⁻¹ Ãᵀ Ã D⁻¹ has unit diagonal and its
condition number measures the geometry, not the units.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cached_property

import numpy as np

from adjust.engine.dense import cholesky, rcond_spd, triangular_inverse
from adjust.engine.threads import blas_threads
from adjust.errors import SingularConfigurationError

__all__ = ["NormalEquations", "CONDITION_LIMIT", "well_conditioned", "WEAKEST_SHARE", "INVERSE_FACTOR_ORDER", "column_norms",
           "weakest_labels", "singular_error", "diagnose", "spd_inverse", "inverse_2x2"]

#: Largest condition number of the equilibrated normal matrix that we accept.
#: At κ ≈ 1e12 a solution in double precision keeps only ~4 significant digits
#: (ε·κ ≈ 1e-4); beyond that the configuration is treated as singular.
CONDITION_LIMIT = 1e12


def well_conditioned(rcond, margin=1.0):
    """The singularity rule of every path: the reciprocal condition ``rcond`` (1/κ of the equilibrated normal
    matrix; scalar or array) is above ``margin``/:data:`CONDITION_LIMIT` — κ below the limit, or below the limit
    ÷ margin where a path leaves the borderline to another (the stacks: :data:`adjust.kernels.gauss_newton.BATCH_MARGIN`).
    NaN (a factor that is not finite) is not."""
    return rcond * CONDITION_LIMIT > margin


#: Share of the unit weakest eigenvector above which a parameter is named as (part of) what the
#: observations do not determine.
WEAKEST_SHARE = 0.2
#: Order of a dense normal matrix up to which its solves go through the explicit inverse factor L⁻¹
#: (numpy: two matrix products a solve, and no scipy import); above it, through scipy's triangular
#: solves with L.  Chosen by ``benchmarks/dense_solve.py`` (docs/benchmarks.md, "Start-up"): up to this
#: order the numpy path costs at most a third more per iteration, a fraction of a millisecond.
INVERSE_FACTOR_ORDER = 50


def singular_error(condition, undetermined, why=""):
    """The :class:`SingularConfigurationError` naming the parameters (or blocks) left undetermined."""
    shown = "inf" if not np.isfinite(condition) or condition > 1e300 else f"{condition:.1e}"
    return SingularConfigurationError(f"the normal matrix is singular (condition number {shown}): "
                                      f"the observations do not determine {', '.join(undetermined)}{why}")


def weakest_labels(vector, labels, count):
    """Up to ``count`` labels of the largest components (beyond :data:`WEAKEST_SHARE`) of a unit vector."""
    vector = np.asarray(vector)
    return [labels[i] for i in np.argsort(-np.abs(vector)) if abs(vector[i]) > WEAKEST_SHARE][:count]


def diagnose(normal, labels):
    """Raise :func:`singular_error` with the parameters along the weakest eigenvector of ``normal``.

    ``normal`` is an equilibrated normal matrix (or a Schur complement of one) whose lower triangle
    is read; ``labels`` names its rows.
    """
    lower = np.tril(normal)
    if not np.all(np.isfinite(lower)):     # NaN or inf from the Jacobian: no eigenvalues to look at
        bad = ~np.isfinite(np.diagonal(lower))          # a column of Ã with a NaN or inf makes its diagonal so
        if not bad.any():
            bad = ~np.isfinite(lower).all(axis=0) | ~np.isfinite(lower).all(axis=1)
        named = [labels[i] for i in np.flatnonzero(bad)]
        raise singular_error(np.inf, named[:6], " (their entries of the normal matrix are not finite)")
    eigenvalues, eigenvectors = np.linalg.eigh(normal, UPLO="L")
    condition = eigenvalues[-1] / max(eigenvalues[0], np.finfo(float).tiny)
    raise singular_error(condition, weakest_labels(eigenvectors[:, 0], labels, 6))


def column_norms(squares, labels):
    """√ of the column sums of squares of Ã, raising for a zero column (a parameter nothing observes)."""
    norms = np.sqrt(np.asarray(squares, dtype=float).ravel())
    if np.any(norms == 0):
        missing = [labels[i] for i in np.flatnonzero(norms == 0)]
        raise singular_error(np.inf, missing, " (its column of the design matrix is zero)")
    return norms


@dataclass
class NormalEquations:
    """Factorised normal equations of a whitened design matrix.

    The condition number (``condition_number``, 1-norm, estimated from the Cholesky factor as LAPACK
    ``dpocon`` does: :func:`~adjust.engine.dense.rcond_spd`) is checked against
    :data:`CONDITION_LIMIT`; only a singular matrix is eigen-decomposed, to
    name the parameters it leaves undetermined.

    Parameters
    ----------
    design : ndarray (n, u)
        Whitened design matrix Ã.
    labels : list of str
        Parameter labels, used to name the parameters a singular matrix leaves
        undetermined.
    """

    #: the linear solver, as the ``made_by`` record of an output names it (:mod:`adjust.about`)
    kind = "dense"

    design: np.ndarray
    labels: list

    def __post_init__(self):
        norms = column_norms(np.einsum("ij,ij->j", self.design, self.design), self.labels)
        self.scale = norms
        scaled = self.design / norms
        normal = scaled.T @ scaled
        order = normal.shape[0]
        rcond, self._inverse_factor = 0.0, None
        if order > INVERSE_FACTOR_ORDER:
            import scipy.linalg  # noqa: F401  (its solves below; loaded before the block, which then limits its BLAS)
        try:
            with blas_threads(order):
                self._factor = cholesky(normal)
                if order <= INVERSE_FACTOR_ORDER:
                    self._inverse_factor = triangular_inverse(self._factor)
                # reciprocal condition number (1-norm) estimated from the factor, O(u²) a step
                rcond = rcond_spd(self._solve_scaled, np.abs(normal).sum(axis=0).max(), order)
        except np.linalg.LinAlgError:
            pass
        if not well_conditioned(rcond):          # also NaN: a factor that is not finite
            diagnose(normal, self.labels)
        self.condition_number = 1.0 / rcond

    def _solve_scaled(self, rhs):
        """N_s⁻¹ b for the equilibrated N_s = L Lᵀ: by L⁻¹ (two products) or by two triangular solves."""
        if self._inverse_factor is not None:
            return self._inverse_factor.T @ (self._inverse_factor @ rhs)
        from scipy.linalg import cho_solve        # a large dense system only: scipy is not loaded for small ones

        return cho_solve((self._factor, True), rhs, check_finite=False)

    def weakest(self, count=4):
        """Labels of the parameters along the weakest direction of the equilibrated normal matrix."""
        scaled = self.design / self.scale
        _, eigenvectors = np.linalg.eigh(scaled.T @ scaled)
        return weakest_labels(eigenvectors[:, 0], self.labels, count)

    def solve(self, misclosure):
        """Least-squares step δ = (ÃᵀÃ)⁻¹ Ãᵀ ẽ."""
        return self.apply_inverse(self.design.T @ misclosure)

    def apply_inverse(self, rhs):
        """(ÃᵀÃ)⁻¹ b for a vector or matrix b (u × k), through the factor."""
        rhs = np.asarray(rhs, dtype=float)
        scale = self.scale if rhs.ndim == 1 else self.scale[:, None]
        return self._solve_scaled(rhs / scale) / scale

    @cached_property
    def _inverse(self):
        with blas_threads(self.scale.size):
            inv_scaled = (self._inverse_factor.T @ self._inverse_factor if self._inverse_factor is not None
                          else self._solve_scaled(np.eye(self.scale.size)))
        return inv_scaled / np.outer(self.scale, self.scale)

    def inverse(self):
        """(ÃᵀÃ)⁻¹ = (Aᵀ Σ_ll⁻¹ A)⁻¹, the a-priori covariance of the estimates (a copy)."""
        return self._inverse.copy()

    def selected(self, rows, cols):
        """The sub-matrix ((ÃᵀÃ)⁻¹)[rows, cols] for index arrays ``rows``, ``cols``."""
        return self._inverse[np.ix_(rows, cols)]

    def selected_blocks(self, blocks):
        """[((ÃᵀÃ)⁻¹)[I, I] for I in blocks]."""
        return [self._inverse[np.ix_(b, b)] for b in blocks]

    def selected_rows(self, rows):
        """((ÃᵀÃ)⁻¹)[rows, :], all columns."""
        return self._inverse[rows]

    def hat_diagonal(self):
        """h_i = (Ã (ÃᵀÃ)⁻¹ Ãᵀ)_ii, the diagonal of the whitened hat matrix, without its n × n."""
        return np.einsum("ij,ij->i", self.design @ self._inverse, self.design)

    def step_ratio(self, step):
        """max_i |δ_i| / σ_i: the size of a step against the precision of each parameter."""
        if not step.size:
            return 0.0
        return float(np.max(np.abs(step) / np.sqrt(np.diag(self._inverse))))


def inverse_2x2(matrix):
    """Inverses of 2 × 2 matrices (..., 2, 2) by the adjugate: adj(M)/det M (inf/NaN where det M = 0)."""
    m = matrix
    det = m[..., 0, 0] * m[..., 1, 1] - m[..., 0, 1] * m[..., 1, 0]
    adjugate = np.stack([np.stack([m[..., 1, 1], -m[..., 0, 1]], -1), np.stack([-m[..., 1, 0], m[..., 0, 0]], -1)], -2)
    return adjugate / det[..., None, None]


def spd_inverse(matrix):
    """Inverses of symmetric positive-definite matrices (B, k, k), by a Cholesky vectorised over B.

    LAPACK called once per tiny matrix costs ~1 µs each; this loops over the k
    columns in Python with every operation on all B problems at once:
    N = L Lᵀ, X = L⁻¹ (forward substitution), N⁻¹ = Xᵀ X.  A matrix that is not
    positive definite gives NaN (the square root of a negative pivot).
    """
    k = matrix.shape[-1]
    if k > 8:               # the Python loop grows as k³; LAPACK per matrix is then cheaper
        try:
            return np.linalg.inv(matrix)
        except np.linalg.LinAlgError:
            return np.full_like(matrix, np.nan)
    a = [[matrix[:, i, j] for j in range(k)] for i in range(k)]
    chol = [[None] * k for _ in range(k)]
    with np.errstate(all="ignore"):
        for j in range(k):
            pivot = a[j][j] - sum((chol[j][m] ** 2 for m in range(j)), 0.0)
            chol[j][j] = np.sqrt(pivot)
            for i in range(j + 1, k):
                chol[i][j] = (a[i][j] - sum((chol[i][m] * chol[j][m] for m in range(j)), 0.0)) / chol[j][j]
        inv = [[None] * k for _ in range(k)]
        for i in range(k):
            inv[i][i] = 1.0 / chol[i][i]
            for j in range(i - 1, -1, -1):
                inv[i][j] = -sum((chol[i][m] * inv[m][j] for m in range(j, i)), 0.0) * inv[i][i]
        out = np.empty_like(matrix)
        for i in range(k):
            for j in range(i + 1):
                out[:, i, j] = out[:, j, i] = sum(inv[m][i] * inv[m][j] for m in range(i, k))
    return out
