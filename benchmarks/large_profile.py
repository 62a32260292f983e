"""Where adjust's time goes on the large sparse problem: a cProfile of large.py's adjust, split by phase.

Run:  python benchmarks/large_profile.py [--photos 1000 --stations 500 --landmarks 2500 --seed 1]
      [--save FILE.prof]          keep the profile
      python benchmarks/large_profile.py --stats FILE.prof    the split of a saved profile

The profiled work is ``large.run_adjust`` (Gauss-Newton, then the covariance of every viewpoint and
camera and the σ of every parameter) on the problem ``large.build`` makes; the set-up is not profiled.
The phases are disjoint: the linearisations and the cost evaluations of the line search; CHOLMOD's
symbolic and numeric factorisations; the condition estimates (``onenormest``, solves included); the
Gauss-Newton steps' solves; the choice of path (the Schur ordering and the design patterns); chompack's
symbolic analysis, its multifrontal Cholesky and its Takahashi sweep (the projected inverse); the reads
of the covariance blocks; the rest (the loop, forming N, the equilibration).  Profiling slows the
Python parts more than the compiled ones.  The profile's clock is perf_counter (a CPU clock costs a
system call per event and inflates the Python parts further): on a shared machine compare the CPU and
wall totals printed, and keep the load average beside the figures.
"""

from __future__ import annotations

import argparse
import cProfile
import os
import pstats
import sys
import time
from pathlib import Path

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")

sys.path.insert(0, str(Path(__file__).resolve().parent))
import large  # noqa: E402

#: phase → how to read it from the profile: ("cum" | "tot", file name ending, function name), summed
PHASES = {
    "linearisation": [("cum", "engine/adjustment.py", "linearize")],
    "cost (line search)": [("cum", "engine/adjustment.py", "cost")],
    "CHOLMOD (symbolic + numeric)": [("tot", "~", "<built-in method cvxopt.cholmod.numeric>"),
                               ("tot", "~", "<built-in method cvxopt.cholmod.symbolic>")],
    "condition estimates": [("cum", "_onenormest.py", "onenormest")],
    "step solves": [("cum", "engine/schur.py", "solve")],
    "choice of path (ordering)": [("cum", "engine/schur.py", "reduced_size")],
    "chompack symbolic": [("cum", "engine/sparse.py", "_symbolic")],
    "chompack Cholesky": [("tot", "~", "<built-in method chompack.cbase.cholesky>")],
    "Takahashi (projected inverse)": [("tot", "~", "<built-in method chompack.cbase.projected_inverse>")],
}


def _sum(stats, entries):
    """Seconds and calls of the profile entries matching ``entries``."""
    seconds, calls = 0.0, 0
    for (path, _, name), (_, ncalls, tottime, cumtime, _) in stats.stats.items():
        for kind, suffix, function in entries:
            if name == function and path.endswith(suffix):
                seconds += cumtime if kind == "cum" else tottime
                calls += ncalls
    return seconds, calls


def split(stats):
    """[(phase, seconds, calls)] of a ``pstats.Stats``, with the covariance reads and the rest."""
    rows = [(phase, *_sum(stats, entries)) for phase, entries in PHASES.items()]
    covariance, calls = _sum(stats, [("cum", "engine/result.py", "covariance")])
    inside, _ = _sum(stats, [("cum", "engine/sparse.py", "_projected_inverse")])   # its first call, in a read
    rows.append(("covariance reads", covariance - inside, calls))
    rows.append(("rest", stats.total_tt - sum(seconds for _, seconds, _ in rows), 0))
    return rows


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--photos", type=int, default=1000)
    parser.add_argument("--stations", type=int, default=500)
    parser.add_argument("--landmarks", type=int, default=2500)
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--save", type=Path)
    parser.add_argument("--stats", type=Path, help="print the split of a saved profile")
    args = parser.parse_args(argv)
    if args.stats:
        stats = pstats.Stats(str(args.stats))
    else:
        adjustment, setup = large.build(args.photos, args.stations, args.landmarks, args.seed)
        profile = cProfile.Profile()      # perf_counter: a CPU clock costs a system call per event
        cpu, wall = time.process_time(), time.perf_counter()
        profile.runcall(large.run_adjust, adjustment)
        cpu, wall = time.process_time() - cpu, time.perf_counter() - wall
        print(f"{args.photos} photos: {adjustment.n_parameters} unknowns, set-up {setup:.1f} s (not profiled), "
              f"profiled {cpu:.1f} s CPU ({wall:.1f} s wall), load average {os.getloadavg()[0]:.2f}")
        if args.save:
            profile.dump_stats(str(args.save))
        stats = pstats.Stats(profile)
    total = stats.total_tt
    print(f"{'phase':<32} {'s':>7} {'share':>6} {'calls':>6}")
    for phase, seconds, calls in split(stats):
        print(f"{phase:<32} {seconds:>7.2f} {seconds / total:>6.1%} {calls or '':>6}")
    print(f"{'total (profiled)':<32} {total:>7.2f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
