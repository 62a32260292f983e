import os
from pathlib import Path

import pytest

# The suite makes many small BLAS calls; on a shared 2-core machine OpenBLAS's worker threads
# spin against each other and make them 10-20x slower.  One thread each (unless the caller says
# otherwise), set before numpy is first imported by a test module.
os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")

# Every output records the date of its run (adjust.about.run_date), to the second: two solves compared whole
# would differ when a second ticks between them. SOURCE_DATE_EPOCH (the reproducible-builds convention the
# program honours) fixes it for the session and its child processes; tests/test_about.py checks the date
# without it.
os.environ.setdefault("SOURCE_DATE_EPOCH", "1766448000")


@pytest.fixture
def repo_root():
    """The repository's root folder (examples/ lives there)."""
    return Path(__file__).resolve().parent.parent


# pyceres 2.6 (the Ceres cross-check backend) corrupts the heap now and then — seen once in about
# twenty runs of tests/engine/test_backends_ceres.py in an editable install, 3 in 7 in a fresh non-editable one
# (at different tests), as a SIGSEGV/SIGABRT that kills the whole session.
# Those tests therefore run in a child process (tests/engine/test_ceres_process.py), which repeats a run
# that died of a signal once; a failing assertion fails at once.  CERES_CHILD=1 marks the child.
CERES_FILE = "test_backends_ceres.py"


def pytest_collection_modifyitems(config, items):
    if os.environ.get("ADJUST_CERES_CHILD") == "1":
        return
    if all(Path(str(item.fspath)).name == CERES_FILE for item in items):
        return   # the file was asked for by name: run it here
    # deselected here (run in the child), not skipped: a skip in the summary means something is missing
    child = [item for item in items if Path(str(item.fspath)).name == CERES_FILE]
    if child:
        config.hook.pytest_deselected(items=child)
        items[:] = [item for item in items if Path(str(item.fspath)).name != CERES_FILE]
