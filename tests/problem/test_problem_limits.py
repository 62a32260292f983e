"""Hostile problem files (adjust/problem/file.py): extreme numbers, deep nesting, a byte-order mark, numpy
arrays and tuples, paths and non-problems given to adjust.solve — each an exit 2 naming the file and the field,
or a solution; never a traceback, an OverflowError, a RecursionError or a library warning on the terminal."""

import json
import math

import numpy as np
import pytest

import adjust
from adjust.cli import main

BASE_LANDMARKS = {"A": (-2691.0, -1631.0), "B": (-1514.0, -1605.0), "C": (-754.0, -1834.0), "D": (-2844.0, -2058.0),
                  "E": (-2305.0, -2431.0)}
BASE_U = {"A": 66.0, "B": 216.0, "C": 401.0, "D": 757.0, "E": 1044.0}


def example(landmark_sigma=3.0, photo_sigma=2.0, xy_a=None, u_a=None):
    landmarks = [{"id": k, "xy": list(xy), "sigma": landmark_sigma} for k, xy in BASE_LANDMARKS.items()]
    if xy_a is not None:
        landmarks[0]["xy"] = xy_a
    u = dict(BASE_U)
    if u_a is not None:
        u["A"] = u_a
    return {"landmarks": landmarks, "photos": [{"id": "p", "station": "m", "sigma": photo_sigma, "u": u}]}


def cli(capsys, tmp_path, text, name="problem.toml"):
    path = tmp_path / name
    path.write_bytes(text if isinstance(text, bytes) else text.encode("utf-8"))
    status = main(["solve", str(path), "--quiet"])
    return status, capsys.readouterr().err


def toml_of(data):
    lines = []
    for lm in data["landmarks"]:
        lines += ["[[landmarks]]", f'id = "{lm["id"]}"', f"xy = [{lm['xy'][0]!r}, {lm['xy'][1]!r}]",
                  f"sigma = {lm['sigma']!r}", ""]
    photo = data["photos"][0]
    u = ", ".join(f"{k} = {v!r}" for k, v in photo["u"].items())
    lines += ["[[photos]]", 'id = "p"', 'station = "m"', f"sigma = {photo['sigma']!r}", f"u = {{ {u} }}"]
    return "\n".join(lines) + "\n"


@pytest.mark.parametrize("data, field", [
    (example(landmark_sigma=1e308), "landmarks[0].sigma"),      # was: OverflowError
    (example(landmark_sigma=1e200), "landmarks[0].sigma"),
    (example(landmark_sigma=1e-300), "landmarks[0].sigma"),     # was: a message naming neither file nor field
    (example(photo_sigma=1e-300), "photos[0].sigma"),
    (example(photo_sigma=1e308), "photos[0].sigma"),
    (example(xy_a=[1e308, -1631.0]), "landmarks[0].xy[0]"),     # was: "landmarks B and C coincide"
    (example(u_a=1e308), "photos[0].u.A"),                      # was: numpy RuntimeWarnings on the terminal
    (example(xy_a=[1e140, -1631.0]), "landmarks[0].xy"),        # representable, but not to its σ of 3 m
    (example(u_a=1e20), "photos[0].u"),
])
def test_extreme_numbers_are_input_errors_naming_the_field(capsys, tmp_path, data, field):
    status, err = cli(capsys, tmp_path, toml_of(data))
    assert status == 2, err
    assert err.count("\n") == 1 and f"problem.toml: {field}" in err and "Warning" not in err


def test_an_integer_beyond_the_float_range_is_an_input_error():
    data = example()
    data["landmarks"][0]["xy"] = [10 ** 400, 0]
    with pytest.raises(adjust.ProblemError, match=r"landmarks\[0\]\.xy\[0\]"):
        adjust.from_dict(data)


@pytest.mark.parametrize("name, text", [
    ("deep.toml", "a = " + "[" * 100_000 + "]" * 100_000 + "\n"),
    ("deep.json", '{"a": ' + "[" * 100_000 + "]" * 100_000 + "}"),
])
def test_deep_nesting_is_an_input_error(capsys, tmp_path, name, text):
    """Was: RecursionError (an internal error, exit 1)."""
    status, err = cli(capsys, tmp_path, text, name)
    assert status == 2 and "nested more deeply" in err and err.count("\n") == 1


def test_deep_nesting_from_python_is_an_input_error():
    value = []
    for _ in range(10_000):
        value = [value]
    data = example()
    data["title"] = value
    with pytest.raises(adjust.ProblemError, match="nested more deeply"):
        adjust.from_dict(data)


def test_a_byte_order_mark_is_not_content(capsys, tmp_path):
    """Was: invalid TOML: Invalid statement (at line 1, column 1)."""
    status, err = cli(capsys, tmp_path, "\ufeff" + toml_of(example()))
    assert status == 0, err
    path = tmp_path / "p.json"
    path.write_bytes(b"\xef\xbb\xbf" + json.dumps(example()).encode())
    assert np.allclose(adjust.solve(adjust.load(path)).stations["m"].xy, [-3932.109, -1852.179], atol=1e-3)


def test_numpy_arrays_tuples_and_numpy_scalars_are_taken_for_lists_and_numbers():
    """Was: refused (expected a list of 2 numbers, got array(...))."""
    data = example()
    for lm in data["landmarks"]:
        lm["xy"] = np.array(lm["xy"])
        lm["sigma"] = np.float32(lm["sigma"])
    data["landmarks"][1]["xy"] = tuple(data["landmarks"][1]["xy"])
    data["photos"][0]["u"]["B"] = np.int64(216)
    solution = adjust.solve(adjust.from_dict(data))
    reference = adjust.solve(adjust.from_dict(example()))
    assert np.array_equal(solution.stations["m"].xy, reference.stations["m"].xy)


def test_solve_takes_a_path_or_a_problem_and_nothing_else(tmp_path):
    """Was: AttributeError for a path and for None."""
    path = tmp_path / "problem.json"
    path.write_text(json.dumps(example()))
    xy = adjust.solve(adjust.load(path)).stations["m"].xy
    assert np.array_equal(adjust.solve(path).stations["m"].xy, xy)
    assert np.array_equal(adjust.solve(str(path)).stations["m"].xy, xy)
    for bad in (None, 3, example()):
        with pytest.raises(adjust.ProblemError, match="solve takes a Problem"):
            adjust.solve(bad)


def test_a_bad_backend_is_a_problem_error():
    with pytest.raises(adjust.ProblemError, match="backend must be one of"):
        adjust.solve(adjust.from_dict(example()), backend="bogus")


def test_the_largest_allowed_numbers_solve_or_fail_cleanly(capsys, tmp_path):
    """At the edge of the range (σ 1e149 m) the adjustment either solves or names the geometry (exit 3)."""
    status, err = cli(capsys, tmp_path, toml_of(example(landmark_sigma=1e149)))
    assert status in (0, 3) and "Warning" not in err and "internal error" not in err
    assert math.isfinite(1e149 ** 2)
