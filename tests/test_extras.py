"""The core install (numpy, scipy, matplotlib, pyproj, Pillow) without any extra: it locates a photo, takes
the numpy kernels where numba would compile them, solves a batch in its own process, and names the extra to
install for what needs one (pyproject.toml's ``ceres``, ``fast``, ``batch``, ``dem``, ``sparse``).

Each case runs in a child Python in which the extras' modules cannot be imported (``sys.modules[name] =
None`` makes ``import name`` raise ImportError, as on a machine without them); the README's test command
installs every extra, so the same suite also runs everything with them.
"""

import json
import subprocess
import sys

import pytest

from adjust.about import EXTRAS, has_extra, install_hint
from adjust.errors import missing_extra

#: the modules of every extra and what they pull in themselves
BLOCKED = ("numba", "llvmlite", "pyceres", "distributed", "dask", "rasterio", "chompack", "cvxopt")

CHILD = """
import json, sys
for name in %r:
    sys.modules[name] = None
from adjust.cli import main
status = main(sys.argv[1:])
print(json.dumps({"status": status, "loaded": sorted(m for m in %r if sys.modules.get(m) is not None)}))
""" % (BLOCKED, BLOCKED)


def _core(folder, *args, code=CHILD):
    """(status, stderr, loaded extras) of ``adjust ARGS`` in a Python without the extras, run in ``folder``."""
    done = subprocess.run([sys.executable, "-c", code, *args], cwd=folder, capture_output=True, text=True)
    assert done.returncode in (0, 2, 3), done.stderr[-3000:]
    lines = done.stdout.splitlines()
    record = json.loads(lines[-1]) if lines and lines[-1].startswith("{") else {"status": done.returncode}
    return record["status"], done.stderr, record.get("loaded", [])


def test_every_extra_is_installed_for_the_test_suite():
    # the README's test command installs '.[test]', which brings every extra: none may be missing here
    assert [extra for extra in EXTRAS if not has_extra(extra)] == []


def test_the_message_names_the_extra_and_its_install_command():
    error = missing_extra("the ceres backend", "ceres")
    assert str(error) == ("the ceres backend needs pyceres, which is not installed: "
                          "pip install 'adjust-engine[ceres]' (from a clone: pip install '.[ceres]')")
    assert install_hint("fast") == "pip install 'adjust-engine[fast]' (from a clone: pip install '.[fast]')"


@pytest.mark.parametrize("example", ["barcelona_port.toml", "nurnberg/nurnberg.toml"])
def test_the_core_locates_example_1_and_the_nurnberg_photo(repo_root, tmp_path, example):
    status, err, loaded = _core(tmp_path, "solve", str(repo_root / "examples" / example), "--json", "core.json")
    assert (status, loaded) == (0, []), err
    from adjust.cli import main
    assert main(["solve", str(repo_root / "examples" / example), "--json", str(tmp_path / "full.json"),
                 "--format", "json"]) == 0
    core, full = (json.loads((tmp_path / name).read_text()) for name in ("core.json", "full.json"))
    # the same adjustment on the same numpy, bit for bit: no kernel of an extra takes part in one photo's solve
    assert core["stations"] == full["stations"] and core["photos"] == full["photos"]


def test_without_numba_the_schur_path_and_the_stack_run_on_numpy(repo_root, tmp_path):
    code = """
import json, sys
for name in %r:
    sys.modules[name] = None
import numpy as np
import adjust
from adjust.engine.schur import schur_kernels
from adjust.location.stack import default_engine
problem = adjust.load(sys.argv[1])
dense = adjust.solve(problem, linear_solver="dense")
schur = adjust.solve(problem, linear_solver="schur")
(many,) = adjust.solve_many([problem])
try:
    adjust.solve_many([problem], engine="compiled")
    refused = ""
except adjust.ProblemError as exc:
    refused = str(exc)
(sid,) = dense.stations
print(json.dumps({"kernels": schur_kernels().__name__, "engine": default_engine(), "refused": refused,
                  "schur": float(np.max(np.abs(schur.stations[sid].xy - dense.stations[sid].xy))),
                  "many": float(np.max(np.abs(many.to_dict()["stations"][sid]["xy"] - dense.stations[sid].xy)))}))
""" % (BLOCKED,)
    done = subprocess.run([sys.executable, "-c", code, str(repo_root / "examples/barcelona_port.toml")],
                          cwd=tmp_path, capture_output=True, text=True)
    assert done.returncode == 0, done.stderr[-3000:]
    seen = json.loads(done.stdout.splitlines()[-1])
    assert seen["kernels"] == "adjust.engine.schur_numpy" and seen["engine"] == "numpy"
    assert seen["refused"] == "the compiled engine needs numba, which is not installed: " + install_hint("fast")
    # the same minimum of the same model: the station to far below a millimetre (its σ is metres)
    assert seen["schur"] < 1e-6 and seen["many"] < 1e-6


def test_without_dask_a_batch_runs_in_this_process_and_says_so(repo_root, tmp_path):
    status, err, _ = _core(tmp_path, "batch", str(repo_root / "examples/barcelona_port.toml"), "--out", "results")
    assert status == 0, err
    assert f"solving in this process; for a cluster of workers: {install_hint('batch')}" in err
    status, err, _ = _core(tmp_path, "batch", str(repo_root / "examples/barcelona_port.toml"), "--out", "noted",
                           "--workers", "0", "-v")
    assert status == 0 and err.count(f"numba is not installed: the stacked kernels run in numpy, 4–5 times slower; "
                                     f"{install_hint('fast')}") == 1, err
    assert json.loads((tmp_path / "results" / "barcelona_port.json").read_text())["stations"]
    status, err, _ = _core(tmp_path, "batch", str(repo_root / "examples/barcelona_port.toml"), "--out", "again",
                           "--workers", "2")
    assert status == 2 and err.count("\n") == 1 and install_hint("batch") in err
    assert not (tmp_path / "again").exists() or not any((tmp_path / "again").iterdir())


@pytest.mark.parametrize("args, extra", [
    (["solve", "examples/barcelona_port.toml", "--backend", "ceres"], "ceres"),
    (["simulate", "examples/barcelona_port.toml", "--runs", "10", "--scheduler", "tcp://127.0.0.1:9"], "batch"),
    (["solve", "examples/barcelona_port.toml", "--linear-solver", "sparse"], "sparse"),
], ids=["ceres", "scheduler", "sparse"])
def test_a_feature_of_an_extra_exits_2_naming_it(repo_root, tmp_path, args, extra):
    args = [str(repo_root / a) if a.startswith("examples/") else a for a in args]
    status, err, _ = _core(tmp_path, *args, "--json", "out.json")
    assert status == 2 and err.count("\n") == 1, err
    assert err.startswith("adjust: ") and install_hint(extra) in err
    assert not (tmp_path / "out.json").exists()


def test_a_dem_without_rasterio_names_the_extra(repo_root, tmp_path):
    problem = (repo_root / "examples/barcelona_port_utm.toml").read_text(encoding="utf-8")
    (tmp_path / "terrain.tif").write_bytes(b"II*\0")
    (tmp_path / "dem.toml").write_text('dem = "terrain.tif"\n' + problem, encoding="utf-8")
    status, err, _ = _core(tmp_path, "solve", "dem.toml")
    assert status == 2 and install_hint("dem") in err, err
