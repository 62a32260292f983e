"""adjust.engine.threads: one BLAS thread for small matrices, all of them for large factorisations,
and nothing changed when the user set the number of threads."""

import json
import os
import subprocess
import sys
import tempfile

from adjust.engine.threads import THREAD_VARIABLES, THREADED_UNKNOWNS

# run in a fresh interpreter: the BLAS libraries read their thread count when loaded (the suite sets
# OPENBLAS_NUM_THREADS=1 in conftest.py, so an unset variable can only be seen in a child)
CHILD = f"""
import json
import sys
import numpy                    # its BLAS ("import adjust" alone loads nothing)
import adjust
from threadpoolctl import threadpool_info, threadpool_limits
from adjust.engine.threads import blas_threads

def counts():
    return sorted({{lib["num_threads"] for lib in threadpool_info() if lib["user_api"] == "blas"}})

with threadpool_limits(2, user_api="blas"):      # the same on a one-core machine
    before = counts()
    with blas_threads():
        small = counts()
        with blas_threads({THREADED_UNKNOWNS}):
            large = counts()
        back = counts()
    adjust.solve(sys.argv[1])
    print(json.dumps(dict(before=before, small=small, large=large, back=back, after=counts())))
"""


def _child(repo_root, **variables):
    env = {k: v for k, v in os.environ.items() if k not in THREAD_VARIABLES}
    env.update(variables)
    # run outside the checkout: there the bare adjust/ folder would shadow the installed package
    with tempfile.TemporaryDirectory() as folder:
        out = subprocess.run([sys.executable, "-c", CHILD, str(repo_root / "examples" / "barcelona_port.toml")],
                             cwd=folder, env=env, capture_output=True, text=True, check=True)
    return json.loads(out.stdout)


def test_small_matrices_run_in_one_blas_thread_and_large_factorisations_in_all(repo_root):
    seen = _child(repo_root)
    assert seen == dict(before=[2], small=[1], large=[2], back=[1], after=[2])


def test_an_explicit_thread_variable_is_respected(repo_root):
    for name in THREAD_VARIABLES:
        seen = _child(repo_root, **{name: "2"})
        assert seen == dict(before=[2], small=[2], large=[2], back=[2], after=[2]), name


LATE_SCIPY = """
import json
import numpy
from threadpoolctl import threadpool_info
from adjust.engine.threads import blas_threads

def counts():
    return {lib["filepath"]: lib["num_threads"] for lib in threadpool_info() if lib["user_api"] == "blas"}

with blas_threads():            # a small solve first: scipy (and its own BLAS) not loaded yet
    first = counts()
import scipy.linalg             # a large problem then loads it
with blas_threads():
    small = counts()
print(json.dumps(dict(first=first, small=small, after=counts())))
"""


def _unset_child(code):
    """The JSON a child prints, run with no thread variable set, outside the checkout."""
    env = {k: v for k, v in os.environ.items() if k not in THREAD_VARIABLES}
    with tempfile.TemporaryDirectory() as folder:
        out = subprocess.run([sys.executable, "-c", code], cwd=folder, env=env, capture_output=True, text=True,
                             check=True)
    return json.loads(out.stdout)


def test_scipys_blas_loaded_after_the_first_solve_is_limited_too():
    seen = _unset_child(LATE_SCIPY)
    assert len(seen["small"]) > len(seen["first"])          # scipy's OpenBLAS is a library of its own
    assert set(seen["small"].values()) == {1}
    assert seen["after"] == {path: os.cpu_count() for path in seen["after"]} or os.cpu_count() == 1


NESTED_SCIPY = """
import json
import numpy
from threadpoolctl import threadpool_info
from adjust.engine.threads import blas_threads

def counts():
    return sorted({lib["num_threads"] for lib in threadpool_info() if lib["user_api"] == "blas"})

seen = {}
with blas_threads():                    # adjust.solve's block, entered before the problem is known
    with blas_threads():                # the first factorisation of a large problem imports scipy inside
        import scipy.linalg
        with blas_threads():
            seen["inner"] = counts()
    seen["outer"] = counts()            # scipy's BLAS keeps the enclosing block's single thread
    with blas_threads(10 ** 6):
        seen["large"] = counts()
    seen["outer again"] = counts()
seen["after"] = counts()
print(json.dumps(seen))
"""


def test_a_blas_library_loaded_inside_a_block_keeps_the_enclosing_count():
    seen = _unset_child(NESTED_SCIPY)
    everything = sorted({os.cpu_count()})
    assert seen == {"inner": [1], "outer": [1], "large": everything, "outer again": [1], "after": everything}
