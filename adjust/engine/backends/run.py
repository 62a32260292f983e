"""What a backend returns: :class:`SolverRun`."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

__all__ = ["SolverRun"]


@dataclass(frozen=True)
class SolverRun:
    """The estimate of one backend run and how it was reached.

    x : the estimate, in the adjustment's parameter order; iterations : steps taken; converged : whether a
    stopping rule was met; message : which one; cost_history : vᵀPv/2 at the start and after each step;
    backend : which backend ran, and with which linear solver if it brings its own (Ceres); linearization :
    (misclosure, design) at ``x`` when the backend has them (the result then does not linearise again).
    """

    x: np.ndarray
    iterations: int
    converged: bool
    message: str
    cost_history: tuple
    backend: str = "gauss-newton"
    linearization: tuple | None = None
