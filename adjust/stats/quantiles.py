"""Quantiles of the χ², normal, Student t and F distributions, as ``chi2.ppf(q, df)`` and so on.

The same special functions that :mod:`scipy.stats` calls for these quantiles
(``chi2.ppf`` = 2·gammaincinv(k/2, q), ``norm.ppf`` = ndtri, ``t.ppf`` = stdtrit,
``f.ppf`` = fdtri; scipy/stats/_continuous_distns.py), so the values are the
same to the bit (tests/test_quantiles.py), without importing :mod:`scipy.stats`:
that import costs 0.6–1 s of CPU, more than the rest of ``adjust solve`` on a
small problem, and pulls in scipy.optimize, scipy.spatial and scipy.interpolate.
Only the standard forms (loc 0, scale 1), the lower-tail quantile ``ppf`` and, for the χ², normal
and t, the upper-tail one ``isf`` (P(X > x) = q: exact for a tiny q, where 1 − q would round to 1)
are given (``chi2.isf`` = 2·gammainccinv(k/2, q), ``norm.isf`` = −ndtri(q), ``t.isf`` = −stdtrit(ν, q),
as scipy.stats computes them).
"""

from __future__ import annotations

from scipy import special

__all__ = ["chi2", "norm", "t", "f"]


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


#: χ²ₖ: x = 2·P⁻¹(k/2, q), P the regularised lower incomplete gamma function
chi2 = _Quantile("chi2", lambda q, df: 2 * special.gammaincinv(df / 2, q),
                 lambda q, df: 2 * special.gammainccinv(df / 2, q))
#: the standard normal: x = Φ⁻¹(q)
norm = _Quantile("norm", lambda q: special.ndtri(q), lambda q: -special.ndtri(q))
#: Student's t with ν degrees of freedom
t = _Quantile("t", lambda q, df: special.stdtrit(df, q), lambda q, df: -special.stdtrit(df, q))
#: Fisher's F with (d₁, d₂) degrees of freedom
f = _Quantile("f", lambda q, dfn, dfd: special.fdtri(dfn, dfd, q))
