"""The map of a solution (the article's figures 4 and 5) and the residuals of each photo.

:func:`plot_solution` draws, in the plane of the adjustment (x east, y north, m):
the landmarks with their ids and a-priori error ellipses, the rays station →
landmark (one line style and colour per photo, so that they part in grey-scale
too), the station with its standard and confidence ellipses and the pedal curve
σ(θ) — the article's "glòbul" (seed 000, §5) — a scale bar and a north arrow,
and, for one projective photo with five landmarks, the two Chasles conics of
the closed form (seed 000, §1; figures 4 and 5), which cross at the station.
When the station's ellipse is under :data:`INSET_BELOW` of the map's extent
(figure 5: "too small to be seen") an inset zooms on it.

Every artist carries a ``gid`` (``"station-ellipse:X"``, ``"ray:photo:A"``,
``"conic:r"``, …) so that a program (and the tests) can find what was drawn.
"""

from __future__ import annotations

import numpy as np

from adjust.problem.text import visible
from adjust.stats.ellipse import error_ellipse

__all__ = ["plot_solution", "plot_residuals", "chasles_conics", "save_figure", "INSET_BELOW"]

#: an inset zooms on the station when its 1σ semi-major axis is under this fraction of the map's extent
INSET_BELOW = 0.05
#: photos differ by line style (grey-scale) and by an Okabe–Ito colour (colour-blind safe)
_DASHES = ("-", "--", "-.", ":")
_COLOURS = ("#0072B2", "#D55E00", "#009E73", "#CC79A7", "#E69F00", "#56B4E9")
#: grid of the conic contours: cells per side (the zero line lies within a cell's diagonal of the true conic)
CONIC_GRID = 601


def _pyplot(ax):
    import matplotlib
    if ax is None:
        matplotlib.use("Agg", force=False)  # no display needed; keeps an interactive backend already chosen
    import matplotlib.pyplot as plt
    return plt


def chasles_conics(solution):
    """The two conic coefficient rows (x², y², xy, x, y, 1) of the closed form, or None.

    From ``solution.closed_form`` for the closed-form method; otherwise
    recomputed with :func:`adjust.models.chasles_station` when the problem is
    one projective photo with five landmarks.
    """
    if solution.closed_form is not None:
        conics = solution.closed_form["conics"]
        return np.array([conics["r"], conics["s"]])
    photos = solution.problem.photos
    if len(photos) != 1 or photos[0].camera != "projective" or len(photos[0].landmarks) != 5:
        return None
    from adjust.errors import SingularConfigurationError
    from adjust.models import chasles_station
    photo = photos[0]
    points = np.array([solution.problem.landmarks[k].xy for k in photo.landmarks])
    try:
        return chasles_station(points, photo.u).conics
    except SingularConfigurationError:
        return None


def _conic_values(coefficients, x, y):
    a, b, c, d, e, f = np.asarray(coefficients, dtype=float) / np.max(np.abs(coefficients))
    return a * x * x + b * y * y + c * x * y + d * x + e * y + f


def _ellipse_patch(centre, ellipse, **style):
    from matplotlib.patches import Ellipse
    return Ellipse(centre, 2 * ellipse["semi_major"], 2 * ellipse["semi_minor"], angle=ellipse["angle_deg"],
                   fill=False, **style)


def _nice_length(span):
    """A 1, 2 or 5 × 10ᵏ length near a fifth of ``span``."""
    target = span / 5
    power = 10 ** np.floor(np.log10(target))
    return float(min((m * power for m in (1, 2, 5, 10)), key=lambda v: abs(v - target)))


def _station_layers(ax, solution, sid, estimate, gid_suffix=""):
    """Ellipses, glòbul and marker of one station."""
    ax.add_patch(_ellipse_patch(estimate.xy, estimate.ellipse, edgecolor="black", linewidth=1.8, zorder=6,
                                label="station: standard ellipse (1σ, a priori)",
                                gid=f"station-ellipse:{sid}{gid_suffix}"))
    ax.add_patch(_ellipse_patch(estimate.xy, estimate.ellipse_confidence, edgecolor="black", linewidth=1.0,
                                linestyle="--", zorder=6,
                                label=f"station: {estimate.confidence:.0%} confidence ellipse",
                                gid=f"station-confidence:{sid}{gid_suffix}"))
    pedal = estimate.pedal_curve()
    ax.plot(pedal[:, 0], pedal[:, 1], color="#7F3C8D", linewidth=1.2, linestyle=(0, (5, 1, 1, 1)), zorder=6,
            label="station: σ(θ), the pedal curve (glòbul)", gid=f"pedal:{sid}{gid_suffix}")
    ax.plot(*estimate.xy, marker="^", markersize=9, markerfacecolor="white", markeredgecolor="black",
            linestyle="none", zorder=7, label="station", gid=f"station:{sid}{gid_suffix}")


def _rays(ax, solution, gid_suffix="", label=True):
    for i, photo in enumerate(solution.problem.photos):
        station = solution.stations[photo.station].xy
        for j, lid in enumerate(photo.landmarks):
            end = np.asarray(solution.landmark_estimates[lid].xy)
            ax.plot([station[0], end[0]], [station[1], end[1]], color=_COLOURS[i % len(_COLOURS)],
                    linestyle=_DASHES[i % len(_DASHES)], linewidth=1.0, zorder=3,
                    label=f"rays of {photo.id}" if label and j == 0 else None,
                    gid=f"ray:{photo.id}:{lid}{gid_suffix}")


def _north_arrow(ax, solution):
    georeference = solution.problem.georeference
    if georeference is None:
        gamma, text = 0.0, "N\n(map +y)"
    else:
        station = next(iter(solution.stations.values())).xy
        gamma = np.radians(georeference.convergence_deg(station))
        text = f"N\n(true; γ = {np.degrees(gamma):+.3f}°)"
    # true north in grid axes: grid north turned counter-clockwise by the convergence γ
    tip = np.array([0.93, 0.93])
    tail = tip - 0.09 * np.array([-np.sin(gamma), np.cos(gamma)])
    ax.annotate("", xy=tip, xytext=tail, xycoords="axes fraction",
                arrowprops={"arrowstyle": "-|>", "color": "black", "linewidth": 1.5}, gid="north-arrow")
    ax.text(tail[0], tail[1] - 0.015, text, transform=ax.transAxes, ha="center", va="top", fontsize=7,
            gid="north-label")


def _scale_bar(ax, span, corner):
    from mpl_toolkits.axes_grid1.anchored_artists import AnchoredSizeBar
    length = _nice_length(span)
    label = f"{length / 1000:g} km" if length >= 1000 else f"{length:g} m"
    bar = AnchoredSizeBar(ax.transData, length, label, corner, pad=0.5, frameon=True, size_vertical=0,
                          borderpad=0.6)
    bar.set_gid("scale-bar")
    ax.add_artist(bar)
    return length


#: Up to this many photos the legend names each photo's rays; above it, one entry stands for all of them.
LEGEND_PHOTOS = 8


def plot_solution(solution, ax=None, *, conics=True, inset=None):
    """Draw the map of a solution; returns the matplotlib Axes.

    Parameters
    ----------
    solution : Solution
    ax : matplotlib Axes, optional
        Where to draw; a new figure (Agg backend when there is no display) if None.
    conics : bool
        Draw the two Chasles conics when the problem has them (:func:`chasles_conics`).
    inset : bool, optional
        Force (True) or forbid (False) the zoom on the station; None: when its
        1σ semi-major axis is under :data:`INSET_BELOW` of the map's extent.
    """
    plt = _pyplot(ax)
    landmarks = np.array([entry.xy for entry in solution.landmark_estimates.values()]).reshape(-1, 2)
    stations = np.array([s.xy for s in solution.stations.values()]).reshape(-1, 2)
    reach = max(s.ellipse_confidence["semi_major"] for s in solution.stations.values())
    points = np.vstack([landmarks, stations + reach, stations - reach])
    low, high = points.min(axis=0), points.max(axis=0)
    span = float(np.max(high - low))
    pad = 0.08 * span
    low, high = low - pad, high + pad
    if ax is None:   # the figure takes the map's shape, with room for the legend below
        aspect = float((high[1] - low[1]) / (high[0] - low[0]))
        _, ax = plt.subplots(figsize=(8, max(min(8 * aspect, 9) + 2.6, 4.5)), constrained_layout=True)

    _rays(ax, solution)
    for lid, entry in solution.landmark_estimates.items():
        xy = np.asarray(entry.xy)
        ax.plot(*xy, marker="o", markersize=5, color="black", linestyle="none", zorder=5,
                label="landmark" if lid == next(iter(solution.landmark_estimates)) else None, gid=f"landmark:{lid}")
        if entry.status == "stochastic":
            ax.add_patch(_ellipse_patch(xy, error_ellipse(entry.covariance), edgecolor="0.35", linewidth=0.8,
                                        zorder=5, gid=f"landmark-ellipse:{lid}"))
        ax.annotate(lid, xy, xytext=(5, 5), textcoords="offset points", fontsize=9, fontweight="bold",
                    zorder=8, gid=f"landmark-label:{lid}")
    coefficients = chasles_conics(solution) if conics else None
    if coefficients is not None:
        gx, gy = np.meshgrid(np.linspace(low[0], high[0], CONIC_GRID), np.linspace(low[1], high[1], CONIC_GRID))
        # dotted and dashed in a light grey: apart from the solid, coloured rays of the one photo
        for row, name, style in zip(coefficients, ("r", "s"), (":", "--")):
            contour = ax.contour(gx, gy, _conic_values(row, gx, gy), levels=[0.0], colors=["0.5"],
                                 linewidths=1.3, linestyles=[style], zorder=2)
            contour.set_gid(f"conic:{name}")
            ax.plot([], [], color="0.5", linestyle=style, linewidth=1.3,
                    label=f"Chasles conic ({'A,B,C,D; r' if name == 'r' else 'A,B,C,E; s'})")
    for sid, estimate in solution.stations.items():
        _station_layers(ax, solution, sid, estimate)
    ax.set_xlim(low[0], high[0])
    ax.set_ylim(low[1], high[1])
    ax.set_aspect("equal")
    ax.set_xlabel("x east [m]")
    ax.set_ylabel("y north [m]")
    georeference = solution.problem.georeference
    plane = "plane of the problem file" if georeference is None else "local transverse Mercator (see report)"
    ax.set_title(f"{visible(solution.title or solution.problem.source)}\n{solution.method} ({solution.model}); {plane}",
                 fontsize=10)
    # the inset goes to the corner (north arrow's excepted) that hides the fewest points, the scale bar to
    # a lower corner the inset leaves free
    fraction = (np.vstack([landmarks, stations]) - low) / (high - low)
    corners = {"lower right": [0.63, 0.05], "lower left": [0.04, 0.05], "upper left": [0.04, 0.62]}
    hidden = {name: int(np.sum(np.all((fraction >= np.array(c) - 0.03) & (fraction <= np.array(c) + 0.36), axis=1)))
              for name, c in corners.items()}
    corner = min(corners, key=lambda name: hidden[name])
    _scale_bar(ax, float(high[0] - low[0]), "lower left" if corner == "lower right" else "lower right")
    _north_arrow(ax, solution)
    handles, labels = ax.get_legend_handles_labels()
    kinds = dict(zip(labels, handles))           # one entry per kind of mark, however many stations or photos
    rays = [label for label in kinds if label.startswith("rays of ")]
    if len(rays) > LEGEND_PHOTOS:                # many photos: one entry for all their rays
        first = kinds[rays[0]]
        kinds = {f"rays ({len(rays)} photos, a colour and dash each)": first,
                 **{k: v for k, v in kinds.items() if k not in rays}}
    ax.legend(kinds.values(), kinds.keys(), loc="upper center", bbox_to_anchor=(0.5, -0.16), ncol=2, fontsize=7,
              frameon=False)
    semi_major = max(s.ellipse["semi_major"] for s in solution.stations.values())
    if inset or (inset is None and semi_major < INSET_BELOW * span):
        _inset(ax, solution, corners[corner] + [0.33, 0.33])
    return ax


def _inset(ax, solution, bounds):
    """Zoom on the (first) station: its ellipses, glòbul and the rays through it."""
    from matplotlib.ticker import MaxNLocator
    sid, estimate = next(iter(solution.stations.items()))
    zoom = ax.inset_axes(bounds, zorder=9)
    zoom.set_gid(f"inset:{sid}")
    _rays(zoom, solution, gid_suffix=":inset", label=False)
    _station_layers(zoom, solution, sid, estimate, gid_suffix=":inset")
    half = 1.3 * estimate.ellipse_confidence["semi_major"]
    zoom.set_xlim(estimate.xy[0] - half, estimate.xy[0] + half)
    zoom.set_ylim(estimate.xy[1] - half, estimate.xy[1] + half)
    zoom.set_aspect("equal")
    zoom.tick_params(labelsize=5)
    zoom.xaxis.set_major_locator(MaxNLocator(2))
    zoom.yaxis.set_major_locator(MaxNLocator(3))
    zoom.set_title(f"station {sid}, ×{(ax.get_xlim()[1] - ax.get_xlim()[0]) / (2 * half):.0f}", fontsize=7)
    ax.indicate_inset_zoom(zoom, edgecolor="0.6", linewidth=0.6)
    return zoom


#: Photos drawn one bar panel each; beyond, one heat map of v/σ (a figure of bounded size either way).
MAX_BAR_PANELS = 8
#: Photo ids written along the heat map's rows up to this many photos; beyond, every k-th.
MAX_ROW_LABELS = 60
#: |v/σ| at which the heat map's colours saturate.
HEAT_LIMIT = 4.0


def plot_residuals(solution, fig=None):
    """The image residuals of each photo, and v/σ of each kind of survey observation; returns the figure.

    Up to :data:`MAX_BAR_PANELS` panels: one per photo (v = adjusted − observed of each landmark, with ±σ;
    normalised residuals |w| label the bars; frame photos show u and v side by side), then one per kind of
    survey observation (v/σ, so that units mix).  Beyond, the figure keeps its size: one heat map of v/σ,
    a row per photo and a column per observation in the photo's order (flagged ones marked ×), beside each
    row the largest |w|, and the survey kinds as histograms of v/σ.
    """
    plt = _pyplot(fig)
    photos = solution.problem.photos
    survey = [r for r in solution.observations if r.photo is None and r.points is not None]
    kinds = list(dict.fromkeys(r.kind for r in survey))
    panels = len(photos) + len(kinds)
    if panels == 0:
        raise ValueError("the solution has no observations with residuals to draw")
    if panels > MAX_BAR_PANELS:
        return _residual_heat_map(plt, fig, solution, photos, survey, kinds)
    if fig is None:
        fig = plt.figure(figsize=(7, 2.6 * panels), constrained_layout=True)
    axes = fig.subplots(panels, 1, squeeze=False)[:, 0]
    for ax, photo in zip(axes, photos):
        rows = [r for r in solution.observations if r.photo == photo.id]
        _residual_bars(ax, rows, photo.id, lambda r: r.landmark, scaled=False)
        ratios = any(r.kind == "cross_ratio" for r in rows)
        ax.set_ylabel("residual [cross-ratio]" if ratios else "residual [image units]")
        ax.set_title(f"photo {photo.id} ({photo.camera}); bars: v, ticks: ±σ", fontsize=9)
    for ax, kind in zip(axes[len(photos):], kinds):
        rows = [r for r in survey if r.kind == kind]
        _residual_bars(ax, rows, kind, lambda r: "→".join(r.points), scaled=True)
        ax.set_ylabel("v / σ")
        ax.set_title(f"{kind} observations ({len(rows)}); bars: v/σ, ticks: ±1", fontsize=9)
    return fig


def _residual_heat_map(plt, fig, solution, photos, survey, kinds):
    """v/σ of every image observation as a (photos × observations) image; survey kinds as histograms."""
    by_photo = {photo.id: [] for photo in photos}
    for row in solution.observations:
        if row.photo in by_photo:
            by_photo[row.photo].append(row)
    width = max((len(rows) for rows in by_photo.values()), default=1)
    cells = np.full((len(photos), max(width, 1)), np.nan)
    worst = np.full(len(photos), np.nan)
    flagged = []
    for i, photo in enumerate(photos):
        rows = by_photo[photo.id]
        cells[i, :len(rows)] = [r.residual / r.sigma for r in rows]
        w = [abs(r.w) for r in rows if r.w is not None]
        worst[i] = max(w) if w else np.nan
        flagged += [(j, i) for j, r in enumerate(rows) if r.flagged]
    if fig is None:
        fig = plt.figure(figsize=(10, 8 if not kinds else 10), constrained_layout=True)
    grid = fig.add_gridspec(2 if kinds else 1, 2, width_ratios=(6, 1), height_ratios=(4, 1) if kinds else None)
    ax = fig.add_subplot(grid[0, 0])
    image = ax.imshow(cells, aspect="auto", interpolation="nearest", cmap="RdBu_r", vmin=-HEAT_LIMIT,
                      vmax=HEAT_LIMIT, gid="residuals:heat-map")
    if flagged:
        ax.plot(*zip(*flagged), "kx", markersize=6, gid="residuals:flagged", label="flagged by data snooping")
        ax.legend(fontsize=7, loc="upper right")
    # every k-th photo labelled, k the smallest 1, 2 or 5 × 10ⁿ that keeps the labels to MAX_ROW_LABELS
    need = len(photos) / MAX_ROW_LABELS
    step = 1 if need <= 1 else min(m * 10 ** p for p in range(int(np.log10(need)) + 2) for m in (1, 2, 5)
                                   if m * 10 ** p >= need)
    ax.set_yticks(np.arange(0, len(photos), step), [photos[i].id for i in range(0, len(photos), step)],
                  fontsize=6 if step == 1 and len(photos) > 30 else 7)
    ax.set_xlabel("observation of the photo (its landmarks in the file's order; u, v alternate on frame photos)")
    ax.set_ylabel("photo" + (f" (every {step}th labelled)" if step > 1 else ""))
    ax.set_title(f"image residuals of {len(photos)} photos: v/σ (colours saturate at ±{HEAT_LIMIT:g}; blank: "
                 f"no observation)", fontsize=9)
    fig.colorbar(image, ax=ax, location="bottom", shrink=0.6, label="v / σ")
    side = fig.add_subplot(grid[0, 1], sharey=ax)
    side.barh(np.arange(len(photos)), np.nan_to_num(worst), height=1.0, color="0.45", gid="residuals:max-w")
    side.tick_params(labelleft=False)
    if solution.diagnostics is not None:
        side.axvline(solution.diagnostics.critical_value, color="red", linewidth=0.8, label="critical |w|")
        side.legend(fontsize=6, loc="lower right")
    side.set_xlabel("largest |w|", fontsize=8)
    if kinds:
        hist = fig.add_subplot(grid[1, :])
        for kind in kinds:
            values = [r.residual / r.sigma for r in survey if r.kind == kind]
            hist.hist(values, bins=30, histtype="step", label=f"{kind} ({len(values)})", gid=f"residuals:{kind}")
        hist.set_xlabel("v / σ of the survey observations")
        hist.legend(fontsize=7)
    return fig


def _residual_bars(ax, rows, name, label, scaled):
    """Bars of the residuals of ``rows`` (v, or v/σ if ``scaled``), ±σ ticks, |w| annotations, one group per axis."""
    axis_names = sorted({r.axis or "value" for r in rows})
    width = 0.8 / len(axis_names)
    for k, axis in enumerate(axis_names):
        own = [r for r in rows if (r.axis or "value") == axis]
        position = np.arange(len(own)) + (k - (len(axis_names) - 1) / 2) * width
        sigma = np.array([r.sigma for r in own], dtype=float)
        values = np.array([r.residual for r in own], dtype=float) / (sigma if scaled else 1.0)
        bars = ax.bar(position, values, width, color=("0.35", "0.75")[k % 2], edgecolor="black",
                      hatch=("", "//")[k % 2], label=f"{axis} residual", gid=f"residuals:{name}:{axis}")
        ticks = np.ones_like(sigma) if scaled else sigma
        ax.plot(position, ticks, "k_", markersize=12, gid=f"sigma:{name}:{axis}")
        ax.plot(position, -ticks, "k_", markersize=12)
        for bar, row in zip(bars, own):
            if row.w is not None:
                ax.annotate(f"w={row.w:.1f}", (bar.get_x() + bar.get_width() / 2, bar.get_height()),
                            xytext=(0, 2), textcoords="offset points", ha="center", fontsize=6)
    labels = [label(r) for r in rows if (r.axis or "value") == axis_names[0]]
    ax.set_xticks(np.arange(len(labels)), labels, fontsize=7 if len(labels) > 12 else None,
                  rotation=90 if len(labels) > 12 else 0)
    ax.axhline(0.0, color="black", linewidth=0.8)
    ax.legend(fontsize=7)


def save_figure(figure, path, dpi=150, close=False, made_by=None):
    """Save a figure atomically as .png, .svg or .pdf (the suffix chooses); ``close`` frees it after.

    ``made_by``: the line of :func:`adjust.about.made_by_text`, written into the file's metadata (PNG
    ``Software`` and ``Description``, SVG ``Creator`` and ``Description``, PDF ``Creator`` and ``Subject``).
    """
    from pathlib import Path

    from adjust.errors import ProblemError
    from adjust.output.files import FIGURE_SUFFIXES, write_file
    target = Path(path)
    kind = target.suffix.lower()
    try:
        if kind not in FIGURE_SUFFIXES:
            raise ProblemError(f"{path}: the plot must be .png, .svg or .pdf")
        # the equal-aspect map leaves margins: bbox "tight"
        metadata = None
        if made_by is not None:
            program = made_by.split(",", 1)[0]
            metadata = {".png": {"Software": program, "Description": made_by},
                        ".svg": {"Creator": program, "Description": made_by},
                        ".pdf": {"Creator": program, "Subject": made_by}}[kind]
        write_file(path, lambda tmp: figure.savefig(tmp, dpi=dpi, bbox_inches="tight", format=kind[1:],
                                                    metadata=metadata), suffix=kind)
    finally:
        if close:
            import matplotlib.pyplot as plt
            plt.close(figure)
