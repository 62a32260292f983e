"""adjust.engine.dense against LAPACK through scipy: the factor, the inverse factor, dpocon's estimate."""

import numpy as np
import pytest
from scipy.linalg import cho_factor, cho_solve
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


def _long_path(seed, kind, order):
    """Seeded SPD matrices on which the estimator runs all or nearly all its steps (found by a search of
    646,190 seeds: about 1 in 10⁴ takes 10 or 11 products; random matrices converge in 2–3 steps)."""
    rng = np.random.default_rng([7, seed])
    assert int(rng.integers(4, 16)) == order
    if kind == 1:
        q, _ = np.linalg.qr(rng.normal(size=(order, order)))
        return (q * np.logspace(0, -rng.uniform(1, 10), order)) @ q.T
    integers = rng.integers(-3, 4, size=(order, order)).astype(float)
    return integers @ integers.T + np.eye(order) * 0.5


LONG_PATHS = [(28730, 2, 13, 11), (37778, 2, 12, 11), (43933, 1, 13, 11), (66283, 1, 9, 11), (83612, 2, 10, 11),
              (63400, 1, 15, 10), (88688, 2, 12, 10), (202379, 2, 13, 10), (432368, 2, 7, 10)]


@pytest.mark.parametrize("seed, kind, order, products", LONG_PATHS)
def test_rcond_is_dpocon_where_every_step_is_taken(seed, kind, order, products):
    """Where the iteration runs to its 4th and 5th step (ITMAX) the estimate is still dpocon's: a
    transcription that stopped a step early, took the larger estimate on cycling or the last of equal
    maxima would differ here.  The number of products is dlacn2's for the same path."""
    matrix = _long_path(seed, kind, order)
    factor = cho_factor(matrix, lower=True)
    norm = np.abs(matrix).sum(axis=0).max()
    calls = []

    def apply(x):
        calls.append(1)
        return cho_solve(factor, x)

    got = rcond_spd(apply, norm, order)
    assert len(calls) == products
    assert got == pytest.approx(dpocon(factor[0], norm, uplo="L")[0], rel=1000 * np.finfo(float).eps)


def _small_integer_matrix(seed, kind):
    """Small SPD matrices of integers, block-diagonal (kind 0) or full (kind 2): A⁻¹x has exact zeros
    or ties, where the sign rule (x ≥ 0 → +1) and the final alternating vector decide the estimate."""
    rng = np.random.default_rng([11, seed])
    order = int(rng.integers(2, 9))
    if kind == 0:
        split = int(rng.integers(1, order))
        first = rng.integers(-2, 3, size=(split, split)).astype(float)
        second = rng.integers(-2, 3, size=(order - split, order - split)).astype(float)
        matrix = np.zeros((order, order))
        matrix[:split, :split] = first @ first.T + 0.5 * np.eye(split)
        matrix[split:, split:] = second @ second.T + 0.5 * np.eye(order - split)
        return matrix
    integers = rng.integers(-1, 2, size=(order, order)).astype(float)
    return integers @ integers.T + np.eye(order)


@pytest.mark.parametrize("seed, kind", [(996, 2), (1330, 2), (4884, 2), (13818, 2), (21, 0), (63, 0)],
                         ids=["sign-996", "sign-1330", "first-max-4884", "first-max-13818", "final-21", "final-63"])
def test_rcond_is_dpocon_where_zeros_and_the_final_vector_decide(seed, kind):
    """Found by a search over mutants of the transcription (127,473 seeds): on these a sign rule of
    x > 0, the last of equal maxima instead of the first (IDAMAX), or the final vector's 2/3 taken
    as 1/3 changes the estimate; dpocon's is matched."""
    matrix = _small_integer_matrix(seed, kind)
    factor = cho_factor(matrix, lower=True)
    norm = np.abs(matrix).sum(axis=0).max()
    got = rcond_spd(lambda x: cho_solve(factor, x), norm, matrix.shape[0])
    assert got == pytest.approx(dpocon(factor[0], norm, uplo="L")[0], rel=1000 * np.finfo(float).eps)


@pytest.mark.parametrize("seed", [347, 348, 359, 809, 1264, 1412])
def test_where_rounding_breaks_a_tie_both_estimates_are_estimates(seed):
    """On integer matrices A⁻¹x can have components equal in exact arithmetic; the rounding of the
    solves (ours, LAPACK's dlatrs) then decides which is the largest, and the paths part (18 of 6,000
    such matrices).  Both results are still what the estimator promises: ‖A⁻¹‖₁ from below, so an
    rcond at least the exact one — here within 1.4 of it for both."""
    matrix = _small_integer_matrix(seed, 2)
    factor = cho_factor(matrix, lower=True)
    norm = np.abs(matrix).sum(axis=0).max()
    exact = 1.0 / (norm * np.abs(np.linalg.inv(matrix)).sum(axis=0).max())
    for rcond in (rcond_spd(lambda x: cho_solve(factor, x), norm, matrix.shape[0]),
                  dpocon(factor[0], norm, uplo="L")[0]):
        assert exact * (1 - 1e-12) <= rcond <= 2 * exact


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


@pytest.mark.parametrize("order", [30, 250], ids=["substitution", "dtrtri"])
@pytest.mark.parametrize("condition", [1e2, 1e8, 1e12, 1e15])
def test_triangular_inverse_has_a_backward_stable_residual(condition, order):
    """L⁻¹ meets the componentwise residual bound of substitution, |L X − I| ≤ c·n·ε·|L||X| (Higham
    §8.1, c = 2; measured ≤ 3.5 ε), on both of its paths; an LU of L (numpy.linalg.inv) exceeds it by
    10³ at κ = 1e8.  It is exactly lower triangular."""
    rng = np.random.default_rng(int(np.log10(condition)))
    factor = np.linalg.cholesky(_spd(rng, order, condition))
    inverse = triangular_inverse(factor)
    assert np.all(np.triu(inverse, 1) == 0)
    bound = 2 * order * np.finfo(float).eps * (np.abs(factor) @ np.abs(inverse))
    assert np.all(np.abs(factor @ inverse - np.eye(order)) <= bound)
    if (condition, order) == (1e8, 30):       # the check can fail: an LU of L does, on this seed
        assert not np.all(np.abs(factor @ np.tril(np.linalg.inv(factor)) - np.eye(order)) <= bound)


@pytest.mark.parametrize("condition", [1e2, 1e8, 1e11])
def test_rcond_through_the_inverse_factor_is_dpocon(condition):
    """The dense path of up to INVERSE_FACTOR_ORDER unknowns applies A⁻¹ as L⁻ᵀ(L⁻¹x): products that
    differ from triangular solves by κ(L)·ε relative, so the estimate agrees with dpocon to a few κ(L)·ε."""
    for seed in range(10):
        rng = np.random.default_rng([int(np.log10(condition)), seed])
        matrix = _spd(rng, 40, condition)
        norm = np.abs(matrix).sum(axis=0).max()
        factor = cholesky(matrix)
        inverse = triangular_inverse(factor)
        expected = dpocon(cho_factor(matrix, lower=True)[0], norm, uplo="L")[0]
        got = rcond_spd(lambda x: inverse.T @ (inverse @ x), norm, 40)
        assert got == pytest.approx(expected, rel=10 * np.sqrt(condition) * np.finfo(float).eps + 1e-14)


def test_rcond_of_nothing_is_one():
    assert rcond_spd(lambda x: x, 0.0, 0) == 1.0
