"""Every example file through every output option of `adjust solve` it supports: exit 0, valid JSON, the
files written; and the free-network (datum = "inner") examples from the command line equal adjust.solve."""

import json
from pathlib import Path

import numpy as np
import pytest

import adjust
from helpers import finite_json
from adjust.cli import main
from adjust.location.survey import in_plane

ROOT = Path(__file__).resolve().parents[1]
EXAMPLES = (sorted(ROOT.glob("examples/*.toml")) + sorted(ROOT.glob("examples/city_archive/*.toml"))
            + sorted(ROOT.glob("examples/nurnberg/*.toml")))


def _geographic(path):
    problem = adjust.load(path)
    return problem.georeference is not None


@pytest.mark.parametrize("path", EXAMPLES, ids=lambda p: p.name)
def test_every_output_option_of_an_example(capsys, tmp_path, path):
    """Was: --plot-residuals of the four survey examples raised ValueError (no photo to draw)."""
    out = {name: tmp_path / name for name in ("out.json", "map.png", "residuals.svg", "g.geojson", "g.kml")}
    mapped = in_plane(adjust.load(path))          # a levelling network has no map
    argv = ["solve", str(path), "--format", "markdown", "--json", str(out["out.json"]),
            "--plot-residuals", str(out["residuals.svg"])] + (["--plot", str(out["map.png"])] if mapped else [])
    if _geographic(path):
        argv += ["--geojson", str(out["g.geojson"]), "--kml", str(out["g.kml"])]
    status = main(argv)
    captured = capsys.readouterr()
    assert status == 0, captured.err
    assert "Traceback" not in captured.err and "internal error" not in captured.err
    document = json.loads(out["out.json"].read_text())
    assert finite_json(document) and document["converged"] is True
    for name in ("map.png",) * mapped + ("residuals.svg",) + (("g.geojson", "g.kml") if _geographic(path) else ()):
        assert out[name].stat().st_size > 0, name
    if _geographic(path):
        assert json.loads(out["g.geojson"].read_text())["type"] == "FeatureCollection"
    assert captured.out.startswith("#") or captured.out.startswith("**")   # the Markdown report


def test_a_levelling_network_asked_for_a_map_exits_2_before_writing_anything(capsys, tmp_path):
    out = tmp_path / "out.json"
    assert main(["solve", str(ROOT / "examples/levelling_ghilani_12_6.toml"), "--json", str(out),
                 "--plot", str(tmp_path / "map.png")]) == 2
    err = capsys.readouterr().err
    assert "--plot" in err and "levelling network" in err and len(err.strip().splitlines()) == 1
    assert not out.exists() and not (tmp_path / "map.png").exists()
    # the HTML report has no map section then, and the API says why
    solution = adjust.solve(adjust.load(ROOT / "examples/levelling_ghilani_12_6.toml"))
    assert "<h2>Map</h2>" not in solution.summary("html") and not solution.in_plane
    with pytest.raises(adjust.ProblemError, match="no map to draw"):
        solution.plot()


@pytest.mark.parametrize("path", [p for p in EXAMPLES if adjust.load(p).datum == "inner"], ids=lambda p: p.name)
def test_free_networks_solve_from_the_command_line_as_from_python(capsys, tmp_path, path):
    """Was: every datum = "inner" file failed from the CLI (gauss_newton() got an unexpected keyword 'backend')."""
    out = tmp_path / "out.json"
    assert main(["solve", str(path), "--quiet", "--json", str(out)]) == 0, capsys.readouterr().err
    document = json.loads(out.read_text())
    solution = adjust.solve(adjust.load(path))
    assert document == json.loads(json.dumps(solution.to_dict()))
    for sid, station in solution.stations.items():
        assert np.array_equal(document["stations"][sid]["xy"], station.xy)


def test_there_is_a_free_network_example():
    assert any(adjust.load(p).datum == "inner" for p in EXAMPLES)


@pytest.mark.parametrize("argv, words", [
    (["examples/barcelona_port_gnss.toml", "--method", "closed-form"], ["survey observations", "'adjustment'"]),
    (["examples/barcelona_port.toml", "--method", "closed-form", "--backend", "ceres"], ["backend"]),
    (["examples/barcelona_port.toml", "--method", "closed-form", "--linear-solver", "schur"], ["linear_solver"]),
])
def test_the_closed_form_refuses_what_it_would_drop(capsys, argv, words):
    """Was: the GNSS fix and --backend were silently ignored by the closed form (exit 0)."""
    status = main(["solve", str(ROOT / argv[0]), *argv[1:], "--quiet"])
    err = capsys.readouterr().err
    assert status == 2 and err.count("\n") == 1
    for word in words:
        assert word in err


@pytest.mark.parametrize("path", EXAMPLES, ids=lambda p: p.name)
def test_every_format_and_method_of_an_example(capsys, path):
    """The text and JSON reports, and the closed form: solved, or refused in one line (exit 2) when the
    problem is not one projective photo of five landmarks."""
    for fmt in ("text", "json"):
        assert main(["solve", str(path), "--format", fmt]) == 0
        out = capsys.readouterr().out
        if fmt == "json":
            assert finite_json(json.loads(out))
        else:
            assert out.startswith("adjust — ")
    status = main(["solve", str(path), "--method", "closed-form", "--quiet"])
    err = capsys.readouterr().err
    problem = adjust.load(path)
    takes = (len(problem.photos) == 1 and problem.photos[0].camera == "projective"
             and len(problem.photos[0].landmarks) == 5 and not problem.survey)
    assert status == (0 if takes else 2), err
    if status:
        assert err.count("\n") == 1 and ("closed" in err or "method='adjustment'" in err)


def test_residual_plot_of_the_cross_ratio_model(capsys, tmp_path):
    """Found by tests/test_properties.py: --model cross-ratio --plot-residuals was a KeyError ('points')."""
    out = tmp_path / "r.png"
    status = main(["solve", str(ROOT / "examples/barcelona_port.toml"), "--model", "cross-ratio", "--quiet",
                   "--plot-residuals", str(out)])
    assert status == 0, capsys.readouterr().err
    assert out.stat().st_size > 0


@pytest.mark.parametrize("option", ["--alpha", "--alpha0"])
def test_a_tiny_significance_level_gives_finite_critical_values(capsys, tmp_path, option):
    """Found by tests/test_properties.py: --alpha0 1.4e-45 wrote inf (1 − α0/2 rounds to 1; now isf(α0/2))."""
    out = tmp_path / "out.json"
    status = main(["solve", str(ROOT / "examples/design_candidates.toml"), option, "1.4e-45", "--quiet",
                   "--json", str(out)])
    assert status == 0, capsys.readouterr().err
    assert finite_json(json.loads(out.read_text()))
