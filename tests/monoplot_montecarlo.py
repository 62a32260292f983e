"""Monte Carlo of monoplotting on the synthetic valley (examples/monoplot/), end to end, against the truth.

    python tests/monoplot_montecarlo.py [DRAWS] [SEED]      (docs/validation.md: 2000 draws, seed 2026)
    python tests/monoplot_montecarlo.py parametric          (the draws of tests/location/test_monoplot_solution.py)

Parametric: the inputs of one monoplot drawn from the covariances it states — the pose from the
adjustment's, each click from its σ, each vertex's DEM height from the DEM's σ — and the ellipse computed
from the drawn inputs tested against the point the undisturbed inputs give (:func:`parametric_draws`,
:func:`coverage`).  End to end: each draw starts from the true scene (examples/monoplot/truth.json): the landmarks' map positions,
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

from adjust.location.monoplot import vertex_covariances
from adjust.models.monoplot import first_hits, ray_directions, ray_points
from adjust.stats.ellipse import confidence_scale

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


def drawn_grounds(pose, values_list, clicks, surface, step, offsets=None):
    """Ground points (draws, n, 3) of clicks (draws, n, 2) under pose values of each draw, in one march."""
    centres, directions = [], []
    for values, uv in zip(values_list, clicks):
        d = ray_directions(pose.model, values[2], values[3], values[4], uv)
        centres.append(np.tile(np.r_[values[0], values[1]], (len(d), 1)))
        directions.append(d)
    centres, directions = np.vstack(centres), np.vstack(directions)
    lam = first_hits(centres, directions, surface.heights, step=step, max_range=2e5, curvature=pose.model.curvature,
                     offsets=offsets)
    return ray_points(centres, directions, lam, pose.model.curvature).reshape(len(values_list), -1, 3)


def parametric_draws(pose, uv, surface, step, sigma_px, sigma_dem, draws, seed):
    """(the undisturbed ground points, the drawn ones, the drawn poses): pose ~ N(p̂, Σ_p), click ~ N(uv, σ²),
    each vertex's DEM height lifted by N(0, σ_dem²)."""
    rng = np.random.default_rng(seed)
    eigenvalues, eigenvectors = np.linalg.eigh(pose.covariance)
    root = eigenvectors * np.sqrt(np.clip(eigenvalues, 0.0, None))
    flat = np.concatenate(pose.values)
    cuts = np.cumsum([0] + [v.size for v in pose.values])
    vectors = flat + rng.standard_normal((draws, flat.size)) @ root.T
    values = [[v[cuts[i]:cuts[i + 1]] for i in range(5)] for v in vectors]
    clicks = uv + sigma_px * rng.standard_normal((draws, len(uv), 2))
    offsets = sigma_dem * rng.standard_normal((draws, len(uv)))
    truth = drawn_grounds(pose, [pose.values], [uv], surface, step)[0]
    return truth, drawn_grounds(pose, values, clicks, surface, step, offsets.ravel()), values


def coverage(pose, truth, estimates, values, surface, sigma_px, sigma_dem):
    """(draws, n) whether the truth lies in the 95 % ellipse computed from each draw's own inputs."""
    k2 = confidence_scale(0.95) ** 2
    inside = np.zeros(estimates.shape[:2], dtype=bool)
    for k, (points, drawn) in enumerate(zip(estimates, values)):
        seen = np.isfinite(points[:, 0])
        _, gradients = surface(points[seen, :2])
        covariances, *_ = vertex_covariances(replace(pose, values=tuple(drawn)), points[seen], gradients,
                                             np.full(seen.sum(), sigma_px), sigma_dem)
        d = points[seen, :2] - truth[seen, :2]
        inside[k, seen] = np.einsum("ni,nij,nj->n", d, np.linalg.inv(covariances[:, :2, :2]), d) <= k2
    return inside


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


def parametric(draws=2000, seed=2026, sigma_px=1.0):
    """The numbers of tests/location/test_monoplot_solution.py's parametric draws, as lines."""
    import adjust
    from adjust.location.monoplot import monoplot, photo_pose
    from adjust.models.monoplot import MARCH_STEPS_PER_CELL
    from adjust.problem.features import read_image_features
    solution = adjust.solve(adjust.load(EXAMPLE / "valley.toml"))
    features = read_image_features(EXAMPLE / "road.geojson")
    pose = photo_pose(solution)
    uv = np.vstack([f.uv for f in features.features])
    surface, step = solution.problem.surface, solution.problem.terrain.cell_size_m / MARCH_STEPS_PER_CELL
    truth, estimates, values = parametric_draws(pose, uv, surface, step, sigma_px, SIGMA_DEM, draws, seed)
    inside = coverage(pose, truth, estimates, values, surface, sigma_px, SIGMA_DEM)
    stated = {f.id: f for f in monoplot(solution, features, sigma_px=sigma_px, sigma_dem_m=SIGMA_DEM,
                                        footprint=False).features}
    road = list(stated["road"].vertices)
    lengths = np.sum(np.linalg.norm(np.diff(estimates[:, road, :2], axis=1), axis=2), axis=1)
    per_vertex = inside.mean(axis=0)
    return "\n".join([f"parametric draws {draws}, vertices {inside.shape[1]}",
                      f"inside the 95% ellipse: {inside.mean():.2%} of all; per vertex {per_vertex.min():.2%} to "
                      f"{per_vertex.max():.2%}",
                      f"road length: spread {lengths.std(ddof=1):.1f} m, stated σ {stated['road'].sigma_length_m:.1f} m"])


if __name__ == "__main__":
    if sys.argv[1:2] == ["parametric"]:
        print(parametric())
    else:
        arguments = [int(a) for a in sys.argv[1:3]]
        print(report(run(*arguments)))
