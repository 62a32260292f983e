"""The engine on problems without photos, against numpy and scipy (issue 13, item 6).

The problems (tests/engine_problems.py): a straight line (numpy.polyfit and its covariance), parallel
lines with one slope and a levelling network (the normal equations solved by numpy), a circle
(nonlinear: scipy.optimize.least_squares, covariance (JᵀJ)⁻¹ σ̂0²), and a free distance network in the
inner-constraint datum (the pseudo-inverse N⁺).  Each linear problem is solved on the dense path and on
the Schur path with an eliminated block, with the same answer.  The Ceres backend runs the line and
the circle in tests/engine/test_backends_ceres.py (its child process).

Tolerances: the linear problems are solved in one Gauss-Newton step from a start far off, to the
rounding of a well-conditioned normal matrix (κ < 1e4: 1e-10 relative keeps a margin of 1e2 over
ε·κ); the circle's estimate stops within 1e-10 σ of the stationary point (the backend's step
criterion), so it agrees with scipy's to 1e-9 σ, and its covariance — a function of the estimate —
to 1e-8 relative.
"""

import numpy as np
import pytest

from adjust.stats.diagnostics import Diagnostics
from adjust.engine.datum import NetworkBlocks, solve_inner_constraints

from engine_problems import (BENCH_MARK, LEVELLING_LINES, LEVELLING_POINTS, NETWORK_POINTS, circle_adjustment,
                             circle_data, distance_network, levelling_adjustment, line_adjustment, line_data,
                             parallel_lines, scipy_circle_fit)

SOLVERS = ("dense", "schur")


def hat_diagonal(design, weights):
    """diag(P^½ A (AᵀPA)⁻¹ AᵀP^½) for a diagonal P: 1 − r_i."""
    root = np.sqrt(weights)[:, None] * design
    return np.einsum("ij,ji->i", root, np.linalg.solve(root.T @ root, root.T))


def all_redundancy_numbers(result):
    return np.concatenate([result.redundancy_numbers(g) for g in result.group_names])


# ------------------------------------------------------------------------------------------- linear

def test_straight_line_equals_polyfit_and_its_covariance():
    t, y, sigma = line_data()
    result = line_adjustment(t, y, sigma).solve()
    (b, a), unscaled = np.polyfit(t, y, 1, w=1 / sigma, cov="unscaled")   # (AᵀPA)⁻¹, P = diag(1/σ²)
    unscaled = unscaled[::-1, ::-1]                                       # polyfit orders (b, a)
    np.testing.assert_allclose(result.value("line"), [a, b], rtol=1e-10)
    np.testing.assert_allclose(result.covariance_prior, unscaled, rtol=1e-10)
    v = a + b * t - y
    variance_factor = np.sum((v / sigma) ** 2) / (t.size - 2)
    np.testing.assert_allclose(result.residuals("y"), v, rtol=0, atol=1e-10 * np.max(np.abs(y)))
    assert result.redundancy == t.size - 2
    assert result.variance_factor == pytest.approx(variance_factor, rel=1e-10)
    np.testing.assert_allclose(result.covariance_posterior, variance_factor * unscaled, rtol=1e-10)


def test_straight_line_redundancy_numbers_are_one_minus_the_hat_diagonal():
    t, y, sigma = line_data()
    result = line_adjustment(t, y, sigma).solve()
    numbers = result.redundancy_numbers("y")
    design = np.column_stack([np.ones_like(t), t])
    np.testing.assert_allclose(numbers, 1 - hat_diagonal(design, 1 / sigma ** 2), rtol=0, atol=1e-12)
    assert numbers.sum() == pytest.approx(result.redundancy, rel=1e-12)


@pytest.mark.parametrize("linear_solver", SOLVERS)
def test_parallel_lines_equal_the_normal_equations_on_both_paths(linear_solver):
    adjustment, design, observed, sigma = parallel_lines(linear_solver=linear_solver)
    result = adjustment.solve()
    weights = 1 / sigma ** 2
    normal = design.T @ (weights[:, None] * design)
    x = np.linalg.solve(normal, design.T @ (weights * observed))
    np.testing.assert_allclose(result.x, x, rtol=1e-10)
    np.testing.assert_allclose(result.covariance_prior, np.linalg.inv(normal), rtol=1e-10, atol=1e-14)
    if linear_solver == "schur":   # every intercept is seen by one line only: all of them are eliminated
        assert result.normal_equations.eliminated_blocks == [f"a{k}" for k in range(design.shape[1] - 1)]
    v = design @ x - observed
    assert result.variance_factor == pytest.approx(v @ (weights * v) / result.redundancy, rel=1e-10)
    np.testing.assert_allclose(all_redundancy_numbers(result), 1 - hat_diagonal(design, weights), atol=1e-12)


def levelling_normal_equations():
    """(A, l, P) of the levelling network by hand: unknowns B, C, D; the bench mark moved to l."""
    index = {p: i for i, p in enumerate(LEVELLING_POINTS)}
    design = np.zeros((len(LEVELLING_LINES), len(LEVELLING_POINTS)))
    observed = np.empty(len(LEVELLING_LINES))
    for row, (start, end, dh, _) in enumerate(LEVELLING_LINES):
        observed[row] = dh
        for point, sign in ((start, -1.0), (end, 1.0)):
            if point in index:
                design[row, index[point]] = sign
            else:
                observed[row] -= sign * BENCH_MARK
    weights = np.array([1 / (0.001 ** 2 * km) for *_, km in LEVELLING_LINES])
    return design, observed, weights


@pytest.mark.parametrize("linear_solver", SOLVERS)
def test_levelling_network_equals_the_normal_equations(linear_solver):
    design, observed, weights = levelling_normal_equations()
    normal = design.T @ (weights[:, None] * design)
    heights = np.linalg.solve(normal, design.T @ (weights * observed))
    cofactor = np.linalg.inv(normal)
    v = design @ heights - observed
    variance_factor = v @ (weights * v) / (len(LEVELLING_LINES) - len(LEVELLING_POINTS))

    result = levelling_adjustment(linear_solver).solve()
    if linear_solver == "schur":
        assert result.normal_equations.eliminated_blocks
    np.testing.assert_allclose([result.value(p)[0] for p in LEVELLING_POINTS], heights, rtol=1e-12)
    np.testing.assert_allclose(result.covariance_prior, cofactor, rtol=1e-10)
    np.testing.assert_allclose([result.residuals(f"{a}-{b}")[0] for a, b, *_ in LEVELLING_LINES], v, atol=1e-9)
    assert result.redundancy == 3
    assert result.variance_factor == pytest.approx(variance_factor, rel=1e-9)
    numbers = all_redundancy_numbers(result)
    np.testing.assert_allclose(numbers, 1 - hat_diagonal(design, weights), atol=1e-12)
    assert numbers.sum() == pytest.approx(3, rel=1e-12)
    global_test = Diagnostics(result).global_test
    assert global_test.dof == 3 and global_test.statistic == pytest.approx(variance_factor, rel=1e-9)


def test_levelling_network_dense_and_schur_agree_on_every_statistic():
    dense, schur = (levelling_adjustment(s).solve() for s in SOLVERS)
    np.testing.assert_allclose(schur.x, dense.x, rtol=1e-13)
    np.testing.assert_allclose(schur.covariance_prior, dense.covariance_prior, rtol=1e-10)
    for group in dense.group_names:
        for statistic in ("residuals", "redundancy_numbers", "test_weights", "controllability"):
            np.testing.assert_allclose(getattr(schur, statistic)(group), getattr(dense, statistic)(group),
                                       rtol=1e-9, atol=1e-12, err_msg=f"{statistic} of {group}")


# ---------------------------------------------------------------------------------------- nonlinear

@pytest.mark.parametrize("linear_solver", SOLVERS)
def test_circle_fit_equals_scipy_least_squares(linear_solver):
    x, covariance, variance_factor = scipy_circle_fit()
    points, sigma = circle_data()
    result = circle_adjustment(points, sigma, linear_solver).solve()
    assert result.converged
    sigmas = np.sqrt(np.diag(covariance))
    np.testing.assert_array_less(np.abs(result.x - x) / sigmas, 1e-9)
    np.testing.assert_allclose(result.covariance_posterior, covariance, rtol=1e-8)
    assert result.variance_factor == pytest.approx(variance_factor, rel=1e-8)
    assert result.redundancy_numbers("circle").sum() == pytest.approx(len(points) - 3, rel=1e-12)


# -------------------------------------------------------------------------------------------- datum

def test_inner_constraint_datum_of_a_free_distance_network():
    adjustment, observed, sigma = distance_network()
    names = list(NETWORK_POINTS)
    result = solve_inner_constraints(adjustment, NetworkBlocks(points=tuple(names)))
    x0 = np.concatenate([NETWORK_POINTS[n] for n in names])
    estimate = np.concatenate([result.value(n) for n in names])

    # the conditions by hand: the translations and the rotation about the centroid, at the start
    offsets = x0.reshape(-1, 2) - x0.reshape(-1, 2).mean(axis=0)
    motions = np.column_stack([np.tile([1.0, 0.0], len(names)), np.tile([0.0, 1.0], len(names)),
                               np.column_stack([-offsets[:, 1], offsets[:, 0]]).ravel()])
    motions /= np.linalg.norm(motions, axis=0)
    shift = estimate - x0
    assert np.linalg.norm(shift) > 0.01          # the network moved: the check below says something
    np.testing.assert_array_less(np.abs(motions.T @ shift), 1e-9 * np.linalg.norm(shift))

    # the whitened design matrix of the distances at the estimate, by hand
    column = {n: 2 * i for i, n in enumerate(names)}
    design = np.zeros((len(observed), 2 * len(names)))
    misclosure = np.empty(len(observed))
    for row, ((a, b), distance) in enumerate(observed.items()):
        d = result.value(b) - result.value(a)
        length = np.hypot(*d)
        design[row, column[a]:column[a] + 2], design[row, column[b]:column[b] + 2] = -d / length, d / length
        misclosure[row] = distance - length
    design, misclosure = design / sigma, misclosure / sigma
    normal = design.T @ design
    np.testing.assert_allclose(design.T @ misclosure, 0, atol=1e-8 * np.linalg.norm(design) * np.linalg.norm(misclosure))
    assert np.linalg.matrix_rank(normal) == 2 * len(names) - 3

    # the covariance of minimum trace is the pseudo-inverse N⁺ (the network has points only)
    covariance = np.block([[result.covariance(a, b) for b in names] for a in names])
    pseudo_inverse = np.linalg.pinv(normal, rcond=1e-10, hermitian=True)
    np.testing.assert_allclose(covariance, pseudo_inverse, rtol=0, atol=1e-8 * np.max(np.abs(pseudo_inverse)))

    # the statistics are those of the free network: r = n − (u − 3)
    assert result.redundancy == len(observed) - (2 * len(names) - 3)
    assert result.variance_factor == pytest.approx(misclosure @ misclosure / result.redundancy, rel=1e-8)
    distances = [g.name for g in adjustment.groups]
    assert sum(result.redundancy_numbers(g).sum() for g in distances) == pytest.approx(result.redundancy, rel=1e-8)
