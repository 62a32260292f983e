"""Initial values for a stack of one-photo problems, vectorised over the problems.

* :func:`closed_form_stations` — the article's closed form (the fourth
  intersection of the two Chasles conics) in the given labelling, as
  :func:`adjust.models.chasles_station` computes it for its first labelling;
* :func:`fit_cameras` — κ, c, u0 at a known station (the linear fit of
  :func:`adjust.models.fit_camera`, or κ of :func:`adjust.models.fit_orientation`
  for a calibrated photo), with the score :func:`adjust.location.initial.initial_station`
  accepts a start by: all landmarks in front, and the median absolute
  reprojection error.

A problem whose labelling is degenerate gets NaN: the caller falls back to the
single path's search (:func:`adjust.location.initial.initial_station`).
"""

from __future__ import annotations

import numpy as np

from adjust.models.chasles import CUBIC_DIRECTIONS as _DIRECTIONS
from adjust.models.geometry import COINCIDENT, wedge

from adjust.kernels.gauss_newton import spd_inverse

__all__ = ["closed_form_stations", "fit_cameras", "expected_error", "initial_values", "NULL_SHIFT", "SETTLED"]

#: The shift δ = NULL_SHIFT·trace(G) added to the Gram matrix G of the camera fit, so that G + δI stays
#: positive definite when the data are exactly consistent (λ₁ = 0).
NULL_SHIFT = 1e-14
#: Change of the unit null vector between two inverse iterations below which it has settled.
SETTLED = 1e-12



def _second_root(a, b, c, k, p, q, direction):
    """N, D (one per problem and direction) of the conic through A, B, C, K with r = p/q (see chasles.py)."""
    ac, ak, ab, bk, bc = c - a, k - a, b - a, k - b, c - b
    w_ac = wedge(direction, ac[:, None, :])
    w_ak = wedge(direction, ak[:, None, :])
    numerator = q[:, None] * w_ac * wedge(ab, ak)[:, None] - p[:, None] * w_ak * wedge(ab, ac)[:, None]
    denominator = (q[:, None] * w_ac * wedge(direction, bk[:, None, :])
                   - p[:, None] * w_ak * wedge(direction, bc[:, None, :]))
    return numerator, denominator


def closed_form_stations(landmarks, u):
    """Stations (B, 2) from five landmarks (B, 5, 2) and their image coordinates (B, 5); NaN if degenerate.

    The conics (A,B,C,D; r) and (A,B,C,E; s) meet at A, B, C and X; on the line
    X = A + t·d their second roots agree where the cubic N_D D_E − N_E D_D
    = (AB∧d)(AC∧d)(g∧d) vanishes, so the direction g of X is the linear
    least-squares fit over 24 directions and X = A + t(g)·g (seed 000, §1).
    """
    a, b, c, d, e = (landmarks[:, i] for i in range(5))
    ua, ub, uc, ud, ue = (u[:, i] for i in range(5))
    r_p, r_q = (uc - ua) * (ud - ub), (uc - ub) * (ud - ua)
    s_p, s_q = (uc - ua) * (ue - ub), (uc - ub) * (ue - ua)
    with np.errstate(all="ignore"):
        n1, d1 = _second_root(a, b, c, d, r_p, r_q, _DIRECTIONS)
        n2, d2 = _second_root(a, b, c, e, s_p, s_q, _DIRECTIONS)
        cubic = n1 * d2 - n2 * d1
        known = wedge((b - a)[:, None, :], _DIRECTIONS) * wedge((c - a)[:, None, :], _DIRECTIONS)    # (B, 24)
        # cubic = known · (g ∧ d) = known · (g_x d_y − g_y d_x): linear in g
        system = known[..., None] * np.column_stack([_DIRECTIONS[:, 1], -_DIRECTIONS[:, 0]])[None]
        normal = np.swapaxes(system, 1, 2) @ system
        g = np.linalg.solve(normal, np.einsum("bki,bk->bi", system, cubic)[..., None])[..., 0]
        g = g / np.linalg.norm(g, axis=1)[:, None]
        n1, d1 = _second_root(a, b, c, d, r_p, r_q, g[:, None, :])
        n2, d2 = _second_root(a, b, c, e, s_p, s_q, g[:, None, :])
        t = np.where(np.abs(d1[:, 0]) >= np.abs(d2[:, 0]), n1[:, 0] / d1[:, 0], n2[:, 0] / d2[:, 0])
        station = a + t[:, None] * g
    degenerate = ((ua == ub) | (ub == uc) | (ua == uc) | (ud == ue) | ~np.all(np.isfinite(station), axis=1)
                  | (np.min(np.linalg.norm(landmarks - station[:, None, :], axis=2), axis=1)
                     < COINCIDENT * np.ptp(landmarks.reshape(len(u), -1), axis=1)))
    station[degenerate] = np.nan
    return station


def fit_cameras(landmarks, u, station, focal=None, principal_point=None):
    """κ, c, u0 at the given stations, and the start's score (all in front, median |error|).

    ``focal`` None: projective, the homogeneous fit u_i (q·d_i) = p·d_i of
    :func:`adjust.models.fit_camera`; otherwise calibrated, κ the circular mean of θ_i + atan((u_i − u0)/c).
    """
    with np.errstate(all="ignore"):
        d = landmarks - station[:, None, :]
        rays = d / np.linalg.norm(d, axis=2)[..., None]
        if focal is None:
            # u_i (q·d_i) = p·d_i: fit_camera takes the null vector (q, p) of this n × 4 system by SVD.  Here:
            # the linear fit with q = a0 + μ a0⊥ (a0 the mean ray; the landmarks are in front, q·a0 = λ > 0),
            # then inverse iterations with the 4×4 Gram matrix G — each shrinks the distance to G's smallest
            # eigenvector (the SVD's) by λ₁/λ₂ ≪ 1: the same start as the single path, at half the cost
            shift = u.mean(axis=1)
            scale = np.maximum(np.ptp(u, axis=1), 1.0)
            uu = (u - shift[:, None]) / scale[:, None]
            mean = rays.mean(axis=1)
            mean = mean / np.linalg.norm(mean, axis=1)[:, None]
            rx, ry = rays[..., 0], rays[..., 1]
            on_axis = rx * mean[:, 0:1] + ry * mean[:, 1:2]
            off_axis = ry * mean[:, 0:1] - rx * mean[:, 1:2]                    # d·a0⊥, a0⊥ = (−a0_y, a0_x)
            linear = np.stack([uu * off_axis, -rx, -ry], axis=-1)                               # (B, n, 3)
            solution = (spd_inverse(np.swapaxes(linear, 1, 2) @ linear)
                        @ (np.swapaxes(linear, 1, 2) @ (-uu * on_axis)[..., None]))[..., 0]
            null = np.concatenate([mean + solution[:, 0:1] * np.column_stack([-mean[:, 1], mean[:, 0]]),
                                   solution[:, 1:]], axis=1)
            system = np.concatenate([uu[..., None] * rays, -rays], axis=2)                      # (B, n, 4)
            gram = np.swapaxes(system, 1, 2) @ system
            # a tiny shift keeps G + δI positive definite when the data are exactly consistent (λ₁ = 0)
            inverse = spd_inverse(gram + NULL_SHIFT * np.einsum("bii->b", gram)[:, None, None] * np.eye(4))
            for _ in range(2):
                previous = null
                null = (inverse @ null[..., None])[..., 0]
                null = null / np.linalg.norm(null, axis=1)[:, None]
                null = null * np.sign(np.einsum("bi,bi->b", null, previous))[:, None]
            # where λ₁/λ₂ is not small (an inconsistent start) the iteration has not settled: LAPACK's eigh there
            unsettled = np.flatnonzero(~(np.linalg.norm(null - previous, axis=1) < SETTLED))
            if unsettled.size:
                finite_gram = np.where(np.isfinite(gram[unsettled]), gram[unsettled], 0.0)
                null[unsettled] = np.linalg.eigh(finite_gram)[1][..., 0]
            finite = np.all(np.isfinite(null), axis=1) & np.all(np.isfinite(gram), axis=(1, 2))
            q, p = null[:, :2], null[:, 2:]
            flip = np.sum(np.einsum("bni,bi->bn", rays, q) > 0, axis=1) < u.shape[1] / 2
            q[flip], p[flip] = -q[flip], -p[flip]
            lam = np.linalg.norm(q, axis=1)
            axis = q / lam[:, None]
            across = np.column_stack([axis[:, 1], -axis[:, 0]])
            kappa = np.arctan2(axis[:, 1], axis[:, 0])
            c = np.einsum("bi,bi->b", p, across) / lam * scale
            u0 = np.einsum("bi,bi->b", p, axis) / lam * scale + shift
            kappa[~finite] = c[~finite] = u0[~finite] = np.nan
        else:
            c, u0 = np.asarray(focal, float), np.asarray(principal_point, float)
            theta = np.arctan2(d[..., 1], d[..., 0]) + np.arctan((u - u0[:, None]) / c[:, None])
            kappa = np.arctan2(np.mean(np.sin(theta), axis=1), np.mean(np.cos(theta), axis=1))
        cos, sin = np.cos(kappa)[:, None], np.sin(kappa)[:, None]
        along = d[..., 0] * cos + d[..., 1] * sin
        predicted = u0[:, None] + c[:, None] * (d[..., 0] * sin - d[..., 1] * cos) / along
        error = np.median(np.abs(u - predicted), axis=1)
    in_front = np.all(along > 0, axis=1)
    return kappa, c, u0, in_front, np.where(np.isfinite(error), error, np.inf)


def expected_error(landmarks, station, kappa, c, u_covariance, landmark_covariance):
    """Median σ of the reprojection errors a correct start leaves, per problem (B,).

    σ_i² = Σ_u,ii + g_iᵀ Σ_P,i g_i, g_i = ∂u_i/∂P_i = −c sec²(κ − θ_i) (−d_y, d_x)/ρ_i²: the image
    noise and the map noise carried into the image, as :func:`adjust.location.initial.initial_station` takes it.
    """
    with np.errstate(all="ignore"):
        d = landmarks - station[:, None, :]
        cos, sin = np.cos(kappa)[:, None], np.sin(kappa)[:, None]
        tangent = (d[..., 0] * sin - d[..., 1] * cos) / (d[..., 0] * cos + d[..., 1] * sin)
        rho2 = np.einsum("bni,bni->bn", d, d)
        g = (-c[:, None] * (1 + tangent ** 2) / rho2)[..., None] * np.stack([-d[..., 1], d[..., 0]], axis=-1)
        variance = np.einsum("bii->bi", u_covariance) + np.einsum("bni,bnij,bnj->bn", g, landmark_covariance, g)
        return np.sqrt(np.median(variance, axis=1))


def initial_values(u, u_covariance, landmarks, landmark_covariance, xy0=None, focal=None, principal_point=None):
    """(station, κ, interior (c, u0), accepted) of :func:`adjust.batch.many.prepare_stack`, vectorised with numpy.

    Stations: ``xy0`` where finite, else the closed form on the first five landmarks; the camera from
    :func:`fit_cameras`; accepted: given, or all landmarks in front with a median reprojection error
    within :func:`expected_error`.
    """
    count, n = u.shape
    station = np.full((count, 2), np.nan) if xy0 is None else np.array(xy0, dtype=float)
    given = np.all(np.isfinite(station), axis=1)
    todo = np.flatnonzero(~given)
    if n >= 5 and todo.size:
        station[todo] = closed_form_stations(landmarks[todo, :5], u[todo, :5])
    kappa, c, u0, in_front, error = fit_cameras(landmarks, u, station, focal, principal_point)
    noise = expected_error(landmarks, station, kappa, c, u_covariance, landmark_covariance)
    return station, kappa, np.column_stack([c, u0]), given | (in_front & (error <= noise))
