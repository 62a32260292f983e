"""The set-up of a large archive: initial values and the stations' own adjustments (``build_adjustment``).

Run:  python benchmarks/build_large.py [PHOTOS [STATIONS]]      (default 600 600: one photo per viewpoint)

The scene is ``examples/city_archive/make_city_archive.py``'s ``scene(PHOTOS, STATIONS, 2.5·PHOTOS, seed=1)``.
Printed: the seconds of :func:`adjust.location.solver.build_adjustment` on the Schur path (each station's closed-form
start, then its adjustment from its own photos), and how many starts came from each source.
"""

import collections
import importlib.util
import os
import sys
import time
from pathlib import Path

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")

import adjust  # noqa: E402
from adjust.location.solver import build_adjustment  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]


def main(argv=None):
    argv = sys.argv[1:] if argv is None else argv
    photos = int(argv[0]) if argv else 600
    stations = int(argv[1]) if len(argv) > 1 else photos
    spec = importlib.util.spec_from_file_location("make_city_archive",
                                                  ROOT / "examples/city_archive/make_city_archive.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    data, _ = module.scene(photos, stations, int(photos * 2.5), seed=1)
    problem = adjust.from_dict(data, source="archive")
    start = time.perf_counter()
    _, initial = build_adjustment(problem, linear_solver="schur")
    seconds = time.perf_counter() - start
    sources = collections.Counter(entry["source"].split(" (")[0] + (", own adjustment" if "then" in entry["source"]
                                                                  else "") for entry in initial.values())
    print(f"{photos} photos, {stations} viewpoints: build_adjustment {seconds:.2f} s; starts {dict(sources)}")


if __name__ == "__main__":
    main()
