"""Property-based tests of the command line (hypothesis): valid problems corrupted field by field, and
argument sets, through `adjust solve`.

The invariant, whatever the input: exit 0, 2 or 3; no traceback and no internal error; on failure exactly
one line on stderr and every existing file unchanged; on success every stderr line a warning and the JSON
written valid, with finite numbers only.

The examples are derandomised (a fixed sequence, the same on every run); ``ADJUST_PROPERTY_EXAMPLES``
sets how many each test draws (default 60: under two minutes for the module on the reference machine).
"""

import json
import os
import tomllib

import numpy as np
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from adjust.cli import main
from helpers import finite_json

EXAMPLES = int(os.environ.get("ADJUST_PROPERTY_EXAMPLES", "60"))
SETTINGS = settings(max_examples=EXAMPLES, derandomize=True, deadline=None, database=None,
                    suppress_health_check=list(HealthCheck))

#: Values that stand in for a field's content: wrong types, extremes, empty and oversized things.
HOSTILE = st.one_of(
    st.sampled_from([None, "", "x", True, False, 0, -1, 1, 0.0, -0.0, 1e-320, 1e-300, 1e-150, 1e150, 1e308,
                     -1e308, 10 ** 400, [], {}, [1], [1, 2, 3], [[1, 2], [3, 4]], {"a": 1}, "Ä" * 10_000]),
    st.floats(allow_nan=False, allow_infinity=False),
    st.integers(),
    st.text(max_size=20),
    st.lists(st.floats(allow_nan=False, allow_infinity=False, width=32), max_size=4),
)


@st.composite
def problems(draw):
    """A valid one-photo problem: 5–8 landmarks around a station, u from the model, σ of image and map (some
    left out: the defaults)."""
    n = draw(st.integers(5, 8))
    rng = np.random.default_rng(draw(st.integers(0, 2 ** 32 - 1)))
    station = rng.uniform(-5000, 5000, 2)
    kappa = rng.uniform(-np.pi, np.pi)
    bearings = kappa + np.sort(rng.uniform(-0.6, 0.6, n))
    distances = rng.uniform(300, 3000, n)
    xy = station + distances[:, None] * np.column_stack([np.cos(bearings), np.sin(bearings)])
    c, u0 = rng.uniform(500, 3000), rng.uniform(-100, 100)
    u = u0 + c * np.tan(kappa - bearings) + rng.normal(0, 1.0, n)
    calibrated = draw(st.booleans())
    ids = [f"L{i}" for i in range(n)]
    landmarks = []
    for i, k in enumerate(ids):
        entry = {"id": k, "xy": [float(xy[i, 0]), float(xy[i, 1])]}
        kind = draw(st.integers(0, 4))
        if kind == 0:
            entry["fixed"] = True
        elif kind != 1:                           # kind 1: σ left out, the default of a web-map point
            entry["sigma"] = float(rng.uniform(0.5, 5.0))
        landmarks.append(entry)
    photo = {"id": "p", "station": "S", "camera": "calibrated" if calibrated else "projective",
             "u": {k: float(v) for k, v in zip(ids, u)}}
    if draw(st.integers(0, 3)):                   # else σ left out: the default angle times c
        photo["sigma"] = float(rng.uniform(0.5, 3.0))
    if calibrated:
        photo.update(focal=float(c), u0=float(u0))
    return {"title": "generated", "landmarks": landmarks, "photos": [photo]}


def _paths(value, prefix=()):
    """Every path (tuple of keys and indices) into a nested problem, the root excluded."""
    out = []
    if isinstance(value, dict):
        for k, v in value.items():
            out.append(prefix + (k,))
            out += _paths(v, prefix + (k,))
    elif isinstance(value, list):
        for i, v in enumerate(value):
            out.append(prefix + (i,))
            out += _paths(v, prefix + (i,))
    return out


def _get(data, path):
    for key in path:
        data = data[key]
    return data


def _set(data, path, value):
    target = data
    for key in path[:-1]:
        target = target[key]
    if value is _DELETE:
        del target[path[-1]]
    else:
        target[path[-1]] = value


_DELETE = object()


def _write(folder, data, as_json):
    path = folder / ("problem.json" if as_json else "problem.toml")
    if as_json:
        text = json.dumps(data, allow_nan=True)
    else:
        text = _toml(data)
        if text is None:          # not expressible in TOML (None, or a list mixing tables and values)
            path = folder / "problem.json"
            text = json.dumps(data, allow_nan=True)
    path.write_text(text, encoding="utf-8")
    return path


def _toml(data):
    try:
        import tomli_w
    except ImportError:
        return None
    try:
        text = tomli_w.dumps(data)
        tomllib.loads(text)
        return text
    except Exception:   # noqa: BLE001 - what TOML cannot hold goes out as JSON
        return None


def _check_run(folder, argv, capsys):
    """Run ``adjust`` with a sentinel at every output path; check the invariant; return the exit status."""
    outputs = [folder / name for name in ("out.json", "map.png", "residuals.png")]
    for out in outputs:
        out.write_text("sentinel")
    status = main([str(a) for a in argv])
    captured = capsys.readouterr()
    assert status in (0, 2, 3), captured.err
    assert "Traceback" not in captured.err and "internal error" not in captured.err, captured.err
    lines = captured.err.splitlines()
    if status == 0:
        assert all(line.startswith("adjust: warning: ") for line in lines), captured.err
        written = folder / "out.json"
        if "--json" in map(str, argv):
            document = json.loads(written.read_text())
            assert finite_json(document)
    else:
        assert len(lines) == 1 and lines[0].startswith("adjust: "), captured.err
        assert all(out.read_text() == "sentinel" for out in outputs)
    return status


#: Numbers at and beyond the edges of the floating-point range, for the numeric fields.
EXTREME = st.sampled_from([1e308, -1e308, 1.7976931348623157e308, 1e200, 1e154, 1e150, 1e-150, 1e-154, 1e-300,
                           5e-324, -5e-324, 0.0, -1.0, 10 ** 400, -(10 ** 400), float("nan"), float("inf")])


def _numeric(value):
    return isinstance(value, (int, float)) and not isinstance(value, bool)


@SETTINGS
@given(problem=problems(), as_json=st.booleans(), data=st.data())
def test_a_corrupted_field_gets_a_clean_exit(tmp_path_factory, capsys, problem, as_json, data):
    """One to three fields replaced: numbers by extremes half of the time, any field by anything otherwise."""
    folder = tmp_path_factory.mktemp("corrupt")
    for _ in range(data.draw(st.integers(1, 3), label="corruptions")):
        paths = _paths(problem)
        numbers = [p for p in paths if _numeric(_get(problem, p))]
        if numbers and data.draw(st.booleans(), label="a number"):
            path = data.draw(st.sampled_from(numbers), label="number field")
            value = data.draw(st.one_of(EXTREME, st.floats(allow_nan=False, allow_infinity=False)), label="extreme")
        else:
            path = data.draw(st.sampled_from(paths), label="field")
            value = data.draw(st.one_of(st.just(_DELETE), HOSTILE), label="value")
        _set(problem, path, value)
    problem_file = _write(folder, problem, as_json)
    _check_run(folder, ["solve", problem_file, "--quiet", "--json", folder / "out.json"], capsys)


@SETTINGS
@given(problem=problems(), data=st.data())
def test_valid_problems_solve_or_name_the_geometry(tmp_path_factory, capsys, problem, data):
    folder = tmp_path_factory.mktemp("valid")
    problem_file = _write(folder, problem, as_json=True)
    status = _check_run(folder, ["solve", problem_file, "--quiet", "--json", folder / "out.json"], capsys)
    assert status in (0, 3)


OPTION_VALUES = {
    "--method": st.sampled_from(["adjustment", "closed-form", "bogus"]),
    "--model": st.sampled_from(["collinearity", "cross-ratio", "x"]),
    "--alpha": st.one_of(st.floats(allow_nan=True, allow_infinity=True), st.just("abc")),
    "--alpha0": st.floats(-1, 2),
    "--beta0": st.floats(-1, 2),
    "--confidence": st.one_of(st.floats(allow_nan=True), st.just("0.95")),
    "--robust": st.sampled_from(["huber", "tukey", "nope"]),
    "--linear-solver": st.sampled_from(["auto", "dense", "schur", "lu"]),
    "--format": st.sampled_from(["text", "markdown", "json", "html"]),
    "--max-sight": st.floats(allow_nan=True, allow_infinity=True),
    "--json": st.sampled_from(["out.json", "", ".", "/dev/null", "problem.json", "missing/out.json"]),
    "--plot-residuals": st.sampled_from(["residuals.png", "residuals.jpg", ""]),
}
FLAGS = ["--vce", "--quiet"]


@SETTINGS
@given(problem=problems(), chosen=st.lists(st.sampled_from(sorted(OPTION_VALUES) + FLAGS), max_size=4, unique=True),
       data=st.data())
def test_argument_sets_get_a_clean_exit(tmp_path_factory, capsys, problem, chosen, data, monkeypatch):
    folder = tmp_path_factory.mktemp("args")
    problem_file = _write(folder, problem, as_json=True)
    before = problem_file.read_text()
    argv = ["solve", problem_file]
    for option in chosen:
        if option in FLAGS:
            argv.append(option)
            continue
        value = data.draw(OPTION_VALUES[option], label=option)
        if option in ("--json", "--plot-residuals") and value and not value.startswith("/"):
            value = folder / value
        argv += [option, value]
    monkeypatch.chdir(folder)
    _check_run(folder, argv, capsys)
    assert problem_file.read_text() == before
