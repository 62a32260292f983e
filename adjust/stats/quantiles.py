"""Quantiles of the χ², normal, Student t and F distributions, as ``chi2.ppf(q, df)`` and so on.

The same special functions that :mod:`scipy.stats` calls for these quantiles (``chi2.ppf`` =
2·gammaincinv(k/2, q), ``t.ppf`` = stdtrit, ``f.ppf`` = fdtri; scipy/stats/_continuous_distns.py),
so those values are scipy.stats' to the bit (tests/stats/test_quantiles.py), without importing
:mod:`scipy.stats`, which pulls in scipy.optimize, scipy.spatial and scipy.interpolate; even
:mod:`scipy.special` is imported only when one of them is asked for.  Two quantiles a small
problem's report always needs have a form of their own, as exact as scipy's and without scipy:

* the standard normal (the data-snooping critical value and δ0): Wichura's algorithm AS 241
  (PPND16, Applied Statistics 37, 1988), in the standard library as
  :meth:`statistics.NormalDist.inv_cdf`; within 4 ulp of the exact quantile, as scipy's ndtri is;
* χ² with 2 degrees of freedom (the 95 % ellipse, a global test with r = 2): x = −2 ln(1 − q),
  ``isf`` −2 ln q, the inverse of P(X ≤ x) = 1 − e^(−x/2); within 1 ulp of the exact value,
  closer than scipy's iterative gammaincinv(1, q).

Only the standard forms (loc 0, scale 1), the lower-tail quantile ``ppf`` and, for the χ², normal
and t, the upper-tail one ``isf`` (P(X > x) = q: exact for a tiny q, where 1 − q would round to 1)
are given (``chi2.isf`` = 2·gammainccinv(k/2, q), ``norm.isf`` = −Φ⁻¹(q), ``t.isf`` = −stdtrit(ν, q),
as scipy.stats computes them).
"""

from __future__ import annotations

import math
from statistics import NormalDist

import numpy as np

__all__ = ["chi2", "norm", "t", "f"]


def _special():
    """:mod:`scipy.special`, imported on the first quantile that needs it."""
    from scipy import special

    return special


def _normal_quantile(q):
    """Φ⁻¹(q) elementwise (AS 241): −inf at 0, inf at 1, NaN outside [0, 1], as scipy's ndtri."""
    def one(p):
        p = float(p)
        if 0.0 < p < 1.0:
            return NormalDist().inv_cdf(p)
        return -math.inf if p == 0.0 else math.inf if p == 1.0 else math.nan

    q = np.asarray(q, dtype=float)
    if q.ndim == 0:
        return one(q)
    return np.array([one(p) for p in q.ravel()]).reshape(q.shape)


def _two_dof(df):
    """True when every degree of freedom asked is 2 (the χ²₂ closed form applies), whatever the shape."""
    return bool(np.all(np.asarray(df) == 2))


def _chi2_ppf(q, df):
    if _two_dof(df):
        with np.errstate(divide="ignore", invalid="ignore"):
            return -2.0 * np.log1p(-np.asarray(q, dtype=float))
    return 2 * _special().gammaincinv(df / 2, q)


def _chi2_isf(q, df):
    if _two_dof(df):
        with np.errstate(divide="ignore", invalid="ignore"):
            return -2.0 * np.log(np.asarray(q, dtype=float))
    return 2 * _special().gammainccinv(df / 2, q)


class _Quantile:
    """One distribution's quantile function, called as scipy.stats' ``<dist>.ppf``."""

    def __init__(self, name, ppf, isf=None):
        self.name, self._ppf, self._isf = name, ppf, isf

    def ppf(self, q, *shape):
        """The quantile x with P(X ≤ x) = q, for the shape parameters (degrees of freedom)."""
        return self._ppf(q, *shape)

    def isf(self, q, *shape):
        """The quantile x with P(X > x) = q (the inverse survival function)."""
        return self._isf(q, *shape)

    def __repr__(self):
        return f"<quantiles of {self.name}>"


#: χ²ₖ: x = 2·P⁻¹(k/2, q), P the regularised lower incomplete gamma function (k = 2: −2 ln(1 − q))
chi2 = _Quantile("chi2", _chi2_ppf, _chi2_isf)
#: the standard normal: x = Φ⁻¹(q)
norm = _Quantile("norm", _normal_quantile, lambda q: -_normal_quantile(q))
#: Student's t with ν degrees of freedom
t = _Quantile("t", lambda q, df: _special().stdtrit(df, q), lambda q, df: -_special().stdtrit(df, q))
#: Fisher's F with (d₁, d₂) degrees of freedom
f = _Quantile("f", lambda q, dfn, dfd: _special().fdtri(dfn, dfd, q))
