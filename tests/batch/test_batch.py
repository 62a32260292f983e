"""solve_many: the batched results equal the single-problem results.

Tolerances (the issue's): the station to 1e-9 relative, covariances to 1e-7
relative.  Both paths stop by one rule at the same iteration (a step below
xtol = 1e-10 standard deviations, or below 1e-8 σ with the cost unchanged to
1e-10 of it), so their estimates differ by rounding, ≲ 1e-10 σ (σ ≤ 100 m
against coordinates of 10³ m: ≪ 1e-9 relative); the covariances are smooth functions
of the estimates (relative change ~ 1e-10 σ / distance) and of the rounding of
the normal equations (condition ≲ 1e6 × ε ≈ 1e-10), so 1e-7 leaves a margin of
100 or more.  Residuals, differences of nearly equal numbers, are compared to
1e-7 of their σ.
"""

import numpy as np
import pytest

import adjust
from adjust.engine.termination import COST_AT_FLOOR, MESSAGES, STEP_BELOW_XTOL
from adjust.batch.many import SingleResult, StackedResult, noisy_copies
from adjust.location.stack import prepare_stack
from adjust.kernels.gauss_newton import solve_stack
from helpers import ONE_PHOTO_SCENES, documents_close, one_photo_problem, port_copies

STATION_RTOL = 1e-9
COVARIANCE_RTOL = 1e-7


_scene = one_photo_problem


def _check_equal(result, solution):
    station = solution.stations[result.station_id]
    np.testing.assert_allclose(result.xy, station.xy, rtol=STATION_RTOL)
    np.testing.assert_allclose(result.covariance, station.covariance, rtol=0,
                               atol=COVARIANCE_RTOL * np.max(np.abs(station.covariance)))
    if station.covariance_posterior is None:
        assert result.covariance_posterior is None and result.sigma0_post is None
    else:
        np.testing.assert_allclose(result.covariance_posterior, station.covariance_posterior, rtol=0,
                                   atol=COVARIANCE_RTOL * np.max(np.abs(station.covariance_posterior)))
        assert result.sigma0_post == pytest.approx(solution.sigma0_post, rel=COVARIANCE_RTOL)
    assert result.redundancy == solution.redundancy
    assert result.converged and solution.converged
    # both paths stop by one rule (adjust.engine.termination) whose thresholds lie far above their
    # rounding: the step against 1e-10 σ (rounding floor ~1e-13 σ), the cost change against 1e-10 of the
    # cost (rounding ~1e-14 relative for a sum of 10–30 squares), so they stop at the same iteration
    assert result.iterations == solution.iterations
    if solution.redundancy > 0:
        assert result.message == solution.message
    else:
        # r = 0: the cost at the solution is rounding noise (~1e-25), so whether the last full step is taken
        # ("below xtol") or refused ("at its numerical floor") is decided by its last bits, which the two
        # paths sum in different orders; both have converged at the same iteration
        assert {result.message, solution.message} <= {MESSAGES[STEP_BELOW_XTOL], MESSAGES[COST_AT_FLOOR]}
    full = solution.to_dict()
    sigmas = np.array([row.sigma for row in solution.observations])
    np.testing.assert_allclose(result.residuals, [row.residual for row in solution.observations],
                               rtol=0, atol=COVARIANCE_RTOL * float(np.min(sigmas)))
    np.testing.assert_allclose(result.redundancy_numbers, [row.redundancy_number for row in solution.observations],
                               rtol=0, atol=COVARIANCE_RTOL)
    mine = result.to_dict()
    for row in full["observations"]:          # the tests of adjust.stats.diagnostics are not carried
        for key in [k for k in row if k not in mine["observations"][0]]:
            del row[key]
    for entry in full["landmarks"].values():
        entry.pop("tests", None)
    # made_by names the path that ran (the stacked kernels, the single path's backend): compared apart
    assert mine["made_by"]["program"] == full["made_by"]["program"]
    assert mine["made_by"]["backend"] in ("gauss-newton", "stacked gauss-newton (compiled kernels)",
                                          "stacked gauss-newton (numpy kernels)")
    shared = [key for key in mine if not (key == "message" and solution.redundancy == 0) and key != "made_by"]
    documents_close({key: mine[key] for key in shared}, {key: full[key] for key in shared})


def test_noisy_copies_scatter_as_the_stated_covariances(repo_root):
    """2000 copies: sample means within 4 standard errors of the given values (a 1-in-15000 event)."""
    base = adjust.load(repo_root / "examples" / "barcelona_port.toml")
    copies = noisy_copies(base, 2000, seed=3)
    u = np.array([p.photos[0].u for p in copies])
    xy = np.array([p.landmarks["A"].xy for p in copies])
    assert np.all(np.abs(u.mean(axis=0) - base.photos[0].u) < 4 * 2.0 / np.sqrt(2000))
    assert np.all(np.abs(xy.mean(axis=0) - base.landmarks["A"].xy) < 4 * 3.0 / np.sqrt(2000))
    # sample variances of 2000 normals: relative standard error √(2/1999) ≈ 3.2 %, 4 of them 13 %
    np.testing.assert_allclose(u.var(axis=0, ddof=1), 4.0, rtol=0.13)


def test_perturbed_copies_of_example_1_equal_the_single_path(repo_root):
    problems = port_copies(repo_root, 8, seed=1)
    results = adjust.solve_many(problems)
    assert [r.solved_by for r in results] == ["batch"] * 8
    for result, problem in zip(results, problems):
        _check_equal(result, adjust.solve(problem))


@pytest.mark.parametrize("name", list(ONE_PHOTO_SCENES))
@pytest.mark.parametrize("engine", ["compiled", "numpy"])
def test_redundant_problems_equal_the_single_path(name, engine):
    problems = [_scene(seed=seed, **ONE_PHOTO_SCENES[name]) for seed in range(3)]
    for result, problem in zip(adjust.solve_many(problems, engine=engine), problems):
        assert result.solved_by == "batch"
        assert result.redundancy > 0
        _check_equal(result, adjust.solve(problem))


def test_a_calibrated_photo_of_four_landmarks_starts_from_the_single_paths_resection():
    problems = [_scene(4, seed, camera="calibrated") for seed in range(2)]
    for result, problem in zip(adjust.solve_many(problems), problems):
        assert result.solved_by == "batch"
        assert result.to_dict()["initial"]["stations"]["S"]["source"].startswith("three-ray resection")
        _check_equal(result, adjust.solve(problem))


def test_odd_shapes_take_the_single_path_and_the_order_is_kept(repo_root):
    two_photos = adjust.load(repo_root / "examples" / "two_photos_one_station.toml")
    problems = [_scene(6, 0), two_photos, _scene(7, 1), _scene(6, 2)]
    results = adjust.solve_many(problems)
    assert [r.solved_by for r in results] == ["batch", "single", "batch", "batch"]
    single = adjust.solve(two_photos)
    sid = next(iter(single.stations))
    np.testing.assert_array_equal(results[1].xy, single.stations[sid].xy)
    for i in (0, 2, 3):
        _check_equal(results[i], adjust.solve(problems[i]))


def test_an_undetermined_problem_raises_with_its_index_or_is_returned():
    landmarks = [[float(x), 1000.0 + 0.5 * x] for x in (-900, -400, 100, 700, 1500)]   # all on one line
    data = {"landmarks": [{"id": f"L{i}", "xy": xy, "sigma": 1.0} for i, xy in enumerate(landmarks)],
            "photos": [{"id": "p", "station": "S", "sigma": 1.0,
                        "u": {f"L{i}": float(v) for i, v in enumerate((-300, -120, 10, 150, 320))}}],
            "stations": [{"id": "S", "xy0": [0.0, 0.0]}]}
    bad = adjust.from_dict(data, source="aligned")
    good = _scene(6, 0)
    with pytest.raises(adjust.SolveError, match=r"problem 1 \(aligned\)"):
        adjust.solve_many([good, bad])
    results = adjust.solve_many([good, bad], errors="return")
    assert results[0].solved_by == "batch"
    assert isinstance(results[1], adjust.SolveError)


def test_the_arrays_api_flags_what_it_cannot_solve():
    """prepare_stack + solve_stack: a start on a landmark is a failed row, not an exception."""
    problem = _scene(5, 3)        # r = 0: the closed form fits exactly, the start is accepted
    photo = problem.photos[0]
    u = np.array([photo.u, photo.u])
    landmarks = np.array([[problem.landmarks[k].xy for k in photo.landmarks]] * 2)
    covariance = np.array([[problem.landmarks[k].covariance for k in photo.landmarks]] * 2)
    xy0 = np.array([[np.nan, np.nan], landmarks[1, 0]])
    stack, accepted = prepare_stack(u, np.array([photo.covariance] * 2), landmarks, covariance, xy0)
    assert accepted.tolist() == [True, True]
    solved = solve_stack(stack)
    assert solved.failed.tolist() == [False, True]
    np.testing.assert_allclose(solved.station[0], adjust.solve(problem).stations["S"].xy, rtol=STATION_RTOL)


def test_options_the_batch_does_not_take_are_refused():
    with pytest.raises(adjust.ProblemError, match="robust"):
        adjust.solve_many([_scene(6, 0)], robust="huber")
    with pytest.raises(adjust.ProblemError, match="engine must be one of compiled, numpy"):
        adjust.solve_many([_scene(6, 0)], engine="gpu")


def test_joint_landmark_covariances_take_the_single_path_and_keep_their_cross_covariances(repo_root):
    """The stack holds one 2 × 2 covariance per landmark: a [[landmark_covariance]] problem is solved singly."""
    data = adjust.problem.file.tomllib.loads((repo_root / "examples/barcelona_port.toml").read_text())
    ids = [entry.pop("sigma") and entry["id"] for entry in data["landmarks"]]
    cov = 4.0 * np.kron(np.ones((5, 5)), np.eye(2)) + np.eye(10)     # a common shift σ 2 m + own σ 1 m
    data["landmark_covariance"] = [{"ids": ids, "cov": cov.tolist()}]
    problem = adjust.from_dict(data, source="correlated")
    result = adjust.solve_many([problem])[0]
    assert result.solved_by == "single"
    assert np.allclose(result.covariance, adjust.solve(problem).stations["mirador"].covariance, rtol=1e-12)


@pytest.mark.parametrize("engine", ["compiled", "numpy"])
def test_coordinates_of_millions_of_metres_with_millimetre_maps_stay_in_the_batch(engine):
    """UTM-sized coordinates (4.6e6 m) and landmarks to 0.4 mm: 4ε|x|/σ ≈ 1e-5 σ, above xtol. The stacks stop
    by the single path's float-spacing floor, as it does, instead of running out of iterations."""
    from dataclasses import replace

    def shifted(problem):
        landmarks = {k: replace(v, xy=v.xy + 4.6e6, covariance=None if v.fixed else v.covariance * 1e-8)
                     for k, v in problem.landmarks.items()}
        return replace(problem, landmarks=landmarks)

    problems = [shifted(_scene(8, seed, fixed=(3,))) for seed in range(6)]
    for result, problem in zip(adjust.solve_many(problems, engine=engine), problems):
        assert result.solved_by == "batch"
        _check_equal(result, adjust.solve(problem))


def test_both_roles_are_batch_results_with_one_interface(repo_root):
    two_photos = adjust.load(repo_root / "examples" / "two_photos_one_station.toml")
    stacked, single = adjust.solve_many([_scene(6, 0), two_photos])
    assert isinstance(stacked, StackedResult) and isinstance(single, SingleResult)
    names = ("station_id", "xy", "covariance", "covariance_posterior", "redundancy", "variance_factor",
             "sigma0_prior", "sigma0_post", "residuals", "redundancy_numbers", "converged", "iterations",
             "message", "start", "solved_by", "stations", "landmark_estimates", "observations")
    for result in (stacked, single):
        assert isinstance(result, adjust.BatchResult)
        for name in names:
            getattr(result, name)
        assert result.station().id == result.station_id
        assert set(result.to_dict()) <= set(adjust.solve(result.problem).to_dict())
        np.testing.assert_array_equal([o.residual for o in result.observations], result.residuals)
        np.testing.assert_array_equal([o.redundancy_number for o in result.observations], result.redundancy_numbers)
    assert isinstance(adjust.BatchResult.from_solution(adjust.solve(two_photos)), SingleResult)
    with pytest.raises(TypeError):
        adjust.BatchResult()


def test_a_stacked_result_is_converged_only_by_the_kernels_status():
    """``converged`` reads the status code of the row (0: not converged), not a constant."""
    from types import SimpleNamespace
    problem = _scene(6, 0)
    store = SimpleNamespace(solved=SimpleNamespace(status=np.array([1, 0, 2, 3])))
    assert [StackedResult(problem, store, row).converged for row in range(4)] == [True, False, True, True]
    result = adjust.solve_many([problem])[0]
    assert result.to_dict()["converged"] is result.converged is True


#: The examples of the stack's shape (one horizontal photo, no survey), and two of other shapes.
EXAMPLES = ["aneto_aligned.toml", "barcelona_eixample.toml", "barcelona_eixample_4units.toml", "barcelona_port.toml",
            "barcelona_port_lonlat.toml", "barcelona_port_utm.toml", "design_candidates.toml",
            "barcelona_port_correlated_map.toml", "two_photos_one_station.toml"]


@pytest.mark.parametrize("example", EXAMPLES)
def test_the_stacked_json_equals_the_single_paths_for_the_examples(repo_root, example):
    """The JSON of a stacked result, built from its arrays, against the single path's, key by key;
    a result of the single path carries the Solution's own entries."""
    problem = adjust.load(repo_root / "examples" / example)
    result = adjust.solve_many([problem])[0]
    single = adjust.solve(problem)
    if result.solved_by == "single":
        assert result.to_dict() == {k: v for k, v in single.to_dict().items() if k in result.to_dict()}
    else:
        _check_equal(result, single)
