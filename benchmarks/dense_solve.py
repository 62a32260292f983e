"""The dense normal equations of a small problem: solves through L⁻¹ (numpy) against triangular solves (scipy).

Run:  python benchmarks/dense_solve.py [--sizes 5,15,50,100,150,200,300] [--repeat 200]

:class:`adjust.engine.linalg.NormalEquations` of a random whitened design matrix (3u × u, the
columns scaled over six orders of magnitude, as a principal distance beside an angle): its
construction (equilibration, Cholesky factor, the condition estimate) and one solve, then the
inverse, each timed with solves by the explicit inverse factor L⁻¹ and by scipy's
``cho_solve``; both in one BLAS thread, as the engine runs them.  The order up to which the first
is used, ``INVERSE_FACTOR_ORDER``, comes from this table.  scipy is imported before the timing
(its import, 0.3–0.5 s, is what the L⁻¹ path saves a small command: benchmarks/cli_wall.py).
"""

from __future__ import annotations

import argparse
import os
import sys
import timeit

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")

import numpy as np  # noqa: E402
import scipy.linalg  # noqa: E402,F401

from adjust.engine import linalg  # noqa: E402


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--sizes", default="5,15,50,100,150,200,300")
    parser.add_argument("--repeat", type=int, default=200)
    args = parser.parse_args(argv)
    rng = np.random.default_rng(1)
    print(f"load average {os.getloadavg()[0]:.1f} on {os.cpu_count()} cores; best of 5 × {args.repeat}, µs\n")
    print(f"{'u':>5s} {'factor+solve L⁻¹':>17s} {'scipy':>9s} {'ratio':>6s} {'inverse L⁻¹':>12s} {'scipy':>9s} {'ratio':>6s}")
    threshold = linalg.INVERSE_FACTOR_ORDER
    for u in (int(s) for s in args.sizes.split(",")):
        design = rng.normal(size=(3 * u, u)) * np.logspace(-3, 3, u)
        rhs = rng.normal(size=3 * u)
        row = []
        for order in (u, u - 1):           # L⁻¹ used when u ≤ the order; scipy's solves otherwise
            linalg.INVERSE_FACTOR_ORDER = order

            def solve():
                linalg.NormalEquations(design, [str(i) for i in range(u)]).solve(rhs)

            normal = linalg.NormalEquations(design, [str(i) for i in range(u)])

            def inverse():
                normal.__dict__.pop("_inverse", None)
                normal.inverse()

            row.append([min(timeit.repeat(f, number=args.repeat, repeat=5)) / args.repeat * 1e6
                        for f in (solve, inverse)])
        (fs, fi), (ss, si) = row
        print(f"{u:5d} {fs:17.1f} {ss:9.1f} {fs / ss:6.2f} {fi:12.1f} {si:9.1f} {fi / si:6.2f}")
    linalg.INVERSE_FACTOR_ORDER = threshold
    return 0


if __name__ == "__main__":
    sys.exit(main())
