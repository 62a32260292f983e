"""Runs tests/test_backends_ceres.py in a child process (see tests/conftest.py for why)."""

import os
import subprocess
import sys
from pathlib import Path

import pytest

pytest.importorskip("pyceres")

HERE = Path(__file__).resolve().parent


def test_ceres_backend_suite_in_a_child_process():
    env = {**os.environ, "ADJUST_CERES_CHILD": "1"}
    command = [sys.executable, "-m", "pytest", "-q", "-p", "no:cacheprovider", str(HERE / "test_backends_ceres.py")]
    outputs = []
    for _ in range(2):
        # from tests/, not the repository root: `python -m` puts the working directory first on sys.path,
        # and the root's adjust/ source folder would shadow the installed package
        done = subprocess.run(command, cwd=HERE, env=env, capture_output=True, text=True)
        outputs.append(done.stdout[-4000:] + done.stderr[-2000:])
        if done.returncode >= 0 and done.returncode not in (134, 139):   # not killed by a signal
            break
    assert done.returncode == 0, "\n".join(outputs)
