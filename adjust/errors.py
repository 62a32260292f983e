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
    """Base class of all errors raised by `adjust`."""


class ProblemError(AdjustError, ValueError):
    """The problem file or problem description is invalid (exit status 2)."""


class SolveError(AdjustError):
    """A well-formed problem that cannot be solved (exit status 3)."""


class SingularConfigurationError(SolveError):
    """The geometry does not determine the parameters (singular normal matrix,
    degenerate landmark configuration)."""


class ConvergenceError(SolveError):
    """The iterated linearisation did not converge.

    ``blocks`` names the parameter blocks that carried the last step and ``problems`` the
    (group, reason) pairs whose model rejects the values reached, when the backend found them.
    """

    blocks = ()
    problems = ()


class JacobianError(AdjustError):
    """A model's analytic Jacobian disagrees with finite differences (``check_jacobian=True``)."""


def exit_status(exc):
    """The command line's exit status for an error of ours: 2 (bad input) or 3 (cannot be solved)."""
    return 3 if isinstance(exc, SolveError) else 2


def one_line(exc, source="the batch"):
    """The one line ``adjust`` prints on stderr for a :class:`ProblemError` or :class:`SolveError`.

    ``source``: the problem file the run read (named in "cannot solve …").
    """
    if isinstance(exc, SolveError):
        return f"adjust: cannot solve {source}: {exc}"
    return f"adjust: error: {exc}"
