"""The public API (``adjust.__all__``) as a Python user meets it.

* Every public function, and every public method and property of the public classes, is annotated (each
  parameter and the return), the package ships ``py.typed`` (PEP 561), and mypy passes on the package and,
  with ``--strict``, on a typed program that uses the API (tests/typed_use.py: a call into an unannotated
  function, or a result used against its annotation, fails it).
* Every public function and class has an ``Examples`` section, run here as doctests from the repository's
  root (their paths are those of ``examples/``).
"""

import doctest
import importlib.resources
import inspect
import subprocess
import sys
from functools import cached_property
from pathlib import Path

import pytest

import adjust

ROOT = Path(__file__).resolve().parents[1]
PUBLIC = {name: getattr(adjust, name) for name in adjust.__all__ if name != "__version__"}


def _members(cls):
    """(name, function) of the public methods, properties and cached properties a class defines itself."""
    for name, member in vars(cls).items():
        if name.startswith("_") and name != "__init__":
            continue
        if isinstance(member, (classmethod, staticmethod)):
            yield name, member.__func__
        elif isinstance(member, property):
            yield name, member.fget
        elif isinstance(member, cached_property):
            yield name, member.func
        elif inspect.isfunction(member) and member.__module__ == cls.__module__:   # not typing's Protocol __init__
            yield name, member


def public_callables():
    """(qualified name, function) of every public function and of the public members of every public class."""
    for name, obj in PUBLIC.items():
        if inspect.isclass(obj):
            if issubclass(obj, BaseException):
                continue          # the error classes add no method of their own
            for member, function in _members(obj):
                yield f"{name}.{member}", function
        else:
            yield name, obj


def unannotated(function, qualname):
    """The parameters (and ``-> return``) of ``function`` that carry no annotation."""
    signature = inspect.signature(function)
    missing = [f"{qualname}({p.name})" for p in signature.parameters.values()
               if p.name not in ("self", "cls") and p.annotation is inspect.Parameter.empty]
    if not qualname.endswith(".__init__") and signature.return_annotation is inspect.Signature.empty:
        missing.append(f"{qualname} -> ?")
    return missing


def test_the_checker_sees_a_missing_annotation():
    def half(x: float, y) -> float:
        return x / 2

    def whole(x: float):
        return x

    assert unannotated(half, "half") == ["half(y)"] and unannotated(whole, "whole") == ["whole -> ?"]


def test_every_public_callable_is_annotated():
    callables = list(public_callables())
    assert len(callables) > 100          # the classes' members are found, not only the functions
    missing = [m for qualname, function in callables for m in unannotated(function, qualname)]
    assert missing == []


def test_the_package_says_it_is_typed():
    assert importlib.resources.files("adjust").joinpath("py.typed").is_file()


def _mypy(*args):
    return subprocess.run([sys.executable, "-m", "mypy", "--no-incremental", "--cache-dir", "/dev/null",
                           "--config-file", str(ROOT / "pyproject.toml"), *args],
                          cwd=ROOT, capture_output=True, text=True)


def test_mypy_passes_on_the_package():
    done = _mypy(str(ROOT / "adjust"))
    assert done.returncode == 0, done.stdout[-4000:] + done.stderr[-2000:]


def test_mypy_strict_passes_on_a_typed_use_of_the_api_and_catches_a_misuse(tmp_path):
    use = ROOT / "tests" / "typed_use.py"
    done = _mypy("--strict", "--follow-imports=silent", str(use))
    assert done.returncode == 0, done.stdout[-4000:] + done.stderr[-2000:]
    wrong = tmp_path / "misuse.py"
    wrong.write_text("import adjust\n\n\ndef f() -> str:\n    return adjust.load('x.toml')\n", encoding="utf-8")
    done = _mypy("--strict", "--follow-imports=silent", str(wrong))
    assert done.returncode == 1 and 'Incompatible return value type (got "Problem", expected "str")' in done.stdout


def _examples(obj):
    finder = doctest.DocTestFinder(recurse=False)
    return [test for test in finder.find(obj, getattr(obj, "__qualname__", "adjust"), globs={"adjust": adjust})
            if test.examples]


@pytest.mark.parametrize("name", sorted(PUBLIC))
def test_each_public_name_has_examples_that_run(name, monkeypatch):
    obj = PUBLIC[name]
    assert "Examples\n" in (obj.__doc__ or ""), f"{name}: no Examples section"
    tests = _examples(obj)
    assert tests, f"{name}: its Examples section has no example"
    monkeypatch.chdir(ROOT)
    runner = doctest.DocTestRunner(optionflags=doctest.ELLIPSIS | doctest.NORMALIZE_WHITESPACE)
    for test in tests:
        runner.run(test)
    assert runner.failures == 0 and runner.tries > 0


def test_the_package_docstring_runs(monkeypatch):
    monkeypatch.chdir(ROOT)
    runner = doctest.DocTestRunner(optionflags=doctest.ELLIPSIS | doctest.NORMALIZE_WHITESPACE)
    for test in _examples(adjust):
        runner.run(test)
    assert runner.failures == 0 and runner.tries >= 4
