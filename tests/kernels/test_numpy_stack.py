"""The batched kernel's linear algebra: the vectorised Cholesky inverse."""

import numpy as np
import pytest

from adjust.engine.linalg import spd_inverse


@pytest.mark.parametrize("k", [1, 2, 3, 5, 8, 11])
def test_spd_inverse_equals_lapack(k):
    """Cholesky inverse vs LAPACK's LU inverse: both backward stable, agree to ~cond·ε (cond ≤ 1e4 here)."""
    rng = np.random.default_rng(k)
    a = rng.normal(size=(50, k, k))
    matrix = a @ np.swapaxes(a, 1, 2) + 0.1 * np.eye(k)
    expected = np.linalg.inv(matrix)
    np.testing.assert_allclose(spd_inverse(matrix), expected, rtol=0,
                               atol=1e-10 * np.max(np.abs(expected)))


def test_a_matrix_that_is_not_positive_definite_gives_nan_in_its_row_only():
    matrix = np.array([np.eye(3), np.diag([1.0, -1.0, 1.0])])
    out = spd_inverse(matrix)
    np.testing.assert_array_equal(out[0], np.eye(3))
    assert np.all(np.isnan(out[1, 1:, 1:]))
