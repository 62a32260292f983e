"""The conformance suite: every numba function of adjust.kernels.compiled against the one home of its algorithm.

numba compiles neither the broadcasting nor the ``...`` indexing of the vectorised originals, so the
compiled kernels keep scalar copies of the photo model (adjust/models/photo1d.py), the Chasles closed form
(adjust/models/chasles.py), the camera fit (adjust/models/resection.py) and the start-acceptance rule
(adjust/kernels/acceptance.py).  Each copy is checked here on its own, so that a change to the home
that is not carried into the copy fails before any whole-result comparison does.  Tolerances: the same
operations in the same order agree to the last bits (1e-14); where the copy sums in another order (the
24 directions of the Chasles fit, the Gram matrices of the camera fit) to 1e-10 relative (cond ~ 1 of
those small systems, times ~1e3 for the station's distance over the landmarks' spread).
"""

import numpy as np
import pytest

from adjust.engine import termination
from adjust.kernels import acceptance, compiled
from adjust.kernels.acceptance import (accepts, candidate_variances, expected_errors, finite_median,
                                       reprojection_scores)
from adjust.kernels.gauss_newton import HorizontalModel, PhotoStack, reduced_solution, step_in_sigma, weighted_norm
from adjust.models.chasles import CUBIC_DIRECTIONS, closed_form_stations, second_roots
from adjust.models.photo1d import image_coordinates as image_coordinates_of_stack, jacobian_terms, tangents
from adjust.models.resection import fit_cameras, fit_orientations, three_ray_resection
from helpers import check_conformance, fan_of_landmarks, image_coordinates, singular_subset_scene


def _scenes(count, n, noise, seed):
    """Stations, headings, landmarks (count, n, 2) and noisy image coordinates of random one-photo scenes."""
    rng = np.random.default_rng(seed)
    stations = rng.uniform(-500, 500, (count, 2))
    kappa = rng.uniform(-np.pi, np.pi, count)
    c, u0 = rng.uniform(500, 3000, count), rng.uniform(-50, 50, count)
    landmarks = np.array([fan_of_landmarks(n, station=s, heading_deg=np.degrees(k), seed=seed + i)
                          for i, (s, k) in enumerate(zip(stations, kappa))])
    u = np.array([image_coordinates(s, p, k, cc, uu) for s, p, k, cc, uu in zip(stations, landmarks, kappa, c, u0)])
    return stations, kappa, c, u0, landmarks, u + noise * rng.normal(size=u.shape)


def _covariances(count, n, seed):
    rng = np.random.default_rng(seed)
    a = rng.normal(size=(count, n, 2, 2))
    landmark = a @ np.swapaxes(a, -1, -2) * rng.uniform(0, 9, (count, n, 1, 1))
    landmark[:, 0] = 0.0                                                   # a fixed landmark
    u_covariance = np.zeros((count, n, n))
    u_covariance[:, np.arange(n), np.arange(n)] = rng.uniform(0.25, 4, (count, n))
    return u_covariance, landmark


def test_photo_terms_equal_the_photo_model():
    stations, kappa, c, u0, landmarks, _ = _scenes(40, 6, 0.0, 1)
    landmarks[3, 2] = stations[3] + [1.0, 0.0]          # a landmark beside the station, perpendicular-ish
    along, tangent = tangents(stations, kappa, landmarks)
    u = image_coordinates_of_stack(stations, kappa, c, u0, landmarks)
    tangent_j, c_secant2, g = jacobian_terms(stations, kappa, c, landmarks)
    for b in range(len(stations)):
        for i in range(landmarks.shape[1]):
            got = compiled._photo_terms(landmarks[b, i, 0], landmarks[b, i, 1], stations[b, 0], stations[b, 1],
                                        np.cos(kappa[b]), np.sin(kappa[b]), c[b])
            expected = (along[b, i], tangent[b, i], c_secant2[b, i], g[b, i, 0], g[b, i, 1])
            np.testing.assert_allclose(got, expected, rtol=1e-14)
            np.testing.assert_allclose(
                compiled._image_coordinate(landmarks[b, i, 0], landmarks[b, i, 1], stations[b, 0], stations[b, 1],
                                           np.cos(kappa[b]), np.sin(kappa[b]), c[b], u0[b]), u[b, i], rtol=1e-14)
    np.testing.assert_array_equal(tangent_j, tangent)


@pytest.mark.parametrize("noise", [0.0, 2.0])
def test_closed_form_equals_closed_form_stations(noise):
    _, _, _, _, landmarks, u = _scenes(30, 5, noise, 2)
    u[4, 1] = u[4, 0]                                   # u_A = u_B: degenerate labelling
    u[5, 4] = u[5, 3]                                   # u_D = u_E
    expected = closed_form_stations(landmarks, u)
    assert np.isnan(expected[4]).all() and np.isnan(expected[5]).all()
    for b in range(len(u)):
        got = compiled._closed_form(landmarks[b], u[b], CUBIC_DIRECTIONS)
        if np.isnan(expected[b, 0]):
            assert np.isnan(got[0]) and np.isnan(got[1])
        else:
            np.testing.assert_allclose(got, expected[b], rtol=1e-10)


def _compiled_fit(landmarks, u, station, calibrated=False, focal=0.0, principal_point=0.0):
    n = len(u)
    scratch, vectors = np.empty((5, n)), np.zeros((5, 4))
    m3, m4 = np.empty((3, 3)), np.empty((2, 4, 4))
    chol, inv, out = np.zeros((4, 4)), np.zeros((4, 4)), np.zeros((4, 4))
    return compiled._fit_camera(landmarks, u, station[0], station[1], calibrated, focal, principal_point, scratch,
                                vectors, m3, m4, chol, inv, out)


@pytest.mark.parametrize("calibrated", [False, True])
@pytest.mark.parametrize("noise", [0.0, 3.0])
def test_fit_camera_equals_the_camera_fit_and_its_score(calibrated, noise):
    stations, _, c, u0, landmarks, u = _scenes(30, 7, noise, 3)
    start = stations + np.random.default_rng(5).normal(scale=20.0, size=stations.shape)     # an approximate start
    start[7] = landmarks[7, 2] + [40.0, -30.0]            # among the landmarks: some behind the camera
    if calibrated:
        kappa = fit_orientations(start, landmarks, u, c, u0)
        fitted_c, fitted_u0 = c, u0
    else:
        kappa, fitted_c, fitted_u0 = fit_cameras(start, landmarks, u)
    behind, error = reprojection_scores(start, kappa, fitted_c, fitted_u0, landmarks, u)
    assert behind[7] > 0
    for b in range(len(u)):
        k, cc, uu, got_behind, got_error = _compiled_fit(landmarks[b], u[b], start[b], calibrated, c[b], u0[b])
        assert abs(np.angle(np.exp(1j * (k - kappa[b])))) < 1e-10
        np.testing.assert_allclose([cc, uu], [fitted_c[b], fitted_u0[b]], rtol=1e-9, atol=1e-9)
        assert got_behind == behind[b]
        np.testing.assert_allclose(got_error, error[b], rtol=1e-8, atol=1e-9)


def test_expected_error_and_acceptance_equal_the_rule():
    """_expected_error and _accepts against expected_errors and accepts: σ_i² given (some NaN, some rows all
    below the image noise, whose median then decides), errors either side of the expected size, some landmarks
    behind."""
    stations, kappa, c, u0, landmarks, u = _scenes(60, 6, 1.0, 4)
    count, n = u.shape
    u_covariance, landmark_covariance = _covariances(count, n, 6)
    rng = np.random.default_rng(9)
    variances = rng.uniform(0, 20, (count, n))                          # a candidate's σ_i²
    variances[::3] *= 0.01                                              # below the image noise: its floor decides
    variances[1::7, 2] = np.nan
    image = np.einsum("bii->bi", u_covariance)
    expected = expected_errors(stations, kappa, c, landmarks, image, landmark_covariance,
                               candidate_variance=variances)
    error = expected * rng.uniform(0.3, 3.0, count)                  # either side of the expected size
    behind = (rng.uniform(size=count) < 0.2).astype(int)
    rule = accepts(behind, error, expected)
    assert rule.any() and not rule.all()
    variance, work = np.empty(n), np.empty(n)
    for b in range(count):
        got = compiled._expected_error(u_covariance[b], variances[b], variance, work)
        np.testing.assert_allclose(got, expected[b], rtol=1e-14)
        assert compiled._accepts(behind[b], error[b], got) == rule[b]


@pytest.mark.parametrize("calibrated, size, correlated", [(False, 5, True), (True, 5, True), (True, 3, True),
                                                        (False, 5, False), (True, 3, False)])
def test_candidate_variances_equal_the_rule(calibrated, size, correlated):
    """_candidate_variances against candidate_variances: the first-order σ_i² of the residuals (a full Σ_u, or a
    diagonal one, which the copy sums in O(n); a five-subset solved with c, u0 free, as the Chasles closed form, on
    a calibrated photo too), and C_ii where the
    subset fails the singularity rule (the last: its landmarks made one) or the linearity guard (the first: a
    landmark 0.7 m from the station; and those the random scenes make).  The same sums in other orders: the
    variances are differences of terms of C's size (a candidate fits its own landmarks), so they agree to
    cond(N_S) ε ≲ 1e-8 of C_ii."""
    stations, kappa, c, u0, landmarks, u = _scenes(30, 8, 1.0, 12)
    count, n = u.shape
    u_covariance, landmark_covariance = _covariances(count, n, 13)
    if correlated:
        a = np.random.default_rng(14).normal(size=(count, n, n))
        u_covariance = u_covariance + 0.1 * a @ np.swapaxes(a, 1, 2)
    subset = np.array([np.sort(np.random.default_rng(b).choice(n, size, replace=False)) for b in range(count)])
    landmarks[-1, subset[-1]] = landmarks[-1, subset[-1, 0]]             # a singular subset: one point
    outside = np.setdiff1d(np.arange(n), subset[0])[0]
    landmarks[0, outside] = stations[0] + 0.5                            # 0.7 m away: no linear prediction
    expected = candidate_variances(stations, kappa, c, landmarks, subset, u_covariance, landmark_covariance,
                                   not calibrated, subset_interior_free=size == 5)
    _, _, g = jacobian_terms(stations, kappa, c, landmarks)
    plain = np.einsum("bii->bi", u_covariance) + np.einsum("bni,bnij,bnj->bn", g, landmark_covariance, g)
    noise_only = np.all(expected == plain, axis=1)
    assert noise_only[0] and noise_only[-1] and not noise_only.all()
    own, design, m5, s5 = np.empty(n), np.empty((n, 5)), np.empty((7, 5, 5)), np.empty(5)
    v, kn = np.empty((n, n)), np.empty((9, n))
    for b in range(count):
        compiled._candidate_variances(landmarks[b], stations[b, 0], stations[b, 1], kappa[b], c[b], subset[b], size,
                                      calibrated, size == 3, u_covariance[b], landmark_covariance[b], own, design,
                                      m5, s5, v, kn)
        np.testing.assert_allclose(own, expected[b], rtol=1e-7, atol=1e-8 * np.max(plain[b]))


@pytest.mark.parametrize("spread", [1e-5, 1e-3])
def test_candidate_variances_follow_the_singularity_rule_alone(spread):
    """The copy on test_acceptance's subset that fails the singularity rule alone (1e-5) or is regular (1e-3)."""
    station, kappa, c, landmarks, u_covariance, landmark_covariance = singular_subset_scene(spread)
    expected = candidate_variances(station[None], np.array([kappa]), np.array([c]), landmarks[None],
                                   np.arange(5)[None], u_covariance[None], landmark_covariance[None], True)[0]
    own = np.empty(8)
    compiled._candidate_variances(landmarks, station[0], station[1], kappa, c, np.arange(5), 5, False, False,
                                  u_covariance, landmark_covariance, own, np.empty((8, 5)), np.empty((7, 5, 5)),
                                  np.empty(5), np.empty((8, 8)), np.empty((9, 8)))
    np.testing.assert_allclose(own, expected, rtol=1e-6, atol=1e-8)


def test_the_equilibrated_inverse_equals_reduced_solution_and_its_nan():
    """equilibrated_inverse against reduced_solution: Q and the condition of well-scaled and badly scaled 6 × 6
    normal matrices, and NaN for a singular one (Cholesky gives NaN; Python's max would drop a NaN column and
    call the matrix well conditioned, numpy's max does not)."""
    rng = np.random.default_rng(11)
    design = rng.normal(size=(4, 12, 6)) * rng.uniform(0.01, 100, (4, 1, 6))
    design[3, :, 5] = 0.0                                                # a column of zeros: singular
    with np.errstate(all="ignore"):                                     # 0/0 in the singular one
        q, _, condition = reduced_solution(design, design, np.zeros((4, 12)))
    assert np.isnan(condition[3]) and np.all(np.isfinite(condition[:3]))
    for b in range(4):
        out = np.empty((6, 6))
        got = compiled.equilibrated_inverse(design[b].T @ design[b], 6, out, np.empty((6, 6)), np.empty((6, 6)),
                                                   np.zeros((6, 6)), np.zeros((6, 6)), np.empty(6))
        if b == 3:
            assert np.isnan(got)
            continue
        assert got == pytest.approx(condition[b], rel=1e-9)
        np.testing.assert_allclose(out, q[b], rtol=1e-9, atol=1e-9 * np.abs(q[b]).max())


@pytest.mark.parametrize("k", [3, 5, 6])
def test_equilibrated_inverse_equals_reduced_solution(k):
    rng = np.random.default_rng(k)
    a = rng.normal(size=(10, 2 * k, k)) * rng.uniform(0.01, 100, (10, 1, k))        # badly scaled columns
    weight = np.broadcast_to(np.eye(2 * k), (10, 2 * k, 2 * k))
    q, _, condition = reduced_solution(a, weight @ a, np.zeros((10, 2 * k)))
    for b in range(10):
        normal = a[b].T @ a[b]
        out = np.empty((k, k))
        got = compiled.equilibrated_inverse(normal, k, out, np.empty((k, k)), np.empty((k, k)), np.zeros((k, k)),
                                            np.zeros((k, k)), np.empty(k))
        assert got == pytest.approx(condition[b], rel=1e-9)
        np.testing.assert_allclose(out, q[b], rtol=1e-9, atol=1e-9 * np.abs(q[b]).max())


# ------------------------------------------------------------------ the conformance suite: every copy paired
def _stack(seed, n=6, diagonal=True, calibrated=False):
    """A PhotoStack of random scenes at values off their solution, with stochastic and fixed landmarks."""
    stations, kappa, c, u0, landmarks, u = _scenes(12, n, 1.5, seed)
    count = len(u)
    u_covariance, landmark_covariance = _covariances(count, n, seed + 1)
    if not diagonal:
        a = np.random.default_rng(seed).normal(size=(count, n, n))
        u_covariance = u_covariance + 0.1 * a @ np.swapaxes(a, 1, 2)
    rng = np.random.default_rng(seed + 2)
    stack = PhotoStack(u=u, u_covariance=u_covariance, landmarks=landmarks, landmark_covariance=landmark_covariance,
                       station=stations + rng.normal(0, 5, (count, 2)), kappa=kappa + rng.normal(0, 0.01, count),
                       interior=np.column_stack([c, u0]), interior_free=not calibrated)
    moved = landmarks + rng.normal(0, 1, landmarks.shape) * stack.stochastic[..., None]
    return stack, moved


def _core(stack):
    return np.column_stack([stack.station, stack.kappa, stack.interior])[:, :stack.n_core]


def _compiled_linearization(stack, moved, b):
    n, k = stack.u.shape[1], stack.n_core
    w = compiled._workspace(n, k)
    diagonal = bool(np.all(stack.u_covariance[b] == np.diag(np.diag(stack.u_covariance[b]))))
    (x, y), kappa, (c, u0) = stack.station[b], stack.kappa[b], stack.interior[b]
    condition = compiled._linearize(stack.u[b], stack.u_covariance[b], stack.landmarks[b],
                                    stack.landmark_covariance[b], x, y, kappa, c, u0, moved[b], k, w, diagonal)
    return w, condition, diagonal


@pytest.mark.parametrize("diagonal, calibrated", [(True, False), (False, False), (True, True)])
def test_linearisation_z_and_deviations_equal_the_numpy_stacks(diagonal, calibrated):
    """_linearize, _z_matrix and _standard_deviations against HorizontalLinearization (the numpy stack's
    reduced normal equations: Q, the gradient, diag Z and Z, the condition, σ of core and landmarks)."""
    stack, moved = _stack(21, diagonal=diagonal, calibrated=calibrated)
    lin = HorizontalModel(stack).linearize(None, _core(stack), moved, full=True)
    sigma_core, landmark_sd = lin.deviations
    n, k = stack.u.shape[1], stack.n_core

    def close(got, want, scale=None):  # the two sum in other orders: 1e-9 of the terms' size (cond ≲ 1e6 × ε)
        np.testing.assert_allclose(got, want, rtol=0, atol=1e-9 * (np.abs(want).max() if scale is None else scale))

    for b in range(len(stack.u)):
        w, condition, _ = _compiled_linearization(stack, moved, b)
        close(w.q_core, lin.q_core[b])
        close(w.gradient, lin.gradient[b])
        # Z = K − K A Q Aᵀ K: a difference, to the size of K = C⁻¹, C = Σ_u + diag(g_iᵀ Σ_i g_i)
        k_size = np.abs(np.linalg.inv(stack.u_covariance[b] + np.diag((lin.g[b] * lin.sigma_g[b]).sum(1)))).max()
        close(w.z_diag, lin.z_diag[b], k_size)
        assert condition == pytest.approx(lin.condition[b], rel=1e-9)
        compiled._z_matrix(w, n, k)
        close(w.z, lin.z[b], k_size)
        compiled._standard_deviations(w, stack.landmark_covariance[b], stack.stochastic[b], k, n)
        close(w.core_sd, sigma_core[b])
        mask = stack.stochastic[b]
        close(w.landmark_sd[mask], landmark_sd[b][mask])


@pytest.mark.parametrize("diagonal", [True, False])
def test_cost_and_weighted_norm_equal_the_numpy_stacks(diagonal):
    stack, moved = _stack(22, diagonal=diagonal)
    cost = HorizontalModel(stack).cost(None, _core(stack), moved)
    n = stack.u.shape[1]
    rng = np.random.default_rng(3)
    e_u, e_l = rng.normal(size=stack.u.shape), rng.normal(size=stack.landmarks.shape)
    norm = weighted_norm(stack, None, e_u, e_l)
    for b in range(len(stack.u)):
        (x, y), kappa, (c, u0) = stack.station[b], stack.kappa[b], stack.interior[b]
        got = compiled._cost(stack.u[b], stack.u_weight[b], stack.landmarks[b], stack.landmark_weight[b], x, y, kappa,
                             c, u0, moved[b], np.empty(n), np.empty((n, 2)), diagonal)
        assert got == pytest.approx(cost[b], rel=1e-12)
        got = compiled._weighted_norm(e_u[b], e_l[b], stack.u_weight[b], stack.landmark_weight[b], diagonal)
        assert got == pytest.approx(norm[b], rel=1e-12)


def test_step_in_sigma_equals_the_drivers_rule():
    """_in_sigma against step_in_sigma: max |δ|/σ over the core and the stochastic landmarks, NaN kept."""
    stack, moved = _stack(23)
    lin = HorizontalModel(stack).linearize(None, _core(stack), moved)
    step, d_landmarks = lin.step()
    sigma_core, landmark_sd = lin.deviations
    d_landmarks[2, 1, 0] = np.nan                      # a NaN in a stochastic landmark's step propagates
    stack.stochastic[2, 1] = True
    expected = step_in_sigma(step, sigma_core, d_landmarks, landmark_sd,
                             np.broadcast_to(stack.stochastic[..., None], d_landmarks.shape))
    n, k = stack.u.shape[1], stack.n_core
    for b in range(len(step)):
        w, _, _ = _compiled_linearization(stack, moved, b)
        compiled._standard_deviations(w, stack.landmark_covariance[b], stack.stochastic[b], k, n)
        w.core_sd[:], w.landmark_sd[:] = sigma_core[b], landmark_sd[b]
        got = compiled._in_sigma(step[b], d_landmarks[b], w, stack.stochastic[b], k, n)
        np.testing.assert_allclose(got, expected[b], rtol=1e-14)
    assert np.isnan(expected[2])


def test_second_root_equals_the_closed_forms():
    rng = np.random.default_rng(5)
    a, b, c, k = (rng.normal(size=(20, 2)) * 100 for _ in range(4))
    p, q = rng.normal(size=20), rng.normal(size=20)
    directions = CUBIC_DIRECTIONS
    numerator, denominator = second_roots(a, b, c, k, p, q, directions)
    for i in range(20):
        for j, (dx, dy) in enumerate(directions):
            got = compiled._second_root(a[i], b[i], c[i], k[i], p[i], q[i], dx, dy)
            np.testing.assert_allclose(got, (numerator[i, j], denominator[i, j]), rtol=1e-12, atol=1e-9)


def test_three_ray_resection_equals_the_models():
    """_three_ray against models.resection.three_ray_resection: random triples, and the cases it refuses
    (parallel rays, the station on the circle through the landmarks)."""
    rng = np.random.default_rng(9)
    refused = 0
    for trial in range(200):
        landmarks = rng.uniform(-1000, 1000, (3, 2))
        rays = rng.uniform(-np.pi, np.pi, 3)
        if trial % 20 == 0:
            rays[1] = rays[0]                            # parallel rays
        want = three_ray_resection(landmarks, rays)
        got = compiled._three_ray(landmarks, 0, 1, 2, rays[0], rays[1], rays[2])
        if want is None:
            refused += 1
            assert np.isnan(got[0]) and np.isnan(got[1])
        else:
            np.testing.assert_allclose(got, want, rtol=1e-9, atol=1e-9 * np.abs(landmarks).max())
    assert refused >= 10


def test_finite_median_equals_the_rules():
    rng = np.random.default_rng(6)
    values = rng.normal(size=(30, 7))
    values[rng.uniform(size=values.shape) < 0.2] = np.nan
    values[rng.uniform(size=values.shape) < 0.1] = np.inf
    values[0] = np.nan                                  # none finite
    expected = finite_median(values)
    for row, want in zip(values, expected):
        got = compiled.finite_median_of(row.copy(), len(row), np.empty(len(row)))
        np.testing.assert_array_equal(got, want)


def test_the_compiled_rules_are_the_homes_themselves():
    """The line search, the stopping rule and the relaxation are compiled from termination's own functions."""
    for name in ("step_accepted", "termination_status", "at_cost_floor", "relaxation"):
        assert getattr(compiled, name).py_func is getattr(termination, name)
    assert compiled.linear_prediction_holds.py_func is acceptance.linear_prediction_holds
    assert compiled.refit_weights.py_func is acceptance.refit_weights


#: The check of each compiled function of adjust.kernels.compiled against its home (COMPILED_HOMES); a kernel
#: (the loop over problems) is checked whole, against the numpy stack and the single path.
CONFORMANCE = {
    "step_accepted": test_the_compiled_rules_are_the_homes_themselves,
    "linear_prediction_holds": test_the_compiled_rules_are_the_homes_themselves,
    "refit_weights": test_the_compiled_rules_are_the_homes_themselves,
    "termination_status": test_the_compiled_rules_are_the_homes_themselves,
    "at_cost_floor": test_the_compiled_rules_are_the_homes_themselves,
    "relaxation": test_the_compiled_rules_are_the_homes_themselves,
    "spd_inverse_into": "tests/kernels/test_compiled_stack.py::test_spd_inverse_equals_lapack_and_gives_nan_when_not_positive_definite",
    "_median": "tests/kernels/test_compiled_stack.py::test_median_equals_numpys",
    "finite_median_of": test_finite_median_equals_the_rules,
    "_photo_terms": test_photo_terms_equal_the_photo_model,
    "_image_coordinate": test_photo_terms_equal_the_photo_model,
    "_second_root": test_second_root_equals_the_closed_forms,
    "_closed_form": test_closed_form_equals_closed_form_stations,
    "_fit_camera": test_fit_camera_equals_the_camera_fit_and_its_score,
    "equilibrated_inverse": test_equilibrated_inverse_equals_reduced_solution,
    "_candidate_variances": test_candidate_variances_equal_the_rule,      # and …_follow_the_singularity_rule_alone
    "_expected_error": test_expected_error_and_acceptance_equal_the_rule,
    "_accepts": test_expected_error_and_acceptance_equal_the_rule,
    "_initial_kernel": "tests/kernels/test_compiled_stack.py::test_compiled_initial_values_follow_the_single_paths_search",
    "_three_ray": test_three_ray_resection_equals_the_models,
    "_scored": "tests/kernels/test_compiled_stack.py::test_compiled_initial_values_follow_the_single_paths_search",
    "_cost": test_cost_and_weighted_norm_equal_the_numpy_stacks,
    "_weighted_norm": test_cost_and_weighted_norm_equal_the_numpy_stacks,
    "_linearize": test_linearisation_z_and_deviations_equal_the_numpy_stacks,
    "_z_matrix": test_linearisation_z_and_deviations_equal_the_numpy_stacks,
    "_standard_deviations": test_linearisation_z_and_deviations_equal_the_numpy_stacks,
    "_in_sigma": test_step_in_sigma_equals_the_drivers_rule,
    "_workspace": test_linearisation_z_and_deviations_equal_the_numpy_stacks,
    "_solve_kernel": "tests/kernels/test_compiled_stack.py::test_compiled_stack_equals_the_numpy_stack",
}


SCHUR_CONFORMANCE = {name: "tests/engine/test_schur.py::test_reduced_camera_system_equals_scipy_products"
                     for name in ("_reduce_lower", "symmetric_one_norm")}


@pytest.mark.parametrize("module, checks", [("adjust.kernels.compiled", CONFORMANCE),
                                            ("adjust.engine.schur_compiled", SCHUR_CONFORMANCE)])
def test_every_compiled_function_has_a_home_and_a_check(repo_root, module, checks):
    """Each numba function of the module is named in its COMPILED_HOMES with its home, which exists, and has
    a check (a test of this file, or a named test of another that exists): a new compiled function without
    both fails."""
    check_conformance(module, checks, repo_root)


def test_every_compiled_module_is_checked(repo_root):
    """Each module of the package that imports numba is in the conformance suite's list."""
    from helpers import COMPILED_MODULES

    compiling = {".".join(path.relative_to(repo_root).with_suffix("").parts)
                 for path in (repo_root / "adjust").rglob("*.py") if "from numba import" in path.read_text()}
    assert compiling <= set(COMPILED_MODULES), sorted(compiling)
