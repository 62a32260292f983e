"""Typed results: the records of adjust.output.estimates, immutability, and the JSON built from them."""

import dataclasses

import numpy as np
import pytest

import adjust
from adjust.output.estimates import CameraEstimate, LandmarkEstimate, ParameterEstimate


@pytest.fixture(scope="module")
def port_solution():
    from pathlib import Path
    return adjust.solve(adjust.load(Path(__file__).resolve().parents[2] / "examples/barcelona_port.toml"))


def test_a_solution_cannot_be_changed_after_it_is_built(port_solution):
    with pytest.raises(AttributeError, match="immutable"):
        port_solution.warnings = ["added afterwards"]
    with pytest.raises(AttributeError, match="immutable"):
        port_solution.converged = False
    with pytest.raises(AttributeError, match="immutable"):
        del port_solution.stations
    with pytest.raises(dataclasses.FrozenInstanceError):
        port_solution.cameras["photo1"].kind = "frame"
    with pytest.raises(dataclasses.FrozenInstanceError):
        port_solution.landmark_estimates["A"].status = "fixed"
    with pytest.raises(TypeError):
        port_solution.cameras["photo1"].parameters["kappa"] = None
    with pytest.raises(dataclasses.FrozenInstanceError):
        port_solution.cameras["photo1"].parameters["kappa"].value = 0.0


def test_the_camera_is_held_in_radians_and_written_in_wrapped_degrees(port_solution):
    camera = port_solution.cameras["photo1"]
    written = port_solution.to_dict()["photos"]["photo1"]["parameters"]
    assert camera.kappa == port_solution.adjustment.value("photo:photo1:orientation")[0]
    assert written["kappa_deg"]["value"] == pytest.approx((np.degrees(camera.kappa) + 180) % 360 - 180, abs=1e-12)
    assert written["kappa_deg"]["sigma"] == pytest.approx(np.degrees(camera.parameters["kappa"].sigma), rel=1e-15)
    assert written["principal_distance"]["value"] == camera.principal_distance
    assert written["principal_point"]["value"] == camera.principal_point


def test_the_landmarks_are_arrays_and_their_json_the_same_numbers(port_solution):
    for lid, landmark in port_solution.landmark_estimates.items():
        assert isinstance(landmark.xy, np.ndarray) and landmark.covariance.shape == (2, 2)
        assert port_solution.landmarks[lid] == landmark.to_dict()
        assert landmark.to_dict()["xy"] == landmark.xy.tolist()


def test_a_parameter_without_propagation_writes_null_sigmas():
    parameter = ParameterEstimate(np.radians(190.0), None, None, "derived", angle=True)
    assert parameter.to_dict() == {"value": pytest.approx(-170.0), "sigma": None, "sigma_post": None,
                                   "status": "derived"}
    camera = CameraEstimate("S", "projective", {"kappa": parameter})
    assert set(camera.to_dict()["parameters"]) == {"kappa_deg"} and camera.principal_distance is None


def test_a_landmark_of_a_frame_photo_writes_its_height_residual():
    landmark = LandmarkEstimate(np.zeros(2), np.zeros(2), "fixed", np.zeros((2, 2)), None, z=12.5, given_z=12.0,
                                sigma_z=0.1, sigma_z_post=None)
    assert landmark.to_dict()["z_residual"] == 0.5 and "residual" not in landmark.to_dict()


def test_the_json_carries_the_names_of_the_file(port_solution):
    """Each landmark, station and photo starts with its ``name`` (null where the file gives none)."""
    document = port_solution.to_dict()
    for lid, landmark in port_solution.problem.landmarks.items():
        assert landmark.name and document["landmarks"][lid]["name"] == landmark.name
        assert list(document["landmarks"][lid])[0] == "name"
    assert document["stations"]["mirador"]["name"] == "Mirador de l'Alcalde (Montjuïc)"
    assert document["photos"]["photo1"]["name"] is None


def _rows_and_records(solution):
    return list(zip(solution.to_dict()["observations"], solution.observations))


def test_observation_records_are_the_json_rows_by_name(repo_root):
    """Each observation is a record whose fields are its JSON row's: an image coordinate's value under its
    axis' name, a cross-ratio's four landmarks, a survey row's points, unit and axis, a terrain height; the
    tests (w, MDB, flags, the robust weight) by name and in ``tests``; adjusted = value + residual.  (The
    terrain's rows: tests/models/test_terrain.py.)"""
    solutions = {name: adjust.solve(adjust.load(repo_root / "examples" / name)) for name in
                 ("design_candidates.toml", "resection_ghilani_15_5.toml", "intersection_ghilani_15_4.toml",
                  "tilted_mountains.toml", "directions_grossmann.toml", "trilateration_ghilani_14_5.toml")}
    solutions["cross-ratio"] = adjust.solve(adjust.load(repo_root / "examples" / "barcelona_port.toml"),
                                            model="cross-ratio")
    solutions["robust"] = adjust.solve(adjust.load(repo_root / "examples" / "design_candidates.toml"), robust="huber")
    kinds = set()
    for name, solution in solutions.items():
        for row, obs in _rows_and_records(solution):
            kinds.add(obs.kind)
            assert row["kind"] == obs.kind and row["sigma"] == obs.sigma and row["residual"] == obs.residual
            assert row["redundancy_number"] == obs.redundancy_number and row["adjusted"] == obs.adjusted
            assert obs.adjusted == pytest.approx(obs.value + obs.residual, rel=1e-12, abs=1e-12)
            if obs.kind == "image_coordinate":
                assert row[obs.axis or "u"] == obs.value and (row["photo"], row["landmark"]) == (obs.photo,
                                                                                                obs.landmark)
            elif obs.kind == "cross_ratio":
                assert row["value"] == obs.value and tuple(row["landmarks"]) == obs.landmarks
                assert obs.landmark == obs.landmarks[3]
            else:
                assert row["value"] == obs.value and tuple(row["points"]) == obs.points and row["unit"] == obs.unit
                assert row.get("axis") == obs.axis and row.get("instrument") == obs.instrument
            assert (row.get("w"), row.get("mdb"), row.get("weight")) == (obs.w, obs.mdb, obs.weight)
            assert bool(row.get("flagged")) is obs.flagged and bool(row.get("uncontrolled")) is obs.uncontrolled
            assert obs.tested is ("uncontrolled" in row) and {k: row[k] for k in obs.tests} == dict(obs.tests)
        assert all(obs.weight is not None for obs in solution.observations) is (name == "robust")
    assert {"image_coordinate", "cross_ratio", "direction", "distance", "angle"} <= kinds


def test_an_observation_record_cannot_be_changed(port_solution):
    obs = port_solution.observations[0]
    with pytest.raises(dataclasses.FrozenInstanceError):
        obs.residual = 0.0
    with pytest.raises(TypeError):
        obs.tests["w"] = 0.0
    with pytest.raises(AttributeError):
        port_solution.observations.append(obs)


def test_a_solution_and_both_batch_roles_are_located_results(repo_root):
    """One interface (adjust.LocatedResult) for every path's result: the single path's Solution, a stacked
    BatchResult and one the batch handed to the single path, with the same station and observations."""
    problem = adjust.load(repo_root / "examples" / "barcelona_port.toml")
    two_photos = adjust.load(repo_root / "examples" / "two_photos_one_station.toml")
    solution = adjust.solve(problem)
    stacked, single = adjust.solve_many([problem, two_photos])
    assert (stacked.solved_by, single.solved_by) == ("batch", "single")
    for result in (solution, stacked, single):
        assert isinstance(result, adjust.LocatedResult)
    np.testing.assert_allclose(stacked.stations["mirador"].xy, solution.stations["mirador"].xy, rtol=1e-9)
    assert [o.landmark for o in stacked.observations] == [o.landmark for o in solution.observations]
    assert not isinstance(solution.stations["mirador"], adjust.LocatedResult)
