"""Survey sections in problem files: resection, photo + GNSS, bad input."""

import numpy as np
import pytest

import adjust
from adjust.errors import ProblemError
from adjust.models.survey import Directions, bearing


def _resection(noise=0.0):
    """A free station P, three fixed points, a set of directions in gon and one distance."""
    points = {"A": [1000.0, 2000.0], "B": [2500.0, 1500.0], "C": [1800.0, 300.0]}
    truth = np.array([1500.0, 1100.0])
    orientation = 0.3
    pts = [truth] + [np.array(p) for p in points.values()]
    r = Directions([(0, 1), (0, 2), (0, 3)], 4).predict(np.array([orientation]), *pts)
    r = np.mod(r, 2 * np.pi) * 200 / np.pi + noise * np.array([1.0, -1.0, 0.5]) * 1e-3
    distance = float(np.linalg.norm(truth - pts[1])) + noise * 0.003
    data = {"landmarks": [{"id": k, "xy": v, "fixed": True} for k, v in points.items()],
            "stations": [{"id": "P", "xy0": [1400.0, 1200.0]}],
            "directions": [{"station": "P", "unit": "gon", "sigma": 0.001,
                            "values": {k: float(v) for k, v in zip(points, r)}}],
            "distances": [{"from": "P", "to": "A", "value": distance, "sigma": 0.005}]}
    return data, truth


def test_resection_from_directions_and_a_distance():
    data, truth = _resection()
    solution = adjust.solve(adjust.from_dict(data))
    # 3 directions + 1 distance − (x, y) − 1 orientation
    assert solution.redundancy == 1
    assert np.allclose(solution.stations["P"].xy, truth, atol=1e-6)
    rows = [o for o in solution.observations if o["kind"] == "direction"]
    assert len(rows) == 3 and rows[0]["unit"] == "gon" and rows[0]["points"] == ["P", "A"]
    assert abs(rows[0]["residual"]) < 1e-9
    assert any(o["kind"] == "distance" for o in solution.observations)
    assert "direction" in solution.summary()


def test_noisy_resection_statistics():
    data, truth = _resection(noise=1.0)
    solution = adjust.solve(adjust.from_dict(data))
    assert solution.global_test is not None and solution.sigma0_post is not None
    numbers = [o["redundancy_number"] for o in solution.observations]
    assert np.isclose(sum(numbers), 1.0)
    assert np.all(np.abs(solution.stations["P"].xy - truth) < 4 * solution.stations["P"].sigma + 1e-3)


def test_a_gnss_fix_tightens_the_photo_station(repo_root):
    plain = adjust.solve(adjust.load(repo_root / "examples/barcelona_port.toml")).stations["mirador"]
    fixed = adjust.solve(adjust.load(repo_root / "examples/barcelona_port_gnss.toml"))
    st = fixed.stations["mirador"]
    assert fixed.redundancy == 2
    assert st.ellipse["semi_major"] < 10.5 < plain.ellipse["semi_major"]
    # the fix's own σ bounds the station's: it cannot be worse than 10 m in any direction
    assert np.all(np.linalg.eigvalsh(st.covariance) <= 100.0 + 1e-9)
    assert [o["axis"] for o in fixed.observations if o["kind"] == "position"] == ["x", "y"]


def test_bearing_convention_in_files_is_clockwise_from_north():
    data, _ = _resection()
    data["azimuths"] = [{"from": "P", "to": "A", "unit": "deg", "sigma": 0.01,
                         "value": float(np.degrees(bearing(np.array([1000.0 - 1500.0, 2000.0 - 1100.0]))[0][0]))}]
    solution = adjust.solve(adjust.from_dict(data))
    azimuth = [o for o in solution.observations if o["kind"] == "azimuth"][0]
    assert abs(azimuth["residual"]) < 1e-6 and solution.redundancy == 2


@pytest.mark.parametrize("change, message", [
    (lambda d: d["directions"][0]["values"].update({"Z": 1.0}), "directions[0].values.Z: unknown point 'Z'"),
    (lambda d: d["directions"][0].update({"unit": "grad"}), "directions[0].unit: expected 'gon', 'deg' or 'rad'"),
    (lambda d: d["directions"][0].update({"values": {"A": 1.0}}), "a set needs at least two directions"),
    (lambda d: d["distances"][0].update({"to": "P"}), "the points of a distance must differ"),
    (lambda d: d["distances"][0].pop("sigma"), "distances[0]: missing field 'sigma'"),
    (lambda d: d.update({"positions": [{"point": "P", "xy": [1.0]}]}), "positions[0].xy: expected a list of 2"),
])
def test_bad_survey_input(change, message):
    data, _ = _resection()
    change(data)
    with pytest.raises(ProblemError, match=message.replace("[", r"\[").replace("]", r"\]")):
        adjust.from_dict(data)


def test_a_survey_only_station_needs_a_start():
    data, _ = _resection()
    data.pop("stations")
    data["landmarks"].append({"id": "Q", "xy": [0.0, 0.0], "sigma": 1.0})
    data["directions"][0]["station"] = "A"
    data["directions"][0]["values"] = {"B": 10.0, "C": 20.0, "Q": 30.0}
    data["distances"][0].update({"from": "A", "to": "B"})
    solution = adjust.solve(adjust.from_dict(data))     # points only: landmarks need no start
    assert solution.redundancy >= 0


def test_exact_data_give_a_json_document_without_nan(tmp_path):
    import json
    data, _ = _resection()
    path = tmp_path / "exact.json"
    path.write_text(json.dumps(data))
    from adjust.cli import main
    assert main(["solve", str(path), "--json", str(tmp_path / "out.json"), "--quiet"]) == 0
    doc = json.loads((tmp_path / "out.json").read_text())
    assert all(o["studentized"] is None for o in doc["observations"] if not o["uncontrolled"])
