"""Initial-value closed forms: camera at a known station, DLT, three-ray resection."""

import numpy as np
import pytest

from adjust.models import dlt_resection, fit_camera, fit_orientation, three_ray_resection
from adjust.models.resection import camera_bearings
from helpers import fan_of_landmarks, image_coordinates


@pytest.mark.parametrize("seed", range(6))
def test_fit_camera_recovers_kappa_c_u0(seed):
    rng = np.random.default_rng(seed)
    station = rng.normal(0, 100, 2)
    heading = rng.uniform(-180, 180)
    landmarks = fan_of_landmarks(7, station=station, heading_deg=heading, spread_deg=100, seed=seed)
    kappa, c, u0 = np.radians(heading + rng.uniform(-10, 10)), rng.uniform(500, 5000), rng.uniform(-500, 2000)
    u = image_coordinates(station, landmarks, kappa, c, u0)
    k, cc, uu = fit_camera(station, landmarks, u)
    assert np.isclose(np.cos(k - kappa), 1, atol=1e-12)
    assert np.isclose(cc, c, rtol=1e-9) and np.isclose(uu, u0, rtol=1e-9, atol=1e-6)
    assert np.isclose(np.cos(fit_orientation(station, landmarks, u, c, u0) - kappa), 1, atol=1e-12)


@pytest.mark.parametrize("noise", [0.5, 30.0, 3000.0])
def test_the_camera_fit_is_the_gram_matrixs_smallest_eigenvector(noise):
    """On noisy redundant photos (8 landmarks) fit_cameras equals the camera of LAPACK's eigenvector of the
    smallest eigenvalue of G = MᵀM: by inverse iteration where λ₁/λ₂ ≲ 0.1 (0.5 and 30 units of noise), by
    ``eigh`` itself where it does not settle (3000 units: noise of the image's size).  An eigenvector's
    error is ~ε·‖G‖/(λ₂ − λ₁) ≈ 1e-13 here; the camera inherits it times c/λ ~ 1e3: 1e-9 relative."""
    from adjust.models.resection import camera_system, fit_cameras
    rng = np.random.default_rng(int(noise))
    count = 40
    stations = rng.normal(0, 100, (count, 2))
    heading = rng.uniform(-180, 180, count)
    landmarks = np.array([fan_of_landmarks(8, station=s, heading_deg=h, spread_deg=100, seed=i)
                          for i, (s, h) in enumerate(zip(stations, heading))])
    u = np.array([image_coordinates(s, p, np.radians(h), 1500.0, 40.0)
                  for s, p, h in zip(stations, landmarks, heading)]) + rng.normal(0, noise, (count, 8))
    kappa, c, u0 = fit_cameras(stations, landmarks, u)
    system, rays, _, shift, scale = camera_system(stations, landmarks, u)
    null = np.linalg.eigh(np.swapaxes(system, 1, 2) @ system)[1][..., 0]
    null *= np.where(np.sum(np.einsum("bni,bi->bn", rays, null[:, :2]) > 0, axis=1) < 4, -1.0, 1.0)[:, None]
    lam = np.linalg.norm(null[:, :2], axis=1)
    axis = null[:, :2] / lam[:, None]
    np.testing.assert_allclose(np.cos(kappa - np.arctan2(axis[:, 1], axis[:, 0])), 1.0, atol=1e-12)
    np.testing.assert_allclose(c, np.einsum("bi,bi->b", null[:, 2:], np.column_stack([axis[:, 1], -axis[:, 0]]))
                               / lam * scale, rtol=1e-9)
    np.testing.assert_allclose(u0, np.einsum("bi,bi->b", null[:, 2:], axis) / lam * scale + shift, rtol=1e-9,
                               atol=1e-9 * scale.max())


def test_mirrored_image_gives_a_negative_principal_distance():
    station = np.zeros(2)
    landmarks = fan_of_landmarks(6, station=station, seed=1)
    u = image_coordinates(station, landmarks, np.radians(60), 1500.0, 0.0)
    assert fit_camera(station, landmarks, -u)[1] < 0


def test_dlt_on_more_landmarks():
    station = np.array([250.0, -40.0])
    landmarks = fan_of_landmarks(10, station=station, seed=4)
    u = image_coordinates(station, landmarks, np.radians(60), 1500.0, 300.0)
    assert np.allclose(dlt_resection(landmarks, u), station, atol=1e-6)


@pytest.mark.parametrize("seed", range(10))
def test_three_ray_resection(seed):
    rng = np.random.default_rng(seed)
    station = rng.normal(0, 500, 2)
    landmarks = fan_of_landmarks(3, station=station, heading_deg=rng.uniform(-180, 180),
                                 spread_deg=rng.uniform(30, 170), seed=seed)
    c, u0, kappa = 2000.0, 700.0, rng.uniform(-3, 3)
    u = image_coordinates(station, landmarks, kappa, c, u0)
    x = three_ray_resection(landmarks, -camera_bearings(u, c, u0))
    assert np.allclose(x, station, atol=1e-6 * np.ptp(landmarks))


def test_three_ray_resection_on_the_danger_circle_is_refused():
    # station on the circle through the three landmarks: every point of that circle sees them alike
    angles = np.radians([0.0, 70.0, 150.0])
    landmarks = 1000 * np.column_stack([np.cos(angles), np.sin(angles)])
    station = 1000 * np.array([np.cos(np.radians(250.0)), np.sin(np.radians(250.0))])
    d = landmarks - station
    assert three_ray_resection(landmarks, np.arctan2(d[:, 1], d[:, 0])) is None
