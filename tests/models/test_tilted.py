"""The tilted 3-D photo model: Jacobians, reduction to the 1-D model, axes."""

import numpy as np
import pytest

import adjust
from adjust.engine.model import numerical_jacobian
from adjust.models import HorizontalPhoto
from adjust.models.tilted import EARTH_CURVATURE, TiltedPhoto, camera_axes
from helpers import fan_of_landmarks

FD_RTOL = 1e-6  # central differences with h = 1e-6·max(1, |x|): error ≪ 1e-6 of the largest entry


def _blocks(n=6, seed=0, k1=-0.05, attitude=None):
    rng = np.random.default_rng(seed)
    station = rng.normal(0, 30, 2)
    landmarks = fan_of_landmarks(n, station=station, seed=seed)
    heights = rng.uniform(0, 300, n)
    if attitude is None:
        attitude = np.array([np.radians(60) + 0.05, np.radians(8.0), np.radians(-3.0)])
    blocks = [station, np.array([120.0]), attitude,
              np.array([1800.0, 600.0, 400.0]), np.array([k1])]
    for xy, z in zip(landmarks, heights):
        blocks += [xy, np.array([z])]
    return blocks


@pytest.mark.parametrize("seed", range(6))
def test_jacobian_matches_finite_differences(seed):
    rng = np.random.default_rng(100 + seed)
    # heading near the landmarks' direction (60°), pitch and roll up to ±0.5 rad
    attitude = np.array([np.radians(60) + rng.uniform(-0.3, 0.3), *rng.uniform(-0.5, 0.5, 2)])
    blocks = _blocks(seed=seed, attitude=attitude)
    model = TiltedPhoto(6)
    for a, n in zip(model.jacobian(*blocks), numerical_jacobian(model, blocks)):
        assert a.shape == n.shape
        assert np.allclose(a, n, rtol=0, atol=FD_RTOL * max(np.max(np.abs(n)), 1e-12))


@pytest.mark.parametrize("curvature", [EARTH_CURVATURE, 1e-4])
@pytest.mark.parametrize("seed", range(3))
def test_jacobian_with_earth_curvature_matches_finite_differences(seed, curvature):
    """κ = 1e-4 /m exaggerates the term (a landmark 2 km away 400 m lower) so that its derivative is visible."""
    rng = np.random.default_rng(300 + seed)
    attitude = np.array([np.radians(60) + rng.uniform(-0.3, 0.3), *rng.uniform(-0.3, 0.3, 2)])
    blocks = _blocks(seed=seed, attitude=attitude)
    model = TiltedPhoto(6, curvature=curvature)
    for a, n in zip(model.jacobian(*blocks), numerical_jacobian(model, blocks)):
        assert np.allclose(a, n, rtol=0, atol=FD_RTOL * max(np.max(np.abs(n)), 1e-12))


def test_a_landmark_at_the_camera_height_appears_lower_by_the_refracted_curvature():
    """Level camera, a landmark d ahead at its height: t = Δ_z/d = −κ d, v = v0 − c κ d (6.8 m at 10 km)."""
    for d in (1000.0, 10000.0, 30000.0):
        blocks = [np.zeros(2), np.array([1000.0]), np.zeros(3), np.array([2000.0, 0.0, 0.0]), np.zeros(1),
                  np.array([d, 0.0]), np.array([1000.0])]
        v = TiltedPhoto(1, curvature=EARTH_CURVATURE).predict(*blocks)[1]
        assert v == pytest.approx(-2000.0 * EARTH_CURVATURE * d, rel=1e-12)
        assert TiltedPhoto(1).predict(*blocks)[1] == 0.0
    assert EARTH_CURVATURE * 10000.0 ** 2 == pytest.approx(6.83, abs=0.01)


@pytest.mark.parametrize("view", ["nadir", "zenith", "oblique", "horizontal"])
@pytest.mark.parametrize("seed", range(3))
def test_rotation_vector_jacobian_matches_finite_differences(view, seed):
    """The attitude as a rotation vector θ about R₀, at θ ≠ 0 and through both conventions' locks."""
    from adjust.models.rotation import attitude_rotation
    rng = np.random.default_rng(200 + seed)
    pitch = {"nadir": -90.0, "zenith": 90.0, "oblique": -40.0, "horizontal": 0.0}[view]
    reference = attitude_rotation("heading-pitch-roll", np.radians([60.0, pitch, 5.0]))
    blocks = _blocks(seed=seed)
    # landmarks in front of the camera: along its axis f = −R₀ e₃, spread across it
    centre = np.r_[blocks[0], blocks[1]]
    for i in range(6):
        p = centre - 400 * reference[:, 2] + reference[:, :2] @ rng.uniform(-150, 150, 2)
        blocks[5 + 2 * i], blocks[6 + 2 * i] = p[:2], p[2:]
    blocks[2] = rng.normal(0, 0.2, 3)                       # θ away from 0: the right Jacobian matters
    model = TiltedPhoto(6, reference=reference)
    for a, n in zip(model.jacobian(*blocks), numerical_jacobian(model, blocks)):
        assert a.shape == n.shape
        assert np.allclose(a, n, rtol=0, atol=FD_RTOL * max(np.max(np.abs(n)), 1e-12))


def test_rotation_vector_at_zero_is_the_reference_attitude():
    from adjust.models.rotation import attitude_rotation
    blocks = _blocks()
    reference = attitude_rotation("heading-pitch-roll", blocks[2])
    local = list(blocks)
    local[2] = np.zeros(3)
    assert np.allclose(TiltedPhoto(6, reference=reference).predict(*local), TiltedPhoto(6).predict(*blocks),
                       rtol=1e-12)


def test_level_undistorted_photo_reduces_to_the_one_dimensional_model():
    blocks = _blocks(k1=0.0)
    blocks[2] = np.array([blocks[2][0], 0.0, 0.0])             # no pitch, no roll
    u = TiltedPhoto(6).predict(*blocks)[0::2]
    station, (kappa, _, _), (c, u0, _) = blocks[0], blocks[2], blocks[3]
    expected = HorizontalPhoto(6).predict(station, np.array([kappa]), np.array([c, u0]), *blocks[5::2])
    assert np.allclose(u, expected, rtol=1e-13)


def test_camera_axes_are_orthonormal_with_w_equal_r_cross_f():
    (f, r, w), _ = camera_axes(0.7, 0.2, -0.1)
    m = np.array([r, w, f])
    assert np.allclose(m @ m.T, np.eye(3), atol=1e-15)
    assert np.allclose(np.cross(r, f), w)                      # w = r × f: up
    (f, r, w), _ = camera_axes(0.0, 0.0, 0.0)
    assert np.allclose([f, r, w], [[1, 0, 0], [0, -1, 0], [0, 0, 1]])


def test_a_pitched_photo_of_summits_is_unbiased_in_the_frame_model_and_biased_in_the_level_one():
    """examples/tilted_photo.py's scene (ten summits 3–14 km, pitch 6°, roll 2°, k₁ = −0.03) with 40 draws of its
    noise (1 px, 10 m, 5 m heights): the frame model's mean station is the truth within 3 of its standard errors
    and its 95 % region holds the truth about 95 % of the time; the one-dimensional model of the same u is off by
    ≈ 260 m, far beyond its standard error (docs/models.md states the bias)."""
    import sys
    from pathlib import Path
    sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "examples"))
    try:
        import tilted_photo as scene
    finally:
        sys.path.pop(0)
    from adjust.models.tilted import TiltedPhoto
    rng = np.random.default_rng(scene.SEED)
    bearings = np.radians(70.0 + np.linspace(-30, 30, 10) + rng.uniform(-2, 2, 10))
    distance = rng.uniform(3000.0, 14000.0, 10)
    xy = np.column_stack([distance * np.cos(bearings), distance * np.sin(bearings)])
    z = rng.uniform(900.0, 3100.0, 10)
    truth = scene.TRUTH
    blocks = [truth["station"], np.array([truth["z"]]), truth["attitude"], truth["interior"], np.array([truth["k1"]])]
    for p, h in zip(xy, z):
        blocks += [p, np.array([h])]
    exact = TiltedPhoto(10, curvature=EARTH_CURVATURE).predict(*blocks).reshape(-1, 2)    # the Earth is round
    found = {"frame": [], "projective": []}
    for k in range(40):
        draw = np.random.default_rng(1000 + k)
        uv, mxy, mz = exact + draw.normal(size=exact.shape), xy + 10 * draw.normal(size=xy.shape), z + 5 * draw.normal(size=10)
        for camera in found:
            landmarks = [{"id": f"S{i}", "xy": mxy[i].tolist(), "sigma": 10.0,
                          **({"z": float(mz[i]), "sigma_z": 5.0} if camera == "frame" else {})} for i in range(10)]
            photo = {"id": "p", "station": "col", "camera": camera, "sigma": 1.0,
                     "u": {f"S{i}": float(uv[i, 0]) for i in range(10)}}
            if camera == "frame":
                photo.update(v={f"S{i}": float(uv[i, 1]) for i in range(10)}, distortion=True)
            station = adjust.solve(adjust.from_dict({"landmarks": landmarks, "photos": [photo]})).stations["col"]
            delta = station.xy - truth["station"]
            found[camera].append((delta, float(delta @ np.linalg.solve(station.covariance, delta))))
    # every draw converges: without the relaxation of two-cycles (adjust.engine.termination.relaxation) three
    # of the forty frame solves (draws 3, 7, 9) ran a two-cycle for 50 iterations
    assert len(found["projective"]) == len(found["frame"]) == 40
    for camera, rows in found.items():
        offsets = np.array([d for d, _ in rows])
        t = offsets.mean(axis=0) / (offsets.std(axis=0, ddof=1) / np.sqrt(len(rows)))
        inside = np.mean([m2 <= 5.991 for _, m2 in rows])
        if camera == "frame":
            assert np.all(np.abs(t) < 3) and inside >= 0.85
        else:
            assert np.all(np.abs(t) > 10) and 200 < np.hypot(*offsets.mean(axis=0)) < 320 and inside < 0.2
