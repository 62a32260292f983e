"""adjust.stats.quantiles gives scipy.stats' quantiles to the bit, without importing scipy.stats; the normal
and the χ²₂ quantiles, which have forms of their own, as exactly as scipy (against mpmath's at 40 digits)."""

import subprocess
import sys

import mpmath
import numpy as np
import pytest
from scipy import stats

from adjust.stats import quantiles

PROBABILITIES = [1e-9, 0.0005, 0.001, 0.025, 0.05, 0.2, 0.5, 0.8, 0.95, 0.975, 0.999, 0.9995, 1 - 1e-9]
DOFS = [1, 2, 3, 4, 7, 10, 31, 100, 1000]


@pytest.mark.parametrize("q", PROBABILITIES)
def test_quantiles_equal_scipy_stats(q):
    for dof in DOFS:
        if dof != 2:
            assert quantiles.chi2.ppf(q, dof) == stats.chi2.ppf(q, dof)
        assert quantiles.t.ppf(q, dof) == stats.t.ppf(q, dof)
        for dfn in (1, 2, 5):
            assert quantiles.f.ppf(q, dfn, dof) == stats.f.ppf(q, dfn, dof)


@pytest.mark.parametrize("q", PROBABILITIES + [1e-45, 1e-300])
def test_upper_tail_quantiles_equal_scipy_stats(q):
    for dof in DOFS:
        if dof != 2:
            assert quantiles.chi2.isf(q, dof) == stats.chi2.isf(q, dof)
        assert quantiles.t.isf(q, dof) == stats.t.isf(q, dof)


def _ulps(value, exact):
    with mpmath.workdps(40):
        return float(abs(mpmath.mpf(float(value)) - exact) / np.spacing(abs(float(exact))))


GRID = sorted(set(PROBABILITIES) | set(np.linspace(1e-4, 1 - 1e-4, 401).tolist()) | {1e-45, 1e-300})


def test_normal_quantile_is_as_exact_as_scipys():
    """AS 241 (statistics.NormalDist) is within 4 ulp of the exact Φ⁻¹ (mpmath, 40 digits), as cephes'
    ndtri (scipy) is: each is a rational approximation of relative accuracy ~1e-16 (Wichura 1988 gives
    "about 1 part in 10**16"), evaluated with a few roundings."""
    for q in GRID:
        if q == 0.5:
            assert quantiles.norm.ppf(q) == 0.0
            continue
        with mpmath.workdps(40 - int(np.log10(min(q, 1 - q)))):    # 2q − 1 keeps q's digits
            exact = mpmath.sqrt(2) * mpmath.erfinv(2 * mpmath.mpf(q) - 1)
        assert _ulps(quantiles.norm.ppf(q), exact) <= 4, q
        assert _ulps(quantiles.norm.isf(q), -exact) <= 4, q
        assert _ulps(stats.norm.ppf(q), exact) <= 4, q        # the peer meets the same bound


def test_chi2_two_dof_closed_form_is_correctly_rounded():
    """x = −2 ln(1 − q) (isf: −2 ln q), within 1 ulp of mpmath's; scipy's gammaincinv(1, q) is coarser."""
    for q in GRID:
        with mpmath.workdps(40):
            exact_ppf, exact_isf = -2 * mpmath.log1p(-mpmath.mpf(q)), -2 * mpmath.log(mpmath.mpf(q))
        assert _ulps(quantiles.chi2.ppf(q, 2), exact_ppf) <= 1, q
        assert _ulps(quantiles.chi2.isf(q, 2), exact_isf) <= 1, q
        assert quantiles.chi2.ppf(q, 2) == pytest.approx(stats.chi2.ppf(q, 2), rel=1e-13)


def test_normal_quantile_edges_are_scipys():
    q = np.array([0.0, 1.0, -0.5, 1.5, np.nan, 0.3])
    np.testing.assert_array_equal(quantiles.norm.ppf(q)[:5], stats.norm.ppf(q)[:5])
    assert quantiles.norm.isf(0.0) == np.inf and quantiles.norm.isf(1.0) == -np.inf


def test_the_normal_and_chi2_two_dof_need_no_scipy(tmp_path):
    code = ("import sys, adjust.stats.quantiles as q; q.norm.isf(0.0005); q.norm.ppf(0.8); q.chi2.ppf(0.95, 2); "
            "print([m for m in sys.modules if m.split('.')[0] == 'scipy'])")
    assert subprocess.run([sys.executable, "-c", code], cwd=tmp_path, capture_output=True, text=True,
                          check=True).stdout.strip() == "[]"


def test_quantiles_accept_arrays():
    q = np.array(PROBABILITIES)
    np.testing.assert_array_equal(quantiles.chi2.ppf(q, 5), stats.chi2.ppf(q, 5))


def test_quantiles_do_not_import_scipy_stats(tmp_path):
    code = "import sys, adjust.stats.quantiles as q; q.chi2.ppf(0.5, 3); print('scipy.stats' in sys.modules)"
    assert subprocess.run([sys.executable, "-c", code], cwd=tmp_path, capture_output=True, text=True,
                          check=True).stdout.strip() == "False"    # outside the checkout (its bare adjust/)
