"""Survey networks in space (slope distances, zenith angles, 3-D vectors, instrument and target heights) through
the problem file, the starts, the adjustment and the JSON — against computations written out here."""

import json

import numpy as np
import pytest

import adjust
from adjust.cli import main
from adjust.errors import ProblemError
from adjust.models.approximate import approximate_points, lines_in_space
from adjust.problem.gama import gkf_to_dict, y_sign

CONTROL = {"A": (0.0, 0.0, 100.0), "B": (1000.0, 0.0, 102.0), "C": (0.0, 1000.0, 98.0)}
TRUTH = np.array([400.0, 380.0, 131.5])
SIGMA_S, SIGMA_Z = 0.003, 1e-5                   # m, rad
HI, HT = 1.55, 1.70                              # instrument height at P, target height at the control [m]


def _line(a, b, hi=0.0, ht=0.0):
    return b + np.array([0.0, 0.0, ht]) - a - np.array([0.0, 0.0, hi])


def _observations(point):
    """Exact s and ζ from P (instrument HI) to each control point (target HT)."""
    out = []
    for name, c in CONTROL.items():
        d = _line(point, np.array(c), HI, HT)
        out.append((name, float(np.linalg.norm(d)), float(np.arccos(d[2] / np.linalg.norm(d)))))
    return out


def _problem(point=TRUTH, start=True):
    rows = _observations(point)
    data = {"landmarks": [{"id": k, "xy": list(v[:2]), "z": v[2], "fixed": True} for k, v in CONTROL.items()],
            "stations": [{"id": "P", **({"xy0": [390.0, 390.0], "z0": 130.0} if start else {})}],
            "slope_distances": [{"from": "P", "to": k, "value": s, "sigma": SIGMA_S, "instrument_height": HI,
                                 "target_height": HT} for k, s, _ in rows],
            "zenith_angles": [{"from": "P", "to": k, "value": np.degrees(z), "unit": "deg",
                               "sigma": np.degrees(SIGMA_Z), "instrument_height": HI, "target_height": HT}
                              for k, _, z in rows]}
    return data


def _dense_covariance(point):
    """(AᵀPA)⁻¹ over (x, y, z) of P, A by central differences of the observation equations written above."""
    def f(p):
        return np.concatenate([[s for _, s, _ in _observations(p)], [z for _, _, z in _observations(p)]])
    h = 1e-4
    a = np.column_stack([(f(point + h * e) - f(point - h * e)) / (2 * h) for e in np.eye(3)])
    weights = np.diag([SIGMA_S ** -2] * 3 + [SIGMA_Z ** -2] * 3)
    return np.linalg.inv(a.T @ weights @ a)


def test_a_free_station_from_slope_distances_and_zenith_angles_with_heights_above_the_marks():
    solution = adjust.solve(adjust.from_dict(_problem()))
    station = solution.stations["P"]
    assert np.allclose([*station.xy, station.z], TRUTH, rtol=0, atol=1e-6)
    blocks = ["station:P", "station:P:z"]
    cov = np.block([[solution.adjustment.covariance(a, b) for b in blocks] for a in blocks])
    reference = _dense_covariance(TRUTH)
    # central differences of h = 0.1 mm on lines of ~500 m: relative error ~ (h/s)² ≪ 1e-6
    assert np.allclose(cov, reference, rtol=1e-6, atol=1e-6 * np.abs(reference).max())
    assert solution.redundancy == 3


def test_the_station_without_a_start_gets_one_from_the_lines():
    solution = adjust.solve(adjust.from_dict(_problem(start=False)))
    assert np.allclose([*solution.stations["P"].xy, solution.stations["P"].z], TRUTH, rtol=0, atol=1e-6)
    assert "approximate coordinates" in solution.initial["P"]["source"]


def test_a_vector_from_a_held_point_gives_the_point_and_its_covariance():
    cov = [[4e-6, 1e-6, 0.5e-6], [1e-6, 9e-6, -1e-6], [0.5e-6, -1e-6, 16e-6]]
    data = {"landmarks": [{"id": "A", "xy": [100.0, 200.0], "z": 50.0, "fixed": True}],
            "stations": [{"id": "P"}],
            "vectors": [{"from": "A", "to": "P", "dxyz": [10.0, -20.0, 3.0], "cov": cov}]}
    solution = adjust.solve(adjust.from_dict(data))
    p = solution.stations["P"]
    assert np.allclose([*p.xy, p.z], [110.0, 180.0, 53.0], atol=1e-9)
    blocks = ["station:P", "station:P:z"]
    got = np.block([[solution.adjustment.covariance(a, b) for b in blocks] for a in blocks])
    assert np.allclose(got, cov, rtol=1e-10)                 # P = A + d: Σ_P = Σ_d
    assert solution.initial["P"]["source"] == "approximate coordinates (coordinate difference)"


def test_json_rows_carry_the_axis_and_the_heights_above_the_marks(tmp_path):
    path, out = tmp_path / "space.json", tmp_path / "out.json"
    data = _problem()
    data["vectors"] = [{"from": "A", "to": "P", "dxyz": list(TRUTH - np.array(CONTROL["A"])), "sigma": 0.01}]
    path.write_text(json.dumps(data))
    assert main(["solve", str(path), "--json", str(out), "--quiet"]) == 0
    rows = json.loads(out.read_text())["observations"]
    assert [r["axis"] for r in rows if r["kind"] == "vector"] == ["x", "y", "z"]
    slope = [r for r in rows if r["kind"] == "slope distance"]
    assert len(slope) == 3 and all(r["instrument_height"] == HI and r["target_height"] == HT for r in slope)


def test_a_face_two_zenith_angle_is_read_as_its_face_one_value():
    data = _problem()
    data["zenith_angles"][0]["value"] = 360.0 - data["zenith_angles"][0]["value"]
    solution = adjust.solve(adjust.from_dict(data))
    assert np.allclose([*solution.stations["P"].xy, solution.stations["P"].z], TRUTH, atol=1e-6)


@pytest.mark.parametrize("change, message", [
    (lambda d: d["zenith_angles"][0].update(value=400.0), "zenith_angles[0].value: a zenith angle is in"),
    (lambda d: d["zenith_angles"][0].update(value=450.0, unit="gon"), "got 450 gon"),
    (lambda d: d["slope_distances"][0].update(value=-1.0), "slope_distances[0].value"),
    (lambda d: d["slope_distances"][0].update(unit="gon"), "slope distances are in metres"),
    (lambda d: d["zenith_angles"][0].update(instrument_height="tall"), "zenith_angles[0].instrument_height"),
    (lambda d: d["landmarks"][0].pop("z"), "landmark 'A' has no z, but slope distances see its height"),
    (lambda d: d["landmarks"][0].update(z0=1.0), "landmarks[0].z0: a start of an unknown height"),
    (lambda d: d.update(vectors=[{"from": "A", "to": "P", "dxyz": [1.0, 2.0], "sigma": 0.01}]), "vectors[0].dxyz"),
])
def test_bad_lines_in_space_are_refused_naming_the_field(change, message):
    data = _problem()
    change(data)
    with pytest.raises(ProblemError, match=message.replace("[", r"\[").replace("]", r"\]")):
        adjust.from_dict(data)


def test_a_held_position_with_an_unknown_height_is_estimated_from_its_start():
    # A held in x, y only: its z0 is a start, the zenith angles and a levelled line find it
    data = _problem()
    data["landmarks"][0] = {"id": "A", "xy": [0.0, 0.0], "fixed": True, "z0": 99.0}
    data["height_differences"] = [{"from": "A", "to": "B", "value": 2.0, "sigma": 0.001}]
    solution = adjust.solve(adjust.from_dict(data))
    assert solution.adjustment.value("landmark:A:z")[0] == pytest.approx(100.0, abs=1e-6)
    assert solution.adjustment.adjustment.blocks["landmark:A:z"].status == "free"


def test_lines_in_space_reduce_to_horizontal_distances_and_height_differences():
    s, zenith, offset = 500.0, np.radians(80.0), 0.15
    distances, heights = lines_in_space([("A", "P", s, offset)], [("A", "P", zenith, offset), ("P", "Q", zenith, 0.0)],
                                        [], [("A", "R", (1.0, 2.0, 3.0))], positions={"P": (0, 0), "Q": (30, 40)})
    assert distances == [("A", "P", pytest.approx(s * np.sin(zenith)))]
    assert heights == [("A", "P", pytest.approx(s * np.cos(zenith) - offset)),
                       ("P", "Q", pytest.approx(50.0 / np.tan(zenith))), ("A", "R", 3.0)]


def test_coordinate_differences_chain_from_a_known_point():
    found, missing = approximate_points({"A": (0.0, 0.0)}, ["P", "Q"],
                                        differences=[("P", "Q", (1.0, 1.0)), ("A", "P", (5.0, -2.0))])
    assert missing == [] and np.allclose(found["Q"][0], [6.0, -1.0]) and found["Q"][1] == "coordinate difference"


@pytest.mark.parametrize("axes, angles, sign", [("ne", "left-handed", 1.0), ("en", "left-handed", -1.0),
                                                ("en", "right-handed", 1.0), ("ne", "right-handed", -1.0),
                                                ("sw", "left-handed", 1.0), ("ws", "left-handed", -1.0)])
def test_gama_negates_y_where_its_axes_and_angles_differ_in_handedness(axes, angles, sign):
    assert y_sign(axes, angles) == sign


def _gkf(body, axes="ne", angles="left-handed"):
    return (f'<gama-local xmlns="http://www.gnu.org/software/gama/gama-local"><network axes-xy="{axes}" '
            f'angles="{angles}"><points-observations zenith-angle-stdev="10">'
            f'<point id="A" x="0" y="0" z="100" fix="xyz"/><point id="B" x="0" y="1000" z="110" fix="xy" adj="z"/>'
            f'<point id="P" adj="xyz"/>{body}</points-observations></network></gama-local>')


def test_gama_space_observations_their_heights_and_a_held_position_with_an_unknown_height():
    data, _ = gkf_to_dict(_gkf('<obs from="P" from_dh="1.5"><s-distance to=" A" val="500.1" stdev="2"/>'
                               '<z-angle to="A" val="110.0" to_dh="1.7"/><z-angle to="B" val="98.0" from_dh="1.2"/>'
                               '</obs><height-differences><dh from="A" to="B" val="10.2" stdev="1"/>'
                               '</height-differences>', angles="right-handed"))
    slope, = data["slope_distances"]
    assert slope == {"from": "P", "to": "A", "value": 500.1, "instrument_height": 1.5, "target_height": 0.0,
                     "sigma": pytest.approx(0.002)}       # the <obs>'s from_dh, the id " A" trimmed
    first, second = data["zenith_angles"]
    assert first["value"] == 110.0 and first["unit"] == "gon"        # not turned: zenith angles have no hand
    assert (first["instrument_height"], first["target_height"]) == (1.5, 1.7)
    assert second["instrument_height"] == 1.2 and second["sigma"] == pytest.approx(0.001)   # 10 cc
    b = next(lm for lm in data["landmarks"] if lm["id"] == "B")
    assert b["z0"] == 110.0 and b["fixed"] is True                    # held in x, y; z a start


def test_gama_vectors_turn_into_east_north_with_their_covariance_in_gamas_internal_axes():
    body = ('<vectors><vec from="A" to="P" dx="3" dy="4" dz="5"/><cov-mat dim="3" band="2">'
            '4 1 2 9 3 16</cov-mat></vectors>')
    for angles, flip in (("left-handed", -1.0), ("right-handed", 1.0)):
        data, _ = gkf_to_dict(_gkf(body, axes="en", angles=angles))
        vector, = data["vectors"]
        assert vector["dxyz"] == [3.0, 4.0, 5.0]                # en: x east, y north already
        # Gama reads the <cov-mat> in (x, y·s, z), s = y_sign: the y covariances flip where s = −1
        assert np.allclose(np.array(vector["cov"]) * 1e6, [[4, flip * 1, 2], [flip * 1, 9, flip * 3],
                                                           [2, flip * 3, 16]])


# ---------------------------------------------------------------- a frame photo and a total station
CAMERA = {"xy": np.array([0.0, 0.0]), "z": 100.0, "attitude": np.radians([70.0, 6.0, 2.0]),
          "interior": np.array([2000.0, 1500.0, 1000.0])}
INSTRUMENT = np.array([60.0, -40.0, 101.0])          # the total station's mark, held
BACKSIGHT = np.array([60.0, 960.0, 0.0])             # a held point its set of directions sees (x, y only)
MAP_SIGMA, PIXEL_SIGMA = 2.0, 1.0                    # m (landmarks from a map, x, y and z), px


def _scene():
    """Eight façade points 80–200 m from the camera, in its view."""
    rng = np.random.default_rng(7)
    bearings = np.radians(70.0 + np.linspace(-25, 25, 8))
    distance = rng.uniform(80.0, 200.0, 8)
    xy = np.column_stack([distance * np.cos(bearings), distance * np.sin(bearings)])
    return xy, rng.uniform(95.0, 140.0, 8)


def _photo_and_survey(rng):
    """The problem with noise drawn from ``rng``: map positions (σ 2 m), pixels (σ 1 px), the total station's
    directions, slope distances and zenith angles (σ 0.3 mgon, 2 mm, 0.3 mgon) from the held mark T."""
    from adjust.models.tilted import TiltedPhoto
    xy, z = _scene()
    blocks = [CAMERA["xy"], np.array([CAMERA["z"]]), CAMERA["attitude"], CAMERA["interior"], np.array([0.0])]
    for p, h in zip(xy, z):
        blocks += [p, np.array([h])]
    uv = TiltedPhoto(8, curvature=0.0).predict(*blocks).reshape(-1, 2) + PIXEL_SIGMA * rng.normal(size=(8, 2))
    ids = [f"S{i + 1}" for i in range(8)]
    lines = [np.array([*p, h]) - INSTRUMENT for p, h in zip(xy, z)]
    gon = np.pi / 200
    directions = {k: float(np.degrees(np.arctan2(d[0], d[1])) % 360 / 0.9 + 0.3e-3 * rng.normal())
                  for k, d in zip(ids + ["R"], lines + [BACKSIGHT - INSTRUMENT])}      # R orients the set
    noisy_map = np.column_stack([xy, z]) + MAP_SIGMA * rng.normal(size=(8, 3))
    return {"landmarks": [{"id": "T", "xy": list(INSTRUMENT[:2]), "z": INSTRUMENT[2], "fixed": True},
                          {"id": "R", "xy": list(BACKSIGHT[:2]), "fixed": True}] +
            [{"id": k, "xy": list(m[:2]), "sigma": MAP_SIGMA, "z": m[2], "sigma_z": MAP_SIGMA}
             for k, m in zip(ids, noisy_map)],
            "stations": [{"id": "cam", "xy0": [1.0, -1.0], "z0": 101.0}],
            "photos": [{"id": "facade", "station": "cam", "camera": "frame", "sigma": PIXEL_SIGMA,
                        "focal": 2000.0, "u0": 1500.0, "v0": 1000.0, "earth_curvature": False,
                        "attitude0": [69.0, 5.0, 1.0],
                        "u": {k: float(a) for k, a in zip(ids, uv[:, 0])},
                        "v": {k: float(b) for k, b in zip(ids, uv[:, 1])}}],
            "directions": [{"station": "T", "unit": "gon", "sigma": 0.3e-3, "values": directions}],
            "slope_distances": [{"from": "T", "to": k, "value": float(np.linalg.norm(d) + 0.002 * rng.normal()),
                                 "sigma": 0.002} for k, d in zip(ids, lines)],
            "zenith_angles": [{"from": "T", "to": k, "unit": "gon", "sigma": 0.3e-3,
                               "value": float(np.arccos(d[2] / np.linalg.norm(d)) / gon + 0.3e-3 * rng.normal())}
                              for k, d in zip(ids, lines)]}


def test_a_frame_photo_of_points_measured_by_a_total_station_is_one_adjustment():
    solution = adjust.solve(adjust.from_dict(_photo_and_survey(np.random.default_rng(11))))
    assert solution.global_test.passed
    xy, z = _scene()
    # the total station fixes the façade points to mm; their map σ of 2 m no longer counts
    for k in ("S1", "S5"):
        cov = solution.adjustment.covariance(f"landmark:{k}")
        assert np.sqrt(np.max(np.linalg.eigvalsh(cov))) < 0.01
    photo_only = _photo_and_survey(np.random.default_rng(11))
    for key in ("directions", "slope_distances", "zenith_angles"):
        photo_only.pop(key)
    photo_only["landmarks"] = photo_only["landmarks"][2:]
    alone = adjust.solve(adjust.from_dict(photo_only))
    joint = np.sqrt(np.trace(solution.stations["cam"].covariance))
    assert joint < np.sqrt(np.trace(alone.stations["cam"].covariance)) / 5


def test_the_joint_covariance_of_the_camera_holds_in_monte_carlo():
    # 100 draws of every input (pixels, map, total station), fixed seed: the camera's (x, y, z) error in
    # the a-priori covariance is χ²₃ — its mean 3 ± 4·√(6/100), and 95 % inside its 95 % ellipsoid ± 4 binomial
    # σ, 4·√(0.95·0.05/100) = 8.7 %
    from scipy.stats import chi2
    rng = np.random.default_rng(2026)
    statistics = []
    for _ in range(100):
        solution = adjust.solve(adjust.from_dict(_photo_and_survey(rng)))
        station = solution.stations["cam"]
        blocks = ["station:cam", "station:cam:z"]
        cov = np.block([[solution.adjustment.covariance(a, b) for b in blocks] for a in blocks])
        d = np.array([*station.xy, station.z]) - np.array([*CAMERA["xy"], CAMERA["z"]])
        statistics.append(float(d @ np.linalg.solve(cov, d)))
    statistics = np.array(statistics)
    assert abs(statistics.mean() - 3.0) < 4 * np.sqrt(6 / 100)
    inside = np.mean(statistics < chi2.ppf(0.95, 3))
    assert abs(inside - 0.95) < 4 * np.sqrt(0.95 * 0.05 / 100)


def test_a_fix_in_space_and_a_vector_of_one_point_combine_by_their_weights():
    fix, fix_cov = np.array([110.01, 179.98, 53.02]), np.array([[9e-4, 1e-4, 2e-4], [1e-4, 9e-4, -1e-4],
                                                                [2e-4, -1e-4, 2.5e-3]])
    vector_cov = np.array([[4e-6, 0.0, 0.0], [0.0, 4e-6, 0.0], [0.0, 0.0, 1e-5]])
    data = {"landmarks": [{"id": "A", "xy": [100.0, 200.0], "z": 50.0, "fixed": True}],
            "stations": [{"id": "P"}],
            "positions": [{"point": "P", "xyz": list(fix), "cov": fix_cov.tolist()}],
            "vectors": [{"from": "A", "to": "P", "dxyz": [10.0, -20.0, 3.0], "cov": vector_cov.tolist()}]}
    solution = adjust.solve(adjust.from_dict(data))
    # two observations of one point: Σ = (Σ₁⁻¹ + Σ₂⁻¹)⁻¹, x = Σ (Σ₁⁻¹ x₁ + Σ₂⁻¹ x₂)
    w1, w2 = np.linalg.inv(fix_cov), np.linalg.inv(vector_cov)
    cov = np.linalg.inv(w1 + w2)
    x = cov @ (w1 @ fix + w2 @ np.array([110.0, 180.0, 53.0]))
    p = solution.stations["P"]
    assert np.allclose([*p.xy, p.z], x, rtol=0, atol=1e-9)
    blocks = ["station:P", "station:P:z"]
    assert np.allclose(np.block([[solution.adjustment.covariance(a, b) for b in blocks] for a in blocks]), cov,
                       rtol=1e-9)
    rows = [r for r in solution.to_dict()["observations"] if r["kind"] == "space position"]
    assert [r["axis"] for r in rows] == ["x", "y", "z"] and solution.redundancy == 3


def test_a_position_gives_xy_or_xyz():
    data = _problem()
    data["positions"] = [{"point": "P", "xy": [1.0, 2.0], "xyz": [1.0, 2.0, 3.0], "sigma": 1.0}]
    with pytest.raises(ProblemError, match=r"positions\[0\]: give xy .* or xyz"):
        adjust.from_dict(data)
