"""The figures of the examples gallery (docs/gallery.md), drawn from the example files.

Run:  python examples/make_figures.py [OUT_DIR]     (default: docs/figures)

Every figure is the same drawing the command line makes (``adjust solve FILE --plot``,
``--plot-residuals``, ``adjust stereo-precision --plot``), through the public API, from
a file in examples/; nothing is drawn by hand.  ``tests/test_docs.py`` runs this script
into a temporary folder and checks that it writes every figure the gallery shows.
"""

from __future__ import annotations

import sys
from pathlib import Path

import adjust
from adjust.output.plot import plot_residuals, save_figure
from adjust.output.stereo_plot import precision_map

HERE = Path(__file__).resolve().parent
FIGURES = HERE.parent / "docs" / "figures"
DPI = 90   # keeps each PNG under ~150 kB for the repository; the maps stay legible at page width


def _map(name):
    """Draw the map of examples/``name`` as ``adjust solve … --plot`` does."""
    def draw():
        return adjust.solve(adjust.load(HERE / name)).plot().figure
    return draw


def _residuals(name):
    def draw():
        return plot_residuals(adjust.solve(adjust.load(HERE / name)))
    return draw


def _stereo_map():
    # Casella's example (docs/stereo.md "The precision map"): c = 150 mm, 1:13 000, R_f = 0.6, l = 230 mm, σ = 0.01 mm
    return precision_map(150.0, 0.6, 230.0, 0.01, 13000.0)


def _monoplot_road():
    """``adjust monoplot examples/monoplot/valley.toml examples/monoplot/road.geojson --sigma-dem 1 --plot``, and
    beside it the road's far end, where the ellipses grow along the rays."""
    import matplotlib.pyplot as plt
    import numpy as np

    from adjust.location.monoplot import monoplot
    from adjust.problem.features import read_image_features
    folder = HERE / "monoplot"
    solution = adjust.solve(adjust.load(folder / "valley.toml"))
    result = monoplot(solution, read_image_features(folder / "road.geojson"), sigma_dem_m=1.0)
    figure, (whole, end) = plt.subplots(1, 2, figsize=(13, 6.5))
    result.plot(ax=whole, surface=solution.problem.surface)
    result.plot(ax=end, surface=solution.problem.surface)
    road = next(f for f in result.features if f.id == "road")
    far = solution.problem.georeference.from_plane(np.array([result.vertices[i].xy for i in road.vertices[-8:]]))
    middle, half = far.mean(axis=0), 0.6 * np.max(np.ptp(far, axis=0))
    end.set_xlim(middle[0] - half, middle[0] + half)
    end.set_ylim(middle[1] - half, middle[1] + half)
    whole.set_title("a road, a field and a chapel drawn on the photo, on the DEM", fontsize=10)
    end.set_title(f"the road's far end: {result.confidence:.0%} ellipses, longest along the rays", fontsize=10)
    figure.tight_layout()
    return figure


#: file name → what draws it (each a function returning a matplotlib figure)
DRAWINGS = {
    "example1_map.png": _map("barcelona_port.toml"),
    "example2_map.png": _map("barcelona_eixample.toml"),
    "example1_gnss_map.png": _map("barcelona_port_gnss.toml"),
    "panorama_map.png": _map("panorama.toml"),
    "panorama_residuals.png": _residuals("panorama.toml"),
    "stereo_precision.png": _stereo_map,
    "monoplot_road.png": _monoplot_road,
}


def main(out_dir=None):
    """Write every figure of :data:`DRAWINGS` into ``out_dir``; returns their paths."""
    out = Path(out_dir) if out_dir is not None else FIGURES
    out.mkdir(parents=True, exist_ok=True)
    written = []
    for name, draw in DRAWINGS.items():
        path = out / name
        save_figure(draw(), path, dpi=DPI, close=True)
        written.append(path)
        print(f"{path} ({path.stat().st_size / 1000:.0f} kB)")
    return written


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else None)
