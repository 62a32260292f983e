"""Free networks in the inner-constraint datum: against a dense pseudo-inverse and GNU Gama's free network."""

import numpy as np
import pytest

import adjust
import reference as ref
from helpers import gama_covariance, half_unit

# Höpke's coordinates are 5.7e6 m with σ = 1 mm: at |x|/σ ≈ 6e9 the float64 spacing of x (9e-10 m) is
# ≈ 1e-6 σ, the engine's convergence floor.  Surveyors reduce such coordinates to a local origin; so do we.
ORIGIN = np.array([3575000.0, 5706000.0])


def _hoepke(start):
    """The Sattenhausen network with every point free, from ``start`` ({id: xy}, local coordinates)."""
    return {"datum": "inner", "stations": [{"id": k, "xy0": list(v)} for k, v in start.items()],
            "distances": [{"from": a, "to": b, "value": v, "sigma": ref.HOEPKE["sigma_mm"] * 1e-3}
                          for a, b, v in ref.HOEPKE["distances"]]}


def _gama_start():
    return {k: np.array([float(v) for v in xy]) - ORIGIN for k, xy in ref.HOEPKE["approximate"].items()}


def test_the_free_network_of_hoepke_as_gama_prints_it():
    start = _gama_start()
    solution = adjust.solve(adjust.from_dict(_hoepke(start)))
    assert solution.redundancy == ref.HOEPKE["dof"] == 27 - (16 - ref.HOEPKE["defect"])
    # σ̂0 / σ0 to half a unit of its 8th digit (Gama prints σ̂0 in mm for σ0 = 1 mm)
    printed = ref.HOEPKE["sigma0_aposteriori"]
    assert abs(solution.sigma0_post - float(printed)) <= half_unit(printed)
    # the 16 × 16 a-posteriori covariance of minimum trace: every printed digit (half a unit), plus the
    # effect of our linearisation point, Gama's printed approximate coordinates (rounded to 1e-6 m, and
    # 1e-7 m from its adjusted ones): ‖ΔQ‖ ≤ 4·|δ|/s·‖Q‖₂ (a norm-wise bound), s ≥ 824 m, |δ| ≤ 1e-6 m → 5e-9
    blocks = [f"station:{p}" for p in ref.HOEPKE["points"]]
    result = solution.adjustment
    cov = np.block([[result.covariance(a, b, posterior=True) for b in blocks] for a in blocks])
    gama, tol = gama_covariance(ref.HOEPKE)
    assert np.all(np.abs(cov - gama) <= tol + 5e-9 * np.linalg.norm(gama, 2)), np.max(np.abs(cov - gama) / tol)
    # coordinates: the datum is the start; Gama's start is printed to 1e-6 m (|δ| ≤ 5e-7 per coordinate),
    # which moves the inner-constraint solution by at most the projection of δ on the motions, ≤ ‖δ‖ = 2.8e-6
    for point, xy in ref.HOEPKE["adjusted"].items():
        assert np.allclose(solution.stations[point].xy + ORIGIN, [float(v) for v in xy], rtol=0, atol=2.9e-6)


def _distance_design(points, names, lines):
    """Dense design matrix of distances by central differences of |B − A| (independent of the models)."""
    x = np.concatenate([points[n] for n in names])

    def lengths(x):
        p = {n: x[2 * i:2 * i + 2] for i, n in enumerate(names)}
        return np.array([np.linalg.norm(p[b] - p[a]) for a, b in lines])

    # h balances truncation h²/s² against round-off ε·|x|/h (|x| ≤ 600 m, s ≥ 300 m): both ≈ 1e-10 relative
    h = 1e-3
    return np.column_stack([(lengths(x + h * e) - lengths(x - h * e)) / (2 * h) for e in np.eye(len(x))])


def test_inner_constraints_equal_the_pseudo_inverse_and_keep_the_centroid():
    # A small free trilateration network: Q_xx of the inner constraints over all points is N⁺ (Moore–Penrose),
    # computed here densely from a finite-difference design matrix; and the solution is the one nearest
    # to the start: Gᵀ(x̂ − x₀) = 0 — the centroid does not move (translation rows of G).
    points = {"A": [0.0, 0.0], "B": [400.0, 30.0], "C": [380.0, 350.0], "D": [20.0, 420.0], "E": [210.0, 190.0]}
    lines = [("A", "B"), ("B", "C"), ("C", "D"), ("D", "A"), ("A", "E"), ("B", "E"), ("C", "E"), ("D", "E"),
             ("A", "C")]
    rng = np.random.default_rng(8)
    observed = [float(np.linalg.norm(np.subtract(points[b], points[a])) + 0.003 * rng.normal()) for a, b in lines]
    start = {k: np.array(v) + rng.normal(scale=0.05, size=2) for k, v in points.items()}
    data = {"datum": "inner", "stations": [{"id": k, "xy0": list(v)} for k, v in start.items()],
            "distances": [{"from": a, "to": b, "value": d, "sigma": 0.003} for (a, b), d in zip(lines, observed)]}
    solution = adjust.solve(adjust.from_dict(data))
    names = list(points)
    adjusted = {k: solution.stations[k].xy for k in names}
    design = _distance_design(adjusted, names, lines) / 0.003
    pinv = np.linalg.pinv(design.T @ design, rcond=1e-10)
    result = solution.adjustment
    cov = np.block([[result.covariance(f"station:{a}", f"station:{b}") for b in names] for a in names])
    # the design's relative error ≈ 2e-10 (see _distance_design) gives ≈ 4e-10 on N⁺: 1e-9 of ‖N⁺‖
    assert np.allclose(cov, pinv, rtol=0, atol=1e-9 * np.linalg.norm(pinv, 2))
    assert np.isclose(np.trace(cov), np.trace(pinv), rtol=1e-9)
    assert solution.redundancy == len(lines) - (2 * len(names) - 3)
    assert any("datum = 'inner'" in w for w in solution.warnings)
    moved = np.array([adjusted[k] - start[k] for k in names])
    assert np.allclose(moved.mean(axis=0), 0.0, atol=1e-9)
    # rotation row: Σ (x − x̄) × Δ = 0 about the centroid
    centred = np.array([start[k] for k in names]) - np.mean([start[k] for k in names], axis=0)
    assert abs(np.sum(centred[:, 0] * moved[:, 1] - centred[:, 1] * moved[:, 0])) < 1e-6
    # estimable quantities equal those of a minimally constrained adjustment (A held, azimuth A → B)
    held = {**data, "landmarks": [{"id": "A", "xy": list(adjusted["A"]), "fixed": True}],
            "stations": [s for s in data["stations"] if s["id"] != "A"],
            "azimuths": [{"from": "A", "to": "B", "unit": "rad", "sigma": 1.0,
                          "value": float(np.arctan2(*(adjusted["B"] - adjusted["A"])))}]}
    held.pop("datum")
    minimal = adjust.solve(adjust.from_dict(held))
    assert np.isclose(minimal.sigma0_post, solution.sigma0_post, rtol=1e-9)
    assert np.allclose(minimal.stations["C"].xy, adjusted["C"], rtol=0, atol=1e-6)


def test_inner_constraints_need_a_network_without_datum():
    data = {"datum": "inner", "landmarks": [{"id": "A", "xy": [0.0, 0.0], "fixed": True}],
            "stations": [{"id": "B", "xy0": [100.0, 1.0]}],
            "distances": [{"from": "A", "to": "B", "value": 100.0, "sigma": 0.01}],
            "azimuths": [{"from": "A", "to": "B", "value": 89.4, "sigma": 0.01}]}
    with pytest.raises(adjust.SingularConfigurationError, match="datum = 'inner' is for a network without datum"):
        adjust.solve(adjust.from_dict(data))
    with pytest.raises(adjust.ProblemError, match="datum: expected 'inner'"):
        adjust.from_dict({**data, "datum": "free"})


def test_datum_points_take_the_minimum_norm_over_those_points_only():
    from adjust.engine.datum import plane_motions
    from adjust.location.survey import network_blocks
    rng = np.random.default_rng(7)          # a start 5 cm off, so that the choice of datum points shows
    start = {k: v + rng.normal(0, 0.05, 2) for k, v in _gama_start().items()}
    subset = ["20", "75", "1059"]
    everyone = adjust.solve(adjust.from_dict(_hoepke(start)))
    chosen = adjust.solve(adjust.from_dict({**_hoepke(start), "datum_points": subset}))
    # the same network: residuals, σ̂0 and r do not depend on the datum
    assert chosen.redundancy == everyone.redundancy
    assert chosen.sigma0_post == pytest.approx(everyone.sigma0_post, rel=1e-9)
    # an independent path at our solution x̂: the free network's N = ÃᵀÃ, its pseudo-inverse N⁺ (the datum of
    # all points, a network of points only), and the S-transformation to the subset's datum (Baarda 1973),
    # S = I − G (CᵀG)⁻¹ Cᵀ with G the motions at x̂ and C = G on the subset's coordinates
    adjustment, _ = adjust.build_adjustment(chosen.problem)
    adjustment = adjustment.rescaled(start={f"station:{k}": chosen.stations[k].xy for k in start})
    x = adjustment.start_vector()
    motions, free = plane_motions(adjustment, x, network_blocks(adjustment))
    assert free == ["rotation", "translation in x and y"]
    conditions = np.zeros_like(motions)
    for point in subset:
        conditions[adjustment.columns[f"station:{point}"]] = motions[adjustment.columns[f"station:{point}"]]
    _, design = adjustment.linearize(x)
    s = np.eye(len(motions)) - motions @ np.linalg.solve(conditions.T @ motions, conditions.T)
    expected = s @ np.linalg.pinv(design.T @ design) @ s.T
    blocks = [f"station:{k}" for k in start]
    order = np.concatenate([np.arange(len(x))[adjustment.columns[b]] for b in blocks])
    ours = np.block([[chosen.adjustment.covariance(a, b) for b in blocks] for a in blocks])
    assert np.allclose(ours, expected[np.ix_(order, order)], rtol=0, atol=1e-9 * np.abs(expected).max())
    # and the conditions hold: Cᵀ(x̂ − x₀) = 0 over the subset (x₀ the start), not over all points
    shift = np.concatenate([chosen.stations[k].xy - start[k] for k in start])
    assert np.abs(conditions[order].T @ shift).max() < 1e-9
    assert np.abs(motions[order].T @ shift).max() > 1e-3
    assert any("datum points 20, 75, 1059" in w for w in chosen.warnings)


def test_datum_points_that_leave_a_motion_free_are_refused_naming_them(capsys, tmp_path):
    from adjust.cli import main
    data = {**_hoepke(_gama_start()), "datum_points": ["20"]}      # one point: the rotation stays free
    with pytest.raises(adjust.ProblemError, match=r"the datum points \(20\) do not fix the network's rotation"):
        adjust.solve(adjust.from_dict(data))
    import tomli_w
    path = tmp_path / "one.toml"
    path.write_text(tomli_w.dumps(data))
    assert main(["solve", str(path)]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "datum points (20)" in err[0]


@pytest.mark.parametrize("value, message", [
    (["20", "nowhere"], "datum_points[1]: no point 'nowhere'"),
    (["20", "20"], "datum_points[1]: '20' is named twice"),
    ([], "expected a non-empty list of point ids"),
    ("20", "expected a non-empty list of point ids"),
])
def test_datum_points_are_checked_when_read(value, message):
    with pytest.raises(adjust.ProblemError, match=re_escape(message)):
        adjust.from_dict({**_hoepke(_gama_start()), "datum_points": value})
    with pytest.raises(adjust.ProblemError, match="datum_points: needs datum = 'inner'"):
        data = _hoepke(_gama_start())
        del data["datum"]
        adjust.from_dict({**data, "datum_points": ["20"]})


def re_escape(text):
    import re
    return re.escape(text)


def test_datum_points_in_a_network_with_a_datum_are_adjusted_as_the_others():
    # GNU Gama's rule for constrained points in a network that is not free
    data = {"datum": "inner", "datum_points": ["B"], "landmarks": [{"id": "A", "xy": [0.0, 0.0], "fixed": True}],
            "stations": [{"id": "B", "xy0": [100.0, 1.0]}],
            "distances": [{"from": "A", "to": "B", "value": 100.0, "sigma": 0.01}],
            "azimuths": [{"from": "A", "to": "B", "value": 89.4, "sigma": 0.01}]}
    solution = adjust.solve(adjust.from_dict(data))
    assert any(w.startswith("datum_points ignored: the network has a datum of its own") for w in solution.warnings)
    plain = {k: v for k, v in data.items() if k not in ("datum", "datum_points")}
    assert np.allclose(solution.stations["B"].xy, adjust.solve(adjust.from_dict(plain)).stations["B"].xy, atol=1e-12)
