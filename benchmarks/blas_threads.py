"""BLAS threads: example 1 and a large sparse problem, with the thread variable unset and set.

Run:  python benchmarks/blas_threads.py [--photos 1000] [--repeat 5]

Each case runs in its own process, in three environments:

``unset``      no OPENBLAS_NUM_THREADS / OMP_NUM_THREADS / MKL_NUM_THREADS: the library decides
               (adjust/engine/threads.py: one thread, all of them for factorisations of at least
               THREADED_UNKNOWNS unknowns);
``=1``         OPENBLAS_NUM_THREADS=1 set by the user: one thread everywhere;
``=2``         OPENBLAS_NUM_THREADS=2 set by the user: two threads everywhere (what an unset variable
               gave before the library limited the threads).

The cases: ``adjust.solve`` of examples/barcelona_port.toml (example 1; min of ``--repeat`` after one
warm-up), and the scaled city archive of benchmarks/large.py at ``--photos`` photos (half as many
viewpoints, 2.5 × as many landmarks; set-up not timed; the solve and the covariance blocks of every
station and camera, min of two runs).  Printed: wall and CPU seconds and the ratio of each to ``unset``.
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
VARIABLES = ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS")
ENVIRONMENTS = {"unset": {}, "=1": {"OPENBLAS_NUM_THREADS": "1"}, "=2": {"OPENBLAS_NUM_THREADS": "2"}}


def child(case, photos, repeat):
    """In the child process: (wall, CPU) seconds of the case, best of its runs, and the unknowns factorised."""
    import time

    import adjust

    def timed(run, count):
        best = (float("inf"), float("inf"))
        for _ in range(count):
            wall, cpu = time.perf_counter(), time.process_time()
            run()
            best = min(best, (time.perf_counter() - wall, time.process_time() - cpu))
        return best

    if case == "example 1":
        problem = adjust.load(ROOT / "examples/barcelona_port.toml")
        adjust.solve(problem)                                    # warm-up: first calls, caches
        return timed(lambda: adjust.solve(problem), repeat), None
    sys.path.insert(0, str(ROOT / "benchmarks"))
    given = {name: os.environ.get(name) for name in VARIABLES}
    from large import build, run_adjust        # it sets OPENBLAS_NUM_THREADS=1 if unset: undone
    for name, value in given.items():
        if value is None:
            os.environ.pop(name, None)
    adjustment, _ = build(photos, photos // 2, photos * 5 // 2, seed=1)
    best = timed(lambda: run_adjust(adjustment), 2)
    normal = adjustment.normal_equations(adjustment.linearize(adjustment.start_vector())[1])   # untimed
    eliminated = sum(adjustment.blocks[name].size for name in getattr(normal, "eliminated_blocks", ()))
    return best, adjustment.n_parameters - eliminated


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--photos", type=int, default=1000, help="photos of the large problem (1000)")
    parser.add_argument("--repeat", type=int, default=5, help="runs of example 1, the best kept (5)")
    parser.add_argument("--child", help=argparse.SUPPRESS)
    args = parser.parse_args(argv)
    if args.child:
        (wall, cpu), reduced = child(args.child, args.photos, args.repeat)
        print(json.dumps({"wall": wall, "cpu": cpu, "reduced": reduced}))
        return 0
    base = {k: v for k, v in os.environ.items() if k not in VARIABLES}
    print(f"load average {os.getloadavg()[0]:.1f} on {os.cpu_count()} cores\n")
    print(f"{'case':34s} {'threads':8s} {'wall s':>9s} {'CPU s':>9s} {'÷ unset (wall)':>15s} {'÷ unset (CPU)':>14s}")
    for case in ("example 1", f"large, {args.photos} photos"):
        rows = {}
        for name, variables in ENVIRONMENTS.items():
            out = subprocess.run([sys.executable, __file__, "--child", case.split(",")[0], "--photos", str(args.photos),
                                  "--repeat", str(args.repeat)], env=dict(base, **variables), cwd=ROOT,
                                 capture_output=True, text=True, check=True)
            rows[name] = json.loads(out.stdout.splitlines()[-1])
        title = case if rows["unset"]["reduced"] is None else f"{case} (S: {rows['unset']['reduced']} unknowns)"
        for name, row in rows.items():
            print(f"{title:34s} {name:8s} {row['wall']:9.4f} {row['cpu']:9.4f} "
                  f"{row['wall'] / rows['unset']['wall']:15.2f} {row['cpu'] / rows['unset']['cpu']:14.2f}")
            title = ""
    return 0


if __name__ == "__main__":
    sys.exit(main())
