"""Ceres Solver backend (through pyceres): the same adjustment as Ceres residual blocks.

Every observation group g — and every pseudo-observation group
``"prior:<block>"`` of a stochastic block — is one residual block with the
whitened residual and Jacobians

    r_g = L_g⁻¹ (f_g(x) − l_g) = −ẽ_g,      ∂r_g/∂x_b = L_g⁻¹ ∂f_g/∂x_b = Ã_g,b,

Σ_g = L_g L_gᵀ, from the group's own model (``evaluate``, and ``residual``
which wraps angles), so that Ceres minimises ½ Σ_g ‖r_g‖² = ½ ẽᵀẽ, half the
cost of :meth:`~adjust.engine.adjustment.Adjustment.cost`.  Fixed blocks are constant
parameter blocks.  The minimiser is Ceres' Levenberg-Marquardt with the sparse
Schur complement (``SPARSE_SCHUR``: Ceres eliminates an independent set of
blocks — stations or landmarks — first, as in bundle adjustment).

This backend exists to cross-check the Gauss-Newton backend and to offer Ceres'
robust losses; the statistics at its solution come, as for every backend, from
:class:`~adjust.engine.result.AdjustmentResult`.  :func:`ceres_covariance` gives
Ceres' own covariance of chosen blocks for comparison.

References: S. Agarwal, K. Mierle et al., *Ceres Solver*, ceres-solver.org
("Modeling Non-linear Least Squares", "Solving Non-linear Least Squares",
"Covariance Estimation"); the Python bindings pyceres (github.com/cvg/pyceres).
"""

from __future__ import annotations

import numpy as np
import pyceres

from adjust.errors import ConvergenceError, ProblemError, SingularConfigurationError
from adjust.engine.backends.diagnosis import domain_notes
from adjust.engine.backends.run import SolverRun

__all__ = ["ceres", "ceres_covariance", "ceres_problem", "GroupCost", "LOSSES"]

#: Ceres loss functions by name; ρ(s) of the squared norm s = ‖r_g‖² of a whole group's
#: whitened residual, with scale a (in units of σ): Huber ρ = s for s ≤ a², 2a√s − a² beyond;
#: Cauchy ρ = a² log(1 + s/a²).
LOSSES = {"huber": pyceres.HuberLoss, "cauchy": pyceres.CauchyLoss}

#: Ceres' termination tolerances.  At 10⁻¹⁵ the relative cost change and the relative step are at
#: the level of rounding (ε ≈ 2.2·10⁻¹⁶), so Ceres stops at the numerical floor of the minimum —
#: either when no step decreases the cost any more (the trust region shrinks to its minimum) or
#: when a step is below 10⁻¹⁵ of |x|.
TOLERANCES = {"function_tolerance": 1e-15, "gradient_tolerance": 1e-16, "parameter_tolerance": 1e-15}


class GroupCost(pyceres.CostFunction):
    """One observation group as a Ceres cost function.

    Parameters
    ----------
    group : ObservationGroup
    whitening : ndarray (m, m)
        L⁻¹, the inverse of the lower Cholesky factor of the group's covariance Σ_g = L Lᵀ
        (:meth:`~adjust.engine.adjustment.Adjustment.inverse_cholesky`).
    sizes : dict
        ``{block name: number of components}``.

    Notes
    -----
    The parameter blocks are the group's distinct blocks (``names``) in their
    first order of appearance; a block a model takes twice gets the sum of its
    Jacobians, as in :meth:`~adjust.engine.adjustment.Adjustment.linearize`.
    """

    def __init__(self, group, whitening, sizes, fixed=None):
        super().__init__()
        self.group = group
        # L⁻¹, the engine's whitening matrix of the group (Ceres evaluates each block dozens of times:
        # two small products per call, the same as the engine's own whitening)
        self.whitening = whitening
        # fixed blocks are not Ceres parameter blocks at all (their values are closed over): pyceres
        # 2.6 mishandles the NULL Jacobian Ceres passes for a constant block (heap corruption)
        self.fixed = dict(fixed or {})
        self.names = [b for b in dict.fromkeys(group.blocks) if b not in self.fixed]
        self._position = [self.names.index(b) if b not in self.fixed else None for b in group.blocks]
        self.set_num_residuals(group.size)
        self.set_parameter_block_sizes([sizes[name] for name in self.names])

    def whitened(self, parameters):
        """Whitened residual r = L⁻¹(f − l) and Jacobians L⁻¹ ∂f/∂x_b, one per distinct estimated block."""
        values = [self.fixed[b] if i is None else np.array(parameters[i], dtype=float)
                  for b, i in zip(self.group.blocks, self._position)]
        predicted, jacobians = self.group.model.evaluate(*values)
        misclosure = self.group.model.residual(self.group.values, predicted)   # l − f, angles wrapped
        residual = -(self.whitening @ misclosure)
        summed = [np.zeros((self.group.size, np.size(parameters[i]))) for i in range(len(self.names))]
        for i, jacobian in zip(self._position, jacobians):
            if i is not None:
                summed[i] += jacobian
        return residual, [self.whitening @ j for j in summed]

    def Evaluate(self, parameters, residuals, jacobians):  # noqa: N802 (Ceres' name)
        """Fill Ceres' buffers (Jacobians row-major); False tells Ceres the point is not admissible."""
        with np.errstate(all="ignore"):
            residual, whitened = self.whitened(parameters)
        if not (np.all(np.isfinite(residual)) and all(np.all(np.isfinite(j)) for j in whitened)):
            return False
        residuals[:] = residual
        if jacobians is not None:
            for out, jacobian in zip(jacobians, whitened):
                if out is not None:
                    out[:] = jacobian.ravel()
        return True


class _CostHistory(pyceres.IterationCallback):
    """Records ẽᵀẽ = 2·(Ceres cost) after the start and after every successful step."""

    def __init__(self):
        super().__init__()
        self.costs = []

    def __call__(self, summary):
        if summary.iteration == 0 or summary.step_is_successful:
            self.costs.append(2.0 * summary.cost)
        return pyceres.CallbackReturnType.SOLVER_CONTINUE


def ceres_problem(adjustment, x, losses=None):
    """The ``pyceres.Problem`` of ``adjustment`` at x: ``(problem, {block: array}, costs)``.

    One residual block (:class:`GroupCost`) per observation group and per
    pseudo-observation group, with the loss ``losses[group]`` if given (see
    :func:`ceres`); fixed blocks are held inside the cost functions, not given to
    Ceres (a group of fixed blocks only is left out).  The arrays are the parameter blocks
    Ceres works on in place; the cost functions are returned so that they
    outlive the solve.
    """
    losses = dict(losses or {})
    unknown = set(losses) - {g.name for g in adjustment.all_groups}
    if unknown:
        raise ProblemError(f"loss given for unknown groups {sorted(unknown)}")
    values = adjustment.block_values(np.asarray(x, dtype=float))
    arrays = {name: np.array(values[name], dtype=float) for name in adjustment.columns}
    fixed = {name: np.array(values[name], dtype=float) for name, b in adjustment.blocks.items() if not b.estimated}
    sizes = {name: a.size for name, a in arrays.items()}
    problem, costs = pyceres.Problem(), []
    for group in adjustment.all_groups:
        cost = GroupCost(group, adjustment.inverse_cholesky(group.name), sizes,
                         {b: fixed[b] for b in group.blocks if b in fixed})
        if not cost.names:       # a group of fixed blocks only: a constant cost, nothing for Ceres
            continue
        loss = losses.get(group.name)
        if loss is not None:
            kind, scale = loss
            if kind not in LOSSES or not scale > 0:
                raise ProblemError(f"group {group.name}: a loss is (one of {sorted(LOSSES)}, scale > 0), "
                                   f"got {loss!r}")
            loss = LOSSES[kind](float(scale))
            costs.append(loss)   # pyceres problems do not own their loss functions: keep them alive
        problem.add_residual_block(cost, loss, [arrays[name] for name in cost.names])
        # pyceres (2.6) sets up its buffers for a Python cost function on the first Evaluate and
        # reads jacobians[i] there even when Ceres passes no Jacobians (Problem.evaluate_residuals):
        # a segmentation fault.  One evaluation with Jacobians first sets them up.
        cost.evaluate(*(arrays[name] for name in cost.names))
        costs.append(cost)
    return problem, arrays, costs


def ceres(adjustment, *, max_iterations=200, losses=None, linear_solver="SPARSE_SCHUR", **tolerances):
    """Solve ``adjustment`` with Ceres' Levenberg-Marquardt; returns a :class:`~adjust.engine.backends.run.SolverRun`.

    Parameters
    ----------
    adjustment : Adjustment
    max_iterations : int
        Ceres' ``max_num_iterations`` (successful and rejected steps).
    losses : dict, optional
        ``{group name: (kind, scale)}``, kind ``"huber"`` or ``"cauchy"`` (:data:`LOSSES`),
        scale a in units of σ: a robust loss ρ on the group's ‖r_g‖².  The statistics of
        :class:`~adjust.engine.result.AdjustmentResult` are then those of the plain
        least-squares model at the robust estimate — for robust statistics use
        :mod:`adjust.stats.robust`.
    linear_solver : str
        Name of a ``pyceres.LinearSolverType`` (default ``SPARSE_SCHUR``, which also
        takes a problem of a single block: every block is then eliminated; ``DENSE_QR``
        for a dense cross-check).
    **tolerances
        ``function_tolerance``, ``gradient_tolerance``, ``parameter_tolerance``
        (defaults :data:`TOLERANCES`).

    Raises
    ------
    ConvergenceError
        When Ceres ends without convergence (iteration limit, or failure).
    """
    unknown = set(tolerances) - set(TOLERANCES)
    if unknown:
        raise ProblemError(f"the ceres backend takes no option {sorted(unknown)}; it takes max_iterations, "
                           f"losses, linear_solver and {sorted(TOLERANCES)}")
    solvers = pyceres.LinearSolverType.__members__
    if linear_solver not in solvers:
        raise ProblemError(f"unknown Ceres linear solver {linear_solver!r}; choose one of {sorted(solvers)}")
    problem, arrays, _costs = ceres_problem(adjustment, adjustment.start_vector(), losses)
    options = pyceres.SolverOptions()
    options.linear_solver_type = solvers[linear_solver]
    options.max_num_iterations = int(max_iterations)
    options.num_threads = 1
    options.logging_type = pyceres.LoggingType.SILENT
    options.minimizer_progress_to_stdout = False
    # Near the minimum the cost is known only to its rounding noise (whitened residuals l − f of
    # image coordinates ~10³ carry ~10⁻¹³ absolute error: the cost 11.04 of tilted_mountains
    # scatters by ~5·10⁻¹³), while a step of d σ changes it by only d²: a monotone trust region
    # then rejects the last Gauss-Newton steps at random, and stopped 4·10⁻⁸ σ short of the
    # stationary point there.
    # Non-monotonic steps accept them (against the largest recent cost), and the steps, computed
    # from the gradient, carry the iteration on to Jᵀr ≈ 0, as Gauss-Newton does.
    options.use_nonmonotonic_steps = True
    for name, value in {**TOLERANCES, **tolerances}.items():
        setattr(options, name, float(value))
    history = _CostHistory()
    options.callbacks = [history]
    summary = pyceres.SolverSummary()
    pyceres.solve(options, problem, summary)
    termination = summary.termination_type
    x = np.empty(adjustment.n_parameters)
    for name, columns in adjustment.columns.items():
        x[columns] = arrays[name]
    if termination != pyceres.TerminationType.CONVERGENCE:
        problems = adjustment.domain_problems(x)      # e.g. a camera that has turned its back on a landmark
        error = ConvergenceError("; ".join([f"Ceres ended with {termination.name} after "
                                            f"{summary.num_successful_steps} steps ({summary.message}; cost "
                                            f"{2 * summary.final_cost:.6g})"] + domain_notes(problems)))
        error.problems = tuple(problems)
        raise error
    iterations = summary.num_successful_steps + summary.num_unsuccessful_steps
    solver = summary.linear_solver_type_used.name
    return SolverRun(x, iterations, True, f"converged (Ceres, {solver}: {summary.message})", tuple(history.costs),
                     backend=f"ceres ({solver})")


def ceres_covariance(adjustment, x, blocks):
    """Ceres' covariance of the estimated ``blocks`` at x, for cross-checking.

    Σ = (Jᵀ J)⁻¹ of the whitened Jacobian J = Ã, i.e. the a-priori covariance
    σ0² Q_xx (``pyceres.Covariance``, sparse QR); the joint matrix of the
    blocks in the order given, fixed blocks with zero rows and columns.

    Raises
    ------
    SingularConfigurationError
        When Ceres finds the Jacobian rank-deficient.
    """
    problem, arrays, _costs = ceres_problem(adjustment, x)
    estimated = [b for b in blocks if b in arrays]
    pairs = [(arrays[a], arrays[b]) for i, a in enumerate(estimated) for b in estimated[i:]]
    covariance = pyceres.Covariance(pyceres.CovarianceOptions())
    if not covariance.compute(pairs, problem):
        raise SingularConfigurationError("Ceres cannot compute the covariance: the Jacobian is rank-deficient")
    sizes = [adjustment.blocks[b].size for b in blocks]
    bounds = np.cumsum([0] + sizes)
    joint = np.zeros((bounds[-1], bounds[-1]))
    for i, a in enumerate(blocks):
        for j in range(i, len(blocks)):
            if a in arrays and blocks[j] in arrays:      # fixed blocks keep their zero rows and columns
                block = covariance.get_covariance_block(arrays[a], arrays[blocks[j]])
                joint[bounds[i]:bounds[i + 1], bounds[j]:bounds[j + 1]] = block
                joint[bounds[j]:bounds[j + 1], bounds[i]:bounds[i + 1]] = block.T
    # the Covariance refers to the problem's parameter blocks: it goes first, then the problem, then
    # the cost functions and arrays (locals are otherwise released in the order they were created)
    del covariance
    del problem
    return joint
