"""The frame-photo stack (adjust.kernels.frame) through solve_many: equal to the single path, its start rule.

The single path (adjust.solve: the full normal equations of station, attitude and every stochastic landmark
coordinate) is the independent computation: the stack eliminates the landmarks in closed form (Woodbury), so
the two agree to the rounding of their normal equations.  Both stop by one rule, so their iterations are
equal, and their estimates differ by ≲ 1e-10 σ: the tolerances are those of tests/batch/test_batch.py (station
1e-9 relative, covariances and every number of the JSON 1e-7 of its siblings' largest).
"""

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

import adjust
import adjust.kernels.frame as frame
from adjust.batch.many import FrameStackedResult, SingleResult, noisy_copies
from adjust.kernels.frame import frame_initial_values
from adjust.location.stack import frame_shape
from adjust.models.rotation import attitude_rotation
from helpers import documents_close

WIDTH, HEIGHT, C = 4000.0, 3000.0, 3000.0


def frame_problem(seed, n=9, sigma_map=None, sigma_z=None, correlated=False, curvature=False, origin=(0.0, 0.0)):
    """A calibrated frame photo of n landmarks 300–2,500 m away (heights 0–120 m), σ 1 px; the landmarks held,
    or known to ``sigma_map`` (x, y) and ``sigma_z``; (u, v) of each landmark correlated (ρ = 0.3) or not."""
    rng = np.random.default_rng(seed)
    rotation = attitude_rotation("heading-pitch-roll", np.radians([rng.uniform(0, 360), rng.uniform(-10, 10),
                                                                   rng.uniform(-4, 4)]))
    centre = np.r_[np.asarray(origin) + rng.uniform(-500, 500, 2), 20.0]
    uv = np.column_stack([rng.uniform(200, WIDTH - 200, n), rng.uniform(300, HEIGHT - 300, n)])
    rays = np.column_stack([uv[:, 0] - WIDTH / 2, uv[:, 1] - HEIGHT / 2, -C * np.ones(n)]) @ rotation.T
    points = centre + rng.uniform(300, 2500, n)[:, None] * rays / np.linalg.norm(rays, axis=1)[:, None]
    points[:, 2] = rng.uniform(0, 120, n)
    q = (points - centre) @ rotation
    observed = np.column_stack([WIDTH / 2 - C * q[:, 0] / q[:, 2], HEIGHT / 2 - C * q[:, 1] / q[:, 2]])
    observed += rng.normal(size=observed.shape)
    ids = [f"P{i}" for i in range(n)]
    landmarks = []
    for k, (x, y, z) in zip(ids, points):
        entry = {"id": k, "xy": [float(x), float(y)], "z": float(z)}
        entry.update({"sigma": sigma_map} if sigma_map else {"fixed": True})
        if sigma_z:
            entry["sigma_z"] = sigma_z
        landmarks.append(entry)
    photo = {"id": "p", "station": "s", "camera": "frame", "focal": C, "u0": WIDTH / 2, "v0": HEIGHT / 2,
             "earth_curvature": curvature, "u": dict(zip(ids, observed[:, 0].tolist())),
             "v": dict(zip(ids, observed[:, 1].tolist()))}
    if correlated:
        cov = np.kron(np.eye(n), [[1.0, 0.3], [0.3, 1.0]])
        photo["cov"] = cov.tolist()
    else:
        photo["sigma"] = 1.0
    return adjust.from_dict({"title": f"frame {seed}", "landmarks": landmarks, "photos": [photo]},
                            source=f"frame {seed}")


CASES = {
    "held": dict(),
    "map known to a sigma": dict(sigma_map=0.5, sigma_z=1.0),
    "heights known, positions held": dict(sigma_z=2.0),
    "correlated u, v and the Earth's curve": dict(sigma_map=1.0, correlated=True, curvature=True),
    "utm-sized coordinates": dict(sigma_map=0.3, origin=(430_000.0, 4_580_000.0)),
}


@pytest.mark.parametrize("engine", ["compiled", "numpy"])
@pytest.mark.parametrize("case", sorted(CASES))
def test_the_stack_equals_the_single_path(case, engine):
    problems = [frame_problem(seed, **CASES[case]) for seed in range(6)]
    assert all(frame_shape(p) is not None for p in problems)
    results = adjust.solve_many(problems, engine=engine)
    for problem, result in zip(problems, results):
        assert isinstance(result, FrameStackedResult) and result.solved_by == "batch"
        solution = adjust.solve(problem)
        station = solution.stations["s"]
        assert result.iterations == solution.iterations and result.message == solution.message
        np.testing.assert_allclose(result.xy, station.xy, rtol=1e-9)
        assert result.station().z == pytest.approx(station.z, rel=1e-9, abs=1e-9)
        names = ["station:s", "station:s:z"]
        full_centre = np.block([[solution.adjustment.covariance(a, b) for b in names] for a in names])
        np.testing.assert_allclose(result.centre_covariance, full_centre, rtol=0,
                                   atol=1e-7 * np.abs(full_centre).max())
        mine, full = result.to_dict(), solution.to_dict()
        carried = {key for row in mine["observations"] for key in row}
        for row in full["observations"]:          # the tests of adjust.stats.diagnostics are not carried
            for key in [k for k in row if k not in carried]:
                del row[key]
        for entry in full["landmarks"].values():
            entry.pop("tests", None)
        assert mine["made_by"]["backend"] == f"stacked gauss-newton ({engine} kernels)"
        shared = [k for k in mine if k != "made_by"]
        documents_close({k: mine[k] for k in shared}, {k: full[k] for k in shared})


def test_redundancy_numbers_sum_to_the_redundancy():
    """Σ r_i over the image coordinates and the landmark priors = 2n − 6 (the trace of the hat matrix's
    complement), with stochastic landmarks taking their share."""
    problem = frame_problem(11, n=8, sigma_map=2.0, sigma_z=3.0)
    (result,) = adjust.solve_many([problem])
    landmarks = sum(float(np.sum(lm.redundancy_numbers)) for lm in result.landmark_estimates.values())
    np.testing.assert_allclose(result.landmark_redundancy_numbers[:, :2].sum(), landmarks, rtol=1e-12)
    z_share = result.landmark_redundancy_numbers[:, 2].sum()
    assert result.redundancy == 10
    assert float(np.sum(result.redundancy_numbers)) + landmarks + z_share == pytest.approx(10, abs=1e-9)
    assert 0 < landmarks + z_share < 10


def test_monte_carlo_of_the_stack_matches_its_covariance():
    """2,000 noisy copies (image and map noise re-drawn, seed 7): the spread of the stations equals the
    stated a-priori covariance.  Each variance's estimate from N draws has a relative σ of √(2/N) = 3.2 %;
    4σ = 13 % is allowed, and the mean (σ/√N = 2.2 % of σ) within 4 of its σ."""
    problem = frame_problem(3, n=8, sigma_map=1.0, sigma_z=2.0)
    copies = noisy_copies(problem, 2000, seed=7)
    results = adjust.solve_many(copies)
    assert all(r.solved_by == "batch" for r in results)
    stations = np.array([np.r_[r.xy, r.station().z] for r in results])
    (reference,) = adjust.solve_many([problem])
    stated = reference.centre_covariance
    truth = adjust.solve(problem).stations["s"]
    spread = np.cov(stations.T)
    sd = np.sqrt(np.diag(stated))
    np.testing.assert_allclose(np.sqrt(np.diag(spread)) / sd, 1.0, atol=0.5 * 0.13)
    assert np.all(np.abs(stations.mean(axis=0) - np.r_[truth.xy, truth.z]) < 4 * sd / np.sqrt(2000) + 0.02 * sd)


def test_a_photo_the_stack_cannot_take_goes_to_the_single_path():
    """Distortion, a start given, cross-landmark correlation: another shape; a blunder that puts a landmark
    behind is the single path's to judge."""
    plain = frame_problem(5)
    data = {"title": "t", "landmarks": [{"id": k, "xy": list(lm.xy), "z": lm.z, "fixed": True}
                                         for k, lm in plain.landmarks.items()],
            "photos": [{"id": "p", "station": "s", "camera": "frame", "focal": C, "u0": WIDTH / 2,
                        "v0": HEIGHT / 2, "earth_curvature": False, "sigma": 1.0, "distortion": True,
                        "u": dict(zip(plain.photos[0].landmarks, plain.photos[0].u.tolist())),
                        "v": dict(zip(plain.photos[0].landmarks, plain.photos[0].v.tolist()))}]}
    distorted = adjust.from_dict(data)
    assert frame_shape(distorted) is None
    (result,) = adjust.solve_many([distorted])
    assert isinstance(result, SingleResult)


def test_the_start_is_the_first_accepted_triple_whatever_the_chunks(monkeypatch):
    """The search stops at the first accepted pose of each photo's order: chunks of 1 and of 64 triples give
    the same starts; a photo with a blunder on its widest triple goes on to the next."""
    problems = [frame_problem(seed, n=10, sigma_map=0.5) for seed in range(8)]
    blunder = problems[0]
    arrays = []
    for p in problems:
        photo = p.photos[0]
        arrays.append((np.column_stack([photo.u, photo.v]), np.array([[*p.landmarks[k].xy, p.landmarks[k].z]
                                                                        for k in photo.landmarks])))
    uv = np.array([a for a, _ in arrays])
    uv[0, 3] += 80.0                                   # a blunder of 80 px in one landmark
    points = np.array([b for _, b in arrays])
    cov = np.zeros((8, 10, 3, 3))
    cov[:, :, 0, 0] = cov[:, :, 1, 1] = 0.25
    uv_cov, interior = np.tile(np.eye(2), (8, 10, 1, 1)), np.tile([C, WIDTH / 2, HEIGHT / 2], (8, 1))
    starts = {}
    for chunk in (1, 64):
        monkeypatch.setattr(frame, "TRIPLE_CHUNK", chunk)
        starts[chunk] = frame_initial_values(uv, uv_cov, points, cov, interior)
    for a, b in zip(starts[1], starts[64]):
        np.testing.assert_array_equal(a, b)
    rotation, centre, source = starts[1]
    assert np.all(source == 1)
    truth = adjust.solve(blunder).stations["s"]
    assert np.linalg.norm(centre[0, :2] - truth.xy) < 20.0


@pytest.mark.parametrize("offset, accepted", [(1.40, True), (1.43, False)])
def test_the_start_rule_is_the_median_error_against_its_expected_size(offset, accepted):
    """Image points moved by ``offset`` px each (random directions) from the exact pose: the median error is
    the offset; its expected size with σ_u = σ_v = 1 px and held landmarks is √2 = 1.414 px."""
    rng = np.random.default_rng(4)
    rotation = attitude_rotation("heading-pitch-roll", np.radians([30.0, 5.0, 1.0]))
    centre = np.array([10.0, 20.0, 30.0])
    points = centre + (rng.uniform(300, 900, (7, 1)) * (np.column_stack([rng.uniform(-0.4, 0.4, (7, 2)),
                                                                          -np.ones(7)]) @ rotation.T))
    q = (points - centre) @ rotation
    uv = np.column_stack([WIDTH / 2 - C * q[:, 0] / q[:, 2], HEIGHT / 2 - C * q[:, 1] / q[:, 2]])
    angle = rng.uniform(0, 2 * np.pi, 7)
    uv += offset * np.column_stack([np.cos(angle), np.sin(angle)])
    ok, _ = frame.pose_accepted(rotation[None, None], centre[None, None], uv[None], np.ones((1, 7, 2)),
                                points[None], np.zeros((1, 7, 3, 3)), np.array([[C, WIDTH / 2, HEIGHT / 2]]))
    assert ok.shape == (1, 1) and bool(ok[0, 0]) is accepted
    behind, _ = frame.pose_accepted(rotation[None, None], (2 * points[0] - centre)[None, None], uv[None],
                                 np.ones((1, 7, 2)), points[None], np.zeros((1, 7, 3, 3)),
                                 np.array([[C, WIDTH / 2, HEIGHT / 2]]))
    assert not behind[0, 0]


def problem_dict_of(problem):
    """The problem-file mapping of a frame-photo problem made by from_dict here (held landmarks, σ 1 px)."""
    photo = problem.photos[0]
    return {"landmarks": [{"id": k, "xy": list(lm.xy), "z": lm.z, "fixed": True} for k, lm in problem.landmarks.items()],
            "photos": [{"id": photo.id, "station": photo.station, "camera": "frame", "focal": photo.focal,
                        "u0": photo.principal_point, "v0": photo.principal_point_v, "sigma": 1.0,
                        "u": dict(zip(photo.landmarks, photo.u.tolist())),
                        "v": dict(zip(photo.landmarks, photo.v.tolist()))}]}


def test_every_batch_result_gives_the_centres_covariance(repo_root):
    """centre_covariance: the stack's, the single path's (a photo whose u, v are correlated across landmarks
    goes there) equal to its joint covariance of the station and its height, None without a height."""
    problem = frame_problem(21, sigma_map=0.5)
    n = len(problem.photos[0].landmarks)
    cov = np.kron(np.eye(n), np.eye(2)) + 0.05 * (np.ones((2 * n, 2 * n)) - np.eye(2 * n))
    from dataclasses import replace
    correlated = replace(problem, photos=(replace(problem.photos[0], u_covariance=cov),))
    stacked, single = adjust.solve_many([problem, correlated])
    assert stacked.solved_by == "batch" and single.solved_by == "single"
    assert stacked.centre_covariance.shape == single.centre_covariance.shape == (3, 3)
    solution = adjust.solve(correlated)
    names = ["station:s", "station:s:z"]
    np.testing.assert_allclose(single.centre_covariance,
                               np.block([[solution.adjustment.covariance(a, b) for b in names] for a in names]))
    np.testing.assert_allclose(single.centre_covariance[:2, :2], single.covariance)
    (plane,) = adjust.solve_many([adjust.load(repo_root / "examples" / "barcelona_port.toml")])
    assert plane.centre_covariance is None


def test_landmarks_on_one_line_give_no_pose_and_say_so():
    """Landmarks on one line in space leave the roll about it free: no closed-form start, a clear SolveError
    from both paths (the batch hands the row to the single path, which says why)."""
    ids = [f"S{i}" for i in range(6)]
    problem = adjust.from_dict({
        "landmarks": [{"id": k, "xy": [1000.0 * i, 3000.0 + 200 * i], "z": 100.0 * i, "fixed": True}
                      for i, k in enumerate(ids)],
        "photos": [{"id": "f", "station": "s", "camera": "frame", "focal": 1500.0, "u0": 1000.0, "v0": 750.0,
                    "sigma": 1.0, "u": {k: 100.0 + 300 * i for i, k in enumerate(ids)},
                    "v": {k: 700.0 + 10 * i for i, k in enumerate(ids)}}]}, source="line.toml")
    with pytest.raises(adjust.SolveError, match="lie on one line in space.*no start helps"):
        adjust.solve(problem)
    (error,) = adjust.solve_many([problem], errors="return")
    assert isinstance(error, adjust.SolveError) and "one line in space" in str(error)
    with pytest.raises(adjust.SolveError, match=r"^problem 0 \(line\.toml\): photo 'f'"):
        adjust.solve_many([problem])
    untitled = adjust.from_dict({**problem_dict_of(problem), "title": "the ridge"})
    with pytest.raises(adjust.SolveError, match=r"^problem 0 \(the ridge\): "):     # no file: named by its title
        adjust.solve_many([untitled])


@pytest.mark.parametrize("engine", ["compiled", "numpy"])
def test_the_published_space_resections_through_the_stack(engine):
    """The textbook cases of docs/validation.md (Walton's five points, Wuhan's four), without a start: the
    stack reaches adjust.solve's minimum at the same iteration."""
    from reference import WALTON, WUHAN

    for case in (WALTON, WUHAN):
        points = case["points"]
        problem = adjust.from_dict({
            "title": "space resection",
            "landmarks": [{"id": k, "xy": p[2:4], "z": p[4], "fixed": True} for k, p in points.items()],
            "photos": [{"id": "photo", "station": "L", "camera": "frame", "sigma": 0.005, "focal": case["focal_mm"],
                        "u0": 0.0, "v0": 0.0, "attitude": "omega-phi-kappa", "earth_curvature": False,
                        "u": {k: p[0] for k, p in points.items()}, "v": {k: p[1] for k, p in points.items()}}]})
        assert frame_shape(problem) is not None
        (result,) = adjust.solve_many([problem], engine=engine)
        solution = adjust.solve(problem)
        assert result.solved_by == "batch" and result.iterations == solution.iterations
        np.testing.assert_allclose(result.xy, solution.stations["L"].xy, rtol=0, atol=1e-9)
        assert result.station().z == pytest.approx(solution.stations["L"].z, abs=1e-9)


@settings(max_examples=40, derandomize=True, deadline=None, database=None,
          suppress_health_check=[HealthCheck.too_slow])
@given(seed=st.integers(0, 2 ** 32 - 1), n=st.integers(4, 12), noise=st.floats(0.0, 5.0),
       sigma_map=st.sampled_from([None, 0.3, 3.0]), blunder=st.floats(0.0, 400.0))
def test_any_frame_photo_the_stack_takes_is_solved_as_the_single_path_solves_it(seed, n, noise, sigma_map,
                                                                                blunder):
    """Random calibrated frame photos (4–12 landmarks, 0–5 px of noise, a blunder of up to 400 px on one
    point, the map held or known to a σ): solve_many gives adjust.solve's station, or the same refusal."""
    rng = np.random.default_rng(seed)
    problem = frame_problem(seed % 1000, n=n, sigma_map=sigma_map)
    photo = problem.photos[0]
    u = photo.u + noise * rng.normal(size=n)
    u[0] += blunder
    from dataclasses import replace
    problem = replace(problem, photos=(replace(photo, u=u),))
    (batch,) = adjust.solve_many([problem], errors="return")
    try:
        single = adjust.solve(problem)
    except adjust.SolveError as error:
        assert isinstance(batch, adjust.SolveError), (batch, error)
        return
    assert not isinstance(batch, adjust.SolveError), batch
    station = single.stations["s"]
    sigma = np.sqrt(np.linalg.eigvalsh(station.covariance)[0])
    assert np.all(np.abs(batch.xy - station.xy) <= 1e-6 * sigma + 1e-9 * np.abs(station.xy)), \
        (batch.solved_by, batch.xy - station.xy, sigma)
    if batch.solved_by == "batch":
        assert batch.iterations == single.iterations


@pytest.mark.parametrize("factor, accepted", [(0.97, True), (1.03, False)])
def test_the_start_rule_counts_the_poses_own_uncertainty(factor, accepted):
    """A pose computed from three points is judged on the others, against σ_u² + σ_v² + tr(A Q₃ Aᵀ): Q₃ and A
    taken here by finite differences of the projection (an independent computation), the check points moved
    by ``factor`` × that expected size."""
    from adjust.models.rotation import exp_rotation

    rng = np.random.default_rng(12)
    rotation = attitude_rotation("heading-pitch-roll", np.radians([-40.0, 3.0, 1.0]))
    centre = np.array([50.0, -20.0, 15.0])
    points = centre + (rng.uniform(300, 1500, (9, 1)) * (np.column_stack([rng.uniform(-0.5, 0.5, (9, 2)),
                                                                          -np.ones(9)]) @ rotation.T))

    def project(p):                                 # p = (S, θ): (u, v) of every point
        r = rotation @ exp_rotation(p[3:])
        q = (points - p[:3]) @ r
        return np.column_stack([WIDTH / 2 - C * q[:, 0] / q[:, 2], HEIGHT / 2 - C * q[:, 1] / q[:, 2]])

    p0, h = np.r_[centre, 0.0, 0.0, 0.0], np.r_[1e-4, 1e-4, 1e-4, 1e-8, 1e-8, 1e-8]
    a = np.stack([(project(p0 + h[k] * np.eye(6)[k]) - project(p0 - h[k] * np.eye(6)[k])) / (2 * h[k])
                  for k in range(6)], axis=-1)                                            # (9, 2, 6)
    triple = np.array([0, 4, 7])
    q3 = np.linalg.inv(sum(a[j].T @ a[j] for j in triple))                                # σ_uv = 1 px
    others = np.setdiff1d(np.arange(9), triple)
    expected = np.sqrt(np.median([2.0 + np.trace(a[i] @ q3 @ a[i].T) for i in others]))
    uv = project(p0)
    angle = rng.uniform(0, 2 * np.pi, 9)
    uv[others] += factor * expected * np.column_stack([np.cos(angle), np.sin(angle)])[others]
    ok, rms = frame.pose_accepted(rotation[None, None], centre[None, None], uv[None], np.ones((1, 9, 2)),
                                  points[None], np.zeros((1, 9, 3, 3)), np.array([[C, WIDTH / 2, HEIGHT / 2]]),
                                  0.0, np.tile(np.eye(2), (1, 9, 1, 1)), triple[None, None])
    assert bool(ok[0, 0]) is accepted
    assert rms[0, 0] == pytest.approx(np.sqrt(np.mean(np.sum((uv - project(p0)) ** 2, axis=1))), rel=1e-9)
