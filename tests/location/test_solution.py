"""The result object: named access, to_dict (the JSON), summary, warnings."""

import json

import numpy as np
import pytest

import adjust
from helpers import fan_of_landmarks, image_coordinates, problem_dict

REQUIRED = {"converged", "iterations", "redundancy", "sigma0_prior", "sigma0_post", "stations", "photos",
            "landmarks", "observations"}


@pytest.fixture
def port(repo_root):
    return adjust.load(repo_root / "examples/barcelona_port.toml")


@pytest.mark.parametrize("method", ["adjustment", "closed-form"])
def test_to_dict_has_the_documented_keys_and_is_json(port, method):
    doc = adjust.solve(port, method=method).to_dict()
    assert REQUIRED <= set(doc)
    station = doc["stations"]["mirador"]
    assert {"xy", "cov", "cov_post", "ellipse"} <= set(station)
    assert {"semi_major", "semi_minor", "angle_deg"} == set(station["ellipse"])
    assert set(doc["landmarks"]) == set("ABCDE") and "xy" in doc["landmarks"]["A"]
    params = doc["photos"]["photo1"]["parameters"]
    assert {"kappa_deg", "principal_distance", "principal_point"} == set(params)
    json.dumps(doc, allow_nan=False)


def test_closed_form_document_carries_the_articles_intermediate_figures(port):
    cf = adjust.solve(port, method="closed-form").to_dict()["closed_form"]
    assert cf["labels"] == dict(zip("ABCDE", "ABCDE"))
    assert round(cf["r"], 5) == 1.41773 and round(cf["s"], 5) == 1.53308
    assert len(cf["conics"]["r"]) == 6 and np.isfinite(cf["det_M"])


def test_named_access_and_scales(port):
    solution = adjust.solve(port)
    station = solution.stations["mirador"]
    assert station.covariance.shape == (2, 2) and station.covariance_posterior is None
    assert np.allclose(station.sigma, np.sqrt(np.diag(station.covariance)))
    assert solution.adjustment.redundancy == 0
    assert "mirador" in repr(solution)


def test_summary_names_the_scale_and_the_figures(port):
    text = adjust.solve(port).summary()
    for needle in ("redundancy    r = 0", "a posteriori — (r = 0)", "mirador", "Var(x) 2688.780",
                   "principal_distance", "photo1"):
        assert needle in text, needle


def test_cross_ratio_observations_are_labelled(port):
    doc = adjust.solve(port, model="cross-ratio").to_dict()
    kinds = {o["kind"] for o in doc["observations"]}
    assert kinds == {"cross_ratio"}
    assert doc["observations"][0]["landmarks"] == ["A", "B", "C", "D"] and doc["observations"][0]["landmark"] == "D"
    derived = doc["photos"]["photo1"]["parameters"]
    collinearity = adjust.solve(port).to_dict()["photos"]["photo1"]["parameters"]
    assert {p["status"] for p in derived.values()} == {"derived"}
    for name, p in derived.items():
        assert np.isclose(p["value"], collinearity[name]["value"], rtol=1e-9)


def test_mirrored_image_is_warned_about():
    station = np.zeros(2)
    landmarks = fan_of_landmarks(6, station=station, seed=2)
    u = -image_coordinates(station, landmarks, np.radians(60), 1500.0, 0.0)
    data = problem_dict(landmarks, [{"id": "p", "station": "s", "sigma": 1.0,
                                     "u": {f"L{i}": float(v) for i, v in enumerate(u)}}])
    solution = adjust.solve(adjust.from_dict(data))
    assert any("mirrored" in w for w in solution.warnings)
    assert solution.to_dict()["warnings"] == solution.warnings


def test_no_warning_for_the_article_examples(port):
    assert adjust.solve(port).warnings == []


def test_a_large_problem_is_reported_without_the_full_inverse(repo_root, monkeypatch):
    """On the sparse path the Solution uses covariance blocks only: the u × u inverse (1.6 GB for the
    2,000-photo archive) is never formed."""
    from adjust.engine.schur import SchurNormalEquations

    def refuse(self):
        raise AssertionError("the full inverse was formed")

    monkeypatch.setattr(SchurNormalEquations, "inverse", refuse)
    problem = adjust.load(repo_root / "examples/city_archive/city_archive.toml")
    solution = adjust.solve(problem, linear_solver="schur")
    assert solution.redundancy > 0 and all(s.covariance_posterior is not None for s in solution.stations.values())
    json.dumps(solution.to_dict())



#: a script run in its own process (no thread of the test session in it): a spawn pool returns solutions
POOL_SCRIPT = """
import multiprocessing, sys

import adjust


def solve(path):
    return adjust.solve(adjust.load(path))


if __name__ == "__main__":
    paths = sys.argv[1:]
    with multiprocessing.get_context("spawn").Pool(2) as pool:
        there = pool.map(solve, paths)
    here = [solve(p) for p in paths]
    assert [s.to_dict() for s in there] == [s.to_dict() for s in here]
    assert [s.summary() for s in there] == [s.summary() for s in here]
    print("returned", len(there))
"""


def test_a_solution_pickles_deep_copies_and_comes_back_from_a_process_pool(repo_root, tmp_path):
    """Its mappings were MappingProxyType (no pickle, no deepcopy): a multiprocessing pool could not return it.
    The pool runs in a script of its own: inside the test session (Dask's threads of earlier tests alive) a
    spawn pool's workers once waited for tasks that never came."""
    import copy
    import pickle
    import subprocess
    import sys

    import adjust
    paths = [str(repo_root / "examples" / name) for name in ("barcelona_port.toml", "tilted_mountains.toml",
                                                            "two_photos_one_station.toml")]
    for path in paths:
        solution = adjust.solve(adjust.load(path))
        assert copy.deepcopy(solution).to_dict() == solution.to_dict()
        assert pickle.loads(pickle.dumps(solution)).answer == solution.answer
    (tmp_path / "pool.py").write_text(POOL_SCRIPT)
    run = subprocess.run([sys.executable, str(tmp_path / "pool.py"), *paths], capture_output=True, text=True,
                         timeout=300, cwd=tmp_path)      # SOURCE_DATE_EPOCH (tests/conftest.py): one date in both
    assert run.returncode == 0 and run.stdout.strip() == "returned 3", run.stderr[-2000:]
    parameters = adjust.solve(adjust.load(paths[0])).cameras["photo1"].parameters
    with pytest.raises(TypeError):
        parameters["kappa"] = None                 # still read-only


def test_the_cameras_are_checked_once_at_the_solution(repo_root, monkeypatch):
    """HorizontalPhoto.check of a photo at the solution once (Solution.camera_faults), read by the warnings, the
    caveats and the solver's mirror check — it ran three times — besides the start's check of the camera."""
    from adjust.models.photo1d import HorizontalPhoto
    calls = []
    original = HorizontalPhoto.check

    def counted(self, *blocks):
        calls.append(1)
        return original(self, *blocks)

    monkeypatch.setattr(HorizontalPhoto, "check", counted)
    solution = adjust.solve(adjust.load(repo_root / "examples" / "barcelona_port.toml"))
    solution.summary(), solution.to_dict(), solution.caveats
    assert len(calls) == 2                       # the start (location.initial.start_camera) and the solution
    assert dict(solution.camera_faults) == {"photo1": (False, [])}
