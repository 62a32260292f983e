"""Every benchmark of docs/benchmarks.md in one run, with the time each took and the total.

Run:  python benchmarks/all.py [--quick] [--out FILE]

In order, each in its own process (so that one's memory and caches do not
weigh on the next), with its output printed as it comes:

1. ``batch.py``: the five-point batch (20,000 problems) against loops over
   scipy.optimize.least_squares and pyceres, and the design search;
   ``kernel_parts.py``: the compiled batch's parts timed alone;
2. ``batch.py --problem examples/design_candidates.toml --first 8``: the same
   with redundancy (r = 3, several iterations, the start's subset search);
3. ``batch_files.py``: 2,000 problem files through ``adjust batch`` on Dask,
   killed midway and rerun;
4. ``large.py``: the 2,000-photo archive, adjust against Ceres and scipy;
5. ``blas_threads.py``: example 1 and a 1,000-photo archive with the BLAS thread variable unset and
   set (it sets its own children's variables);
6. ``cli_wall.py``: ``adjust solve`` of every example, cold and warm;
7. ``large_growth.py``: adjust and Ceres from 300 to 4,000 photos, with the fitted exponents;
8. ``frame_photos.py``: calibrated frame photos without a start against OpenCV's solvePnP (it needs
   ``pip install opencv-python-headless``).

Not included (run on their own, see docs/benchmarks.md): ``solve_large.py``,
``build_large.py``, ``sparse_schur.py``.

``--quick`` runs each on a tenth of its size (a smoke test of the scripts,
not a measurement).  ``--out`` also writes everything printed to FILE.
BLAS threads are set to 1 for all of them (see docs/benchmarks.md), except where ``blas_threads.py``
sets its own.
"""

from __future__ import annotations

import argparse
import os
import subprocess
import sys
import time
from pathlib import Path

HERE = Path(__file__).resolve().parent
ROOT = HERE.parent

FULL = [
    ("five-point batch, loops, design", ["batch.py"]),
    ("where the compiled batch's time goes", ["kernel_parts.py"]),
    ("redundant batch (8 landmarks)", ["batch.py", "--problem", "examples/design_candidates.toml", "--first", "8",
                                       "--count", "4000", "--loop-count", "100", "--repeat", "2"]),
    ("adjust batch on Dask", ["batch_files.py", "--count", "2000", "--workers", "2", "--kill-at", "800"]),
    ("large sparse problem", ["large.py"]),
    ("BLAS threads, unset and set", ["blas_threads.py", "--photos", "1000"]),
    ("adjust solve of every example, cold and warm", ["cli_wall.py"]),
    ("growth from 300 to 4,000 photos, adjust and Ceres", ["large_growth.py"]),
    ("frame photos against OpenCV", ["frame_photos.py", "--count", "500"]),
]
QUICK = [
    ("five-point batch, loops, design", ["batch.py", "--count", "2000", "--loop-count", "30", "--repeat", "1"]),
    ("where the compiled batch's time goes", ["kernel_parts.py", "--count", "512", "--repeat", "1"]),
    ("redundant batch (8 landmarks)", ["batch.py", "--problem", "examples/design_candidates.toml", "--first", "8",
                                       "--count", "400", "--loop-count", "10", "--repeat", "1"]),
    ("adjust batch on Dask", ["batch_files.py", "--count", "200", "--workers", "2", "--kill-at", "80"]),
    ("large sparse problem", ["large.py", "--photos", "200", "--stations", "100", "--landmarks", "500"]),
    ("BLAS threads, unset and set", ["blas_threads.py", "--photos", "100", "--repeat", "1"]),
    ("adjust solve of every example, cold and warm", ["cli_wall.py", "--repeat", "1"]),
    ("growth from 300 to 4,000 photos, adjust and Ceres", ["large_growth.py", "--photos", "100,200"]),
    ("frame photos against OpenCV", ["frame_photos.py", "--count", "50", "--repeat", "1"]),
]


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true", help="a tenth of each size: a smoke test of the scripts")
    parser.add_argument("--out", type=Path, help="also write the output to this file")
    args = parser.parse_args(argv)
    env = dict(os.environ, OPENBLAS_NUM_THREADS="1", OMP_NUM_THREADS="1", MKL_NUM_THREADS="1")
    lines, times, failed = [], [], []

    def say(text):
        print(text, flush=True)
        lines.append(text)

    start = time.perf_counter()
    for title, command in QUICK if args.quick else FULL:
        say(f"\n## {title}: python benchmarks/{' '.join(command)}\n")
        began = time.perf_counter()
        process = subprocess.Popen([sys.executable, str(HERE / command[0]), *command[1:]], cwd=ROOT, env=env,
                                   stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
        for line in process.stdout:
            say(line.rstrip("\n"))
        if process.wait() != 0:
            failed.append(title)
            say(f"(exit status {process.returncode})")
        times.append((title, time.perf_counter() - began))
    total = time.perf_counter() - start
    say("\n## time taken\n")
    for title, seconds in times:
        say(f"{title:36s} {seconds:7.1f} s")
    say(f"{'all':36s} {total:7.1f} s ({total / 60:.1f} min)")
    if args.out:
        args.out.write_text("\n".join(lines) + "\n")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
