"""The normal case of stereo photogrammetry: restitution and its error formulas.

V. Casella, *Teoria degli errori della presa normale*, Pavia 2013 (seed 001).
Normal case: both photos with ω = φ = κ = 0, centres (0, 0, 0) and (B, 0, 0);
then x₁ = −cX/Z, y₁ = −cY/Z, x₂ = −c(X − B)/Z, y₂ = y₁ and the restitution is

    X = B x₁/(x₁ − x₂),   Y = B y₁/(x₁ − x₂),   Z = cB/(x₂ − x₁).

Error formulas for image coordinates of standard deviation σ, with ΔZ = Z − Z₀
(negative for a point below the camera) — the rigorous ones (2), the first-order
propagation of the restitution from x₁, x₂, y₁, and the usual ones (3), which
drop the correlation of X with the parallax (Kraus 2007, eq. 2.7-2):

    σ_X² = (ΔZ/c·σ)² + (ΔZ/c · 1/(B/ΔZ) · x₁/c · √2σ)² [+ (ΔZ/c · 1/(B/ΔZ) · √2σ)² (B/ΔZ)(x₁/c)]
    σ_Y² = (ΔZ/c·σ)² + (ΔZ/c · 1/(B/ΔZ) · y₁/c · √2σ)²
    σ_Z  = |ΔZ/c · 1/(B/ΔZ)| √2σ

(the bracket is in (2) only).  Units: lengths in any one unit; σ and c in the
units of x, y.
"""

from __future__ import annotations

import numpy as np

from adjust.errors import ProblemError

from .collinearity import rotation

__all__ = ["normal_case", "restitution", "normal_restitution", "rigorous_errors", "usual_errors",
           "weighted_mean_errors", "overlap_limits", "precision_table", "adjusted_errors", "STRATEGIES"]


def normal_case(base):
    """Exterior orientations (X0, Y0, Z0, ω, φ, κ) of the normal case: centres (0,0,0) and (B,0,0)."""
    return np.zeros(6), np.array([float(base), 0, 0, 0, 0, 0])


def _ray(exterior, c, x, y):
    r = rotation(*exterior[3:])
    d = r @ np.array([x, y, -c])          # the ray R (x, y, −c) in object space
    return d[0] / d[2], d[1] / d[2]       # the source's K_x, K_y


def restitution(exterior1, exterior2, c, xy1, xy2):
    """Space intersection of the source ("equazioni della restituzione"): (X, Y⁽¹⁾, Y⁽²⁾, Z).

    X = X₀₁ + (Z − Z₀₁) K_x1, Z = (X₀₂ − X₀₁ − Z₀₂ K_x2 + Z₀₁ K_x1)/(K_x1 − K_x2),
    K_x = (R₁₁x + R₁₂y − R₁₃c)/(R₃₁x + R₃₂y − R₃₃c), K_y likewise with row 2.
    """
    e1, e2 = np.asarray(exterior1, float), np.asarray(exterior2, float)
    kx1, ky1 = _ray(e1, c, *xy1)
    kx2, ky2 = _ray(e2, c, *xy2)
    z = (e2[0] - e1[0] - e2[2] * kx2 + e1[2] * kx1) / (kx1 - kx2)
    return (e1[0] + (z - e1[2]) * kx1, e1[1] + (z - e1[2]) * ky1, e2[1] + (z - e2[2]) * ky2, z)


def normal_restitution(x1, y1, x2, y2, base, c):
    """(X, Y⁽¹⁾, Y⁽²⁾, Z) of the normal case."""
    p = x1 - x2
    return base * x1 / p, base * y1 / p, base * y2 / p, c * base / (x2 - x1)


def rigorous_errors(x1, y1, dz, base, c, sigma):
    """(σ_X, σ_Y, σ_Z) by the rigorous formulas (2) of the source; ``dz`` = ΔZ = Z − Z₀ (signed)."""
    k, b = dz / c, base / dz
    sx2 = (k * sigma) ** 2 + (k / b * x1 / c * np.sqrt(2) * sigma) ** 2 \
        + (k / b * np.sqrt(2) * sigma) ** 2 * b * x1 / c
    sy2 = (k * sigma) ** 2 + (k / b * y1 / c * np.sqrt(2) * sigma) ** 2
    return np.sqrt(sx2), np.sqrt(sy2), np.abs(k / b) * np.sqrt(2) * sigma


def usual_errors(x1, y1, dz, base, c, sigma):
    """(σ_X, σ_Y, σ_Z) by the usual formulas (3) (Kraus 2.7-2): (2) without the cross term."""
    k, b = dz / c, base / dz
    sx = np.sqrt((k * sigma) ** 2 + (k / b * x1 / c * np.sqrt(2) * sigma) ** 2)
    sy = np.sqrt((k * sigma) ** 2 + (k / b * y1 / c * np.sqrt(2) * sigma) ** 2)
    return sx, sy, np.abs(k / b) * np.sqrt(2) * sigma


def overlap_limits(overlap, frame):
    """(a, b) of x₁ over the stereo model: x₁ ∈ [(0.5 − R_f)·l, 0.5·l] (the source: −0.1 l … 0.5 l at 60 %)."""
    return (0.5 - overlap) * frame, 0.5 * frame


def weighted_mean_errors(dz, base, c, sigma, overlap, frame):
    """The source's weighted means (4)–(5) of the usual σ_X(x₁), σ_Y(y₁) over the model, weight x₁.

    σ_X = (Zσ/c) √(1 + (√2/((B/Z) c))² (b² + a²)/2), x₁ ∈ [a, b] = overlap_limits;
    σ_Y is the same final expression with y₁ ∈ [−l/2, l/2], as the source writes
    it.  Note: with the weight y₁ over a symmetric range the source's mean is
    0/0; its final expression equals σ_Y at the frame edge y₁ = ±l/2, the
    maximum.  (For σ_X the weight x₁ is negative on [a, 0].)  σ_Z is constant.
    """
    k = abs(dz) / c
    g = np.sqrt(2) / (abs(base / dz) * c)
    a, b = overlap_limits(overlap, frame)
    half = frame / 2
    sx = k * sigma * np.sqrt(1 + g ** 2 * (b * b + a * a) / 2)
    sy = k * sigma * np.sqrt(1 + g ** 2 * (half * half + half * half) / 2)
    return sx, sy, k / abs(base / dz) * np.sqrt(2) * sigma


#: Strategies of :func:`precision_table` (see docs/stereo.md).
STRATEGIES = ("printed", "100mm", "maximum", "weighted-mean", "adjustment")


def adjusted_errors(x1, y1, dz, base, c, sigma):
    """σ_X, σ_Y, σ_Z of the point imaged at (x₁, y₁) by the full adjustment of (x₁, y₁, x₂, y₂)."""
    from adjust.engine.adjustment import Adjustment
    from adjust.engine.model import ObservationGroup
    from adjust.engine.parameters import ParameterBlock

    from .collinearity import FramePhoto

    point = np.array([-x1 * dz / c, -y1 * dz / c, dz])          # from x₁ = −cX/Z, y₁ = −cY/Z
    e1, e2 = normal_case(base)
    model = FramePhoto(1)
    blocks = [ParameterBlock("photo1", e1, ("X0", "Y0", "Z0", "omega", "phi", "kappa"), "fixed"),
              ParameterBlock("photo2", e2, ("X0", "Y0", "Z0", "omega", "phi", "kappa"), "fixed"),
              ParameterBlock("interior", [c], ("c",), "fixed"),
              ParameterBlock("point", point, ("X", "Y", "Z"))]
    groups = [ObservationGroup(f"photo{k}", model, (f"photo{k}", "interior", "point"),
                               model.predict(e, np.array([c]), point), sigma ** 2 * np.eye(2), ("x", "y"))
              for k, e in ((1, e1), (2, e2))]
    cov = Adjustment(blocks, groups).solve().covariance("point")
    return tuple(np.sqrt(np.diag(cov)))


def precision_table(focal, overlap, frame, sigma, photo_scales, strategy="printed", grid=9):
    """Expected precision of a normal-case stereo model for each photo scale (seed 001, Esempi 1–3).

    Parameters
    ----------
    focal, frame, sigma : float
        Principal distance c, frame side l and image-coordinate σ, all in mm.
    overlap : float
        Forward overlap R_f (0.6 = 60 %); the base is B = (1 − R_f)·l·scale.
    photo_scales : sequence of float
        Scale numbers m (1 : m); the flying height is H = c·m.
    strategy : {"printed", "maximum", "weighted-mean", "adjustment"}
        ``printed``: the rigorous formulas (2) with ΔZ = +H and x₁ = y₁ = 100 mm —
        what reproduces the source's three tables digit for digit (its heading
        says "weighted mean"; see docs/stereo.md); with the sign of ΔZ = Z − Z₀
        = −H that (2) requires, this is the error at x₁ = −100 mm, on the far side
        of the first photo, outside the stereo model.
        ``100mm``: (2) with ΔZ = −H at x₁ = y₁ = 100 mm (the source's strategy 1,
        "errore massimo ... io uso spesso 100 mm" — which, for σX, lies near the
        *minimum* of (2), at x₁ = p/2).
        ``maximum``: the largest values of (2) over the model area
        (x₁ ∈ [(0.5 − R_f) l, l/2], y₁ ∈ [−l/2, l/2]).
        ``weighted-mean``: the source's (4)–(5) (σY: its final expression, which
        is σY at the frame edge; see :func:`weighted_mean_errors`).
        ``adjustment``: the full adjustment of (x₁, y₁, x₂, y₂), root mean square
        of σ over a ``grid`` × ``grid`` grid of the model area.

    Returns
    -------
    list of dict
        ``photo_scale``, ``flying_height_m``, ``base_m``, ``sigma_x_m``, ``sigma_y_m``, ``sigma_z_m``.
    """
    if strategy not in STRATEGIES:
        raise ProblemError(f"unknown strategy {strategy!r}; choose one of {', '.join(STRATEGIES)}")
    rows = []
    for scale in photo_scales:
        height, base = focal * scale, (1 - overlap) * frame * scale          # mm
        if strategy == "printed":
            errors = rigorous_errors(100.0, 100.0, +height, base, focal, sigma)
        elif strategy == "100mm":
            errors = rigorous_errors(100.0, 100.0, -height, base, focal, sigma)
        elif strategy == "maximum":
            a, b = overlap_limits(overlap, frame)
            x1 = np.linspace(a, b, 201)
            errors = (np.max(rigorous_errors(x1, 0.0, -height, base, focal, sigma)[0]),
                      rigorous_errors(0.0, frame / 2, -height, base, focal, sigma)[1],
                      rigorous_errors(0.0, 0.0, -height, base, focal, sigma)[2])
        elif strategy == "weighted-mean":
            errors = weighted_mean_errors(-height, base, focal, sigma, overlap, frame)
        else:
            a, b = overlap_limits(overlap, frame)
            grid_errors = np.array([adjusted_errors(x1, y1, -height, base, focal, sigma)
                                    for x1 in np.linspace(a, b, grid)
                                    for y1 in np.linspace(-frame / 2, frame / 2, grid)])
            errors = tuple(np.sqrt(np.mean(grid_errors ** 2, axis=0)))
        rows.append({"photo_scale": float(scale), "flying_height_m": height / 1000, "base_m": base / 1000,
                     "sigma_x_m": float(errors[0]) / 1000, "sigma_y_m": float(errors[1]) / 1000,
                     "sigma_z_m": float(errors[2]) / 1000})
    return rows
