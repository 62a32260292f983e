"""Monte Carlo of monoplotting on the synthetic valley (examples/monoplot/), end to end, against the truth.

    python tests/monoplot_montecarlo.py [DRAWS] [SEED]      (docs/validation.md: 2000 draws, seed 2026)

Each draw starts from the true scene (examples/monoplot/truth.json): the landmarks' map positions,
heights and image points are drawn anew from their stated σ (adjust.batch.many.noisy_copies of the true
problem), the pose is solved by the adjustment, the features' true image points are drawn with the
vertices' σ, the DEM is lifted by a draw of its σ, and every vertex is monoplotted with its 95 % ellipse
(adjust.location.monoplot.monoplot).  Counted: how often the true ground point lies inside the ellipse,
per vertex and over all, and how the lengths and areas spread against their stated σ.
"""

from __future__ import annotations

import json
import sys
from dataclasses import replace
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
EXAMPLE = ROOT / "examples" / "monoplot"
#: the DEM's σ of the draws [m] (the GeoTIFF is the true terrain; each draw lifts it by N(0, σ²))
SIGMA_DEM = 1.0


class LiftedSurface:
    """The problem's DEM on its plane, lifted by ``offset`` metres (a draw of the DEM's error)."""

    def __init__(self, surface, offset, cell_size_m):
        self.surface, self.offset, self.cell_size_m = surface, float(offset), cell_size_m

    def heights(self, xy):
        return self.surface.heights(xy) + self.offset

    def __call__(self, xy):
        z, gradient = self.surface(xy)
        return z + self.offset, gradient


def true_problem():
    """examples/monoplot/valley.toml with its observations replaced by the true values; and the truth."""
    import adjust
    from adjust.models.rotation import attitude_rotation
    from adjust.models.tilted import EARTH_CURVATURE, TiltedPhoto
    problem = adjust.load(EXAMPLE / "valley.toml")
    truth = json.loads((EXAMPLE / "truth.json").read_text())
    plane = problem.georeference.to_plane
    landmarks = {k: replace(lm, xy=plane(truth["landmarks"][k]["en"])[0], z=truth["landmarks"][k]["z"])
                 for k, lm in problem.landmarks.items()}
    photo = problem.photos[0]
    pose = [plane(truth["station_en"])[0], np.array([truth["station_z"]]), np.zeros(3),
            np.array(truth["interior"]), np.zeros(1)]
    model = TiltedPhoto(len(photo.landmarks), reference=attitude_rotation(
        "heading-pitch-roll", np.radians(truth["attitude_deg"])), curvature=EARTH_CURVATURE)
    blocks = list(pose)
    for k in photo.landmarks:
        blocks += [landmarks[k].xy, np.array([landmarks[k].z])]
    uv = model.predict(*blocks).reshape(-1, 2)
    photo = replace(photo, u=uv[:, 0], v=uv[:, 1])
    return replace(problem, landmarks=landmarks, photos=(photo,)), truth


def run(draws=2000, seed=2026):
    """``{"inside": (draws, vertices) bool, "lengths": …, "stated": …}`` of ``draws`` end-to-end draws."""
    import adjust
    from adjust.batch.many import noisy_copies
    from adjust.location.monoplot import monoplot
    from adjust.problem.features import ImageFeature, ImageFeatures
    problem, truth = true_problem()
    plane = problem.georeference.to_plane
    names = list(truth["features"])
    kinds = {"road": "LineString", "field": "Polygon", "chapel": "Point"}
    true_xy = np.vstack([plane(truth["features"][k]["en"]) for k in names])
    clicks = {k: np.array(truth["features"][k]["clicks"]) for k in names}
    rng = np.random.default_rng(seed + 1)
    surface, cell = problem.surface, problem.terrain.cell_size_m
    inside, lengths, areas, stated_length, stated_area, statuses = [], [], [], [], [], []
    for copy in noisy_copies(problem, draws, seed):
        solution = adjust.solve(copy)
        drawn = ImageFeatures("<draw>", tuple(
            ImageFeature(k, k, kinds[k], clicks[k] + truth["sigma_px"] * rng.standard_normal(clicks[k].shape))
            for k in names))
        result = monoplot(solution, drawn, terrain=LiftedSurface(surface, SIGMA_DEM * rng.standard_normal(), cell),
                          sigma_dem_m=SIGMA_DEM, footprint=False)
        inside.append([v.inside(t) for v, t in zip(result.vertices, true_xy)])
        statuses.append([v.status for v in result.vertices])
        features = {f.id: f for f in result.features}
        lengths.append(features["road"].length_m), areas.append(features["field"].area_m2)
        stated_length.append(features["road"].sigma_length_m), stated_area.append(features["field"].sigma_area_m2)
    return {"inside": np.array(inside), "status": np.array(statuses), "lengths": np.array(lengths),
            "areas": np.array(areas), "sigma_length": np.array(stated_length), "sigma_area": np.array(stated_area)}


def report(out):
    """The lines docs/validation.md quotes."""
    inside = out["inside"]
    per_vertex = inside.mean(axis=0)
    draws = len(inside)
    lines = [f"draws {draws}, vertices {inside.shape[1]}",
             f"inside the 95% ellipse: {inside.mean():.2%} of all; per vertex {per_vertex.min():.2%} to "
             f"{per_vertex.max():.2%}",
             f"vertices not first order in any draw: {int((out['status'] != 'ground').any(axis=0).sum())}",
             f"road length: spread {out['lengths'].std(ddof=1):.1f} m, stated σ {np.median(out['sigma_length']):.1f} m",
             f"field area: spread {out['areas'].std(ddof=1):.0f} m², stated σ {np.median(out['sigma_area']):.0f} m²"]
    return "\n".join(lines)


if __name__ == "__main__":
    arguments = [int(a) for a in sys.argv[1:3]]
    print(report(run(*arguments)))
