"""Space resections of aerial photos: the closed forms, the published cases, starts, and no solution behind."""

import itertools

import numpy as np
import pytest

import adjust
from adjust.errors import ProblemError, SolveError
from adjust.location.frame_photos import require_in_front
from adjust.models.rotation import attitude_rotation
from adjust.models.space_resection import (best_pose, best_poses, calibrated_starts, dlt_frame, dlt_frames,
                                           pose_score, project, three_point_pose_stack, three_point_poses)
from reference import WALTON, WUHAN

SIGMA_MM = 0.005           # image coordinates to 5 µm: only the weights' ratio matters for the estimate


def _scene(seed, n, vertical=True):
    rng = np.random.default_rng(seed)
    angles = np.radians([1.5, -2.0, 35.0]) if vertical else np.radians([70.0, 5.0, -20.0])
    rotation = attitude_rotation("omega-phi-kappa", angles + rng.normal(0, 0.02, 3))
    centre = np.array([500.0, 800.0, 1500.0])
    # points about 1300 m along the optical axis f = −R e₃, spread across the view, with relief
    points = np.array([centre + 1300.0 * -rotation[:, 2] + rotation[:, :2] @ rng.uniform(-600, 600, 2)
                       + rng.normal(0, 80, 3) for _ in range(n)])
    return rotation, centre, points


@pytest.mark.parametrize("seed", range(4))
def test_dlt_recovers_an_exact_camera(seed):
    rotation, centre, points = _scene(seed, 8, vertical=seed % 2 == 0)
    interior = (153.0, 0.4, -0.3)
    uv, depth = project(rotation, centre, interior, points)
    assert np.all(depth > 0)
    r, s, (c, u0, v0) = dlt_frame(points, uv)
    assert np.allclose(r, rotation, atol=1e-9) and np.allclose(s, centre, atol=1e-6)
    assert np.allclose([c, u0, v0], interior, atol=1e-8)


def test_dlt_refuses_coplanar_points():
    rotation, centre, points = _scene(0, 8)
    points[:, 2] = 200.0
    uv, _ = project(rotation, centre, (153.0, 0.0, 0.0), points)
    assert dlt_frame(points, uv) is None


@pytest.mark.parametrize("seed", range(6))
def test_three_point_resection_contains_the_true_pose(seed):
    rotation, centre, points = _scene(seed, 3, vertical=seed % 2 == 0)
    interior = (153.0, 0.0, 0.0)
    uv, _ = project(rotation, centre, interior, points)
    rays = np.column_stack([uv, -153.0 * np.ones(3)])
    rays /= np.linalg.norm(rays, axis=1)[:, None]
    poses = three_point_poses(points, rays)
    assert 1 <= len(poses) <= 4
    assert min(np.linalg.norm(s - centre) + np.abs(r - rotation).max() for r, s in poses) < 1e-6


def test_the_stack_of_triples_solves_each_as_if_alone():
    """A stack mixing collinear points, coincident rays and regular triples: each triple's poses are those of
    the triple solved alone, in the same root order, and a degenerate one has none."""
    stacks = []
    for seed in range(5):
        rotation, centre, points = _scene(seed, 3, vertical=seed % 2 == 0)
        uv, _ = project(rotation, centre, (153.0, 0.0, 0.0), points)
        rays = np.column_stack([uv, -153.0 * np.ones(3)])
        stacks.append((points, rays / np.linalg.norm(rays, axis=1)[:, None]))
    line = stacks[0][0][0] + np.outer([0.0, 1.0, 2.5], [10.0, 20.0, 5.0])
    stacks.insert(1, (line, stacks[0][1]))
    stacks.insert(3, (stacks[2][0], np.repeat(stacks[2][1][:1], 3, axis=0)))
    stacks.insert(5, (np.repeat(stacks[4][0][:1], 3, axis=0), stacks[4][1]))    # three coincident points
    rotations, centres, valid = three_point_pose_stack(np.array([p for p, _ in stacks]),
                                                       np.array([r for _, r in stacks]))
    with np.errstate(all="raise"):                         # no 0/0 on the way, either
        three_point_pose_stack(np.array([p for p, _ in stacks]), np.array([r for _, r in stacks]))
    assert not valid[1].any() and not valid[3].any() and not valid[5].any()
    for t, (points, rays) in enumerate(stacks):
        alone = three_point_poses(points, rays)
        assert valid[t].sum() == len(alone)
        for (r, s), k in zip(alone, np.flatnonzero(valid[t])):
            assert np.allclose(r, rotations[t, k], atol=1e-12) and np.allclose(s, centres[t, k], atol=1e-9)


def test_the_consensus_is_the_first_best_score_of_every_triple():
    """best_pose against a plain loop over the triples and their poses, scored one by one (pose_score)."""
    rotation, centre, points = _scene(7, 7, vertical=False)
    uv, _ = project(rotation, centre, (153.0, 0.2, -0.1), points)
    uv += np.random.default_rng(7).normal(0, 0.01, uv.shape)        # noise: no two triples score alike
    rays = np.column_stack([uv[:, 0] - 0.2, uv[:, 1] + 0.1, -153.0 * np.ones(len(uv))])
    rays /= np.linalg.norm(rays, axis=1)[:, None]
    loop = min(((pose_score(r, s, (153.0, 0.2, -0.1), points, uv), i, s)
                for i, t in enumerate(itertools.combinations(range(7), 3))
                for r, s in three_point_poses(points[list(t)], rays[list(t)])), key=lambda x: (x[0], x[1]))
    r, s, behind, error = best_pose(points, uv, (153.0, 0.2, -0.1))
    assert (behind, error) == loop[0] and np.array_equal(s, loop[2])


def test_stacks_of_photos_are_solved_as_each_photo_alone():
    """best_poses, dlt_frames and calibrated_starts over photos — one with coplanar points, one with collinear points
    (no DLT) — equal the photo alone; the start is the DLT's or the consensus', the
    better scored."""
    photos = []
    for seed in range(4):
        rotation, centre, points = _scene(10 + seed, 7, vertical=seed % 2 == 0)
        if seed == 1:
            points[:, 2] = 150.0
        uv, _ = project(rotation, centre, (153.0, 0.1, 0.2), points)
        photos.append((points, uv + np.random.default_rng(seed).normal(0, 0.005, uv.shape)))
    line = photos[0][0][0] + np.outer(np.arange(7.0), [30.0, 10.0, 2.0])
    photos.append((line, project(*_scene(3, 1)[:2], (153.0, 0.1, 0.2), line)[0]))
    points, uv = np.array([p for p, _ in photos]), np.array([u for _, u in photos])
    interior = np.tile([153.0, 0.1, 0.2], (len(photos), 1))
    triples = list(itertools.combinations(range(7), 3))
    rotation, centre, behind, error = best_poses(points, uv, interior, triples)
    dlt = dlt_frames(points, uv)
    start_rotation, start_centre, source = calibrated_starts(points, uv, interior, triples)
    for b, (p, u) in enumerate(photos):
        alone, alone_dlt = best_pose(p, u, (153.0, 0.1, 0.2), triples), dlt_frame(p, u)
        assert (alone is None) == (behind[b] < 0) and (alone_dlt is None) == (not dlt[3][b])
        if alone is not None:
            assert np.allclose(alone[1], centre[b], atol=1e-9) and (alone[2], alone[3]) == pytest.approx((behind[b], error[b]))
        if alone_dlt is not None:
            assert np.allclose(alone_dlt[1], dlt[1][b], atol=1e-9)
        scores = {1: alone and alone[2:], 2: alone_dlt and pose_score(alone_dlt[0], alone_dlt[1], (153.0, 0.1, 0.2), p, u)}
        expected = min((k for k in scores if scores[k]), key=lambda k: scores[k], default=0)
        assert source[b] == expected
    assert source[1] == 1 and not dlt[3][1] and not dlt[3][4]          # coplanar, collinear: no DLT


def test_consensus_picks_the_pose_all_points_agree_with():
    rotation, centre, points = _scene(3, 5)
    uv, _ = project(rotation, centre, (153.0, 0.0, 0.0), points)
    r, s, behind, error = best_pose(points, uv, (153.0, 0.0, 0.0))
    assert behind == 0 and error < 1e-9 and np.allclose(s, centre, atol=1e-6)


# ------------------------------------------------------------------------------- the published cases
def _problem(case, start=None, attitude="omega-phi-kappa"):
    points = case["points"]
    data = {"title": "space resection",
            "landmarks": [{"id": k, "xy": p[2:4], "z": p[4], "fixed": True} for k, p in points.items()],
            "photos": [{"id": "photo", "station": "L", "camera": "frame", "sigma": SIGMA_MM,
                        "focal": case["focal_mm"], "u0": 0.0, "v0": 0.0, "attitude": attitude,
                        "earth_curvature": False,       # the textbooks compute on a plane

                        "u": {k: p[0] for k, p in points.items()}, "v": {k: p[1] for k, p in points.items()}}]}
    if start is not None:
        centre, angles = start
        data["stations"] = [{"id": "L", "xy0": list(centre[:2]), "z0": centre[2]}]
        data["photos"][0]["attitude0"] = list(np.degrees(angles))
    return adjust.from_dict(data)


def _wuhan_start():
    xyz = np.array([p[2:] for p in WUHAN["points"].values()])
    return [*xyz[:, :2].mean(axis=0), WUHAN["scale"] * WUHAN["focal_mm"] / 1000 + xyz[:, 2].mean()], [0.0, 0.0, 0.0]


def _one_km_off(start):
    return list(np.asarray(start[0]) + [1000.0, 0.0, 0.0]), start[1]


def _phi_omega_kappa(rotation):
    """The Wuhan textbook's angles of R = R_φ(Y) R_ω(X) R_κ(Z), R_φ = R_y(−φ) in our notation."""
    return np.array([np.arctan2(-rotation[0, 2], rotation[2, 2]), np.arcsin(-rotation[1, 2]),
                     np.arctan2(rotation[1, 0], rotation[1, 1])])


def _solved(problem):
    solution = adjust.solve(problem)
    station = solution.stations["L"]
    params = solution.photos["photo"]["parameters"]
    angles = np.radians([params[f"{a}_deg"]["value"] for a in ("omega", "phi", "kappa")])
    return solution, np.r_[station.xy, station.z], angles


STARTS = ["textbook", "1 km off", "closed form"]


@pytest.mark.parametrize("start", STARTS)
def test_walton_mikhail_space_resection_to_the_printed_digits(start):
    textbook = WALTON["start"]
    given = {"textbook": textbook, "1 km off": _one_km_off(textbook), "closed form": None}[start]
    solution, centre, angles = _solved(_problem(WALTON, given))
    assert solution.converged and solution.redundancy == 4
    assert np.allclose(centre, WALTON["centre"], atol=WALTON["centre_digits"])
    assert np.allclose(angles, WALTON["omega_phi_kappa_rad"], atol=WALTON["angle_digits"])
    ssr = np.sum(np.square([o.residual for o in solution.observations]))
    assert np.isclose(ssr, WALTON["ssr_mm2"], rtol=1e-6)
    assert not any("behind" in w for w in solution.warnings)


@pytest.mark.parametrize("start", STARTS)
def test_wuhan_space_resection_to_the_printed_digits(start):
    textbook = _wuhan_start()
    given = {"textbook": textbook, "1 km off": _one_km_off(textbook), "closed form": None}[start]
    solution, centre, angles = _solved(_problem(WUHAN, given))
    assert solution.converged and solution.redundancy == 2
    assert np.allclose(centre, WUHAN["centre"], atol=WUHAN["centre_digits"] / 2)
    rotation = attitude_rotation("omega-phi-kappa", angles)
    assert np.allclose(_phi_omega_kappa(rotation), WUHAN["phi_omega_kappa_rad"], atol=WUHAN["angle_digits"] / 2)


def test_a_nadir_photo_in_heading_pitch_roll_meets_no_gimbal_lock():
    """Pitch −90° is the lock of heading/pitch/roll; the rotation vector iterates through it."""
    start = WALTON["start"]
    heading_start = attitude_rotation("omega-phi-kappa", start[1])
    from adjust.models.rotation import attitude_angles
    hpr = attitude_angles("heading-pitch-roll", heading_start)
    assert np.isclose(np.degrees(hpr[1]), -90.0)
    solution = adjust.solve(_problem(WALTON, (start[0], hpr), attitude="heading-pitch-roll"))
    station = solution.stations["L"]
    assert np.allclose(np.r_[station.xy, station.z], WALTON["centre"], atol=WALTON["centre_digits"])
    params = solution.photos["photo"]["parameters"]
    assert {"heading_deg", "pitch_deg", "roll_deg"} <= set(params)
    assert -90.0 < params["pitch_deg"]["value"] < -89.0


def test_a_start_that_ends_behind_the_camera_restarts_from_the_closed_form():
    # the camera started upside down: the iteration ends with every point behind it
    centre, angles = WALTON["start"]
    solution, found, _ = _solved(_problem(WALTON, (centre, [np.pi, 0.0, angles[2]])))
    assert np.allclose(found, WALTON["centre"], atol=WALTON["centre_digits"])
    assert any("behind the camera" in w and "restarted" in w for w in solution.warnings)
    assert "resection" in solution.initial["L"]["source"]


def test_landmarks_behind_the_camera_are_a_solve_error_naming_them():
    with pytest.raises(SolveError, match=r"photo p: A, B"):
        require_in_front(_problem(WALTON), {"p": ["A", "B"]}, "xy0")


def test_the_behind_warning_uses_the_optical_axis_not_the_heading():
    """A correct aerial solution (looking down) has no landmark behind its camera."""
    solution = adjust.solve(_problem(WALTON, attitude="heading-pitch-roll"))
    assert not any("behind" in w for w in solution.warnings)


@pytest.mark.parametrize("field, value, message", [
    ("attitude", "yaw-pitch-roll", "attitude"), ("attitude0", [0.0, 0.0], "three angles"),
    ("attitude0", [0.0, "x", 0.0], r"attitude0\[1\]")])
def test_attitude_fields_are_validated(field, value, message):
    raw = {"title": "t", "landmarks": [{"id": k, "xy": p[2:4], "z": p[4], "fixed": True}
                                       for k, p in WALTON["points"].items()],
           "photos": [{"id": "photo", "station": "L", "camera": "frame", "sigma": SIGMA_MM,
                       "u": {k: p[0] for k, p in WALTON["points"].items()},
                       "v": {k: p[1] for k, p in WALTON["points"].items()}, field: value}]}
    with pytest.raises(ProblemError, match=message):
        adjust.from_dict(raw)


def test_only_a_frame_camera_takes_an_attitude():
    raw = {"title": "t", "landmarks": [{"id": k, "xy": [float(i), float(i * i)], "sigma": 1.0}
                                       for i, k in enumerate("ABCDE")],
           "photos": [{"id": "p", "station": "S", "sigma": 1.0, "attitude": "omega-phi-kappa",
                       "u": {k: float(10 * i) for i, k in enumerate("ABCDE")}}]}
    with pytest.raises(ProblemError, match="only a frame camera"):
        adjust.from_dict(raw)
