"""Runs tests/engine/test_backends_ceres.py in a child process (see tests/conftest.py for why)."""

import os
import subprocess
import sys
from pathlib import Path

from helpers import need

need("pyceres")

HERE = Path(__file__).resolve().parent
#: runs of the Ceres suite before its failure counts (a run killed by a signal, or hung, is repeated)
ATTEMPTS = 6
#: a run of the Ceres suite longer than this [s] has hung (it takes 20–40 s; pyceres' heap corruption has
#: also left a child waiting forever on a futex, 2026-12-24)
HUNG = 300


def test_ceres_backend_suite_in_a_child_process():
    env = {**os.environ, "ADJUST_CERES_CHILD": "1"}
    command = [sys.executable, "-m", "pytest", "-q", "-p", "no:cacheprovider", str(HERE / "test_backends_ceres.py")]
    outputs = []
    # pyceres 2.6 kills the child now and then (tests/conftest.py). In a fresh non-editable install on
    # 2026-12-23, 3 of 7 runs died with SIGSEGV, at different tests (the city archive's covariance, a CLI run
    # of the panorama); two attempts failed a fresh clone's suite once. Up to six attempts: a pass still needs
    # one whole clean run of the suite.
    for _ in range(ATTEMPTS):
        # from tests/, not the repository root: `python -m` puts the working directory first on sys.path,
        # and the root's adjust/ source folder would shadow the installed package
        try:
            done = subprocess.run(command, cwd=HERE, env=env, capture_output=True, text=True, timeout=HUNG)
        except subprocess.TimeoutExpired as hung:       # killed by subprocess.run: repeated as a signal is
            outputs.append(f"hung for {HUNG} s: {(hung.stdout or b'')[-2000:]!r}")
            continue
        outputs.append(done.stdout[-4000:] + done.stderr[-2000:])
        if done.returncode >= 0 and done.returncode not in (134, 139):   # not killed by a signal
            break
    else:
        raise AssertionError("\n".join(outputs))
    assert done.returncode == 0, "\n".join(outputs)
