"""A photograph in a (near-)vertical plane as a one-dimensional camera.

The horizontal image coordinate of a landmark is (issue 2; the 1-D form of the
collinearity equations, Casella 2013 eq. 1, for a vertical image plane)::

    u = u0 + c · tan(κ − θ),      θ = atan2(y_L − y_S, x_L − x_S)

with θ the direction from the station S to the landmark L and κ that of the
optical axis, both counter-clockwise from +x (east); c > 0 is the principal
distance and u0 the principal point, both in the units of u.  u grows to the
right as the photographer sees the scene.  Written without angles,
with a = (cos κ, sin κ) and d = L − S::

    tan(κ − θ) = (d ∧ a) / (a · d).

The *projective* camera has κ, c and u0 unknown (≥ 5 landmarks, the article's
setting); the *calibrated* camera knows c and u0 (≥ 3 landmarks).  They are the
same model with the interior block free or fixed.
"""

from __future__ import annotations

import numpy as np

from adjust.engine.model import Model, dense_jacobian

__all__ = ["HorizontalPhoto", "tangents", "image_coordinates", "jacobian_terms", "core_design", "camera_faults"]


def _offsets(station, landmarks):
    """d = L − S as (d_x, d_y), each (…, n), for stations (…, 2) and landmarks (…, n, 2)."""
    station, landmarks = np.asarray(station, dtype=float), np.asarray(landmarks, dtype=float)
    return landmarks[..., 0] - station[..., None, 0], landmarks[..., 1] - station[..., None, 1]


def _projection(station, kappa, landmarks):
    """(d_x, d_y, a·d, d ∧ a) of each landmark, each (…, n)."""
    dx, dy = _offsets(station, landmarks)
    kappa = np.asarray(kappa, dtype=float)[..., None]
    cos, sin = np.cos(kappa), np.sin(kappa)
    return dx, dy, dx * cos + dy * sin, dx * sin - dy * cos


def tangents(station, kappa, landmarks):
    """(a·d, tan(κ − θ)) of each landmark, each (…, n), vectorised over stacks of photos.

    ``station`` (…, 2) [m], ``kappa`` (…) [rad], ``landmarks`` (…, n, 2) [m]; with a = (cos κ, sin κ)
    and d = L − S, a·d = ρ cos(κ − θ) (> 0: the landmark is in front) and
    tan(κ − θ) = (d ∧ a)/(a·d) = (d_x sin κ − d_y cos κ)/(d_x cos κ + d_y sin κ).
    """
    _, _, along, across = _projection(station, kappa, landmarks)
    return along, across / along


def image_coordinates(station, kappa, principal_distance, principal_point, landmarks):
    """u = u0 + c · tan(κ − θ) = u0 + c (d ∧ a)/(a·d) of each landmark (…, n); c, u0 (…) in the units of u."""
    _, _, along, across = _projection(station, kappa, landmarks)
    return (np.asarray(principal_point, dtype=float)[..., None]
            + np.asarray(principal_distance, dtype=float)[..., None] * across / along)


def jacobian_terms(station, kappa, principal_distance, landmarks):
    """(tan(κ − θ), ∂u/∂κ, g) of each landmark: the Jacobian of u = u0 + c·tan(κ − θ), over stacks.

    ∂u/∂κ = c sec²(κ − θ) (…, n); g = ∂u/∂L = c sec²(κ − θ) (d_y, −d_x)/ρ² (…, n, 2), since
    ∂θ/∂L = (−d_y, d_x)/ρ²; the station's row is −g, ∂u/∂c = tan(κ − θ), ∂u/∂u0 = 1.
    """
    dx, dy, along, across = _projection(station, kappa, landmarks)
    tangent = across / along
    c_secant2 = np.asarray(principal_distance, dtype=float)[..., None] * (1.0 + tangent ** 2)
    factor = c_secant2 / (dx * dx + dy * dy)
    return tangent, c_secant2, np.stack([factor * dy, -factor * dx], axis=-1)


def core_design(tangent, c_secant2, g, interior_free):
    """The rows of u's Jacobian by the core unknowns (x, y, κ[, c, u0]): [−g, c sec²(κ − θ)[, tan(κ − θ), 1]]
    (…, n, 3 or 5), from the terms of :func:`jacobian_terms`; the interior's columns when it is free."""
    columns = [-g[..., 0], -g[..., 1], c_secant2]
    if interior_free:
        columns += [tangent, np.ones_like(tangent)]
    return np.stack(columns, axis=-1)


def camera_faults(station, kappa, principal_distance, landmarks):
    """(mirrored (…) bool, behind (…, n) bool): what makes a camera no photograph, over stacks.

    Mirrored: not c > 0; behind: not a·d > 0 (a landmark on the image plane, or an undefined
    direction, counts as behind).  Both satisfy the equations — tan(κ − θ) has period π, and a
    projective camera (κ, c, u0 free) is any homography of the pencil of rays, whose pole can fall
    among the landmarks — but no photograph was taken so.
    """
    with np.errstate(all="ignore"):
        along, _ = tangents(station, kappa, landmarks)
    return ~(np.asarray(principal_distance, dtype=float) > 0), ~(along > 0)


class HorizontalPhoto(Model):
    """Image coordinates u of ``n`` landmarks in one photo.

    Parameter blocks, in order: ``station`` (x, y) [m], ``orientation`` (κ)
    [rad], ``interior`` (c, u0) [image units], then one block (x, y) [m] per
    landmark, in the order of the observations.
    """

    kind = "image coordinate"

    def __init__(self, n_landmarks):
        self.n_landmarks = int(n_landmarks)

    def stack_key(self):
        """Photos of one number of landmarks are evaluated together (:meth:`evaluate_stack`)."""
        return self.n_landmarks

    def predict(self, station, orientation, interior, *landmarks):
        return self._predict(station, orientation[0], interior, np.vstack(landmarks))

    def predict_stack(self, station, orientation, interior, *landmarks):
        """u of B photos of n landmarks each (blocks stacked (B, k)): (B, n)."""
        return self._predict(station, orientation[:, 0], interior, np.stack(landmarks, axis=1))

    @staticmethod
    def _predict(station, kappa, interior, points):
        """u of one photo (points (n, 2)) or of a stack (points (B, n, 2), the other blocks (B, k))."""
        interior = np.asarray(interior, dtype=float)
        return image_coordinates(station, kappa, interior[..., 0], interior[..., 1], points)

    def check(self, station, orientation, interior, *landmarks):
        """A principal distance c ≤ 0 (a mirrored camera) and the landmarks behind the camera
        (:func:`camera_faults`), as ``[(None or landmark index, reason), …]``."""
        c, points = float(interior[0]), np.vstack(landmarks)
        mirrored, behind = camera_faults(station, orientation[0], c, points)
        problems = [(None, f"principal distance c = {c:.4g} ≤ 0 (a mirrored camera)")] if mirrored else []
        if np.any(behind):
            dx, dy = _offsets(station, points)
            off = np.degrees(np.angle(np.exp(1j * (orientation[0] - np.arctan2(dy, dx)))))      # κ − θ
            problems += [(int(i), f"{off[i]:+.1f}° off the optical axis: behind the camera")
                         for i in np.flatnonzero(behind)]
        return problems

    def evaluate_rows(self, station, orientation, interior, *landmarks):
        """u and its Jacobian, each landmark's block on its own row only (O(n) for n landmarks)."""
        return self._evaluate(station, orientation[0], interior, np.vstack(landmarks))

    def evaluate_stack(self, station, orientation, interior, *landmarks):
        """:meth:`evaluate_rows` of B photos of n landmarks each (blocks stacked (B, k)), in one call."""
        return self._evaluate(station, orientation[:, 0], interior, np.stack(landmarks, axis=1))

    @staticmethod
    def _evaluate(station, kappa, interior, points):
        """u and the rows of :meth:`evaluate_rows`, for one photo (points (n, 2)) or a stack ((B, n, 2))."""
        interior = np.asarray(interior, dtype=float)
        c, u0 = interior[..., 0], interior[..., 1]
        tangent, c_secant2, du_dl = jacobian_terms(station, kappa, c, points)
        jacobians = [(None, -du_dl),                                                   # station
                     (None, c_secant2[..., None]),                                     # κ
                     (None, np.stack([tangent, np.ones_like(tangent)], axis=-1))]     # c, u0
        jacobians += [(np.array([i]), du_dl[..., i:i + 1, :]) for i in range(points.shape[-2])]
        return u0[..., None] + c[..., None] * tangent, jacobians

    def evaluate(self, *blocks):
        predicted, jacobians = self.evaluate_rows(*blocks)
        return predicted, [dense_jacobian(rows, jacobian, predicted.size) for rows, jacobian in jacobians]
