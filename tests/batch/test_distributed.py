"""adjust batch on Dask: results equal a sequential run byte for byte; a killed run resumes.

One local cluster of two worker processes is shared by the module (≈ 3 s to start).  Every result records the
date of its run (``made_by``); SOURCE_DATE_EPOCH fixes it (tests/conftest.py), as a user comparing runs byte
for byte would set it.
"""

import io
import json
import os
import signal
import subprocess
import sys
import time

import pytest

import adjust
from adjust.batch.many import solve_many
from adjust.cli import main
from adjust.batch.distributed import ProgressBar, batch_files, cluster, output_names
from adjust.output.files import write_json
from helpers import need, write_port_copies

dask = need("dask")


def _sequential(paths):
    """The JSON text of each file's result, from a plain loop of solve_many over one file at a time."""
    return {os.path.basename(p): json.dumps(solve_many([adjust.load(p)])[0].to_dict(), indent=2,
                                            ensure_ascii=False) + "\n" for p in paths}


def _outputs(folder):
    return {p.name: p.read_text() for p in sorted(folder.iterdir())}


@pytest.fixture(scope="module")
def client():
    with cluster(workers=2) as c:
        yield c


def test_output_names_are_stems_and_colliding_stems_get_a_hash(tmp_path):
    names = output_names(["a/x.toml", "b/x.json", "c/y.toml"])
    assert names[2] == "y" and names[0].startswith("x-") and names[1].startswith("x-") and names[0] != names[1]
    assert output_names(["a/x.toml", "b/x.json"]) == names[:2]      # the same rule on a rerun


def test_two_workers_equal_one_process_equal_a_loop(repo_root, tmp_path, client):
    paths = write_port_copies(tmp_path / "in", 120)
    local = batch_files(paths, tmp_path / "local", files_per_task=50)
    distributed = batch_files(paths, tmp_path / "dask", client=client, files_per_task=7)
    assert local.status == distributed.status == 0 and local.solved == distributed.solved == 120
    expected = {f"p{i:04d}.json": text for i, text in enumerate(_sequential(paths).values())}
    assert _outputs(tmp_path / "local") == _outputs(tmp_path / "dask") == expected


def test_bad_and_unsolvable_inputs_get_error_records_and_the_exit_status(repo_root, tmp_path, capsys):
    paths = write_port_copies(tmp_path / "in", 3)
    (tmp_path / "in" / "bad.json").write_text('{"landmarks": 3}')
    aligned = {"landmarks": [{"id": f"L{i}", "xy": [float(x), 1000.0 + 0.5 * x], "sigma": 1.0}
                             for i, x in enumerate((-900, -400, 100, 700, 1500))],
               "photos": [{"id": "p", "station": "S", "sigma": 1.0,
                           "u": {f"L{i}": float(v) for i, v in enumerate((-300, -120, 10, 150, 320))}}],
               "stations": [{"id": "S", "xy0": [0.0, 0.0]}]}
    (tmp_path / "in" / "aligned.json").write_text(json.dumps(aligned))
    out = tmp_path / "out"
    status = main(["batch", *paths, str(tmp_path / "in" / "aligned.json"), "--out", str(out), "--workers", "0"])
    assert status == 3                                              # all read, one not solvable
    record = json.loads((out / "aligned.error.json").read_text())
    assert record["status"] == 3 and issubclass(getattr(adjust.errors, record["error"]), adjust.SolveError)
    assert record["source_sha256"] == adjust.load(tmp_path / "in" / "aligned.json").source_sha256
    assert record["made_by"]["program"].startswith("adjust-engine ") and record["made_by"]["backend"] is None
    assert main(["batch", *paths, str(tmp_path / "in" / "bad.json"), "--out", str(out), "--workers", "0"]) == 2
    unreadable = json.loads((out / "bad.error.json").read_text())
    assert unreadable["status"] == 2 and unreadable["source_sha256"] is None and unreadable["made_by"]
    err = capsys.readouterr().err
    assert "3 done before" in err and "Traceback" not in err
    # an input fixed since: its error record goes when it solves
    (tmp_path / "in" / "bad.json").write_text((tmp_path / "in" / "p0000.json").read_text())
    assert main(["batch", str(tmp_path / "in" / "bad.json"), "--out", str(out), "--workers", "0"]) == 0
    assert (out / "bad.json").exists() and not (out / "bad.error.json").exists()


def test_a_killed_run_leaves_whole_files_and_a_rerun_finishes_only_the_rest(repo_root, tmp_path):
    paths = write_port_copies(tmp_path / "in", 600)
    out = tmp_path / "out"
    (out).mkdir()
    write_json(out / "stale.json", {})                          # a stale temporary of an earlier crash:
    os.replace(out / "stale.json", out / ".p0005.json.abc123.tmp")
    command = [sys.executable, "-m", "adjust.cli", "batch", *paths, "--out", str(out), "--workers", "2",
               "--files-per-task", "10", "--no-progress"]
    # cwd: not the source tree, whose bare adjust/ folder would shadow the installed package
    run = subprocess.Popen(command, start_new_session=True, stderr=subprocess.PIPE, cwd=tmp_path)
    deadline = time.monotonic() + 120
    while len(list(out.glob("p*.json"))) < 100 and time.monotonic() < deadline and run.poll() is None:
        time.sleep(0.05)
    assert run.poll() is None, run.stderr.read().decode()
    os.killpg(run.pid, signal.SIGKILL)                          # the command and its workers, mid-write
    run.wait()
    finished = {p.name: (p.stat().st_ino, p.stat().st_mtime_ns) for p in out.glob("p*.json")}
    assert 100 <= len(finished) < 600, "the run was not killed midway"
    for name in finished:
        json.loads((out / name).read_text())                    # whole files only
    rerun = subprocess.run(command, stderr=subprocess.PIPE, text=True, timeout=300, cwd=tmp_path)
    assert rerun.returncode == 0, rerun.stderr
    assert f"{len(finished)} done before" in rerun.stderr
    assert not list(out.glob(".*.tmp"))                         # temporaries removed
    for name, stamp in finished.items():                       # finished files not rewritten
        assert ((out / name).stat().st_ino, (out / name).stat().st_mtime_ns) == stamp
    assert _outputs(out) == _sequential(paths)


def test_design_and_simulate_on_a_scheduler_equal_the_local_run(repo_root, tmp_path, client, capsys):
    address = client.scheduler.address
    design = str(repo_root / "examples/design_candidates.toml")
    assert main(["design", design, "--choose", "5", "--top", "50", "--json", str(tmp_path / "d1.json")]) == 0
    assert main(["design", design, "--choose", "5", "--top", "50", "--json", str(tmp_path / "d2.json"),
                 "--scheduler", address]) == 0
    assert (tmp_path / "d1.json").read_text() == (tmp_path / "d2.json").read_text()
    port = str(repo_root / "examples/barcelona_port.toml")
    assert main(["simulate", port, "--runs", "4500", "--json", str(tmp_path / "s1.json")]) == 0
    assert main(["simulate", port, "--runs", "4500", "--json", str(tmp_path / "s2.json"), "--scheduler",
                 address]) == 0
    assert (tmp_path / "s1.json").read_text() == (tmp_path / "s2.json").read_text()
    with dask.config.set({"distributed.comm.timeouts.connect": "1s"}):
        assert main(["simulate", port, "--runs", "20", "--scheduler", "tcp://127.0.0.1:1"]) == 2
    assert "cannot reach the Dask scheduler" in capsys.readouterr().err


def test_the_progress_bar_counts_files():
    stream = io.StringIO()
    bar = ProgressBar(stream, width=10)
    bar(0, 4)
    bar(4, 4)
    assert stream.getvalue() == "\r[..........] 0/4 files\r[##########] 4/4 files\n"
    stream = io.StringIO()
    ProgressBar(stream, width=4, unit="runs")(2, 4)
    assert stream.getvalue() == "\r[##..] 2/4 runs"


def test_an_input_where_its_result_would_go_is_refused_and_done_before_is_the_record(tmp_path, capsys):
    """``adjust batch DIR/a.json b.json --out DIR`` counted a.json "done before" (its result's file name existed:
    it was the input) and never solved it. Now that is refused before any work; and a result counts as done only
    if it records the input's bytes (``source_sha256``): a foreign file or a changed input is solved again."""
    a, b = write_port_copies(tmp_path / "in", 2)
    out = tmp_path / "in"
    assert main(["batch", a, b, "--out", str(out), "--workers", "0", "--no-progress"]) == 2
    err = capsys.readouterr().err
    assert f"{a}: the input lies where its result would be written" in err and "nothing written" in err
    assert sorted(p.name for p in out.iterdir()) == ["p0000.json", "p0001.json"]
    results = tmp_path / "results"
    results.mkdir()
    (results / "p0000.json").write_text("{}")                   # not a result of this input
    assert main(["batch", a, b, "--out", str(results), "--workers", "0", "--no-progress"]) == 0
    assert "2 files: 2 solved, 0 done before" in capsys.readouterr().err
    first = json.loads((results / "p0000.json").read_text())
    assert first["source_sha256"] == adjust.load(a).source_sha256
    assert main(["batch", a, b, "--out", str(results), "--workers", "0", "--no-progress"]) == 0
    assert "2 done before" in capsys.readouterr().err
    data = json.loads(open(b).read())
    data["landmarks"][0]["sigma"] = 7.0                          # the input changed since its result
    with open(b, "w") as handle:
        json.dump(data, handle)
    assert main(["batch", a, b, "--out", str(results), "--workers", "0", "--no-progress"]) == 0
    assert "1 done before" in capsys.readouterr().err
    assert json.loads((results / "p0001.json").read_text())["source_sha256"] == adjust.load(b).source_sha256


def test_a_copy_of_an_input_elsewhere_is_no_input_done_before(tmp_path, capsys):
    """The same bytes at another path: its result (a different source) is solved again, not counted done."""
    (a,) = write_port_copies(tmp_path / "in", 1)
    results = tmp_path / "results"
    assert main(["batch", a, "--out", str(results), "--workers", "0", "--no-progress"]) == 0
    capsys.readouterr()
    (tmp_path / "other").mkdir()
    copy = tmp_path / "other" / os.path.basename(a)
    copy.write_bytes(open(a, "rb").read())
    assert main(["batch", str(copy), "--out", str(results), "--workers", "0", "--no-progress"]) == 0
    assert "1 solved, 0 done before" in capsys.readouterr().err
    assert json.loads((results / os.path.basename(a)).read_text())["source"] == str(copy)
