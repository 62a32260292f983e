"""The article's closed form: two Chasles conics and their error propagation.

González, Homes & Solsona (seed 000).  By Chasles' theorem the points X from
which the pencil (XA, XB, XC, XD) has the cross-ratio r form a conic through
A, B, C, D (§1)::

    (XA ∧ XC)(XB ∧ XD) − r (XA ∧ XD)(XB ∧ XC) = 0,

and likewise for s with E instead of D.  The station is the fourth intersection
of the two conics, the one that is not A, B or C.

Intersection.  Instead of solving the quartic of two general conics (and
choosing among its roots), we use the three known common points.  On the line
X = A + t·d through A, each conic has the root t = 0 (the point A) and one
other root t_K(d) = N_K(d)/D_K(d) with N_K linear and D_K quadratic in d.  The
two conics meet where t_D(d) = t_E(d), i.e. where the binary cubic
f(d) = N_D D_E − N_E D_D vanishes; its roots are the directions of B, C and X, so
f(d) = (AB ∧ d)(AC ∧ d)(g ∧ d) and the direction g of X follows from a linear
least-squares fit — no root finding, no spurious or complex roots.

Covariance (§5).  Linearising both conics at X gives ::

    dr/r − Σ dP ∧ v_P = dX ∧ v_X,     ds/s − Σ dP ∧ w_P = dX ∧ w_X,

and with h = Var(r)/r² + Σ v_Pᵀ adj(Σ_P) v_P, j (likewise with w), k (the
cross terms over A, B, C) and M = (v_X w_X) ::

    Var(X) = M adj([[h, k], [k, j]]) Mᵀ / det(M)².
"""

from __future__ import annotations

from dataclasses import dataclass
from itertools import combinations

import numpy as np

from adjust.errors import SingularConfigurationError

from .cross_ratio import image_cross_ratios
from .geometry import COINCIDENT, wedge
from .resection import camera_system

__all__ = ["second_roots", "chasles_conic", "chasles_station", "closed_form_covariance", "ChaslesSolution", "CUBIC_DIRECTIONS",
           "conic_intersection", "closed_form_stations"]


def _line_factor(p, q):
    """Coefficients (c, c_x, c_y) of XP ∧ XQ = P∧Q + (P_y − Q_y) x + (Q_x − P_x) y."""
    return np.array([wedge(p, q), p[1] - q[1], q[0] - p[0]])


def _product(f, g):
    """Coefficients of the product of two linear forms (c + c_x x + c_y y)."""
    c, cx, cy = f
    d, dx, dy = g
    # x², y², xy, x, y, 1 — the order the article prints them in
    return np.array([cx * dx, cy * dy, cx * dy + cy * dx, c * dx + cx * d, c * dy + cy * d, c * d])


def chasles_conic(a, b, c, d, ratio):
    """Coefficients (x², y², xy, x, y, 1) of the conic (XA∧XC)(XB∧XD) − r (XA∧XD)(XB∧XC) = 0.

    Unnormalised, exactly as the article's ``Expand[f1]`` (annex 1), so that the
    printed coefficients of its examples can be compared.
    """
    a, b, c, d = (np.asarray(p, dtype=float) for p in (a, b, c, d))
    return (_product(_line_factor(a, c), _line_factor(b, d))
            - ratio * _product(_line_factor(a, d), _line_factor(b, c)))


#: The 24 unit directions d on which the binary cubic (AB∧d)(AC∧d)(g∧d) is sampled to fit g (seed 000, §1):
#: half a turn in equal steps, offset by 0.0137 rad so that no direction lies along the map's axes.
CUBIC_DIRECTIONS = np.column_stack([np.cos(np.linspace(0.0, np.pi, 24, endpoint=False) + 0.0137),
                                    np.sin(np.linspace(0.0, np.pi, 24, endpoint=False) + 0.0137)])


def second_roots(a, b, c, k, p, q, direction):
    """N, D (B, m) with t = N/D the non-zero root on X = A + t·d of the conic through A, B, C, K.

    A, B, C, K (B, 2); the cross-ratio as a homogeneous pair p, q (B,), r = p/q, so that r = 0 or ∞ (a
    landmark on the same ray as A, B or C) needs no special case: the conic is then
    q·(XA∧XC)(XB∧XK) − p·(XA∧XK)(XB∧XC) = 0, a line pair; ``direction`` d (m, 2) or (B, m, 2).
    """
    ac, ak, ab, bk, bc = c - a, k - a, b - a, k - b, c - b
    w_ac = wedge(direction, ac[:, None, :])
    w_ak = wedge(direction, ak[:, None, :])
    numerator = q[:, None] * w_ac * wedge(ab, ak)[:, None] - p[:, None] * w_ak * wedge(ab, ac)[:, None]
    denominator = (q[:, None] * w_ac * wedge(direction, bk[:, None, :])
                   - p[:, None] * w_ak * wedge(direction, bc[:, None, :]))
    return numerator, denominator


def conic_intersection(points, r, s):
    """Fourth intersection X of the conics (A,B,C,D; r) and (A,B,C,E; s), for one or a stack of five points.

    ``points`` (…, 5, 2) are A … E; ``r``, ``s`` cross-ratios (…) or homogeneous pairs (p, q) of them.
    Returns X (…, 2), NaN where the intersection is not determined.  On the line X = A + t·d the second
    roots agree where the cubic N_D D_E − N_E D_D = (AB∧d)(AC∧d)(g∧d) vanishes, so the direction g of X
    is the linear least-squares fit over :data:`CUBIC_DIRECTIONS` (its 2 × 2 normal equations by
    Cramer's rule, cond ~ 1) and X = A + t(g)·g (seed 000, §1).
    """
    points = np.asarray(points, dtype=float)
    lead = points.shape[:-2]
    points = points.reshape(-1, 5, 2)
    count = len(points)
    r_p, r_q, s_p, s_q = (np.broadcast_to(np.asarray(v, dtype=float), lead).reshape(count)
                          for v in (*(r if isinstance(r, tuple) else (r, 1.0)),
                                    *(s if isinstance(s, tuple) else (s, 1.0))))
    a, b, c, d, e = (points[:, i] for i in range(5))
    dirs = CUBIC_DIRECTIONS
    with np.errstate(all="ignore"):
        n1, d1 = second_roots(a, b, c, d, r_p, r_q, dirs)
        n2, d2 = second_roots(a, b, c, e, s_p, s_q, dirs)
        cubic = n1 * d2 - n2 * d1                                                          # (B, 24)
        known = wedge((b - a)[:, None, :], dirs) * wedge((c - a)[:, None, :], dirs)
        # cubic = known · (g ∧ d) = known · (g_x d_y − g_y d_x): linear in g, rows (known d_y, −known d_x)
        s0, s1 = known * dirs[:, 1], -known * dirs[:, 0]
        n00, n01, n11 = (s0 * s0).sum(axis=1), (s0 * s1).sum(axis=1), (s1 * s1).sum(axis=1)
        h0, h1 = (s0 * cubic).sum(axis=1), (s1 * cubic).sum(axis=1)
        det = n00 * n11 - n01 * n01
        gx, gy = (n11 * h0 - n01 * h1) / det, (n00 * h1 - n01 * h0) / det
        norm = np.sqrt(gx * gx + gy * gy)
        g = np.column_stack([gx / norm, gy / norm])
        n1, d1 = second_roots(a, b, c, d, r_p, r_q, g[:, None, :])
        n2, d2 = second_roots(a, b, c, e, s_p, s_q, g[:, None, :])
        t = np.where(np.abs(d1[:, 0]) >= np.abs(d2[:, 0]), n1[:, 0] / d1[:, 0], n2[:, 0] / d2[:, 0])
        station = a + t[:, None] * g
    station[~np.all(np.isfinite(station), axis=1)] = np.nan
    return station.reshape(lead + (2,))


def closed_form_stations(landmarks, u):
    """Stations (B, 2) from five landmarks (B, 5, 2) and their image coordinates (B, 5), in the given labelling.

    The cross-ratios r = (A',B',C',D'), s = (A',B',C',E') as homogeneous pairs, then
    :func:`conic_intersection`.  NaN where the labelling is degenerate: u_A, u_B, u_C not distinct or
    u_D = u_E (the conics would share a line or coincide), no determined intersection, or X on a landmark.
    """
    landmarks, u = np.asarray(landmarks, dtype=float), np.asarray(u, dtype=float)
    ua, ub, uc, ud, ue = (u[:, i] for i in range(5))
    r = ((uc - ua) * (ud - ub), (uc - ub) * (ud - ua))
    s = ((uc - ua) * (ue - ub), (uc - ub) * (ue - ua))
    station = conic_intersection(landmarks, r, s)
    with np.errstate(invalid="ignore"):
        nearest = np.min(np.linalg.norm(landmarks - station[:, None, :], axis=2), axis=1)
        degenerate = ((ua == ub) | (ub == uc) | (ua == uc) | (ud == ue) | ~np.all(np.isfinite(station), axis=1)
                      | (nearest < COINCIDENT * np.ptp(landmarks.reshape(len(u), -1), axis=1)))
    station[degenerate] = np.nan
    return station


def _consistency(points, u, station):
    """Relative smallest singular value of the 1-D camera fit at ``station`` (0 when exact)."""
    system = camera_system(np.asarray(station, dtype=float)[None], points[None], np.asarray(u, dtype=float)[None])[0]
    sv = np.linalg.svd(system[0], compute_uv=False)
    return sv[-1] / sv[0]


@dataclass(frozen=True)
class ChaslesSolution:
    """Station from two Chasles conics, with the article's intermediate figures.

    Attributes
    ----------
    station : ndarray (2,)
    order : tuple of int
        Indices of the input landmarks playing A, B, C, D, E.
    r, s : float
        Cross-ratios (A',B',C',D') and (A',B',C',E').
    conics : ndarray (2, 6)
        Coefficients (x², y², xy, x, y, 1) of the two conics.
    consistency : float
        Relative smallest singular value of the exact 1-D camera fit at the
        station (≈ 1e-16 for a well-posed intersection).
    """

    station: np.ndarray
    order: tuple
    r: float
    s: float
    conics: np.ndarray
    consistency: float


def chasles_station(landmarks, u):
    """Station X from five landmarks and their image coordinates (seed 000, §1).

    Parameters
    ----------
    landmarks : array_like (5, 2)
        Map coordinates of A, B, C, D, E [m].
    u : array_like (5,)
        Their image coordinates.

    Returns
    -------
    ChaslesSolution
        Computed with the landmarks in the given order; two landmarks on one
        ray (equal u) are allowed.  If that labelling is
        degenerate (e.g. X aligned with A and B, which makes both conics contain
        the line AB), with the best-conditioned of the ten choices of {D, E}.

    Raises
    ------
    SingularConfigurationError
        If no labelling gives a determined intersection.
    """
    points = np.asarray(landmarks, dtype=float).reshape(5, 2)
    u = np.asarray(u, dtype=float).reshape(5)
    orders = [(0, 1, 2, 3, 4)] + [tuple([i for i in range(5) if i not in de] + list(de))
                                  for de in combinations(range(5), 2) if de != (3, 4)]
    # all ten labellings at once; NaN where one is degenerate (a repeated u among A, B, C or D = E, no
    # determined intersection, X on a landmark)
    stations = closed_form_stations(points[list(orders)], u[list(orders)])
    best = None
    for order, x in zip(orders, stations):
        if np.isnan(x[0]):
            continue
        p, uu = points[list(order)], u[list(order)]
        # cross-ratios as homogeneous pairs: r = (C−A)(D−B) : (C−B)(D−A)
        r = ((uu[2] - uu[0]) * (uu[3] - uu[1]), (uu[2] - uu[1]) * (uu[3] - uu[0]))
        s = ((uu[2] - uu[0]) * (uu[4] - uu[1]), (uu[2] - uu[1]) * (uu[4] - uu[0]))
        quality = _consistency(points, u, x)
        conics = np.vstack([_conic(*p[:4], r), _conic(*p[[0, 1, 2, 4]], s)])
        candidate = ChaslesSolution(x, order, _ratio(r), _ratio(s), conics, float(quality))
        if order == orders[0] and quality < 1e-8:
            return candidate
        if best is None or quality < best.consistency:
            best = candidate
    if best is None or best.consistency > 1e-6:
        raise SingularConfigurationError(
            "the two Chasles conics do not intersect in a determined fourth point "
            "(landmarks aligned or coincident, or image coordinates repeated)")
    return best


def _ratio(pair):
    p, q = pair
    return float(p / q) if q != 0 else float("inf")


def _conic(a, b, c, k, pair):
    """The conic of a homogeneous cross-ratio, normalised as the article's (q = 1) when r is finite."""
    p, q = pair
    if q != 0:
        return chasles_conic(a, b, c, k, p / q)
    return -_product(_line_factor(a, k), _line_factor(b, c))


def closed_form_covariance(landmarks, u, station, u_covariance, landmark_covariances):
    """The article's closed-form covariance of the station (seed 000, §4–5).

    Parameters
    ----------
    landmarks : array_like (5, 2)
        A … E in the order that defines r = (A',B',C',D') and s = (A',B',C',E').
    u : array_like (5,)
    station : array_like (2,)
        The point X at which the propagation is evaluated.
    u_covariance : array_like (5, 5)
        Σ_u of the image coordinates (the article: σ_u² I).
    landmark_covariances : array_like (5, 2, 2) or (10, 10)
        Σ_P of each landmark (the article: σ_P² I, landmarks independent), or
        the joint covariance of all five (order x_A, y_A, …, x_E, y_E) with
        their cross-covariances.  The article's sums of v_Pᵀ adj(Σ_P) v_P
        become, with adj(Σ) = J Σ Jᵀ (J the rotation by 90°), the double
        sums Σ_P Σ_Q v_Pᵀ J Σ_PQ Jᵀ v_Q.

    Returns
    -------
    dict
        ``covariance`` (2×2) and the article's ``h``, ``j``, ``k``, ``M``,
        ``det_M``, and the coefficient vectors ``v`` (A…D, X) and ``w`` (A,B,C,E, X).
    """
    p = np.asarray(landmarks, dtype=float).reshape(5, 2) - np.asarray(station, dtype=float)
    given = np.asarray(landmark_covariances, dtype=float)
    if given.shape == (10, 10):
        cov_p = given
    else:
        cov_p = np.zeros((10, 10))
        for i, block in enumerate(given.reshape(5, 2, 2)):
            cov_p[2 * i:2 * i + 2, 2 * i:2 * i + 2] = block
    (r, s), cov_rs = image_cross_ratios(u, u_covariance)
    xa, xb, xc, xd, xe = p
    w = wedge
    v = {"A": xc / w(xa, xc) - xd / w(xa, xd), "B": xd / w(xb, xd) - xc / w(xb, xc),
         "C": -xa / w(xa, xc) + xb / w(xb, xc), "D": -xb / w(xb, xd) + xa / w(xa, xd),
         "X": (-(xc - xa) / w(xa, xc) + (xd - xa) / w(xa, xd)
               - (xd - xb) / w(xb, xd) + (xc - xb) / w(xb, xc))}
    wv = {"A": xc / w(xa, xc) - xe / w(xa, xe), "B": xe / w(xb, xe) - xc / w(xb, xc),
          "C": v["C"], "E": -xb / w(xb, xe) + xa / w(xa, xe),
          "X": (-(xc - xa) / w(xa, xc) + (xe - xa) / w(xa, xe)
                - (xe - xb) / w(xb, xe) + (xc - xb) / w(xb, xc))}
    # the article's Var^adj: adj [[a, b], [b, c]] = [[c, −b], [−b, a]] = J Σ Jᵀ, blockwise adj(Σ_PQ); for independent landmarks only P = Q remains (the article's sums)
    rotation = np.kron(np.eye(5), np.array([[0.0, -1.0], [1.0, 0.0]]))
    adj = rotation @ cov_p @ rotation.T
    stack_v = np.concatenate([v.get(P, np.zeros(2)) for P in "ABCDE"])
    stack_w = np.concatenate([wv.get(P, np.zeros(2)) for P in "ABCDE"])
    h = cov_rs[0, 0] / r ** 2 + stack_v @ adj @ stack_v
    j = cov_rs[1, 1] / s ** 2 + stack_w @ adj @ stack_w
    k = cov_rs[0, 1] / (r * s) + stack_v @ adj @ stack_w
    m = np.column_stack([v["X"], wv["X"]])
    det = float(np.linalg.det(m))
    if det == 0 or not np.isfinite(det):
        raise SingularConfigurationError("det M = v_X ∧ w_X = 0: the station is not determined")
    cov = m @ np.array([[j, -k], [-k, h]]) @ m.T / det ** 2
    return {"covariance": cov, "h": float(h), "j": float(j), "k": float(k), "M": m,
            "det_M": det, "v": v, "w": wv}
