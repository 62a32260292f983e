"""adjust.stats.quantiles gives scipy.stats' quantiles to the bit, without importing scipy.stats."""

import subprocess
import sys

import numpy as np
import pytest
from scipy import stats

from adjust.stats import quantiles

PROBABILITIES = [1e-9, 0.0005, 0.001, 0.025, 0.05, 0.2, 0.5, 0.8, 0.95, 0.975, 0.999, 0.9995, 1 - 1e-9]
DOFS = [1, 2, 3, 4, 7, 10, 31, 100, 1000]


@pytest.mark.parametrize("q", PROBABILITIES)
def test_quantiles_equal_scipy_stats(q):
    assert quantiles.norm.ppf(q) == stats.norm.ppf(q)
    for dof in DOFS:
        assert quantiles.chi2.ppf(q, dof) == stats.chi2.ppf(q, dof)
        assert quantiles.t.ppf(q, dof) == stats.t.ppf(q, dof)
        for dfn in (1, 2, 5):
            assert quantiles.f.ppf(q, dfn, dof) == stats.f.ppf(q, dfn, dof)


@pytest.mark.parametrize("q", PROBABILITIES + [1e-45, 1e-300])
def test_upper_tail_quantiles_equal_scipy_stats(q):
    assert quantiles.norm.isf(q) == stats.norm.isf(q)
    for dof in DOFS:
        assert quantiles.chi2.isf(q, dof) == stats.chi2.isf(q, dof)
        assert quantiles.t.isf(q, dof) == stats.t.isf(q, dof)


def test_quantiles_accept_arrays():
    q = np.array(PROBABILITIES)
    np.testing.assert_array_equal(quantiles.chi2.ppf(q, 5), stats.chi2.ppf(q, 5))


def test_quantiles_do_not_import_scipy_stats(tmp_path):
    code = "import sys, adjust.stats.quantiles as q; q.chi2.ppf(0.5, 3); print('scipy.stats' in sys.modules)"
    assert subprocess.run([sys.executable, "-c", code], cwd=tmp_path, capture_output=True, text=True,
                          check=True).stdout.strip() == "False"    # outside the checkout (its bare adjust/)
