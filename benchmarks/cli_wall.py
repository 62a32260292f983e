"""Wall time of ``adjust solve`` for every example, cold (numba's cache empty) and warm.

Run:  python benchmarks/cli_wall.py [--repeat 5] [--only NAME]

Each example is solved by the installed ``adjust`` command in its own process, as a user runs it
(``adjust solve FILE --quiet``).  *Cold* is the first run with nothing cached: ``NUMBA_CACHE_DIR``
and ``PYTHONPYCACHEPREFIX`` new empty folders (the compiled kernels are compiled, every module —
numpy's too — compiled to bytecode); *warm* the best of ``--repeat`` runs after it, with both
caches, as a user's Python keeps them (``PYTHONDONTWRITEBYTECODE``, which some sandboxes set and
which makes every run compile every module again, is removed from the children's environment).
Wall is elapsed time, CPU the child's user + system time.  The import of ``adjust`` alone
(``python -c "import adjust"``) and of numpy (the floor of any command) are timed the same way for
reference.  BLAS thread variables are left as they are in the caller's environment.
"""

from __future__ import annotations

import argparse
import os
import resource
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def timed(command, env):
    """(wall, CPU) seconds of one run of ``command`` (CPU: the child's user + system time)."""
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    start = time.perf_counter()
    subprocess.run(command, cwd=ROOT, env=env, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, check=True)
    wall = time.perf_counter() - start
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    return wall, (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=5, help="warm runs, the best kept (5)")
    parser.add_argument("--only", help="only the examples whose file name contains this")
    args = parser.parse_args(argv)
    adjust = shutil.which("adjust") or str(Path(sys.executable).with_name("adjust"))
    examples = sorted(ROOT.glob("examples/*.toml")) + sorted(ROOT.glob("examples/*/*.toml"))
    examples = [e for e in examples if not args.only or args.only in e.name]
    print(f"load average {os.getloadavg()[0]:.1f} on {os.cpu_count()} cores; warm: best of {args.repeat}\n")
    print(f"{'command':60s} {'cold wall':>9s} {'cold CPU':>9s} {'warm wall':>9s} {'warm CPU':>9s}")
    rows = [("python -c 'import numpy'", [sys.executable, "-c", "import numpy"]),
            ("python -c 'import adjust'", [sys.executable, "-c", "import adjust"]),
            ("adjust --help", [adjust, "--help"])]
    rows += [(f"adjust solve {e.relative_to(ROOT)}", [adjust, "solve", str(e), "--quiet"]) for e in examples]
    for title, command in rows:
        with tempfile.TemporaryDirectory() as cache, tempfile.TemporaryDirectory() as bytecode:
            env = dict(os.environ, NUMBA_CACHE_DIR=cache, PYTHONPYCACHEPREFIX=bytecode)
            env.pop("PYTHONDONTWRITEBYTECODE", None)
            cold = timed(command, env)
            warm = min(timed(command, env) for _ in range(args.repeat))
        print(f"{title:60s} {cold[0]:9.2f} {cold[1]:9.2f} {warm[0]:9.2f} {warm[1]:9.2f}", flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
