"""Error ellipses, confidence regions and the standard-deviation curve of a 2-D position.

For a covariance Σ = [[σx², σxy], [σxy, σy²]] (seed 000, §5):

* the semi-axes of the standard ellipse are the square roots of the eigenvalues
  (the article's principal variances), the major axis makes the angle θ with
  +x, tan 2θ = 2σxy / (σx² − σy²);
* the standard deviation in the direction θ is σ(θ) = √(nᵀ Σ n),
  n = (cos θ, sin θ); the curve r = σ(θ) is the *pedal curve* of the standard
  ellipse — the article's "glòbul", a red blood cell seen edge-on when the
  axes are very unequal;
* a confidence region of probability p scales the standard ellipse by
  k = √χ²₂(p) when Σ is known (a priori), and by k = √(2·F₂,ᵣ(p)) when Σ is
  estimated with the a-posteriori variance factor on r degrees of freedom
  (Mikhail & Ackermann 1976, §5.8; Niemeier 2008, §6.4).

The region an answer states (:func:`stated_scale`) is the larger of the two: k = √χ²₂(p) on σ0²·Q, or
k = √(2·F₂,ᵣ(p)) on σ̂0²·Q when r > 0.  The a-priori region alone trusts σ that nothing has checked; the
a-posteriori one alone shrinks when the residuals happen to be small (r small: σ̂0 is then itself
uncertain).  On the real photos of docs/validation.md the larger one holds the true position where
either alone misses it.
"""

from __future__ import annotations

import numpy as np

from adjust.errors import ProblemError
from adjust.stats.quantiles import chi2, f   # the quantiles without importing scipy.stats (~1 s)

__all__ = ["error_ellipse", "confidence_scale", "stated_scale", "sigma_in_direction", "pedal_curve"]


def confidence_scale(confidence, dof=None):
    """Factor k from the standard (1σ) ellipse to the ``confidence`` region in 2-D.

    ``dof`` None: Σ known, k = √χ²₂(p); ``dof`` = r: a-posteriori Σ, k = √(2 F₂,ᵣ(p)).
    """
    if not 0 < confidence < 1:
        raise ProblemError(f"confidence must be in (0, 1), got {confidence}")
    if dof is None:
        return float(np.sqrt(chi2.ppf(confidence, 2)))
    return float(np.sqrt(2 * f.ppf(confidence, 2, dof)))


def stated_scale(confidence, dof=None, variance_ratio=None):
    """(k, basis): the factor from the a-priori standard ellipse (of σ0²·Q) to the stated region.

    ``basis`` is "a priori" (k = √χ²₂(p)) or "a posteriori" (k = √(σ̂0²/σ0²) · √(2 F₂,ᵣ(p)), ``dof`` = r,
    ``variance_ratio`` = σ̂0²/σ0²), whichever is larger; r = 0 (``dof`` None or 0): a priori.
    """
    prior = confidence_scale(confidence)
    if not dof:
        return prior, "a priori"
    posterior = float(np.sqrt(variance_ratio)) * confidence_scale(confidence, dof)
    return (posterior, "a posteriori") if posterior > prior else (prior, "a priori")


def error_ellipse(covariance, confidence=None, dof=None):
    """Semi-axes and direction of the error ellipse.

    Parameters
    ----------
    covariance : array_like (2, 2)
    confidence : float, optional
        Probability of the region (e.g. 0.95); None for the standard (1σ) ellipse.
    dof : int, optional
        Degrees of freedom of an a-posteriori covariance (F quantile instead of χ²).

    Returns
    -------
    dict
        ``semi_major``, ``semi_minor`` [units of the coordinates] and
        ``angle_deg``, the direction of the major axis, counter-clockwise from
        +x, in (−90, 90]; with ``confidence`` also ``confidence`` and ``scale`` k.
    """
    cov = np.asarray(covariance, dtype=float)
    eigenvalues, eigenvectors = np.linalg.eigh(cov)
    major = eigenvectors[:, 1]
    angle = float(np.degrees(np.arctan2(major[1], major[0])))
    if angle <= -90:
        angle += 180
    elif angle > 90:
        angle -= 180
    k = 1.0 if confidence is None else confidence_scale(confidence, dof)
    out = {"semi_major": k * float(np.sqrt(max(eigenvalues[1], 0.0))),
           "semi_minor": k * float(np.sqrt(max(eigenvalues[0], 0.0))),
           "angle_deg": angle}
    if confidence is not None:
        out.update({"confidence": float(confidence), "scale": k})
    return out


def sigma_in_direction(covariance, theta):
    """σ(θ) = √(nᵀ Σ n), n = (cos θ, sin θ): the standard deviation along θ [rad], vectorised."""
    theta = np.asarray(theta, dtype=float)
    c, s = np.cos(theta), np.sin(theta)
    cov = np.asarray(covariance, dtype=float)
    return np.sqrt(c * c * cov[0, 0] + 2 * c * s * cov[0, 1] + s * s * cov[1, 1])


def pedal_curve(covariance, points=361):
    """The standard-deviation curve (the article's "glòbul"): points σ(θ)·(cos θ, sin θ), θ ∈ [0, 2π]."""
    theta = np.linspace(0.0, 2 * np.pi, points)
    r = sigma_in_direction(covariance, theta)
    return np.column_stack([r * np.cos(theta), r * np.sin(theta)])
