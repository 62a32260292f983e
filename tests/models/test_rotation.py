"""Rotations of a frame camera: the rotation vector, its right Jacobian, the two attitude conventions."""

import numpy as np
import pytest

from adjust.models.rotation import (ATTITUDES, angle_jacobian, attitude_angles, attitude_rotation, exp_rotation,
                                    right_jacobian, skew)

FD_STEP = 1e-6
FD_ATOL = 1e-8   # central differences of unit-size functions with h = 1e-6: error ~ h² ≪ 1e-8


def _vee(k):
    return np.array([k[2, 1], k[0, 2], k[1, 0]])


def _wolf_m(omega, phi, kappa):
    """Wolf, Dewitt & Wilkinson's M = M_κ M_φ M_ω (object → image), written out element by element."""
    so, co, sp, cp, sk, ck = np.sin(omega), np.cos(omega), np.sin(phi), np.cos(phi), np.sin(kappa), np.cos(kappa)
    return np.array([[cp * ck, so * sp * ck + co * sk, -co * sp * ck + so * sk],
                     [-cp * sk, -so * sp * sk + co * ck, co * sp * sk + so * ck],
                     [sp, -so * cp, co * cp]])


@pytest.mark.parametrize("seed", range(5))
def test_exp_is_a_rotation_and_the_right_jacobian_matches_finite_differences(seed):
    rng = np.random.default_rng(seed)
    theta = rng.normal(0, 1.0, 3) * (1e-7 if seed == 0 else 1.0)        # seed 0: the Taylor branch
    r = exp_rotation(theta)
    assert np.allclose(r @ r.T, np.eye(3), atol=1e-15) and np.isclose(np.linalg.det(r), 1.0)
    assert np.allclose(r @ theta, theta)                                # θ is the axis
    jr = right_jacobian(theta)
    for k in range(3):
        e = np.eye(3)[k] * FD_STEP
        local = _vee(r.T @ (exp_rotation(theta + e) - exp_rotation(theta - e)) / (2 * FD_STEP))
        assert np.allclose(local, jr[:, k], atol=FD_ATOL)


def test_omega_phi_kappa_is_the_transpose_of_wolfs_m():
    angles = np.radians([2.0, -3.5, 121.0])
    assert np.allclose(attitude_rotation("omega-phi-kappa", angles), _wolf_m(*angles).T, atol=1e-15)
    # a vertical photo: the camera frame is the world's (image x east, y north, looking down)
    assert np.allclose(attitude_rotation("omega-phi-kappa", [0, 0, 0]), np.eye(3))
    # ω > 0 turns the camera counter-clockwise about x: the view (−z) tilts towards +y (north)
    view = -attitude_rotation("omega-phi-kappa", np.radians([10.0, 0, 0]))[:, 2]
    assert view[1] > 0 and np.isclose(np.degrees(np.arctan2(view[1], -view[2])), 10.0)


def test_heading_pitch_roll_columns_are_right_up_and_back():
    r = attitude_rotation("heading-pitch-roll", np.radians([30.0, 10.0, 0.0]))
    assert np.allclose(-r[:, 2], [np.cos(np.radians(10)) * np.cos(np.radians(30)),
                                  np.cos(np.radians(10)) * np.sin(np.radians(30)), np.sin(np.radians(10))])
    assert np.isclose(np.linalg.det(r), 1.0)


@pytest.mark.parametrize("convention", ATTITUDES)
@pytest.mark.parametrize("angles_deg", [(3.0, -2.0, 37.0), (80.0, 20.0, -150.0), (-0.3, 0.2, 179.0)])
def test_angles_round_trip(convention, angles_deg):
    angles = np.radians(angles_deg)
    r = attitude_rotation(convention, angles)
    assert np.allclose(attitude_angles(convention, r), angles, atol=1e-12)


@pytest.mark.parametrize("convention", ATTITUDES)
def test_angles_at_the_lock_give_the_rotation(convention):
    # heading-pitch-roll locks at nadir (pitch −90°), omega-phi-kappa at φ = 90° (a horizontal view)
    lock = [0.4, -np.pi / 2, 0.3] if convention == "heading-pitch-roll" else [0.4, np.pi / 2, 0.3]
    r = attitude_rotation(convention, lock)
    assert np.allclose(attitude_rotation(convention, attitude_angles(convention, r)), r, atol=1e-12)


@pytest.mark.parametrize("convention", ATTITUDES)
@pytest.mark.parametrize("seed", range(3))
def test_angle_jacobian_matches_finite_differences(convention, seed):
    rng = np.random.default_rng(10 + seed)
    reference = attitude_rotation(convention, np.radians([20.0, -15.0, 60.0]) + rng.normal(0, 0.1, 3))
    theta = rng.normal(0, 0.3, 3)
    jacobian = angle_jacobian(convention, reference @ exp_rotation(theta), theta)
    for k in range(3):
        e = np.eye(3)[k] * FD_STEP
        numeric = (attitude_angles(convention, reference @ exp_rotation(theta + e))
                   - attitude_angles(convention, reference @ exp_rotation(theta - e))) / (2 * FD_STEP)
        assert np.allclose(jacobian[:, k], numeric, atol=FD_ATOL)


def test_skew_is_the_cross_product():
    a, b = np.array([1.0, -2.0, 0.5]), np.array([0.3, 0.7, -1.1])
    assert np.allclose(skew(a) @ b, np.cross(a, b))
