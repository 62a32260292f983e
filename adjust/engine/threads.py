"""How many BLAS threads the engine's linear algebra runs in.

The matrices of a photo problem are small (whitening 2 × 2 to 50 × 50 covariance factors, normal
matrices of a few to a few hundred unknowns): there a second OpenBLAS thread costs more than it
brings, and on a shared machine it spins waiting for a busy core — ``adjust.solve`` of
examples/barcelona_port.toml takes 10 ms in one thread and 50–100 ms in two (benchmarks/blas_threads.py).
Only a large dense factorisation (the reduced camera system S of a sparse problem, or a dense
normal matrix) gains from the threads.  So every solve runs in :func:`blas_threads`: one thread, and
inside it the factorisations of at least :data:`THREADED_UNKNOWNS` unknowns get the threads back.

A user who sets ``OPENBLAS_NUM_THREADS``, ``OMP_NUM_THREADS`` or ``MKL_NUM_THREADS`` has chosen: then
nothing is changed.  The limits are set through threadpoolctl, per process (not per thread).
"""

from __future__ import annotations

import os
import sys
from contextlib import ContextDecorator
from functools import lru_cache

__all__ = ["blas_threads", "THREADED_UNKNOWNS", "THREAD_VARIABLES"]

#: Unknowns of a dense Cholesky factorisation from which BLAS runs in all its threads.  Measured on
#: cho_factor + dpotri of an n × n SPD matrix (2 cores, loaded: docs/benchmarks.md, "BLAS threads"):
#: two threads are slower ×13 at n = 50, ×1.6 at 200, ×2.3 at 1600, ×1.3 at 3200; they pay only for
#: the reduced camera systems of thousands of photos (S of 2,000 photos: 6,726 unknowns).
THREADED_UNKNOWNS = 2000

#: Environment variables by which a user sets the number of BLAS threads; when one is set, it rules.
THREAD_VARIABLES = ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS")


@lru_cache(maxsize=2)
def _controller(scipy_loaded):
    """The BLAS libraries loaded in this process and their thread count at first use: (controller, threads).

    numpy's BLAS is loaded with numpy; scipy's (its own OpenBLAS) only once scipy.linalg is imported, which
    a small problem never does: the controller is made again when it is (``scipy_loaded``, the cache key).
    """
    from threadpoolctl import ThreadpoolController

    controller = ThreadpoolController().select(user_api="blas")
    return controller, max([lib.num_threads for lib in controller.lib_controllers], default=1)


class blas_threads(ContextDecorator):
    """Context (or decorator): BLAS in one thread, or in all of them for ``unknowns`` ≥ THREADED_UNKNOWNS.

    ``unknowns``: the order of the matrix factorised inside (0: only small matrices).  Nothing is changed
    when the user set one of :data:`THREAD_VARIABLES`.  Contexts nest: each restores the count it found.
    """

    def __init__(self, unknowns=0):
        self.unknowns = unknowns
        self._entered = []     # a stack: the same decorator may be entered again before it exits

    def __enter__(self):
        limiter = None
        if not any(os.environ.get(name) for name in THREAD_VARIABLES):
            controller, threads = _controller("scipy.linalg" in sys.modules)
            limiter = controller.limit(limits=threads if self.unknowns >= THREADED_UNKNOWNS else 1)
        self._entered.append(limiter)
        return self

    def __exit__(self, *exc):
        limiter = self._entered.pop()
        if limiter is not None:
            limiter.restore_original_limits()
        return False
