"""Tilted 3-D (frame) photos in problem files: validation, initial values, the solution, and the
comparison with the one-dimensional model."""

import importlib.util

import numpy as np
import pytest
from scipy.stats import chi2

import adjust
from adjust.errors import ProblemError


@pytest.fixture(scope="module")
def script(repo_root_module):
    spec = importlib.util.spec_from_file_location("tilted_photo", repo_root_module / "examples/tilted_photo.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


@pytest.fixture(scope="module")
def repo_root_module():
    from pathlib import Path
    return Path(__file__).resolve().parent.parent


def test_example_file_is_what_its_script_writes(script, repo_root_module):
    assert (repo_root_module / "examples/tilted_mountains.toml").read_text() == script.render()


def test_frame_model_recovers_the_truth_and_the_one_dimensional_model_does_not(script):
    flat, tilted = script.solve_both()
    # image coordinates 20 − station 3 − attitude 3 − interior 3 − k1 1 (landmarks cancel out)
    assert tilted.redundancy == 10 and flat.redundancy == 10 - 5
    st = tilted.stations["col"]
    d = st.xy - script.TRUTH["station"]
    assert d @ np.linalg.solve(st.covariance, d) < chi2.ppf(0.999, 2)
    assert abs(st.z - script.TRUTH["z"]) < 4 * st.sigma_z
    # the vertical-plane model is biased by the tilt: the truth is outside its 99.9 % ellipse
    fl = flat.stations["col"]
    d = fl.xy - script.TRUTH["station"]
    assert d @ np.linalg.solve(fl.covariance, d) > chi2.ppf(0.999, 2)
    params = tilted.photos["summits"]["parameters"]
    assert abs(params["k1"]["value"] - script.TRUTH["k1"]) < 4 * params["k1"]["sigma"]
    assert {"heading_deg", "pitch_deg", "roll_deg", "principal_distance", "principal_point_u",
            "principal_point_v", "k1"} == set(params)
    rows = [o for o in tilted.to_dict()["observations"] if o["landmark"] == "S1"]
    assert [r["axis"] for r in rows] == ["u", "v"] and "v" in rows[1]


def test_exact_data_are_reproduced_and_jacobians_check(script):
    from adjust.models.tilted import EARTH_CURVATURE, TiltedPhoto
    data = script.problem_data("frame")
    truth = script.TRUTH
    blocks = [truth["station"], np.array([truth["z"]]), truth["attitude"], truth["interior"], np.array([truth["k1"]])]
    for lm in data["landmarks"]:
        blocks += [np.array(lm["xy"]), np.array([lm["z"]])]
    uv = TiltedPhoto(10, curvature=EARTH_CURVATURE).predict(*blocks).reshape(-1, 2)    # a terrestrial photo
    photo = data["photos"][0]
    photo["u"] = {k: float(v) for k, v in zip(photo["u"], uv[:, 0])}
    photo["v"] = {k: float(v) for k, v in zip(photo["v"], uv[:, 1])}
    problem = adjust.from_dict(data)
    adjustment, _ = adjust.build_adjustment(problem)
    adjustment.check_jacobians()
    solution = adjust.solve(problem)
    assert np.allclose(solution.stations["col"].xy, truth["station"], atol=1e-5)
    assert np.isclose(solution.stations["col"].z, truth["z"], atol=1e-5)


def test_calibrated_frame_with_a_known_station_height(script):
    data = script.problem_data("frame")
    photo = data["photos"][0]
    photo.update({"focal": 2000.0, "u0": 1500.0, "v0": 1000.0, "distortion": False})
    data["stations"] = [{"id": "col", "z": 1500.0}]
    solution = adjust.solve(adjust.from_dict(data))
    # 20 − 2 (station xy) − 3 (attitude); the distortion (k1 = −0.03) is not modelled here
    assert solution.redundancy == 15
    assert solution.stations["col"].z == 1500.0 and solution.stations["col"].sigma_z == 0
    assert solution.photos["summits"]["parameters"]["principal_distance"]["status"] == "fixed"


def test_a_frame_photo_and_a_one_dimensional_photo_share_the_station(script):
    data = script.problem_data("frame")
    second = {"id": "flat", "station": "col", "camera": "projective", "sigma": 1.0,
              "u": dict(list(data["photos"][0]["u"].items())[:6])}
    data["photos"].append(second)
    solution = adjust.solve(adjust.from_dict(data))
    assert solution.redundancy == 10 + 6 - 3
    assert set(solution.photos) == {"summits", "flat"}


@pytest.mark.parametrize("change, message", [
    (lambda d: d["photos"][0].pop("v"), "missing field 'v'"),
    (lambda d: d["landmarks"][2].pop("z") and d["landmarks"][2].pop("sigma_z"), "landmark 'S3' has no height z"),
    (lambda d: d["photos"][0]["v"].pop("S4"), "no v for landmark 'S4'"),
    (lambda d: d["photos"][0].update({"focal": 2000.0}), "needs all of focal, u0 and v0"),
    (lambda d: d.update({"stations": [{"id": "col", "z": 1.0, "z0": 2.0}]}), "give z (a known height) or z0"),
    (lambda d: d["photos"][0].update({"distortion": "yes"}), "distortion: expected true or false"),
])
def test_bad_frame_input(script, change, message):
    data = script.problem_data("frame")
    change(data)
    with pytest.raises(ProblemError, match=message.replace("(", r"\(").replace(")", r"\)")):
        adjust.from_dict(data)


def test_only_frame_cameras_take_v(script):
    data = script.problem_data("projective")
    data["photos"][0]["v"] = {"S1": 1.0}
    with pytest.raises(ProblemError, match="only a frame camera takes v"):
        adjust.from_dict(data)
