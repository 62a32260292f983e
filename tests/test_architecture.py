"""The layers of the package (docs/architecture.md): every import runs downward or stays in its layer,
no module imports another module's private name, and the modules form no import cycle.

The rules are checked on the source tree by reading each file's imports (module level and inside
functions alike: a lazy import that runs upward is still an upward dependency).  The same checker is run
on a small made-up package that breaks each rule, so the test shows that it can fail.
"""

from __future__ import annotations

import ast
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]

#: The layers, lowest first: a module may import its own layer and the layers before it.
LAYERS = (
    ("adjust.about", "adjust.errors"),
    ("adjust.engine",),
    ("adjust.models",),
    ("adjust.stats",),
    ("adjust.problem",),
    ("adjust.kernels",),
    ("adjust.output",),
    ("adjust.location",),
    ("adjust.batch",),
    ("adjust.serve",),
    ("adjust.cli", "adjust"),
)


#: Siblings the order above would let meet but that must not: the kernels work on arrays and never see a
#: Problem, a result or a report; the writers of results know nothing of the kernels; the page uses the
#: location layer's answer, never the batch machinery or the kernels under it.
FORBIDDEN = {"adjust.kernels": ("adjust.problem", "adjust.stats", "adjust.output", "adjust.location"),
             "adjust.output": ("adjust.kernels",),
             "adjust.serve": ("adjust.kernels", "adjust.batch")}


def forbidden_edge(module, target):
    """Whether ``module`` importing ``target`` is one of the :data:`FORBIDDEN` sibling edges."""
    return any((module == a or module.startswith(a + ".")) and (target == b or target.startswith(b + "."))
               for a, targets in FORBIDDEN.items() for b in targets)


def layer_of(module):
    """The index of the layer of a dotted module name (the longest matching prefix), None outside adjust."""
    best, depth = None, -1
    for index, prefixes in enumerate(LAYERS):
        for prefix in prefixes:
            if (module == prefix or module.startswith(prefix + ".")) and prefix.count(".") > depth:
                best, depth = index, prefix.count(".")
    return best


def package_sources():
    """{dotted module name: source text} of the package (adjust/ and its subfolders)."""
    sources = {}
    for path in sorted((ROOT / "adjust").rglob("*.py")):
        parts = path.relative_to(ROOT).with_suffix("").parts
        sources[".".join(parts[:-1] if parts[-1] == "__init__" else parts)] = path.read_text(encoding="utf-8")
    return sources


def _typing_only(tree):
    """The import nodes under ``if TYPE_CHECKING:``: read by type checkers, never run."""
    return {id(child) for node in ast.walk(tree) if isinstance(node, ast.If)
            and isinstance(node.test, ast.Name) and node.test.id == "TYPE_CHECKING"
            for statement in node.body for child in ast.walk(statement)}


def _imports(module, source, is_package):
    """(line, imported module, imported names, typing only) for each import of ``adjust`` modules in ``source``.

    An import under ``if TYPE_CHECKING:`` still obeys the layers (a type is a dependency of meaning) but is no
    edge of the import graph (it never runs, so it cannot close an import cycle).
    """
    out = []
    tree = ast.parse(source)
    typing_only = _typing_only(tree)
    for node in ast.walk(tree):
        if isinstance(node, ast.ImportFrom):
            if node.level:
                base = module.split(".") if is_package else module.split(".")[:-1]
                base = base[:len(base) - node.level + 1]
                target = ".".join(base + ([node.module] if node.module else []))
            else:
                target = node.module or ""
            if target == "adjust" or target.startswith("adjust."):
                out.append((node.lineno, target, [a.name for a in node.names], id(node) in typing_only))
        elif isinstance(node, ast.Import):
            for alias in node.names:
                if alias.name == "adjust" or alias.name.startswith("adjust."):
                    out.append((node.lineno, alias.name, [], id(node) in typing_only))
    return out


def violations(sources, packages=()):
    """The broken rules in ``sources`` ({module: text}), one line each.

    ``packages``: the modules that are packages (``__init__``), for resolving relative imports.
    """
    found, graph = [], {m: set() for m in sources}
    for module, source in sources.items():
        own = layer_of(module)
        for line, target, names, typing_only in _imports(module, source, module in packages):
            submodules = [f"{target}.{n}" for n in names if f"{target}.{n}" in sources]
            targets = submodules or [target]
            for name in targets:
                if name in sources and name != module and not typing_only:
                    graph[module].add(name)
                there = layer_of(name)
                if own is not None and there is not None and there > own:
                    found.append(f"{module}:{line} imports {name}, a layer above it")
                elif forbidden_edge(module, name):
                    found.append(f"{module}:{line} imports {name}, a sibling it may not see")
            if not submodules:
                for n in names:
                    if n.startswith("_") and not n.startswith("__"):
                        found.append(f"{module}:{line} imports the private name {n} of {target}")
        for node in ast.walk(ast.parse(source)):   # module._name on an imported module
            if (isinstance(node, ast.Attribute) and node.attr.startswith("_") and not node.attr.startswith("__")
                    and isinstance(node.value, ast.Name) and node.value.id not in ("self", "cls")
                    and _is_module_alias(source, node.value.id)):
                found.append(f"{module}:{node.lineno} reads the private name {node.value.id}.{node.attr}")
    found += [f"import cycle: {' → '.join(cycle)}" for cycle in _cycles(graph)]
    return found


def _is_module_alias(source, name):
    """Whether ``name`` is bound in ``source`` by an import of an adjust module."""
    for node in ast.walk(ast.parse(source)):
        if isinstance(node, ast.Import):
            if any((a.asname or a.name.split(".")[0]) == name and a.name.startswith("adjust") for a in node.names):
                return True
        elif isinstance(node, ast.ImportFrom) and (node.level or (node.module or "").startswith("adjust")):
            if any((a.asname or a.name) == name for a in node.names):
                return True
    return False


def _cycles(graph):
    """The import cycles of a module graph (one per strongly connected component of two or more)."""
    index, low, stack, on_stack, out, counter = {}, {}, [], set(), [], [0]

    def visit(v):
        index[v] = low[v] = counter[0]
        counter[0] += 1
        stack.append(v)
        on_stack.add(v)
        for w in sorted(graph[v]):
            if w not in index:
                visit(w)
                low[v] = min(low[v], low[w])
            elif w in on_stack:
                low[v] = min(low[v], index[w])
        if low[v] == index[v]:
            component = []
            while True:
                w = stack.pop()
                on_stack.discard(w)
                component.append(w)
                if w == v:
                    break
            if len(component) > 1:
                out.append(sorted(component))

    for v in sorted(graph):
        if v not in index:
            visit(v)
    return out


def _packages():
    return {m for m in package_sources() if (ROOT / m.replace(".", "/") / "__init__.py").exists()
            or m == "adjust.models"}


def test_the_package_keeps_its_layers():
    sources = package_sources()
    assert {"adjust.engine.adjustment", "adjust.location.solver", "adjust.models.photo1d"} <= set(sources)
    assert violations(sources, _packages()) == []


def test_a_typing_only_import_closes_no_cycle_but_a_runtime_one_does():
    sources = {"adjust.engine.a": "from adjust.engine import b\n",
               "adjust.engine.b": "from typing import TYPE_CHECKING\nif TYPE_CHECKING:\n    from adjust.engine import a\n"}
    assert violations(sources) == []
    sources["adjust.engine.b"] = "def f():\n    from adjust.engine import a\n"
    assert violations(sources) == ["import cycle: adjust.engine.a → adjust.engine.b"]


def test_every_module_has_a_layer():
    assert [m for m in package_sources() if layer_of(m) is None] == []


@pytest.mark.parametrize("source, expected", [
    ("from adjust.location.solver import solve\n", "imports adjust.location.solver, a layer above it"),
    ("def f():\n    from adjust.output import plot\n", "imports adjust.output.plot, a layer above it"),
    ("from adjust.engine.linalg import _private\n", "imports the private name _private"),
    ("from adjust.engine import linalg\nx = linalg._hidden\n", "reads the private name linalg._hidden"),
    ("from ..location.solver import solve\n", "imports adjust.location.solver, a layer above it"),
    ("from typing import TYPE_CHECKING\nif TYPE_CHECKING:\n    from adjust.location.solution import Solution\n",
     "imports adjust.location.solution, a layer above it"),
])
def test_the_checker_finds_a_forbidden_import(source, expected):
    """A module of the engine that imports upward or privately is caught (the rules can fail)."""
    sources = package_sources()
    sources["adjust.engine.bad"] = source
    found = violations(sources, _packages())
    assert any(expected in line and line.startswith("adjust.engine.bad:") for line in found), found


@pytest.mark.parametrize("module, source", [
    ("adjust.kernels.bad", "from adjust.problem.file import Problem\n"),
    ("adjust.output.bad", "from adjust.kernels import compiled\n"),
    ("adjust.serve.bad", "from adjust.batch.many import solve_many\n"),
])
def test_the_checker_finds_a_forbidden_sibling_edge(module, source):
    """Allowed by the order of the layers, forbidden between these siblings (FORBIDDEN)."""
    sources = package_sources()
    sources[module] = source
    assert any(line.startswith(f"{module}:1 imports") and "a sibling it may not see" in line
               for line in violations(sources, _packages()))


def test_the_checker_finds_a_cycle():
    sources = {"adjust.engine.a": "from adjust.engine.b import f\n", "adjust.engine.b": "from adjust.engine import a\n"}
    assert violations(sources) == ["import cycle: adjust.engine.a → adjust.engine.b"]


def test_the_tests_read_no_private_names_but_the_compiled_copies():
    """A test reads the public interface: ``x._name`` only where the conformance suite pairs a compiled copy
    with its home (a name in a compiled module's COMPILED_HOMES), and IPython's ``_repr_html_``."""
    import importlib

    from helpers import COMPILED_MODULES
    registered = {module.rsplit(".", 1)[1]: set(importlib.import_module(module).COMPILED_HOMES)
                  for module in COMPILED_MODULES}
    found = []
    for path in sorted(Path(__file__).parent.rglob("*.py")):
        for node in ast.walk(ast.parse(path.read_text())):
            if not (isinstance(node, ast.Attribute) and node.attr.startswith("_") and not node.attr.startswith("__")):
                continue
            base = node.value.id if isinstance(node.value, ast.Name) else None
            if base in ("self", "cls") or node.attr == "_repr_html_" or node.attr in registered.get(base, ()):
                continue
            found.append(f"{path.relative_to(Path(__file__).parent)}:{node.lineno} reads {base or '…'}.{node.attr}")
    assert found == []


# ------------------------------------------------------------------ climbs at run time
def _implements_protocol(module, qualname, caller_layer):
    """Whether ``module:qualname`` is a method that implements one its caller's layer declares: a method of
    the same name on a base class outside adjust (a Mapping's ``__iter__``) or in a layer at most the caller's
    (a photo model's ``evaluate`` for the engine's ``Model``)."""
    import sys
    *owners, name = qualname.split(".")
    owner = sys.modules.get(module)
    for part in owners:
        owner = getattr(owner, part, None)
    if not owners or not isinstance(owner, type):
        return False
    for base in owner.__mro__[1:]:
        if name in vars(base):
            layer = layer_of(base.__module__)
            if layer is None or layer <= caller_layer:
                return True
    return False


def run_time_climbs(run):
    """{(caller module, caller, callee module, callee): count} of the calls ``run()`` makes from an adjust module
    to a function of a higher layer that implements no protocol of the caller's layer: what the import rules
    cannot see (a lower layer reading a higher one's objects by duck typing: a property, a method)."""
    import sys
    import threading
    seen = {}

    def profile(frame, event, arg):
        if event != "call" or not frame.f_globals.get("__name__", "").startswith("adjust"):
            return
        # the caller: the nearest adjust frame up the stack, through the library's (a cached_property's
        # __get__, a sort's key, a map): what asked for the call
        caller = frame.f_back
        while caller is not None and not caller.f_globals.get("__name__", "").startswith("adjust"):
            caller = caller.f_back
        if caller is None:
            return
        callee, calling = frame.f_globals["__name__"], caller.f_globals["__name__"]
        low, high = layer_of(calling), layer_of(callee)
        if low is None or high is None or high <= low:
            return
        name = frame.f_code.co_qualname
        if not _implements_protocol(callee, name, low):
            key = (calling, caller.f_code.co_qualname, callee, name)
            seen[key] = seen.get(key, 0) + 1
    sys.setprofile(profile)
    threading.setprofile(profile)
    try:
        run()
    finally:
        sys.setprofile(None)
        threading.setprofile(None)
    return seen


def test_the_climb_check_sees_a_duck_typed_climb_and_lets_a_protocol_through():
    """Code of the engine's layer reading a station's σ (a property of the output layer's record) is a climb;
    the engine asking a photo model's stack key (declared by its Model) or a result mapping's length (Python's
    Mapping protocol) is not."""
    import numpy as np

    from adjust.models.photo1d import HorizontalPhoto
    from adjust.output.estimates import StationEstimate
    from adjust.output.files import FrozenMapping
    station = StationEstimate("S", np.zeros(2), np.eye(2), None)
    probe = {"__name__": "adjust.engine.probe", "station": station, "model": HorizontalPhoto(3),
             "mapping": FrozenMapping({"a": 1})}
    code = compile("def run():\n    model.stack_key()\n    len(mapping)\n    return station.sigma\n", "probe", "exec")
    exec(code, probe)
    found = run_time_climbs(probe["run"])
    assert list(found) == [("adjust.engine.probe", "run", "adjust.output.estimates", "StationEstimate.sigma")]


#: examples whose figures the climb check draws too (each a few seconds under the profiler)
FIGURES = 6


def test_solving_the_examples_climbs_no_layer(tmp_path):
    """``adjust solve`` of every example with the outputs it takes (the report as HTML, the JSON; GeoJSON and KML
    where it has a CRS; the map and the residual figures of the first FIGURES): no call from a layer into a higher one but through
    a protocol its own layer declares (the import rules above are the static half)."""
    import contextlib
    import io

    import adjust
    from adjust.cli import main
    from adjust.location.survey import in_plane
    examples = sorted(ROOT.glob("examples/*.toml")) + sorted(ROOT.glob("examples/*/*.toml"))
    assert len(examples) >= 20
    found, gis, found_plots = {}, 0, []
    for example in examples:
        out = tmp_path / example.stem
        out.mkdir()
        problem = adjust.load(example)
        argv = ["solve", str(example), "-q", "--format", "html", "--json", str(out / "a.json")]
        if in_plane(problem) and len(found_plots) < FIGURES:      # the figures of a few (matplotlib is slow profiled)
            argv += ["--plot", str(out / "map.png"), "--plot-residuals", str(out / "residuals.png")]
            found_plots.append(example.name)
        if problem.georeference is not None:
            argv += ["--geojson", str(out / "a.geojson"), "--kml", str(out / "a.kml")]
            gis += 1
        status = []
        with contextlib.redirect_stdout(io.StringIO()), contextlib.redirect_stderr(io.StringIO()):
            found.update(run_time_climbs(lambda: status.append(main(argv))))
        assert status == [0], example.name
    assert gis >= 5
    assert not found, "\n".join(f"{a}.{b} → {c}.{d}" for a, b, c, d in sorted(found))
