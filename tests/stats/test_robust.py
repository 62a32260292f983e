"""Robust adjustment by IRLS: Huber and the redescending Tukey biweight."""

import numpy as np
import pytest

import adjust
from adjust.stats.robust import ESTIMATORS, LOSSES
from helpers import fan_of_landmarks, image_coordinates, problem_dict

TRUTH = np.array([100.0, 50.0])


def _problem(blunder=None, seed=7, n=14):
    rng = np.random.default_rng(seed)
    landmarks = fan_of_landmarks(n, station=TRUTH, seed=seed)
    u = image_coordinates(TRUTH, landmarks, np.radians(60), 1500.0, 500.0) + rng.normal(size=n)
    noisy = landmarks + 0.5 * rng.normal(size=landmarks.shape)
    if blunder is not None:
        u[blunder[0]] += blunder[1]
    photo = {"id": "p", "station": "s", "sigma": 1.0, "u": {f"L{i}": float(v) for i, v in enumerate(u)}}
    return adjust.from_dict(problem_dict(noisy, [photo], sigma_map=0.5))


def _pair_weights(solution, landmark):
    """Weights of the image coordinate and of the map coordinates of one landmark."""
    u = next(o.weight for o in solution.observations if o.landmark == landmark)
    return [u] + [t["weight"] for t in solution.landmarks[landmark]["tests"].values()]


def _distance(a, b, cov):
    d = a - b
    return float(np.sqrt(d @ np.linalg.solve(cov, d)))


@pytest.mark.parametrize("seed", range(4))
def test_tukey_removes_a_blunder(seed):
    clean = adjust.solve(_problem(seed=seed))
    plain = adjust.solve(_problem(blunder=(5, 30.0), seed=seed))
    robust = adjust.solve(_problem(blunder=(5, 30.0), seed=seed), robust="tukey")
    cov = clean.stations["s"].covariance
    # the blunder's image coordinate and L5's map position tell the same story (one photo sees L5):
    # one of them ends with weight 0 — which one, the data cannot say
    assert min(_pair_weights(robust, "L5")) < 1e-6
    others = [o.weight for o in robust.observations if o.landmark != "L5"]
    assert min(others) > 0.5
    assert _distance(plain.stations["s"].xy, clean.stations["s"].xy, cov) > 1
    # without the blunder's influence, the robust and the clean solutions differ by Tukey's loss of
    # efficiency (a few % in variance): well inside the 1σ ellipse
    assert _distance(robust.stations["s"].xy, clean.stations["s"].xy, cov) < 1
    assert robust.to_dict()["robust"]["estimator"] == "tukey"


@pytest.mark.parametrize("seed", range(4))
def test_huber_bounds_the_influence_of_a_blunder(seed):
    clean = adjust.solve(_problem(seed=seed))
    plain = adjust.solve(_problem(blunder=(5, 30.0), seed=seed))
    robust = adjust.solve(_problem(blunder=(5, 30.0), seed=seed), robust="huber")
    cov = clean.stations["s"].covariance
    assert min(_pair_weights(robust, "L5")) < 0.2
    # Huber's ψ is bounded, not redescending: the blunder still pulls, but less than in least squares
    pulled, robust_pull = (_distance(x.stations["s"].xy, clean.stations["s"].xy, cov) for x in (plain, robust))
    assert robust_pull < 0.5 * pulled


def test_weight_functions_and_their_objectives():
    u = np.array([0.0, 1.0, 1.5, 3.0, 5.0])
    assert np.allclose(ESTIMATORS["huber"](u), [1, 1, 1, 0.5, 0.3])
    c = 4.685
    assert np.allclose(ESTIMATORS["tukey"](u), [1, (1 - (1 / c) ** 2) ** 2, (1 - (1.5 / c) ** 2) ** 2,
                                                (1 - (3 / c) ** 2) ** 2, 0])
    # ω = ρ'(u)/u: check against a numerical derivative of the objective
    x = np.array([0.3, 1.2, 2.0, 4.0])
    for name in ESTIMATORS:
        h = 1e-6
        derivative = (LOSSES[name](x + h) - LOSSES[name](x - h)) / (2 * h)
        assert np.allclose(ESTIMATORS[name](x), derivative / x, rtol=1e-6)


def test_default_stays_plain_least_squares():
    solution = adjust.solve(_problem())
    assert solution.robust is None and solution.observations[0].weight is None


def test_vce_and_robust_together_are_refused():
    with pytest.raises(adjust.ProblemError, match="either vce or robust"):
        adjust.solve(_problem(), vce=True, robust="huber")


def test_optimistic_sigmas_do_not_turn_good_observations_into_blunders():
    # the stated σ are three times too small and there is no blunder: the robust scale absorbs it
    rng = np.random.default_rng(11)
    landmarks = fan_of_landmarks(30, station=TRUTH, seed=11)
    u = image_coordinates(TRUTH, landmarks, np.radians(60), 1500.0, 500.0) + 3.0 * rng.normal(size=30)
    photo = {"id": "p", "station": "s", "sigma": 1.0, "u": {f"L{i}": float(v) for i, v in enumerate(u)}}
    data = problem_dict(landmarks + 0.2 * rng.normal(size=landmarks.shape), [photo], sigma_map=0.2)
    plain = adjust.solve(adjust.from_dict(data))
    robust = adjust.solve(adjust.from_dict(data), robust="tukey")
    assert not plain.global_test.passed
    # 1.4826·MAD of ~30 values has a relative sd of about 1.67/√N ≈ 0.3
    assert abs(robust.robust["scale"] - 3) <= 4 * 0.3 * 3
    assert robust.robust["rejected"] == 0
    assert min(o.weight for o in robust.observations) > 0.1
    assert np.allclose([o.sigma for o in robust.observations], 1.0)  # the stated σ is reported
