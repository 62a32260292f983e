"""adjust — least-squares adjustment for photogrammetry and surveying.

Locate the point from which a photograph was taken, from five or more
landmarks identified in the photo and on a map, and say how good that point is::

    >>> import adjust
    >>> problem = adjust.load("examples/barcelona_port.toml")
    >>> solution = adjust.solve(problem)                     # Gauss-Markov adjustment
    >>> solution.stations["mirador"].xy                      # doctest: +SKIP
    >>> print(solution.summary())                            # doctest: +SKIP

The engine (:class:`Adjustment`) is general: parameter blocks
(:class:`ParameterBlock`), observation groups of any :class:`Model`, full
covariances; the photo models live in :mod:`adjust.models`.
"""

__version__ = "0.1.0"

from adjust.batch.many import BatchResult, solve_many
from adjust.batch.design import SubsetRanking, rank_subsets
from adjust.engine.adjustment import Adjustment
from adjust.errors import (AdjustError, ConvergenceError, JacobianError, ProblemError, SingularConfigurationError,
                     SolveError)
from adjust.location.solver import build_adjustment, solve
from adjust.engine.model import Identity, Model, ObservationGroup, join_groups, numerical_jacobian
from adjust.engine.parameters import ParameterBlock
from adjust.problem.file import Problem, from_dict, load
from adjust.location.solution import Solution
from adjust.engine.result import AdjustmentResult

__all__ = ["load", "from_dict", "solve", "solve_many", "BatchResult", "rank_subsets", "SubsetRanking", "build_adjustment", "Problem", "Solution",
           "Adjustment", "AdjustmentResult", "ParameterBlock", "Model", "ObservationGroup", "Identity", "join_groups",
           "numerical_jacobian", "AdjustError", "ProblemError", "SolveError",
           "SingularConfigurationError", "ConvergenceError", "JacobianError", "__version__"]
