"""The precision map of a normal-case stereo model (seed 001, "Dipendenza dal posto").

σX and σY depend on where the point is imaged (x₁, y₁); σZ does not in the
normal case.  The map draws the three over the stereo model (the overlap of the
two footprints, both outlined), by the rigorous formulas (2) with the signed
ΔZ = Z − Z₀ — so its σX is *not* the printed tables' column, which (2) gives with
ΔZ = +H (see docs/stereo.md) — or by the full adjustment.
"""

from __future__ import annotations

import numpy as np

from adjust.errors import ProblemError
from adjust.models.stereo import adjusted_errors, overlap_limits, rigorous_errors

__all__ = ["precision_map"]


def precision_map(focal, overlap, frame, sigma, photo_scale, method="rigorous", grid=41, ax=None):
    """Draw σX, σY, σZ [m] over the model area; returns the matplotlib figure.

    Parameters
    ----------
    focal, frame, sigma : float
        c, l and σ in mm.
    overlap : float
        Forward overlap R_f.
    photo_scale : float
        Scale number m of the photos.
    method : {"rigorous", "adjustment"}
        The rigorous formulas (2) (x₁, x₂, y₁), or the full adjustment of
        (x₁, y₁, x₂, y₂) at each grid point (slower).
    """
    import matplotlib
    if ax is None:
        matplotlib.use("Agg", force=False)
    import matplotlib.pyplot as plt
    from matplotlib.patches import Rectangle

    height, base = focal * photo_scale, (1 - overlap) * frame * photo_scale   # mm
    a, b = overlap_limits(overlap, frame)
    x1 = np.linspace(a, b, grid)
    y1 = np.linspace(-frame / 2, frame / 2, grid)
    gx, gy = np.meshgrid(x1, y1)
    if method == "rigorous":
        sx, sy, sz = rigorous_errors(gx, gy, -height, base, focal, sigma)
        sz = np.broadcast_to(sz, gx.shape)
    elif method == "adjustment":
        values = np.array([adjusted_errors(u, v, -height, base, focal, sigma) for u, v in zip(gx.ravel(), gy.ravel())])
        sx, sy, sz = (values[:, k].reshape(gx.shape) for k in range(3))
    else:
        raise ProblemError(f"unknown method {method!r}")
    ground = photo_scale / 1000.0                       # image mm → ground m
    fig, axes = plt.subplots(1, 3, figsize=(16, 4.4), constrained_layout=True)
    footprint = frame * ground
    for axis, values, name in zip(axes, (sx, sy, sz), ("σX", "σY", "σZ")):
        low, high = float(np.min(values)) / 1000, float(np.max(values)) / 1000
        if high - low <= 1e-6 * high:   # constant (σZ of the normal case): one colour and its value
            axis.contourf(gx * ground, gy * ground, np.zeros_like(values), levels=[-1, 1], colors=["#3b528b"])
            axis.text(0.5 * (a + b) * ground, 0, f"{name} = {high:.3f} m\neverywhere", ha="center", va="center",
                      color="white", fontsize=10)
        else:
            levels = np.linspace(low, high, 12)
            filled = axis.contourf(gx * ground, gy * ground, values / 1000, levels=levels, cmap="viridis")
            axis.contour(gx * ground, gy * ground, values / 1000, levels=levels, colors="k", linewidths=0.4)
            fig.colorbar(filled, ax=axis, label=f"{name} [m]", shrink=0.8, format="%.3f")
        for centre, style in ((0.0, "-"), (base / 1000, "--")):
            axis.add_patch(Rectangle((centre - footprint / 2, -footprint / 2), footprint, footprint, fill=False,
                                     linestyle=style, edgecolor="0.3", label="footprint"))
        axis.add_patch(Rectangle((a * ground, -footprint / 2), (b - a) * ground, footprint, fill=False,
                                 linewidth=2.0, edgecolor="crimson", label="stereo model (overlap)"))
        axis.plot([0, base / 1000], [0, 0], "w^", markeredgecolor="k", markersize=7)
        axis.set_xlim(-footprint / 2 - 0.05 * footprint, base / 1000 + footprint / 2 + 0.05 * footprint)
        axis.set_ylim(-footprint / 2 - 0.05 * footprint, footprint / 2 + 0.05 * footprint)
        axis.set_aspect("equal")
        axis.set_title(f"{name} over the model, 1:{photo_scale:.0f}")
        axis.set_xlabel("X [m] (flight direction)")
    axes[0].set_ylabel("Y [m]")
    fig.suptitle(f"Normal case: c = {focal:g} mm, R_f = {overlap:g}, l = {frame:g} mm, σ = {sigma:g} mm — "
                 f"{'rigorous formulas (2)' if method == 'rigorous' else 'adjustment of x1, y1, x2, y2'}")
    return fig
