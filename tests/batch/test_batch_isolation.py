"""`adjust batch` isolates failures: a bad file gets <name>.error.json with its one-line message and exit class,
the others are all solved, and the run ends with one summary line and a status saying what failed."""

import json

import pytest

from adjust.batch import distributed
from adjust.cli import main

GOOD = "examples/barcelona_port.toml"


@pytest.fixture
def hostile(tmp_path, repo_root):
    base = (repo_root / GOOD).read_text()
    files = {
        "garbage.toml": "this is = = not toml\n",
        "nested.toml": "a = " + "[" * 100_000 + "]" * 100_000 + "\n",
        "sigma_huge.toml": base.replace("sigma = 3.0", "sigma = 1e308", 1),
        "all_collinear.toml": "\n".join(
            line if not line.startswith("xy = ") else f"xy = [{-3000 + 400 * i}.0, -1631.0]"
            for i, line in enumerate(base.splitlines())) + "\n",
        "good.toml": base,
    }
    for name, text in files.items():
        (tmp_path / name).write_text(text)
    return [tmp_path / name for name in files]


def _records(out):
    return {p.name: json.loads(p.read_text()) for p in sorted(out.iterdir())}


def test_one_bad_file_does_not_stop_the_others_in_process(capsys, tmp_path, hostile):
    """Was: exit 1 and no result for the valid file (--workers 0)."""
    out = tmp_path / "out"
    status = main(["batch", *map(str, hostile), "--out", str(out), "--workers", "0", "--no-progress"])
    err = capsys.readouterr().err
    records = _records(out)
    assert records["good.json"]["stations"]["mirador"]["xy"]
    assert records["garbage.error.json"]["status"] == 2 and "invalid TOML" in records["garbage.error.json"]["message"]
    assert records["nested.error.json"]["status"] == 2
    assert records["sigma_huge.error.json"]["status"] == 2 and "landmarks[0].sigma" in records[
        "sigma_huge.error.json"]["message"]
    assert records["all_collinear.error.json"]["status"] == 3
    assert status == 2                                   # some inputs could not be read
    assert err.count("\n") == 1 and "1 solved" in err and "3 unreadable" in err and "1 not solvable" in err


def test_an_internal_error_on_one_file_is_recorded_and_the_rest_solved(tmp_path, hostile, monkeypatch):
    real = distributed.load

    def load(path):
        if str(path).endswith("good.toml"):
            raise RuntimeError("a defect of this program")
        return real(path)

    monkeypatch.setattr(distributed, "load", load)
    out = tmp_path / "out"
    (tmp_path / "copy.toml").write_text(hostile[-1].read_text())
    summary = distributed.batch_files([hostile[-1], tmp_path / "copy.toml"], out)
    records = _records(out)
    record = records["good.error.json"]
    assert record.pop("made_by")["program"].startswith("adjust-engine ")
    assert record == {"source": str(hostile[-1]), "source_sha256": None, "status": 1, "error": "RuntimeError",
                      "message": "a defect of this program"}
    assert "copy.json" in records
    assert summary.status == 1 and summary.internal == 1 and "1 internal errors" in str(summary)


@pytest.mark.parametrize("name", ["a-file", "/dev/null"])
def test_the_output_folder_must_be_a_folder(capsys, tmp_path, repo_root, name):
    out = tmp_path / name if not name.startswith("/") else name
    if not name.startswith("/"):
        out.write_text("keep")
    status = main(["batch", str(repo_root / GOOD), "--out", str(out), "--workers", "0", "--no-progress"])
    err = capsys.readouterr().err
    assert status == 2 and err.count("\n") == 1 and "not a folder" in err
    if not name.startswith("/"):
        assert out.read_text() == "keep"
