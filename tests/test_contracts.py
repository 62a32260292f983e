"""Contracts the documentation states in prose, as tests: each of these once survived a small wrong change to
the code (a mutation sample of issue 25: Q_vv without /σ0², the global test's degrees of freedom after a robust
rejection, the singularity threshold, the batch's condition margin, the compiled median's non-finite filter,
the refusal of an unwritable folder), and each test below fails under that change.
"""

from __future__ import annotations

import os

import numpy as np
import pytest

import adjust
from adjust import Adjustment, Model, ObservationGroup, ParameterBlock
from adjust.engine.linalg import CONDITION_LIMIT
from adjust.errors import SingularConfigurationError
from adjust.kernels.acceptance import finite_median
from adjust.kernels.gauss_newton import BATCH_CONDITION_LIMIT
from helpers import image_coordinates, need, problem_dict


class Linear(Model):
    """f(x) = A x."""

    def __init__(self, design):
        self.design = np.asarray(design, dtype=float)

    def predict(self, x):
        return self.design @ x

    def jacobian(self, x):
        return [self.design]


def _line_fit(sigma0, correlated):
    """A straight line through 12 points with a correlated or a diagonal Σ_ll, adjusted with σ0 = ``sigma0``."""
    rng = np.random.default_rng(3)
    t = np.linspace(0.0, 10.0, 12)
    design = np.column_stack([np.ones_like(t), t])
    if correlated:
        root = rng.normal(size=(12, 12))
        covariance = root @ root.T / 12 + 0.5 * np.eye(12)
    else:
        covariance = np.diag(np.linspace(0.05, 0.4, 12) ** 2)
    values = design @ [1.0, 0.3] + np.linalg.cholesky(covariance) @ rng.normal(size=12)
    group = ObservationGroup("line", Linear(design), ("ab",), values, covariance, tuple(map(str, range(12))))
    result = Adjustment([ParameterBlock("ab", np.zeros(2), ("a", "b"))], [group], sigma0=sigma0).solve()
    return result, design, covariance


@pytest.mark.parametrize("correlated", [True, False], ids=["correlated", "diagonal"])
def test_the_residual_cofactor_is_q_vv_in_units_of_sigma0_squared(correlated):
    """Q_vv = Q_ll − A Q_xx Aᵀ with Q_ll = Σ_ll/σ0² (Niemeier 2008, §4.3): for σ0 = 2.5 it is the σ0 = 1 matrix
    over σ0²; the redundancy numbers r_i = (Q_vv P)_ii do not depend on σ0."""
    result, design, covariance = _line_fit(2.5, correlated)
    exact = (covariance - design @ np.linalg.inv(design.T @ np.linalg.solve(covariance, design)) @ design.T) / 2.5 ** 2
    np.testing.assert_allclose(result.residual_cofactor("line"), exact, rtol=1e-9, atol=1e-12 * np.abs(exact).max())
    np.testing.assert_allclose(result.residual_cofactor_diagonal("line"), np.diag(exact), rtol=1e-9)
    unit, _, _ = _line_fit(1.0, correlated)
    np.testing.assert_allclose(result.redundancy_numbers("line"), unit.redundancy_numbers("line"), rtol=1e-10)
    np.testing.assert_allclose(result.cofactor, unit.cofactor / 2.5 ** 2, rtol=1e-10)


def _photo_with_blunder():
    rng = np.random.default_rng(7)
    station = np.array([100.0, 50.0])
    angles = np.radians(60 + np.linspace(-60, 60, 14))
    landmarks = station + np.column_stack([np.cos(angles), np.sin(angles)]) * rng.uniform(400, 3000, (14, 1))
    u = image_coordinates(station, landmarks, np.radians(60), 1500.0, 500.0) + rng.normal(size=14)
    u[5] += 30.0
    photo = {"id": "p", "station": "s", "sigma": 1.0, "u": {f"L{i}": float(v) for i, v in enumerate(u)}}
    return adjust.from_dict(problem_dict(landmarks + 0.5 * rng.normal(size=landmarks.shape), [photo], 0.5))


def test_the_global_test_after_a_robust_rejection_counts_only_the_kept_redundancy():
    """An observation with weight 0 no longer counts in r (stats.diagnostics: r − rejected degrees of freedom)."""
    solution = adjust.solve(_photo_with_blunder(), robust="tukey")
    rejected = solution.robust["rejected"]
    test = solution.global_test
    assert rejected >= 1 and test.dof == solution.redundancy - rejected
    omega = solution.adjustment.weighted_sum_of_squares
    assert test.statistic == pytest.approx(omega / test.dof / solution.sigma0_prior ** 2, rel=1e-12)


def _two_parameters(condition):
    """Two unknowns observed twice (r = 0) whose equilibrated normal matrix is [[1, ρ], [ρ, 1]], of 1-norm
    condition (1 + ρ)/(1 − ρ) = ``condition``; the design's columns have norm 1 (already equilibrated)."""
    rho = (condition - 1.0) / (condition + 1.0)
    design = np.array([[1.0, rho], [0.0, np.sqrt(1.0 - rho * rho)]])
    group = ObservationGroup("obs", Linear(design), ("x",), design @ [1.0, 2.0], np.array([1.0, 1.0]), ("a", "b"))
    return Adjustment([ParameterBlock("x", np.zeros(2), ("p", "q"))], [group])


def test_the_singularity_threshold_is_the_condition_limit():
    """κ(N) of the equilibrated normal matrix up to CONDITION_LIMIT = 1e12 solves; beyond, singular (a factor 3
    either side: the 1-norm estimate of a 2 × 2 matrix is exact)."""
    assert CONDITION_LIMIT == 1e12
    solved = _two_parameters(CONDITION_LIMIT / 3).solve()
    np.testing.assert_allclose(solved.value("x"), [1.0, 2.0], rtol=1e-3)     # ε·κ ≈ 1e-4: digits left
    with pytest.raises(SingularConfigurationError):
        _two_parameters(CONDITION_LIMIT * 3).solve()


def _near_circle(epsilon):
    """Five landmarks on a circle through the station — the projective photo's singular case (the article,
    §5) — pushed off it by ±epsilon of the radius: κ of the stack's reduced normal matrix grows as 1/ε²."""
    angles = np.radians([-60, -30, 0, 30, 60]) + np.pi / 2
    radii = 1000.0 * (1 + epsilon * np.array([1, -1, 1, -1, 1]))
    landmarks = np.array([0.0, 1000.0]) + radii[:, None] * np.column_stack([np.cos(angles), np.sin(angles)])
    u = image_coordinates(np.zeros(2), landmarks, np.radians(90), 1000.0, 0.0)
    photo = {"id": "p", "station": "s", "sigma": 0.5, "u": {f"L{i}": float(v) for i, v in enumerate(u)}}
    return adjust.from_dict(problem_dict(landmarks, [photo], sigma_map=0.01, stations=[{"id": "s", "xy0": [1, 2]}]))


@pytest.mark.parametrize("engine", ["numpy", "compiled"])
def test_the_batch_hands_borderline_conditions_to_the_single_path(engine):
    """The stacked kernels accept κ below BATCH_CONDITION_LIMIT = CONDITION_LIMIT/1e4 and flag the rest for the
    single path (kernels/gauss_newton.py), whose answer the batch then returns. ε = 1e-3 gives κ ≈ 3.5e7 (kept),
    3.2e-4 and 1e-4 give 3.1e8 and 2.6e9 (handed over): a margin a factor of 10 off in either direction moves
    one of them. The numpy engine once crashed (an empty reshape) on a problem flagged in its first step."""
    from adjust.kernels import gauss_newton as numpy_stack
    from adjust.location.stack import pack_stack
    if engine == "compiled":
        need("numba")
    assert BATCH_CONDITION_LIMIT == CONDITION_LIMIT / 1e4
    kernels = numpy_stack if engine == "numpy" else __import__("adjust.kernels.compiled", fromlist=["x"])
    for epsilon, handed_over in ((1e-3, False), (3.2e-4, True), (1e-4, True)):
        problem = _near_circle(epsilon)
        solved = kernels.solve_stack(pack_stack([problem], "projective", engine)[0])
        assert (solved.condition[0] < BATCH_CONDITION_LIMIT) != handed_over
        assert bool(solved.failed[0]) == handed_over
        (result,) = adjust.solve_many([problem], engine=engine)
        assert result.solved_by == ("single" if handed_over else "batch")
        np.testing.assert_allclose(result.xy, adjust.solve(problem).stations["s"].xy, atol=1e-6)


def test_the_compiled_median_takes_only_the_finite_values():
    """kernels.compiled.finite_median_of against its home, acceptance.finite_median: NaN and ±inf are left out."""
    compiled = need("adjust.kernels.compiled")
    rows = [[3.0, np.nan, 1.0, 2.0], [np.inf, 5.0, -np.inf, 1.0], [np.nan, np.nan, np.nan, np.nan],
            [7.0, 1.0, np.inf, 4.0], [2.0, 2.0, 9.0, -1.0]]
    for row in rows:
        values = np.array(row)
        ours = compiled.finite_median_of(values.copy(), len(values), np.empty(len(values)))
        home = finite_median(values[None, :])[0]
        assert (np.isnan(ours) and np.isnan(home)) or ours == home, row


def test_an_unwritable_output_folder_is_refused_before_any_work(repo_root, tmp_path, monkeypatch, capsys):
    """check_output refuses a folder it may not write, naming it, before solving (exit 2, nothing written).

    The folder is made read-only (0o555); root may write anywhere (the tests run as root on CI, where a
    process of another user cannot reach the checkout), so there the operating system's answer for any other
    user is given through ``os.access``, the call the check makes."""
    from adjust.cli import main
    from adjust.output import files
    folder = tmp_path / "locked"
    folder.mkdir()
    folder.chmod(0o555)
    if os.geteuid() == 0:
        real = os.access
        monkeypatch.setattr(files.os, "access", lambda path, mode, **kw: (
            not mode & os.W_OK if os.path.samefile(path, folder) else real(path, mode, **kw)))
    try:
        status = main(["solve", str(repo_root / "examples/barcelona_port.toml"), "--json", str(folder / "out.json")])
        captured = capsys.readouterr()
    finally:
        folder.chmod(0o755)
    assert status == 2
    assert captured.err == (f"adjust: error: {folder / 'out.json'}: cannot write output (--json: folder {folder} "
                            f"is not writable)\n")
    assert captured.out == "" and list(folder.iterdir()) == []      # refused before the solve: no report either


def test_one_singularity_rule_with_a_named_margin():
    """well_conditioned is the rule of the dense, Schur and sparse paths (margin 1) and of the stacks (margin
    BATCH_MARGIN, whose limit the compiled kernels compare with): κ strictly below the limit, NaN never."""
    import numpy as np

    from adjust.engine.linalg import CONDITION_LIMIT, well_conditioned
    from adjust.kernels.gauss_newton import BATCH_CONDITION_LIMIT, BATCH_MARGIN

    assert BATCH_CONDITION_LIMIT == CONDITION_LIMIT / BATCH_MARGIN
    kappa = np.array([1.0, 0.99 * CONDITION_LIMIT, 1.01 * CONDITION_LIMIT, np.inf, np.nan])
    np.testing.assert_array_equal(well_conditioned(1.0 / kappa), [True, True, False, False, False])
    kappa = np.array([0.99, 1.01]) * BATCH_CONDITION_LIMIT
    np.testing.assert_array_equal(well_conditioned(1.0 / kappa, BATCH_MARGIN), [True, False])
