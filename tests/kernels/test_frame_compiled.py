"""The conformance suite of adjust.kernels.frame_compiled: every numba function against its home.

The homes are vectorised (adjust.models.rotation, adjust.models.tilted.image_terms, adjust.models.space_resection,
adjust.kernels.frame); the copies are scalar.  Tolerances: the same operations in the same order agree to the
last bits (1e-13 relative); sums in another order, or a 6 × 6 inverse of condition ≲ 1e6, to 1e-9 of the
largest sibling; the start's poses come from Grunert's quartic solved by LAPACK's complex (compiled) or real
(numpy) eigenvalue routine and polished, so they agree to 1e-8 m.
"""

import numpy as np
import pytest

from adjust.kernels import frame, frame_compiled
from adjust.kernels.frame import FrameLinearization, FrameModel, FrameStack, pose_accepted
from adjust.kernels.gauss_newton import step_in_sigma
from adjust.kernels.search import subsets
from adjust.models.rotation import attitude_rotation, exp_rotation, right_jacobian, rotation_vector_axes
from adjust.models.space_resection import three_point_pose_stack, triads, unit_rays
from adjust.models.tilted import EARTH_CURVATURE, image_terms
from helpers import check_conformance

C, U0, V0 = 3000.0, 2000.0, 1500.0


def _thetas():
    rng = np.random.default_rng(1)
    return np.vstack([rng.normal(0, 1.0, (20, 3)), rng.normal(0, 1e-7, (5, 3)), np.zeros((1, 3))])


def test_rotation_vector_copies_equal_the_rotations():
    reference = attitude_rotation("heading-pitch-roll", np.radians([40.0, 10.0, -3.0]))
    out, rotation, axes, d_axes, scratch = (np.empty((3, 3)), np.empty((3, 3)), np.empty((3, 3)),
                                            np.empty((3, 3, 3)), np.empty((3, 3)))
    for theta in _thetas():
        frame_compiled._exp_rotation(theta, out)
        np.testing.assert_allclose(out, exp_rotation(theta), rtol=0, atol=1e-15)
        frame_compiled._right_jacobian(theta, out)
        np.testing.assert_allclose(out, right_jacobian(theta), rtol=0, atol=1e-15)
        frame_compiled._axes(reference, theta, rotation, axes, d_axes, scratch)
        (f, r, w), (df, dr, dw) = rotation_vector_axes(reference, theta)
        np.testing.assert_allclose(axes, np.array([f, r, w]), rtol=0, atol=1e-15)
        np.testing.assert_allclose(d_axes, np.array([df, dr, dw]), rtol=0, atol=1e-15)
        frame_compiled._mul3(reference, out, scratch)
        np.testing.assert_allclose(scratch, reference @ out, rtol=0, atol=1e-15)


@pytest.mark.parametrize("curvature", [0.0, EARTH_CURVATURE])
def test_point_terms_equal_the_tilted_photos(curvature):
    rng = np.random.default_rng(2)
    reference = attitude_rotation("heading-pitch-roll", np.radians([120.0, 5.0, 2.0]))
    theta = rng.normal(0, 0.05, 3)
    (f, r, w), (df, dr, dw) = rotation_vector_axes(reference, theta)
    centre = np.array([430_100.0, 4_580_200.0, 35.0])
    points = centre + (rng.uniform(200, 9000, (12, 1)) * (np.column_stack([rng.uniform(-0.5, 0.5, (12, 2)),
                                                                           -np.ones(12)]) @ (reference.T)))
    uv, d_point, d_attitude, _, _ = image_terms(centre[None], (f[None], r[None], w[None]),
                                                (df[None], dr[None], dw[None]), np.array([[C, U0, V0]]),
                                                np.zeros(1), points[None], curvature)
    axes, d_axes = np.array([f, r, w]), np.array([df, dr, dw])
    got, gp, ga = np.empty(2), np.empty((2, 3)), np.empty((2, 3))
    for i, point in enumerate(points):
        depth = frame_compiled._point_terms(point, centre, axes, d_axes, C, U0, V0, curvature, got, gp, ga, True)
        assert depth > 0
        np.testing.assert_allclose(got, uv[0, i], rtol=1e-13)
        np.testing.assert_allclose(gp, d_point[0, i], rtol=0, atol=1e-11 * np.abs(d_point[0, i]).max())
        np.testing.assert_allclose(ga, d_attitude[0, i], rtol=0, atol=1e-11 * np.abs(d_attitude[0, i]).max())


def _scene(seed, n=8, noise=1.0):
    rng = np.random.default_rng(seed)
    rotation = attitude_rotation("heading-pitch-roll", np.radians([rng.uniform(0, 360), rng.uniform(-10, 10),
                                                                   rng.uniform(-3, 3)]))
    centre = np.array([430_000.0, 4_580_000.0, 0.0]) + rng.uniform(-300, 300, 3)
    uv = np.column_stack([rng.uniform(200, 3800, n), rng.uniform(200, 2800, n)])
    rays = np.column_stack([uv[:, 0] - U0, uv[:, 1] - V0, -C * np.ones(n)]) @ rotation.T
    points = centre + rng.uniform(300, 2000, (n, 1)) * rays / np.linalg.norm(rays, axis=1)[:, None]
    q = (points - centre) @ rotation
    exact = np.column_stack([U0 - C * q[:, 0] / q[:, 2], V0 - C * q[:, 1] / q[:, 2]])
    return rotation, centre, points, exact + noise * rng.normal(size=exact.shape)


def test_three_point_poses_and_their_parts_equal_the_stacks():
    rng = np.random.default_rng(3)
    for seed in range(10):
        _, _, points, uv = _scene(seed)
        rays = unit_rays(uv[None], np.array([[C, U0, V0]]))[0]
        for triple in ([0, 1, 2], [2, 5, 7], [1, 3, 6]):
            rotations, centres = np.empty((4, 3, 3)), np.empty((4, 3))
            valid, regular = frame_compiled._three_point_poses(points[triple], rays[triple], rotations, centres)
            assert regular
            r_home, s_home, v_home = three_point_pose_stack(points[triple][None], rays[triple][None])
            home = [(r, s) for r, s, v in zip(r_home[0], s_home[0], v_home[0]) if v]
            mine = [(r, s) for r, s, v in zip(rotations, centres, valid) if v]
            assert len(mine) == len(home)
            for r, s in mine:          # the roots' order may differ: each pose is one of the home's
                assert min(np.abs(s - sh).max() + np.abs(r - rh).max() for rh, sh in home) < 1e-8
    for _ in range(20):
        m, v = rng.normal(size=(3, 3)), rng.normal(size=3)
        out = np.empty(3)
        assert frame_compiled._solve3(m, v, out)
        np.testing.assert_allclose(out, np.linalg.solve(m, v), rtol=1e-10)
        tri, out3 = rng.normal(size=(3, 3)), np.empty((3, 3))
        assert frame_compiled._triad(tri[0], tri[1], tri[2], out3)
        np.testing.assert_allclose(out3, triads(tri[None])[0], rtol=0, atol=1e-14)
    assert not frame_compiled._solve3(np.zeros((3, 3)), np.ones(3), np.empty(3))
    assert not frame_compiled._triad(np.zeros(3), np.ones(3), 2 * np.ones(3), np.empty((3, 3)))


@pytest.mark.parametrize("mapped", [False, True])
def test_pose_accepted_equals_the_rule(mapped):
    """_pose_accepted against pose_accepted: the verdict (with the pose's own uncertainty from its three
    points) and the rms error, on poses off by more and less than the noise."""
    rng = np.random.default_rng(4)
    results = []
    limit = frame_compiled.BATCH_CONDITION_LIMIT
    for seed in range(40):
        rotation, centre, points, uv = _scene(seed, noise=rng.uniform(0.2, 3.0))
        cov = np.zeros((8, 3, 3))
        if mapped:
            cov[:, :2, :2] = np.eye(2) * rng.uniform(0.1, 4.0)
            cov[:, 2, 2] = rng.uniform(0.1, 4.0)
        uv_cov = np.tile(np.array([[1.0, 0.1], [0.1, 1.2]]) * rng.uniform(0.5, 2.0), (8, 1, 1))
        variance = np.einsum("nii->ni", uv_cov)
        centre = centre + rng.normal(0, 1.0, 3) * rng.uniform(0, 30)      # some poses off by more than the noise
        triple = np.sort(rng.choice(8, 3, replace=False))
        want, want_rms = pose_accepted(rotation[None, None], centre[None, None], uv[None], variance[None],
                                       points[None], cov[None], np.array([[C, U0, V0]]), 0.0, uv_cov[None],
                                       triple[None, None])
        got, rms = frame_compiled._pose_accepted(rotation, centre, uv, uv_cov, points, cov, C, U0, V0, 0.0, mapped,
                                                 triple, limit, np.empty(8), np.empty(8), np.empty(8),
                                                 np.empty((8, 2, 6)))
        assert got == want[0, 0]
        assert rms == pytest.approx(want_rms[0, 0], rel=1e-12)
        results.append(got)
    assert any(results) and not all(results)


def _stack(count=10, n=8, seed=5):
    scenes = [_scene(seed + b, n) for b in range(count)]
    rng = np.random.default_rng(seed)
    cov = np.zeros((count, n, 3, 3))
    cov[:, :, 0, 0] = cov[:, :, 1, 1] = rng.uniform(0.1, 2.0, (count, n))
    cov[:, :4, 2, 2] = 1.5                                   # some heights known to a σ, the rest held
    cov[:, 0] = 0.0                                          # one landmark held
    uv_cov = np.tile(np.array([[1.0, 0.2], [0.2, 1.5]]), (count, n, 1, 1))
    return FrameStack(uv=np.array([s[3] for s in scenes]), uv_covariance=uv_cov,
                      landmarks=np.array([s[2] for s in scenes]), landmark_covariance=cov,
                      interior=np.tile([C, U0, V0], (count, 1)),
                      reference=np.array([s[0] for s in scenes]) @ exp_rotation(rng.normal(0, 0.01, (count, 3))),
                      centre=np.array([s[1] for s in scenes]) + rng.normal(0, 3, (count, 3)), curvature=EARTH_CURVATURE)


def test_linearisation_step_cost_and_prediction_equal_the_numpy_stacks():
    s = _stack()
    rng = np.random.default_rng(6)
    count, n = s.uv.shape[:2]
    core = np.concatenate([s.centre, rng.normal(0, 0.002, (count, 3))], axis=1)
    points = s.landmarks + rng.normal(0, 0.5, s.landmarks.shape) * s.stochastic
    lin = FrameLinearization(s, None, core, points)
    step, d_points = lin.step()
    sigma_core, point_sd = lin.deviations
    predicted = lin.predicted(step, d_points)
    cost = FrameModel(s).cost(None, core, points)

    def close(got, want):
        np.testing.assert_allclose(got, want, rtol=0, atol=1e-9 * np.abs(want).max())

    for b in range(count):
        w = frame_compiled._workspace(n)
        condition = frame_compiled._linearize(s.uv[b], s.uv_covariance[b], s.landmarks[b], s.landmark_covariance[b],
                                              s.interior[b], s.reference[b], core[b], points[b], s.curvature, w)
        assert condition == pytest.approx(lin.condition[b], rel=1e-9)
        close(w[10], lin.q_core[b])
        close(w[11], lin.gradient[b])
        close(w[8], lin.z[b])
        got_step, got_points, got_sd, got_point_sd = np.empty(6), np.empty((n, 3)), np.empty(6), np.empty((n, 3))
        frame_compiled._step(s.landmark_covariance[b], w, got_step, got_points, got_sd, got_point_sd)
        close(got_step, step[b])
        close(got_points, d_points[b])
        close(got_sd, sigma_core[b])
        mask = s.stochastic[b]
        close(got_point_sd[mask], point_sd[b][mask])
        got = frame_compiled._predicted(w, s.uv_weight[b], s.landmark_weight[b], step[b], d_points[b])
        assert got == pytest.approx(predicted[b], rel=1e-9)
        got = frame_compiled._cost(s.uv[b], s.uv_weight[b], s.landmarks[b], s.landmark_weight[b], s.interior[b],
                                   s.reference[b], core[b], points[b], s.curvature, w)
        assert got == pytest.approx(cost[b], rel=1e-9)
        want = step_in_sigma(step[b:b + 1], sigma_core[b:b + 1], d_points[b:b + 1], point_sd[b:b + 1],
                             s.stochastic[b:b + 1])[0]
        assert frame_compiled._in_sigma(step[b], d_points[b], sigma_core[b], point_sd[b], s.stochastic[b]) == \
            pytest.approx(want, rel=1e-14)


def test_the_compiled_start_and_solve_equal_the_numpy_ones():
    s = _stack(count=16, seed=40)
    order = frame.triple_order(unit_rays(s.uv, s.interior), np.asarray(subsets(8, 3)))
    rotation, centre, found = (np.full((16, 3, 3), np.nan), np.full((16, 3), np.nan), np.zeros(16, dtype=bool))
    frame_compiled._initial_kernel(s.curvature, frame_compiled.BATCH_CONDITION_LIMIT, s.uv, s.uv_covariance,
                                   s.landmarks, s.landmark_covariance, s.interior, order, rotation, centre, found)
    r_home, c_home, source = frame.frame_initial_values(s.uv, s.uv_covariance, s.landmarks, s.landmark_covariance,
                                                        s.interior, s.curvature)
    assert found.sum() >= 14 and np.all(source[found] == 1)
    # the whole start, the rows the kernel leaves finished by the numpy rule, is the numpy rule's
    r_all, c_all, s_all = frame_compiled.frame_initial_values(s.uv, s.uv_covariance, s.landmarks,
                                                              s.landmark_covariance, s.interior, s.curvature)
    np.testing.assert_array_equal(s_all, source)
    np.testing.assert_allclose(c_all, c_home, rtol=0, atol=1e-8)
    np.testing.assert_allclose(centre[found], c_home[found], rtol=0, atol=1e-8)
    np.testing.assert_allclose(rotation[found], r_home[found], rtol=0, atol=1e-12)
    mine, home = frame_compiled.solve_frame_stack(s), frame.solve_frame_stack(s)
    np.testing.assert_array_equal(mine.iterations, home.iterations)
    np.testing.assert_array_equal(mine.status, home.status)
    assert not home.failed.any() and not mine.failed.any()
    for name in ("core", "landmarks", "core_covariance", "landmark_covariance", "chi2", "uv_residuals",
                 "uv_redundancy", "landmark_redundancy", "landmark_residuals", "rotation"):
        want = getattr(home, name)
        np.testing.assert_allclose(getattr(mine, name), want, rtol=0, atol=1e-9 * np.abs(want).max(), err_msg=name)


FRAME_CONFORMANCE = {
    "_exp_rotation": test_rotation_vector_copies_equal_the_rotations,
    "_right_jacobian": test_rotation_vector_copies_equal_the_rotations,
    "_axes": test_rotation_vector_copies_equal_the_rotations,
    "_mul3": test_rotation_vector_copies_equal_the_rotations,
    "_point_terms": test_point_terms_equal_the_tilted_photos,
    "_three_point_poses": test_three_point_poses_and_their_parts_equal_the_stacks,
    "_solve3": test_three_point_poses_and_their_parts_equal_the_stacks,
    "_triad": test_three_point_poses_and_their_parts_equal_the_stacks,
    "_pose_accepted": test_pose_accepted_equals_the_rule,
    "_initial_kernel": test_the_compiled_start_and_solve_equal_the_numpy_ones,
    "_linearize": test_linearisation_step_cost_and_prediction_equal_the_numpy_stacks,
    "_workspace": test_linearisation_step_cost_and_prediction_equal_the_numpy_stacks,
    "_step": test_linearisation_step_cost_and_prediction_equal_the_numpy_stacks,
    "_predicted": test_linearisation_step_cost_and_prediction_equal_the_numpy_stacks,
    "_cost": test_linearisation_step_cost_and_prediction_equal_the_numpy_stacks,
    "_in_sigma": test_linearisation_step_cost_and_prediction_equal_the_numpy_stacks,
    "_solve_kernel": test_the_compiled_start_and_solve_equal_the_numpy_ones,
}


def test_every_compiled_function_has_a_home_and_a_check(repo_root):
    check_conformance("adjust.kernels.frame_compiled", FRAME_CONFORMANCE, repo_root)
