"""Global test, data snooping, MDB and reliability — against their definitions and by simulation."""

import numpy as np
import pytest
from scipy.stats import chi2, norm, t

import adjust
from adjust.diagnostics import Diagnostics, tau_critical
from helpers import fan_of_landmarks, image_coordinates, problem_dict

SIGMA_U, SIGMA_MAP = 1.0, 0.5
TRUTH = np.array([300.0, -150.0])
N_LANDMARKS = 12


def _problem(seed=None, blunder=None, landmarks=None, start=False):
    """One projective photo of 12 landmarks (r = 12 − 5 = 7); noise from ``seed``; ``blunder=(i, size)``.

    ``start``: give the true station as ``xy0`` (skips the closed-form search; the solution is the same).
    """
    landmarks = fan_of_landmarks(N_LANDMARKS, station=TRUTH, seed=21) if landmarks is None else landmarks
    u = image_coordinates(TRUTH, landmarks, np.radians(60), 1600.0, 500.0)
    map_xy = landmarks.copy()
    if seed is not None:
        rng = np.random.default_rng(seed)
        u = u + SIGMA_U * rng.normal(size=u.size)
        map_xy = map_xy + SIGMA_MAP * rng.normal(size=map_xy.shape)
    if blunder is not None:
        u[blunder[0]] += blunder[1]
    photo = {"id": "p", "station": "s", "sigma": SIGMA_U, "u": {f"L{i}": float(v) for i, v in enumerate(u)}}
    stations = [{"id": "s", "xy0": TRUTH.tolist()}] if start else None
    return adjust.from_dict(problem_dict(map_xy, [photo], sigma_map=SIGMA_MAP, stations=stations))


def _flagged(solution):
    return [o for o in solution.observations if o.get("flagged")] + \
        [(k, axis) for k, lm in solution.landmarks.items() for axis, tst in lm.get("tests", {}).items()
         if tst.get("flagged")]


def test_a_20_sigma_blunder_is_flagged_alone_and_the_global_test_rejects():
    # without the blunder nothing is flagged (exact data; with noise, the false-alarm behaviour of w
    # is checked by the Monte Carlo test below)
    clean = adjust.solve(_problem())
    assert _flagged(clean) == []
    for seed in range(5):
        bad = adjust.solve(_problem(seed=seed, blunder=(4, 20 * SIGMA_U)))
        flagged = _flagged(bad)
        assert len(flagged) == 1 and flagged[0]["landmark"] == "L4", seed
        assert not bad.global_test.passed
        # the estimated gross error recovers the blunder within its standard deviation σ/√r_i
        obs = flagged[0]
        assert abs(obs["estimated_error"] - 20 * SIGMA_U) < 4 * SIGMA_U / np.sqrt(obs["redundancy_number"])
        assert bad.to_dict()["testing"]["flagged"]["label"] == "L4"


def test_normalised_residuals_and_mdb_against_their_definitions():
    solution = adjust.solve(_problem(seed=1))
    d = solution.diagnostics
    assert np.isclose(d.critical_value, norm.ppf(1 - 0.001 / 2))            # 3.29
    assert np.isclose(d.noncentrality, norm.ppf(1 - 0.001 / 2) + norm.ppf(0.8))  # 4.13
    for obs in solution.observations:
        if obs["uncontrolled"]:
            assert obs["redundancy_number"] < 0.01 and obs["w"] is None
            continue
        r_i, v = obs["redundancy_number"], obs["residual"]
        assert np.isclose(obs["sigma_residual"], SIGMA_U * np.sqrt(r_i))
        assert np.isclose(obs["w"], v / (SIGMA_U * np.sqrt(r_i)))           # uncorrelated: v / σ_v
        assert np.isclose(obs["studentized"], obs["w"] / solution.sigma0_post)
        assert np.isclose(obs["estimated_error"], -v / r_i)
        assert np.isclose(obs["mdb"], d.noncentrality * SIGMA_U / np.sqrt(r_i))


def test_a_bias_of_one_mdb_shifts_w_by_delta0_and_the_station_as_predicted():
    exact = adjust.solve(_problem())
    i = 6
    obs = exact.observations[i]
    biased = adjust.solve(_problem(blunder=(i, obs["mdb"])))
    # on exact data the residuals are zero; a bias ∇ = MDB gives E[w] = −δ0 (v = adjusted − observed)
    assert np.isclose(biased.observations[i]["w"], -exact.diagnostics.noncentrality, rtol=1e-3)
    shift = biased.stations["s"].xy - exact.stations["s"].xy
    predicted = np.array(obs["mdb_shift"]["s"])
    # linear prediction; the non-linear remainder is O(shift²/distance) ≈ 1e-3 relative here
    assert np.allclose(shift, predicted, rtol=1e-2, atol=1e-3)


def test_uncontrolled_observations_are_not_tested():
    # five landmarks, one projective photo: r = 0, every observation uncontrolled
    solution = adjust.solve(_problem(seed=2, landmarks=fan_of_landmarks(5, station=TRUTH, seed=2)))
    assert solution.global_test is None
    assert all(o["uncontrolled"] and o["w"] is None and o["mdb"] is None for o in solution.observations)
    assert _flagged(solution) == []


def test_tau_critical_value_follows_popes_relation():
    r, alpha = 7, 0.001
    q = t.ppf(1 - alpha / 2, r - 1)
    assert np.isclose(tau_critical(alpha, r), np.sqrt(r) * q / np.sqrt(r - 1 + q * q))
    assert tau_critical(alpha, 1) is None
    # τ is bounded by √r
    assert tau_critical(1e-12, 7) < np.sqrt(7)


def test_global_test_bounds_are_chi_square_quantiles():
    solution = adjust.solve(_problem(seed=3), alpha=0.1)
    test = solution.global_test
    assert test.dof == 7 and test.alpha == 0.1
    assert np.isclose(test.lower, chi2.ppf(0.05, 7) / 7) and np.isclose(test.upper, chi2.ppf(0.95, 7) / 7)
    assert np.isclose(test.statistic, solution.sigma0_post ** 2)
    assert solution.to_dict()["global_test"]["passed"] == test.passed


def test_a_wrong_map_position_seen_by_one_photo_cannot_be_told_from_its_image_coordinate():
    problem = _problem(seed=4)
    data = problem_dict([lm.xy for lm in problem.landmarks.values()],
                        [{"id": "p", "station": "s", "sigma": SIGMA_U,
                          "u": dict(zip(problem.photos[0].landmarks, map(float, problem.photos[0].u)))}],
                        sigma_map=SIGMA_MAP)
    data["landmarks"][3]["xy"][0] += 40 * SIGMA_MAP      # L3 put 20 m off on the map
    solution = adjust.solve(adjust.from_dict(data))
    flagged = solution.to_dict()["testing"]["flagged"]
    # one photo sees L3: its u and its map position inform the same ray only, so the tests tie exactly;
    # the image coordinate is flagged and the map coordinates are named as indistinguishable
    assert flagged["label"] == "L3" and flagged["group"] == "photo:p"
    assert {(a["group"], a["label"]) for a in flagged["indistinguishable_from"]} >= {
        ("prior:landmark:L3", "landmark:L3.x")}
    assert len(_flagged(solution)) == 1


def test_a_wrong_map_position_seen_by_two_photos_is_flagged_on_the_map():
    from test_location import _two_photos
    problem, _ = _two_photos(noise_seed=6)
    data = {"landmarks": [{"id": k, "xy": lm.xy.tolist(), "sigma": 2.0} for k, lm in problem.landmarks.items()],
            "photos": [{"id": p.id, "station": p.station, "camera": p.camera, "sigma": 1.0,
                        **({"focal": p.focal, "u0": p.principal_point} if p.camera == "calibrated" else {}),
                        "u": dict(zip(p.landmarks, map(float, p.u)))} for p in problem.photos]}
    data["landmarks"][5]["xy"][1] += 40.0                 # L5 is seen by both photos
    solution = adjust.solve(adjust.from_dict(data))
    flagged = _flagged(solution)
    assert flagged == [("L5", "y")] or flagged == [("L5", "x")]


@pytest.mark.parametrize("bad", [{"alpha": 0}, {"alpha0": 1.5}, {"beta0": -0.1}, {"confidence": 1.0}])
def test_probabilities_outside_0_1_are_refused(bad):
    with pytest.raises(adjust.ProblemError):
        adjust.solve(_problem(seed=1), **bad)


def test_monte_carlo_of_station_covariance_variance_factor_and_global_test():
    """1000 noisy realisations of one configuration (seeds 0…999), the true station as the start.

    Tolerances from the sample size N: each entry of the sample covariance has the Wishart sd
    sqrt((σ_ij² + σ_ii σ_jj)/(N−1)); the mean of σ̂0² ~ χ²_r/r has sd sqrt(2/(rN)); the rejection rate of
    the global test has the binomial sd sqrt(α(1−α)/N); the 95 % confidence ellipse covers the truth with
    a binomial sd sqrt(0.95·0.05/N).  4 sd each.
    """
    runs = 1000
    predicted = adjust.solve(_problem(start=True)).stations["s"].covariance
    stations, factors, rejected, covered, covered_post, w6 = [], [], 0, 0, 0, []
    k95 = np.sqrt(chi2.ppf(0.95, 2))
    for seed in range(runs):
        solution = adjust.solve(_problem(seed=seed, start=True))
        station = solution.stations["s"]
        stations.append(station.xy)
        factors.append(solution.sigma0_post ** 2)
        rejected += not solution.global_test.passed
        d = station.xy - TRUTH
        covered += d @ np.linalg.solve(station.covariance, d) <= k95 ** 2
        conf = station.ellipse_confidence_posterior          # scaled by √(2 F₂,ᵣ(0.95))
        covered_post += d @ np.linalg.solve(station.covariance_posterior, d) <= conf["scale"] ** 2
        w6.append(solution.observations[6]["w"])
    stations = np.array(stations)
    empirical = np.cov(stations.T)
    bounds = 4 * np.sqrt((predicted ** 2 + np.outer(np.diag(predicted), np.diag(predicted))) / (runs - 1))
    assert np.all(np.abs(empirical - predicted) <= bounds)
    assert abs(np.mean(factors) - 1) <= 4 * np.sqrt(2 / (7 * runs))
    assert abs(rejected / runs - 0.05) <= 4 * np.sqrt(0.05 * 0.95 / runs)
    assert abs(covered / runs - 0.95) <= 4 * np.sqrt(0.95 * 0.05 / runs)
    # the a-posteriori ellipse with the F quantile (σ0 estimated on r = 7) covers 95 % as well
    assert abs(covered_post / runs - 0.95) <= 4 * np.sqrt(0.95 * 0.05 / runs)
    # Baarda's w of one observation is N(0, 1) under H0: mean sd 1/√N, sd of the sd 1/√(2N), and the
    # share beyond z(0.975) = 1.96 is 5 % (binomial sd)
    w6 = np.array(w6)
    assert abs(w6.mean()) <= 4 / np.sqrt(runs) and abs(w6.std(ddof=1) - 1) <= 4 / np.sqrt(2 * runs)
    assert abs(np.mean(np.abs(w6) > norm.ppf(0.975)) - 0.05) <= 4 * np.sqrt(0.05 * 0.95 / runs)


def test_diagnostics_on_a_generic_adjustment():
    # the same object works on any engine result (here: a straight line with one blunder)
    from adjust import Adjustment, Model, ObservationGroup, ParameterBlock

    class Line(Model):
        def __init__(self, x):
            self.x = x

        def predict(self, ab):
            return ab[0] + ab[1] * self.x

        def jacobian(self, ab):
            return [np.column_stack([np.ones_like(self.x), self.x])]

    x = np.linspace(0, 10, 15)
    y = 1 + 2 * x + np.random.default_rng(0).normal(0, 0.1, 15)
    y[7] += 3.0
    group = ObservationGroup("line", Line(x), ("ab",), y, 0.01 * np.eye(15), tuple(map(str, range(15))))
    d = Diagnostics(Adjustment([ParameterBlock("ab", [0, 0], ("a", "b"))], [group]).solve())
    assert d.flagged.label == "7" and not d.global_test.passed
