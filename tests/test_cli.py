"""The command line: reports, JSON, exit statuses and one-line errors."""

import json
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

import reference as ref
from adjust.cli import main
from helpers import GOOD


def run(capsys, *argv):
    status = main(list(map(str, argv)))
    out, err = capsys.readouterr()
    return status, out, err


def test_solve_example_1_reproduces_the_article(capsys, tmp_path, repo_root):
    out_json = tmp_path / "out.json"
    status, out, err = run(capsys, "solve", repo_root / "examples/barcelona_port.toml", "--json", out_json)
    assert status == 0 and err == ""
    assert "mirador" in out and "-3932.109" in out
    doc = json.loads(out_json.read_text())
    station = doc["stations"]["mirador"]
    assert doc["converged"] is True and doc["redundancy"] == 0 and doc["sigma0_post"] is None
    assert station["cov_post"] is None
    xy, unit = ref.EXAMPLE1["station"]
    assert np.all(np.abs(np.array(station["xy"]) - xy) <= unit / 2)
    ellipse = station["ellipse"]
    assert abs(ellipse["angle_deg"] - ref.EXAMPLE1["angle_max_deg"][0]) <= 0.005
    assert set(doc["observations"][0]) >= {"photo", "landmark", "u", "residual", "redundancy_number"}
    assert doc["photos"]["photo1"]["parameters"]["principal_distance"]["value"] > 0


def test_closed_form_agrees_with_the_adjustment_to_1e_6(capsys, tmp_path, repo_root):
    docs = []
    for method in ("adjustment", "closed-form"):
        path = tmp_path / f"{method}.json"
        assert run(capsys, "solve", repo_root / "examples/barcelona_port.toml", "--method", method,
                   "--json", path)[0] == 0
        docs.append(json.loads(path.read_text())["stations"]["mirador"])
    a, c = docs
    assert np.allclose(a["xy"], c["xy"], rtol=1e-6, atol=0)
    assert np.allclose(a["cov"], c["cov"], rtol=1e-6, atol=0)


def test_to_dict_is_exactly_the_json_document(capsys, tmp_path, repo_root):
    import adjust
    path = tmp_path / "out.json"
    run(capsys, "solve", repo_root / "examples/barcelona_eixample.toml", "--json", path, "--quiet")
    solution = adjust.solve(adjust.load(repo_root / "examples/barcelona_eixample.toml"))
    assert json.loads(path.read_text()) == json.loads(json.dumps(solution.to_dict()))


@pytest.mark.parametrize("old, new, field", [
    ("E = 1100.0 }", "E = 1100.0, Z = 5.0 }", "photos[0].u.Z"),
    ("A = 100.0", 'A = "left"', "photos[0].u.A"),
    (", E = 1100.0 }", " }", "station 'S'"),
    ('xy = [300.0, 1100.0]\n', "", "landmarks[1]"),
])
def test_bad_input_exits_2_with_one_line(capsys, tmp_path, old, new, field):
    path = tmp_path / "bad.toml"
    path.write_text(GOOD.replace(old, new, 1))
    status, out, err = run(capsys, "solve", path)
    assert status == 2 and out == ""
    assert err.count("\n") == 1 and str(path) in err and field in err


def test_closed_form_on_six_landmarks_exits_2(capsys, tmp_path):
    text = GOOD.replace('[[photos]]', '[[landmarks]]\nid = "F"\nxy = [1500.0, -300.0]\nsigma = 3.0\n[[photos]]')
    text = text.replace("E = 1100.0 }", "E = 1100.0, F = 1300.0 }")
    path = tmp_path / "six.toml"
    path.write_text(text)
    status, _, err = run(capsys, "solve", path, "--method", "closed-form")
    assert status == 2 and "exactly five landmarks" in err


def test_collinear_landmarks_exit_3(capsys, tmp_path):
    lines = []
    for i, x in enumerate([0, 500, 1000, 1500, 2000]):
        lines.append(f'[[landmarks]]\nid = "P{i}"\nxy = [{x}.0, 1000.0]\nsigma = 1.0\n')
    lines.append('[[photos]]\nid = "p"\nstation = "S"\nsigma = 1.0\n'
                 'u = { P0 = 10.0, P1 = 250.0, P2 = 400.0, P3 = 505.0, P4 = 580.0 }\n')
    path = tmp_path / "aligned.toml"
    path.write_text("".join(lines))
    for method in ("adjustment", "closed-form"):
        status, out, err = run(capsys, "solve", path, "--method", method)
        assert status == 3, err
        assert err.count("\n") == 1 and "cannot solve" in err
        assert err.count(str(path)) == 1, err      # the file named once ("cannot solve F: F: …" before)


def test_failed_solve_leaves_an_existing_output_untouched(capsys, tmp_path):
    path = tmp_path / "bad.toml"
    path.write_text(GOOD.replace("A = 100.0", 'A = "x"'))
    out_json = tmp_path / "out.json"
    out_json.write_text("previous result")
    assert run(capsys, "solve", path, "--json", out_json)[0] == 2
    assert out_json.read_text() == "previous result"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["bad.toml", "out.json"]


def test_unwritable_output_exits_2(capsys, tmp_path, repo_root):
    status, _, err = run(capsys, "solve", repo_root / "examples/barcelona_port.toml",
                         "--json", tmp_path / "no" / "such" / "dir" / "out.json")
    assert status == 2 and "cannot write output" in err


def test_usage_errors_exit_2(capsys):
    status, _, err = run(capsys, "solve")
    assert status == 2 and err.startswith("adjust: error:")
    status, _, err = run(capsys, "solve", "x.toml", "--method", "guess")
    assert status == 2 and "invalid choice" in err


def test_installed_command_prints_no_traceback(tmp_path):
    path = tmp_path / "bad.toml"
    path.write_text("[[landmarks]]\nid = 3\n")
    script = Path(sys.executable).parent / "adjust"
    result = subprocess.run([str(script), "solve", str(path)], capture_output=True, text=True)
    assert result.returncode == 2
    assert "Traceback" not in result.stderr and result.stderr.count("\n") == 1


def test_output_file_gets_ordinary_permissions(capsys, tmp_path, repo_root):
    import os
    out_json = tmp_path / "out.json"
    run(capsys, "solve", repo_root / "examples/barcelona_port.toml", "--json", out_json, "--quiet")
    umask = os.umask(0)
    os.umask(umask)
    assert out_json.stat().st_mode & 0o777 == 0o666 & ~umask


@pytest.mark.parametrize("method, model, status", [("adjustment", "collinearity", 0),
                                                   ("closed-form", "collinearity", 3),
                                                   ("adjustment", "cross-ratio", 3)])
def test_two_landmarks_on_one_ray(capsys, tmp_path, repo_root, method, model, status):
    # D moved onto A's ray: legal for the collinearity model, not for cross-ratios
    text = (repo_root / "examples/barcelona_port.toml").read_text().replace("D = 757.0", "D = 66.0")
    path = tmp_path / "ray.toml"
    path.write_text(text)
    code, out, err = run(capsys, "solve", path, "--method", method, "--model", model, "--json", tmp_path / "o.json")
    assert code == status, err
    if status:
        assert "landmarks A and D have the same image coordinate" in err and err.count("\n") == 1
        assert not (tmp_path / "o.json").exists()
    else:
        assert json.loads((tmp_path / "o.json").read_text())["converged"]


def test_statistics_options_reach_the_json(capsys, tmp_path, repo_root):
    path = tmp_path / "out.json"
    status, _, err = run(capsys, "solve", repo_root / "examples/two_photos_one_station.toml", "--json", path,
                         "--alpha", "0.1", "--alpha0", "0.01", "--beta0", "0.9", "--confidence", "0.99", "--quiet")
    assert status == 0, err
    doc = json.loads(path.read_text())
    assert doc["global_test"]["alpha"] == 0.1 and doc["global_test"]["dof"] == 10
    assert doc["testing"]["alpha0"] == 0.01 and doc["testing"]["beta0"] == 0.9
    assert doc["stations"]["hill"]["ellipse_conf"]["confidence"] == 0.99
    assert doc["stations"]["hill"]["ellipse_conf_post"]["scale"] > doc["stations"]["hill"]["ellipse_conf"]["scale"]
    obs = doc["observations"][0]
    assert {"w", "studentized", "mdb", "flagged", "estimated_error", "sigma_residual", "mdb_shift"} <= set(obs)
    assert "warnings" in doc


@pytest.mark.parametrize("flag", [["--vce"], ["--robust", "huber"], ["--robust", "tukey"]])
def test_vce_and_robust_from_the_command_line(capsys, tmp_path, repo_root, flag):
    path = tmp_path / "out.json"
    status, out, err = run(capsys, "solve", repo_root / "examples/two_photos_one_station.toml", "--json", path, *flag)
    assert status == 0, err
    doc = json.loads(path.read_text())
    if flag[0] == "--vce":
        assert "variance_components" in doc and "Variance components" in out
    else:
        assert doc["robust"]["estimator"] == flag[1] and "weight" in doc["observations"][0]


def test_bad_probability_exits_2(capsys, repo_root):
    status, _, err = run(capsys, "solve", repo_root / "examples/barcelona_port.toml", "--confidence", "95")
    assert status == 2 and "confidence must be between 0 and 1" in err


def test_linear_solver_option_gives_the_same_station(repo_root, tmp_path):
    out = {}
    for solver in ("dense", "schur"):
        path = tmp_path / f"{solver}.json"
        assert main(["solve", str(repo_root / "examples/city_archive/city_archive.toml"), "--linear-solver", solver,
                     "--quiet", "--json", str(path)]) == 0
        out[solver] = json.loads(path.read_text())
    for sid, station in out["dense"]["stations"].items():
        other = out["schur"]["stations"][sid]
        assert np.allclose(station["xy"], other["xy"], rtol=0, atol=1e-6)
        assert np.allclose(station["cov"], other["cov"], rtol=1e-7)
    assert main(["solve", str(repo_root / "examples/barcelona_port.toml"), "--linear-solver", "qr"]) == 2


def test_solve_writes_the_map_residuals_geojson_and_kml(capsys, tmp_path, repo_root):
    outputs = {"--plot": tmp_path / "map.pdf", "--plot-residuals": tmp_path / "residuals.png",
               "--geojson": tmp_path / "out.geojson", "--kml": tmp_path / "out.kml"}
    argv = ["solve", repo_root / "examples/barcelona_port_lonlat.toml", "--quiet"]
    for option, path in outputs.items():
        argv += [option, path]
    status, out, err = run(capsys, *argv)
    # the real landmarks' honest σ (B: 100 m) leave the station poorly determined, which is said once
    assert status == 0 and out == "" and err.count("\n") == 1 and "poorly determined" in err
    assert outputs["--plot"].read_bytes().startswith(b"%PDF")
    assert outputs["--plot-residuals"].read_bytes().startswith(b"\x89PNG")
    assert json.loads(outputs["--geojson"].read_text())["type"] == "FeatureCollection"
    assert "<kml" in outputs["--kml"].read_text()
    assert sorted(p.name for p in tmp_path.iterdir()) == sorted(p.name for p in outputs.values())


def test_geojson_of_a_plane_problem_is_an_input_error(capsys, tmp_path, repo_root):
    status, _, err = run(capsys, "solve", repo_root / "examples/barcelona_port.toml", "--quiet",
                         "--json", tmp_path / "out.json", "--kml", tmp_path / "out.kml")
    assert status == 2 and err.count("\n") == 1 and "--kml" in err and "'crs'" in err and "lonlat" in err
    assert not list(tmp_path.iterdir())     # refused before solving: not even the JSON is written


def test_plot_to_an_unknown_format_is_an_input_error(capsys, tmp_path, repo_root):
    status, _, err = run(capsys, "solve", repo_root / "examples/barcelona_port.toml", "--quiet",
                         "--plot", tmp_path / "map.gif")
    assert status == 2 and ".png, .svg or .pdf" in err


@pytest.mark.parametrize("kind", ["json", "toml"])
def test_an_integer_of_5000_digits_is_an_input_error(tmp_path, capsys, kind):
    """Python refuses to convert more than 4300 digits (a ValueError inside the parser): exit 2, one line."""
    digits = "9" * 5000
    text = (f'{{"landmarks": [{{"id": "A", "xy": [{digits}, 1.0], "sigma": 1}}]}}' if kind == "json" else
            f'[[landmarks]]\nid = "A"\nxy = [{digits}, 1.0]\nsigma = 1.0\n')
    (tmp_path / f"p.{kind}").write_text(text)
    assert main(["solve", str(tmp_path / f"p.{kind}")]) == 2
    (line,) = capsys.readouterr().err.splitlines()
    assert line.startswith(f"adjust: error: {tmp_path / f'p.{kind}'}: a number beyond what a problem file can hold")


def test_a_negative_seed_is_a_usage_error(capsys, repo_root):
    assert main(["simulate", str(repo_root / "examples/barcelona_port.toml"), "--runs", "5", "--seed", "-1"]) == 2
    assert "--seed: expected a whole number ≥ 0, got -1" in capsys.readouterr().err


def test_a_closed_stdout_is_refused_before_any_work_and_quiet_runs(tmp_path, repo_root):
    example = str(repo_root / "examples/barcelona_port.toml")
    run = subprocess.run(f'"{sys.executable}" -m adjust.cli solve "{example}" --json out.json >&-', shell=True,
                         cwd=tmp_path, capture_output=True, text=True)
    assert run.returncode == 2 and "standard output is closed" in run.stderr and not (tmp_path / "out.json").exists()
    run = subprocess.run(f'"{sys.executable}" -m adjust.cli solve "{example}" --json out.json --quiet >&-', shell=True,
                         cwd=tmp_path, capture_output=True, text=True)
    assert run.returncode == 0 and (tmp_path / "out.json").is_file()


def test_a_reader_that_goes_away_stops_the_report_quietly(repo_root):
    """stdout a pipe closed before the report is written (| head): exit 141 and no traceback."""
    process = subprocess.Popen([sys.executable, "-m", "adjust.cli", "solve",
                                str(repo_root / "examples/city_archive/city_archive.toml"), "--format", "json"],
                               stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    process.stdout.close()
    _, err = process.communicate(timeout=300)
    assert process.returncode == 141 and b"Traceback" not in err and b"internal error" not in err


def test_a_dash_reads_the_problem_from_stdin_and_writes_one_output_to_stdout(tmp_path, repo_root):
    example = repo_root / "examples/barcelona_port.toml"
    expected = subprocess.run([sys.executable, "-m", "adjust", "solve", str(example), "--json", "f.json", "--quiet"],
                              cwd=tmp_path, capture_output=True, text=True, check=True)
    assert expected.stdout == ""
    from_file = json.loads((tmp_path / "f.json").read_text())
    run = subprocess.run([sys.executable, "-m", "adjust", "solve", "-", "--json", "-"], cwd=tmp_path,
                         input=example.read_text(), capture_output=True, text=True)
    assert run.returncode == 0, run.stderr
    piped = json.loads(run.stdout)                       # the JSON alone: no report around it
    assert piped["source"] == "<stdin>" and piped["stations"] == from_file["stations"]
    assert piped["source_sha256"] == from_file["source_sha256"]       # the same bytes, from a pipe or a file
    as_json = subprocess.run([sys.executable, "-m", "adjust", "solve", "-"], cwd=tmp_path,
                             input=json.dumps({"landmarks": [{"id": k, "xy": v["given"]} for k, v in
                                                             from_file["landmarks"].items()],
                                               "photos": [{"id": "p", "station": "s", "sigma": 1.0,
                                                           "u": {o["landmark"]: o["u"] for o in from_file["observations"]
                                                                 if o.get("axis", "u") == "u" and "u" in o}}]}),
                             capture_output=True, text=True)
    assert as_json.returncode == 0 and as_json.stdout.startswith("adjust — <stdin>"), as_json.stderr
    for args, words in ((["--json", "-", "--kml", "-"], "--json and --kml: only one output may be -"),
                        (["--plot", "-"], "--plot: a figure is no text for the standard output"),
                        (["--json", "/dev/stdout"], "/dev/stdout: --json output is a terminal or pipe")):
        bad = subprocess.run([sys.executable, "-m", "adjust", "solve", str(example), *args], cwd=tmp_path,
                             capture_output=True, text=True)
        assert bad.returncode == 2 and words in bad.stderr and bad.stdout == ""


def test_python_m_adjust_and_the_exit_statuses_in_help():
    run = subprocess.run([sys.executable, "-m", "adjust", "--help"], capture_output=True, text=True)
    assert run.returncode == 0 and "exit status:" in run.stdout
    for status in ("0 ", "1 ", "2 ", "3 ", "130", "141"):
        assert f"\n  {status}" in run.stdout


def test_a_long_solve_draws_its_iterations_on_a_terminal_and_only_there(repo_root):
    """The progress line: each Gauss-Newton step's cost and step size, after 2 s (a fake clock here), redrawn
    in place and ended with a newline; the solve's own iterations are what it shows."""
    import io

    import adjust
    from adjust.cli import IterationLine
    seen = []
    solution = adjust.solve(adjust.load(repo_root / "examples/two_photos_one_station.toml"),
                            progress=lambda *row: seen.append(row))
    assert [row[0] for row in seen] == list(range(1, solution.iterations + 1))
    assert seen[-1][1] == pytest.approx(solution.adjustment.weighted_sum_of_squares, rel=1e-9)
    ticks = iter([0.0, 1.0, 3.0, 4.0])
    stream = io.StringIO()
    line = IterationLine(stream, after=2.0, clock=lambda: next(ticks))
    line(1, 10.0, 5.0)              # at 1 s: too early to draw
    line(2, 2.5, 0.125)             # at 3 s
    line(3, 2.4, 0.001)
    line.close()
    assert stream.getvalue() == ("\radjust: iteration 2: cost 2.5, step 0.125 σ   "
                                 "\radjust: iteration 3: cost 2.4, step 0.001 σ   \n")
    quiet = subprocess.run([sys.executable, "-m", "adjust", "solve", str(repo_root / "examples/barcelona_port.toml")],
                           capture_output=True, text=True)      # stderr a pipe: no line
    assert "iteration" not in quiet.stderr


def test_a_format_beside_an_output_to_stdout_is_refused(tmp_path, repo_root):
    run = subprocess.run([sys.executable, "-m", "adjust", "solve", str(repo_root / "examples/barcelona_port.toml"),
                          "--json", "-", "--format", "markdown"], cwd=tmp_path, capture_output=True, text=True)
    assert run.returncode == 2 and run.stdout == ""
    assert "--format markdown: the standard output holds the --json output (-)" in run.stderr


@pytest.mark.parametrize("name, text", [("empty.toml", ""), ("comments.toml", "# nothing yet\n"), ("empty.json", "{}")])
def test_an_empty_problem_file_says_so(tmp_path, capsys, name, text):
    (tmp_path / name).write_text(text, encoding="utf-8")
    assert main(["solve", str(tmp_path / name)]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and f"{name}: holds no problem (an empty file, only comments, or {{}})" in err


@pytest.mark.parametrize("command", ["solve", "batch", "simulate", "design", "stereo-precision", "pick", "serve",
                                     "exif"])
def test_each_command_s_help_lists_the_exit_statuses(command, capsys):
    assert main([command, "--help"]) == 0
    out = capsys.readouterr().out
    assert "exit status:\n  0    done" in out and "  3    well-formed but not solvable" in out
