"""The start-acceptance rule (adjust.kernels.acceptance): its median and the rule on a stack of one."""

import numpy as np
import pytest

from adjust.kernels.acceptance import accepts, expected_errors, finite_median, reprojection_scores
from helpers import fan_of_landmarks, image_coordinates


@pytest.mark.parametrize("values", [[3.0], [2.0, 1.0], [5.0, -1.0, 4.0, 4.0, 0.5], [1.0, 2.0, 3.0, 9.0],
                                    [1.0, np.nan, 2.0], [np.inf, 1.0, 2.0, -np.inf, 7.0]])
def test_finite_median_is_numpys_median_of_the_finite_values(values):
    values = np.array(values)
    expected = np.median(values[np.isfinite(values)])
    assert finite_median(np.vstack([values, values[::-1]])).tolist() == [expected, expected]
    assert np.isnan(finite_median(np.array([[np.nan, np.inf]])))[0]


def test_an_exact_camera_is_accepted_and_a_landmark_behind_is_not():
    station, kappa, c, u0 = np.array([10.0, -20.0]), 0.7, 1500.0, 5.0
    landmarks = fan_of_landmarks(6, station=station, heading_deg=np.degrees(kappa))
    u = image_coordinates(station, landmarks, kappa, c, u0)
    one = (station[None], np.array([kappa]), np.array([c]), np.array([u0]))
    behind, error = reprojection_scores(*one, landmarks[None], u[None])
    expected = expected_errors(*one[:3], landmarks[None], np.ones((1, 6)), np.zeros((1, 6, 2, 2)))
    assert behind[0] == 0 and error[0] < 1e-9 and expected[0] == 1.0 and accepts(behind, error, expected)[0]
    landmarks[2] = 2 * station - landmarks[2]                      # mirrored through the station: behind
    behind, _ = reprojection_scores(*one, landmarks[None], u[None])
    assert behind[0] == 1 and not accepts(behind, error, expected)[0]
    # the map noise carried into the image: σ_i² = Σ_u,ii + g_iᵀ Σ_P g_i > Σ_u,ii
    assert expected_errors(*one[:3], landmarks[None], np.ones((1, 6)), np.tile(9 * np.eye(2), (1, 6, 1, 1)))[0] > 1


@pytest.mark.parametrize("interior_free", [True, False])
def test_candidate_variances_are_the_subsets_prediction_variances(interior_free):
    """a_iᵀ Q_S a_i against a dense computation: the rows by central differences of u = u0 + c·tan(κ − θ) in
    (x, y, κ[, c, u0]), Q_S = (A_Sᵀ C_S⁻¹ A_S)⁻¹ by numpy's inverse, C_S = Σ_u,SS + diag(g_iᵀ Σ_i g_i)_S.
    Differences with h = 1e-6 of each unknown's scale: truncation ~h², rounding ~ε/h ≈ 1e-10 of a row."""
    from adjust.kernels.acceptance import candidate_variances
    from adjust.models.photo1d import jacobian_terms
    rng = np.random.default_rng(5)
    station, kappa, c, u0 = np.array([120.0, -40.0]), 0.7, 1800.0, 12.0
    landmarks = fan_of_landmarks(8, station=station, heading_deg=np.degrees(kappa), seed=5)
    a = rng.normal(size=(8, 8))
    u_covariance = np.eye(8) * 4.0 + 0.1 * a @ a.T
    b = rng.normal(size=(8, 2, 2))
    landmark_covariance = b @ np.swapaxes(b, 1, 2) + np.eye(2)
    subset = np.array([0, 2, 3, 5, 7])
    got = candidate_variances(station[None], np.array([kappa]), np.array([c]), landmarks[None], subset[None],
                              u_covariance[None], landmark_covariance[None], interior_free)[0]
    unknowns = np.array([*station, kappa, c, u0])
    steps = 1e-6 * np.array([100.0, 100.0, 1.0, 1000.0, 100.0])

    def u_of(p):
        return image_coordinates(p[:2], landmarks, p[2], p[3], p[4])
    k = 5 if interior_free else 3
    design = np.column_stack([(u_of(unknowns + h) - u_of(unknowns - h)) / (2 * h[j])
                              for j, h in enumerate(np.diag(steps))])[:, :k]
    _, _, g = jacobian_terms(station, kappa, c, landmarks)
    spread = np.einsum("ni,nij,nj->n", g, landmark_covariance, g)
    c_subset = u_covariance[np.ix_(subset, subset)] + np.diag(spread[subset])
    q = np.linalg.inv(design[subset].T @ np.linalg.inv(c_subset) @ design[subset])
    np.testing.assert_allclose(got, np.einsum("nk,kl,nl->n", design, q, design), rtol=1e-6)


def test_linear_prediction_holds_at_a_ninth_of_the_nearest_distance():
    """σ_S = √λ_max of the station block (numpy's eigvalsh) against d/9, either side of the boundary, for round,
    elongated and correlated blocks; False for a non-finite block or distance."""
    from adjust.kernels.acceptance import LINEAR_PREDICTION_LIMIT, linear_prediction_holds
    assert LINEAR_PREDICTION_LIMIT == 1.0 / 9.0
    rng = np.random.default_rng(3)
    a = rng.normal(size=(50, 2, 2)) * rng.uniform(0.1, 30.0, (50, 1, 1))
    blocks = a @ np.swapaxes(a, 1, 2)
    blocks[0] = np.diag([4.0, 0.0])                                   # a line: σ_S = 2
    sigma = np.sqrt(np.linalg.eigvalsh(blocks)[:, -1])
    for factor in (1 - 1e-9, 1 + 1e-9):
        nearest = 9.0 * sigma * factor
        got = linear_prediction_holds(blocks[:, 0, 0], blocks[:, 0, 1], blocks[:, 1, 1], nearest)
        assert got.tolist() == [factor > 1] * 50
    assert not linear_prediction_holds(np.nan, 0.0, 1.0, 100.0)
    assert not linear_prediction_holds(1.0, 0.0, 1.0, np.nan)
    assert linear_prediction_holds(1.0, 0.0, 1.0, np.inf)


def test_a_candidate_too_uncertain_for_a_linear_prediction_adds_nothing():
    """Five landmarks in a narrow fan (8°) at 2–3 km with 40 m of map noise: the station's σ from Q_S is 3.5 km,
    1.75 times the nearest distance, so the own variances are zero; the same fan at 20 cm of map noise gives
    σ_S = 152 m, 0.076 of it, and they count."""
    from adjust.kernels.acceptance import candidate_variances
    station, kappa, c = np.array([0.0, 0.0]), 0.0, 1500.0
    angles = np.radians([-4.0, -2.0, 0.0, 2.0, 4.0])
    distance = np.array([2000.0, 2600.0, 2200.0, 3000.0, 2400.0])
    landmarks = np.column_stack([distance * np.cos(angles), distance * np.sin(angles)])
    subset = np.arange(5)[None]
    for sigma_map, counted in ((40.0, False), (0.2, True)):
        map_covariance = np.tile(sigma_map ** 2 * np.eye(2), (1, 5, 1, 1))
        own = candidate_variances(station[None], np.array([kappa]), np.array([c]), landmarks[None], subset,
                                  np.eye(5)[None], map_covariance, True)[0]
        assert np.all(own > 0) if counted else np.all(own == 0)
