"""adjust.location.monoplot: features drawn on the synthetic valley's photo, placed on its DEM with their regions.

The valley (examples/monoplot/, written by examples/make_monoplot.py) has a known truth: the pose and the
ground points of every vertex drawn.  The Monte Carlo tests draw the inputs of a monoplot from the
covariances the monoplot states — the pose from the adjustment's, each click from its σ, each vertex's DEM
height from the DEM's σ — and count how often the ellipse computed from the drawn inputs holds the point the
undisturbed inputs give (2,000 draws of 30 vertices; the draws: tests/monoplot_montecarlo.py, which also does it
end to end, solving the pose anew from drawn landmarks in each draw: docs/validation.md).
"""

import json
from pathlib import Path

import numpy as np
import pytest

import adjust
from adjust.errors import ProblemError
from adjust.location.monoplot import FIRST_ORDER_TOLERANCE, frame_photo_id, monoplot, photo_pose
from adjust.models.monoplot import MARCH_STEPS_PER_CELL
from adjust.problem.features import ImageFeature, ImageFeatures, parse_image_features, read_image_features
from helpers import need
from monoplot_montecarlo import coverage, parametric_draws

need("rasterio")

DRAWS = 2000
SIGMA_DEM = 1.0


EXAMPLE = Path(__file__).resolve().parents[2] / "examples" / "monoplot"


@pytest.fixture(scope="module")
def valley():
    folder = EXAMPLE
    solution = adjust.solve(adjust.load(folder / "valley.toml"))
    return solution, read_image_features(folder / "road.geojson"), json.loads((folder / "truth.json").read_text())


def test_every_true_ground_point_lies_in_its_ellipse(valley):
    """The data of examples/monoplot (one draw of seed 20261227): 30 vertices, none off by more than its region."""
    solution, features, truth = valley
    result = monoplot(solution, features, sigma_dem_m=SIGMA_DEM)
    plane = solution.problem.georeference.to_plane
    true_xy = np.vstack([plane(truth["features"][f.id]["en"]) for f in features.features])
    assert [v.status for v in result.vertices] == ["ground"] * 30
    assert all(v.inside(t) for v, t in zip(result.vertices, true_xy))
    assert result.caveats == ()


def test_the_ellipses_hold_95_percent_of_2000_draws(valley):
    """Per vertex and over all, within 95 ± 2 % (4.1 binomial standard errors of 2,000 draws: a correct region
    fails one of the 30 vertices with probability 1e-3); and the lengths and areas spread as stated (the joint
    covariance: the pose shared by all vertices, each vertex's click and DEM its own), within 3 standard errors
    of a sample σ of 2,000 draws (3/√(2·1999) = 4.7 %)."""
    solution, features, _ = valley
    pose = photo_pose(solution)
    uv = np.vstack([f.uv for f in features.features])
    surface, step = solution.problem.surface, solution.problem.terrain.cell_size_m / MARCH_STEPS_PER_CELL
    truth, estimates, values = parametric_draws(pose, uv, surface, step, 1.0, SIGMA_DEM, DRAWS, seed=2026)
    inside = coverage(pose, truth, estimates, values, surface, 1.0, SIGMA_DEM)
    per_vertex = inside.mean(axis=0)
    assert abs(inside.mean() - 0.95) < 0.01 and np.all(np.abs(per_vertex - 0.95) < 0.02), per_vertex
    row = next(line for line in (EXAMPLE.parent.parent / "docs" / "validation.md").read_text().splitlines()
               if line.startswith("| parametric:"))
    assert f"| {inside.mean():.2%} | {per_vertex.min():.2%} – {per_vertex.max():.2%} |".replace("%", " %") in row
    result = monoplot(solution, features, sigma_px=1.0, sigma_dem_m=SIGMA_DEM, footprint=False)
    stated = {f.id: f for f in result.features}
    road = [f.vertices for f in result.features if f.id == "road"][0]
    field = [f.vertices for f in result.features if f.id == "field"][0]
    lengths = np.sum(np.linalg.norm(np.diff(estimates[:, road, :2], axis=1), axis=2), axis=1)
    x, y = estimates[:, field, 0], estimates[:, field, 1]
    areas = 0.5 * np.abs(np.sum(x * np.roll(y, -1, axis=1) - np.roll(x, -1, axis=1) * y, axis=1))
    tolerance = 3 / np.sqrt(2 * (DRAWS - 1))
    assert lengths.std(ddof=1) == pytest.approx(stated["road"].sigma_length_m, rel=tolerance)
    assert areas.std(ddof=1) == pytest.approx(stated["field"].sigma_area_m2, rel=tolerance)


class Crest:
    """A plain 300 m below the valley's camera with a sharp ridge across its view (a Gaussian of 30 m), 1,500 m
    away, whose crest stands 0.5 m below the ray through the principal point: that ray passes over it (it falls
    off faster than the ray descends) and meets the plain beyond."""

    cell_size_m = 2.0
    width = 30.0

    def __init__(self, pose):
        station, height, _, _, _ = pose.values
        (f, _, _), _ = pose.model.axes(pose.values[2])
        self.station, self.forward = station, f[:2] / np.linalg.norm(f[:2])
        pitch = np.arctan2(f[2], np.linalg.norm(f[:2]))
        self.plain = height[0] - 300.0
        self.crest = height[0] + 1500.0 * np.tan(pitch) - 0.5 - self.plain

    def _along(self, xy):
        return (np.atleast_2d(xy) - self.station) @ self.forward

    def heights(self, xy):
        return self.plain + self.crest * np.exp(-0.5 * ((self._along(xy) - 1500.0) / self.width) ** 2)

    def __call__(self, xy):
        s = self._along(xy)
        bump = self.crest * np.exp(-0.5 * ((s - 1500.0) / self.width) ** 2)
        return self.plain + bump, (-bump * (s - 1500.0) / self.width ** 2)[:, None] * self.forward[None, :]


def test_a_ray_grazing_a_crest_is_no_first_order_region_and_its_ellipse_fails(valley):
    """The crest within the ray's region: the exact ground point at the region's edge jumps to the crest, the
    vertex says its ellipse promises nothing — and indeed it holds far fewer than 95 % of the draws."""
    solution, _, _ = valley
    pose = photo_pose(solution)
    crest = Crest(pose)
    principal = np.array([[2000.0, 1500.0]])
    features = ImageFeatures("<test>", (ImageFeature("over the crest", "", "Point", principal),))
    result = monoplot(solution, features, terrain=crest, sigma_px=1.0, sigma_dem_m=0.0, footprint=False)
    vertex = result.vertices[0]
    assert vertex.status == "not first order" and "promises nothing" in vertex.note
    assert any("has no first-order region" in c for c in result.caveats)
    assert np.hypot(*(vertex.xy - pose.values[0])) > 1800.0                        # the plain beyond the crest
    truth, estimates, values = parametric_draws(pose, principal, crest, 1.0, 1.0, 0.0, 400, seed=7)
    held = coverage(pose, truth, estimates, values, crest, 1.0, 1e-9).mean()
    assert held < 0.90
    # the same ray with the crest 30 m lower is first order again (the threshold FIRST_ORDER_TOLERANCE decides)
    crest.crest -= 30.0
    assert monoplot(solution, features, terrain=crest, sigma_px=1.0, sigma_dem_m=0.0,
                    footprint=False).vertices[0].status == "ground"
    assert 0 < FIRST_ORDER_TOLERANCE < 1


def test_the_footprint_is_the_ground_the_photo_sees(valley):
    """Each vertex of the footprint projects into the image frame (4000 × 3000 px) or onto its edge, the bottom
    edge at v = 0; the footprint holds every monoplotted vertex."""
    solution, features, _ = valley
    result = monoplot(solution, features, sigma_dem_m=SIGMA_DEM)
    ring = result.footprint.ring
    pose = photo_pose(solution)
    surface = solution.problem.surface
    model = type(pose.model)(len(ring), reference=pose.model.reference, curvature=pose.model.curvature)
    blocks = list(pose.values)
    for p, z in zip(ring, surface.heights(ring)):
        blocks += [p, np.array([z])]
    uv = model.predict(*blocks).reshape(-1, 2)
    assert np.all(uv >= -1e-3) and np.all(uv[:, 0] <= 4000 + 1e-3) and np.all(uv[:, 1] <= 3000 + 1e-3)
    assert np.allclose(uv[:24, 1], 0.0, atol=1e-3)
    from matplotlib.path import Path
    assert Path(ring).contains_points(np.array([v.xy for v in result.vertices])).all()
    assert result.footprint.empty_columns == 0 and 5e6 < result.footprint.area_m2 < 5e7


def test_column_row_positions_are_the_photos_u_and_v():
    text = json.dumps({"type": "FeatureCollection", "image_axes": "column-row", "image_size": [4000, 3000],
                       "features": [{"type": "Feature", "properties": {"id": "a"},
                                     "geometry": {"type": "Point", "coordinates": [10.5, 2900.0]}}]})
    features = parse_image_features(text, "drawn.geojson")
    assert features.features[0].uv.tolist() == [[10.5, 100.0]]


@pytest.mark.parametrize("document, message", [
    ({"type": "FeatureCollection", "features": []}, "at least one feature"),
    ({"type": "FeatureCollection", "image_axes": "column-row", "features": [
        {"type": "Feature", "properties": {}, "geometry": {"type": "Point", "coordinates": [1, 2]}}]},
     "needs the image's height"),
    ({"type": "FeatureCollection", "features": [
        {"type": "Feature", "properties": {}, "geometry": {"type": "Polygon", "coordinates": [
            [[0, 0], [1, 0], [1, 1], [0, 0]], [[0.2, 0.2], [0.3, 0.2], [0.3, 0.3], [0.2, 0.2]]]}}]}, "hole"),
    ({"type": "FeatureCollection", "features": [
        {"type": "Feature", "properties": {}, "geometry": {"type": "Polygon", "coordinates": [
            [[0, 0], [1, 0], [1, 1], [0, 1]]]}}]}, "the ring is not closed: its last position [0.0, 1.0] is not its first"),
    ({"type": "FeatureCollection", "features": [
        {"type": "Feature", "properties": {"sigma_px": 0}, "geometry": {"type": "Point", "coordinates": [1, 2]}}]},
     "features[0].properties.sigma_px: expected a positive"),
    ({"type": "FeatureCollection", "features": [
        {"type": "Feature", "properties": {}, "geometry": {"type": "Point", "coordinates": [True, 2]}}]},
     "coordinates[0][0]: expected a number"),
    ({"type": "FeatureCollection", "features": [
        {"type": "Feature", "properties": {"id": "a"}, "geometry": {"type": "Point", "coordinates": [1, 2]}},
        {"type": "Feature", "properties": {"id": "a"}, "geometry": {"type": "Point", "coordinates": [1, 2]}}]},
     "names two features"),
    ({"type": "FeatureCollection", "features": [
        {"type": "Feature", "properties": {"name": "a\u202eb"}, "geometry": {"type": "Point",
                                                                         "coordinates": [1, 2]}}]}, "name"),
    ({"type": "FeatureCollection", "features": [
        {"type": "Feature", "properties": {}, "geometry": {"type": "LineString", "coordinates": [[1, 2]]}}]},
     "at least 2 positions"),
])
def test_a_features_file_that_cannot_be_monoplotted_is_refused_naming_the_member(document, message):
    with pytest.raises(ProblemError, match="drawn.geojson") as caught:
        parse_image_features(json.dumps(document), "drawn.geojson")
    assert message in str(caught.value)


def test_the_photo_must_be_a_frame_photo_of_the_problem(repo_root, valley):
    solution, features, _ = valley
    with pytest.raises(ProblemError, match="needs a frame photo"):
        frame_photo_id(adjust.load(repo_root / "examples" / "barcelona_port.toml"))
    with pytest.raises(ProblemError, match="no frame photo 'other' \\(frame photos: view\\)"):
        monoplot(solution, features, photo="other")
    assert frame_photo_id(solution.problem) == "view"


def test_the_pose_covariance_is_a_posteriori_when_the_data_scatter_more_than_stated():
    """Image σ stated 0.4 px for data drawn with 1 px: σ̂0 > σ0, and the pose's covariance is the adjustment's
    a-posteriori one (σ̂0² Q), block by block; the vertices' ellipses grow with it."""
    import tomllib
    data = tomllib.loads((EXAMPLE / "valley.toml").read_text())
    data["photos"][0]["sigma"] = 0.4
    solution = adjust.solve(adjust.from_dict(data, source="tight.toml", base=EXAMPLE))
    result = solution.adjustment
    assert result.variance_factor > 1.5
    pose = photo_pose(solution)
    assert pose.basis == "a posteriori"
    station = result.covariance("station:tower", posterior=True)
    attitude = result.covariance("station:tower", "photo:view:attitude", posterior=True)
    np.testing.assert_allclose(pose.covariance[:2, :2], station, rtol=1e-12)
    np.testing.assert_allclose(pose.covariance[:2, 3:6], attitude, rtol=1e-12, atol=1e-18)
    features = read_image_features(EXAMPLE / "road.geojson")
    loose = monoplot(solution, features, sigma_px=1e-6, sigma_dem_m=0.0, footprint=False).vertices[0]
    prior = prior_semi_major(solution, features)
    assert loose.ellipse["semi_major"] == pytest.approx(np.sqrt(result.variance_factor) * prior, rel=1e-6)


def prior_semi_major(solution, features):
    """The first vertex's semi-major axis from the a-priori pose covariance (σ0² Q), computed by hand."""
    from dataclasses import replace
    from adjust.location.monoplot import vertex_covariances
    pose = photo_pose(solution)
    prior = replace(pose, covariance=pose.covariance * solution.adjustment.sigma0_prior ** 2
                    / solution.adjustment.variance_factor)
    result = monoplot(solution, features, sigma_px=1e-6, sigma_dem_m=0.0, footprint=False)
    vertex = result.vertices[0]
    _, gradient = solution.problem.surface(vertex.xy[None])
    covariance, *_ = vertex_covariances(prior, np.r_[vertex.xy, vertex.z][None], gradient, np.array([1e-6]), 0.0)
    from adjust.stats.ellipse import error_ellipse
    return error_ellipse(covariance[0, :2, :2], 0.95)["semi_major"]
