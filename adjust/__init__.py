"""adjust — least-squares adjustment for photogrammetry and surveying.

Locate the point from which a photograph was taken, from five or more
landmarks identified in the photo and on a map, and say how good that point is (from the root of a clone
of the repository: its ``examples/`` folder is not installed)::

    >>> import adjust
    >>> problem = adjust.load("examples/barcelona_port.toml")
    >>> solution = adjust.solve(problem)                     # Gauss-Markov adjustment
    >>> solution.stations["mirador"].xy.round(1)
    array([-3932.1, -1852.2])
    >>> print(solution.summary())                            # doctest: +ELLIPSIS
    adjust — Example 1: port of Barcelona from the Mirador de l'Alcalde
    ...

The engine (:class:`Adjustment`) is general: parameter blocks
(:class:`ParameterBlock`), observation groups of any :class:`Model`, full
covariances; the photo models live in :mod:`adjust.models`.

The names below are loaded on first use (PEP 562, as SPEC 1 of the Scientific
Python project describes), so that ``import adjust`` and a command that needs
only part of the package do not pay for the rest.
"""

from __future__ import annotations

import importlib
from typing import TYPE_CHECKING

from adjust.about import VERSION as __version__  # noqa: E402  (the one home of the version)

#: public name → the module that defines it
_HOMES = {
    "BatchResult": "adjust.batch.many", "solve_many": "adjust.batch.many",
    "SubsetRanking": "adjust.batch.design", "rank_subsets": "adjust.batch.design",
    "Adjustment": "adjust.engine.adjustment",
    "AdjustError": "adjust.errors", "ConvergenceError": "adjust.errors", "JacobianError": "adjust.errors",
    "ProblemError": "adjust.errors", "SingularConfigurationError": "adjust.errors", "SolveError": "adjust.errors",
    "build_adjustment": "adjust.location.solver", "solve": "adjust.location.solver",
    "Identity": "adjust.engine.model", "Model": "adjust.engine.model", "ObservationGroup": "adjust.engine.model",
    "join_groups": "adjust.engine.model", "numerical_jacobian": "adjust.engine.model",
    "ParameterBlock": "adjust.engine.parameters",
    "Problem": "adjust.problem.file", "from_dict": "adjust.problem.file", "load": "adjust.problem.file",
    "Solution": "adjust.location.solution", "LocatedResult": "adjust.output.estimates",
    "AdjustmentResult": "adjust.engine.result",
}

#: the subpackages, attributes of ``adjust`` on first use too (``adjust.models.HorizontalPhoto``)
_SUBPACKAGES = ("batch", "cli", "engine", "errors", "kernels", "location", "models", "output", "problem", "serve",
                "stats")

__all__ = [*_HOMES, "__version__"]


def __getattr__(name):
    if name in _SUBPACKAGES:
        return importlib.import_module(f"adjust.{name}")     # the import sets the attribute
    home = _HOMES.get(name)
    if home is None:
        raise AttributeError(f"module 'adjust' has no attribute {name!r}")
    value = getattr(importlib.import_module(home), name)
    globals()[name] = value          # loaded once
    return value


def __dir__():
    return sorted(set(globals()) | set(__all__) | set(_SUBPACKAGES))


if TYPE_CHECKING:   # what static checkers and IDEs see (``X as X``: re-exported, PEP 484)
    from adjust.batch.design import SubsetRanking as SubsetRanking, rank_subsets as rank_subsets
    from adjust.batch.many import BatchResult as BatchResult, solve_many as solve_many
    from adjust.engine.adjustment import Adjustment as Adjustment
    from adjust.engine.model import (Identity as Identity, Model as Model, ObservationGroup as ObservationGroup,
        join_groups as join_groups, numerical_jacobian as numerical_jacobian)
    from adjust.engine.parameters import ParameterBlock as ParameterBlock
    from adjust.engine.result import AdjustmentResult as AdjustmentResult
    from adjust.errors import (AdjustError as AdjustError, ConvergenceError as ConvergenceError,
        JacobianError as JacobianError, ProblemError as ProblemError,
        SingularConfigurationError as SingularConfigurationError, SolveError as SolveError)
    from adjust.location.solution import Solution as Solution
    from adjust.location.solver import build_adjustment as build_adjustment, solve as solve
    from adjust.output.estimates import LocatedResult as LocatedResult
    from adjust.problem.file import Problem as Problem, from_dict as from_dict, load as load
