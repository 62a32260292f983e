"""Text that cannot break an output (adjust.problem.text): the readers refuse what no name may hold, and every
writer shows what it prints literally — Markdown, HTML, the terminal, KML — even from a file name."""

import json
import shutil
import subprocess
import sys
import xml.etree.ElementTree as ET

import pytest

import adjust
from adjust.problem.text import describe, refusal, unprintable, visible, xml_safe

HOSTILE = {"form feed": "\x0c", "escape": "\x1b[31m", "bell": "\x07", "null": "\x00", "right-to-left override":
           "\u202e", "C1 next line": "\x85", "line separator": "\u2028", "lone surrogate": "\ud800"}


def _port(repo_root, tmp_path, name="case.toml"):
    shutil.copy(repo_root / "examples/barcelona_port_lonlat.toml", tmp_path / name)
    return tmp_path / name


def test_the_rule_names_the_first_refused_character():
    assert unprintable("Sagrada Família") is None and unprintable("Torre Agbar — 144 m") is None
    assert unprintable("ab\x0cc") == (2, "\x0c")
    assert describe("\x0c") == "U+000C (form feed)" and describe("\u202e") == "U+202E (right-to-left override)"
    assert describe("\udc80") == "U+DC80 (a lone surrogate)"
    assert refusal("x\x1by").startswith("U+001B (escape) at character 2: a text holds printable characters only")
    for text in HOSTILE.values():
        assert unprintable("a" + text) is not None and unprintable(visible("a" + text)) is None
    assert visible("a\nb\x1b", keep="\n") == "a\nb\\x1b" and xml_safe("a\x0cb\tc") == "a\ufffdb\tc"


@pytest.mark.parametrize("kind", sorted(HOSTILE))
@pytest.mark.parametrize("field", ["title", "name", "id"])
def test_a_problem_text_with_a_control_character_is_refused_naming_the_field(kind, field):
    data = {"landmarks": [{"id": f"L{i}", "xy": [100.0 * i, 500.0 + 37.0 * i * i], "sigma": 1.0} for i in range(5)],
            "photos": [{"id": "p", "station": "s", "sigma": 1.0, "u": {f"L{i}": 100.0 * i for i in range(5)}}]}
    bad = f"B{HOSTILE[kind]}x"
    if field == "title":
        data["title"], where = bad, "title"
    elif field == "name":
        data["landmarks"][1]["name"], where = bad, r"landmarks\[1\].name"
    else:
        data["photos"][0]["id"], where = bad, r"photos\[0\].id"
    with pytest.raises(adjust.ProblemError, match=rf"{where}: U\+[0-9A-F]{{4}} .* at character 2: a text holds "
                                                  "printable characters only"):
        adjust.from_dict(data)


def test_the_command_line_refuses_a_json_name_with_a_lone_surrogate_in_one_line(repo_root, tmp_path):
    """A lone surrogate (legal in JSON's \\u escapes, in no text): exit 2, one line, no 'internal error'."""
    data = adjust.load(repo_root / "examples/barcelona_port.toml")
    problem = json.loads(json.dumps({"landmarks": [{"id": k, "xy": lm.xy.tolist(), "sigma": 3.0}
                                                   for k, lm in data.landmarks.items()],
                                     "photos": [{"id": "p", "station": "s", "sigma": 1.0,
                                                 "u": dict(zip(data.photos[0].landmarks, data.photos[0].u.tolist()))}]}))
    problem["landmarks"][0]["name"] = "\ud800"
    (tmp_path / "p.json").write_text(json.dumps(problem), encoding="ascii")
    run = subprocess.run([sys.executable, "-m", "adjust.cli", "solve", "p.json"], cwd=tmp_path, capture_output=True,
                         text=True)
    assert run.returncode == 2 and run.stdout == ""
    (line,) = run.stderr.splitlines()
    assert line.startswith("adjust: error: p.json: landmarks[0].name: U+D800 (a lone surrogate) at character 1")


def test_the_markdown_report_shows_names_as_text(repo_root, tmp_path):
    """A title and a landmark name written as HTML and Markdown: rendered (Python-Markdown, as mkdocs does), no
    element and no link comes of them, and the names read as given."""
    import markdown
    path = _port(repo_root, tmp_path)
    text = path.read_text(encoding="utf-8")
    title = 'Port <img src=x onerror="alert(1)"> *bold* [link](javascript:alert(2)) `code` a|b'
    name = '<script>alert(3)</script> & _x_'
    text = text.replace('title = "', f'title = {json.dumps(title)}\n# was: title = "', 1)
    text = text.replace('name = "', f'name = {json.dumps(name)}\n# was: name = "', 1)
    path.write_text(text, encoding="utf-8")
    solution = adjust.solve(adjust.load(path))
    assert solution.title == title
    page = markdown.markdown(solution.summary("markdown"), extensions=["tables"])
    root = ET.fromstring(f"<root>{page}</root>")
    tags = {e.tag for e in root.iter()}
    assert not tags & {"img", "script", "a", "code", "em", "strong"} - {"strong"}      # bold only for our keys
    assert not [e for e in root.iter("strong") if "bold" in (e.text or "")]
    words = "".join(root.itertext())
    assert title in words and name in words


def test_the_terminal_kml_and_figure_show_a_control_character_in_a_file_name(repo_root, tmp_path):
    """A file name may hold an ESC or a form feed (no problem text may): the report shows it escaped, the KML is
    well-formed XML, the stderr line escaped too."""
    path = _port(repo_root, tmp_path, "port\x1b[31m\x0c.toml")
    text = path.read_text(encoding="utf-8")
    path.write_text("\n".join(line for line in text.splitlines() if not line.startswith("title")), encoding="utf-8")
    run = subprocess.run([sys.executable, "-m", "adjust.cli", "solve", path.name, "--kml", "out.kml", "--plot",
                          "out.svg"], cwd=tmp_path, capture_output=True, text=True)
    assert run.returncode == 0, run.stderr
    assert "\x1b" not in run.stdout and "\x0c" not in run.stdout and "port\\x1b[31m\\x0c.toml" in run.stdout
    assert "\x1b" not in run.stderr
    ET.parse(tmp_path / "out.kml")
    ET.parse(tmp_path / "out.svg")
    bad = subprocess.run([sys.executable, "-m", "adjust.cli", "solve", "missing\x1b[2J.toml"], cwd=tmp_path,
                         capture_output=True, text=True)
    assert bad.returncode == 2 and "\x1b" not in bad.stderr and "missing\\x1b[2J.toml" in bad.stderr


def test_a_layer_name_with_a_control_character_is_refused_naming_the_feature():
    from adjust.serve.layers import read_layer
    text = json.dumps({"type": "FeatureCollection", "features": [
        {"type": "Feature", "properties": {"name": "ok"}, "geometry": {"type": "Point", "coordinates": [2.1, 41.4]}},
        {"type": "Feature", "properties": {"name": "a\x0cb"}, "geometry": {"type": "Point", "coordinates": [2.2, 41.4]}}]})
    with pytest.raises(adjust.ProblemError, match=r"l.geojson: features\[1\]: name: U\+000C \(form feed\)"):
        read_layer(text, "l.geojson")
    with pytest.raises(adjust.ProblemError, match=r"l.csv: line 3: name: U\+202E"):
        read_layer("name,lon,lat\nok,2.1,41.4\nx\u202ey,2.2,41.4\n", "l.csv")
