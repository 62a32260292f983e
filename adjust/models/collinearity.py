"""The collinearity equations of a frame photograph (Casella 2013, eq. 1; Kraus).

For an object point X = (X, Y, Z) and a photo with projection centre
X0 = (X0, Y0, Z0), attitude (ω, φ, κ) and principal distance c, the image
coordinates of the *positive* photo are ::

    x = −c (r11 ΔX + r21 ΔY + r31 ΔZ) / (r13 ΔX + r23 ΔY + r33 ΔZ)
    y = −c (r12 ΔX + r22 ΔY + r32 ΔZ) / (r13 ΔX + r23 ΔY + r33 ΔZ),     Δ = X − X0,

i.e. q = Rᵀ Δ, x = −c q₁/q₃, y = −c q₂/q₃, with the rotation of the source
(seed 001, "Convenzione delle rotazioni"): counter-clockwise ω about x, φ about
the rotated y, κ about the rotated z,

    R = R_x(ω) · R_y(φ) · R_z(κ).

The same model serves space resection (the exterior block free, points fixed or
stochastic), space intersection (exterior fixed, points free) and bundle
adjustment (both free); the interior block (c) may be fixed, free or stochastic.
"""

from __future__ import annotations

import numpy as np

from adjust.engine.model import Model

__all__ = ["rotation", "rotation_derivatives", "FramePhoto"]


def _rx(a):
    c, s = np.cos(a), np.sin(a)
    return np.array([[1, 0, 0], [0, c, -s], [0, s, c]])


def _ry(a):
    c, s = np.cos(a), np.sin(a)
    return np.array([[c, 0, s], [0, 1, 0], [-s, 0, c]])


def _rz(a):
    c, s = np.cos(a), np.sin(a)
    return np.array([[c, -s, 0], [s, c, 0], [0, 0, 1]])


def _drx(a):
    c, s = np.cos(a), np.sin(a)
    return np.array([[0, 0, 0], [0, -s, -c], [0, c, -s]])


def _dry(a):
    c, s = np.cos(a), np.sin(a)
    return np.array([[-s, 0, c], [0, 0, 0], [-c, 0, -s]])


def _drz(a):
    c, s = np.cos(a), np.sin(a)
    return np.array([[-s, -c, 0], [c, -s, 0], [0, 0, 0]])


def rotation(omega, phi, kappa):
    """R = R_x(ω) R_y(φ) R_z(κ) [rad] (seed 001; Kraus)."""
    return _rx(omega) @ _ry(phi) @ _rz(kappa)


def rotation_derivatives(omega, phi, kappa):
    """∂R/∂ω, ∂R/∂φ, ∂R/∂κ."""
    rx, ry, rz = _rx(omega), _ry(phi), _rz(kappa)
    return _drx(omega) @ ry @ rz, rx @ _dry(phi) @ rz, rx @ ry @ _drz(kappa)


class FramePhoto(Model):
    """Image coordinates (x₁, y₁, x₂, y₂, …) of n object points in one frame photo.

    Parameter blocks, in order: ``exterior`` (X0, Y0, Z0, ω, φ, κ) [m, rad],
    ``interior`` (c) [units of x, y], then one (X, Y, Z) block per point.
    Observations are interleaved x, y per point.
    """

    kind = "image point"

    def __init__(self, n_points):
        self.n_points = int(n_points)


    def evaluate(self, exterior, interior, *points):
        centre, angles = exterior[:3], exterior[3:]
        c = interior[0]
        r = rotation(*angles)
        delta = np.vstack(points) - centre                    # (n, 3)
        q = delta @ r                                         # rows: Rᵀ Δ
        x = -c * q[:, 0] / q[:, 2]
        y = -c * q[:, 1] / q[:, 2]
        n = len(points)
        # ∂(x, y)/∂q for each point: (2, 3)
        dq = np.zeros((n, 2, 3))
        dq[:, 0, 0] = -c / q[:, 2]
        dq[:, 1, 1] = -c / q[:, 2]
        dq[:, 0, 2] = c * q[:, 0] / q[:, 2] ** 2
        dq[:, 1, 2] = c * q[:, 1] / q[:, 2] ** 2
        d_point = dq @ r.T                                    # ∂/∂X = ∂/∂q · Rᵀ   (n, 2, 3)
        d_angles = np.stack([dq @ (delta @ dr)[:, :, None] for dr in rotation_derivatives(*angles)],
                            axis=-1)[:, :, 0, :]              # (n, 2, 3)
        exterior_jac = np.concatenate([-d_point, d_angles], axis=2).reshape(2 * n, 6)
        interior_jac = np.column_stack([x / c, y / c]).reshape(2 * n, 1)
        jacobians = [exterior_jac, interior_jac]
        for i in range(n):
            block = np.zeros((2 * n, 3))
            block[2 * i:2 * i + 2] = d_point[i]
            jacobians.append(block)
        return np.column_stack([x, y]).reshape(-1), jacobians

