"""Output paths (adjust/output/files.py): checked before any work, only regular files written, a failed run
leaves every existing file as it was — through the Python functions and through every command."""

import json
import os
import stat

import numpy as np
import pytest

from adjust.cli import main
from adjust.errors import ProblemError
from adjust.output.files import check_output, staged, write_atomic, write_json


def run(capsys, *argv):
    status = main(list(map(str, argv)))
    out, err = capsys.readouterr()
    return status, out, err


@pytest.fixture
def example(tmp_path, repo_root):
    path = tmp_path / "problem.toml"
    path.write_text((repo_root / "examples" / "barcelona_port.toml").read_text())
    return path


def _one_line_error(status, err, *words):
    assert status == 2, err
    assert err.count("\n") == 1 and err.startswith("adjust: error: ") and "Traceback" not in err
    for word in words:
        assert word in err


def test_a_device_is_refused_and_stays_a_device(capsys, example):
    """Was: /dev/full replaced by a regular file, exit 0."""
    status, _, err = run(capsys, "solve", example, "--quiet", "--json", "/dev/full")
    _one_line_error(status, err, "/dev/full", "device")
    assert stat.S_ISCHR(os.stat("/dev/full").st_mode)


def test_a_fifo_is_refused_without_being_opened(capsys, example, tmp_path):
    fifo = tmp_path / "out.json"
    os.mkfifo(fifo)
    status, _, err = run(capsys, "solve", example, "--quiet", "--json", fifo)
    _one_line_error(status, err, "FIFO")
    assert stat.S_ISFIFO(os.stat(fifo).st_mode)


def test_a_symlink_is_written_through_and_stays_a_link(capsys, example, tmp_path):
    target, link = tmp_path / "real.json", tmp_path / "link.json"
    target.write_text("old")
    link.symlink_to(target.name)
    status, _, err = run(capsys, "solve", example, "--quiet", "--json", link)
    assert status == 0, err
    assert link.is_symlink() and os.readlink(link) == target.name
    assert json.loads(target.read_text())["stations"]["mirador"]
    assert sorted(p.name for p in tmp_path.iterdir()) == ["link.json", "problem.toml", "real.json"]


def test_the_input_file_is_never_an_output(capsys, example):
    """Was: --json problem.toml overwrote the problem."""
    before = example.read_text()
    status, _, err = run(capsys, "solve", example, "--quiet", "--json", example)
    _one_line_error(status, err, "input file")
    assert example.read_text() == before


@pytest.mark.parametrize("path, words", [("", ["empty"]), (".", ["directory"]), ("nowhere/out.json", ["no folder"])])
def test_empty_directory_and_missing_folder_are_refused(capsys, example, tmp_path, path, words, monkeypatch):
    """Was: --json "" wrote nothing and said nothing."""
    monkeypatch.chdir(tmp_path)
    status, _, err = run(capsys, "solve", example, "--quiet", "--json", path)
    _one_line_error(status, err, *words)


def test_a_bad_plot_suffix_is_refused_before_the_json_is_replaced(capsys, example, tmp_path):
    """Was: --json out.json --plot m.jpg replaced out.json, then exited 2."""
    out = tmp_path / "out.json"
    out.write_text("old")
    status, _, err = run(capsys, "solve", example, "--quiet", "--json", out, "--plot", tmp_path / "m.jpg")
    _one_line_error(status, err, "m.jpg", ".png")
    assert out.read_text() == "old"


def test_two_outputs_to_one_file_are_refused(capsys, example, tmp_path):
    status, _, err = run(capsys, "solve", example, "--quiet", "--plot", tmp_path / "a.png", "--plot-residuals",
                         tmp_path / "a.png")
    _one_line_error(status, err, "same file")


def test_stereo_precision_checks_its_outputs_first(capsys, tmp_path):
    """Was: the --plot path was checked after --json had been written."""
    out = tmp_path / "s.json"
    out.write_text("old")
    status, _, err = run(capsys, "stereo-precision", "--focal-mm", 152, "--photo-scales", 13000, "--json", out,
                         "--plot", tmp_path / "m.jpg")
    _one_line_error(status, err, "m.jpg")
    assert out.read_text() == "old"


@pytest.mark.parametrize("command", [["design", "--choose", "5"], ["simulate", "--runs", "2"]])
def test_design_and_simulate_refuse_a_device(capsys, example, command):
    status, _, err = run(capsys, command[0], example, *command[1:], "--json", "/dev/full")
    _one_line_error(status, err, "device")


def test_pick_refuses_to_overwrite_its_photo(capsys, tmp_path):
    photo = tmp_path / "photo.png"
    photo.write_bytes(b"not looked at")
    status, _, err = run(capsys, "pick", photo, "--out", photo)
    _one_line_error(status, err, "input file")
    assert photo.read_bytes() == b"not looked at"


def test_a_failure_inside_staged_replaces_nothing_and_leaves_no_temporary(tmp_path):
    first, second = tmp_path / "a.json", tmp_path / "b.json"
    first.write_text("old a")
    with pytest.raises(RuntimeError):
        with staged():
            write_json(first, {"new": 1})
            write_atomic(second, "b")
            assert first.read_text() == "old a" and not second.exists()   # held until the block ends
            raise RuntimeError("the second output failed")
    assert first.read_text() == "old a" and not second.exists()
    assert sorted(p.name for p in tmp_path.iterdir()) == ["a.json"]


def test_staged_puts_every_output_in_place_at_the_end(tmp_path):
    with staged():
        write_json(tmp_path / "a.json", {"a": 1})
        write_atomic(tmp_path / "b.txt", "b")
    assert json.loads((tmp_path / "a.json").read_text()) == {"a": 1} and (tmp_path / "b.txt").read_text() == "b"


def test_write_atomic_refuses_what_is_not_a_regular_file(tmp_path):
    with pytest.raises(ProblemError, match="directory"):
        write_atomic(tmp_path, "x")
    with pytest.raises(ProblemError, match="device"):
        check_output("/dev/null", "json")


@pytest.mark.parametrize("argv, words", [
    (["--focal-mm", "1e308", "--photo-scales", "13000"], ["overflow"]),
    (["--focal-mm", "152", "--photo-scales", "13000", "--plot-scale", "1e308", "--plot", "{tmp}/x.png"],
     ["--plot-scale"]),
    (["--focal-mm", "152", "--sigma-mm", "1e308", "--photo-scales", "13000", "--json", "{tmp}/s.json"],
     ["overflow"]),
])
def test_stereo_precision_extremes_are_input_errors(capsys, tmp_path, argv, words):
    """Was: a traceback (ZeroDivisionError), a NaN contour level, and inf in the JSON."""
    status, _, err = run(capsys, "stereo-precision", *[a.format(tmp=tmp_path) for a in argv])
    _one_line_error(status, err, *words)
    assert list(tmp_path.iterdir()) == []


def test_rounded_keeps_what_a_number_means_and_never_writes_minus_zero():
    from adjust.output.files import rounded
    assert rounded(-1.1368683772161603e-13, 4) == 0.0
    assert str(rounded(-1.1368683772161603e-13, 4)) == "0.0" and str(rounded(-0.0, 9)) == "0.0"
    assert rounded([2.1234567891234, -0.00004], 9) == [2.123456789, -4e-05]
    assert rounded([[-0.00004, 1.23456]], 4) == [[0.0, 1.2346]] and rounded(None, 4) is None
    assert isinstance(rounded(np.float64(2.5), 4), float)
