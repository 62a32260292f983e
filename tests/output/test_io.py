"""Atomic output."""

import json

import pytest

from adjust.output.files import write_atomic, write_json


def test_write_replaces_the_file_whole(tmp_path):
    path = tmp_path / "out.json"
    path.write_text("old")
    write_json(path, {"a": 1})
    assert json.loads(path.read_text()) == {"a": 1}
    assert [p.name for p in tmp_path.iterdir()] == ["out.json"]


def test_failure_while_writing_keeps_the_old_file_and_no_temporary(tmp_path):
    path = tmp_path / "out.json"
    path.write_text("old")
    with pytest.raises(ValueError):
        write_json(path, {"x": float("nan")})     # refused before anything is written
    with pytest.raises(TypeError):
        write_atomic(path, object())              # fails inside the temporary file
    assert path.read_text() == "old"
    assert [p.name for p in tmp_path.iterdir()] == ["out.json"]
