"""Cross-ratio observations: the invariants of the unknown 1-D projectivity.

González, Homes & Solsona (seed 000, §1 and §4).  For image coordinates of the
landmarks A, B, C and K (K = D, E, …) the observed cross-ratio is ::

    r_K = (A', B', C', K') = (c − a)(k − b) / ((c − b)(k − a)),

and the same cross-ratio of the pencil of rays from the station X is ::

    r_K = (XA ∧ XC)(XB ∧ XK) / ((XA ∧ XK)(XB ∧ XC)),     XP = P − X.

n landmarks give n − 3 cross-ratios (A, B, C shared, as the article's r and s);
they are functions of the same image coordinates, hence correlated: their
covariance is G Σ_u Gᵀ with G = ∂r/∂u (the article's Var(r), Var(s), Cov(r, s),
generalised to n points and to a full Σ_u).  Because the cross-ratios are a
complete set of invariants of the projectivity u ↦ pencil, observing them
eliminates κ, c and u0 exactly in the linearised model.
"""

from __future__ import annotations

import numpy as np

from adjust.engine.model import Model
from adjust.errors import ProblemError

from .geometry import wedge

__all__ = ["cross_ratio", "cross_ratio_jacobian", "image_cross_ratios", "PencilCrossRatio"]


def cross_ratio(a, b, c, d):
    """(a, b, c, d) = (c − a)(d − b) / ((c − b)(d − a)) (the article's Rd, annex 1)."""
    return (c - a) * (d - b) / ((c - b) * (d - a))


def cross_ratio_jacobian(u):
    """Cross-ratios r_k = (u_0, u_1, u_2, u_k), k = 3 … n−1, and G = ∂r/∂u.

    From ln r = ln(c − a) + ln(k − b) − ln(c − b) − ln(k − a) ::

        d r/r = −dA·CK/(AC·AK) + dB·CK/(BC·BK) − dC·AB/(AC·BC) + dK·AB/(AK·BK)

    (the article's §4 prints the same terms with the opposite overall sign, a
    slip that Var(r), Var(s) and Cov(r, s) do not see).
    """
    u = np.asarray(u, dtype=float)
    a, b, c = u[:3]
    k = u[3:]
    values = cross_ratio(a, b, c, k)
    ab, ac, bc = b - a, c - a, c - b
    ak, bk, ck = k - a, k - b, k - c
    gradient = np.zeros((k.size, u.size))
    gradient[:, 0] = -ck / (ac * ak)
    gradient[:, 1] = ck / (bc * bk)
    gradient[:, 2] = -ab / (ac * bc)
    gradient[np.arange(k.size), 3 + np.arange(k.size)] = ab / (ak * bk)
    return values, gradient * values[:, None]


def image_cross_ratios(u, covariance):
    """Cross-ratios (u_0, u_1, u_2, u_k), k = 3 … n−1, and their covariance.

    Parameters
    ----------
    u : array_like (n,)
        Image coordinates; the first three play A, B, C.  They must be
        distinct (two landmarks on one ray make a cross-ratio 0, 1 or ∞).
    covariance : array_like (n, n)
        Σ_u of the image coordinates.

    Returns
    -------
    values : ndarray (n − 3,)
    covariance : ndarray (n − 3, n − 3)
        G Σ_u Gᵀ, G from :func:`cross_ratio_jacobian` (the article's Var(r),
        Var(s), Cov(r, s) of §4, generalised to n points and a full Σ_u).
    """
    values, gradient = cross_ratio_jacobian(u)
    return values, gradient @ np.asarray(covariance, dtype=float) @ gradient.T


class PencilCrossRatio(Model):
    """Cross-ratios of the rays from a station to n ≥ 5 landmarks.

    Parameter blocks, in order: ``station`` (x, y), then one (x, y) block per
    landmark; the first three landmarks play A, B, C.
    """

    kind = "cross-ratio"

    def __init__(self, n_landmarks):
        if n_landmarks < 4:
            raise ProblemError("a cross-ratio needs four landmarks")
        self.n_landmarks = int(n_landmarks)


    def evaluate(self, station, *landmarks):
        p = np.vstack(landmarks) - station        # XP for every landmark
        n = p.shape[0]
        k = np.arange(3, n)
        w_ac = wedge(p[0], p[2])
        w_bc = wedge(p[1], p[2])
        w_bk = wedge(p[1], p[k])
        w_ak = wedge(p[0], p[k])
        values = w_ac * w_bk / (w_ak * w_bc)
        # ∂(XP∧XQ)/∂P = (q_y, −q_x), ∂/∂Q = (−p_y, p_x), ∂/∂X = −(both)
        def dp(q):
            return np.stack([q[..., 1], -q[..., 0]], axis=-1)

        grads = np.zeros((k.size, n, 2))                       # d ln r / dP
        grads[:, 0] += dp(p[2]) / w_ac - dp(p[k]) / w_ak[:, None]
        grads[:, 2] += -dp(p[0]) / w_ac + dp(p[1]) / w_bc
        grads[:, 1] += dp(p[k]) / w_bk[:, None] - dp(p[2]) / w_bc
        grads[np.arange(k.size), k] += -dp(p[1]) / w_bk[:, None] + dp(p[0]) / w_ak[:, None]
        grads *= values[:, None, None]
        jacobians = [-grads.sum(axis=1)] + [grads[:, i, :] for i in range(n)]
        return values, jacobians

