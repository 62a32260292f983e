"""Dense symmetric positive-definite algebra in numpy: factor, inverse factor, and the condition estimate.

A small problem's whole solve needs only a Cholesky factor, its inverse and one condition
number; numpy's LAPACK does all three, so a command that solves a small problem need not
import scipy (whose import costs more than such a solve: docs/benchmarks.md, "start-up").
The reduced camera system of a large problem stays with scipy.linalg (an in-place factor,
dpotri) in :mod:`adjust.engine.schur`; the condition rule is the same for both:
:func:`inverse_norm_estimate`, the estimator LAPACK's ``dpocon`` runs.
"""

from __future__ import annotations

import numpy as np

__all__ = ["cholesky", "triangular_inverse", "inverse_norm_estimate", "rcond_spd", "ESTIMATOR_STEPS",
           "SUBSTITUTION_ORDER"]

#: Most solves (ITMAX of LAPACK dlacn2) the 1-norm estimator runs before its final test vector.
ESTIMATOR_STEPS = 5
#: Order up to which :func:`triangular_inverse` substitutes in numpy (a Python step a row); above it,
#: LAPACK's blocked dtrtri through scipy does the O(n³) work faster.
SUBSTITUTION_ORDER = 200


def cholesky(matrix):
    """The lower Cholesky factor L of a symmetric positive-definite matrix, A = L Lᵀ (its lower triangle read).

    Raises :class:`numpy.linalg.LinAlgError` when A is not positive definite or not finite.
    """
    matrix = np.asarray(matrix, dtype=float)
    if not np.all(np.isfinite(matrix)):
        raise np.linalg.LinAlgError("the matrix has a non-finite entry")
    return np.linalg.cholesky(matrix)


def triangular_inverse(factor):
    """L⁻¹ of a non-singular lower-triangular L, exactly lower triangular.

    Forward substitution on the identity, row by row (x_i = (e_i − L[i, :i] X[:i]) / L_ii, as LAPACK's
    unblocked dtrti2), for orders up to :data:`SUBSTITUTION_ORDER`; above it LAPACK's dtrtri through
    scipy.  Both are backward stable componentwise: |L X − I| ≤ c·n·ε·|L||X| (Higham, *Accuracy and
    Stability of Numerical Algorithms*, 2nd ed., §8.1, §14.2) — unlike an LU of L (``numpy.linalg.inv``),
    whose row exchanges make it up to 10³ times worse.
    """
    factor = np.asarray(factor, dtype=float)
    order = factor.shape[0]
    if order > SUBSTITUTION_ORDER:
        from scipy.linalg.lapack import dtrtri

        inverse, info = dtrtri(factor, lower=1)
        if info != 0:
            raise np.linalg.LinAlgError("the triangular factor is singular")
        return np.tril(inverse)
    inverse = np.zeros((order, order))
    with np.errstate(divide="raise", invalid="raise"):
        try:
            for i in range(order):
                inverse[i, i] = 1.0
                if i:
                    inverse[i, :i] -= factor[i, :i] @ inverse[:i, :i]
                inverse[i, :i + 1] /= factor[i, i]
        except FloatingPointError:
            raise np.linalg.LinAlgError("the triangular factor is singular") from None
    return inverse


def inverse_norm_estimate(apply, order):
    """An estimate of ‖A⁻¹‖₁ (a lower bound, exact in most cases) from a few products x ↦ A⁻¹x, A symmetric.

    Hager's method as refined by Higham (1988, ACM TOMS 14(4), Algorithm 4.1), step for step as LAPACK's
    ``dlacn2`` runs it inside ``dpocon``: start from x = 1/n; alternate ξ = sign(A⁻¹x) and the unit vector
    of the largest |A⁻ᵀξ| for at most :data:`ESTIMATOR_STEPS` steps, stopping when the sign vector repeats
    or the estimate stops growing; then try x_i = (−1)^(i+1) (1 + (i−1)/(n−1)) and keep 2‖A⁻¹x‖₁/(3n) if
    larger.  As A is symmetric, A⁻ᵀ = A⁻¹: ``apply`` serves both products.
    """
    x = apply(np.full(order, 1.0 / order))
    if order == 1:
        return float(abs(x[0]))
    estimate = float(np.abs(x).sum())
    sign = np.where(x >= 0, 1.0, -1.0)
    largest = int(np.argmax(np.abs(apply(sign))))
    for step in range(2, ESTIMATOR_STEPS + 1):
        unit = np.zeros(order)
        unit[largest] = 1.0
        v = apply(unit)
        previous, estimate = estimate, float(np.abs(v).sum())
        new_sign = np.where(v >= 0, 1.0, -1.0)
        if np.array_equal(new_sign, sign) or estimate <= previous:
            break
        sign = new_sign
        x = apply(sign)
        last, largest = largest, int(np.argmax(np.abs(x)))
        if x[last] == abs(x[largest]):
            break
    alternating = (1.0 + np.arange(order) / (order - 1)) * np.where(np.arange(order) % 2 == 0, 1.0, -1.0)
    return max(estimate, 2.0 * float(np.abs(apply(alternating)).sum()) / (3 * order))


def rcond_spd(apply, norm, order):
    """Reciprocal condition number 1 / (‖A‖₁ · est ‖A⁻¹‖₁) of an SPD matrix A, as LAPACK ``dpocon`` gives it.

    ``norm`` is ‖A‖₁ (the largest column sum of |A|); ``apply(x)`` = A⁻¹x through A's factor.  0 for a
    zero matrix; NaN when the products are not finite (to be read as singular).
    """
    if order == 0:
        return 1.0
    if norm == 0:
        return 0.0
    with np.errstate(all="ignore"):
        inverse_norm = inverse_norm_estimate(apply, order)
    if inverse_norm == 0:
        return 0.0
    return (1.0 / inverse_norm) / norm
