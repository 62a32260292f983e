"""The scalar numba copies in adjust.kernels.compiled against the one home of each algorithm, on random inputs.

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

from adjust.kernels import compiled
from adjust.kernels.acceptance import accepts, expected_errors, reprojection_scores
from adjust.models.chasles import closed_form_stations
from adjust.models.photo1d import image_coordinates as image_coordinates_of_stack, jacobian_terms, tangents
from adjust.models.resection import fit_cameras, fit_orientations
from helpers import fan_of_landmarks, image_coordinates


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
        got = compiled._closed_form(landmarks[b], u[b], compiled._DIRECTIONS)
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
    stations, kappa, c, u0, landmarks, u = _scenes(60, 6, 1.0, 4)
    count, n = u.shape
    u_covariance, landmark_covariance = _covariances(count, n, 6)
    expected = expected_errors(stations, kappa, c, landmarks, np.einsum("bii->bi", u_covariance),
                               landmark_covariance)
    rng = np.random.default_rng(8)
    error = expected * rng.uniform(0.3, 3.0, count)                  # either side of the expected size
    error[:5] = np.sqrt(np.min(np.einsum("bii->bi", u_covariance[:5]), axis=1)) * 0.5      # below the floor
    behind = (rng.uniform(size=count) < 0.2).astype(int)
    rule = accepts(behind, error, expected)
    assert rule.any() and not rule.all()
    variance, work = np.empty(n), np.empty(n)
    for b in range(count):
        got = compiled._expected_error(landmarks[b], stations[b, 0], stations[b, 1], kappa[b], c[b], u_covariance[b],
                                       landmark_covariance[b], variance, work)
        np.testing.assert_allclose(got, expected[b], rtol=1e-14)
        floor = np.sqrt(np.min(np.diag(u_covariance[b])))
        assert compiled._accepts(behind[b], error[b], floor, landmarks[b], stations[b, 0], stations[b, 1], kappa[b],
                                 c[b], u_covariance[b], landmark_covariance[b], variance, work) == rule[b]
