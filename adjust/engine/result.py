"""Results of an adjustment: estimates, residuals and their statistics.

Notation (Niemeier 2008, ch. 4; Förstner & Wrobel 2016, ch. 4):

======================  ==============================================
``variance_factor``     σ̂0² = vᵀ P v / r,  r = n − u  (a posteriori)
``cofactor``            Q_xx = N⁻¹,  N = Aᵀ P A,  P = Q_ll⁻¹ = σ0² Σ_ll⁻¹
``covariance_prior``    Σ_xx = σ0² Q_xx   (a priori scale)
``covariance_posterior`` Σ̂_xx = σ̂0² Q_xx  (a posteriori scale, r > 0)
``residuals``           v = f(x̂) − l  (corrections: l + v = f(x̂))
``residual_cofactor``   Q_vv = Q_ll − A Q_xx Aᵀ
``redundancy_numbers``  r_i = (Q_vv P)_ii,  Σ r_i = r (P block-diagonal by group)
======================  ==============================================

Everything is evaluated at the final estimate, from one linearisation, and is
shared by all backends.  Only the diagonal blocks of Q_vv (one per observation
group) are formed, and only the blocks of Q_xx they need (the columns each group
touches, :meth:`~adjust.engine.linalg.NormalEquations.selected`), so that the sparse
path never forms the u × u inverse.  A group with a diagonal Σ_g (each photo's
``sigma = …``, each landmark's) needs only the diagonal h_i of the whitened hat
matrix H̃ = Ã Q_xx Ãᵀ σ0², taken for all rows at once from the reduced system
(:meth:`~adjust.engine.schur.SchurNormalEquations.hat_diagonal`): a photo of n
landmarks costs O(n), not its n × n block H̃_gg.  A full Σ_g is an m × m input,
and its m × m block H̃_gg is then formed.
"""

from __future__ import annotations

from collections.abc import Sequence
from functools import cached_property
from typing import TYPE_CHECKING, Literal, TypeAlias, overload

import numpy as np

from adjust.engine.threads import blas_threads

if TYPE_CHECKING:
    from numpy.typing import NDArray

    from adjust.engine.adjustment import Adjustment
    from adjust.engine.backends.run import SolverRun
    from adjust.engine.model import ObservationGroup

    Array: TypeAlias = NDArray[np.float64]
    Indices: TypeAlias = Sequence[int] | NDArray[np.intp]

__all__ = ["AdjustmentResult"]


class AdjustmentResult:
    """Estimates and statistics of a solved :class:`~adjust.engine.adjustment.Adjustment`.

    Attributes
    ----------
    converged : bool
    iterations : int
    message : str
        How the iteration ended.
    redundancy : int
        r = n − u.
    sigma0_prior : float
        σ0, the a-priori standard deviation of unit weight.
    misclosure : ndarray (n,)
        ẽ = L⁻¹ (l − f(x̂)), the whitened misclosures at the estimate (v = −L ẽ).
    design : ndarray (n, u), or scipy.sparse.csr_matrix on the sparse path
        Ã = L⁻¹ ∂f/∂x at the estimate, the whitened design matrix of the statistics.
    backend : str
        The backend that ran (``gauss-newton``, ``ceres (…)``).
    linear_solver : str
        The normal equations the statistics were computed with (``dense``, ``schur``, ``sparse``).

    Examples
    --------
    From the root of a clone of the repository (its ``examples/`` folder is not installed):

    >>> import adjust
    >>> adjustment, _ = adjust.build_adjustment(adjust.load("examples/barcelona_port.toml"))
    >>> result = adjustment.solve()
    >>> result.value("station:mirador").round(1), result.redundancy, result.variance_factor
    (array([-3932.1, -1852.2]), 0, None)
    >>> result.covariance("station:mirador").shape
    (2, 2)
    """

    def __init__(self, adjustment: Adjustment, solution: SolverRun) -> None:
        self.adjustment = adjustment
        self.x = np.array(solution.x)
        self.converged = solution.converged
        self.iterations = solution.iterations
        self.message = solution.message
        self.cost_history = solution.cost_history
        self.backend = solution.backend
        self.redundancy = adjustment.redundancy
        self.sigma0_prior = adjustment.sigma0
        # the backend's last linearisation is at x: taken, not made again
        self.misclosure, self.design = (solution.linearization if solution.linearization is not None
                                        else adjustment.linearize(self.x))
        self.normal_equations = adjustment.normal_equations(self.design, covariances=True)
        self.linear_solver = self.normal_equations.kind

    # ----------------------------------------------------------- parameters
    @cached_property
    def values(self) -> dict[str, Array]:
        """Estimated value of every block (fixed blocks at their value), by name."""
        return self.adjustment.block_values(self.x)

    def value(self, block: str) -> Array:
        """Estimate of one block."""
        return self.values[block]

    @cached_property
    def covariance_prior(self) -> Array:
        """Σ_xx = σ0² Q_xx = (Aᵀ Σ_ll⁻¹ A)⁻¹, all estimated parameters (u × u, dense: small problems)."""
        with blas_threads():
            return self.normal_equations.inverse()

    @cached_property
    def cofactor(self) -> Array:
        """Q_xx = N⁻¹ = Σ_xx / σ0²."""
        return self.covariance_prior / self.sigma0_prior ** 2

    @cached_property
    def weighted_sum_of_squares(self) -> float:
        """Ω = vᵀ P v = σ0² · vᵀ Σ_ll⁻¹ v."""
        return self.sigma0_prior ** 2 * float(self.misclosure @ self.misclosure)

    @property
    def rounding_floor(self) -> float:
        """The vᵀPv rounding alone can leave (:attr:`Adjustment.rounding_floor`)."""
        return self.adjustment.rounding_floor

    @cached_property
    def variance_factor(self) -> float | None:
        """σ̂0² = vᵀ P v / r, or None when r = 0."""
        if self.redundancy <= 0:
            return None
        return self.weighted_sum_of_squares / self.redundancy

    @property
    def sigma0_post(self) -> float | None:
        """σ̂0, or None when r = 0."""
        return None if self.variance_factor is None else float(np.sqrt(self.variance_factor))

    @cached_property
    def covariance_posterior(self) -> Array | None:
        """Σ̂_xx = σ̂0² Q_xx, or None when r = 0."""
        if self.variance_factor is None:
            return None
        return self.variance_factor * self.cofactor

    @overload
    def covariance(self, block: str, other: str | None = None, posterior: Literal[False] = False) -> Array: ...

    @overload
    def covariance(self, block: str, other: str | None = None, *, posterior: bool) -> Array | None: ...

    def covariance(self, block: str, other: str | None = None, posterior: bool = False) -> Array | None:
        """Covariance sub-matrix of one block (or the cross-covariance of two).

        Returns a zero matrix for fixed blocks, None for ``posterior=True``
        when r = 0.
        """
        other = block if other is None else other
        if posterior and self.variance_factor is None:
            return None
        blocks, columns = self.adjustment.blocks, self.adjustment.columns
        if block not in columns or other not in columns:
            return np.zeros((blocks[block].size, blocks[other].size))
        cache = self.__dict__.setdefault("_block_covariances", {})     # a block's own: asked for both scales
        if (block, other) not in cache:
            rows, cols = (np.arange(columns[b].start, columns[b].stop) for b in (block, other))
            cache[block, other] = self.prior_block(rows, cols)
            cache[block, other].flags.writeable = False
        covariance = cache[block, other].copy()
        return self.variance_factor * covariance / self.sigma0_prior ** 2 if posterior else covariance

    @blas_threads()   # small matrices: one BLAS thread (adjust.engine.threads)
    def block_covariances(self, names: Sequence[str], posterior: bool = False) -> dict[str, Array | None]:
        """{block: its covariance} for many blocks, taken together (as :meth:`covariance` takes each)."""
        columns = self.adjustment.columns
        cache = self.__dict__.setdefault("_block_covariances", {})
        missing = [b for b in dict.fromkeys(names) if b in columns and (b, b) not in cache]
        ranges = [np.arange(columns[b].start, columns[b].stop) for b in missing]
        for name, block in zip(missing, self.normal_equations.selected_blocks(ranges)):
            cache[name, name] = block
            cache[name, name].flags.writeable = False
        return {b: self.covariance(b, posterior=posterior) for b in names}

    @blas_threads()   # small matrices: one BLAS thread (adjust.engine.threads)
    def prior_block(self, rows: Indices, cols: Indices) -> Array:
        """Σ_xx[rows, cols] (a priori) for column indices, without the u × u matrix on the sparse path."""
        return self.normal_equations.selected(rows, cols)

    # ------------------------------------------------------------ residuals
    def group(self, name: str) -> ObservationGroup:
        """The observation group (or pseudo-observation group) called ``name``."""
        return self.adjustment.group_by_name[name]

    def residuals(self, group: str) -> Array:
        """Corrections v = f(x̂) − l of one group (pseudo-observations: ``"prior:<block>"``)."""
        rows = self.adjustment.rows[group]
        factor = self.adjustment.diagonal_factor(group)
        if factor is not None:
            return -(factor * self.misclosure[rows])
        return -(self.adjustment.cholesky(group) @ self.misclosure[rows])

    def adjusted_observations(self, group: str) -> Array:
        """l̂ = l + v."""
        return self.group(group).values + self.residuals(group)

    def group_design(self, group: str) -> tuple[NDArray[np.intp], Array]:
        """(columns, Ã_g): the columns a group touches and its whitened design rows on them (dense)."""
        adjustment = self.adjustment
        columns = adjustment.group_columns(self.group(group))
        design = self.design[adjustment.rows[group]][:, columns]
        return columns, (design.toarray() if hasattr(design, "toarray") else design)

    @blas_threads()   # small matrices: one BLAS thread (adjust.engine.threads)
    def hat_block(self, group: str) -> Array:
        """H̃_gg = Ã_g Σ_xx Ã_gᵀ, the group's diagonal block of the whitened hat matrix (computed once per group)."""
        cache = self.__dict__.setdefault("_hat_blocks", {})
        if group not in cache:
            columns, design = self.group_design(group)
            cache[group] = design @ self.normal_equations.selected(columns, columns) @ design.T
            cache[group].flags.writeable = False          # shared by the statistics that use it
        return cache[group]

    @cached_property
    def hat_diagonal(self) -> Array:
        """h_i = H̃_ii = (Ã Σ_xx Ãᵀ)_ii for every row (all groups, pseudo-observations included), read-only."""
        diagonal = self.normal_equations.hat_diagonal()
        diagonal.flags.writeable = False
        return diagonal

    def _diagonal(self, group):
        """(l, h): the diagonal of L_g and the group's h_i when Σ_g is diagonal, else None."""
        factor = self.adjustment.diagonal_factor(group)
        return None if factor is None else (factor, self.hat_diagonal[self.adjustment.rows[group]])

    def residual_cofactor(self, group: str) -> Array:
        """Q_vv of one group (its diagonal block): Q_ll − A Q_xx Aᵀ."""
        chol = self.adjustment.cholesky(group)
        whitened = np.eye(chol.shape[0]) - self.hat_block(group)
        return chol @ whitened @ chol.T / self.sigma0_prior ** 2

    def residual_cofactor_diagonal(self, group: str) -> Array:
        """(Q_vv)_ii of one group, the diagonal of :meth:`residual_cofactor` (O(m) for a diagonal Σ_g)."""
        diagonal = self._diagonal(group)
        if diagonal is None:
            return np.diag(self.residual_cofactor(group)).copy()
        factor, hat = diagonal
        return factor * (1.0 - hat) * factor / self.sigma0_prior ** 2

    def redundancy_numbers(self, group: str) -> Array:
        """r_i = (Q_vv P)_ii of one group (in [0, 1] for uncorrelated observations; Σ r_i = r)."""
        diagonal = self._diagonal(group)
        if diagonal is not None:
            return 1.0 - diagonal[1]                              # L (I − H̃_gg) L⁻¹ with L diagonal
        chol = self.adjustment.cholesky(group)
        reduced = np.eye(chol.shape[0]) - self.hat_block(group)
        # (Q_vv P)_gg = L (I − H̃_gg) L⁻¹, P block-diagonal like Σ_ll
        return np.diag(chol @ reduced @ self.adjustment.inverse_cholesky(group)).copy()

    def weighted_residuals(self, group: str) -> Array:
        """Σ⁻¹ v of one group (a-priori scale): the numerator of Baarda's w."""
        factor = self.adjustment.diagonal_factor(group)
        if factor is not None:
            return self.residuals(group) / factor / factor
        inverse = self.adjustment.inverse_cholesky(group)
        return inverse.T @ (inverse @ self.residuals(group))

    def test_weights(self, group: str) -> Array:
        """M_ii, the diagonal of M = Σ⁻¹ Σ_vv Σ⁻¹ of one group (a-priori scale): the denominator of Baarda's w."""
        diagonal = self._diagonal(group)
        if diagonal is not None:
            factor, hat = diagonal
            return (1.0 - hat) / factor / factor
        inverse = self.adjustment.inverse_cholesky(group)
        reduced = np.eye(inverse.shape[0]) - self.hat_block(group)
        return np.einsum("ki,kl,li->i", inverse, reduced, inverse)

    def controllability(self, group: str) -> Array:
        """c_i = M_ii / (Σ⁻¹)_ii ∈ [0, 1]: the share of an error of observation i its residuals reveal.

        Equal to the redundancy number r_i for uncorrelated observations; with
        correlations r_i can be negative or exceed 1, while c_i stays in [0, 1]
        (Σ_vv ≤ Σ, so M ≤ Σ⁻¹).
        """
        diagonal = self._diagonal(group)
        if diagonal is not None:
            return 1.0 - diagonal[1]
        inverse = self.adjustment.inverse_cholesky(group)
        return self.test_weights(group) / np.einsum("ki,ki->i", inverse, inverse)

    @blas_threads()   # small matrices: one BLAS thread (adjust.engine.threads)
    def influence(self, group: str, rows: Indices) -> Array:
        """Σ_xx[rows, g] A_gᵀ Σ_g⁻¹: the shift of the parameters ``rows`` (column indices) per unit error
        of each observation of the group (∂x̂/∂l_g, a-priori scale)."""
        return self.influences([group], rows)[0]

    def influences(self, groups: Sequence[str], rows: Indices) -> list[Array]:
        """:meth:`influence` of several groups at once, from one Σ_xx[rows, :] (all columns) and one
        product with the groups' design rows: a few calls for thousands of small groups, and each
        group's figures the same whichever groups come with it."""
        adjustment = self.adjustment
        slices = [adjustment.rows[g] for g in groups]
        index = np.concatenate([np.arange(s.start, s.stop) for s in slices])
        covariance = self.normal_equations.selected_rows(np.asarray(rows))      # Σ_xx[rows, :]
        effect = np.asarray(self.design[index] @ covariance.T).T                 # Σ_xx[rows, :] Ã_gᵀ
        out, offset = [], 0
        for g, s in zip(groups, slices):
            part = effect[:, offset:offset + s.stop - s.start]
            offset += s.stop - s.start
            factor = adjustment.diagonal_factor(g)
            out.append(part / factor if factor is not None else part @ self.adjustment.inverse_cholesky(g))
        return out

    @property
    def group_names(self) -> list[str]:
        """Names of all observation groups, pseudo-observations last."""
        return [g.name for g in self.adjustment.all_groups]
