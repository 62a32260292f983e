"""GeoJSON export: valid RFC 7946, and the geometry is the solution's."""

import json
import math
import re
import shutil
import subprocess

import numpy as np
import pytest

from helpers import need_program, signed_area, validate_rfc7946

import adjust
from adjust.errors import ProblemError
from adjust.output.files import ANGLE_DECIMALS, DEGREE_DECIMALS, LENGTH_DECIMALS
from adjust.output.geojson import (FIELDS, LAYER, ONE_SIGMA, RING_VERTICES, SHAPEFILE_NAMES, ellipse_ring,
                                   shapefile_sql, to_geojson)


@pytest.fixture(scope="module")
def solved(request):
    root = __import__("pathlib").Path(__file__).resolve().parents[2] / "examples"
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
    assert kinds.count("view") == 1
    # r = 0: the 1σ and the 95 % ellipse, a priori only
    assert kinds.count("ellipse_1sigma") == 1 and kinds.count("ellipse_95") == 1
    estimate = solved.stations["mirador"]
    station = next(f for f in features if f["properties"]["kind"] == "station")
    np.testing.assert_allclose(station["geometry"]["coordinates"], g.lonlat(estimate.xy)[0], atol=10 ** -DEGREE_DECIMALS)
    assert station["properties"]["semi_major_m"] == round(estimate.ellipse["semi_major"], LENGTH_DECIMALS)
    assert station["properties"]["semi_major_conf_m"] == round(estimate.ellipse_confidence["semi_major"],
                                                               LENGTH_DECIMALS)
    # each vertex of the rings, back in the plane, lies on its ellipse: (p − X)ᵀ Σ⁻¹ (p − X) = k²
    inverse = np.linalg.inv(estimate.covariance)
    transformer = __import__("pyproj").Transformer.from_crs("EPSG:4326", g.plane_crs, always_xy=True)
    for feature, k in zip((f for f in features if f["properties"]["kind"].startswith("ellipse_")),
                          (1.0, estimate.ellipse_confidence["scale"])):
        ring = np.array(feature["geometry"]["coordinates"][0])
        assert len(ring) == RING_VERTICES + 1
        plane = np.column_stack(transformer.transform(ring[:, 0], ring[:, 1])) - estimate.xy
        q = np.sqrt(np.einsum("ij,jk,ik->i", plane, inverse, plane))
        # rounding to 1e-9° moves a vertex ≤ 0.08 mm, which changes √q by ≤ 0.08 mm / b
        assert np.max(np.abs(q - k)) <= 0.08e-3 / estimate.ellipse["semi_minor"] + 1e-9
    one_sigma = next(f for f in features if f["properties"]["kind"] == "ellipse_1sigma")["properties"]
    assert one_sigma["probability"] == pytest.approx(ONE_SIGMA, abs=1e-6) and one_sigma["covariance"] == "a priori"
    for feature in (f for f in features if f["properties"]["kind"] == "ray"):
        lid = feature["properties"]["landmark"]
        np.testing.assert_allclose(feature["geometry"]["coordinates"][1], g.lonlat(solved.landmarks[lid]["xy"])[0],
                                   atol=10 ** -DEGREE_DECIMALS)
        assert feature["properties"]["image_residual"] == pytest.approx(0.0, abs=1e-4)
    landmark = next(f for f in features if f["properties"]["kind"] == "landmark")["properties"]
    # r = 0: the map residuals are zero to rounding noise, written as 0.0 (not -1e-13, not -0.0)
    for key in ("map_residual_x_m", "map_residual_y_m"):
        assert landmark[key] == 0.0 and math.copysign(1.0, landmark[key]) == 1.0


def _decimals(key):
    return LENGTH_DECIMALS if key.endswith("_m") else ANGLE_DECIMALS if key.endswith("_deg") else None


def test_properties_are_flat_typed_and_rounded(solved):
    """What fiona, GeoPackage and Shapefile need: scalar properties, the same keys on every feature of a kind."""
    by_kind = {}
    for feature in to_geojson(solved)["features"]:
        properties = feature["properties"]
        kind = properties["kind"]
        assert set(properties) <= set(FIELDS["ellipse" if kind.startswith("ellipse_") else kind]), kind
        assert by_kind.setdefault(kind, list(properties)) == list(properties), f"{kind}: keys differ"
        for key, value in properties.items():
            assert value is None or isinstance(value, (str, float)), f"{kind}.{key} = {value!r} is no scalar"
            if isinstance(value, float):
                assert math.copysign(1.0, value) == 1.0 or value != 0.0, f"{kind}.{key} is -0.0"
                if _decimals(key) is not None:
                    assert value == round(value, _decimals(key)), f"{kind}.{key} = {value!r} not rounded"
    assert "z_m" not in by_kind["station"]          # null on every station (no frame photo): left out


def test_bearings_are_azimuths_from_north(solved):
    """Clockwise from true north: 90° − the plane's ccw angle from +x, within the meridian convergence."""
    features = to_geojson(solved)["features"]
    g = solved.problem.georeference
    estimate = solved.stations["mirador"]
    convergence = abs(g.convergence_deg(estimate.xy)) + 1e-4
    for feature in features:
        p = feature["properties"]
        if p["kind"] == "ray":
            d = np.asarray(solved.landmarks[p["landmark"]]["xy"]) - estimate.xy
            expected = (90.0 - np.degrees(np.arctan2(d[1], d[0]))) % 360.0
        elif p["kind"] == "view":
            expected = (90.0 - np.degrees(solved.cameras[p["photo"]].kappa)) % 360.0
        elif p["kind"] == "station":
            expected = (90.0 - estimate.ellipse["angle_deg"]) % 180.0
        else:
            continue
        difference = (p["bearing_deg"] - expected + 180.0) % 360.0 - 180.0
        assert abs(difference) <= convergence, (p["kind"], p["bearing_deg"], expected)


def test_names_reach_the_geojson(solved):
    names = {lid: lm.name for lid, lm in solved.problem.landmarks.items()}
    assert all(names.values())
    for feature in to_geojson(solved)["features"]:
        p = feature["properties"]
        if p["kind"] == "landmark":
            assert p["name"] == names[p["id"]]
        elif p["kind"] == "ray":
            assert p["name"] == names[p["landmark"]]


def _ogr(*argv, cwd):
    return subprocess.run(argv, cwd=cwd, capture_output=True, text=True, timeout=120)


def _feature_count(info):
    return int(re.search(r"Feature Count: (\d+)", info).group(1))


def test_gdal_loads_it_into_geopackage_and_shapefiles_without_a_warning(solved, tmp_path):
    """ogr2ogr (GDAL): the whole file into one GeoPackage layer; one Shapefile per kind by shapefile_sql."""
    need_program(shutil.which("ogr2ogr") is not None, "ogr2ogr (Debian package gdal-bin)")
    document = to_geojson(solved)
    (tmp_path / "out.geojson").write_text(json.dumps(document))
    done = _ogr("ogr2ogr", "-f", "GPKG", "out.gpkg", "out.geojson", cwd=tmp_path)
    assert done.returncode == 0 and done.stderr == "" and done.stdout == ""
    info = _ogr("ogrinfo", "-so", "out.gpkg", LAYER, cwd=tmp_path)
    assert info.stderr == "" and _feature_count(info.stdout) == len(document["features"])
    kinds = {}
    for f in document["features"]:
        kinds[f["properties"]["kind"]] = kinds.get(f["properties"]["kind"], 0) + 1
    for kind, count in kinds.items():
        done = _ogr("ogr2ogr", "-f", "ESRI Shapefile", f"{kind}.shp", "out.geojson", "-sql",
                    shapefile_sql(document, kind), cwd=tmp_path)
        assert done.returncode == 0 and done.stderr == "", (kind, done.stderr)
        info = _ogr("ogrinfo", "-so", f"{kind}.shp", kind, cwd=tmp_path)
        assert info.stderr == "" and _feature_count(info.stdout) == count, kind
        fields = re.findall(r"^(\w+): (?:String|Real|Integer)", info.stdout, flags=re.MULTILINE)
        first = next(f for f in document["features"] if f["properties"]["kind"] == kind)["properties"]
        assert fields == [SHAPEFILE_NAMES.get(k, k) for k in first] and max(map(len, fields)) <= 10
    with pytest.raises(ValueError, match="no feature of kind 'ellipse_99'"):
        shapefile_sql(document, "ellipse_99")


def test_ellipse_ring_is_counter_clockwise_and_on_the_ellipse():
    ellipse = {"semi_major": 3.0, "semi_minor": 1.0, "angle_deg": 30.0}
    ring = ellipse_ring([10.0, 20.0], ellipse, vertices=36)
    assert signed_area(ring.tolist()) > 0 and np.all(ring[0] == ring[-1])
    axis = np.radians(30.0)
    local = (ring - [10.0, 20.0]) @ np.array([[np.cos(axis), -np.sin(axis)], [np.sin(axis), np.cos(axis)]])
    np.testing.assert_allclose((local[:, 0] / 3.0) ** 2 + local[:, 1] ** 2, 1.0, rtol=1e-12)


def test_a_plane_problem_cannot_be_exported(repo_root):
    solution = adjust.solve(adjust.load(repo_root / "examples/barcelona_port.toml"))
    with pytest.raises(ProblemError, match="'crs'.*'lonlat"):
        to_geojson(solution)


def test_the_docs_give_the_shapefile_names_and_the_sql_of_the_code(solved, repo_root):
    usage = (repo_root / "docs/usage.md").read_text(encoding="utf-8")
    for long, short in SHAPEFILE_NAMES.items():
        assert f"| `{long}` | `{short}` |" in usage
    assert all(len(short) <= 10 for short in SHAPEFILE_NAMES.values())
    assert f'-sql "{shapefile_sql(to_geojson(solved), "ray")}"' in usage
