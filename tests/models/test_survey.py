"""Survey observation models: Jacobians, conventions, and adjustments against dense references."""

import numpy as np
import pytest

from adjust import Adjustment, Identity, ObservationGroup, ParameterBlock
from adjust.engine.model import numerical_jacobian
from adjust.models.survey import (Angles, Azimuths, CoordinateDifferences, Directions, Distances, HeightDifferences,
                                  SlopeDistances, SpacePosition, Vectors, ZenithAngles, bearing, wrap)

POINTS = [np.array([0.0, 0.0]), np.array([1200.0, 300.0]), np.array([-400.0, 900.0]), np.array([300.0, -700.0])]
FD_RTOL = 1e-6  # central differences, h = 1e-6·max(1, |x|): error ≪ 1e-6 of the largest entry


def _check(model, blocks):
    for a, n in zip(model.jacobian(*blocks), numerical_jacobian(model, blocks)):
        assert a.shape == n.shape
        assert np.allclose(a, n, rtol=0, atol=FD_RTOL * max(np.max(np.abs(n)), 1e-12))


def test_bearing_is_clockwise_from_north():
    t, _ = bearing(np.array([[0.0, 1.0], [1.0, 0.0], [0.0, -1.0], [-1.0, 0.0]]))
    assert np.allclose(t, [0, np.pi / 2, np.pi, -np.pi / 2])
    assert np.isclose(wrap(3 * np.pi), np.pi) and np.isclose(wrap(-np.pi), np.pi)


@pytest.mark.parametrize("model, extra", [
    (Directions([(0, 1), (0, 2), (0, 3)], 4), [np.array([0.3])]),
    (Azimuths([(0, 1), (2, 3), (1, 2)], 4), []),
    (Angles([(0, 1, 2), (0, 2, 3), (1, 3, 0)], 4), []),
    (Distances([(0, 1), (1, 2), (2, 3), (0, 3)], 4), [np.array([1.0002]), np.array([0.015])]),
    (CoordinateDifferences([(0, 1), (1, 2)], 4), []),
])
def test_jacobians_match_finite_differences(model, extra):
    _check(model, extra + POINTS)


def test_height_differences_are_z_b_minus_z_a_with_their_jacobian():
    heights = [np.array([100.0]), np.array([101.25]), np.array([99.5])]
    model = HeightDifferences([(0, 1), (1, 2), (2, 0)], 3)
    assert np.allclose(model.predict(*heights), [1.25, -1.75, 0.5])
    _check(model, heights)


def test_angle_is_the_difference_of_directions_clockwise():
    a = Angles([(0, 1, 2)], 4).predict(*POINTS)[0]
    t1, t2 = bearing(POINTS[1])[0][0], bearing(POINTS[2])[0][0]
    assert np.isclose(a, np.mod(t2 - t1, 2 * np.pi))


def test_resection_from_directions_equals_a_dense_computation():
    # a free station seeing three fixed points, one direction set with an unknown orientation
    rng = np.random.default_rng(2)
    station, targets = np.array([150.0, 80.0]), POINTS[1:]
    model = Directions([(0, 1), (0, 2), (0, 3)], 4)
    truth_o = 0.7
    observed = model.predict(np.array([truth_o]), station, *targets) + 1e-4 * rng.normal(size=3)
    sigma = 3e-4  # rad
    blocks = [ParameterBlock("o", [0.6], ("o",)), ParameterBlock("S", [100.0, 100.0], ("x", "y"))]
    blocks += [ParameterBlock(f"T{i}", p, ("x", "y"), "fixed") for i, p in enumerate(targets)]
    group = ObservationGroup("set1", model, ("o", "S", "T0", "T1", "T2"), observed, sigma ** 2 * np.eye(3),
                             ("T0", "T1", "T2"))
    result = Adjustment(blocks, [group]).solve()
    assert result.redundancy == 0
    jac = model.jacobian(result.value("o"), result.value("S"), *targets)
    design = np.column_stack([jac[0], jac[1]])
    assert np.allclose(np.linalg.inv(design.T @ design / sigma ** 2),
                       result.covariance_prior, rtol=1e-9)
    assert np.allclose(result.value("S"), station, atol=1.0)


def test_photo_directions_and_a_gnss_fix_in_one_adjustment():
    # a one-dimensional photo, a theodolite set and a GNSS fix of the same station: one solve
    from adjust.models import HorizontalPhoto
    from helpers import fan_of_landmarks, image_coordinates
    rng = np.random.default_rng(5)
    station = np.array([20.0, -10.0])
    landmarks = fan_of_landmarks(6, station=station, seed=5)
    u = image_coordinates(station, landmarks, np.radians(60), 1500.0, 400.0) + rng.normal(size=6)
    directions = Directions([(0, 1), (0, 2), (0, 3)], 4)
    r = directions.predict(np.array([0.2]), station, *landmarks[:3]) + 2e-4 * rng.normal(size=3)
    fix = station + 5.0 * rng.normal(size=2)
    blocks = [ParameterBlock("station", station + [30, -20], ("x", "y")),
              ParameterBlock("kappa", [np.radians(55)], ("kappa",)), ParameterBlock("interior", [1450, 380], ("c", "u0")),
              ParameterBlock("o", [0.25], ("o",))]
    blocks += [ParameterBlock(f"L{i}", p, ("x", "y"), "stochastic", 4.0 * np.eye(2)) for i, p in enumerate(landmarks)]
    groups = [ObservationGroup("photo", HorizontalPhoto(6), ("station", "kappa", "interior", *(f"L{i}" for i in range(6))),
                               u, np.eye(6), tuple(f"L{i}" for i in range(6))),
              ObservationGroup("set", directions, ("o", "station", "L0", "L1", "L2"), r, (2e-4) ** 2 * np.eye(3),
                               ("L0", "L1", "L2")),
              ObservationGroup("gnss", Identity(2), ("station",), fix, 25.0 * np.eye(2), ("x", "y"))]
    result = Adjustment(blocks, groups).solve(check_jacobian=True)
    # 6 u + 3 directions + 2 GNSS − 2 station − 3 camera − 1 orientation (landmarks cancel)
    assert result.redundancy == 5
    assert np.isclose(sum(result.redundancy_numbers(g).sum() for g in result.group_names), 5)
    from adjust.stats.diagnostics import Diagnostics
    assert Diagnostics(result).global_test is not None


#: three points in space, each as its plane block and its height block
SPACE = [np.array([0.0, 0.0]), np.array([100.0]), np.array([300.0, 400.0]), np.array([125.0]),
         np.array([-200.0, 100.0]), np.array([95.0])]
PAIRS, OFFSETS = [(0, 1), (1, 2), (2, 0)], [0.1, -1.45, 0.0]       # h_t − h_i of each line [m]


def _line(a, b, offset):
    """The line from mark a + h_i to mark b + h_t, written out: (Δx, Δy, Δz)."""
    xy = {0: SPACE[0], 1: SPACE[2], 2: SPACE[4]}
    z = {0: SPACE[1][0], 1: SPACE[3][0], 2: SPACE[5][0]}
    return np.array([*(xy[b] - xy[a]), z[b] - z[a] + offset])


@pytest.mark.parametrize("model", [SlopeDistances(PAIRS, 3, OFFSETS), ZenithAngles(PAIRS, 3, OFFSETS),
                                   Vectors(PAIRS[:2], 3)])
def test_space_jacobians_match_finite_differences(model):
    _check(model, SPACE)


def test_a_position_in_space_is_its_point():
    assert np.allclose(SpacePosition().predict(*SPACE[2:4]), [300.0, 400.0, 125.0])
    _check(SpacePosition(), SPACE[2:4])


def test_lines_in_space_are_the_mark_to_mark_lines_with_the_heights_above_the_marks():
    lines = [_line(a, b, o) for (a, b), o in zip(PAIRS, OFFSETS)]
    assert np.allclose(SlopeDistances(PAIRS, 3, OFFSETS).predict(*SPACE), [np.linalg.norm(d) for d in lines])
    # ζ from the zenith: cos ζ = Δz / s
    assert np.allclose(ZenithAngles(PAIRS, 3, OFFSETS).predict(*SPACE),
                       [np.arccos(d[2] / np.linalg.norm(d)) for d in lines])
    assert np.allclose(Vectors(PAIRS[:2], 3).predict(*SPACE), np.concatenate([_line(a, b, 0.0) for a, b in PAIRS[:2]]))
