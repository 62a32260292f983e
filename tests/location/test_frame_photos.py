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
    return Path(__file__).resolve().parents[2]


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


# --------------------------------------------------------------------- a principal point known to a σ, c free
def _exact_frame(script, **photo_fields):
    """The script's frame problem with exact (u, v) of its truth, without k₁; ``photo_fields`` added."""
    from adjust.models.tilted import EARTH_CURVATURE, TiltedPhoto
    data = script.problem_data("frame")
    truth = script.TRUTH
    blocks = [truth["station"], np.array([truth["z"]]), truth["attitude"], truth["interior"], np.array([0.0])]
    for lm in data["landmarks"]:
        blocks += [np.array(lm["xy"]), np.array([lm["z"]])]
    uv = TiltedPhoto(10, curvature=EARTH_CURVATURE).predict(*blocks).reshape(-1, 2)
    photo = data["photos"][0]
    photo["u"] = {k: float(v) for k, v in zip(photo["u"], uv[:, 0])}
    photo["v"] = {k: float(v) for k, v in zip(photo["v"], uv[:, 1])}
    photo.update(distortion=False, **photo_fields)
    return adjust.from_dict(data)


def test_a_principal_point_known_to_a_sigma_adds_its_prior_to_the_normal_equations(script):
    """Σ_xx with (u0, v0) observed to a σ and c free = (N_free + P) ⁻¹, P = diag(0, σu0⁻², σv0⁻²) on the
    interior columns, at the same (exact) solution: independent algebra on the free camera's normal matrix."""
    free = adjust.solve(_exact_frame(script))
    known = adjust.solve(_exact_frame(script, u0=1500.0, v0=1000.0, sigma_u0=30.0, sigma_v0=20.0))
    assert known.redundancy == free.redundancy + 2
    columns = free.adjustment.adjustment.columns
    assert list(columns) == list(known.adjustment.adjustment.columns)
    information = np.linalg.inv(free.adjustment.cofactor)
    interior = columns["photo:summits:interior"]
    information[interior, interior] += np.diag([0.0, 1 / 30.0 ** 2, 1 / 20.0 ** 2])
    expected = np.linalg.inv(information)
    station = columns["station:col"]
    assert np.allclose(known.stations["col"].covariance, expected[station, station], rtol=1e-9)
    assert np.allclose(known.stations["col"].xy, script.TRUTH["station"], atol=1e-5)
    parameters = known.cameras["summits"].parameters
    assert parameters["principal_distance"].status == "free"
    assert parameters["principal_point_u"].status == parameters["principal_point_v"].status == "stochastic"
    assert parameters["principal_point_v"].sigma == pytest.approx(np.sqrt(expected[interior, interior][2, 2]),
                                                                  rel=1e-9)
    assert np.trace(known.stations["col"].covariance) < np.trace(free.stations["col"].covariance)


def test_a_principal_point_prior_is_a_row_of_the_adjustment_with_its_jacobian(script):
    problem = _exact_frame(script, u0=1490.0, v0=1010.0, sigma_u0=30.0, sigma_v0=20.0)
    adjustment, _ = adjust.build_adjustment(problem)
    adjustment.check_jacobians()
    group = adjustment.group_by_name["prior:photo:summits:principal_point"]
    assert group.blocks == ("photo:summits:interior",) and np.array_equal(group.values, [1490.0, 1010.0])
    # the prior pulls: the adjusted u0 lies between the truth (1500, what the image says) and the prior 1490
    u0 = adjust.solve(problem).cameras["summits"].parameters["principal_point_u"].value
    assert 1490.0 < u0 < 1500.0


@pytest.mark.parametrize("change, message", [
    ({"u0": 1500.0, "v0": 1000.0}, "u0 and v0 without focal need sigma_u0 and sigma_v0"),
    ({"u0": 1500.0, "v0": 1000.0, "sigma_u0": 30.0}, "missing field 'sigma_v0'"),
    ({"u0": 1500.0, "v0": 1000.0, "sigma_u0": 30.0, "sigma_v0": 20.0, "sigma_focal": 9.0}, "sigma_focal needs focal"),
    ({"u0": 1500.0}, "needs all of focal, u0 and v0"),
])
def test_a_principal_point_prior_is_checked(script, change, message):
    data = script.problem_data("frame")
    data["photos"][0].update(change)
    with pytest.raises(ProblemError, match=message.replace("(", r"\(").replace(")", r"\)")):
        adjust.from_dict(data)


def test_a_frame_photo_without_an_exif_focal_length_has_its_principal_point_at_the_centre(script, tmp_path):
    from helpers import write_jpeg

    from adjust.problem.exif import PRINCIPAL_POINT_SIGMA
    write_jpeg(tmp_path / "summits.jpg", size=(3000, 2000))
    data = script.problem_data("frame")
    data["photos"][0].update(exif="summits.jpg", distortion=False)
    problem = adjust.from_dict(data, base=tmp_path)
    photo = problem.photos[0]
    assert (photo.focal, photo.principal_point, photo.principal_point_v) == (None, 1500.0, 1000.0)
    assert np.allclose(photo.principal_point_covariance, np.diag([(PRINCIPAL_POINT_SIGMA * 3000) ** 2] * 2))
    solution = adjust.solve(problem)
    (sentence,) = [d for d in solution.defaults if "principal point" in d]
    assert sentence == "photo summits: principal point at the image centre (1500, 1000) ± 60 px (2 % of the width: " \
                       "an uncropped photo), c estimated"
    assert sentence in solution.to_dict()["answer"]["stations"]["col"]["defaults"]


def test_a_station_height_known_to_a_sigma_adds_its_prior_to_the_normal_equations(script):
    """[[stations]] z with sigma_z: the height a stochastic block; Σ = (N_free + e_z e_zᵀ/σ_z²)⁻¹ at the same
    (exact) solution, and its σ_z between the held height's 0 and the free one's."""
    free = adjust.solve(_exact_frame(script))
    problem = _exact_frame(script)
    from dataclasses import replace
    known = adjust.solve(replace(problem, stations={"col": replace(problem.stations["col"], z=1500.0,
                                                                   z_variance=25.0 ** 2)}))
    assert known.redundancy == free.redundancy + 1
    columns = free.adjustment.adjustment.columns
    information = np.linalg.inv(free.adjustment.cofactor)
    z = columns["station:col:z"]
    information[z, z] += 1 / 25.0 ** 2
    expected = np.linalg.inv(information)
    station = columns["station:col"]
    assert np.allclose(known.stations["col"].covariance, expected[station, station], rtol=1e-9)
    assert known.stations["col"].sigma_z == pytest.approx(np.sqrt(expected[z, z][0, 0]), rel=1e-9)
    assert 0 < known.stations["col"].sigma_z < free.stations["col"].sigma_z


def test_a_station_sigma_z_needs_its_z(script):
    data = script.problem_data("frame")
    data["stations"] = [{"id": "col", "sigma_z": 5.0}]
    with pytest.raises(ProblemError, match="sigma_z needs z"):
        adjust.from_dict(data)
    data["stations"] = [{"id": "col", "z": 1500.0, "sigma_z": 5.0}]
    assert adjust.from_dict(data).stations["col"].z_variance == 25.0
