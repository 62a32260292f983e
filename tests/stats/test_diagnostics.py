"""Global test, data snooping, MDB and reliability — against their definitions and by simulation."""

import numpy as np
import pytest
from scipy.stats import chi2, norm, t

import adjust
from adjust.stats.diagnostics import Diagnostics, tau_critical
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
    return [o for o in solution.observations if o.flagged] + \
        [(k, axis) for k, lm in solution.landmarks.items() for axis, tst in lm.get("tests", {}).items()
         if tst.get("flagged")]


def test_a_20_sigma_blunder_is_flagged_alone_and_the_global_test_rejects():
    # without the blunder nothing is flagged: on exact data never, and with noise only as often as the
    # test's level allows — 36 tests at α0 = 0.001 give a false alarm in ≈ 3.5 % of the problems, so
    # among 10 noisy problems 3 or more false alarms would have probability 0.5 %
    assert _flagged(adjust.solve(_problem())) == []
    false_alarms = sum(bool(_flagged(adjust.solve(_problem(seed=seed)))) for seed in range(10))
    assert false_alarms <= 2
    for seed in range(5):
        bad = adjust.solve(_problem(seed=seed, blunder=(4, 20 * SIGMA_U)))
        flagged = _flagged(bad)
        assert len(flagged) == 1 and flagged[0].landmark == "L4", seed
        assert not bad.global_test.passed
        # the estimated gross error recovers the blunder within its standard deviation σ/√r_i
        obs = flagged[0]
        assert abs(obs.tests["estimated_error"] - 20 * SIGMA_U) < 4 * SIGMA_U / np.sqrt(obs.redundancy_number)
        assert bad.to_dict()["testing"]["flagged"]["label"] == "L4"


def test_normalised_residuals_and_mdb_against_their_definitions():
    solution = adjust.solve(_problem(seed=1))
    d = solution.diagnostics
    assert np.isclose(d.critical_value, norm.ppf(1 - 0.001 / 2))            # 3.29
    assert np.isclose(d.noncentrality, norm.ppf(1 - 0.001 / 2) + norm.ppf(0.8))  # 4.13
    for obs in solution.observations:
        if obs.uncontrolled:
            assert obs.redundancy_number < 0.01 and obs.w is None
            continue
        r_i, v = obs.redundancy_number, obs.residual
        assert np.isclose(obs.tests["sigma_residual"], SIGMA_U * np.sqrt(r_i))
        assert np.isclose(obs.w, v / (SIGMA_U * np.sqrt(r_i)))           # uncorrelated: v / σ_v
        assert np.isclose(obs.tests["studentized"], obs.w / solution.sigma0_post)
        assert np.isclose(obs.tests["estimated_error"], -v / r_i)
        assert np.isclose(obs.mdb, d.noncentrality * SIGMA_U / np.sqrt(r_i))


def test_a_bias_of_one_mdb_shifts_w_by_delta0_and_the_station_as_predicted():
    exact = adjust.solve(_problem())
    i = 6
    obs = exact.observations[i]
    biased = adjust.solve(_problem(blunder=(i, obs.mdb)))
    # on exact data the residuals are zero; a bias ∇ = MDB gives E[w] = −δ0 (v = adjusted − observed)
    assert np.isclose(biased.observations[i].w, -exact.diagnostics.noncentrality, rtol=1e-3)
    shift = biased.stations["s"].xy - exact.stations["s"].xy
    predicted = np.array(obs.tests["mdb_shift"]["s"])
    # linear prediction; the non-linear remainder is O(shift²/distance) ≈ 1e-3 relative here
    assert np.allclose(shift, predicted, rtol=1e-2, atol=1e-3)


def test_uncontrolled_observations_are_not_tested():
    # five landmarks, one projective photo: r = 0, every observation uncontrolled
    solution = adjust.solve(_problem(seed=2, landmarks=fan_of_landmarks(5, station=TRUTH, seed=2)))
    assert solution.global_test is None
    assert all(o.uncontrolled and o.w is None and o.mdb is None for o in solution.observations)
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
    # the statistic is vᵀΣ⁻¹v / r, summed here from the reported residuals and σ (uncorrelated)
    omega = sum((o.residual / o.sigma) ** 2 for o in solution.observations)
    omega += sum(((np.array(lm["residual"]) / SIGMA_MAP) ** 2).sum() for lm in solution.landmarks.values())
    assert np.isclose(test.statistic, omega / 7)
    assert solution.to_dict()["global_test"]["passed"] == test.passed


def test_against_a_dense_computation_with_correlated_observations():
    # a linear model: a correlated group, an uncorrelated group, a stochastic block, σ0 = 0.7; every
    # figure from explicit inverses of the whole Σ_ll (after the reviewer's script)
    from adjust import Adjustment, Model, ObservationGroup, ParameterBlock
    from adjust.engine.parameters import STOCHASTIC

    class Lin(Model):
        def __init__(self, a):
            self.a = a

        def predict(self, x, z):
            return self.a[:, :2] @ x + self.a[:, 2:] @ z

        def jacobian(self, x, z):
            return [self.a[:, :2], self.a[:, 2:]]

    rng = np.random.default_rng(1)
    a1, a2 = rng.normal(size=(9, 4)), rng.normal(size=(6, 4))
    root = rng.normal(size=(9, 9))
    s1 = root @ root.T / 9 + 0.3 * np.eye(9)
    s2 = np.diag(rng.uniform(0.5, 2, 6))
    sz, z0 = np.array([[0.5, 0.1], [0.1, 0.3]]), np.array([1.0, -1.0])
    truth = np.array([2.0, 3.0, *(z0 + np.linalg.cholesky(sz) @ rng.normal(size=2))])
    l1 = a1 @ truth + np.linalg.cholesky(s1) @ rng.normal(size=9)
    l1[3] += 8.0
    l2 = a2 @ truth + np.sqrt(np.diag(s2)) * rng.normal(size=6)
    sigma0 = 0.7
    adjustment = Adjustment([ParameterBlock("x", [0, 0], ("a", "b")),
                             ParameterBlock("z", z0, ("p", "q"), STOCHASTIC, sz)],
                            [ObservationGroup("g1", Lin(a1), ("x", "z"), l1, s1, tuple(map(str, range(9)))),
                             ObservationGroup("g2", Lin(a2), ("x", "z"), l2, s2, tuple(map(str, range(6))))],
                            sigma0=sigma0)
    d = Diagnostics(adjustment.solve())
    a = np.vstack([a1, a2, np.c_[np.zeros((2, 2)), np.eye(2)]])
    cov = np.zeros((17, 17))
    cov[:9, :9], cov[9:15, 9:15], cov[15:, 15:] = s1, s2, sz
    weight = np.linalg.inv(cov)
    cov_x = np.linalg.inv(a.T @ weight @ a)
    v = a @ (cov_x @ a.T @ weight @ np.r_[l1, l2, z0]) - np.r_[l1, l2, z0]
    cov_v = cov - a @ cov_x @ a.T
    m = weight @ cov_v @ weight
    w = (weight @ v) / np.sqrt(np.diag(m))
    s02 = sigma0 ** 2 * v @ weight @ v / 13
    mdb = d.noncentrality / np.sqrt(np.diag(m))
    tests = d.observations
    assert np.allclose([t.w for t in tests], w, atol=1e-10)
    assert np.allclose([t.studentized for t in tests], w * sigma0 / np.sqrt(s02), atol=1e-10)
    assert np.allclose([t.estimated_error for t in tests], -(weight @ v) / np.diag(m), atol=1e-9)
    assert np.allclose([t.mdb for t in tests], mdb, rtol=1e-10)
    assert np.allclose([t.redundancy_number for t in tests], np.diag(cov_v @ weight), atol=1e-10)
    shift = np.array([np.r_[t.external_reliability["x"], t.external_reliability["z"]] for t in tests])
    assert np.allclose(shift, [cov_x @ a.T @ weight[:, i] * mdb[i] for i in range(17)], atol=1e-9)
    # with correlations r_i leaves [0, 1]; the controllability M_ii/(Σ⁻¹)_ii does not, and decides
    # "uncontrolled"
    control = np.diag(m) / np.diag(weight)
    assert np.all((control >= 0) & (control <= 1 + 1e-12))
    assert [t.uncontrolled for t in tests] == list(control < 0.01)
    assert d.flagged.group == "g1" and d.flagged.index == int(np.argmax(np.abs(w)))
    rho = d.correlations(d.flagged)
    dense_rho = m / np.sqrt(np.outer(np.diag(m), np.diag(m)))
    assert max(abs(rho[(t.group, t.index)] - dense_rho[d.flagged.index, k]) for k, t in enumerate(tests)) < 1e-10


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
    from helpers import two_photos_problem as _two_photos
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
        w6.append(solution.observations[6].w)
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


def test_concerned_scope_reports_the_shift_of_the_stations_an_observation_concerns(repo_root):
    """With reliability_scope="concerned" an observation reports the shift of its own station(s) — the same
    numbers as the full table — and a landmark's pseudo-observation those of the stations that see it."""
    import adjust
    from adjust.stats.diagnostics import Diagnostics
    from adjust.location.solver import build_adjustment
    problem = adjust.load(repo_root / "examples/city_archive/city_archive.toml")
    adjustment, initial = build_adjustment(problem)
    result = adjustment.solve()
    stations = [f"station:{sid}" for sid in initial]
    full = Diagnostics(result, reliability_blocks=stations).observations
    concerned = Diagnostics(result, reliability_blocks=stations, reliability_scope="concerned").observations
    seen_by = {}
    for photo in problem.photos:
        for k in photo.landmarks:
            seen_by.setdefault(f"landmark:{k}", set()).add(f"station:{photo.station}")
    for a, b in zip(full, concerned):
        if a.external_reliability is None:
            continue
        group = result.group(a.group)
        expected = ({f"station:{p.station}" for p in problem.photos if f"photo:{p.id}" == a.group}
                    if not a.group.startswith("prior:") else seen_by.get(group.blocks[0], set()))
        assert set(b.external_reliability) == expected
        for name in expected:
            assert np.array_equal(b.external_reliability[name], a.external_reliability[name])


def test_statistics_of_a_photo_of_2000_landmarks_never_form_an_n_by_n_array():
    """Issue 16, item 6: r_i, w, MDB and the MDB's shift of the station per observation group block
    (the photo's h_i from the reduced system), never the photo's n × n block of Q_vv or of the hat matrix."""
    import tracemalloc

    from adjust.location.solver import build_adjustment

    n = 2000
    landmarks = fan_of_landmarks(n, seed=7)
    u = image_coordinates((0.0, 0.0), landmarks, np.radians(60.0), 1500.0, 10.0)
    u = u + np.random.default_rng(8).normal(size=n)
    photo = {"id": "p", "station": "s", "sigma": 1.0, "u": {f"L{i}": float(v) for i, v in enumerate(u)}}
    adjustment, _ = build_adjustment(adjust.from_dict(problem_dict(landmarks, [photo], sigma_map=2.0)))
    result = adjustment.solve()
    tracemalloc.start()
    try:
        tests = Diagnostics(result, reliability_blocks=["station:s"], reliability_scope="concerned").observations
        numbers = np.concatenate([result.redundancy_numbers(g) for g in result.group_names])
        peak = tracemalloc.get_traced_memory()[1]
    finally:
        tracemalloc.stop()
    assert peak < 8 * n * n / 2, f"peak {peak / 1e6:.1f} MB: half of one n × n array is {4 * n * n / 1e6:.0f} MB"
    assert len(tests) == 3 * n and numbers.sum() == pytest.approx(result.redundancy, rel=1e-9)
    assert all(t.external_reliability is not None and set(t.external_reliability) == {"station:s"}
               for t in tests if not t.uncontrolled)
