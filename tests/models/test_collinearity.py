"""The collinearity model: rotation convention, Jacobians, resection and intersection."""

import numpy as np
import pytest

from adjust import Adjustment, ObservationGroup, ParameterBlock
from adjust.engine.model import numerical_jacobian
from adjust.models.collinearity import FramePhoto, rotation, rotation_derivatives

FD_RTOL = 1e-6  # central differences, h = 1e-6·max(1, |x|): error ≪ 1e-6 of the largest entry


def test_rotation_matches_the_sources_explicit_matrix():
    w, p, k = 0.1, -0.2, 0.7
    cw, sw, cp, sp, ck, sk = np.cos(w), np.sin(w), np.cos(p), np.sin(p), np.cos(k), np.sin(k)
    explicit = np.array([
        [cp * ck, -cp * sk, sp],
        [cw * sk + sw * sp * ck, cw * ck - sw * sp * sk, -sw * cp],
        [sw * sk - cw * sp * ck, sw * ck + cw * sp * sk, cw * cp]])   # seed 001, R_xyz
    assert np.allclose(rotation(w, p, k), explicit, atol=1e-15)
    assert np.allclose(rotation(w, p, k) @ rotation(w, p, k).T, np.eye(3), atol=1e-15)


def test_rotation_derivatives_match_finite_differences():
    angles = np.array([0.3, -0.1, 1.2])
    h = 1e-6
    for i, analytic in enumerate(rotation_derivatives(*angles)):
        e = np.zeros(3)
        e[i] = h
        numeric = (rotation(*(angles + e)) - rotation(*(angles - e))) / (2 * h)
        assert np.allclose(analytic, numeric, atol=1e-9)


def _scene(seed):
    rng = np.random.default_rng(seed)
    exterior = np.array([*rng.normal(0, 50, 2), 1500.0, *rng.normal(0, 0.05, 3)])
    points = np.column_stack([rng.uniform(-600, 600, (6, 2)), rng.uniform(-50, 80, 6)])
    return exterior, np.array([0.15]), points


@pytest.mark.parametrize("seed", range(5))
def test_jacobian_matches_finite_differences(seed):
    exterior, interior, points = _scene(seed)
    model = FramePhoto(len(points))
    blocks = [exterior, interior, *points]
    for a, n in zip(model.jacobian(*blocks), numerical_jacobian(model, blocks)):
        assert np.allclose(a, n, rtol=0, atol=FD_RTOL * np.max(np.abs(n)))


def test_normal_case_equations():
    # seed 001: x1 = −cX/Z, y1 = −cY/Z, x2 = −c(X − B)/Z, y2 = y1
    c, b = 0.15, 600.0
    point = np.array([120.0, -80.0, -1500.0])
    x1, y1 = FramePhoto(1).predict(np.zeros(6), np.array([c]), point)
    x2, y2 = FramePhoto(1).predict(np.array([b, 0, 0, 0, 0, 0.0]), np.array([c]), point)
    X, Y, Z = point
    assert np.allclose([x1, y1, x2, y2], [-c * X / Z, -c * Y / Z, -c * (X - b) / Z, -c * Y / Z])


def test_space_resection_recovers_a_known_orientation_from_exact_data():
    exterior, interior, points = _scene(7)
    model = FramePhoto(len(points))
    observed = model.predict(exterior, interior, *points)
    start = exterior + np.array([30.0, -20.0, 40.0, 0.02, -0.03, 0.05])
    blocks = [ParameterBlock("exterior", start, ("X0", "Y0", "Z0", "omega", "phi", "kappa")),
              ParameterBlock("interior", interior, ("c",), "fixed")]
    blocks += [ParameterBlock(f"p{i}", p, ("X", "Y", "Z"), "fixed") for i, p in enumerate(points)]
    group = ObservationGroup("photo", model, ("exterior", "interior", *(f"p{i}" for i in range(len(points)))),
                             observed, (5e-6) ** 2 * np.eye(observed.size), tuple(map(str, range(observed.size))))
    result = Adjustment(blocks, [group]).solve()
    assert np.allclose(result.value("exterior"), exterior, rtol=0, atol=1e-9)
