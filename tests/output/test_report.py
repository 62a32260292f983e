"""The report (adjust.output.report): its sections, the text and Markdown layouts, the notebook HTML."""

import json
import xml.etree.ElementTree as ElementTree
from pathlib import Path

import pytest

import adjust
from adjust.cli import main


ROOT = Path(__file__).resolve().parents[2]


@pytest.fixture(scope="module")
def grossmann():
    return adjust.solve(adjust.load(ROOT / "examples/directions_grossmann.toml"))


def table_rows(text, title):
    """The cells of the table under ``title`` in the text report (header first), split on runs of blanks."""
    lines = text.splitlines()
    start = next(i for i, line in enumerate(lines) if line.startswith(title))
    rows = []
    for line in lines[start + 1:]:
        if not line.strip():
            break
        rows.append(line)
    return rows


def test_survey_only_says_its_model_and_has_no_photo_section(grossmann):
    text = grossmann.summary()
    assert "model         survey observations: direction (models.survey)" in text
    assert "collinearity" not in text and "\nPhotos" not in text
    assert "collinearity" not in repr(grossmann) and "\n" not in repr(grossmann)


def test_angle_residuals_are_in_cc_to_a_tenth(grossmann):
    rows = table_rows(grossmann.summary(), "Observations")
    header = rows[0].split()
    by_points = {row.split()[1]: row.split() for row in rows[1:] if row.split()[0] == "direction"}
    json_rows = [o for o in grossmann.to_dict()["observations"] if o["kind"] == "direction"]
    assert len(by_points) == len(json_rows) == 14
    for obs in json_rows:
        cells = by_points["→".join(obs["points"])]
        assert cells[header.index("unit")] == "gon" and cells[header.index("unit") + 1] == "(cc)"
        shift = 1      # "gon (cc)" is two words: the cells after it are one further
        # 1 cc = 1e-4 gon; printed to 0.1 cc, so within 0.05 cc of the JSON's (declared-unit) value
        assert abs(float(cells[header.index("v") + shift]) - obs["residual"] * 1e4) <= 0.05 + 1e-9
        assert abs(float(cells[header.index("σ") + shift]) - obs["sigma"] * 1e4) <= 0.05 + 1e-9
    # the old 4-decimal gon column showed 0.0026 gon for what is 25.7 cc
    assert any(abs(o["residual"] * 1e4 - 25.7) < 0.05 for o in json_rows)


def test_arc_seconds_for_degrees(repo_root):
    solution = adjust.solve(adjust.load(repo_root / "examples/resection_ghilani_15_5.toml"))
    rows = table_rows(solution.summary(), "Observations")
    angle = next(o for o in solution.to_dict()["observations"] if o["kind"] == "angle")
    cells = next(r.split() for r in rows if r.split()[1] == "→".join(angle["points"]))
    assert cells[3:5] == ["deg", "(″)"]
    assert abs(float(cells[6]) - angle["residual"] * 3600) <= 0.05 + 1e-9


def test_text_columns_line_up(repo_root):
    text = adjust.solve(adjust.load(repo_root / "examples/trilateration_ghilani_14_5.toml")).summary()
    rows = table_rows(text, "Observations")
    table = [r for r in rows if r.startswith("  ") and not r.startswith("  v =") and not r.startswith("  flag")]
    end_of_mdb = table[0].index("MDB") + 3       # right-aligned: every MDB cell ends where its header does
    for row in table[1:]:
        assert row[end_of_mdb - 1] != " " and row[end_of_mdb:end_of_mdb + 1] in ("", " "), row


def test_markdown_tables_are_well_formed(repo_root):
    solution = adjust.solve(adjust.load(repo_root / "examples/two_photos_one_station.toml"))
    text = solution.summary("markdown")
    assert text.startswith("# adjust — ") and "\n## Observations\n" in text and "\n## Stations [m]\n" in text
    table = []
    for line in text.splitlines() + [""]:
        if line.startswith("|"):
            table.append(line.replace("\\|", "¦"))     # an escaped pipe is not a cell border
            continue
        if table:
            widths = {row.count("|") for row in table}
            assert len(widths) == 1, table            # every row has its header's number of cells
            assert set(table[1]) <= set("|:-")        # the alignment row
            table = []
    assert "critical \\|w\\|" in text
    station = solution.stations["hill"]
    assert f"| hill | {station.xy[0]:.3f} | {station.xy[1]:.3f} |" in text


def test_bad_format_is_refused(grossmann):
    with pytest.raises(ValueError, match="format"):
        grossmann.summary("pdf")


def test_html_summary_escapes_and_parses(repo_root):
    data = adjust.problem.file.tomllib.loads((repo_root / "examples/barcelona_port.toml").read_text())
    data["title"] = "<script>alert(1)</script> & port"
    solution = adjust.solve(adjust.from_dict(data, source="port"))
    page = solution._repr_html_()
    assert "<script>" not in page and "&lt;script&gt;" in page
    root = ElementTree.fromstring(page)           # well-formed: every tag closed, text escaped
    cells = [td.text for td in root.iter("td")]
    assert "mirador" in cells and f"{solution.stations['mirador'].xy[0]:.3f}" in cells
    assert "global test" in cells


@pytest.mark.parametrize("fmt", ["json", "markdown", "text"])
def test_format_chooses_what_is_printed(capsys, tmp_path, repo_root, fmt):
    path = repo_root / "examples/directions_grossmann.toml"
    out_json = tmp_path / "out.json"
    assert main(["solve", str(path), "--format", fmt, "--json", str(out_json)]) == 0
    out = capsys.readouterr().out
    solution = adjust.solve(adjust.load(path))
    if fmt == "json":
        assert out == out_json.read_text() and json.loads(out)["redundancy"] == 8
    else:
        assert out == solution.summary(fmt)


def test_the_report_names_the_landmarks_and_the_station():
    solution = adjust.solve(adjust.load(ROOT / "examples/barcelona_port.toml"))
    text, markdown = solution.summary(), solution.summary("markdown")
    rows = table_rows(text, "Landmarks [m]")
    assert rows[0].split()[-1] == "name"
    for lid, landmark in solution.problem.landmarks.items():
        assert next(r for r in rows if r.split()[0] == lid).endswith(landmark.name)
        assert f"| {landmark.name} |" in markdown
    assert "mirador    Mirador de l'Alcalde (Montjuïc)" in text
    unnamed = adjust.solve(adjust.load(ROOT / "examples/directions_grossmann.toml")).summary()
    assert "name" not in table_rows(unnamed, "Landmarks [m]")[0].split()
