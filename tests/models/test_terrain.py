"""A camera on the terrain (adjust.models.terrain, adjust.problem.dem.PlaneSurface, stations' above_ground)."""

import math

import numpy as np
import pytest

import adjust
from adjust.engine.model import numerical_jacobian
from adjust.errors import ProblemError
from adjust.models.terrain import HeightAboveSurface
from helpers import need

rasterio = need("rasterio")
FD_RTOL = 1e-6


def _hill(xy):
    """An analytic surface and its gradient: a slope with a hill on it."""
    x, y = xy[:, 0], xy[:, 1]
    z = 1000 + 0.3 * x - 0.1 * y + 200 * np.exp(-((x - 500) ** 2 + y ** 2) / 1e6)
    g = 200 * np.exp(-((x - 500) ** 2 + y ** 2) / 1e6) * -2 / 1e6
    return z, np.column_stack([0.3 + g * (x - 500), -0.1 + g * y])


@pytest.mark.parametrize("xy", [[0.0, 0.0], [812.5, -310.0], [-2000.0, 1500.0]])
def test_the_model_jacobian_matches_finite_differences(xy):
    model = HeightAboveSurface(_hill)
    blocks = [np.array(xy), np.array([1234.5])]
    (h,), _ = model.evaluate(*blocks)
    assert h == pytest.approx(1234.5 - _hill(np.array([xy]))[0][0])
    for a, n in zip(model.jacobian(*blocks), numerical_jacobian(model, blocks)):
        assert np.allclose(a, n, rtol=0, atol=FD_RTOL * max(np.max(np.abs(n)), 1e-12))


def _write_dem(path, lon0=7.0, lat0=46.0, step=1 / 1200, size=241, slope=0.3):
    """A 3″ GeoTIFF: a slope rising `slope` m per m to the east (≈ 0.3 · 64 m per 3″ at 46° N) plus a bump."""
    from rasterio.transform import Affine
    cols, rows = np.meshgrid(np.arange(size), np.arange(size))
    lon, lat = lon0 + (cols + 0.5) * step, lat0 + size * step - (rows + 0.5) * step
    east = (lon - (lon0 + size * step / 2)) * 111320 * math.cos(math.radians(46.05))
    z = 1500 + slope * east + 80 * np.sin(lat * 400)
    with rasterio.open(path, "w", driver="GTiff", height=size, width=size, count=1, dtype="float32",
                       crs="EPSG:4326", transform=Affine(step, 0.0, lon0, 0.0, -step, lat0 + size * step)) as out:
        out.write(z.astype(np.float32), 1)
    return path


def test_the_plane_surface_gradient_is_the_derivative_of_its_heights(tmp_path):
    from adjust.problem.crs import WGS84, Georeference
    from adjust.problem.dem import PlaneSurface, read_dem
    terrain = read_dem(_write_dem(tmp_path / "t.tif"))
    surface = PlaneSurface(terrain, Georeference.centred(WGS84, np.array([[7.1, 46.1]])))
    rng = np.random.default_rng(4)
    for xy in rng.uniform(-3000, 3000, (6, 2)):
        z, gradient = surface(xy)
        h = 0.5            # inside one 64 × 93 m cell, where the bilinear surface is smooth
        numeric = [(surface(xy + h * e)[0][0] - surface(xy - h * e)[0][0]) / (2 * h) for e in np.eye(2)]
        assert np.allclose(gradient[0], numeric, rtol=1e-6, atol=1e-9)
    lon, lat = 7.1, 46.1
    col, row = terrain.pixel(lon, lat)
    assert terrain.sample_with_gradient(lon, lat)[0] == pytest.approx(terrain.sample(lon, lat))


def _scene(tmp_path, above_ground=None, noise=0.5, seed=3):
    """Ten summits seen from a station 1.6 m above a slope; (data, true station xy in the problem's plane)."""
    from adjust.models.tilted import EARTH_CURVATURE, TiltedPhoto
    from adjust.problem.crs import WGS84, Georeference
    from adjust.problem.dem import PlaneSurface, read_dem
    dem = _write_dem(tmp_path / "t.tif")
    rng = np.random.default_rng(seed)
    frame = Georeference.centred(WGS84, np.array([[7.1, 46.1]]))
    bearings = np.radians(70 + np.linspace(-30, 30, 10))
    distance = rng.uniform(3000, 9000, 10)
    local = np.column_stack([distance * np.cos(bearings), distance * np.sin(bearings)])
    heights = rng.uniform(1800, 3200, 10)
    lonlat = frame.lonlat(local)
    landmarks = [{"id": f"S{i}", "lonlat": ll.tolist(), "z": float(h), "sigma": 0.5, "sigma_z": 0.5}
                 for i, (ll, h) in enumerate(zip(lonlat, heights))]
    photo = {"id": "p", "station": "col", "camera": "frame", "sigma": 1.0, "focal": 2000.0, "u0": 1500.0,
             "v0": 1000.0, "u": {f"S{i}": 0.0 for i in range(10)}, "v": {f"S{i}": 0.0 for i in range(10)}}
    data = {"dem": dem.name, "landmarks": landmarks, "photos": [photo]}
    first = adjust.from_dict(data, base=tmp_path)
    plane = first.georeference
    station = plane.from_wgs84(frame.lonlat(np.zeros(2)))[0]
    ground = PlaneSurface(read_dem(dem), plane)(station)[0][0]
    blocks = [station, np.array([ground + 1.6]), np.radians([70.0, 4.0, 0.0]), np.array([2000.0, 1500.0, 1000.0]),
              np.zeros(1)]
    for k in range(10):
        blocks += [first.landmarks[f"S{k}"].xy, np.array([first.landmarks[f"S{k}"].z])]
    uv = TiltedPhoto(10, curvature=EARTH_CURVATURE).predict(*blocks).reshape(-1, 2)
    uv = uv + noise * rng.normal(size=uv.shape)
    photo["u"] = {f"S{i}": float(uv[i, 0]) for i in range(10)}
    photo["v"] = {f"S{i}": float(uv[i, 1]) for i in range(10)}
    if above_ground is not None:
        data["stations"] = [{"id": "col", "above_ground": above_ground[0], "sigma_above_ground": above_ground[1]}]
    return data, station, ground


def test_a_camera_on_the_terrain_is_held_to_it_and_counts_in_the_redundancy(tmp_path):
    data, truth, ground = _scene(tmp_path)
    free = adjust.solve(adjust.from_dict(data, base=tmp_path))
    data, truth, ground = _scene(tmp_path, above_ground=(1.6, 2.0))
    problem = adjust.from_dict(data, base=tmp_path)
    on = adjust.solve(problem)
    assert on.redundancy == free.redundancy + 1
    assert "terrain:col" in on.adjustment.adjustment.group_by_name
    station = on.stations["col"]
    from adjust.problem.dem import PlaneSurface
    surface = PlaneSurface(problem.terrain, problem.georeference)
    # the height is tied to the ground under the station found, and both are near the truth
    assert station.z - surface(station.xy)[0][0] == pytest.approx(1.6, abs=3 * 2.0)
    assert np.hypot(*(station.xy - truth)) < 3 * np.sqrt(np.max(np.linalg.eigvalsh(station.covariance)))
    assert station.sigma_z < free.stations["col"].sigma_z
    # its row in the JSON and the report: h = z − s(x, y) adjusted, v = adjusted − observed
    (row,) = [o for o in on.to_dict()["observations"] if o["kind"] == "height above terrain"]
    assert row["points"] == ["col"] and row["value"] == 1.6 and row["sigma"] == 2.0
    assert row["adjusted"] == pytest.approx(station.z - surface(station.xy)[0][0], abs=1e-9)
    assert 0 < row["redundancy_number"] < 1 and "height above terrain" in on.summary()


@pytest.mark.parametrize("change, message", [
    ({"above_ground": 1.6}, "missing field 'sigma_above_ground'"),
    ({"above_ground": 1.6, "sigma_above_ground": 2.0, "z": 100.0}, "not both"),
])
def test_bad_terrain_fields_name_the_field(tmp_path, change, message):
    data, _, _ = _scene(tmp_path)
    data["stations"] = [{"id": "col", **change}]
    with pytest.raises(ProblemError, match=message):
        adjust.from_dict(data, base=tmp_path)


def test_above_ground_needs_a_dem(tmp_path):
    data, _, _ = _scene(tmp_path)
    data.pop("dem")
    data["stations"] = [{"id": "col", "above_ground": 1.6, "sigma_above_ground": 2.0}]
    with pytest.raises(ProblemError, match="needs a DEM"):
        adjust.from_dict(data, base=tmp_path)


@pytest.mark.parametrize("lowered, fires", [(0.0, False), (300.0, True)])
def test_a_camera_estimated_below_the_ground_says_so(tmp_path, lowered, fires):
    """The scene's ten summits given ``lowered`` m too low: the free frame camera comes out as much lower, below
    the DEM's ground under it (300 m ≫ 3 × hypot(σ_z, 9.7 m)), and the answer says so first."""
    data, truth, ground = _scene(tmp_path)
    for lm in data["landmarks"]:
        lm["z"] -= lowered
    solution = adjust.solve(adjust.from_dict(data, base=tmp_path))
    station = solution.stations["col"]
    assert station.z == pytest.approx(ground + 1.6 - lowered, abs=4 * station.sigma_z + 2)
    found = [c for c in solution.caveats["col"] if "below the DEM's ground" in c]
    assert bool(found) == fires
    if fires:
        assert found[0].startswith("station col: the camera's height") and "no camera stands there" in found[0]


def test_an_exif_gps_prior_with_an_altitude_gives_the_frame_station_its_height(tmp_path):
    """gps_prior_sigma_m on a photo whose EXIF has GPSAltitude: the station's z = the altitude ± 2 × the σ, a prior
    of the height block (not held), beside the position fix."""
    from PIL.TiffImagePlugin import IFDRational

    from adjust.problem.exif import GPS_ALTITUDE_SIGMA_FACTOR
    from helpers import write_jpeg
    data, truth, ground = _scene(tmp_path)
    free = adjust.solve(adjust.from_dict(data, base=tmp_path))
    lon, lat = adjust.from_dict(data, base=tmp_path).georeference.lonlat(truth[None])[0]

    def dms(value):
        d = int(value)
        m = int((value - d) * 60)
        return IFDRational(d, 1), IFDRational(m, 1), IFDRational(round(((value - d) * 60 - m) * 60 * 1e4), 10_000)

    altitude = round(ground + 1.6, 1)
    write_jpeg(tmp_path / "p.jpg", (3000, 2000), gps={1: "N", 2: dms(lat), 3: "E", 4: dms(lon), 5: b"\x00",
                                                       6: IFDRational(round(altitude * 10), 10)})
    data["photos"][0].update(exif="p.jpg", gps_prior_sigma_m=5.0)
    problem = adjust.from_dict(data, base=tmp_path)
    station = problem.stations["col"]
    assert station.z == pytest.approx(altitude) and station.z_variance == pytest.approx((GPS_ALTITUDE_SIGMA_FACTOR * 5) ** 2)
    solution = adjust.solve(problem)
    assert solution.adjustment.adjustment.blocks["station:col:z"].status == "stochastic"
    assert solution.redundancy == free.redundancy + 3        # the fix (x, y) and the altitude
    assert solution.stations["col"].sigma_z < free.stations["col"].sigma_z
    assert solution.stations["col"].z == pytest.approx(altitude, abs=3 * solution.stations["col"].sigma_z)
