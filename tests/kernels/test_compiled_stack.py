"""The compiled stack (adjust.kernels.compiled) against the numpy stack and its own small parts.

Both stacks implement the same equations with the same stopping rule
(adjust.engine.termination, whose thresholds lie far above the rounding), so
they stop at the same iteration by the same rule and differ only by rounding.
Tolerances: the estimates to 1e-9 relative; the covariances and redundancy
numbers to 1e-9 relative (cond ≲ 1e6 of the reduced normal matrix × ε ≈
1e-10).  Residuals, χ² and the condition number follow from the estimates;
their tolerances are given where they are checked.
"""

import numpy as np
import pytest

import adjust
from adjust.kernels import compiled
from adjust.kernels import gauss_newton as reference
from adjust.location.stack import pack_stack
from adjust.kernels.initial import initial_values
from adjust.location.initial import initial_camera, initial_station
from helpers import ONE_PHOTO_SCENES, one_photo_problem, port_copies

RTOL = 1e-9


SCENES = {**ONE_PHOTO_SCENES, "five": dict(n=5), "twelve": dict(n=12, fixed=(3,))}


def _both(problems, camera, **options):
    stacks = {engine: pack_stack(problems, camera, engine)[0] for engine in ("numpy", "compiled")}
    return stacks, reference.solve_stack(stacks["numpy"], **options), compiled.solve_stack(stacks["compiled"], **options)


def _scaled(a, b, atol_floor=0.0):
    scale = max(float(np.max(np.abs(b))), atol_floor)
    np.testing.assert_allclose(a, b, rtol=0, atol=RTOL * scale)


@pytest.mark.parametrize("name", sorted(SCENES))
def test_compiled_stack_equals_the_numpy_stack(name):
    options = SCENES[name]
    problems = [one_photo_problem(seed=seed, **options) for seed in range(6)]
    stacks, numpy_solution, compiled_solution = _both(problems, options.get("camera", "projective"))
    _compare(stacks, numpy_solution, compiled_solution)


def test_a_stack_mixing_diagonal_and_full_image_covariances_equals_the_numpy_stack():
    """The kernel reuses its scratch arrays from problem to problem: a full Σ_u after a diagonal one and back."""
    problems = [one_photo_problem(7, seed, correlated=seed % 2 == 1, fixed=(seed % 7,)) for seed in range(8)]
    _compare(*_both(problems, "projective"))


@pytest.mark.parametrize("xtol", [1e-6, 1e-3])
def test_a_coarse_xtol_gives_the_covariances_at_the_final_estimates(xtol):
    """The statistics reuse the last linearisation only after a step below FLAT_STEP σ; a coarser stop
    linearises again at the final estimates, as the numpy stack (and the single path) do."""
    problems = [one_photo_problem(8, seed) for seed in range(10)]
    _compare(*_both(problems, "projective", xtol=xtol))


def test_compiled_stack_equals_the_numpy_stack_on_perturbed_copies_of_example_1(repo_root):
    stacks, numpy_solution, compiled_solution = _both(port_copies(repo_root, 300, seed=2), "projective")
    _compare(stacks, numpy_solution, compiled_solution)


def _compare(stacks, a, b):
    np.testing.assert_allclose(stacks["compiled"].station, stacks["numpy"].station, rtol=RTOL)
    np.testing.assert_allclose(stacks["compiled"].interior, stacks["numpy"].interior, rtol=RTOL)
    assert not a.failed.any() and not b.failed.any()
    np.testing.assert_array_equal(b.status, a.status)
    np.testing.assert_array_equal(b.iterations, a.iterations)
    np.testing.assert_allclose(b.station, a.station, rtol=RTOL)
    for field in ("core_covariance", "landmark_covariance"):
        for row in range(len(a.station)):
            _scaled(getattr(b, field)[row], getattr(a, field)[row])
    # χ² is stationary at the minimum: estimates 1e-6 σ apart change it by ~1e-12 of r; plus the cost's
    # rounding, ~1e-13 relative
    np.testing.assert_allclose(b.chi2, a.chi2, rtol=1e-10, atol=1e-12)
    np.testing.assert_allclose(b.u_redundancy, a.u_redundancy, rtol=0, atol=RTOL)
    np.testing.assert_allclose(b.landmark_redundancy, a.landmark_redundancy, rtol=0, atol=RTOL)
    u_sigma = np.sqrt(np.einsum("bii->bi", stacks["numpy"].u_covariance))
    # v = f(x̂) − u moves by (the estimates' difference, ≤ 1e-6 σ) × (∂f/∂x in σ_u per σ, ≲ 1)
    assert np.all(np.abs(b.u_residuals - a.u_residuals) <= 1e-6 * u_sigma)
    # κ₁ of the same matrix at estimates ≤ 1e-6 σ apart (relative change of N ≲ 1e-6 σ/ρ ≪ 1e-9), rounded
    np.testing.assert_allclose(b.condition, a.condition, rtol=1e-9)


def _arrays(problems, camera):
    stack = pack_stack(problems, camera, "numpy")[0]
    calibrated = camera == "calibrated"
    return ((stack.u, stack.u_covariance, stack.landmarks, stack.landmark_covariance, None)
            + ((stack.interior[:, 0], stack.interior[:, 1]) if calibrated else (None, None)))


def test_where_the_first_five_landmarks_give_the_start_both_stacks_start_alike(repo_root):
    problems = port_copies(repo_root, 400, seed=2)
    arrays = _arrays(problems, "projective")
    degenerate = [a.copy() if a is not None else None for a in arrays]
    degenerate[0][:5, 1] = degenerate[0][:5, 0]            # u_A = u_B: no cross-ratio
    for given in (arrays, degenerate):
        expected, got = initial_values(*given), compiled.initial_values(*given)
        first = expected[3]                                 # the numpy stack tries the first five only
        assert first[5:].all()          # r = 0: the closed form is exact, its reprojection error 0 ≤ noise
        np.testing.assert_allclose(got[0][first], expected[0][first], rtol=RTOL)
        np.testing.assert_allclose(got[2][first], expected[2][first], rtol=RTOL)
        np.testing.assert_allclose(got[1][first], expected[1][first], rtol=0, atol=1e-12)
        assert got[3][first].all()
    assert not compiled.initial_values(*degenerate)[3][:5].any()   # not accepted: the Python search takes them


@pytest.mark.parametrize("camera, n", [("projective", 8), ("projective", 12), ("calibrated", 7), ("calibrated", 5),
                                       ("calibrated", 4)])
def test_compiled_initial_values_follow_the_single_paths_search(camera, n):
    """The whole search: over five-subsets (n = 12: the seeded sample of 300 of the 792), and for a calibrated
    photo on to the three-ray resections of the three-subsets (n = 4: those alone); the start and its source
    are the single path's.  Blunders of 150 units (100 σ) in the first landmarks, so that the first subsets fail
    the start rule — in every five-subset of a calibrated photo (three of seven, two of five), which goes on to
    its three-ray resections."""
    blunders = dict(zip(range(3 if (camera, n) == ("calibrated", 7) else 2 if n > 4 else 1), (150.0, -150.0, 150.0)))
    problems = [one_photo_problem(n, seed, camera=camera, blunders=blunders) for seed in range(12)]
    station, kappa, interior, accepted, three_ray = compiled.initial_values(*_arrays(problems, camera))
    numpy_accepted = initial_values(*_arrays(problems, camera))[3]
    assert accepted.all() and accepted.sum() > numpy_accepted.sum()
    assert three_ray.any() == (camera == "calibrated")
    for row, problem in enumerate(problems):
        xy, source = initial_station(problem, "S")
        assert source.startswith("three-ray resection" if three_ray[row] else "chasles"), source
        np.testing.assert_allclose(station[row], xy, rtol=RTOL)
        camera_start = initial_camera(problem.photos[0], _points(problem), xy)
        np.testing.assert_allclose([kappa[row], *interior[row]], camera_start, rtol=RTOL)


def test_two_landmarks_on_one_ray_leave_the_start_to_the_single_paths_search():
    """Equal u: the first labelling of a five-subset with both is degenerate, and chasles_station tries the
    others; the compiled search hands the row to Python rather than skip the subset."""
    from dataclasses import replace
    problem = one_photo_problem(6, 5)
    photo = problem.photos[0]
    station = np.array([120.0, -340.0])
    first, second = photo.landmarks[0], photo.landmarks[1]
    landmarks = dict(problem.landmarks)
    landmarks[second] = replace(landmarks[second], xy=station + 1.7 * (landmarks[first].xy - station))
    u = photo.u.copy()
    u[1] = u[0]                                        # L1 behind L0, on its ray
    problem = replace(problem, landmarks=landmarks, photos=(replace(photo, u=u),))
    accepted = compiled.initial_values(*_arrays([problem], "projective"))[3]
    assert not accepted[0]
    result = adjust.solve_many([problem])[0]
    single = adjust.solve(problem)
    xy, source = result.start
    np.testing.assert_allclose(xy, single.initial["S"]["xy"], rtol=RTOL)
    assert source == single.initial["S"]["source"]
    np.testing.assert_allclose(result.xy, single.stations["S"].xy, rtol=RTOL)


def _points(problem):
    return np.array([problem.landmarks[k].xy for k in problem.photos[0].landmarks])


def test_rows_it_cannot_solve_are_flagged_not_raised():
    problems = [one_photo_problem(7, seed) for seed in range(4)]
    stack = pack_stack(problems, "projective", "compiled")[0]
    stack.station[1] = stack.landmarks[1, 0]       # a start on a landmark: the Jacobian is infinite
    stack.station[2] = np.nan                      # no start at all
    solved = compiled.solve_stack(stack)
    assert solved.failed.tolist() == [False, True, True, False]
    truncated = compiled.solve_stack(pack_stack(problems, "projective", "compiled")[0], max_iterations=1)
    assert truncated.failed.all()                  # r > 0 from a closed-form start: one step does not converge
    assert (truncated.status == 0).all()


def test_spd_inverse_equals_lapack_and_gives_nan_when_not_positive_definite():
    rng = np.random.default_rng(4)
    for k in (1, 2, 3, 5, 9):
        a = rng.normal(size=(k, k))
        matrix = a @ a.T + 0.1 * np.eye(k)
        out = np.empty((k, k))
        compiled.spd_inverse_into(matrix, k, np.zeros((k, k)), np.zeros((k, k)), out)
        expected = np.linalg.inv(matrix)
        np.testing.assert_allclose(out, expected, rtol=0, atol=1e-10 * np.max(np.abs(expected)))
    out = np.empty((3, 3))
    compiled.spd_inverse_into(np.diag([1.0, -1.0, 1.0]), 3, np.zeros((3, 3)), np.zeros((3, 3)), out)
    assert np.isnan(out[1:, 1:]).all()


@pytest.mark.parametrize("values", [[3.0], [2.0, 1.0], [5.0, -1.0, 4.0, 4.0, 0.5], [1.0, 2.0, 3.0, 9.0],
                                    [1.0, np.nan, 2.0], [np.inf, 1.0, 2.0]])
def test_median_equals_numpys(values):
    values = np.array(values)
    got = compiled._median(values, len(values), np.empty(len(values)))
    np.testing.assert_array_equal(got, np.median(values))


def test_threads_give_the_same_results_bit_for_bit(repo_root):
    problems = port_copies(repo_root, 50, seed=2) + [one_photo_problem(8, seed) for seed in range(7)]
    one, two = adjust.solve_many(problems), adjust.solve_many(problems, threads=3)
    for a, b in zip(one, two):
        assert a.to_dict() == b.to_dict()
    with pytest.raises(adjust.ProblemError, match="threads apply to the compiled engine"):
        adjust.solve_many(problems, engine="numpy", threads=2)
    for bad in (0, True, 1.5):
        with pytest.raises(adjust.ProblemError, match="threads must be a positive integer"):
            adjust.solve_many(problems, threads=bad)
    assert adjust.solve_many(problems[:3], threads=np.int64(2))[0].to_dict() == one[0].to_dict()


def test_importing_adjust_and_a_single_solve_do_not_load_numba(repo_root, tmp_path):
    """numba (≈0.3 s to import, more to load the kernels) is loaded by the batch and the Schur path only."""
    import subprocess
    import sys
    code = ("import sys, adjust; adjust.solve(adjust.load(sys.argv[1])); "
            "print('numba' in sys.modules)")
    # run outside the checkout, so that the installed package is imported (not the source tree's adjust/)
    out = subprocess.run([sys.executable, "-c", code, str(repo_root / "examples" / "barcelona_port.toml")],
                         capture_output=True, text=True, check=True, cwd=tmp_path)
    assert out.stdout.strip() == "False"
