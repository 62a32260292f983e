"""The repository as a user's clone has it: no file names an absolute path of the machine it was written on or
one of its temporary folders (a user's clone has no /work, no ../shared, no /tmp/pytest-of-…), and the licence."""

import re
import subprocess
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
#: a home, a work tree or a temporary folder of some machine: /home/…, /root/…, /Users/…, /work/…, /tmp/…,
#: macOS's /var/folders and /private/var, a Windows C:\Users\…
MACHINE_PATH = re.compile(r"(?<![\w.~-])(/home/|/root/|/Users/|/work/|/tmp/|/var/folders/|/private/var/|"
                          r"[A-Za-z]:\\Users\\)")


def tracked_text_files():
    listed = subprocess.run(["git", "ls-files", "-z"], cwd=ROOT, capture_output=True, check=True).stdout
    for name in listed.decode().split("\0"):
        path = ROOT / name
        if not name or not path.is_file():
            continue
        data = path.read_bytes()
        if b"\0" in data[:8192]:        # binary (images, DEM tiles)
            continue
        yield name, data.decode("utf-8", errors="replace")


def test_no_file_names_a_machine_s_folder():
    found = [f"{name}:{text[:m.start()].count(chr(10)) + 1}: {text[m.start():m.start() + 40].splitlines()[0]}"
             for name, text in tracked_text_files() if name != "tests/test_repository.py"
             for m in MACHINE_PATH.finditer(text)]
    assert not found, "\n".join(found)


def test_the_check_finds_a_machine_path():
    for text in ("see /work/main/examples/x.toml", "written to /tmp/adjust-batch-0a1m", "C:\\Users\\me\\photo.jpg",
                 "(/home/user/a)"):
        assert MACHINE_PATH.search(text), text
    for text in ("/usr/bin/chromium", "/dev/null", "../shared/reference", "examples/tmp/x", "~/work/", "a/work/b"):
        assert not MACHINE_PATH.search(text), text


def test_the_licence_is_in_the_repository_and_the_metadata():
    import tomllib
    text = (ROOT / "LICENSE").read_text(encoding="utf-8")
    assert text.startswith("MIT License") and "Permission is hereby granted, free of charge" in text
    project = tomllib.loads((ROOT / "pyproject.toml").read_text(encoding="utf-8"))["project"]
    assert project["license"] == "MIT" and project["license-files"] == ["LICENSE"]


def test_the_distribution_name_is_the_one_the_messages_give():
    """"adjust" on the package index is another project's: this one installs as adjust-engine (adjust.errors)."""
    import tomllib

    from adjust.about import DISTRIBUTION, install_hint
    assert tomllib.loads((ROOT / "pyproject.toml").read_text(encoding="utf-8"))["project"]["name"] == DISTRIBUTION
    assert install_hint("dem") == "pip install 'adjust-engine[dem]' (from a clone: pip install '.[dem]')"


def test_the_version_and_the_extras_are_those_of_the_metadata():
    import tomllib

    import adjust
    from adjust.about import EXTRAS, VERSION
    project = tomllib.loads((ROOT / "pyproject.toml").read_text(encoding="utf-8"))["project"]
    assert project["version"] == VERSION == adjust.__version__
    extras = project["optional-dependencies"]
    assert set(EXTRAS) <= set(extras)
    for extra, module in EXTRAS.items():      # each extra brings the module whose import says it is there
        assert any(r.split(">")[0].split("[")[0] in (module, "cvxopt") for r in extras[extra])
    core = {r.split(">")[0] for r in project["dependencies"]}
    assert not core & {"pyceres", "numba", "distributed", "dask", "rasterio", "chompack", "cvxopt"}
    # the README's test command installs every extra
    assert extras["test"][0].startswith("adjust-engine[")
    assert set(extras["test"][0][len("adjust-engine["):-1].split(",")) == set(EXTRAS)


#: a test file named in the repository's text (docs, comments, docstrings, messages)
TEST_PATH = re.compile(r"tests/[\w/]+\.py")


def test_every_test_file_named_exists():
    """The docs and the code name the tests that check a claim; after a move of the tests each name must still
    lead to a file (the layout of tests/ mirrors the package's, docs/architecture.md)."""
    missing = sorted({f"{name}: {m.group(0)}" for name, text in tracked_text_files()
                      for m in TEST_PATH.finditer(text) if not (ROOT / m.group(0)).is_file()})
    assert not missing, "\n".join(missing)
    assert TEST_PATH.findall("see tests/kernels/test_compiled.py and tests/helpers.py") == [
        "tests/kernels/test_compiled.py", "tests/helpers.py"]
