"""The start-acceptance rule (adjust.kernels.acceptance): its median and the rule on a stack of one."""

import numpy as np
import pytest

from adjust.kernels.acceptance import accepts, expected_errors, finite_median, reprojection_scores
from helpers import fan_of_landmarks, image_coordinates, singular_subset_scene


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


def _scene(n=8, seed=5):
    rng = np.random.default_rng(seed)
    station, kappa, c, u0 = np.array([120.0, -40.0]), 0.7, 1800.0, 12.0
    landmarks = fan_of_landmarks(n, station=station, heading_deg=np.degrees(kappa), seed=seed)
    a = rng.normal(size=(n, n))
    u_covariance = np.eye(n) * 4.0 + 0.1 * a @ a.T
    b = rng.normal(size=(n, 2, 2))
    landmark_covariance = b @ np.swapaxes(b, 1, 2) + np.eye(2)
    return station, kappa, c, u0, landmarks, image_coordinates(station, landmarks, kappa, c, u0), u_covariance, \
        landmark_covariance


@pytest.mark.parametrize("calibrated, subset", [(False, [0, 2, 3, 5, 7]), (True, [0, 2, 3, 5, 7]), (True, [1, 4, 6])])
def test_candidate_variances_are_those_of_the_start_rules_residuals(calibrated, subset):
    """σ_i² against the residuals the rule scores, differentiated: r(u, P) = u − û, the candidate from the subset's
    landmarks (the Chasles closed form on five — c, u0 among its unknowns on a calibrated photo too — or the
    three-ray resection on three), the camera refitted there from all eight (fit_cameras, projective or
    calibrated), û the model at both; J = ∂r/∂(u, P) by central differences (h = 1e-4: truncation ~h²·r‴,
    rounding ~ε·|u|/h ≈ 1e-10 relative), Var r_i = (J Σ Jᵀ)_ii, Σ = diag(Σ_u, Σ_P,i) with a full Σ_u.  The
    first-order formula is exact to the differences: it tests the weights of the refit (refit_weights) and
    the sensitivity of the candidate.  Where the guard holds (here it does) the two agree to 1e-6."""
    from adjust.kernels.acceptance import candidate_variances
    from adjust.kernels.initial import fit_cameras
    from adjust.models.chasles import closed_form_stations
    from adjust.models.resection import camera_bearings, three_ray_resection
    station, kappa, c, u0, landmarks, u, u_covariance, landmark_covariance = _scene()
    n, subset = len(u), np.array(subset)
    known = (np.array([c]), np.array([u0])) if calibrated else (None, None)

    def residuals(x):
        uu, points = x[:n], x[n:].reshape(n, 2)
        if len(subset) == 5:
            at = closed_form_stations(points[None, subset], uu[None, subset])
        else:
            at = three_ray_resection(points[subset], -camera_bearings(uu, c, u0)[subset])[None]
        k, cc, uu0, _, _ = fit_cameras(points[None], uu[None], at, *known)
        return uu - image_coordinates(at[0], points, k[0], cc[0], uu0[0])

    x0 = np.concatenate([u, landmarks.ravel()])
    jacobian = np.column_stack([(residuals(x0 + e) - residuals(x0 - e)) / 2e-4 for e in 1e-4 * np.eye(3 * n)])
    sigma = np.zeros((3 * n, 3 * n))
    sigma[:n, :n] = u_covariance
    for i in range(n):
        sigma[n + 2 * i:n + 2 * i + 2, n + 2 * i:n + 2 * i + 2] = landmark_covariance[i]
    got = candidate_variances(station[None], np.array([kappa]), np.array([c]), landmarks[None], subset[None],
                              u_covariance[None], landmark_covariance[None], not calibrated,
                              subset_interior_free=len(subset) == 5)[0]
    np.testing.assert_allclose(got, np.einsum("ij,jk,ik->i", jacobian, sigma, jacobian), rtol=1e-6)


def test_the_expected_size_has_the_image_noise_as_its_floor():
    """max(√median σ_i², √median Σ_u,ii): a five-point candidate fits its five (σ_i² → 0) and is not refused for
    rounding; σ_i² above the image noise decides."""
    station, kappa, c, u0, landmarks, u, u_covariance, landmark_covariance = _scene(6)
    one = (station[None], np.array([kappa]), np.array([c]), landmarks[None], np.full((1, 6), 4.0))
    assert expected_errors(*one, candidate_variance=np.zeros((1, 6)))[0] == 2.0
    assert expected_errors(*one, candidate_variance=np.array([[1.0, 9.0, 25.0, 25.0, 49.0, np.nan]]))[0] == 5.0
    assert expected_errors(*one, candidate_variance=np.full((1, 6), np.nan))[0] == 2.0


def test_linear_reach_and_the_refit_weights():
    from adjust.kernels.acceptance import linear_reach, refit_weights
    assert linear_reach(np.array([[300.0, 100.0, np.nan]]), np.array([[0.0, 1.5, 0.0]]))[0] == 50.0
    assert linear_reach(np.array([[np.nan]]), np.array([[0.0]]))[0] == np.inf
    tangent = np.tan(np.radians(30.0))
    assert refit_weights(tangent, True) == pytest.approx(0.75) and refit_weights(tangent, False) == pytest.approx(0.5625)


def test_linear_prediction_holds_within_a_tenth_of_neglected_variance():
    """σ_S = √λ_max of the station block (numpy's eigvalsh) against ρ/√20, either side of the boundary, for round,
    elongated and correlated blocks; False for a NaN block or reach."""
    from adjust.kernels.acceptance import LINEAR_PREDICTION_LIMIT, linear_prediction_holds
    assert 2 * LINEAR_PREDICTION_LIMIT ** 2 == pytest.approx(0.1)
    rng = np.random.default_rng(3)
    a = rng.normal(size=(50, 2, 2)) * rng.uniform(0.1, 30.0, (50, 1, 1))
    blocks = a @ np.swapaxes(a, 1, 2)
    blocks[0] = np.diag([4.0, 0.0])                                   # a line: σ_S = 2
    sigma = np.sqrt(np.linalg.eigvalsh(blocks)[:, -1])
    for factor in (1 - 1e-9, 1 + 1e-9):
        reach = np.sqrt(20.0) * sigma * factor
        got = linear_prediction_holds(blocks[:, 0, 0], blocks[:, 0, 1], blocks[:, 1, 1], reach)
        assert got.tolist() == [factor > 1] * 50
    assert not linear_prediction_holds(np.nan, 0.0, 1.0, 100.0)
    assert not linear_prediction_holds(1.0, 0.0, 1.0, np.nan)


def test_a_candidate_too_uncertain_for_the_propagation_is_scored_by_the_noise_alone():
    """Seven landmarks in a narrow fan (8°) at 2–3 km, the candidate from the first five: with 40 m of map noise the
    station's σ from Q_S is kilometres, beyond ρ/√20, so σ_i² = Σ_u,ii + g_iᵀ Σ_i g_i (computed here from g); with
    20 cm the first-order variances count instead (the five's own residuals below the noise: they fit them)."""
    from adjust.kernels.acceptance import candidate_variances
    from adjust.models.photo1d import jacobian_terms
    station, kappa, c = np.array([0.0, 0.0]), 0.0, 1500.0
    angles = np.radians([-4.0, -2.0, 0.0, 2.0, 4.0, -3.0, 3.0])
    distance = np.array([2000.0, 2600.0, 2200.0, 3000.0, 2400.0, 2800.0, 2100.0])
    landmarks = np.column_stack([distance * np.cos(angles), distance * np.sin(angles)])
    _, _, g = jacobian_terms(station[None], np.array([kappa]), np.array([c]), landmarks[None])
    for sigma_map, counted in ((40.0, False), (0.2, True)):
        map_covariance = np.tile(sigma_map ** 2 * np.eye(2), (1, 7, 1, 1))
        plain = 1.0 + sigma_map ** 2 * np.sum(g[0] ** 2, axis=1)
        got = candidate_variances(station[None], np.array([kappa]), np.array([c]), landmarks[None],
                                  np.arange(5)[None], np.eye(7)[None], map_covariance, True)[0]
        if counted:
            assert np.all(got[:5] < plain[:5])
        else:
            np.testing.assert_allclose(got, plain, rtol=1e-12)


@pytest.mark.parametrize("spread, singular", [(1e-5, True), (1e-3, False)])
def test_a_subset_failing_the_singularity_rule_alone_is_scored_by_the_noise(spread, singular):
    """The singularity rule on its own: a subset whose station passes the linearity guard (σ_S ≈ 12 m against
    ρ/√20 ≈ 186 m) but whose normal matrix is singular by the rule: σ_i² = Σ_u,ii (fixed landmarks); the same
    photo with the rays 1e-3 apart is regular, and the first-order variances are used."""
    from adjust.engine.linalg import CONDITION_LIMIT
    from adjust.kernels.acceptance import candidate_variances, linear_reach
    from adjust.kernels.gauss_newton import reduced_solution
    from adjust.models.photo1d import core_design, jacobian_terms
    station, kappa, c, landmarks, u_covariance, landmark_covariance = singular_subset_scene(spread)
    tangent, c_secant2, g = jacobian_terms(station[None], np.array([kappa]), np.array([c]), landmarks[None])
    design = core_design(tangent, c_secant2, g, True)[:, :5]
    q, _, condition = reduced_solution(design, design, np.zeros((1, 5)))
    assert (condition[0] > CONDITION_LIMIT) == singular
    reach = linear_reach(np.hypot(*landmarks.T)[None], tangent)[0]
    assert np.sqrt(np.linalg.eigvalsh(q[0, :2, :2])[-1]) < reach / np.sqrt(20.0) / 10      # the guard holds, widely
    got = candidate_variances(station[None], np.array([kappa]), np.array([c]), landmarks[None], np.arange(5)[None],
                              u_covariance[None], landmark_covariance[None], True)[0]
    assert np.all(got == 1.0) == singular
