"""Georeferenced solves: the time of ``adjust solve`` with its GIS files, and the PROJ transformations it makes.

Run:  python benchmarks/georeferenced.py [--repeat 5]

For each example with a CRS, ``adjust solve FILE --quiet --json --geojson --kml`` (the files into a temporary
folder): the best of ``--repeat`` runs as a command in its own process (wall and the child's CPU), the best of
``--repeat`` runs in this process after a first one (``adjust.cli.main``: imports, PROJ's database and the
transformations already made), and how many transformations (``pyproj.Transformer.from_crs``, ~20 ms each: a
search of PROJ's database) the first run in the process makes, and how many of them repeat a (source, target)
made before in that run.
"""

from __future__ import annotations

import argparse
import contextlib
import io
import os
import resource
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import pyproj

from adjust.cli import main as adjust_main

ROOT = Path(__file__).resolve().parents[1]
EXAMPLES = ("examples/barcelona_port_utm.toml", "examples/barcelona_port_lonlat.toml", "examples/nurnberg/nurnberg.toml")


def arguments(example, folder):
    return ["solve", str(ROOT / example), "--quiet", "--json", str(folder / "a.json"), "--geojson",
            str(folder / "a.geojson"), "--kml", str(folder / "a.kml")]


def command_time(argv, repeat):
    """(wall, CPU) seconds, the best of ``repeat`` runs of the ``adjust`` command."""
    best = (float("inf"), float("inf"))
    for _ in range(repeat):
        before = resource.getrusage(resource.RUSAGE_CHILDREN)
        start = time.perf_counter()
        subprocess.run([sys.executable, "-m", "adjust", *argv], cwd=tempfile.gettempdir(), check=True,
                       stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        wall = time.perf_counter() - start
        after = resource.getrusage(resource.RUSAGE_CHILDREN)
        best = min(best, (wall, (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)))
    return best


def in_process(argv, repeat):
    """(seconds of a run in this process, the best of ``repeat`` after the first; transformations the first made,
    of them repeats)."""
    made = []
    original = pyproj.Transformer.from_crs

    def counted(source, target, *args, **kwargs):
        made.append((str(source), str(target)))
        return original(source, target, *args, **kwargs)

    best, first = float("inf"), None
    for run in range(repeat + 1):
        made.clear()
        pyproj.Transformer.from_crs = staticmethod(counted)
        try:
            with contextlib.redirect_stdout(io.StringIO()), contextlib.redirect_stderr(io.StringIO()):
                start = time.perf_counter()
                assert adjust_main(argv) == 0
                if run:
                    best = min(best, time.perf_counter() - start)
        finally:
            pyproj.Transformer.from_crs = original
        if not run:
            first = (len(made), len(made) - len(set(made)))
    return best, *first


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=5)
    args = parser.parse_args()
    print(f"{'example':42s} {'command wall':>12s} {'CPU':>6s} {'in process':>11s} {'transformations':>16s} "
          f"{'repeated':>8s}")
    with tempfile.TemporaryDirectory() as folder:
        for example in EXAMPLES:
            argv = arguments(example, Path(folder))
            wall, cpu = command_time(argv, args.repeat)
            seconds, made, repeated = in_process(argv, args.repeat)
            print(f"{example:42s} {wall:10.2f} s {cpu:6.2f} {seconds * 1e3:8.0f} ms {made:16d} {repeated:8d}")


if __name__ == "__main__":
    os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")
    main()
