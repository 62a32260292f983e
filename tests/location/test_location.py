"""The photo-location adjustment: minimal case, formulations, permutations, several photos."""

from itertools import permutations

import numpy as np
import pytest

import adjust
from helpers import fan_of_landmarks, image_coordinates, problem_dict, two_photos_problem as _two_photos

EXAMPLES = ["examples/barcelona_port.toml", "examples/barcelona_eixample.toml",
            "examples/barcelona_eixample_4units.toml"]


@pytest.fixture(params=EXAMPLES)
def example(request, repo_root):
    return adjust.load(repo_root / request.param)


def _station(solution):
    (only,) = solution.stations.values()
    return only


def test_minimal_case_adjustment_equals_closed_form(example):
    adjusted = adjust.solve(example)
    closed = adjust.solve(example, method="closed-form")
    a, c = _station(adjusted), _station(closed)
    assert adjusted.redundancy == 0 and adjusted.sigma0_post is None and a.covariance_posterior is None
    assert np.allclose(a.xy, c.xy, rtol=1e-10)
    assert np.allclose(a.covariance, c.covariance, rtol=1e-8)
    assert np.allclose([o.residual for o in adjusted.observations], 0, atol=1e-9)


def test_minimal_case_cross_ratio_formulation_equals_collinearity(example):
    image = _station(adjust.solve(example, model="collinearity"))
    ratios = _station(adjust.solve(example, model="cross-ratio"))
    assert np.allclose(image.xy, ratios.xy, rtol=1e-10)
    assert np.allclose(image.covariance, ratios.covariance, rtol=1e-8)


def test_principal_distance_of_example_1_is_positive(repo_root):
    solution = adjust.solve(adjust.load(repo_root / EXAMPLES[0]))
    c = solution.photos["photo1"]["parameters"]["principal_distance"]["value"]
    assert 1831 < c < 1833  # issue 2: "about 1832 units for example 1"


@pytest.mark.parametrize("model", ["collinearity", "cross-ratio"])
def test_adjustment_does_not_depend_on_the_order_of_the_landmarks(repo_root, model):
    base = adjust.load(repo_root / EXAMPLES[0])
    reference_station = _station(adjust.solve(base, model=model))
    photo = base.photos[0]
    for order in list(permutations(range(5)))[::7]:
        keys = [photo.landmarks[i] for i in order]
        data = {"landmarks": [{"id": k, "xy": base.landmarks[k].xy.tolist(), "sigma": 3.0} for k in keys],
                "photos": [{"id": "p", "station": "s", "sigma": 2.0,
                            "u": {k: float(photo.u[photo.landmarks.index(k)]) for k in keys}}]}
        st = _station(adjust.solve(adjust.from_dict(data), model=model))
        assert np.allclose(st.xy, reference_station.xy, rtol=1e-10)
        assert np.allclose(st.covariance, reference_station.covariance, rtol=1e-8)


def _synthetic(n, noise, seed=5, sigma_u=1.0, sigma_map=2.0):
    rng = np.random.default_rng(seed)
    station = np.array([120.0, -80.0])
    landmarks = fan_of_landmarks(n, station=station, seed=seed)
    u = image_coordinates(station, landmarks, np.radians(62), 1700.0, 650.0)
    noisy_u = u + noise * sigma_u * rng.normal(size=n)
    noisy_map = landmarks + noise * sigma_map * rng.normal(size=(n, 2))
    data = problem_dict(noisy_map, [{"id": "p", "station": "s", "sigma": sigma_u,
                                     "u": {f"L{i}": float(v) for i, v in enumerate(noisy_u)}}],
                        sigma_map=sigma_map)
    return adjust.from_dict(data), station


def test_formulations_agree_exactly_on_exact_data_with_more_landmarks():
    problem, truth = _synthetic(9, noise=0.0)
    image = adjust.solve(problem, model="collinearity")
    ratios = adjust.solve(problem, model="cross-ratio")
    assert image.redundancy == ratios.redundancy == 9 - 5
    assert np.allclose(_station(image).xy, truth, atol=1e-7)
    assert np.allclose(_station(ratios).xy, truth, atol=1e-7)
    # eliminating κ, c, u0 through the invariants is exact in the linearised model
    assert np.allclose(_station(image).covariance, _station(ratios).covariance, rtol=1e-8)


def test_formulations_agree_to_first_order_with_noise():
    # the difference of the two estimates is of second order in the noise: ten times less
    # noise must give about a hundred times less difference (a first-order difference would give ten)
    differences = []
    for noise in (1.0, 0.1):
        problem, _ = _synthetic(9, noise=noise, seed=11)
        image = _station(adjust.solve(problem, model="collinearity"))
        ratios = _station(adjust.solve(problem, model="cross-ratio"))
        differences.append(np.linalg.norm(image.xy - ratios.xy))
        assert np.allclose(image.covariance, ratios.covariance, rtol=0.05 * noise)
    assert 30 < differences[0] / differences[1] < 300


def test_twelve_landmarks_two_photos_one_station():
    problem, truth = _two_photos(noise_seed=3)
    solution = adjust.solve(problem)
    # image coordinates − 2 (station) − 3 (projective) − 1 (calibrated); landmarks cancel out
    assert solution.redundancy == 8 + 8 - 2 - 3 - 1
    assert set(solution.stations) == {"roof"}
    station = solution.stations["roof"]
    assert station.covariance_posterior is not None and solution.sigma0_post is not None
    assert np.allclose(station.covariance_posterior, solution.sigma0_post ** 2 * station.covariance)
    assert np.all(np.abs(station.xy - truth) < 5 * station.sigma)
    numbers = [o.redundancy_number for o in solution.observations]
    numbers += [n for lm in solution.landmarks.values() for n in lm["redundancy_numbers"]]
    assert np.isclose(sum(numbers), solution.redundancy)
    assert all(-1e-12 <= n <= 1 + 1e-12 for n in numbers)
    tele = solution.photos["tele"]["parameters"]
    assert tele["principal_distance"]["status"] == "fixed" and tele["principal_distance"]["sigma"] == 0


def test_monte_carlo_of_the_two_photo_problem():
    # the predicted a-priori covariance and E[σ̂0²] = σ0² = 1, against 300 noisy solves
    _, truth = _two_photos()
    predicted = adjust.solve(_two_photos()[0]).stations["roof"].covariance
    runs = 300
    stations, factors = [], []
    for seed in range(runs):
        solution = adjust.solve(_two_photos(noise_seed=1000 + seed)[0])
        stations.append(solution.stations["roof"].xy)
        factors.append(solution.sigma0_post ** 2)
    stations = np.array(stations)
    empirical = np.cov(stations.T)
    # Wishart sampling sd of each entry, sqrt((σ_ij² + σ_ii σ_jj)/(N−1)) (8 % for a variance): 4 sd
    bounds = 4 * np.sqrt((predicted ** 2 + np.outer(np.diag(predicted), np.diag(predicted))) / (runs - 1))
    assert np.all(np.abs(empirical - predicted) <= bounds)
    # σ̂0² ~ χ²_r / r with r = 10: its mean over N runs has sd sqrt(2/r/N)
    assert abs(np.mean(factors) - 1) <= 4 * np.sqrt(2 / 10 / runs)
    assert np.all(np.abs(stations.mean(axis=0) - truth) <= 4 * np.sqrt(np.diag(predicted) / runs))


def test_a_second_photo_from_the_same_station_shrinks_the_ellipse():
    problem, _ = _two_photos()
    both = adjust.solve(problem).stations["roof"].covariance
    data = problem_dict([lm.xy for lm in problem.landmarks.values()],
                        [{"id": "wide", "station": "roof", "sigma": 1.0,
                          "u": {k: float(v) for k, v in zip(problem.photos[0].landmarks, problem.photos[0].u)}}],
                        sigma_map=2.0)
    alone = adjust.solve(adjust.from_dict(data)).stations["roof"].covariance
    assert np.trace(both) < np.trace(alone)


def test_station_initial_value_from_xy0_is_used():
    problem, truth = _two_photos(noise_seed=4)
    data = problem_dict([lm.xy for lm in problem.landmarks.values()],
                        [{"id": p.id, "station": "roof", "camera": p.camera, "sigma": 1.0,
                          **({"focal": p.focal, "u0": p.principal_point} if p.camera == "calibrated" else {}),
                          "u": dict(zip(p.landmarks, map(float, p.u)))} for p in problem.photos],
                        sigma_map=2.0, stations=[{"id": "roof", "xy0": [30.0, -20.0]}])
    solution = adjust.solve(adjust.from_dict(data))
    assert solution.initial["roof"]["source"] == "xy0"
    assert np.allclose(solution.stations["roof"].xy, adjust.solve(problem).stations["roof"].xy, atol=1e-6)


def test_calibrated_photo_alone_with_three_landmarks():
    station = np.array([500.0, 200.0])
    landmarks = fan_of_landmarks(3, station=station, spread_deg=90, seed=2)
    u = image_coordinates(station, landmarks, np.radians(60), 2000.0, 800.0)
    data = problem_dict(landmarks, [{"id": "p", "station": "s", "camera": "calibrated", "focal": 2000.0,
                                     "u0": 800.0, "sigma": 1.0, "u": {f"L{i}": float(v) for i, v in enumerate(u)}}])
    solution = adjust.solve(adjust.from_dict(data))
    assert solution.redundancy == 0
    assert solution.initial["s"]["source"].startswith("three-ray")
    assert np.allclose(solution.stations["s"].xy, station, atol=1e-6)


def test_minimal_case_identity_holds_with_correlated_and_anisotropic_inputs(repo_root):
    # the generalised closed form (full Σ_u, a 2×2 Σ_P per landmark) against the adjustment
    base = adjust.load(repo_root / EXAMPLES[0])
    photo = base.photos[0]
    rng = np.random.default_rng(3)
    root = rng.normal(size=(5, 5))
    cov_u = root @ root.T / 5 + 2 * np.eye(5)
    landmarks = []
    for k in photo.landmarks:
        r = rng.normal(size=(2, 2))
        landmarks.append({"id": k, "xy": base.landmarks[k].xy.tolist(), "cov": (r @ r.T + 4 * np.eye(2)).tolist()})
    landmarks[2] = {"id": "C", "xy": base.landmarks["C"].xy.tolist(), "fixed": True}
    data = {"landmarks": landmarks,
            "photos": [{"id": "p", "station": "s", "cov": cov_u.tolist(),
                        "u": dict(zip(photo.landmarks, map(float, photo.u)))}]}
    problem = adjust.from_dict(data)
    adjusted, closed = (_station(adjust.solve(problem, method=m)) for m in ("adjustment", "closed-form"))
    ratios = _station(adjust.solve(problem, model="cross-ratio"))
    assert np.allclose(adjusted.xy, closed.xy, rtol=1e-10)
    assert np.allclose(adjusted.covariance, closed.covariance, rtol=1e-8)
    assert np.allclose(ratios.covariance, closed.covariance, rtol=1e-8)


def test_sigma0_changes_the_reference_not_the_propagated_covariance():
    problem, _ = _two_photos(noise_seed=3)
    one = adjust.solve(problem)
    data = problem_dict([lm.xy for lm in problem.landmarks.values()],
                        [{"id": p.id, "station": "roof", "camera": p.camera, "sigma": 1.0,
                          **({"focal": p.focal, "u0": p.principal_point} if p.camera == "calibrated" else {}),
                          "u": dict(zip(p.landmarks, map(float, p.u)))} for p in problem.photos],
                        sigma_map=2.0, sigma0=2.0)
    two = adjust.solve(adjust.from_dict(data))
    a, b = one.stations["roof"], two.stations["roof"]
    assert np.allclose(a.xy, b.xy, rtol=1e-12)
    assert np.allclose(a.covariance, b.covariance, rtol=1e-10)            # σ0²·Q = (AᵀΣ⁻¹A)⁻¹
    assert np.isclose(two.sigma0_post, 2 * one.sigma0_post, rtol=1e-10)    # σ̂0² = σ0²·vᵀΣ⁻¹v/r
    assert np.allclose(b.covariance_posterior, a.covariance_posterior, rtol=1e-10)  # σ̂0²·Q: σ0 cancels
    assert np.allclose(two.adjustment.cofactor, one.adjustment.cofactor / 4, rtol=1e-10)


# ------------------------------------------------------------------ correlated landmarks
def _correlated_map(repo_root, shift=2.0, own=1.0):
    """Example 1 with its landmarks from one earlier survey: a common shift σ (all five moved alike)
    plus an own σ for each — Σ_P = shift² (1 1ᵀ ⊗ I₂) + own² I₁₀."""
    data = adjust.problem.file.tomllib.loads((repo_root / "examples/barcelona_port.toml").read_text())
    ids = [entry["id"] for entry in data["landmarks"]]
    for entry in data["landmarks"]:
        del entry["sigma"]
    cov = shift ** 2 * np.kron(np.ones((5, 5)), np.eye(2)) + own ** 2 * np.eye(10)
    data["landmark_covariance"] = [{"ids": ids, "cov": cov.tolist()}]
    return data


def _correlated_scene(correlation):
    """Seven landmarks, one projective photo with noise (r = 2), map coordinates from one earlier
    survey: Σ_P = D R D with σ = 2 m and correlations ``correlation``·(random SPD pattern)."""
    rng = np.random.default_rng(11)
    station = np.array([150.0, -80.0])
    points = fan_of_landmarks(7, station=station, seed=3)
    u = image_coordinates(station, points, np.radians(60.0), 1500.0, 20.0) + rng.normal(0, 1.0, 7)
    data = problem_dict(points + rng.normal(0, 2.0, points.shape),
                        [{"id": "p", "station": "S", "sigma": 1.0, "u": {f"L{i}": float(v) for i, v in enumerate(u)}}])
    pattern = rng.normal(size=(14, 14))
    pattern = pattern @ pattern.T
    d = np.sqrt(np.diag(pattern))
    corr = correlation * pattern / np.outer(d, d) + (1 - correlation) * np.eye(14)
    for entry in data["landmarks"]:
        del entry["sigma"]
    data["landmark_covariance"] = [{"ids": [f"L{i}" for i in range(7)], "cov": (4.0 * corr).tolist()}]
    return adjust.from_dict(data, source="correlated")


def _dense_reference(problem, start, iterations=30):
    """A naive Gauss-Markov adjustment written independently of the package: numerical Jacobian by
    central differences, Σ_ll assembled whole and inverted densely, plain Gauss-Newton.

    Unknowns (x_S, y_S, κ, c, u0, x₁, y₁, …); observations u₁…u_n, then x₁, y₁, ….
    """
    photo = problem.photos[0]
    ids = list(photo.landmarks)
    n = len(ids)
    sigma_ll = np.zeros((3 * n, 3 * n))
    sigma_ll[:n, :n] = photo.covariance
    sigma_ll[n:, n:] = problem.landmark_covariances[0].covariance
    weight = np.linalg.inv(sigma_ll)
    observed = np.concatenate([photo.u, np.concatenate([problem.landmarks[k].xy for k in ids])])

    def predict(p):
        station, (kappa, c, u0), points = p[:2], p[2:5], p[5:].reshape(-1, 2)
        theta = np.arctan2(points[:, 1] - station[1], points[:, 0] - station[0])
        return np.concatenate([u0 + c * np.tan(kappa - theta), p[5:]])

    def jacobian(p):
        steps = 1e-6 * np.maximum(1.0, np.abs(p))
        return np.column_stack([(predict(p + h * e) - predict(p - h * e)) / (2 * h)
                                for h, e in zip(steps, np.eye(p.size))])

    p = start.copy()
    for _ in range(iterations):
        a = jacobian(p)
        p = p + np.linalg.solve(a.T @ weight @ a, a.T @ weight @ (observed - predict(p)))
    a = jacobian(p)
    return p, np.linalg.inv(a.T @ weight @ a)


@pytest.mark.parametrize("correlation", [0.0, 0.6])
def test_cross_covariance_of_landmarks_matches_a_dense_reference(correlation):
    problem = _correlated_scene(correlation)
    solution = adjust.solve(problem)
    result = solution.adjustment
    start = np.concatenate([solution.stations["S"].xy + 5.0, result.value("photo:p:orientation"),
                            result.value("photo:p:interior"),
                            np.concatenate([problem.landmarks[f"L{i}"].xy for i in range(7)])])
    estimate, covariance = _dense_reference(problem, start)
    station = solution.stations["S"]
    # central differences with h = 1e-6·|p| are exact to O(h²·f‴/f′) ≈ 1e-12 relative, and both
    # iterations stop far below 1e-8 σ (σ ≈ metres): 1e-6 m and 1e-7 relative are wide margins
    assert np.allclose(station.xy, estimate[:2], rtol=0, atol=1e-6)
    assert np.allclose(station.covariance, covariance[:2, :2], rtol=1e-7)
    assert solution.sigma0_post is not None


def test_correlations_change_the_station_covariance():
    """The correlated case differs from the uncorrelated one (so the reference test above is not vacuous)."""
    plain = adjust.solve(_correlated_scene(0.0)).stations["S"].covariance
    correlated = adjust.solve(_correlated_scene(0.6)).stations["S"].covariance
    assert np.linalg.norm(correlated - plain) > 0.05 * np.linalg.norm(plain)


def test_a_common_map_shift_adds_to_the_station_covariance(repo_root):
    """A common translation T of all landmarks is invisible to the photo and moves the station by T:
    in the minimal case Σ_S = Σ_S(own errors) + shift² I exactly."""
    plain = adjust.solve(adjust.from_dict(_correlated_map(repo_root, shift=0.0)))
    shifted = adjust.solve(adjust.from_dict(_correlated_map(repo_root, shift=2.0)))
    sid = next(iter(plain.stations))
    assert np.allclose(shifted.stations[sid].covariance, plain.stations[sid].covariance + 4.0 * np.eye(2),
                       rtol=1e-9)


def test_closed_form_with_correlated_landmarks_equals_the_adjustment(repo_root):
    problem = adjust.from_dict(_correlated_map(repo_root, shift=2.0))
    closed = adjust.solve(problem, method="closed-form")
    adjusted = adjust.solve(problem)
    sid = next(iter(closed.stations))
    assert np.allclose(closed.stations[sid].xy, adjusted.stations[sid].xy, atol=1e-8)
    assert np.allclose(closed.stations[sid].covariance, adjusted.stations[sid].covariance, rtol=1e-9)


def test_correlated_landmarks_report_their_rows_of_the_joint_prior():
    problem = _correlated_scene(0.6)
    solution = adjust.solve(problem)
    out = solution.to_dict()
    result = solution.adjustment
    joint = result.residuals("prior:landmark_covariance[0]")
    assert np.allclose(out["landmarks"]["L3"]["residual"], joint[6:8])
    assert set(out["landmarks"]["L3"]["tests"]) == {"x", "y"}
    total = sum(result.redundancy_numbers(g).sum() for g in result.group_names)
    assert total == pytest.approx(result.redundancy, abs=1e-9)
    # variance components: the map is one component made of the joint prior group
    from adjust.location.solver import variance_component_groups
    assert variance_component_groups(problem)["map"] == ["prior:landmark_covariance[0]"]


# ------------------------------------------------------------------ several photos from one station
def _only(problem, photo_ids, prune_landmarks):
    from dataclasses import replace
    photos = tuple(p for p in problem.photos if p.id in photo_ids)
    landmarks = problem.landmarks
    if prune_landmarks:
        used = {k for p in photos for k in p.landmarks}
        landmarks = {k: v for k, v in problem.landmarks.items() if k in used}
    return replace(problem, photos=photos, landmarks=landmarks)


@pytest.mark.parametrize("example", ["two_photos_one_station", "panorama"])
def test_photos_of_one_station_shrink_its_covariance_and_removing_one_restores_the_rest(repo_root, example):
    problem = adjust.load(repo_root / f"examples/{example}.toml")
    sid = problem.photos[0].station
    both = adjust.solve(problem).stations[sid]
    for photo in problem.photos:
        others = [p.id for p in problem.photos if p.id != photo.id]
        # without this photo (its landmarks kept, now known only from the map) …
        without = adjust.solve(_only(problem, others, prune_landmarks=False)).stations[sid]
        # … equals the problem written with the other photos and their landmarks only
        alone = adjust.solve(_only(problem, others, prune_landmarks=True)).stations[sid]
        assert np.allclose(without.xy, alone.xy, rtol=0, atol=1e-7)
        assert np.allclose(without.covariance, alone.covariance, rtol=1e-8)
        assert np.trace(both.covariance) < np.trace(alone.covariance)
    for photo in problem.photos:
        single = adjust.solve(_only(problem, [photo.id], prune_landmarks=True)).stations[sid]
        assert np.trace(both.covariance) < np.trace(single.covariance)


def test_stations_of_a_multi_station_problem_start_from_their_own_adjustment(repo_root):
    """Each closed-form start (a noisy minimal five) is first adjusted from the station's own photos:
    the start equals the solution of the problem written with those photos only."""
    from dataclasses import replace
    from adjust.location.solver import build_adjustment
    problem = adjust.load(repo_root / "examples/city_archive/city_archive.toml")
    _, initial = build_adjustment(problem)
    counts = {len(problem.photos_of(sid)) for sid in problem.stations}
    assert 1 in counts and max(counts) > 1      # one-photo stations go through the compiled batch, the rest singly
    for sid in problem.stations:
        assert initial[sid]["source"].endswith("then adjusted from its own photos")
        photos = tuple(problem.photos_of(sid))
        used = {k for p in photos for k in p.landmarks}
        alone = replace(problem, photos=photos, stations={sid: problem.stations[sid]},
                        landmarks={k: v for k, v in problem.landmarks.items() if k in used})
        solution = adjust.solve(alone)
        assert initial[sid]["source"] == f"{solution.initial[sid]['source']}, then adjusted from its own photos"
        # both stop below 1e-10 σ (σ ≤ 100 m, coordinates ~10³ m): 1e-9 relative, as in tests/batch/test_batch.py
        np.testing.assert_allclose(initial[sid]["xy"], solution.stations[sid].xy, rtol=1e-9)


def test_landmarks_no_photo_or_observation_uses_are_left_out_with_a_warning():
    from adjust.location.solver import build_adjustment

    seen = fan_of_landmarks(8, seed=4)
    u = image_coordinates((0.0, 0.0), seen, np.radians(60.0), 1500.0, 10.0)
    photos = [{"id": "P", "station": "S", "sigma": 1.0, "u": {f"L{i}": float(v) for i, v in enumerate(u)}}]
    data = problem_dict(seen, photos)
    used = adjust.solve(adjust.from_dict(data))
    unseen = fan_of_landmarks(20, heading_deg=240.0, seed=5)
    data["landmarks"] += [{"id": f"far{i}", "xy": [float(x), float(y)], "sigma": 2.0} for i, (x, y) in enumerate(unseen)]
    problem = adjust.from_dict(data)
    solution = adjust.solve(problem)
    (warning,) = [w for w in solution.warnings if "no photo or observation uses" in w]
    assert warning.startswith("20 landmarks") and warning.endswith(": far0, far1, far2, far3, far4, …")
    assert set(solution.landmarks) == set(used.landmarks)
    assert np.array_equal(solution.stations["S"].xy, used.stations["S"].xy)
    assert solution.redundancy == used.redundancy
    adjustment, _ = build_adjustment(problem)
    assert not [b for b in adjustment.blocks if b.startswith("landmark:far")]


# --------------------------------------------------------------------- a camera calibrated to a σ
def _calibrated_to_a_sigma(sigma_focal=None, sigma_u0=None, camera="calibrated"):
    """Six landmarks, exact u of a camera c = 1500, u0 = 1000 at the origin; the camera held, free or known to σ."""
    landmarks = fan_of_landmarks(6, seed=4)
    u = image_coordinates((0.0, 0.0), landmarks, np.radians(60.0), 1500.0, 1000.0)
    photo = {"id": "p", "station": "s", "camera": camera, "sigma": 2.0, "u": {f"L{i}": float(v) for i, v in enumerate(u)}}
    if camera == "calibrated":
        photo.update(focal=1500.0, u0=1000.0)
    if sigma_focal is not None:
        photo.update(sigma_focal=sigma_focal, sigma_u0=sigma_u0)
    return adjust.from_dict(problem_dict(landmarks, [photo]))


def test_a_camera_known_to_a_sigma_adds_its_prior_to_the_normal_equations():
    """Σ_xx with (c, u0) stochastic = (N_projective + P_prior)⁻¹ at the same (exact) solution: independent algebra."""
    free = adjust.solve(_calibrated_to_a_sigma(camera="projective"))
    known = adjust.solve(_calibrated_to_a_sigma(30.0, 20.0))
    assert known.adjustment.adjustment.blocks["photo:p:interior"].status == "stochastic"
    assert known.redundancy == free.redundancy + 2
    names = list(free.adjustment.adjustment.columns)
    assert names == list(known.adjustment.adjustment.columns)
    information = np.linalg.inv(free.adjustment.cofactor)
    cols = free.adjustment.adjustment.columns["photo:p:interior"]
    information[cols, cols] += np.diag([1 / 30.0 ** 2, 1 / 20.0 ** 2])
    expected = np.linalg.inv(information)
    station = free.adjustment.adjustment.columns["station:s"]
    assert np.allclose(known.stations["s"].covariance, expected[station, station], rtol=1e-9)
    assert np.allclose(known.stations["s"].xy, 0.0, atol=1e-6)
    parameters = known.cameras["p"].parameters
    assert parameters["principal_distance"].status == "stochastic"
    assert parameters["principal_distance"].sigma == pytest.approx(np.sqrt(expected[cols, cols][0, 0]), rel=1e-9)


def test_a_camera_known_to_a_sigma_lies_between_the_held_and_the_free_camera():
    held = adjust.solve(_calibrated_to_a_sigma()).stations["s"].covariance
    free = adjust.solve(_calibrated_to_a_sigma(camera="projective")).stations["s"].covariance
    tight = adjust.solve(_calibrated_to_a_sigma(1e-6, 1e-6)).stations["s"].covariance
    loose = adjust.solve(_calibrated_to_a_sigma(1e6, 1e6)).stations["s"].covariance
    middle = adjust.solve(_calibrated_to_a_sigma(30.0, 20.0)).stations["s"].covariance
    assert np.allclose(tight, held, rtol=1e-6) and np.allclose(loose, free, rtol=1e-6)
    assert np.trace(held) < np.trace(middle) < np.trace(free)


@pytest.mark.parametrize("change, message", [
    ({"sigma_focal": 30.0}, "missing field 'sigma_u0'"),
    ({"camera": "projective", "sigma_focal": 3.0, "sigma_u0": 2.0, "focal": None}, "only a calibrated or frame camera takes"),
    ({"sigma_v0": 3.0}, "only a frame camera takes v0 and sigma_v0"),
    ({"sigma_focal": -1.0, "sigma_u0": 2.0}, "sigma_focal: must be positive"),
])
def test_sigma_of_a_calibrated_camera_is_checked(change, message):
    data = problem_dict(fan_of_landmarks(6, seed=4), [{"id": "p", "station": "s", "camera": "calibrated", "sigma": 2.0,
                                                       "focal": 1500.0, "u0": 1000.0,
                                                       "u": {f"L{i}": 900.0 + 40 * i for i in range(6)}}])
    photo = data["photos"][0]
    for key, value in change.items():
        if value is None:
            photo.pop(key, None)
            photo.pop("u0", None)
        else:
            photo[key] = value
    with pytest.raises(adjust.ProblemError, match=message):
        adjust.from_dict(data)
