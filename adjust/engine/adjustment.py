"""The Gauss-Markov adjustment: assembly, whitening and the solve.

Model (Gauss-Markov, non-linear, iterated)::

    l + v = f(x),      Σ_ll = σ0² Q_ll,      P = Q_ll⁻¹

with the stochastic parameter blocks entering as pseudo-observations
``x_prior + v_x = x``.  Each observation group is whitened with the Cholesky
factor L of its own covariance block (Σ_g = L Lᵀ), never with a dense inverse
of the whole Σ_ll.  The linearised system in whitened form is

    ẽ = L⁻¹ (l − f(x)),   Ã = L⁻¹ ∂f/∂x,   minimise ‖ẽ − Ã δ‖²,

whose normal matrix Ãᵀ Ã = Aᵀ Σ_ll⁻¹ A = N / σ0².  The iteration itself is the
job of a backend (:mod:`adjust.engine.backends`); the statistics at the solution are
computed once, by :class:`adjust.engine.result.AdjustmentResult`, whatever the
backend.

Reference: W. Niemeier, *Ausgleichungsrechnung*, 2nd ed., de Gruyter 2008,
ch. 4 (Gauss-Markov model) and 9.2 (stochastic unknowns).
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import replace
from functools import cached_property
from typing import TYPE_CHECKING, Any, Literal, TypeAlias

import numpy as np

from adjust.errors import JacobianError, ProblemError, missing_extra
from adjust.engine.covariance import is_diagonal, scaled
from adjust.engine.dense import cholesky, triangular_inverse
from adjust.engine.model import Identity, ObservationGroup, numerical_jacobian
from adjust.engine.linalg import NormalEquations
from adjust.engine.parameters import STOCHASTIC
from adjust.engine.stacks import GroupStack, stack_groups
from adjust.engine.threads import blas_threads

if TYPE_CHECKING:
    import scipy.sparse
    from numpy.typing import ArrayLike, NDArray

    from adjust.engine.parameters import JointPrior, ParameterBlock
    from adjust.engine.result import AdjustmentResult
    from adjust.engine.schur import SchurNormalEquations
    from adjust.engine.sparse import SparseNormalEquations

    #: a whitened design matrix: dense, or sparse on the sparse paths
    Design: TypeAlias = NDArray[np.float64] | scipy.sparse.csr_matrix

__all__ = ["Adjustment", "LINEAR_SOLVERS", "SPARSE_THRESHOLD", "SPARSE_CHOLESKY_SIZE"]

LINEAR_SOLVERS = ("auto", "dense", "schur", "sparse")
#: Number of parameters above which ``linear_solver="auto"`` takes the sparse Schur path.  Below it a
#: dense Cholesky of the u × u normal matrix (u³/3 flops, 8u² bytes) is cheaper than the sparse bookkeeping.
SPARSE_THRESHOLD = 300
#: Entries (rows × columns) up to which a group's whitened Jacobian is linearised as a dense block: below it
#: the per-block triplets cost more Python than the zeros (a photo of 180 landmarks is 180 × 365).
DENSE_GROUP = 2 ** 16
#: Order |C| of the reduced camera system from which ``"auto"`` factorises the whole sparse normal matrix
#: (:class:`~adjust.engine.sparse.SparseNormalEquations`) instead of S densely: measured on the city archive
#: (docs/benchmarks.md, "The large sparse problem"), the two cost the same per iteration at |C| ≈ 400 and the
#: sparse one's ordering (once per pattern) is repaid within a solve and its covariance from |C| ≈ 1,000.
SPARSE_CHOLESKY_SIZE = 1000


class Adjustment:
    """A least-squares adjustment problem, ready to solve.

    Parameters
    ----------
    blocks : sequence of ParameterBlock
    groups : sequence of ObservationGroup
    sigma0 : float
        A-priori standard deviation of unit weight σ0 (default 1).  The
        covariances of the groups and of the stochastic blocks are a-priori
        covariances Σ; the cofactors are Q = Σ / σ0².
    linear_solver : {"auto", "dense", "schur", "sparse"}
        How the normal equations are formed and factorised: dense Cholesky
        (:class:`~adjust.engine.linalg.NormalEquations`), a sparse design matrix
        reduced by the Schur complement on uncoupled blocks
        (:class:`~adjust.engine.schur.SchurNormalEquations`), or a supernodal
        sparse Cholesky of the whole normal matrix
        (:class:`~adjust.engine.sparse.SparseNormalEquations`: the ``sparse`` extra, chompack and CHOLMOD;
        ``"sparse"`` without it is an error, ``"auto"`` takes the Schur path).  ``"auto"`` takes a sparse path above
        :data:`SPARSE_THRESHOLD` parameters, the whole-matrix one when the reduced
        system would have :data:`SPARSE_CHOLESKY_SIZE` unknowns or more.
    eliminate : sequence of str, optional
        Blocks to prefer for elimination on the sparse path (e.g. the
        landmarks); by default every block is a candidate.
    joint_priors : sequence of JointPrior, optional
        Joint a-priori covariances of several stochastic blocks (one
        pseudo-observation group ``"prior:<name>"`` each, instead of one group
        per block).

    Notes
    -----
    The caller's blocks and groups are not modified; :meth:`solve` returns a new
    :class:`~adjust.engine.result.AdjustmentResult`.

    Examples
    --------
    One unknown x measured twice, 1 and 3 with σ = 1: x̂ = 2, σ_x = 1/√2, σ̂0² = 2.

    >>> import numpy as np
    >>> from adjust import Adjustment, Identity, ObservationGroup, ParameterBlock
    >>> x = ParameterBlock("x", np.array([0.0]), ("value",))
    >>> groups = [ObservationGroup(name, Identity(1), ("x",), np.array([value]), np.array([[1.0]]), (name,))
    ...           for name, value in (("first", 1.0), ("second", 3.0))]
    >>> result = Adjustment([x], groups).solve()
    >>> float(result.value("x")[0]), round(float(result.covariance("x")[0, 0]), 12), result.variance_factor
    (2.0, 0.5, 2.0)
    """

    def __init__(self, blocks: Sequence[ParameterBlock], groups: Sequence[ObservationGroup], sigma0: float = 1.0,
                 linear_solver: Literal["auto", "dense", "schur", "sparse"] = "auto",
                 eliminate: Sequence[str] | None = None, joint_priors: Sequence[JointPrior] = ()) -> None:
        self.blocks: dict[str, ParameterBlock] = {}
        for block in blocks:
            if block.name in self.blocks:
                raise ProblemError(f"parameter block {block.name!r} defined twice")
            self.blocks[block.name] = block
        self.sigma0 = float(sigma0)
        if linear_solver not in LINEAR_SOLVERS:
            raise ProblemError(f"unknown linear solver {linear_solver!r}; choose one of {', '.join(LINEAR_SOLVERS)}")
        if linear_solver == "sparse":
            from adjust.engine import sparse
            if not sparse.available():     # asked by name: never the Schur path in its place without a word
                raise missing_extra("linear_solver 'sparse' (CHOLMOD and chompack)", "sparse")
        self.linear_solver = linear_solver
        self.eliminate = None if eliminate is None else list(eliminate)
        self.groups = list(groups)
        for group in self.groups:
            for name in group.blocks:
                if name not in self.blocks:
                    raise ProblemError(f"group {group.name!r} refers to unknown parameter block {name!r}")
        # stochastic blocks become pseudo-observation groups, one per block or per joint prior
        self.joint_priors = list(joint_priors)
        covered: dict[str, str] = {}
        for prior in self.joint_priors:
            for name in prior.blocks:
                if name not in self.blocks or self.blocks[name].status != STOCHASTIC:
                    raise ProblemError(f"joint prior {prior.name!r}: block {name!r} is not a stochastic block")
                if name in covered:
                    raise ProblemError(f"block {name!r} is in two joint priors ({covered[name]!r}, {prior.name!r})")
                covered[name] = prior.name
        self.prior_groups = []
        #: {stochastic block: (its pseudo-observation group, its rows in that group)}
        self.prior_rows = {}
        for prior in self.joint_priors:
            members = [self.blocks[b] for b in prior.blocks]
            self.prior_groups.append(ObservationGroup(
                name=f"prior:{prior.name}", model=Identity([b.size for b in members]), blocks=prior.blocks,
                values=np.concatenate([b.value for b in members]), covariance=prior.covariance,
                labels=tuple(f"{b.name}.{label}" for b in members for label in b.labels)))
            offset = 0
            for b in members:
                self.prior_rows[b.name] = (f"prior:{prior.name}", slice(offset, offset + b.size))
                offset += b.size
        for b in self.blocks.values():
            if b.status == STOCHASTIC and b.name not in covered:
                self.prior_groups.append(ObservationGroup(
                    name=f"prior:{b.name}", model=Identity(b.size), blocks=(b.name,), values=b.value,
                    covariance=b.prior_covariance,  # type: ignore[arg-type]  # a stochastic block has one
                    labels=tuple(f"{b.name}.{label}" for label in b.labels)))
                self.prior_rows[b.name] = (f"prior:{b.name}", slice(0, b.size))
        # columns of the design matrix: one per component of every estimated block
        self.columns = {}
        offset = 0
        for block in self.blocks.values():
            if block.estimated:
                self.columns[block.name] = slice(offset, offset + block.size)
                offset += block.size
        self.n_parameters = offset
        self.all_groups = self.groups + self.prior_groups
        self.group_by_name = {g.name: g for g in self.all_groups}
        if len(self.group_by_name) != len(self.all_groups):
            names = [g.name for g in self.all_groups]
            raise ProblemError(f"observation group {next(n for n in names if names.count(n) > 1)!r} defined twice")
        self.rows = {}
        offset = 0
        for group in self.all_groups:
            self.rows[group.name] = slice(offset, offset + group.size)
            offset += group.size
        self.n_observations = offset
        # a diagonal Σ_g (the common case) keeps only the diagonal of L_g and whitens by a division,
        # without a BLAS call per group and without an m × m factor for a photo of m landmarks
        factors = {g.name: self._factor(g) for g in self.all_groups}
        self._diagonal = {name: f for name, f in factors.items() if f.ndim == 1}
        self._cholesky = {name: f for name, f in factors.items() if f.ndim == 2}
        self._inverse_cholesky: dict[str, NDArray[np.float64]] = {}  # group name → L_g⁻¹ of a correlated group, made on first use
        self._row_patterns: dict[str, Any] = {}     # group name → (rows, local columns) of its Jacobian entries (see _row_pattern)
        self._layouts: dict[str, Any] = {}          # group name → (its columns, the first local column of each block it touches)
        for factor in factors.values():
            factor.flags.writeable = False          # handed out by cholesky(): shared, not to be changed
        # the pseudo-observations of single stochastic blocks with a diagonal Σ (each landmark's σ): their
        # whitened Jacobian is the constant L⁻¹, so they are linearised all at once, not group by group
        simple = [g for g in self.prior_groups if len(g.blocks) == 1 and g.name in self._diagonal]
        self._simple_priors = [g.name for g in simple]
        span = [np.empty(0, dtype=np.intp)]
        self._prior_index = (np.concatenate(span + [np.arange(self.rows[g.name].start, self.rows[g.name].stop)
                                                    for g in simple]),
                             np.concatenate(span + [np.arange(self.columns[g.blocks[0]].start,
                                                              self.columns[g.blocks[0]].stop) for g in simple]),
                             np.concatenate([np.empty(0)] + [g.values for g in simple]),
                             np.concatenate([np.empty(0)] + [self._diagonal[g.name] for g in simple]))
        self._prior_starts = np.cumsum([0] + [g.size for g in simple[:-1]]).astype(np.intp)   # of each group
        # the other groups of one model kind and a diagonal Σ are linearised as stacks, one call for many
        # (adjust.engine.stacks); the block values are read from x followed by the fixed blocks' values
        fixed = [b for b in self.blocks.values() if not b.estimated]
        self._fixed_values = np.concatenate([np.empty(0)] + [np.asarray(b.value, dtype=float).ravel() for b in fixed])
        bounds = self.n_parameters + np.cumsum([0] + [b.size for b in fixed])
        value_index = {name: np.arange(cols.start, cols.stop) for name, cols in self.columns.items()}
        value_index.update((b.name, np.arange(a, z)) for b, a, z in zip(fixed, bounds[:-1], bounds[1:]))
        batched = set(self._simple_priors)
        self._stacks = [GroupStack(groups, self.rows, self.columns, value_index, self.diagonal_factor)
                        for groups in stack_groups([g for g in self.all_groups if g.name not in batched],
                                                   self.diagonal_factor)]
        batched.update(name for stack in self._stacks for name in stack.names)
        self._unstacked = [g for g in self.all_groups if g.name not in batched]      # linearised one by one
        self.sparse = linear_solver in ("schur", "sparse") or (linear_solver == "auto"
                                                               and self.n_parameters > SPARSE_THRESHOLD)

    def cholesky(self, group: str) -> NDArray[np.float64]:
        """L_g, the lower Cholesky factor of a group's covariance Σ_g = L_g L_gᵀ (its whitening factor; read-only).

        An m × m matrix, made on each call for a diagonal Σ_g (see :meth:`diagonal_factor`)."""
        if group in self._diagonal:
            chol = np.diag(self._diagonal[group])
            chol.flags.writeable = False
            return chol
        return self._cholesky[group]

    def inverse_cholesky(self, group: str) -> NDArray[np.float64]:
        """L_g⁻¹, the whitening matrix of a group (read-only; an m × m matrix, made on each call for a diagonal Σ_g)."""
        if group in self._diagonal:
            inverse = np.diag(1.0 / self._diagonal[group])
            inverse.flags.writeable = False
            return inverse
        if group not in self._inverse_cholesky:
            with blas_threads():
                inverse = triangular_inverse(self._cholesky[group])
            inverse.flags.writeable = False
            self._inverse_cholesky[group] = inverse
        return self._inverse_cholesky[group]

    def diagonal_factor(self, group: str) -> NDArray[np.float64] | None:
        """The diagonal of L_g when Σ_g is diagonal (the common ``sigma = …``), else None (read-only)."""
        return self._diagonal.get(group)

    def whiten(self, group: str, values: NDArray[np.float64]) -> NDArray[np.float64]:
        """L_g⁻¹ values for a group's Cholesky factor L_g (a vector or a matrix of its rows)."""
        diagonal = self._diagonal.get(group)
        if diagonal is not None:
            return values / (diagonal if values.ndim == 1 else diagonal[:, None])
        return self.inverse_cholesky(group) @ values

    def normal_equations(self, design: Design, covariances: bool = False
                         ) -> NormalEquations | SchurNormalEquations | SparseNormalEquations:
        """Factorised normal equations of a whitened design matrix from :meth:`linearize`.

        ``covariances``: blocks of the cofactor matrix will be asked (the statistics at a solution); the
        whole-matrix sparse path then factorises once, with the factor its projected inverse needs.
        """
        if self.sparse:
            from adjust.engine import sparse      # the sparse path's modules (and scipy) are loaded only for it
            from adjust.engine.schur import SchurNormalEquations, reduced_size

            blocks = list(self.columns.items())
            large = self.linear_solver == "auto" and reduced_size(design, blocks, self.eliminate) >= SPARSE_CHOLESKY_SIZE
            if sparse.available() and (self.linear_solver == "sparse" or large):
                return sparse.SparseNormalEquations(design, self.parameter_labels, blocks, self.eliminate,
                                                    covariances=covariances)
            return SchurNormalEquations(design, self.parameter_labels, blocks, self.eliminate)
        return NormalEquations(design, self.parameter_labels)

    def group_columns(self, group: ObservationGroup) -> NDArray[np.intp]:
        """Indices of the design-matrix columns a group touches (its estimated blocks, in order)."""
        return np.concatenate([np.arange(self.columns[b].start, self.columns[b].stop)
                               for b in dict.fromkeys(group.blocks) if b in self.columns]
                              or [np.empty(0, dtype=int)])

    @staticmethod
    def _factor(group):
        """L_g, or the diagonal of L_g (1-D) for a diagonal Σ_g (no O(m³) Cholesky, no m × m factor)."""
        covariance = group.covariance
        if is_diagonal(covariance) or np.count_nonzero(covariance) == np.count_nonzero(np.diagonal(covariance)):
            if np.all(group.variances > 0):
                return np.sqrt(group.variances)
            if is_diagonal(covariance):
                raise ProblemError(f"covariance of {group.name} is not positive definite")
        try:
            return cholesky(covariance)
        except np.linalg.LinAlgError:
            raise ProblemError(f"covariance of {group.name} is not positive definite") from None

    @property
    def redundancy(self) -> int:
        """Redundancy r = n − u (observations incl. pseudo-observations minus unknowns)."""
        return self.n_observations - self.n_parameters

    @property
    def parameter_labels(self) -> list[str]:
        """Label ``block.component`` of every column of the design matrix."""
        return [f"{name}.{label}" for name in self.columns for label in self.blocks[name].labels]

    @cached_property
    def rounding_floor(self) -> float:
        """(16 ε)² Σ_g ‖L_g⁻¹ l_g‖²: the vᵀPv that float64 rounding alone can leave in the residuals of exact
        data (each whitened misclosure carries an error of a few ε times its whitened observation)."""
        total = sum(float(np.sum(self.whiten(g.name, np.asarray(g.values, dtype=float)) ** 2))
                    for g in self.all_groups)
        return (16 * np.finfo(float).eps) ** 2 * total

    def start_vector(self) -> NDArray[np.float64]:
        """Initial values of the estimated parameters, as one vector."""
        x = np.empty(self.n_parameters)
        for name, cols in self.columns.items():
            x[cols] = self.blocks[name].start
        return x

    def block_values(self, x: NDArray[np.float64]) -> dict[str, NDArray[np.float64]]:
        """Map a parameter vector back to ``{block name: value}`` (fixed blocks included)."""
        return {name: (x[self.columns[name]] if name in self.columns else block.value)
                for name, block in self.blocks.items()}

    def domain_problems(self, x: NDArray[np.float64], limit: int = 6) -> list[tuple[str, str]]:
        """``[(group name, reason), …]``: the groups whose model rejects its block values at x
        (:meth:`~adjust.engine.model.Model.check`; e.g. a landmark behind a camera), at most ``limit``."""
        values = self.block_values(x)
        out = []
        for group in self.groups:
            for index, reason in group.model.check(*(values[b] for b in group.blocks)):
                label = "" if index is None or index >= len(group.labels) else f"{group.labels[index]} "
                out.append((group.name, label + reason))
                if len(out) >= limit:
                    return out
        return out

    def linearize(self, x: NDArray[np.float64]) -> tuple[NDArray[np.float64], Design]:
        """Whitened misclosures ẽ and design matrix Ã at x.

        Returns
        -------
        misclosure : ndarray (n,)
            ẽ = L⁻¹ (l − f(x)).
        design : ndarray (n, u), or scipy.sparse.csr_matrix on the sparse path
            Ã = L⁻¹ ∂f/∂x.
        """
        values = self.block_values(x) if self._unstacked else None
        misclosure = np.empty(self.n_observations)
        parts = []
        for group in self._unstacked:
            rows = self.rows[group.name]
            misclosure[rows], columns, block = self._whitened_rows(group, values)
            parts.append((rows.start, columns, block))
        stacked = np.concatenate([x, self._fixed_values])
        for stack in self._stacks:                                    # (global rows, columns, values)
            misclosure[stack.rows], entries = stack.linearize(stacked)
            parts.append((0, np.arange(self.n_parameters), entries))
        prior_rows, columns, observed, scale = self._prior_index      # l + v = x, Ã = L⁻¹ on the block
        misclosure[prior_rows] = (observed - x[columns]) / scale
        parts.append((0, columns, (prior_rows, np.arange(prior_rows.size), 1.0 / scale)))
        if self.sparse:   # exact zeros dropped: they decide which blocks the Schur path may eliminate
            import scipy.sparse as sp

            triplets = []
            for start, columns, block in parts:
                if isinstance(block, tuple):                  # (rows, local columns, values) of the group
                    r, c, data = block
                else:
                    r, c = np.nonzero(block)
                    data = block[r, c]
                triplets.append((start + r, columns[c], data))
            all_rows, cols, data = (np.concatenate(t) for t in zip(*triplets))
            design = sp.csr_matrix((data, (all_rows, cols)), shape=(self.n_observations, self.n_parameters))
            design.eliminate_zeros()
            return misclosure, design
        design = np.zeros((self.n_observations, self.n_parameters))
        for start, columns, block in parts:
            if isinstance(block, tuple):
                r, c, data = block
                np.add.at(design, (start + r, columns[c]), data)
            else:
                design[np.ix_(np.arange(start, start + block.shape[0]), columns)] = block
        return misclosure, design

    def _whitened_rows(self, group, values):
        """(ẽ_g, the group's columns, Ã_g on those columns) at the block ``values``.

        Ã_g is an array, or, for a group with a diagonal Σ_g (whitening scales rows, and keeps the
        pattern) of more than :data:`DENSE_GROUP` entries, the triplets (rows, local columns, values)
        of its entries (O(m) for m image coordinates of m landmarks,
        :meth:`~adjust.engine.model.Model.evaluate_rows`).
        """
        predicted, jacobians = group.model.evaluate_rows(*(values[b] for b in group.blocks))
        layout = self._layouts.get(group.name)
        if layout is None:                         # the columns do not change between linearisations
            local = [b for b in dict.fromkeys(group.blocks) if b in self.columns]
            starts = np.cumsum([0] + [self.blocks[b].size for b in local])
            layout = (self.group_columns(group), dict(zip(local, starts)))
            self._layouts[group.name] = layout
        columns, starts = layout
        misclosure = self.whiten(group.name, group.model.residual(group.values, predicted))
        diagonal = self._diagonal.get(group.name)
        if diagonal is None or group.size * columns.size <= DENSE_GROUP:
            block = np.zeros((group.size, columns.size))
            for name, (rows, jac) in zip(group.blocks, jacobians):
                if name in starts:   # a block the model takes twice gets the sum of its Jacobians
                    block[slice(None) if rows is None else rows,
                          starts[name]:starts[name] + self.blocks[name].size] += jac
            return misclosure, columns, self.whiten(group.name, block)
        data = [np.ravel(jac) for name, (_, jac) in zip(group.blocks, jacobians) if name in starts]
        data = np.concatenate(data) if data else np.empty(0)
        pattern = self._row_patterns.get(group.name)
        if pattern is None or pattern[0].size != data.size:    # the rows are the model's structure: made once
            pattern = self._row_pattern(group, jacobians, starts)
            self._row_patterns[group.name] = pattern
        r, c = pattern
        return misclosure, columns, (r, c, data / diagonal[r])

    def _row_pattern(self, group, jacobians, starts):
        """(rows, local columns) of a group's Jacobian entries, in the order :meth:`_whitened_rows` ravels them."""
        rows_out, cols_out = [np.empty(0, dtype=np.intp)], [np.empty(0, dtype=np.intp)]
        for name, (rows, jac) in zip(group.blocks, jacobians):
            if name in starts:
                k = self.blocks[name].size
                rows = np.arange(group.size) if rows is None else np.asarray(rows, dtype=np.intp)
                rows_out.append(np.repeat(rows, k))
                cols_out.append(np.tile(np.arange(starts[name], starts[name] + k), rows.size))
        return np.concatenate(rows_out), np.concatenate(cols_out)

    def cost(self, x: NDArray[np.float64]) -> float:
        """Weighted sum of squares ẽᵀẽ = (l − f)ᵀ Σ⁻¹ (l − f) (no Jacobian)."""
        values = self.block_values(x) if self._unstacked else None
        rows, columns, observed, scale = self._prior_index
        e = (observed - x[columns]) / scale
        squares = dict(zip(self._simple_priors, np.add.reduceat(e * e, self._prior_starts).tolist() if e.size else ()))
        stacked = np.concatenate([x, self._fixed_values])
        for stack in self._stacks:
            e = stack.misclosure(stacked)
            squares.update(zip(stack.names, np.einsum("ij,ij->i", e, e).tolist()))
        total = 0.0
        for group in self.all_groups:              # summed group by group, in order, as the statistics are
            if group.name in squares:
                total += squares[group.name]
                continue
            assert values is not None        # a group outside the stacks: the blocks' values were made above
            predicted = group.model.predict(*(values[b] for b in group.blocks))
            e = self.whiten(group.name, group.model.residual(group.values, predicted))
            total += float(e @ e)
        return total

    def rescaled(self, factors: Mapping[str, float | ArrayLike] | None = None,
                 start: Mapping[str, ArrayLike] | None = None) -> Adjustment:
        """A copy with rescaled covariances and/or other initial values.

        Parameters
        ----------
        factors : dict, optional
            ``{group name: f}`` with f a scalar (Σ_g ← f·Σ_g, a variance
            component) or a vector of one factor per observation
            (Σ_g ← D Σ_g D, D = diag(√f), a robust reweighting).  Stochastic
            blocks are rescaled through their pseudo-observation group
            ``"prior:<block>"``.
        start : dict, optional
            ``{block name: value}`` initial values (e.g. a previous solution).
        """
        factors = factors or {}
        start = start or {}

        blocks = []
        for block in self.blocks.values():
            changes = {}
            if f"prior:{block.name}" in factors:
                changes["prior_covariance"] = scaled(block.prior_covariance, factors[f"prior:{block.name}"])
            if block.name in start and block.estimated:
                changes["start"] = start[block.name]
            blocks.append(replace(block, **changes) if changes else block)
        groups = [replace(g, covariance=scaled(g.covariance, factors[g.name])) if g.name in factors else g
                  for g in self.groups]
        joint = [replace(p, covariance=scaled(p.covariance, factors[f"prior:{p.name}"]))
                 if f"prior:{p.name}" in factors else p for p in self.joint_priors]
        return Adjustment(blocks, groups, sigma0=self.sigma0, linear_solver=self.linear_solver,
                          eliminate=self.eliminate, joint_priors=joint)

    def reobserved(self, values: Mapping[str, ArrayLike], start: Mapping[str, ArrayLike] | None = None) -> Adjustment:
        """A copy observing other values: the same models, weights and priors (a what-if).

        Parameters
        ----------
        values : dict
            ``{group name: l}`` the new observation vector of each group named.
        start : dict, optional
            ``{block name: value}`` initial values, as :meth:`rescaled`.
        """
        groups = [replace(g, values=np.asarray(values[g.name], dtype=float)) if g.name in values else g
                  for g in self.groups]
        unknown = set(values) - {g.name for g in self.groups}
        if unknown:
            raise ProblemError(f"no observation group {sorted(unknown)[0]!r} to observe again")
        copy = Adjustment(list(self.blocks.values()), groups, sigma0=self.sigma0, linear_solver=self.linear_solver,
                          eliminate=self.eliminate, joint_priors=self.joint_priors)
        return copy.rescaled(start=start) if start else copy

    def check_jacobians(self, rtol: float = 1e-5, step: float = 1e-6) -> None:
        """Compare every model's analytic Jacobian with central differences at the start values.

        The step for a component x is ``step·max(1, |x|)``, so the truncation
        error is O(step²) relative; ``rtol`` is relative to the largest entry of
        each block's Jacobian.

        Raises
        ------
        JacobianError
            Naming the group, the block, the worst entry and both values.
        """
        values = self.block_values(self.start_vector())
        for group in self.groups:
            blocks = [values[b] for b in group.blocks]
            _, analytic = group.model.evaluate(*blocks)
            numeric = numerical_jacobian(group.model, blocks, step)
            for name, a, n in zip(group.blocks, analytic, numeric):
                a = np.asarray(a, dtype=float)
                if a.shape != n.shape:
                    raise JacobianError(f"group {group.name}: the Jacobian with respect to {name} has shape "
                                        f"{a.shape}, expected {n.shape}")
                if not n.size:
                    continue
                scale = max(float(np.max(np.abs(n))), float(np.finfo(float).tiny))
                worst = np.unravel_index(np.argmax(np.abs(a - n)), n.shape)
                error = float(abs(a[worst] - n[worst])) / scale
                if not error <= rtol:
                    raise JacobianError(
                        f"group {group.name}: ∂f/∂{name}[{worst[0]}, {worst[1]}] is {a[worst]:.6g} analytically "
                        f"but {n[worst]:.6g} by central differences (error {error:.1e} of the largest entry)")

    def solve(self, backend: str = "gauss-newton", check_jacobian: bool = False, **options: Any) -> AdjustmentResult:
        """Iterate to the least-squares solution and compute its statistics.

        Parameters
        ----------
        backend : str
            Name of the solver backend (see :mod:`adjust.engine.backends`).
        check_jacobian : bool
            First compare every model's Jacobian with finite differences
            (:meth:`check_jacobians`) and raise :class:`~adjust.errors.JacobianError`
            on a mismatch.
        **options
            Passed to the backend (``max_iterations``, ``xtol``, ``ftol``).

        Returns
        -------
        AdjustmentResult

        Raises
        ------
        SingularConfigurationError
            If the normal matrix is numerically singular.
        ConvergenceError
            If the iteration does not converge.
        """
        from adjust.engine.backends import check_options, get_backend
        from adjust.engine.result import AdjustmentResult

        solver = get_backend(backend)
        check_options(backend, options)
        if check_jacobian:
            self.check_jacobians()
        with blas_threads():       # small matrices: one BLAS thread (large factorisations take them all)
            solution = solver(self, **options)
        return AdjustmentResult(self, solution)
