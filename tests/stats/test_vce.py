"""Variance component estimation (Förstner)."""

import numpy as np

import adjust
from adjust.stats.vce import estimate_variance_components
from helpers import fan_of_landmarks, image_coordinates, problem_dict

TRUTH = np.array([0.0, 0.0])
STATIONS = np.array([[0.0, 0.0], [3000.0, 0.0], [1500.0, 2600.0]])


def _problem(n, true_sigma_u, stated_sigma_u, sigma_map=0.5, seed=0, fixed_map=False):
    """One projective photo of n landmarks (each landmark seen only there); ``fixed_map``: exact, fixed map."""
    rng = np.random.default_rng(seed)
    landmarks = fan_of_landmarks(n, station=TRUTH, spread_deg=110, near=300, far=2500, seed=seed)
    u = image_coordinates(TRUTH, landmarks, np.radians(60), 1500.0, 500.0) + true_sigma_u * rng.normal(size=n)
    noisy = landmarks + (0 if fixed_map else sigma_map) * rng.normal(size=landmarks.shape)
    photo = {"id": "p", "station": "s", "sigma": stated_sigma_u, "u": {f"L{i}": float(v) for i, v in enumerate(u)}}
    data = problem_dict(noisy, [photo], sigma_map=sigma_map)
    if fixed_map:
        for landmark in data["landmarks"]:
            del landmark["sigma"]
            landmark["fixed"] = True
    return adjust.from_dict(data)


def _network(n, true_sigma_u, stated_sigma_u, sigma_map=3.0, seed=0):
    """Three stations around a square, each photographing the same n landmarks: the map is controlled."""
    rng = np.random.default_rng(seed)
    centre = STATIONS.mean(axis=0)
    radius = 700 * np.sqrt(rng.uniform(size=n))
    angle = rng.uniform(0, 2 * np.pi, n)
    landmarks = centre + np.column_stack([radius * np.cos(angle), radius * np.sin(angle)])
    photos = []
    for k, station in enumerate(STATIONS):
        kappa = np.arctan2(*(centre - station)[::-1])
        u = image_coordinates(station, landmarks, kappa, 1500.0, 500.0) + true_sigma_u * rng.normal(size=n)
        photos.append({"id": f"p{k}", "station": f"s{k}", "sigma": stated_sigma_u,
                       "u": {f"L{i}": float(v) for i, v in enumerate(u)}})
    noisy = landmarks + sigma_map * rng.normal(size=landmarks.shape)
    return adjust.from_dict(problem_dict(noisy, photos, sigma_map=sigma_map))


def test_photo_sigma_wrong_by_three_gives_a_component_near_nine():
    # one photo, 60 landmarks, a map far better than the photo: the map component is not estimable
    # (its redundancy share is tiny) and held at 1; the photo's is 9 within 4 sd, 9·√(2/r_k)
    solution = adjust.solve(_problem(60, true_sigma_u=3.0, stated_sigma_u=1.0, sigma_map=0.2), vce=True)
    photo = solution.variance_components["photo p"]
    assert abs(photo.factor - 9) <= 4 * 9 * np.sqrt(2 / photo.redundancy), photo
    assert photo.redundancy > 50
    assert not solution.variance_components["map"].estimated
    assert any("'map' is not estimable" in w for w in solution.warnings)
    # at convergence the variance factor of the estimated group is 1: Ω_k = r_k
    doc = solution.to_dict()["variance_components"]
    assert doc["photo p"]["groups"] == ["photo:p"] and doc["map"]["estimated"] is False


def test_several_photos_and_the_map_in_one_estimation():
    solution = adjust.solve(_network(30, true_sigma_u=3.0, stated_sigma_u=1.0), vce=True)
    components = solution.variance_components
    # each factor within 4 standard deviations of the true value, f_true·√(2/r_k) (the sd of
    # vᵀPv/r_k for r_k degrees of freedom)
    for k in range(3):
        c = components[f"photo p{k}"]
        assert abs(c.factor - 9) <= 4 * 9 * np.sqrt(2 / c.redundancy), c
    c = components["map"]
    assert abs(c.factor - 1) <= 4 * np.sqrt(2 / c.redundancy), c
    assert np.isclose(sum(c.redundancy for c in components.values()), solution.redundancy)
    # at convergence the overall variance factor is 1: Σ Ω_k = Σ r_k
    assert np.isclose(solution.sigma0_post, 1.0, atol=1e-3)


def test_components_are_unbiased_over_repetitions():
    # the mean over 40 seeds of the photo's factor is 9 within 4 sd of the mean (a fixed map: one component)
    values = np.array([adjust.solve(_problem(20, 3.0, 1.0, seed=s, fixed_map=True), vce=True)
                       .variance_components["photo p"].factor for s in range(40)])
    assert abs(values.mean() - 9) <= 4 * values.std(ddof=1) / np.sqrt(len(values))


def test_correct_sigmas_give_a_factor_near_one():
    solution = adjust.solve(_problem(40, 1.0, 1.0, sigma_map=0.2, seed=5), vce=True)
    c = solution.variance_components["photo p"]
    assert abs(c.factor - 1) <= 4 * np.sqrt(2 / c.redundancy), c


def test_a_single_photo_separates_image_and_map_errors_poorly_and_says_so():
    # each landmark seen once: its image coordinate and its map position inform the same ray
    solution = adjust.solve(_problem(40, 1.0, 1.0), vce=True)
    assert solution.variance_components["map"].redundancy < 10
    assert any("variance component 'map'" in w for w in solution.warnings)


def test_engine_level_call_on_groups():
    problem = _problem(25, 2.0, 1.0, sigma_map=0.1, seed=3)
    adjustment, _ = adjust.build_adjustment(problem)
    result, components, iterations = estimate_variance_components(
        adjustment, {"image": ["photo:p"], "map": [f"prior:landmark:L{i}" for i in range(25)]})
    image = components[0]
    assert iterations >= 1 and image.name == "image" and image.estimated
    assert abs(image.factor - 4) <= 4 * 4 * np.sqrt(2 / image.redundancy)
