"""Start-up: a command imports only what it needs (no Dask, numba, pyceres, scipy, matplotlib, pyproj
or ssl for ``adjust --help`` and ``adjust solve`` of a small problem; nothing but the package itself
for ``import adjust``)."""

import json
import subprocess
import sys

import pytest

HEAVY = ("dask", "distributed", "numba", "pyceres",
         "scipy",       # 0.3–0.5 s (its array-API layer imports numpy.testing, f2py, ma …): a small problem's
                        # solve runs on numpy's LAPACK (adjust.engine.dense) and quantiles of its own
         "matplotlib", "pyproj", "ssl")     # ssl: xml.sax.saxutils imports urllib.request (the KML writer's)

CHILD = """
import contextlib, io, json, sys
import adjust.cli
with contextlib.redirect_stdout(io.StringIO()):
    try:
        status = adjust.cli.main(sys.argv[1:])
    except SystemExit as exc:
        status = exc.code
print(json.dumps({"status": status, "loaded": [m for m in %r if m in sys.modules]}))
""" % (HEAVY,)


def _loaded(folder, *args):
    # run outside the checkout: there the bare adjust/ folder would shadow the installed package
    out = subprocess.run([sys.executable, "-c", CHILD, *args], cwd=folder, capture_output=True, text=True,
                         check=True)
    return json.loads(out.stdout.splitlines()[-1])


@pytest.mark.parametrize("args", [["--help"], ["solve", "examples/barcelona_port.toml"]], ids=["help", "solve"])
def test_commands_load_no_heavy_module(repo_root, tmp_path, args):
    seen = _loaded(tmp_path, *[str(repo_root / a) if a.startswith("examples/") else a for a in args])
    assert seen["status"] in (0, None)
    assert seen["loaded"] == []


def test_import_adjust_loads_no_heavy_module(tmp_path):
    code = "import sys, adjust; print([m for m in %r if m in sys.modules])" % (HEAVY + ("numpy",),)
    out = subprocess.run([sys.executable, "-c", code], cwd=tmp_path, capture_output=True, text=True, check=True)
    assert out.stdout.strip() == "[]"


def test_every_public_name_loads_on_first_use():
    import adjust

    for name in adjust.__all__:
        value = getattr(adjust, name)
        assert name == "__version__" or getattr(value, "__name__", name) == name
    assert set(adjust.__all__) <= set(dir(adjust))
    with pytest.raises(AttributeError, match="no attribute 'solv'"):
        adjust.solv


def test_subpackages_are_attributes_on_first_use(tmp_path):
    code = ("import adjust; print(adjust.models.HorizontalPhoto.__name__, adjust.engine.dense.__name__, "
            "'models' in dir(adjust))")
    out = subprocess.run([sys.executable, "-c", code], cwd=tmp_path, capture_output=True, text=True, check=True)
    assert out.stdout.split() == ["HorizontalPhoto", "adjust.engine.dense", "True"]


def test_the_names_static_checkers_see_are_the_public_names(repo_root):
    """adjust/__init__.py lists its names twice (the lazy table, the TYPE_CHECKING imports): the same."""
    import ast

    import adjust

    tree = ast.parse((repo_root / "adjust" / "__init__.py").read_text(encoding="utf-8"))
    guarded = [node for node in tree.body if isinstance(node, ast.If) and ast.unparse(node.test) == "TYPE_CHECKING"]
    names = {alias.name for node in guarded for imp in node.body for alias in imp.names}
    assert names | {"__version__"} == set(adjust.__all__)
