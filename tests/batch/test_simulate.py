"""Monte Carlo (adjust.batch.simulate): a correct prediction passes, a wrong one fails, with fixed seeds.

The tests' bands come from the sample size through the tests themselves (α = 0.01 family-wise); a
seeded pass has probability ≥ 0.99 by construction, and the wrong predictions (σ doubled: covariance ×4,
σ̂0² ×4) sit tens of standard errors away at the N used.
"""

import dataclasses
import json

import numpy as np
import pytest

import adjust
from adjust.cli import main
from adjust.batch.simulate import (MonteCarlo, covariance_tests, perturbed_copies, simulate, solve_runs,
                             variance_factor_tests)
from helpers import fan_of_landmarks, image_coordinates, problem_dict


def _redundant(n=8, seed=4):
    """n landmarks (σ 3 m) of one projective photo (σ 1.5), r = n − 5, noise-free truth."""
    station = np.array([200.0, -150.0])
    points = fan_of_landmarks(n, station=station, seed=seed)
    u = image_coordinates(station, points, np.radians(60.0), 1500.0, 20.0)
    data = problem_dict(points, [{"id": "p", "station": "S", "sigma": 1.5,
                                  "u": {f"L{i}": float(v) for i, v in enumerate(u)}}],
                        stations=[{"id": "S", "xy0": station.tolist()}])
    return data


def _correlated(repo_root):
    """Example 1 with its landmarks from one survey: Σ_P = 2² (1 1ᵀ ⊗ I₂) + I₁₀ (one joint block)."""
    data = adjust.problem.file.tomllib.loads((repo_root / "examples/barcelona_port.toml").read_text())
    ids = [entry.pop("sigma") and entry["id"] for entry in data["landmarks"]]
    cov = 4.0 * np.kron(np.ones((5, 5)), np.eye(2)) + np.eye(10)
    data["landmark_covariance"] = [{"ids": ids, "cov": cov.tolist()}]
    return adjust.from_dict(data, source="correlated")


def test_perturbed_copies_scatter_as_the_joint_covariance(repo_root):
    problem = _correlated(repo_root)
    count = 4000
    copies = perturbed_copies(problem, count, seed=5)
    ids = problem.landmark_covariances[0].ids
    drawn = np.array([np.concatenate([c.landmarks[k].xy for k in ids]) for c in copies])
    u = np.array([c.photos[0].u for c in copies])
    expected = problem.landmark_covariances[0].covariance
    # each element of an empirical covariance has sd √((σ_ij² + σ_ii σ_jj)/N); 5 sd (all 55 elements)
    sd = np.sqrt((expected ** 2 + np.outer(np.diag(expected), np.diag(expected))) / count)
    assert np.all(np.abs(np.cov(drawn, rowvar=False) - expected) < 5 * sd)
    photo = problem.photos[0]
    sd_u = np.sqrt((photo.covariance ** 2 + np.outer(np.diag(photo.covariance), np.diag(photo.covariance))) / count)
    assert np.all(np.abs(np.cov(u, rowvar=False) - photo.covariance) < 5 * sd_u)
    assert np.all(np.abs(u.mean(axis=0) - photo.u) < 5 * np.sqrt(np.diag(photo.covariance) / count))


def test_example_1_passes_and_writes_json(repo_root, tmp_path, capsys):
    out = tmp_path / "mc.json"
    status = main(["simulate", str(repo_root / "examples/barcelona_port.toml"), "--runs", "2000", "--seed", "1",
                   "--json", str(out)])
    assert status == 0, capsys.readouterr().err
    result = json.loads(out.read_text())
    assert result["passed"] and result["runs"] == result["solved"] == 2000
    assert result["variance_factor"] is None                      # r = 0: no σ̂0² tests
    assert "result: PASS" in capsys.readouterr().out


def test_a_redundant_problem_passes_the_variance_factor_tests():
    problem = adjust.from_dict(_redundant(), source="redundant")
    result = simulate(problem, 3000, seed=2)
    tests = result.tests()
    assert result.redundancy == 3 and result.passed(tests)
    assert tests["variance_factor"]["mean"]["passed"] and tests["variance_factor"]["ks"]["passed"]
    # the predicted covariance is the single path's a-priori covariance at the truth
    single = adjust.solve(problem).stations["S"].covariance
    assert np.allclose(result.predicted, single, rtol=1e-6)


def test_correlated_landmarks_pass_and_ignoring_the_correlation_fails(repo_root):
    problem = _correlated(repo_root)
    result = simulate(problem, 1500, seed=3)
    assert result.passed()
    # the same runs against the prediction with the cross-covariances dropped (the marginal blocks only)
    marginal = dataclasses.replace(problem, landmark_covariances=())
    wrong = adjust.solve_many([marginal])[0].covariance
    assert not covariance_tests(result.stations, result.truth, wrong, 0.01)["likelihood_ratio"]["passed"]


def test_a_prediction_with_the_sigma_doubled_fails():
    problem = adjust.from_dict(_redundant(), source="redundant")
    result = simulate(problem, 2000, seed=6)
    tests = covariance_tests(result.stations, result.truth, 4 * result.predicted, 0.01)
    assert not tests["likelihood_ratio"]["passed"] and not tests["elements"]["passed"]
    assert not variance_factor_tests(result.variance_ratios / 4, result.redundancy, 0.01)["mean"]["passed"]


def test_observations_noisier_than_stated_fail_every_test():
    """Draw with every σ doubled, solve with the stated σ: covariance ×4, σ̂0²/σ0² ~ 4 χ²_r / r."""
    data = _redundant()
    stated = adjust.from_dict(data, source="stated")
    for entry in data["landmarks"]:
        entry["sigma"] *= 2
    data["photos"][0]["sigma"] *= 2
    noisy = adjust.from_dict(data, source="noisy")
    copies = [dataclasses.replace(c, landmarks={k: dataclasses.replace(lm, covariance=stated.landmarks[k].covariance)
                                                for k, lm in c.landmarks.items()},
                                  photos=(dataclasses.replace(c.photos[0], u_covariance=stated.photos[0].u_covariance),))
              for c in perturbed_copies(noisy, 1500, seed=7)]
    xy, ratio = solve_runs(copies)
    predicted = adjust.solve_many([stated])[0]
    result = MonteCarlo("noisy", 1500, 7, 0.01, "S", predicted.xy, predicted.covariance, 3, xy, ratio)
    tests = result.tests()
    assert not tests["covariance"]["likelihood_ratio"]["passed"]
    assert not tests["variance_factor"]["mean"]["passed"] and not tests["variance_factor"]["ks"]["passed"]
    assert not result.passed(tests)


def test_the_same_seed_gives_the_same_runs():
    problem = adjust.from_dict(_redundant(6), source="redundant")
    a, b = simulate(problem, 50, seed=9), simulate(problem, 50, seed=9)
    assert np.array_equal(a.stations, b.stations) and np.array_equal(a.variance_ratios, b.variance_ratios)
    assert not np.array_equal(a.stations, simulate(problem, 50, seed=10).stations)


def test_progress_is_reported_per_chunk_and_the_chunking_changes_nothing(monkeypatch):
    import adjust.batch.simulate
    problem = adjust.from_dict(_redundant(6), source="redundant")
    whole = simulate(problem, 50, seed=9)
    monkeypatch.setattr(adjust.batch.simulate, "RUNS_PER_TASK", 20)
    calls = []
    chunked = simulate(problem, 50, seed=9, progress=lambda done, total: calls.append((done, total)))
    assert calls == [(20, 50), (40, 50), (50, 50)]
    assert np.array_equal(whole.stations, chunked.stations)


def test_inputs_it_cannot_simulate_exit_2(repo_root, capsys):
    assert main(["simulate", str(repo_root / "examples/barcelona_port_gnss.toml"), "--runs", "100"]) == 2
    assert main(["simulate", str(repo_root / "examples/barcelona_port.toml"), "--runs", "3"]) == 2
    assert main(["simulate", str(repo_root / "examples/barcelona_port.toml"), "--runs", "100",
                 "--alpha", "2"]) == 2
    err = capsys.readouterr().err
    assert err.count("adjust: error:") == 3 and "Traceback" not in err


@pytest.mark.parametrize("alpha", [0.01, 0.05])
def test_the_bands_shrink_with_the_number_of_runs(alpha):
    """The σ̂0² band is z √(2/r) / √N: four times the runs, half the band."""
    rng = np.random.default_rng(0)
    small = variance_factor_tests(rng.chisquare(3, 1000) / 3, 3, alpha)["mean"]["band_halfwidth"]
    large = variance_factor_tests(rng.chisquare(3, 4000) / 3, 3, alpha)["mean"]["band_halfwidth"]
    assert np.isclose(small / large, 2.0)
