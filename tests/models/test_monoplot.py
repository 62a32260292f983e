"""adjust.models.monoplot: rays of a frame photo, their first meeting with a terrain, the first-order covariance."""

import numpy as np
import pytest

from adjust.models import monoplot as mp
from adjust.models.rotation import attitude_rotation
from adjust.models.tilted import EARTH_CURVATURE, TiltedPhoto

SCALE = 1200.0


def hill(xy):
    """An analytic terrain [m] and its gradient: a tilted plain with a Gaussian hill."""
    x, y = xy[:, 0], xy[:, 1]
    g = np.exp(-((x - 3000) ** 2 + (y - 2500) ** 2) / (2 * SCALE ** 2))
    z = 400 + 0.03 * x + 180 * g
    return z, np.column_stack([0.03 - 180 * g * (x - 3000) / SCALE ** 2, -180 * g * (y - 2500) / SCALE ** 2])


def heights(xy):
    return hill(xy)[0]


REFERENCE = attitude_rotation("heading-pitch-roll", np.radians([35.0, -6.0, 1.5]))
MODEL = TiltedPhoto(1, reference=REFERENCE, curvature=EARTH_CURVATURE)
POSE = [np.array([0.0, 0.0]), np.array([520.0]), np.array([0.001, -0.002, 0.0005]),
        np.array([3000.0, 2000.0, 1500.0]), np.array([-0.02])]
CLICKS = np.array([[2100.0, 900.0], [1500.0, 1200.0], [3500.0, 300.0], [200.0, 1400.0]])


def ground(pose=POSE, uv=CLICKS, offsets=None):
    d = mp.ray_directions(MODEL, pose[2], pose[3], pose[4], uv)
    c = np.tile(np.r_[pose[0], pose[1]], (len(d), 1))
    lam = mp.first_hits(c, d, heights, step=2.0, max_range=20000.0, curvature=MODEL.curvature, offsets=offsets)
    return mp.ray_points(c, d, lam, MODEL.curvature)


def test_undistort_inverts_the_radial_distortion():
    rng = np.random.default_rng(5)
    s, t = rng.uniform(-0.7, 0.7, (2, 50))
    for k1 in (-0.08, 0.0, 0.05):
        g = 1 + k1 * (s * s + t * t)
        back = mp.undistort(s * g, t * g, k1)
        assert np.max(np.abs(back[0] - s)) < 1e-14 and np.max(np.abs(back[1] - t)) < 1e-14


def test_the_ground_point_projects_back_to_its_click_and_lies_on_the_terrain():
    """P(L) = (u, v) through the photo model's own equations, and z_L = s(x_L, y_L) to the bisection's tolerance."""
    points = ground()
    model = TiltedPhoto(len(points), reference=REFERENCE, curvature=EARTH_CURVATURE)
    blocks = list(POSE)
    for p in points:
        blocks += [p[:2], p[2:]]
    projected = model.predict(*blocks).reshape(-1, 2)
    assert np.max(np.abs(projected - CLICKS)) < 1e-6       # 1e-6 m along a ray 300-800 m long is ≪ 1e-6 px
    assert np.max(np.abs(points[:, 2] - heights(points[:, :2]))) <= mp.HIT_TOLERANCE_M


def test_an_offset_lifts_the_terrain_each_ray_meets():
    lifted = ground(offsets=np.array([5.0, 0.0, -3.0, 0.0]))
    assert np.allclose(lifted[:, 2] - heights(lifted[:, :2]), [5.0, 0.0, -3.0, 0.0], atol=mp.HIT_TOLERANCE_M)


def test_the_first_meeting_is_taken_behind_a_ridge_the_farther_ground_is_hidden():
    """A wall 20 m high across the ray at 100 m: the ray meets it, not the plain behind."""
    def walled(xy):
        return np.where(np.abs(xy[:, 0] - 100.0) < 3.0, 20.0, 0.0)
    centre, direction = np.array([[0.0, 0.0, 10.0]]), np.array([[np.cos(-0.02), 0.0, np.sin(-0.02)]])
    lam = mp.first_hits(centre, direction, walled, step=1.0, max_range=5000.0)
    assert 96.9 < lam[0] < 97.1
    lam = mp.first_hits(centre, direction, lambda xy: np.zeros(len(xy)), step=1.0, max_range=5000.0)
    assert lam[0] == pytest.approx(10.0 / np.sin(0.02), abs=1e-5)


def test_no_ground_for_a_ray_into_the_sky_off_the_dem_or_from_below_the_terrain():
    up = np.array([[1.0, 0.0, 0.1]])
    assert np.isnan(mp.first_hits(np.array([[0.0, 0.0, 10.0]]), up, lambda xy: np.zeros(len(xy)), step=5.0,
                                  max_range=1e4)[0])
    edge = np.array([[1.0, 0.0, -0.001]])
    dem = lambda xy: np.where(xy[:, 0] < 500.0, 0.0, np.nan)            # noqa: E731 — a DEM that ends at 500 m
    assert np.isnan(mp.first_hits(np.array([[0.0, 0.0, 10.0]]), edge, dem, step=5.0, max_range=1e5)[0])
    assert np.isnan(mp.first_hits(np.array([[0.0, 0.0, -1.0]]), edge, lambda xy: np.zeros(len(xy)), step=5.0,
                                  max_range=1e5)[0])


@pytest.mark.parametrize("index, step", [(0, 0.05), (1, 0.05), (2, 0.05), (3, 2e-6), (4, 2e-6), (5, 2e-6),
                                         (6, 1e-3), (7, 1e-2), (8, 1e-2), (9, 1e-5)])
def test_the_pose_jacobian_is_the_derivative_of_the_ground_point(index, step):
    """G_pose against central differences of the exact ground point.  The bisection leaves each point within
    HIT_TOLERANCE_M of the terrain, so a difference quotient carries up to HIT_TOLERANCE_M/step of noise
    (times the ray's stretch 1/sin(grazing) ≤ 7 here); the truncation error is O(step²)."""
    points = ground()
    _, gradients = hill(points[:, :2])
    g_pose, _, _, sines = mp.ground_jacobians(MODEL, POSE, points, gradients)
    flat = np.concatenate(POSE)
    cuts = np.cumsum([0] + [p.size for p in POSE])

    def at(vector):
        return [vector[cuts[i]:cuts[i + 1]] for i in range(5)]
    plus, minus = flat.copy(), flat.copy()
    plus[index] += step
    minus[index] -= step
    numeric = (ground(at(plus)) - ground(at(minus))) / (2 * step)
    noise = mp.HIT_TOLERANCE_M / step / sines.min()
    assert np.allclose(g_pose[:, :, index], numeric, rtol=1e-4, atol=2 * noise)


def test_the_click_and_dem_jacobians_are_the_derivatives_of_the_ground_point():
    points = ground()
    _, gradients = hill(points[:, :2])
    _, g_click, g_dem, sines = mp.ground_jacobians(MODEL, POSE, points, gradients)
    h = 1e-2
    noise = mp.HIT_TOLERANCE_M / h / sines.min()
    for axis in range(2):
        plus, minus = CLICKS.copy(), CLICKS.copy()
        plus[:, axis] += h
        minus[:, axis] -= h
        assert np.allclose(g_click[:, :, axis], (ground(uv=plus) - ground(uv=minus)) / (2 * h), rtol=1e-4,
                           atol=2 * noise)
    numeric = (ground(offsets=np.full(4, h)) - ground(offsets=np.full(4, -h))) / (2 * h)
    assert np.allclose(g_dem, numeric, rtol=1e-4, atol=2 * noise)


def test_a_vertical_ray_on_flat_ground_meets_it_square_a_level_one_grazes():
    flat = np.zeros((2, 2))
    points = np.array([[0.0, 0.0, 0.0], [1000.0, 0.0, 0.0]])
    pose = [np.array([0.0, 0.0]), np.array([100.0])]
    sines = mp.grazing_sine(MODEL, pose, points, flat)
    assert sines[0] == pytest.approx(1.0) and sines[1] == pytest.approx(np.sin(np.arctan(0.1)))
