"""Solver backends.

A backend takes an :class:`~adjust.engine.Adjustment` and returns a
:class:`Solution` (the estimate and how it was reached).  Statistics are not
the backend's job: they are computed from the final linearisation by
:class:`adjust.statistics.AdjustmentResult`, so every backend reports the same
figures.  A second backend (Ceres, via pyceres) plugs in here.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

__all__ = ["Solution", "get_backend", "BACKENDS"]


@dataclass(frozen=True)
class Solution:
    """What a backend returns."""

    x: np.ndarray
    iterations: int
    converged: bool
    message: str
    cost_history: tuple


def get_backend(name):
    """Return the backend function registered under ``name``."""
    if name not in BACKENDS:
        raise ValueError(f"unknown backend {name!r}; choose one of {sorted(BACKENDS)}")
    return BACKENDS[name]


from .gauss_newton import gauss_newton  # noqa: E402

BACKENDS = {"gauss-newton": gauss_newton}
