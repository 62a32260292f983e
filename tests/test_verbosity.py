"""-q and -v, and the notes a long silence deserves: what reaches stderr, as a person at a terminal sees it.

Default: errors, warnings and (on a terminal) the notes — "compiling the numba kernels (once after installing)",
"starting a local Dask cluster" — and the progress line; -v: also what ran and how long it took (DEBUG);
-q: nothing but errors.
"""

import sys

import pytest

from adjust.cli import main
from adjust.engine import numba_cache


@pytest.fixture
def port(repo_root):
    return str(repo_root / "examples/barcelona_port.toml")


def test_verbose_says_what_was_read_which_solver_ran_and_what_was_written(port, tmp_path, capsys):
    out = tmp_path / "out.json"
    assert main(["solve", port, "-v", "--json", str(out)]) == 0
    err = capsys.readouterr().err.splitlines()
    assert len(err) == 3 and all(line.startswith("adjust: ") for line in err)
    assert err[0].startswith(f"adjust: read {port}: 1 photo(s), 5 landmark(s), 0 survey observation(s) (")
    assert err[1].startswith("adjust: solved in 1 iteration(s) (converged (parameter change below xtol·σ)) by "
                             "gauss-newton; statistics from the dense normal equations (")
    assert err[2].startswith(f"adjust: wrote {out} (")


def test_verbose_simulate_design_and_batch_say_what_they_read_ran_and_wrote(repo_root, port, tmp_path, capsys):
    design = str(repo_root / "examples/design_candidates.toml")
    assert main(["simulate", port, "--runs", "20", "-v", "--json", str(tmp_path / "s.json")]) == 0
    err = capsys.readouterr().err
    assert f"adjust: read {port}: 1 photo(s)" in err and "adjust: 20 runs, 20 solved, by stacked gauss-newton (" in err
    assert f"adjust: wrote {tmp_path / 's.json'} (" in err
    assert main(["design", design, "--choose", "5", "-v", "--json", str(tmp_path / "d.json")]) == 0
    err = capsys.readouterr().err
    assert f"adjust: read {design}: 1 photo(s), 30 landmark(s)" in err
    assert "adjust: 142,506 subsets ranked by linearised at the station (no iteration)" in err
    assert f"adjust: wrote {tmp_path / 'd.json'} (" in err
    assert main(["batch", port, "--out", str(tmp_path / "b"), "--workers", "0", "-v"]) == 0
    assert f"adjust: batch of 1 file(s) in {tmp_path / 'b'}, by this process (" in capsys.readouterr().err


def test_without_verbose_nothing_but_errors_and_warnings_reach_a_pipe(port, tmp_path, capsys):
    assert main(["solve", port, "--json", str(tmp_path / "out.json")]) == 0
    assert capsys.readouterr().err == ""          # stderr is no terminal here: no notes either
    assert main(["solve", port, "-q", "-v"]) == 0      # --quiet wins
    captured = capsys.readouterr()
    assert captured.err == "" and captured.out == ""


def test_quiet_silences_simulate_design_and_batch(repo_root, port, tmp_path, capsys):
    assert main(["simulate", port, "--runs", "20", "-q", "--json", str(tmp_path / "s.json")]) == 0
    assert main(["design", str(repo_root / "examples/design_candidates.toml"), "--choose", "5", "-q"]) == 0
    assert main(["batch", port, "--out", str(tmp_path / "b"), "--workers", "0", "-q"]) == 0
    assert capsys.readouterr() == ("", "")
    assert (tmp_path / "s.json").exists() and (tmp_path / "b" / "barcelona_port.json").exists()


def test_the_first_compilation_is_announced_before_the_silence(port, monkeypatch, capsys):
    monkeypatch.setattr(numba_cache, "compiled_before", lambda module: False)   # as on a fresh installation
    monkeypatch.delitem(sys.modules, "adjust.kernels.compiled", raising=False)  # and a fresh process
    assert main(["simulate", port, "--runs", "20", "-v"]) == 0
    err = capsys.readouterr().err
    assert ("adjust: compiling the numba kernels of the stacked solver (once after installing; up to a minute)"
            in err.splitlines())


def test_numba_s_cache_is_found_beside_the_source_or_under_numba_cache_dir(tmp_path, monkeypatch):
    package = tmp_path / "fakepkg"
    (package / "__pycache__").mkdir(parents=True)
    (package / "__init__.py").write_text("")
    (package / "kernels.py").write_text("")
    monkeypatch.syspath_prepend(str(tmp_path))
    monkeypatch.setenv("NUMBA_CACHE_DIR", str(tmp_path / "numba"))
    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path / "xdg"))
    assert not numba_cache.compiled_before("fakepkg.kernels")
    (package / "__pycache__" / f"kernels.solve-12.py{sys.version_info[0]}{sys.version_info[1]}.nbi").write_text("")
    assert numba_cache.compiled_before("fakepkg.kernels")
    (package / "__pycache__" / f"kernels.solve-12.py{sys.version_info[0]}{sys.version_info[1]}.nbi").unlink()
    elsewhere = tmp_path / "numba" / "fakepkg"                  # numba mirrors the source tree under it
    elsewhere.mkdir(parents=True)
    (elsewhere / "kernels.solve-12.py311.nbi").write_text("")
    assert numba_cache.compiled_before("fakepkg.kernels")
    assert not numba_cache.compiled_before("fakepkg.other")


def test_a_module_already_imported_is_not_looked_for_on_disk(monkeypatch):
    """announce_compilation looks at numba's cache only before the module's first import in the process."""
    import adjust.kernels.gauss_newton  # noqa: F401  (imported: in sys.modules)

    def looked(module):
        raise AssertionError(f"looked on disk for {module}")

    monkeypatch.setattr(numba_cache, "compiled_before", looked)
    numba_cache.announce_compilation("adjust.kernels.gauss_newton", "anything")
    with pytest.raises(AssertionError, match="looked on disk"):
        numba_cache.announce_compilation("adjust.kernels.not_imported", "anything")
