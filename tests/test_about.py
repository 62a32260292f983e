"""adjust.about: the program's version and extras, and the ``made_by`` record (program, version, date, backend,
linear solver) with the input's SHA-256 in every output: the JSON of each command, the reports, the GIS files and
the figures' metadata."""

import hashlib
import json
import re

import pytest
from PIL import Image

import adjust
from adjust.about import VERSION, made_by, made_by_text, run_date
from adjust.cli import main

DATE = re.compile(r"^\d{4}-\d\d-\d\dT\d\d:\d\d:\d\dZ$")


def test_the_date_is_now_in_utc_or_source_date_epoch(monkeypatch):
    from datetime import datetime, timezone
    monkeypatch.delenv("SOURCE_DATE_EPOCH", raising=False)
    before = datetime.now(timezone.utc).replace(microsecond=0)
    date = run_date()
    after = datetime.now(timezone.utc)
    assert DATE.match(date)
    assert before <= datetime.strptime(date, "%Y-%m-%dT%H:%M:%SZ").replace(tzinfo=timezone.utc) <= after
    monkeypatch.setenv("SOURCE_DATE_EPOCH", "1766448000")          # the reproducible-builds convention
    assert run_date() == "2025-12-23T00:00:00Z"
    for ignored in ("not a number", "-5", "999999999999"):     # ignored, as a build tool ignores it (the last
        monkeypatch.setenv("SOURCE_DATE_EPOCH", ignored)      # is the year 33658: once an internal error)
        assert DATE.match(run_date()) and run_date() != "2025-12-23T00:00:00Z"


def test_the_record_and_its_line():
    record = made_by({"backend": "gauss-newton", "linear_solver": "dense"}, "2026-12-23T10:00:00Z")
    assert record == {"program": f"adjust-engine {VERSION}", "date": "2026-12-23T10:00:00Z",
                      "backend": "gauss-newton", "linear_solver": "dense"}
    assert made_by_text(record, "ab12") == (f"adjust-engine {VERSION}, 2026-12-23T10:00:00Z (gauss-newton; "
                                            "statistics from the dense normal equations); input SHA-256 ab12")
    ceres = made_by({"backend": "ceres (SPARSE_SCHUR)", "linear_solver": "dense"}, "2026-12-23T10:00:00Z")
    assert "(ceres (SPARSE_SCHUR); statistics from the dense normal equations)" in made_by_text(ceres)
    closed = made_by({"backend": "closed form", "linear_solver": None}, "2026-12-23T10:00:00Z")
    assert made_by_text(closed).endswith("(closed form)")


@pytest.fixture
def port(repo_root):
    path = repo_root / "examples/barcelona_port_utm.toml"
    return path, hashlib.sha256(path.read_bytes()).hexdigest()


def _recorded(record, date_after=None):
    assert record["program"] == f"adjust-engine {VERSION}" and DATE.match(record["date"])
    return record["backend"], record["linear_solver"]


def test_every_output_of_solve_carries_it(port, tmp_path):
    path, sha = port
    outputs = {name: tmp_path / name for name in ("a.json", "a.geojson", "a.kml", "a.png", "a.svg", "a.pdf")}
    assert main(["solve", str(path), "--json", str(outputs["a.json"]), "--geojson", str(outputs["a.geojson"]),
                 "--kml", str(outputs["a.kml"]), "--plot", str(outputs["a.png"]),
                 "--plot-residuals", str(outputs["a.svg"]), "-q"]) == 0
    document = json.loads(outputs["a.json"].read_text())
    assert document["source_sha256"] == sha
    assert _recorded(document["made_by"]) == ("gauss-newton", "dense")
    line = made_by_text(document["made_by"], sha)
    geojson = json.loads(outputs["a.geojson"].read_text())
    assert geojson["made_by"] == document["made_by"] and geojson["source_sha256"] == sha
    kml = outputs["a.kml"].read_text()
    assert f"<description>made by {line}</description>" in kml
    assert f'<Data name="source_sha256"><value>{sha}</value></Data>' in kml
    assert Image.open(outputs["a.png"]).text["Description"] == line
    assert f"<dc:description>{line}</dc:description>" in outputs["a.svg"].read_text()
    assert main(["solve", str(path), "--plot-residuals", str(outputs["a.pdf"]), "-q"]) == 0
    assert b"input SHA-256 " + sha.encode() in outputs["a.pdf"].read_bytes()


@pytest.mark.parametrize("fmt", ["text", "markdown", "html"])
def test_every_report_names_the_program_the_date_the_solver_and_the_input(port, capsys, fmt):
    path, sha = port
    assert main(["solve", str(path), "--format", fmt]) == 0
    report = capsys.readouterr().out
    assert re.search(rf"made by.{{0,40}}adjust-engine {re.escape(VERSION)}, \d{{4}}-\d\d-\d\dT[\d:]{{8}}Z "
                     rf"\(gauss-newton; statistics from the dense normal equations\); input SHA-256 {sha}", report)


@pytest.mark.parametrize("linear_solver", ["dense", "schur", "sparse"])
def test_the_linear_solver_named_is_the_one_that_ran(repo_root, linear_solver):
    problem = adjust.load(repo_root / "examples/barcelona_port.toml")
    solution = adjust.solve(problem, linear_solver=linear_solver)
    assert solution.made_by["linear_solver"] == linear_solver
    assert type(solution.adjustment.normal_equations).kind == linear_solver
    # "auto" is resolved: a problem this small takes the dense normal equations
    assert adjust.solve(problem).to_dict()["made_by"]["linear_solver"] == "dense"
    closed = adjust.solve(problem, method="closed-form").to_dict()["made_by"]
    assert _recorded(closed) == ("closed form", None)


def test_batch_simulate_design_and_stereo_carry_it(repo_root, tmp_path, capsys):
    port = repo_root / "examples/barcelona_port.toml"
    sha = hashlib.sha256(port.read_bytes()).hexdigest()
    assert main(["batch", str(port), str(repo_root / "examples/two_photos_one_station.toml"), "--out",
                 str(tmp_path / "batch"), "--workers", "0", "--no-progress"]) == 0
    stacked = json.loads((tmp_path / "batch" / "barcelona_port.json").read_text())
    single = json.loads((tmp_path / "batch" / "two_photos_one_station.json").read_text())
    assert stacked["source_sha256"] == sha
    assert _recorded(stacked["made_by"])[0].startswith("stacked gauss-newton (")
    assert _recorded(single["made_by"]) == ("gauss-newton", "dense")     # the single path's own record
    assert main(["simulate", str(port), "--runs", "50", "--json", str(tmp_path / "s.json")]) == 0
    simulated = json.loads((tmp_path / "s.json").read_text())
    assert simulated["source_sha256"] == sha and _recorded(simulated["made_by"])
    assert f"made by {made_by_text(simulated['made_by'], sha)}" in capsys.readouterr().out
    design = repo_root / "examples/design_candidates.toml"
    assert main(["design", str(design), "--choose", "5", "--top", "1", "--json", str(tmp_path / "d.json")]) == 0
    ranked = json.loads((tmp_path / "d.json").read_text())
    assert ranked["source_sha256"] == hashlib.sha256(design.read_bytes()).hexdigest() and _recorded(ranked["made_by"])
    assert "made by adjust-engine" in capsys.readouterr().out
    assert main(["stereo-precision", "--focal-mm", "153", "--photo-scales", "5000", "--json",
                 str(tmp_path / "p.json")]) == 0
    assert _recorded(json.loads((tmp_path / "p.json").read_text())["made_by"])[1] is None
    assert "made by adjust-engine" in capsys.readouterr().out
