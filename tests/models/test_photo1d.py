"""HorizontalPhoto: the 1-D collinearity model u = u0 + c·tan(κ − θ)."""

import numpy as np
import pytest

from adjust.engine.model import numerical_jacobian
from adjust.models import HorizontalPhoto
from helpers import fan_of_landmarks

# Central differences with h = 1e-6·max(1, |x|): truncation error ~ (h/ρ)²·|J| ≈ 1e-12|J| for
# ρ ≥ 400 m, rounding ~ ε|u|/h ≈ 1e-7 of a unit of u.  A tolerance of 1e-6 relative to the largest
# entry of each block is ≥ 10× both.
FD_RTOL = 1e-6


def _blocks(n=7, seed=3):
    rng = np.random.default_rng(seed)
    station = rng.normal(0, 50, 2)
    landmarks = fan_of_landmarks(n, station=station, seed=seed)
    return [station, np.array([np.radians(60.0) + 0.05]), np.array([1800.0, 600.0]), *landmarks]


def test_prediction_matches_the_angle_form():
    blocks = _blocks()
    station, (kappa,), (c, u0), *landmarks = blocks
    theta = np.array([np.arctan2(y - station[1], x - station[0]) for x, y in landmarks])
    expected = u0 + c * np.tan(kappa - theta)
    assert np.allclose(HorizontalPhoto(len(landmarks)).predict(*blocks), expected, rtol=1e-13, atol=1e-9)


def test_u_grows_to_the_right_of_the_photographer():
    # looking north (κ = 90°): a landmark to the east (right) has u > u0, one to the west u < u0
    model = HorizontalPhoto(2)
    u = model.predict(np.zeros(2), np.array([np.pi / 2]), np.array([1000.0, 0.0]),
                      np.array([100.0, 1000.0]), np.array([-100.0, 1000.0]))
    assert u[0] > 0 > u[1]


@pytest.mark.parametrize("seed", range(5))
def test_jacobian_matches_finite_differences(seed):
    blocks = _blocks(seed=seed)
    model = HorizontalPhoto(len(blocks) - 3)
    analytic = model.jacobian(*blocks)
    numeric = numerical_jacobian(model, blocks)
    assert len(analytic) == len(numeric) == len(blocks)
    for a, n in zip(analytic, numeric):
        assert a.shape == n.shape
        assert np.allclose(a, n, rtol=0, atol=FD_RTOL * max(np.max(np.abs(n)), 1e-12))


def test_landmark_jacobian_touches_only_its_own_row():
    blocks = _blocks(n=5)
    jac = HorizontalPhoto(5).jacobian(*blocks)
    for i, block in enumerate(jac[3:]):
        others = np.delete(block, i, axis=0)
        assert np.all(others == 0) and np.all(block[i] != 0)


def test_stacked_model_functions_equal_the_model_photo_by_photo():
    """tangents / image_coordinates / jacobian_terms over a stack (B, n) are HorizontalPhoto row by row."""
    from adjust.models.photo1d import image_coordinates as stacked_u, jacobian_terms

    rng = np.random.default_rng(11)
    stations, kappa = rng.uniform(-300, 300, (4, 2)), rng.uniform(-np.pi, np.pi, 4)
    c, u0 = rng.uniform(800, 2500, 4), rng.uniform(-30, 30, 4)
    landmarks = np.array([fan_of_landmarks(6, station=s, heading_deg=np.degrees(k), seed=i)
                          for i, (s, k) in enumerate(zip(stations, kappa))])
    u = stacked_u(stations, kappa, c, u0, landmarks)
    tangent, c_secant2, g = jacobian_terms(stations, kappa, c, landmarks)
    for b in range(4):
        model = HorizontalPhoto(6)
        predicted, jac = model.evaluate(stations[b], np.array([kappa[b]]), np.array([c[b], u0[b]]), *landmarks[b])
        np.testing.assert_array_equal(u[b], model.predict(stations[b], np.array([kappa[b]]),
                                                          np.array([c[b], u0[b]]), *landmarks[b]))
        np.testing.assert_allclose(predicted, u[b], rtol=1e-14)
        np.testing.assert_array_equal(-g[b], jac[0])
        np.testing.assert_array_equal(c_secant2[b], jac[1][:, 0])
        np.testing.assert_array_equal(tangent[b], jac[2][:, 0])


@pytest.mark.parametrize("interior_free", [True, False])
def test_core_design_is_the_jacobian_by_station_orientation_and_interior(interior_free):
    """core_design's rows [−g, c sec², tan, 1] are the model's Jacobian columns by (x, y, κ[, c, u0]),
    the layout every stack and the design ranking solve with."""
    from adjust.models.photo1d import core_design, jacobian_terms
    blocks = _blocks()
    station, (kappa,), (c, _), *landmarks = blocks
    _, jacobians = HorizontalPhoto(len(landmarks)).evaluate(*blocks)
    expected = np.hstack(jacobians[:3] if interior_free else jacobians[:2])
    got = core_design(*jacobian_terms(station, kappa, c, np.array(landmarks)), interior_free)
    np.testing.assert_allclose(got, expected, rtol=1e-14, atol=0)
