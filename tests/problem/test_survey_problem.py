"""Survey sections in problem files: resection, photo + GNSS, bad input."""

import json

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
    rows = [o for o in solution.observations if o.kind == "direction"]
    assert len(rows) == 3 and rows[0].unit == "gon" and rows[0].points == ("P", "A")
    assert abs(rows[0].residual) < 1e-9
    assert any(o.kind == "distance" for o in solution.observations)
    assert "direction" in solution.summary()


def test_noisy_resection_statistics():
    data, truth = _resection(noise=1.0)
    solution = adjust.solve(adjust.from_dict(data))
    assert solution.global_test is not None and solution.sigma0_post is not None
    numbers = [o.redundancy_number for o in solution.observations]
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
    assert [o.axis for o in fixed.observations if o.kind == "position"] == ["x", "y"]


def test_bearing_convention_in_files_is_clockwise_from_north():
    data, _ = _resection()
    data["azimuths"] = [{"from": "P", "to": "A", "unit": "deg", "sigma": 0.01,
                         "value": float(np.degrees(bearing(np.array([1000.0 - 1500.0, 2000.0 - 1100.0]))[0][0]))}]
    solution = adjust.solve(adjust.from_dict(data))
    azimuth = [o for o in solution.observations if o.kind == "azimuth"][0]
    assert abs(azimuth.residual) < 1e-6 and solution.redundancy == 2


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


# ------------------------------------------------------------------ distance instruments
PILLARS = {"P0": [0.0, 0.0], "P1": [30.0, 0.4], "P2": [110.0, -0.3], "P3": [260.0, 0.8], "P4": [480.0, 0.1]}


def _calibration(true_scale=1 + 40e-6, true_constant=0.0123, sigma=0.001, seed=11, **instrument):
    """An EDM calibration baseline: fixed pillars, all distances between them by one instrument."""
    rng = np.random.default_rng(seed)
    names = list(PILLARS)
    pairs = [(a, b) for i, a in enumerate(names) for b in names[i + 1:]]
    true = np.array([np.linalg.norm(np.subtract(PILLARS[b], PILLARS[a])) for a, b in pairs])
    observed = true_scale * true + true_constant + sigma * rng.normal(size=len(true))
    data = {"landmarks": [{"id": k, "xy": v, "fixed": True} for k, v in PILLARS.items()],
            "instruments": [{"id": "EDM1", "estimate": ["scale", "constant"], **instrument}],
            "distances": [{"from": a, "to": b, "value": float(d), "sigma": sigma, "instrument": "EDM1"}
                          for (a, b), d in zip(pairs, observed)]}
    return data, true, observed


def test_instrument_scale_and_constant_equal_a_linear_regression():
    # with the pillars fixed, d = m·D + k is linear in (m, k): weighted least squares of [D, 1] is the
    # independent computation (same σ for all: W = I/σ²)
    data, true, observed = _calibration()
    solution = adjust.solve(adjust.from_dict(data))
    design = np.column_stack([true, np.ones_like(true)])
    estimate = np.linalg.lstsq(design, observed, rcond=None)[0]
    covariance = 0.001 ** 2 * np.linalg.inv(design.T @ design)
    edm = solution.instruments["EDM1"]
    assert solution.redundancy == len(true) - 2
    # one Gauss-Newton step solves a linear model; the iteration stops at |Δ| ≤ xtol, far below σ (1e-5)
    assert np.allclose([edm["scale"]["value"], edm["constant"]["value"]], estimate, rtol=0, atol=1e-10)
    assert np.isclose(edm["scale"]["sigma"], np.sqrt(covariance[0, 0]), rtol=1e-9)
    assert np.isclose(edm["constant"]["sigma"], np.sqrt(covariance[1, 1]), rtol=1e-9)
    assert edm["scale"]["status"] == "free"
    assert all(o.instrument == "EDM1" for o in solution.observations)
    assert "EDM1" in solution.summary() and "EDM1" in json.dumps(solution.to_dict())


def test_a_calibrated_constant_is_a_prior():
    # σ_constant from a calibration: one more (pseudo-)observation row [0, 1] = k0 with weight 1/σ_k²
    data, true, observed = _calibration(true_constant=0.0123, sigma_constant=0.0005, constant=0.0120)
    solution = adjust.solve(adjust.from_dict(data))
    design = np.vstack([np.column_stack([true, np.ones_like(true)]) / 0.001, [0.0, 1.0 / 0.0005]])
    rhs = np.concatenate([observed / 0.001, [0.0120 / 0.0005]])
    estimate = np.linalg.lstsq(design, rhs, rcond=None)[0]
    edm = solution.instruments["EDM1"]
    assert np.allclose([edm["scale"]["value"], edm["constant"]["value"]], estimate, rtol=0, atol=1e-10)
    assert np.isclose(edm["constant"]["sigma"], np.sqrt(np.linalg.inv(design.T @ design)[1, 1]), rtol=1e-9)
    assert edm["constant"]["status"] == "stochastic" and solution.redundancy == len(true) - 1


def test_a_held_instrument_changes_the_observation_equation():
    # estimate only the constant, hold a known scale of +100 ppm: the constant absorbs nothing of it
    data, true, _ = _calibration(true_scale=1 + 100e-6, true_constant=0.02, sigma=1e-6)
    data["instruments"][0].update({"estimate": ["constant"], "scale": 1 + 100e-6})
    solution = adjust.solve(adjust.from_dict(data))
    edm = solution.instruments["EDM1"]
    assert edm["scale"]["status"] == "fixed" and edm["scale"]["sigma"] == 0.0
    assert abs(edm["constant"]["value"] - 0.02) < 5 * edm["constant"]["sigma"]


# ------------------------------------------------------------------ coordinate differences
def test_two_gnss_baselines_give_their_weighted_mean():
    # S from A + Δ1 and from B + Δ2 (full 2×2 covariances): x̂ = (Σ1⁻¹ + Σ2⁻¹)⁻¹ (Σ1⁻¹ s1 + Σ2⁻¹ s2)
    a, b = np.array([100.0, 200.0]), np.array([900.0, -50.0])
    d1, d2 = np.array([400.02, 150.01]), np.array([-399.99, 399.97])
    c1, c2 = np.array([[4e-4, 1e-4], [1e-4, 9e-4]]), np.array([[1e-4, -2e-5], [-2e-5, 2.5e-4]])
    data = {"landmarks": [{"id": "A", "xy": a.tolist(), "fixed": True}, {"id": "B", "xy": b.tolist(), "fixed": True}],
            "stations": [{"id": "S", "xy0": [500.0, 350.0]}],
            "coordinate_differences": [{"from": "A", "to": "S", "dxy": d1.tolist(), "cov": c1.tolist()},
                                       {"from": "B", "to": "S", "dxy": d2.tolist(), "cov": c2.tolist()}]}
    solution = adjust.solve(adjust.from_dict(data))
    data["stations"] = [{"id": "S"}]     # without xy0 the station starts from the mean of A + Δ1 and B + Δ2
    started = adjust.solve(adjust.from_dict(data))
    assert started.initial["S"]["source"] == "coordinate difference"
    assert np.allclose(started.initial["S"]["xy"], (a + d1 + b + d2) / 2)
    assert np.allclose(started.stations["S"].xy, solution.stations["S"].xy, rtol=0, atol=1e-9)
    w1, w2 = np.linalg.inv(c1), np.linalg.inv(c2)
    cov = np.linalg.inv(w1 + w2)
    assert np.allclose(solution.stations["S"].xy, cov @ (w1 @ (a + d1) + w2 @ (b + d2)), rtol=0, atol=1e-9)
    assert np.allclose(solution.stations["S"].covariance, cov, rtol=1e-9)
    rows = [o for o in solution.observations if o.kind == "coordinate difference"]
    assert [o.axis for o in rows] == ["x", "y", "x", "y"] and rows[0].points == ("A", "S")
    assert solution.redundancy == 2


@pytest.mark.parametrize("change, message", [
    (lambda d: d["distances"][0].update({"instrument": "EDM9"}), "distances[0].instrument: unknown instrument 'EDM9'"),
    (lambda d: d["instruments"].append({"id": "EDM2"}), "instruments[1].id: no distance uses instrument 'EDM2'"),
    (lambda d: d["instruments"][0].update({"estimate": ["zero"]}), "instruments[0].estimate: expected a list"),
    (lambda d: d["instruments"][0].update({"estimate": ["scale"], "sigma_constant": 0.001}),
     "instruments[0].sigma_constant: given, but 'constant' is not in 'estimate'"),
    (lambda d: d["instruments"][0].update({"scale": 0.0}), "instruments[0].scale: must be positive"),
    (lambda d: d["instruments"][0].update({"estimate": [["scale"]]}), "instruments[0].estimate: expected a list"),
    (lambda d: d["instruments"][0].update({"id": "none"}), "instruments[0].id: 'none' is reserved"),
    (lambda d: d["instruments"].append(dict(d["instruments"][0])), "instruments[1].id: duplicate instrument id"),
    (lambda d: d.update({"coordinate_differences": [{"from": "P0", "to": "P0", "dxy": [1.0, 2.0], "sigma": 0.01}]}),
     "the points of a coordinate difference must differ"),
    (lambda d: d.update({"coordinate_differences": [{"from": "P0", "to": "P1", "dxy": [1.0], "sigma": 0.01}]}),
     "coordinate_differences[0].dxy: expected a list of 2"),
    (lambda d: d.update({"coordinate_differences": [{"from": "P0", "to": "P1", "dxy": [1.0, 2.0]}]}),
     "coordinate_differences[0]: missing field: give 'sigma' or 'cov'"),
])
def test_bad_instrument_and_baseline_input(change, message):
    data, _, _ = _calibration()
    change(data)
    with pytest.raises(ProblemError, match=message.replace("[", r"\[").replace("]", r"\]")):
        adjust.from_dict(data)


# ------------------------------------------------------------------ datum
NETWORK = {"A": [0.0, 0.0], "B": [400.0, 30.0], "C": [380.0, 350.0], "D": [20.0, 420.0], "E": [210.0, 190.0]}
LINES = [("A", "B"), ("B", "C"), ("C", "D"), ("D", "A"), ("A", "E"), ("B", "E"), ("C", "E"), ("D", "E"), ("A", "C")]


def _network(fixed=(), seed=3):
    """A trilateration network (9 distances, σ = 5 mm); ``fixed`` points become fixed landmarks."""
    rng = np.random.default_rng(seed)
    distances = [{"from": a, "to": b, "sigma": 0.005, "value": float(np.linalg.norm(np.subtract(NETWORK[b], NETWORK[a]))
                                                                    + 0.005 * rng.normal())} for a, b in LINES]
    data = {"stations": [{"id": k, "xy0": [v[0] + 0.3, v[1] - 0.2]} for k, v in NETWORK.items() if k not in fixed],
            "distances": distances}
    if fixed:
        data["landmarks"] = [{"id": k, "xy": NETWORK[k], "fixed": True} for k in fixed]
    return data


def _azimuth(a, b):
    return float(np.degrees(bearing(np.subtract(NETWORK[b], NETWORK[a]))[0][0]))


@pytest.mark.parametrize("extra, free", [
    ({}, "rotation, translation in x and y"),
    ({"positions": [{"point": "A", "xy": [0.0, 0.0], "sigma": 0.01}]}, "its rotation;"),
])
def test_a_network_without_datum_fails_with_exit_3_and_says_why(tmp_path, capsys, extra, free):
    from adjust.cli import main
    path = tmp_path / "free.json"
    path.write_text(json.dumps({**_network(), **extra}))
    assert main(["solve", str(path)]) == 3
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "the network has no datum" in err and free in err and "fixed = true" in err


def test_directions_alone_leave_the_scale_free():
    data = {"stations": [{"id": k, "xy0": v} for k, v in NETWORK.items()],
            "directions": [{"station": s, "unit": "deg", "sigma": 0.001,
                            "values": {t: _azimuth(s, t) for t in NETWORK if t != s}} for s in ("A", "B", "C")]}
    with pytest.raises(adjust.SingularConfigurationError, match="rotation, scale, translation in x and y; .*"
                                                                "a distance fixes the scale"):
        adjust.solve(adjust.from_dict(data))


def test_minimal_constraints_leave_the_shape_and_sigma0_unchanged():
    # Two datums, each a held point and an azimuth from it (minimally constrained: the azimuth is not
    # redundant, its residual is 0 whatever its σ): everything estimable — adjusted distances, σ̂0 — is
    # the same; only the coordinates move as a whole (a rotation and a translation).
    solutions = []
    for held, towards in (("A", "B"), ("C", "E")):
        data = _network(fixed=(held,))
        data["azimuths"] = [{"from": held, "to": towards, "unit": "deg", "sigma": 1.0, "value": _azimuth(held, towards)}]
        solutions.append(adjust.solve(adjust.from_dict(data)))
    shapes = []
    for solution in solutions:
        xy = {k: (solution.stations[k].xy if k in solution.stations else solution.problem.landmarks[k].xy)
              for k in NETWORK}
        shapes.append([np.linalg.norm(xy[a] - xy[b]) for a in NETWORK for b in NETWORK if a < b])
        azimuth = [o for o in solution.observations if o.kind == "azimuth"][0]
        # r = 1 − h_ii is 0 up to the rounding of the hat matrix, ε·κ of the equilibrated normal matrix
        # (κ ≈ 4.5e7 here: ~1e-8), of either sign
        rounding = np.finfo(float).eps * solution.adjustment.normal_equations.condition_number
        assert abs(azimuth.residual) < 1e-9 and abs(azimuth.redundancy_number) <= rounding
    assert solutions[0].redundancy == solutions[1].redundancy == len(LINES) - 7
    assert np.isclose(solutions[0].sigma0_post, solutions[1].sigma0_post, rtol=1e-9)
    # the two converge to xtol·σ (≪ 1e-6 m): the shapes agree far below the 5 mm of the distances
    assert np.allclose(shapes[0], shapes[1], rtol=0, atol=1e-6)


def test_a_survey_network_needs_no_landmarks():
    data = _network()
    data["positions"] = [{"point": "A", "xy": [0.0, 0.0], "sigma": 0.01},
                         {"point": "C", "xy": NETWORK["C"], "sigma": 0.01}]
    solution = adjust.solve(adjust.from_dict(data))
    assert solution.redundancy == len(LINES) + 4 - 10 and not solution.landmarks


def test_residuals_far_above_rounding_are_studentized():
    # the rounding floor of vᵀPv ((16 ε)² ‖L⁻¹ l‖², engine.result) is ~1e-18 here: a noise of 1e-6 of
    # the σ (vᵀPv ~ 1e-12) is data, not rounding, and gets its τ
    data, _ = _resection(noise=1e-3)
    solution = adjust.solve(adjust.from_dict(data))
    assert solution.adjustment.rounding_floor < 1e-15 < solution.adjustment.weighted_sum_of_squares
    assert all(o["studentized"] is not None for o in solution.to_dict()["observations"] if not o["uncontrolled"])


def test_a_set_pointing_at_a_target_twice_is_a_list_of_pairs():
    data, truth = _resection()
    values = data["directions"][0]["values"]
    twice = [[k, v] for k, v in values.items()] + [["A", values["A"] + 2e-3]]     # A again, 2 mgon off
    data["directions"][0]["values"] = twice
    solution = adjust.solve(adjust.from_dict(data))
    rows = [o for o in solution.observations if o.kind == "direction"]
    assert [r.points[1] for r in rows] == ["A", "B", "C", "A"]
    # the two pointings at A share the orientation: their residuals split the 2 mgon (equal weights)
    assert rows[3].residual - rows[0].residual == pytest.approx(-2e-3, abs=1e-9)
    assert solution.redundancy == 2


@pytest.mark.parametrize("values, message", [
    ([["A", 1.0]], "a set needs at least two directions"),
    ([["A", 1.0], ["B"]], r"directions\[0\]\.values\[1\]: expected \[target, value\]"),
    ([["A", 1.0], ["nowhere", 2.0]], r"directions\[0\]\.values\[1\]: unknown point 'nowhere'"),
    ([["A", 1.0], ["B", "x"]], r"directions\[0\]\.values\[1\]"),
])
def test_bad_pairs_of_a_set_are_refused_naming_the_pair(values, message):
    data, _ = _resection()
    data["directions"][0]["values"] = values
    with pytest.raises(ProblemError, match=message):
        adjust.from_dict(data)


def _angles_problem(rho):
    """A free point P from three angles at P between fixed points, correlated by ``rho`` (adjacent angles share
    a pointing); exact values from the truth plus a fixed disturbance."""
    points = {"A": np.array([1000.0, 2000.0]), "B": np.array([2500.0, 1500.0]), "C": np.array([1800.0, 300.0]),
              "D": np.array([600.0, 700.0])}
    truth = np.array([1500.0, 1100.0])
    pairs = [("A", "B"), ("B", "C"), ("C", "D")]
    values = [_angle(truth, points[a], points[b]) + d for (a, b), d in zip(pairs, (2e-5, -1e-5, 3e-5))]
    data = {"landmarks": [{"id": k, "xy": list(v), "fixed": True} for k, v in points.items()],
            "stations": [{"id": "P", "xy0": [1450.0, 1150.0]}],
            "angles": [{"at": "P", "from": a, "to": b, "value": float(v), "unit": "rad", "sigma": 1e-5}
                       for (a, b), v in zip(pairs, values)],
            "correlations": [{"observations": ["angles[0]", "angles[1]", "angles[2]"],
                              "correlation": [[1.0, rho, 0.0], [rho, 1.0, rho], [0.0, rho, 1.0]]}]}
    return data, points, pairs, np.array(values)


def _angle(p, a, b):
    ta, tb = np.arctan2(*(a - p)), np.arctan2(*(b - p))
    return float(np.mod(tb - ta, 2 * np.pi))


def test_correlated_angles_are_the_dense_generalised_least_squares():
    data, points, pairs, values = _angles_problem(-0.5)
    solution = adjust.solve(adjust.from_dict(data))
    # generalised least squares written out: Gauss-Newton on f(p) = the three angles, Σ = D ρ D
    sigma = 1e-5 * np.array([[1.0, -0.5, 0.0], [-0.5, 1.0, -0.5], [0.0, -0.5, 1.0]]) * 1e-5
    weight = np.linalg.inv(sigma)
    p = np.array([1450.0, 1150.0])
    for _ in range(8):
        f = np.array([_angle(p, points[a], points[b]) for a, b in pairs])
        h = 1e-3
        jac = np.column_stack([(np.array([_angle(p + h * e, points[a], points[b]) for a, b in pairs]) -
                                np.array([_angle(p - h * e, points[a], points[b]) for a, b in pairs])) / (2 * h)
                               for e in np.eye(2)])
        p = p + np.linalg.solve(jac.T @ weight @ jac, jac.T @ weight @ (values - f))
    covariance = np.linalg.inv(jac.T @ weight @ jac)
    assert np.allclose(solution.stations["P"].xy, p, rtol=0, atol=1e-7)
    # central differences of 1 mm on lines of ~600 m: relative error ~ (h/s)² ≈ 3e-12
    assert np.allclose(solution.stations["P"].covariance, covariance, rtol=1e-6)
    rows = [o for o in solution.observations if o.kind == "angle"]
    residuals = (values - np.array([_angle(p, points[a], points[b]) for a, b in pairs]))
    assert np.allclose([r.residual for r in rows], -residuals, rtol=0, atol=1e-10)   # v = adjusted − observed
    uncorrelated = adjust.solve(adjust.from_dict(_angles_problem(0.0)[0]))
    assert not np.allclose(uncorrelated.stations["P"].covariance, solution.stations["P"].covariance, rtol=1e-3)


@pytest.mark.parametrize("change, message", [
    (lambda c: c.update(observations=["angles[0]"]), r"correlations\[0\]\.observations: expected two or more"),
    (lambda c: c.update(observations=["angles[0]", "angles[7]", "angles[2]"]),
     r"correlations\[0\]\.observations\[1\]: no survey entry 'angles\[7\]'"),
    (lambda c: c.update(correlation=[[1.0, 0.2], [0.2, 1.0]]), r"correlations\[0\]\.correlation: expected a 3×3"),
    (lambda c: c.update(correlation=[[2.0, 0, 0], [0, 1.0, 0], [0, 0, 1.0]]), "a unit diagonal"),
    (lambda c: c.update(correlation=[[1.0, 0.9, 0.9], [0.9, 1.0, -0.9], [0.9, -0.9, 1.0]]), "not positive definite"),
])
def test_bad_correlations_are_refused_naming_the_field(change, message):
    data, *_ = _angles_problem(0.3)
    change(data["correlations"][0])
    with pytest.raises(ProblemError, match=message):
        adjust.from_dict(data)


def test_an_observation_in_two_clusters_is_refused():
    data, *_ = _angles_problem(0.3)
    data["correlations"].append({"observations": ["angles[2]", "angles[1]"], "correlation": [[1, 0], [0, 1]]})
    with pytest.raises(ProblemError, match=r"correlations\[1\]\.observations\[0\]: angles\[2\] is already in "
                                           r"correlations\[0\]"):
        adjust.from_dict(data)


def test_a_correlation_that_contradicts_an_entrys_own_is_refused():
    # the set's three directions are uncorrelated by its own σ; a cluster may not correlate them
    data, _ = _resection()
    rho = np.eye(4)
    rho[0, 3] = rho[3, 0] = 0.2                     # a direction with the distance: allowed
    data["correlations"] = [{"observations": ["directions[0]", "distances[0]"], "correlation": rho.tolist()}]
    assert adjust.solve(adjust.from_dict(data)).redundancy == 1
    rho[0, 1] = rho[1, 0] = 0.3                     # two directions of the set: its own correlation is 0
    data["correlations"][0]["correlation"] = rho.tolist()
    with pytest.raises(ProblemError, match=r"correlations\[0\]\.correlation: its block of directions\[0\] differs "
                                           r"from that entry's own correlation"):
        adjust.from_dict(data)
