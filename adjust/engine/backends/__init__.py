"""Solver backends.

A backend takes an :class:`~adjust.engine.adjustment.Adjustment` and returns a
:class:`~adjust.engine.backends.run.SolverRun` (the estimate and how it was reached).  Statistics are not
the backend's job: they are computed from the final linearisation by
:class:`adjust.engine.result.AdjustmentResult`, so every backend reports the same
figures.

``gauss-newton``  :func:`adjust.engine.backends.gauss_newton.gauss_newton` (the default);
``ceres``         :func:`adjust.engine.backends.ceres.ceres`, Ceres Solver through pyceres,
                  imported on first use so that `adjust` imports without pyceres.
"""

from __future__ import annotations

from adjust.engine.backends.gauss_newton import OPTIONS, gauss_newton
from adjust.engine.backends.run import SolverRun
from adjust.errors import ProblemError, missing_extra

__all__ = ["SolverRun", "get_backend", "check_options", "BACKENDS"]


def get_backend(name):
    """Return the backend function registered under ``name``."""
    if name not in BACKENDS:
        raise ProblemError(f"backend must be one of {', '.join(sorted(BACKENDS))}, got {name!r}")
    return BACKENDS[name]


def _ceres(adjustment, **options):
    """The Ceres backend (:func:`adjust.engine.backends.ceres.ceres`), importing pyceres on first use."""
    try:
        from adjust.engine.backends.ceres import ceres
    except ImportError as exc:
        if exc.name != "pyceres":
            raise
        raise missing_extra("the ceres backend", "ceres") from None
    return ceres(adjustment, **options)


BACKENDS = {"gauss-newton": gauss_newton, "ceres": _ceres}


def check_options(name, options):
    """Refuse an option the backend ``name`` does not take, naming it and those it takes (ProblemError, exit 2).

    The Ceres backend checks its own (its tolerances are Ceres' ``SolverOptions`` names).
    """
    if name == "gauss-newton":
        unknown = sorted(set(options) - set(OPTIONS))
        if unknown:
            raise ProblemError(f"the gauss-newton backend takes {', '.join(OPTIONS)}; not {', '.join(unknown)}")
