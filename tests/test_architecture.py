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
