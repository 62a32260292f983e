"""adjust.engine.dense against LAPACK through scipy: the factor, the inverse factor, dpocon's estimate."""

import numpy as np
import pytest
from scipy.linalg import cho_factor, cho_solve, solve_triangular
from scipy.linalg.lapack import dpocon

from adjust.engine.dense import cholesky, inverse_norm_estimate, rcond_spd, triangular_inverse


def _spd(rng, order, condition):
    """A random SPD matrix with a given 2-norm condition number (random orthogonal eigenvectors)."""
    q, _ = np.linalg.qr(rng.normal(size=(order, order)))
    eigenvalues = np.logspace(0, -np.log10(condition), order)
    return (q * eigenvalues) @ q.T


@pytest.mark.parametrize("order", [1, 2, 3, 5, 15, 40, 120])
@pytest.mark.parametrize("condition", [1e1, 1e6, 1e11, 1e15])
def test_rcond_is_dpocon(order, condition):
    """The same algorithm as LAPACK dlacn2/dpocon: the same estimate, to rounding of the solves.

    Both take the same steps on products that differ only by rounding.  The estimate is a sum of |A⁻¹x|
    whose largest terms — those along the weakest eigenvector — carry a relative error of a few ε
    whatever κ is (normwise error of a backward-stable solve is relative to ‖A⁻¹‖‖x‖); hence 1000 ε."""
    for seed in range(10):
        rng = np.random.default_rng([order, int(np.log10(condition)), seed])
        matrix = _spd(rng, order, condition)
        norm = np.abs(matrix).sum(axis=0).max()
        factor = cho_factor(matrix, lower=True)
        expected, info = dpocon(factor[0], norm, uplo="L")
        assert info == 0
        got = rcond_spd(lambda x: cho_solve(factor, x), norm, order)
        assert got == pytest.approx(expected, rel=1000 * np.finfo(float).eps)


def test_estimate_is_exact_on_a_diagonal_matrix():
    diagonal = np.array([4.0, 1e-3, 2.0, 7.0])
    assert inverse_norm_estimate(lambda x: x / diagonal, 4) == pytest.approx(1e3)


def test_estimate_is_a_lower_bound():
    rng = np.random.default_rng(3)
    for _ in range(20):
        matrix = _spd(rng, 12, 1e8)
        inverse = np.linalg.inv(matrix)
        exact = np.abs(inverse).sum(axis=0).max()
        assert inverse_norm_estimate(lambda x: inverse @ x, 12) <= exact * (1 + 1e-12)


def test_cholesky_is_lapack_and_refuses_what_is_not_spd():
    rng = np.random.default_rng(5)
    matrix = _spd(rng, 9, 1e4)
    upper_garbage = matrix + np.triu(rng.normal(size=(9, 9)), 1)     # only the lower triangle is read
    np.testing.assert_allclose(cholesky(upper_garbage), np.tril(cho_factor(matrix, lower=True)[0]), rtol=1e-12)
    with pytest.raises(np.linalg.LinAlgError):
        cholesky(-matrix)
    with pytest.raises(np.linalg.LinAlgError):
        cholesky(np.where(np.eye(9) > 0, np.nan, matrix))


@pytest.mark.parametrize("condition", [1e2, 1e8, 1e12])
def test_triangular_inverse_matches_a_triangular_solve(condition):
    """L⁻¹ by LU agrees with forward substitution (LAPACK dtrtrs) to κ(L)·ε; it is exactly lower triangular."""
    rng = np.random.default_rng(int(np.log10(condition)))
    factor = np.linalg.cholesky(_spd(rng, 30, condition))
    inverse = triangular_inverse(factor)
    assert np.all(np.triu(inverse, 1) == 0)
    reference = solve_triangular(factor, np.eye(30), lower=True)
    kappa = np.sqrt(condition)
    assert np.abs(inverse - reference).max() <= 30 * kappa * np.finfo(float).eps * np.abs(reference).max()
