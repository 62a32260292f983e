"""One photo, many landmarks: time and peak memory of ``adjust.solve`` (issue 16, item 6).

Run:  python benchmarks/many_landmarks.py [--sizes 1000,10000] [--huge] [--repeat 3] [--seed 1]

One projective photo (c = 1500, u0 = 12, κ = 60°) from a station at (500, −200)
sees n landmarks spread over 110° at 300–3000 m; σ_u = 1 (``sigma = 1``, a
diagonal Σ_u), each landmark its own σ of 1–3 m, the noise drawn with ``--seed``.
``--huge`` adds n = 100,000.

Each run is its own process, so that its peak resident memory (``ru_maxrss``)
is its own: it builds the problem (``adjust.from_dict``, reported as *load*),
then times ``adjust.solve`` — start, checks, Gauss-Newton on the Schur path,
all per-observation statistics (r_i, w, MDB, the MDB's shift of the station)
and the Solution.  Printed per n: the best of ``--repeat`` runs of the solve's
wall and CPU seconds (``time.process_time``), the load's, and the largest peak
memory; a run that fails prints its last line of stderr instead.
"""

from __future__ import annotations

import argparse
import json
import os
import resource
import subprocess
import sys
import time

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")

import numpy as np  # noqa: E402

STATION = np.array([500.0, -200.0])
KAPPA, PRINCIPAL_DISTANCE, PRINCIPAL_POINT = np.radians(60.0), 1500.0, 12.0


def scene(n, seed=1):
    """The problem mapping of one photo of ``n`` landmarks (see the module docstring)."""
    from adjust.models import HorizontalPhoto

    rng = np.random.default_rng(seed)
    bearings = np.radians(60.0 + rng.uniform(-55.0, 55.0, n))
    distances = rng.uniform(300.0, 3000.0, n)
    truth = STATION + distances[:, None] * np.column_stack([np.cos(bearings), np.sin(bearings)])
    u = HorizontalPhoto(n).predict(STATION, np.array([KAPPA]), np.array([PRINCIPAL_DISTANCE, PRINCIPAL_POINT]),
                                   *truth)
    u = u + rng.normal(0.0, 1.0, n)
    sigmas = rng.uniform(1.0, 3.0, n)
    xy = truth + rng.normal(0.0, 1.0, (n, 2)) * sigmas[:, None]
    return {"landmarks": [{"id": f"L{i}", "xy": [float(x), float(y)], "sigma": float(s)}
                          for i, ((x, y), s) in enumerate(zip(xy, sigmas))],
            "photos": [{"id": "P", "station": "S", "camera": "projective", "sigma": 1.0,
                        "u": {f"L{i}": float(v) for i, v in enumerate(u)}}]}


def child(n, seed):
    """Load and solve once in this process; print one JSON line."""
    import adjust

    data = scene(n, seed)
    wall, cpu = time.perf_counter(), time.process_time()
    problem = adjust.from_dict(data, source=f"{n} landmarks")
    load_wall, load_cpu = time.perf_counter() - wall, time.process_time() - cpu
    wall, cpu = time.perf_counter(), time.process_time()
    solution = adjust.solve(problem)
    wall, cpu = time.perf_counter() - wall, time.process_time() - cpu
    station = solution.stations["S"]
    print(json.dumps({"n": n, "load_wall": load_wall, "load_cpu": load_cpu, "wall": wall, "cpu": cpu,
                      "peak_mb": resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0,   # kB → MB (Linux)
                      "error_m": float(np.linalg.norm(station.xy - STATION)),
                      "sigma_m": [float(s) for s in station.sigma], "observations": len(solution.observations)}))


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--sizes", default="1000,10000", help="numbers of landmarks, comma-separated")
    parser.add_argument("--huge", action="store_true", help="also n = 100,000")
    parser.add_argument("--repeat", type=int, default=3)
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--child", type=int, help=argparse.SUPPRESS)
    args = parser.parse_args(argv)
    if args.child:
        return child(args.child, args.seed)
    sizes = [int(s) for s in args.sizes.split(",")] + ([100_000] if args.huge else [])
    print(f"{'landmarks':>9}  {'load s':>7}  {'solve wall s':>12}  {'solve CPU s':>11}  {'peak MB':>8}  "
          f"{'|station - truth| m':>18}  σx, σy m")
    for n in sizes:
        runs, failure = [], None
        for _ in range(args.repeat):
            done = subprocess.run([sys.executable, __file__, "--child", str(n), "--seed", str(args.seed)],
                                  capture_output=True, text=True)
            if done.returncode != 0:
                lines = done.stderr.strip().splitlines()
                failure = lines[-1] if lines else f"exit status {done.returncode} (killed?)"
                break
            runs.append(json.loads(done.stdout.strip().splitlines()[-1]))
        if failure:
            print(f"{n:>9}  failed: {failure}")
            continue
        best = min(runs, key=lambda r: r["cpu"])
        print(f"{n:>9}  {min(r['load_wall'] for r in runs):7.2f}  {min(r['wall'] for r in runs):12.2f}  "
              f"{min(r['cpu'] for r in runs):11.2f}  {max(r['peak_mb'] for r in runs):8.0f}  "
              f"{best['error_m']:18.3f}  {best['sigma_m'][0]:.3f}, {best['sigma_m'][1]:.3f}", flush=True)


if __name__ == "__main__":
    main()
