"""Levelling networks (height differences on 1-D height blocks) through the whole path: the problem file, the
solver's starts and datum, the solution's heights, its JSON and report — against dense computations."""

import json

import numpy as np
import pytest

import adjust
from adjust.cli import main
from adjust.errors import ProblemError
from adjust.problem.gama import gkf_to_dict

#: a loop from a held benchmark over A and B (z_to − z_from [m], σ [m])
LINES = [("BM", "A", 1.234, 0.002), ("A", "B", -0.512, 0.002), ("B", "BM", -0.716, 0.003), ("BM", "B", 0.721, 0.004)]


def _problem(bm=None, datum=None, datum_points=None):
    stations = [{"id": "BM", **(bm if bm is not None else {"z": 100.0})}, {"id": "A"}, {"id": "B"}]
    data = {"stations": stations,
            "height_differences": [{"from": a, "to": b, "value": v, "sigma": s} for a, b, v, s in LINES]}
    if datum:
        data["datum"] = datum
    if datum_points:
        data["datum_points"] = datum_points
    return adjust.from_dict(data)


def _design(points):
    """A (n × len(points)), l and P of the lines, the points not in ``points`` held at z = 100 (BM)."""
    a = np.zeros((len(LINES), len(points)))
    known = np.zeros(len(LINES))
    for row, (f, t, _, _) in enumerate(LINES):
        for point, sign in ((t, 1.0), (f, -1.0)):
            if point in points:
                a[row, points.index(point)] += sign
            else:
                known[row] += sign * 100.0
    values = np.array([v for *_, v, _ in LINES]) - known
    weights = np.diag([1 / s ** 2 for *_, s in LINES])
    return a, values, weights


def test_a_held_benchmark_gives_the_dense_least_squares_heights_and_covariance():
    solution = adjust.solve(_problem())
    a, l, p = _design(["A", "B"])
    q = np.linalg.inv(a.T @ p @ a)
    z = q @ a.T @ p @ l
    v = a @ z - l
    ratio = np.sqrt(v @ p @ v / (len(LINES) - 2))
    assert solution.redundancy == 2
    assert np.isclose(solution.sigma0_post, ratio, rtol=1e-12)
    for k, point in enumerate(["A", "B"]):
        height = solution.heights[point]
        assert np.isclose(height.z, z[k], rtol=0, atol=1e-12)
        assert np.isclose(height.sigma, np.sqrt(q[k, k]), rtol=1e-12)
        assert np.isclose(height.sigma_post, ratio * np.sqrt(q[k, k]), rtol=1e-12)
    assert solution.heights["BM"].status == "fixed" and solution.heights["BM"].z == 100.0
    cov = solution.adjustment.covariance("station:A:z", "station:B:z")
    assert np.isclose(cov[0, 0], q[0, 1], rtol=1e-12)


def test_an_observed_benchmark_is_a_pseudo_observation_of_its_height():
    solution = adjust.solve(_problem(bm={"z": 100.0, "sigma_z": 0.001}))
    a, l, p = _design(["BM", "A", "B"])              # all three unknown; BM's z a pseudo-observation
    a, l = np.vstack([a, [1.0, 0.0, 0.0]]), np.append(l, 100.0)
    p = np.diag(np.append(np.diag(p), 1 / 0.001 ** 2))
    q = np.linalg.inv(a.T @ p @ a)
    z = q @ a.T @ p @ l
    assert solution.heights["BM"].status == "stochastic"
    for k, point in enumerate(["BM", "A", "B"]):
        assert np.isclose(solution.heights[point].z, z[k], rtol=0, atol=1e-10)
        assert np.isclose(solution.heights[point].sigma, np.sqrt(q[k, k]), rtol=1e-10)


def test_a_free_network_in_the_inner_datum_is_the_pseudo_inverse_and_keeps_the_differences():
    held = adjust.solve(_problem())
    free = adjust.solve(_problem(bm={}, datum="inner"))
    a, _, p = _design(["BM", "A", "B"])
    # minimum norm over all points from the start: the covariance is N⁺ (the minimum-trace inverse)
    pseudo = np.linalg.pinv(a.T @ p @ a)
    blocks = [f"station:{k}:z" for k in ("BM", "A", "B")]
    cov = np.block([[free.adjustment.covariance(r, c) for c in blocks] for r in blocks])
    assert np.allclose(cov, pseudo, rtol=0, atol=1e-12 * np.abs(pseudo).max())
    # the start: BM at 0, the others along the lines; the inner constraint Σ δz = 0 over all points
    start = {"BM": 0.0, "A": 1.234, "B": 0.716}        # B along the first line that reaches it (B → BM)
    assert np.isclose(sum(free.heights[k].z - start[k] for k in start), 0.0, atol=1e-12)
    for k in ("A", "B"):                      # heights differ from the held network's by one constant
        assert np.isclose(free.heights[k].z - free.heights["BM"].z, held.heights[k].z - 100.0, atol=1e-12)
    assert np.isclose(free.sigma0_post, held.sigma0_post, rtol=1e-12)
    assert any("translation in z" in w for w in free.warnings)


def test_the_datum_over_chosen_points_moves_only_them_by_zero_on_average():
    free = adjust.solve(_problem(bm={}, datum="inner", datum_points=["A", "B"]))
    start = {"A": 1.234, "B": 0.716}
    assert np.isclose(sum(free.heights[k].z - start[k] for k in start), 0.0, atol=1e-12)
    assert any("the datum points A, B" in w for w in free.warnings)


def test_a_levelling_network_without_datum_exits_3_naming_the_free_height(tmp_path, capsys):
    path = tmp_path / "free.json"
    data = {"stations": [{"id": "BM"}, {"id": "A"}],
            "height_differences": [{"from": "BM", "to": "A", "value": 1.0, "sigma": 0.001}]}
    path.write_text(json.dumps(data))
    assert main(["solve", str(path), "--quiet"]) == 3
    err = capsys.readouterr().err
    assert "translation in z" in err and 'datum = "inner"' in err and len(err.strip().splitlines()) == 1
    # what to do comes first, the undetermined parameters after it
    assert err.index("the network has no datum") < err.index("the normal matrix is singular")


def test_datum_points_that_see_no_height_exit_2(tmp_path, capsys):
    path = tmp_path / "bad.json"
    data = {"stations": [{"id": "BM"}, {"id": "A"}, {"id": "Q", "xy0": [0.0, 0.0]}],
            "landmarks": [{"id": "L", "xy": [10.0, 0.0], "fixed": True}],
            "distances": [{"from": "Q", "to": "L", "value": 10.0, "sigma": 0.001}],
            "azimuths": [{"from": "Q", "to": "L", "value": 100.0, "unit": "gon", "sigma": 0.001}],
            "height_differences": [{"from": "BM", "to": "A", "value": 1.0, "sigma": 0.001}],
            "datum": "inner", "datum_points": ["Q"]}
    path.write_text(json.dumps(data))
    code = main(["solve", str(path), "--quiet"])
    err = capsys.readouterr().err
    assert code == 2, err
    assert "translation in z" in err


def test_json_and_report_carry_the_heights(tmp_path, capsys):
    path, out = tmp_path / "level.json", tmp_path / "out.json"
    path.write_text(json.dumps({"stations": [{"id": "BM", "z": 100.0}, {"id": "A"}],
                                "height_differences": [{"from": "BM", "to": "A", "value": 1.5, "sigma": 0.002},
                                                       {"from": "A", "to": "BM", "value": -1.502, "sigma": 0.002}]}))
    assert main(["solve", str(path), "--json", str(out)]) == 0
    doc = json.loads(out.read_text())
    assert doc["heights"]["A"]["z"] == pytest.approx(101.501, abs=1e-12)
    assert doc["heights"]["A"]["sigma_z"] == pytest.approx(0.002 / np.sqrt(2), rel=1e-12)
    assert doc["heights"]["BM"]["status"] == "fixed"
    assert "stations" not in doc or "A" not in doc["stations"]
    text = capsys.readouterr().out
    section = text[text.index("Heights [m]"):]
    assert "A   101.5010" in section and "fixed" in section


@pytest.mark.parametrize("change, message", [
    (lambda e: e.update(unit="gon"), "height differences are in metres"),
    (lambda e: e.pop("sigma"), "missing field 'sigma'"),
    (lambda e: e.update(to="nowhere"), "nowhere"),
    (lambda e: e.update(to="BM"), "must differ"),
])
def test_bad_height_differences_are_refused_naming_the_field(change, message):
    entry = {"from": "BM", "to": "A", "value": 1.0, "sigma": 0.001}
    change(entry)
    with pytest.raises(ProblemError, match=message):
        adjust.from_dict({"stations": [{"id": "BM", "z": 1.0}, {"id": "A"}], "height_differences": [entry]})


def _gkf(body, parameters='<parameters sigma-apr="2" />'):
    return (f'<gama-local xmlns="http://www.gnu.org/software/gama/gama-local"><network>{parameters}'
            f'<points-observations><point id="BM" z="100" fix="z"/><point id="A" z="101" adj="z"/>'
            f'<point id="B" adj="z"/>{body}</points-observations></network></gama-local>')


def test_gama_height_differences_take_stdev_in_mm_or_sigma_apr_times_root_km(tmp_path):
    data, notes = gkf_to_dict(_gkf('<height-differences><dh from="BM" to="A" val="1.25" stdev="1.5"/>'
                                   '<dh from="A" to="B" val="-0.5" dist="4"/></height-differences>'))
    lines = data["height_differences"]
    assert [(d["from"], d["to"], d["value"]) for d in lines] == [("BM", "A", 1.25), ("A", "B", -0.5)]
    assert lines[0]["sigma"] == pytest.approx(0.0015, rel=1e-12)
    assert lines[1]["sigma"] == pytest.approx(2e-3 * np.sqrt(4.0), rel=1e-12)   # σ_apr [mm] · √D [km]
    stations = {s["id"]: s for s in data["stations"]}
    assert stations["BM"] == {"id": "BM", "z": 100.0} and stations["A"] == {"id": "A", "z0": 101.0}
    assert stations["B"] == {"id": "B"}                     # no start: the solver levels one
    path = tmp_path / "line.gkf"
    path.write_text(_gkf('<height-differences><dh from="BM" to="A" val="1.25" stdev="1.5"/>'
                         '<dh from="A" to="B" val="-0.5" dist="4"/></height-differences>'))
    assert adjust.solve(adjust.load(path)).heights["B"].z == pytest.approx(100.75, abs=1e-12)


def test_gama_observed_heights_become_heights_with_a_sigma():
    data, _ = gkf_to_dict(_gkf('<height-differences><dh from="BM" to="A" val="1.25" stdev="1.5"/>'
                               '</height-differences><coordinates><point id="A" z="101.26"/>'
                               '<cov-mat dim="1" band="0">4.0</cov-mat></coordinates>'))
    stations = {s["id"]: s for s in data["stations"]}
    assert stations["A"]["z"] == 101.26 and stations["A"]["sigma_z"] == pytest.approx(0.002, rel=1e-12)


def test_the_levelling_example_is_gama_s_adjustment_of_ghilani_12_6(repo_root):
    solution = adjust.solve(adjust.load(repo_root / "examples/levelling_ghilani_12_6.toml"))
    gama = adjust.solve(adjust.load(repo_root / "tests/data/gama-local/krumm/1D/Ghilani12_6_Height_fix.gkf"))
    # Gama's printed adjustment (tests/data/gama-local/krumm/1D/Ghilani12_6_Height_fix.xml), 16 decimals;
    # a linear network: one step, float64 round-off of heights ~450 m (1e-13 m)
    printed = {"B": 448.1087117287866022, "C": 453.4684677834756030, "D": 444.9436053313361299}
    for point, z in printed.items():
        assert solution.heights[point].z == pytest.approx(z, abs=1e-12)
        assert gama.heights[point].z == pytest.approx(z, abs=1e-12)
        assert solution.heights[point].sigma == pytest.approx(gama.heights[point].sigma, rel=1e-12)
    assert solution.redundancy == 3


def test_correlated_observed_heights_are_one_joint_prior():
    # two benchmarks from one earlier adjustment, their heights correlated (ρ = 0.8), and a point levelled
    # from both: generalised least squares written out
    cov = np.array([[4e-6, 3.2e-6], [3.2e-6, 4e-6]])
    data = {"stations": [{"id": "B1", "z": 100.0}, {"id": "B2", "z": 101.004}, {"id": "P"}],
            "height_covariance": [{"ids": ["B1", "B2"], "cov": cov.tolist()}],
            "height_differences": [{"from": "B1", "to": "P", "value": 2.5, "sigma": 0.002},
                                   {"from": "B2", "to": "P", "value": 1.5, "sigma": 0.002}]}
    solution = adjust.solve(adjust.from_dict(data))
    # unknowns (B1, B2, P); observations: the two heights (prior), the two lines
    a = np.array([[1.0, 0, 0], [0, 1.0, 0], [-1.0, 0, 1.0], [0, -1.0, 1.0]])
    l = np.array([100.0, 101.004, 2.5, 1.5])
    sigma = np.zeros((4, 4))
    sigma[:2, :2], sigma[2:, 2:] = cov, 4e-6 * np.eye(2)
    weight = np.linalg.inv(sigma)
    q = np.linalg.inv(a.T @ weight @ a)
    z = q @ a.T @ weight @ l
    for k, point in enumerate(["B1", "B2", "P"]):
        assert solution.heights[point].z == pytest.approx(z[k], abs=1e-10)
        assert solution.heights[point].sigma == pytest.approx(np.sqrt(q[k, k]), rel=1e-9)
    assert solution.heights["B1"].status == "stochastic"


@pytest.mark.parametrize("change, message", [
    (lambda d: d["height_covariance"][0].update(ids=["B1", "nowhere"]), r"height_covariance\[0\]\.ids\[1\]: unknown"),
    (lambda d: d["stations"][0].update(sigma_z=0.002), r"'B1' needs a z and no sigma_z"),
    (lambda d: d["height_covariance"][0].update(cov=[[1.0, 2.0], [2.0, 1.0]]), "not positive definite"),
    (lambda d: d["height_covariance"].append({"ids": ["B2"], "cov": [[1e-6]]}), r"'B2' is already in height_covariance\[0\]"),
])
def test_bad_height_covariances_are_refused_naming_the_field(change, message):
    data = {"stations": [{"id": "B1", "z": 100.0}, {"id": "B2", "z": 101.0}, {"id": "P"}],
            "height_covariance": [{"ids": ["B1", "B2"], "cov": [[4e-6, 0.0], [0.0, 4e-6]]}],
            "height_differences": [{"from": "B1", "to": "P", "value": 2.5, "sigma": 0.002}]}
    change(data)
    with pytest.raises(ProblemError, match=message):
        adjust.from_dict(data)


def test_a_millimetre_region_is_said_in_millimetres(capsys):
    # a survey station's ellipse is millimetres: "0.0 m × 0.0 m" would say nothing
    data = {"landmarks": [{"id": k, "xy": xy, "fixed": True} for k, xy in
                          (("A", [0.0, 0.0]), ("B", [1000.0, 0.0]), ("C", [0.0, 1000.0]))],
            "stations": [{"id": "P", "xy0": [400.0, 400.0]}],
            "distances": [{"from": "P", "to": k, "value": float(np.hypot(*(np.array([400.0, 400.0]) - xy))),
                           "sigma": 0.002} for k, xy in (("A", [0.0, 0.0]), ("B", [1000.0, 0.0]), ("C", [0.0, 1000.0]))]}
    text = adjust.solve(adjust.from_dict(data)).summary()
    line = next(row for row in text.splitlines() if row.startswith("how sure"))
    assert " mm × " in line and "0.0 m" not in line
