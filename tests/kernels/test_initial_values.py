"""Vectorised initial values equal the single path's closed form and camera fit."""

import numpy as np

from adjust.kernels.initial import closed_form_stations, fit_cameras
from adjust.models import chasles_station, fit_camera, fit_orientation
from helpers import fan_of_landmarks, image_coordinates


def _scenes(count=20, noise=1.0):
    rng = np.random.default_rng(7)
    points, us, truths = [], [], []
    for i in range(count):
        station = rng.uniform(-500, 500, 2)
        heading = rng.uniform(0, 360)
        landmarks = fan_of_landmarks(5, station=station, heading_deg=heading, seed=i)
        u = image_coordinates(station, landmarks, np.radians(heading), 1500.0, 10.0)
        points.append(landmarks)
        us.append(u + noise * rng.normal(size=5))
        truths.append(station)
    return np.array(points), np.array(us), np.array(truths)


def test_closed_form_stations_equal_chasles_station():
    """Same conics, same 24 directions; the 2-unknown fit by normal equations instead of lstsq (cond ~ 1)."""
    points, u, _ = _scenes()
    stations = closed_form_stations(points, u)
    for p, uu, x in zip(points, u, stations):
        np.testing.assert_allclose(x, chasles_station(p, uu).station, rtol=1e-9)


def test_a_repeated_image_coordinate_among_a_b_c_is_left_to_the_single_path():
    points, u, _ = _scenes(2)
    u[1, 1] = u[1, 0]
    stations = closed_form_stations(points, u)
    assert np.all(np.isfinite(stations[0])) and np.all(np.isnan(stations[1]))


def test_fit_cameras_equals_fit_camera_and_fit_orientation():
    points, u, truths = _scenes(noise=1.0)
    kappa, c, u0, in_front, error = fit_cameras(points, u, truths)
    for i in range(len(u)):
        k1, c1, u1 = fit_camera(truths[i], points[i], u[i])
        # the Gram matrix's eigenvector vs the SVD's: agree to ~ε·λ_max/λ_2 ≈ 1e-12 here
        assert abs(np.angle(np.exp(1j * (kappa[i] - k1)))) < 1e-9
        np.testing.assert_allclose([c[i], u0[i]], [c1, u1], rtol=1e-8, atol=1e-8)
    assert np.all(in_front) and np.all(error < 5.0)
    kappa, c, _, _, _ = fit_cameras(points, u, truths, np.full(len(u), 1500.0), np.full(len(u), 10.0))
    for i in range(len(u)):
        expected = fit_orientation(truths[i], points[i], u[i], 1500.0, 10.0)
        assert abs(np.angle(np.exp(1j * (kappa[i] - expected)))) < 1e-12
