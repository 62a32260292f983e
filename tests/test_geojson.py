"""GeoJSON export: valid RFC 7946, and the geometry is the solution's."""

import json
import math

import numpy as np
import pytest

import adjust
from adjust.errors import ProblemError
from adjust.output.geojson import DECIMALS, RING_VERTICES, ellipse_ring, to_geojson

pytest.importorskip("pyproj")

GEOMETRIES = {"Point", "MultiPoint", "LineString", "MultiLineString", "Polygon", "MultiPolygon",
              "GeometryCollection"}


def _position(p, where):
    assert isinstance(p, list) and len(p) in (2, 3), f"{where}: a position is 2 or 3 numbers (RFC 7946 §3.1.1)"
    assert all(isinstance(v, (int, float)) and not isinstance(v, bool) and math.isfinite(v) for v in p), where
    assert -180 <= p[0] <= 180 and -90 <= p[1] <= 90, f"{where}: [lon, lat] out of range (§4)"


def _signed_area(ring):
    x, y = np.array(ring)[:, 0], np.array(ring)[:, 1]
    return 0.5 * float(np.sum(x[:-1] * y[1:] - x[1:] * y[:-1]))


def validate_rfc7946(document):
    """The RFC 7946 rules that a FeatureCollection of these geometries must follow; raises AssertionError."""
    json.loads(json.dumps(document, allow_nan=False))           # plain JSON, no NaN (§1.4 / RFC 8259)
    assert document["type"] == "FeatureCollection" and isinstance(document["features"], list)
    assert "crs" not in document, "no crs member (§4)"
    for n, feature in enumerate(document["features"]):
        where = f"features[{n}]"
        assert feature["type"] == "Feature" and "crs" not in feature, where
        assert "properties" in feature and (feature["properties"] is None or isinstance(feature["properties"], dict))
        geometry = feature["geometry"]
        assert geometry["type"] in GEOMETRIES, where
        kind, coordinates = geometry["type"], geometry["coordinates"]
        if kind == "Point":
            _position(coordinates, where)
        elif kind == "LineString":
            assert len(coordinates) >= 2, f"{where}: a LineString has two or more positions (§3.1.4)"
            for p in coordinates:
                _position(p, where)
        elif kind == "Polygon":
            for r, ring in enumerate(coordinates):
                assert len(ring) >= 4, f"{where}: a linear ring has four or more positions (§3.1.6)"
                assert ring[0] == ring[-1], f"{where}: the ring is closed (§3.1.6)"
                for p in ring:
                    _position(p, where)
                area = _signed_area(ring)
                assert (area > 0) if r == 0 else (area < 0), f"{where}: right-hand rule (§3.1.6)"
        else:  # pragma: no cover - not written by adjust
            raise AssertionError(f"{where}: unexpected {kind}")


@pytest.fixture(scope="module")
def solved(request):
    root = __import__("pathlib").Path(__file__).resolve().parent.parent / "examples"
    return adjust.solve(adjust.load(root / "barcelona_port_lonlat.toml"))


def test_geojson_is_valid_rfc7946(solved):
    validate_rfc7946(to_geojson(solved))


def _first_ring(document):
    return next(f for f in document["features"] if f["geometry"]["type"] == "Polygon")["geometry"]["coordinates"][0]


@pytest.mark.parametrize("breakage", [
    lambda d: _first_ring(d).reverse(),                    # clockwise exterior ring
    lambda d: _first_ring(d).pop(),                        # ring not closed
    lambda d: d.update(crs={"type": "name"}),              # a crs member
    lambda d: [p.reverse() for p in _first_ring(d)],       # [lat, lon]: lat 41 fine, but the ring turns clockwise
    lambda d: d["features"][0]["geometry"].update(coordinates=[200.0, 41.0]),
])
def test_validator_rejects_what_rfc7946_forbids(solved, breakage):
    document = json.loads(json.dumps(to_geojson(solved)))
    breakage(document)
    with pytest.raises(AssertionError):
        validate_rfc7946(document)


def test_features_are_the_solution(solved):
    g = solved.problem.georeference
    features = to_geojson(solved)["features"]
    kinds = [f["properties"]["kind"] for f in features]
    assert kinds.count("station") == 1 and kinds.count("ray") == 5 and kinds.count("landmark") == 5
    assert kinds.count("ellipse") == 2                  # r = 0: the 1σ and the 95 % ellipse, a priori only
    estimate = solved.stations["mirador"]
    station = next(f for f in features if f["properties"]["kind"] == "station")
    np.testing.assert_allclose(station["geometry"]["coordinates"], g.lonlat(estimate.xy)[0], atol=10 ** -DECIMALS)
    # each vertex of the rings, back in the plane, lies on its ellipse: (p − X)ᵀ Σ⁻¹ (p − X) = k²
    inverse = np.linalg.inv(estimate.covariance)
    transformer = __import__("pyproj").Transformer.from_crs("EPSG:4326", g._plane_crs, always_xy=True)
    for feature, k in zip((f for f in features if f["properties"]["kind"] == "ellipse"),
                          (1.0, estimate.ellipse_confidence["scale"])):
        ring = np.array(feature["geometry"]["coordinates"][0])
        assert len(ring) == RING_VERTICES + 1
        plane = np.column_stack(transformer.transform(ring[:, 0], ring[:, 1])) - estimate.xy
        q = np.sqrt(np.einsum("ij,jk,ik->i", plane, inverse, plane))
        # rounding to 1e-9° moves a vertex ≤ 0.08 mm, which changes √q by ≤ 0.08 mm / b
        assert np.max(np.abs(q - k)) <= 0.08e-3 / estimate.ellipse["semi_minor"] + 1e-9
    for feature in (f for f in features if f["properties"]["kind"] == "ray"):
        lid = feature["properties"]["landmark"]
        np.testing.assert_allclose(feature["geometry"]["coordinates"][1], g.lonlat(solved.landmarks[lid]["xy"])[0],
                                   atol=10 ** -DECIMALS)
    landmark = next(f for f in features if f["properties"]["kind"] == "landmark")
    assert landmark["properties"]["map_residual_m"] == pytest.approx([0.0, 0.0], abs=1e-6)
    assert set(landmark["properties"]["image_residuals"]) == {"photo1.u"}


def test_ellipse_ring_is_counter_clockwise_and_on_the_ellipse():
    ellipse = {"semi_major": 3.0, "semi_minor": 1.0, "angle_deg": 30.0}
    ring = ellipse_ring([10.0, 20.0], ellipse, vertices=36)
    assert _signed_area(ring.tolist()) > 0 and np.all(ring[0] == ring[-1])
    axis = np.radians(30.0)
    local = (ring - [10.0, 20.0]) @ np.array([[np.cos(axis), -np.sin(axis)], [np.sin(axis), np.cos(axis)]])
    np.testing.assert_allclose((local[:, 0] / 3.0) ** 2 + local[:, 1] ** 2, 1.0, rtol=1e-12)


def test_a_plane_problem_cannot_be_exported(repo_root):
    solution = adjust.solve(adjust.load(repo_root / "examples/barcelona_port.toml"))
    with pytest.raises(ProblemError, match="'crs'.*'lonlat"):
        to_geojson(solution)
