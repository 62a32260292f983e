"""Is the reduced camera system S sparse enough for a sparse factorisation?  scipy's SuperLU against the dense Cholesky.

Run:  python benchmarks/sparse_schur.py [PHOTOS]         (default 600: 300 viewpoints, 1500 landmarks)

On the archive of ``benchmarks/large.py`` (``scene(P, P/2, 2.5·P, seed=1)``), S of the first Gauss-Newton
iteration (from :mod:`adjust.engine.schur`, the lower triangle mirrored) is factorised densely (LAPACK ``dpotrf``
through ``scipy.linalg.cho_factor``, as the engine does) and as a sparse matrix by ``scipy.sparse.linalg.splu``
with two fill-reducing orderings (symmetric mode, no pivoting); printed: the size, the density, the fill and
the seconds of each, and one solve's relative residual.
"""

import os
import sys
import time

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")

import numpy as np  # noqa: E402
import scipy.sparse as sp  # noqa: E402
from scipy.linalg import cho_factor  # noqa: E402
from scipy.sparse.linalg import splu  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import large  # noqa: E402


def main(argv=None):
    argv = sys.argv[1:] if argv is None else argv
    photos = int(argv[0]) if argv else 600
    adjustment, _ = large.build(photos, photos // 2, photos * 5 // 2, 1)
    _, design = adjustment.linearize(adjustment.start_vector())
    normal = adjustment.normal_equations(design)
    lower = np.tril(normal._reduced_camera_system())
    schur = lower + np.tril(lower, -1).T
    n = schur.shape[0]
    start = time.perf_counter()
    cho_factor(schur.copy(order="F"), lower=True, overwrite_a=True, check_finite=False)
    dense = time.perf_counter() - start
    matrix = sp.csc_matrix(schur)
    print(f"{photos} photos: S {n} × {n}, {matrix.nnz / n ** 2:.1%} non-zero; dense Cholesky {dense:.3f} s")
    rhs = np.random.default_rng(0).normal(size=n)
    for ordering in ("MMD_AT_PLUS_A", "COLAMD"):
        start = time.perf_counter()
        lu = splu(matrix, permc_spec=ordering, diag_pivot_thresh=0.0, options=dict(SymmetricMode=True))
        seconds = time.perf_counter() - start
        residual = np.linalg.norm(schur @ lu.solve(rhs) - rhs) / np.linalg.norm(rhs)
        print(f"  splu {ordering:14s} {seconds:.3f} s ({seconds / dense:.1f} × the dense Cholesky), "
              f"L {lu.L.nnz:,} non-zeros ({lu.L.nnz / (n * (n + 1) / 2):.0%} of a full triangle), "
              f"residual {residual:.1e}")


if __name__ == "__main__":
    main()
