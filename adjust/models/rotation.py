"""Rotations of a frame camera: the rotation vector, and the two attitude conventions.

A camera's attitude is one rotation matrix R (camera → world): its columns are
the camera's image-right axis r, image-up axis w and the axis −f that points
back from the image through the projection centre (f is the viewing direction),

    R = (r  w  −f),      q = Rᵀ (X − S),      x = −c q₁/q₃,  y = −c q₂/q₃,

the collinearity equations of the positive photo (seed 001, eq. 1; Wolf,
Dewitt & Wilkinson, *Elements of Photogrammetry*, 4th ed., 2014, §10.4, whose
M = Rᵀ).  Angles only *report* R; the adjustment moves R by a rotation vector
(:func:`exp_rotation`), which has no gimbal lock.

``omega-phi-kappa`` (aerial photogrammetry)
    R = R_x(ω) R_y(φ) R_z(κ), i.e. Wolf's M = R_κ R_φ R_ω = Rᵀ: sequential
    counter-clockwise rotations (seen from the positive end of the axis) of the
    camera frame about x, the once-rotated y′ and the twice-rotated z″, from
    the camera frame aligned with the world's (x east, y north, z up: a
    vertical photo, image x east, y north).  Locks at φ = ±90° (a horizontal view).
``heading-pitch-roll`` (terrestrial photos, :func:`camera_axes`)
    f = (cos τ cos κ, cos τ sin κ, sin τ), heading κ counter-clockwise from +x,
    pitch τ up; r turned from (sin κ, −cos κ, 0) by the roll ρ about f.  Locks
    at τ = ±90° (a vertical photo).
"""

from __future__ import annotations

import numpy as np

from .collinearity import rotation as omega_phi_kappa_rotation
from .collinearity import rotation_derivatives as omega_phi_kappa_derivatives

__all__ = ["ATTITUDES", "ANGLE_LABELS", "camera_axes", "skew", "exp_rotation", "right_jacobian",
           "rotation_axes", "rotation_vector_axes", "attitude_rotation",
           "attitude_angles", "angle_jacobian"]

#: The attitude conventions a frame photo reports its rotation in (the names of the problem file).
ATTITUDES = ("heading-pitch-roll", "omega-phi-kappa")
#: Labels of the angles of each convention, as reported (in degrees: ``<label>_deg``).
ANGLE_LABELS = {"heading-pitch-roll": ("heading", "pitch", "roll"), "omega-phi-kappa": ("omega", "phi", "kappa")}
#: |θ| [rad] below which exp and the right Jacobian use their Taylor series (error ≪ 1e-16).
SMALL_ANGLE = 1e-5


def camera_axes(heading, pitch, roll):
    """Unit vectors f (forward), r (right), w (up) and their derivatives w.r.t. (κ, τ, ρ).

    Returns ``(f, r, w)`` and ``(df, dr, dw)``, each d* a (3, 3) array whose rows are
    ∂/∂κ, ∂/∂τ, ∂/∂ρ.
    """
    ck, sk, ct, st, cr, sr = (np.cos(heading), np.sin(heading), np.cos(pitch), np.sin(pitch),
                              np.cos(roll), np.sin(roll))
    f = np.array([ct * ck, ct * sk, st])
    df = np.array([[-ct * sk, ct * ck, 0.0], [-st * ck, -st * sk, ct], [0.0, 0.0, 0.0]])
    r0 = np.array([sk, -ck, 0.0])
    dr0 = np.array([[ck, sk, 0.0], [0.0, 0.0, 0.0], [0.0, 0.0, 0.0]])
    w0 = np.cross(r0, f)
    dw0 = np.array([np.cross(dr0[i], f) + np.cross(r0, df[i]) for i in range(3)])
    r = cr * r0 + sr * w0
    w = -sr * r0 + cr * w0
    dr = cr * dr0 + sr * dw0
    dw = -sr * dr0 + cr * dw0
    dr[2], dw[2] = w, -r                    # ∂/∂ρ
    return (f, r, w), (df, dr, dw)


def skew(v):
    """[v]×, the matrix of the cross product: [v]× a = v × a; of a stack of vectors (..., 3) the stack (..., 3, 3)."""
    v = np.asarray(v, dtype=float)
    x, y, z = v[..., 0], v[..., 1], v[..., 2]
    zero = np.zeros_like(x)
    return np.stack([np.stack([zero, -z, y], -1), np.stack([z, zero, -x], -1), np.stack([-y, x, zero], -1)], -2)


def _series(theta, small, large):
    """(a, b) of a formula in |θ|² (..., ) with its Taylor series ``small(t²)`` below :data:`SMALL_ANGLE`."""
    t2 = np.sum(theta * theta, axis=-1)
    tiny = t2 < SMALL_ANGLE ** 2
    a_small, b_small = small(t2)
    with np.errstate(divide="ignore", invalid="ignore"):
        a_large, b_large = large(np.sqrt(t2), t2)
    return np.where(tiny, a_small, a_large)[..., None, None], np.where(tiny, b_small, b_large)[..., None, None]


def exp_rotation(theta):
    """exp([θ]×): the rotation by |θ| about θ/|θ| (Rodrigues' formula); of a stack (..., 3) the stack (..., 3, 3)."""
    theta = np.asarray(theta, dtype=float)
    k = skew(theta)
    a, b = _series(theta, lambda t2: (1 - t2 / 6, 0.5 - t2 / 24), lambda t, t2: (np.sin(t) / t, (1 - np.cos(t)) / t2))
    return np.eye(3) + a * k + b * (k @ k)


def right_jacobian(theta):
    """J_r(θ): exp([θ + dθ]×) = exp([θ]×) exp([J_r(θ) dθ]×) + O(dθ²); of a stack (..., 3) the stack (..., 3, 3).

    J_r = I − (1 − cos t)/t² [θ]× + (t − sin t)/t³ [θ]×², t = |θ| (Chirikjian 2012, eq. 10.86);
    regular for t < 2π.
    """
    theta = np.asarray(theta, dtype=float)
    k = skew(theta)
    a, b = _series(theta, lambda t2: (0.5 - t2 / 24, 1 / 6 - t2 / 120),
                   lambda t, t2: ((1 - np.cos(t)) / t2, (t - np.sin(t)) / (t2 * t)))
    return np.eye(3) - a * k + b * (k @ k)


def rotation_axes(rotation):
    """(f, r, w), each (..., 3), of rotations R (..., 3, 3) = (r w −f)."""
    return -rotation[..., :, 2], rotation[..., :, 0], rotation[..., :, 1]


def rotation_vector_axes(reference, theta):
    """(f, r, w) of R = R₀ exp([θ]×) and their derivatives ∂/∂θ_k, over stacks: R₀ (..., 3, 3), θ (..., 3).

    Returns ``(f, r, w)`` (..., 3) and ``(df, dr, dw)`` (..., 3, 3), row k of each the derivative by θ_k:
    ∂R/∂θ_k = R [J_r(θ) e_k]× (J_r :func:`right_jacobian`), R's columns (r, w, −f).
    """
    rotation = reference @ exp_rotation(theta)
    jr = right_jacobian(theta)
    d = rotation[..., None, :, :] @ skew(np.swapaxes(jr, -1, -2))          # (..., k, row, column)
    return rotation_axes(rotation), rotation_axes(d)


def _heading_pitch_roll_rotation(angles):
    (f, r, w), (df, dr, dw) = camera_axes(*angles)
    rotation = np.column_stack([r, w, -f])
    return rotation, [np.column_stack([dr[i], dw[i], -df[i]]) for i in range(3)]


def _rotation_and_derivatives(convention, angles):
    if convention == "omega-phi-kappa":
        return omega_phi_kappa_rotation(*angles), list(omega_phi_kappa_derivatives(*angles))
    if convention == "heading-pitch-roll":
        return _heading_pitch_roll_rotation(angles)
    raise ValueError(f"attitude convention: expected one of {ATTITUDES}, got {convention!r}")


def attitude_rotation(convention, angles):
    """R (camera → world) of the angles [rad] of ``convention`` (see the module docstring)."""
    return _rotation_and_derivatives(convention, angles)[0]


def attitude_angles(convention, rotation):
    """The angles [rad] of ``convention`` of the rotation R; at the convention's lock, the first angle is 0."""
    m = np.asarray(rotation, dtype=float)
    if convention == "omega-phi-kappa":
        phi = np.arcsin(np.clip(m[0, 2], -1.0, 1.0))
        if np.hypot(m[1, 2], m[2, 2]) < SMALL_ANGLE ** 2:           # φ = ±90°: only ω ± κ is defined
            return np.array([0.0, phi, np.arctan2(m[1, 0], m[1, 1])])
        return np.array([np.arctan2(-m[1, 2], m[2, 2]), phi, np.arctan2(-m[0, 1], m[0, 0])])
    if convention == "heading-pitch-roll":
        f, r = -m[:, 2], m[:, 0]
        pitch = np.arcsin(np.clip(f[2], -1.0, 1.0))
        heading = 0.0 if np.hypot(f[0], f[1]) < SMALL_ANGLE ** 2 else np.arctan2(f[1], f[0])
        r0 = np.array([np.sin(heading), -np.cos(heading), 0.0])
        return np.array([heading, pitch, np.arctan2(r @ np.cross(r0, f), r @ r0)])
    raise ValueError(f"attitude convention: expected one of {ATTITUDES}, got {convention!r}")


def angle_jacobian(convention, rotation, theta=None):
    """∂(angles)/∂θ (3, 3) of the angles of R₀ exp([θ]×) = ``rotation`` at θ (default 0: the local rotation vector).

    With ∂R/∂a_k = R [j_k]× (j_k = vee(Rᵀ ∂R/∂a_k)), a small change da moves R by the local rotation vector
    J da, J = (j₁ j₂ j₃); a change dθ moves it by J_r(θ) dθ; so ∂a/∂θ = J⁻¹ J_r(θ).  Singular at the
    convention's lock.
    """
    angles = attitude_angles(convention, rotation)
    r, derivatives = _rotation_and_derivatives(convention, angles)
    local = np.column_stack([_vee(r.T @ d) for d in derivatives])
    return np.linalg.solve(local, right_jacobian(np.zeros(3) if theta is None else theta))


def _vee(k):
    """v of a skew matrix [v]× (antisymmetrised first)."""
    a = 0.5 * (k - k.T)
    return np.array([a[2, 1], a[0, 2], a[1, 0]])
