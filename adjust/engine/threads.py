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


#: Modules whose import loads a BLAS library of their own (scipy's OpenBLAS, through scipy.linalg or
#: scipy.special; cvxopt's, for CHOLMOD): the controller is made again when one of them is loaded.
BLAS_MODULES = ("scipy.linalg", "scipy.special", "cvxopt")

#: The contexts entered in this process, outermost first: [count, limiters, the libraries they cover].
_ACTIVE: list = []


def _loaded_blas_modules():
    return tuple(name for name in BLAS_MODULES if name in sys.modules)


@lru_cache(maxsize=None)
def _controller(modules):
    """The BLAS libraries loaded in this process and their thread count at first use: (controller, threads).

    numpy's BLAS is loaded with numpy; scipy's only once scipy.linalg or scipy.special is imported, which
    a small problem never does: ``modules`` (those of :data:`BLAS_MODULES` loaded) is the cache key.
    """
    from threadpoolctl import ThreadpoolController

    controller = ThreadpoolController().select(user_api="blas")
    return controller, max([lib.num_threads for lib in controller.lib_controllers], default=1)


class blas_threads(ContextDecorator):
    """Context (or decorator): BLAS in one thread, or in all of them for ``unknowns`` ≥ THREADED_UNKNOWNS.

    ``unknowns``: the order of the matrix factorised inside (0: only small matrices).  Nothing is changed
    when the user set one of :data:`THREAD_VARIABLES`.  Contexts nest: each restores the count it found;
    a BLAS library loaded inside a context (scipy's, imported for a large problem) gets the enclosing
    context's count when the inner one exits, and its own back when the outermost exits.
    """

    def __init__(self, unknowns=0):
        self.unknowns = unknowns
        self._entered = []     # a stack: the same decorator may be entered again before it exits

    def __enter__(self):
        entry = None
        if not any(os.environ.get(name) for name in THREAD_VARIABLES):
            controller, threads = _controller(_loaded_blas_modules())
            count = threads if self.unknowns >= THREADED_UNKNOWNS else 1
            entry = [count, [controller.limit(limits=count)], {lib.filepath for lib in controller.lib_controllers}]
            _ACTIVE.append(entry)
        self._entered.append(entry)
        return self

    def __exit__(self, *exc):
        entry = self._entered.pop()
        if entry is None:
            return False
        _ACTIVE.remove(entry)
        for limiter in reversed(entry[1]):
            limiter.restore_original_limits()
        if _ACTIVE:
            outer = _ACTIVE[-1]
            controller, _ = _controller(_loaded_blas_modules())
            new = [lib.filepath for lib in controller.lib_controllers if lib.filepath not in outer[2]]
            if new:     # loaded inside: the enclosing count now, their own back when the enclosing context exits
                outer[1].append(controller.select(filepath=new).limit(limits=outer[0]))
                outer[2].update(new)
        return False
