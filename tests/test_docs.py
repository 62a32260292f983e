"""The documentation site (docs/, mkdocs.yml): the tutorial runs, the generated pages are current, links resolve.

* The tutorial's ```sh blocks are run as written (from a copy of the repository's
  examples/), and each ```text block that follows one must appear, line by line and
  in order, in what the commands printed.
* docs/cli.md is what docs/gen_cli.py generates from the parser.
* examples/make_figures.py writes every figure the gallery shows.
* Every relative link of docs/*.md and README.md points to a file that exists, and
  every anchor to a heading of that page (GitHub's anchors, as the site makes them).
* ``mkdocs build --strict`` succeeds (skipped when mkdocs is not installed).
"""

import importlib.util
import os
import re
import shutil
import subprocess
import sys
from pathlib import Path

import pytest
from helpers import need

ROOT = Path(__file__).resolve().parent.parent
DOCS = ROOT / "docs"
FENCE = re.compile(r"^```(\w*)[^\n]*\n(.*?)^```\s*$", re.DOTALL | re.MULTILINE)
#: the install block of the tutorial: not run here (the test runs inside an installed environment);
#: .ci/run installs the same way on a clean clone
INSTALL = "python3 -m venv .venv\n. .venv/bin/activate\npip install .\n"


def _script(path, name):
    spec = importlib.util.spec_from_file_location(name, path)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


HOOKS = _script(DOCS / "hooks.py", "docs_hooks")


def _blocks(text):
    """(language, body) of each fenced block, in order."""
    return [(m.group(1), m.group(2)) for m in FENCE.finditer(text)]


def _tutorial_steps():
    """(commands, expected lines) of each ```sh block of the tutorial after the install block."""
    blocks = _blocks((DOCS / "tutorial.md").read_text(encoding="utf-8"))
    steps = []
    for i, (language, body) in enumerate(blocks):
        if language != "sh":
            continue
        following = blocks[i + 1] if i + 1 < len(blocks) else None
        expected = following[1].splitlines() if following and following[0] == "text" else []
        steps.append((body, [line.strip() for line in expected if line.strip()]))
    return steps


def _in_order(expected, printed):
    """The first expected line not found, in order, among the printed lines (None: all found)."""
    lines = iter(line.strip() for line in printed.splitlines())
    for want in expected:
        if not any(line == want for line in lines):
            return want
    return None


def test_the_tutorial_starts_with_the_install_and_quotes_output():
    steps = _tutorial_steps()
    assert steps[0][0] == INSTALL
    assert ". .venv/bin/activate && pip install '.[test]'" in (ROOT / ".ci" / "run").read_text()
    assert len(steps) >= 5 and sum(bool(expected) for _, expected in steps[1:]) >= 4


def test_in_order_finds_missing_and_misordered_lines():
    assert _in_order(["a", "c"], "a\n b \nc\n") is None
    assert _in_order(["c", "a"], "a\nb\nc\n") == "a"
    assert _in_order(["d"], "a\nb\n") == "d"


@pytest.fixture(scope="module")
def tutorial_run(tmp_path_factory):
    """What each tutorial step printed: its commands run in order, in one folder holding a copy of examples/."""
    folder = tmp_path_factory.mktemp("tutorial")
    shutil.copytree(ROOT / "examples", folder / "examples")
    env = dict(os.environ, PATH=f"{Path(sys.executable).parent}{os.pathsep}{os.environ['PATH']}",
               OPENBLAS_NUM_THREADS="1")
    return [subprocess.run(["sh", "-e", "-c", commands], cwd=folder, env=env, capture_output=True, text=True,
                           timeout=120) for commands, _ in _tutorial_steps()[1:]]


@pytest.mark.parametrize("step", range(1, len(_tutorial_steps())))
def test_tutorial_command_runs_as_written(step, tutorial_run):
    commands, expected = _tutorial_steps()[step]
    done = tutorial_run[step - 1]
    printed = done.stdout + done.stderr
    assert done.returncode == 0, f"{commands}\n{printed}"
    missing = _in_order(expected, printed)
    assert missing is None, f"the tutorial says {commands!r} prints {missing!r}; it printed:\n{printed}"


def test_cli_reference_is_generated_from_the_parser():
    generator = _script(DOCS / "gen_cli.py", "gen_cli")
    assert (DOCS / "cli.md").read_text(encoding="utf-8") == generator.render(), "run python docs/gen_cli.py"
    for name in ("solve", "stereo-precision", "design", "simulate", "batch"):
        assert f"## `adjust {name}`" in generator.render()


def test_make_figures_writes_every_figure_of_the_gallery(tmp_path):
    script = _script(ROOT / "examples" / "make_figures.py", "make_figures")
    written = script.main(tmp_path)
    assert sorted(p.name for p in written) == sorted(script.DRAWINGS)
    for path in written:
        assert path.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" and path.stat().st_size > 10_000
    gallery = (DOCS / "gallery.md").read_text(encoding="utf-8")
    shown = set(re.findall(r"\]\(figures/([^)]+)\)", gallery))
    assert shown == set(script.DRAWINGS), "docs/gallery.md and examples/make_figures.py disagree"
    assert all((DOCS / "figures" / name).is_file() for name in shown), "run python examples/make_figures.py"


def _anchors(page):
    """GitHub's anchors of the headings of a Markdown page (fenced blocks skipped)."""
    text = FENCE.sub("", page.read_text(encoding="utf-8"))
    return {HOOKS.github_slug(m.group(1).replace("`", "")) for m in re.finditer(r"^#+\s+(.+?)\s*$", text, re.M)}


PAGES = sorted(DOCS.glob("*.md")) + [ROOT / "README.md"]


@pytest.mark.parametrize("page", PAGES, ids=lambda p: p.name)
def test_relative_links_point_to_existing_files_and_anchors(page):
    text = FENCE.sub("", page.read_text(encoding="utf-8"))
    broken = []
    for _, target in HOOKS.LINK.findall(text):
        if "://" in target or target.startswith("mailto:"):
            continue
        path, _, anchor = target.partition("#")
        file = (page.parent / path).resolve() if path else page
        if not file.exists():
            broken.append(target)
        elif anchor and file.suffix == ".md" and anchor not in _anchors(file):
            broken.append(target)
    assert not broken, f"{page.name}: broken links {broken}"


def test_anchors_are_githubs(tmp_path):
    page = tmp_path / "page.md"
    page.write_text("# A `--b` heading\n\n[ok](#a---b-heading) [bad](#nope)\n", encoding="utf-8")
    assert _anchors(page) == {"a---b-heading"}


def test_site_builds_strict(tmp_path):
    need("mkdocs")
    done = subprocess.run([sys.executable, "-m", "mkdocs", "build", "--strict", "--site-dir", str(tmp_path / "site")],
                          cwd=ROOT, capture_output=True, text=True, timeout=300)
    assert done.returncode == 0, done.stderr
    for page in ("index.html", "tutorial/index.html", "howto/index.html", "cli/index.html", "gallery/index.html"):
        assert (tmp_path / "site" / page).is_file()
    assert (tmp_path / "site" / "figures" / "example1_map.png").is_file()
