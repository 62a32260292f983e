"""Exception classes of `adjust`.

Every error a user can cause carries a message that names the file, the field or
the landmarks involved.  The command line maps :class:`ProblemError` to exit
status 2 (bad input) and :class:`SolveError` and its subclasses to exit status 3
(the input is well formed but the adjustment cannot be carried out).
"""

__all__ = ["AdjustError", "ProblemError", "SolveError", "SingularConfigurationError", "ConvergenceError",
           "JacobianError", "one_line", "exit_status", "missing_extra"]

from adjust.about import EXTRAS, install_hint



def missing_extra(feature, extra):
    """The :class:`ProblemError` of a ``feature`` that needs the extra ``extra``, naming its install command."""
    return ProblemError(f"{feature} needs {EXTRAS[extra]}, which is not installed: {install_hint(extra)}")


class AdjustError(Exception):
    """Base class of all errors raised by `adjust`.

    Examples
    --------
    >>> import adjust
    >>> issubclass(adjust.ProblemError, adjust.AdjustError) and issubclass(adjust.SolveError, adjust.AdjustError)
    True
    """


class ProblemError(AdjustError, ValueError):
    """The problem file or problem description is invalid (exit status 2).

    Examples
    --------
    >>> import adjust
    >>> try:
    ...     adjust.from_dict({"landmarks": []})
    ... except adjust.ProblemError as error:
    ...     print(error)
    <problem>: problem: missing field 'photos' (or survey observations: ...)
    """


class SolveError(AdjustError):
    """A well-formed problem that cannot be solved (exit status 3).

    Examples
    --------
    >>> import adjust
    >>> issubclass(adjust.SingularConfigurationError, adjust.SolveError)
    True
    """


class SingularConfigurationError(SolveError):
    """The geometry does not determine the parameters (singular normal matrix,
    degenerate landmark configuration).

    Examples
    --------
    Five landmarks on one line do not fix the station of a projective photo:

    >>> import adjust
    >>> problem = adjust.from_dict({"landmarks": [{"id": c, "xy": [float(i), 0.0], "sigma": 1.0}
    ...                                           for i, c in enumerate("ABCDE")],
    ...                             "photos": [{"id": "p", "station": "s", "sigma": 1.0,
    ...                                         "u": {c: float(i) for i, c in enumerate("ABCDE")}}]})
    >>> try:
    ...     adjust.solve(problem)
    ... except adjust.SingularConfigurationError as error:
    ...     print(error)
    <problem>: photo 'p': all its landmarks (A, B, C, D, E) are on one line: ...
    """


class ConvergenceError(SolveError):
    """The iterated linearisation did not converge.

    ``blocks`` names the parameter blocks that carried the last step and ``problems`` the
    (group, reason) pairs whose model rejects the values reached, when the backend found them.

    Examples
    --------
    From the root of a clone of the repository (its ``examples/`` folder is not installed):

    >>> import adjust
    >>> try:
    ...     adjust.solve("examples/tilted_mountains.toml", max_iterations=1)
    ... except adjust.ConvergenceError as error:
    ...     print(str(error)[:30])
    no convergence in 1 iterations
    """

    blocks = ()
    problems = ()


class JacobianError(AdjustError):
    """A model's analytic Jacobian disagrees with finite differences (``check_jacobian=True``).

    Examples
    --------
    A model whose Jacobian has the wrong sign is caught before it can mislead the iteration:

    >>> import numpy as np
    >>> from adjust import Adjustment, JacobianError, Model, ObservationGroup, ParameterBlock
    >>> class Wrong(Model):
    ...     def predict(self, x):
    ...         return 2.0 * x
    ...     def jacobian(self, x):
    ...         return [np.array([[-2.0]])]
    >>> block = ParameterBlock("x", np.array([1.0]), ("value",))
    >>> group = ObservationGroup("obs", Wrong(), ("x",), np.array([4.0]), np.array([1.0]), ("obs",))
    >>> try:
    ...     Adjustment([block], [group]).solve(check_jacobian=True)
    ... except JacobianError as error:
    ...     print(str(error)[:40])
    group obs: ∂f/∂x[0, 0] is -2 analyticall
    """


def exit_status(exc):
    """The command line's exit status for an error of ours: 2 (bad input) or 3 (cannot be solved)."""
    return 3 if isinstance(exc, SolveError) else 2


def one_line(exc, source="the batch"):
    """The one line ``adjust`` prints on stderr for a :class:`ProblemError` or :class:`SolveError`.

    ``source``: the problem file the run read (named in "cannot solve …").
    """
    if isinstance(exc, SolveError):
        text = str(exc)
        if text.startswith(f"{source}: "):       # the message names the file already
            text = text[len(source) + 2:]
        return f"adjust: cannot solve {source}: {text}"
    return f"adjust: error: {exc}"
