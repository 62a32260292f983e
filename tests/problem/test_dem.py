"""DEM heights (adjust.problem.dem): the SRTM tile and its GeoTIFF crop against known samples and the raw grid."""

import json
import zipfile
from pathlib import Path

import numpy as np
import pytest

import adjust
from adjust.errors import ProblemError
from adjust.problem.dem import DEM_SIGMA_M, read_dem
from helpers import need

rasterio = need("rasterio")
DATA = Path(__file__).resolve().parents[1] / "data"
ROOT = Path(__file__).resolve().parents[2]
TILE, CROP = DATA / "N49E011.hgt.zip", DATA / "dem_nurnberg_srtm3_N49E011.tif"


def _known_samples():
    """The Nürnberg landmarks and camera with the bilinear SRTM3 heights of real_photos_heights.json (0.1 m)."""
    case = json.loads((ROOT / "examples/real_photos/real_photos_heights.json").read_text())["cases"]["nurnberg"]
    points = [lm["latlng"] for lm in case["landmarks"]] + [case["camera"]["latlng"]]
    heights = [lm["dem"]["srtm3_N49E011"]["bilinear_m"] for lm in case["landmarks"]]
    heights.append(case["camera"]["dem"]["srtm3_N49E011"]["bilinear_m"])
    return np.array(points)[:, ::-1], np.array(heights)


@pytest.mark.parametrize("path", [TILE, CROP], ids=["hgt.zip", "tif"])
def test_heights_are_the_known_bilinear_samples(path):
    lonlat, expected = _known_samples()
    terrain = read_dem(path)
    assert terrain.crs == "EPSG:4326"
    assert np.allclose(terrain.heights_at(lonlat), expected, atol=0.05 + 1e-9)     # printed to 0.1 m


def test_the_tile_is_read_as_the_raw_big_endian_grid_with_pixel_centres_on_whole_arc_seconds():
    with zipfile.ZipFile(TILE) as archive:
        raw = np.frombuffer(archive.read("N49E011.hgt"), dtype=">i2").reshape(1201, 1201).astype(float)
    terrain = read_dem(TILE)
    assert terrain.shape == (1201, 1201) and terrain.driver == "SRTMHGT"
    rng = np.random.default_rng(11)
    rows, cols = rng.integers(0, 1201, 50), rng.integers(0, 1201, 50)
    lon, lat = 11 + cols / 1200, 50 - rows / 1200          # sample (row, col) stands at 50° − row·3″, 11° + col·3″
    assert np.allclose(terrain.sample(lon, lat), raw[rows, cols], rtol=0, atol=1e-6)
    # halfway between two samples: their mean; at the centre of four: the mean of four
    r, c = 600, 400
    assert terrain.sample(11 + (c + 0.5) / 1200, 50 - r / 1200)[0] == pytest.approx(raw[r, c:c + 2].mean())
    assert terrain.sample(11 + (c + 0.5) / 1200, 50 - (r + 0.5) / 1200)[0] == pytest.approx(raw[r:r + 2, c:c + 2].mean())


def test_the_crop_is_the_tile():
    tile, crop = read_dem(TILE), read_dem(CROP)
    lon = np.linspace(11.01, 11.1, 37)
    lat = np.linspace(49.41, 49.47, 37)
    assert np.allclose(tile.sample(lon, lat), crop.sample(lon, lat), rtol=0, atol=1e-9)


def test_outside_and_voids_are_nan(tmp_path):
    import rasterio
    from rasterio.transform import Affine
    grid = np.array([[100, 110, 120], [130, -32768, 150], [160, 170, 180]], dtype=np.int16)
    path = tmp_path / "v.tif"
    with rasterio.open(path, "w", driver="GTiff", height=3, width=3, count=1, dtype="int16", crs="EPSG:4326",
                       transform=Affine(0.5, 0.0, 10.0, 0.0, -0.5, 50.0), nodata=-32768) as out:
        out.write(grid, 1)
    terrain = read_dem(path)
    # pixel centres at lon 10.25, 10.75, 11.25; lat 49.75, 49.25, 48.75
    assert terrain.sample(10.25, 49.75)[0] == 100 and terrain.sample(10.5, 49.75)[0] == 105
    assert np.isnan(terrain.sample(10.5, 49.5)[0])          # next to the void
    assert np.isnan(terrain.sample(9.0, 49.5)[0]) and np.isnan(terrain.sample(10.25, 51.0)[0])
    assert terrain.sample(11.25, 48.75)[0] == 180           # the last sample itself


def test_a_problem_takes_landmark_heights_from_its_dem(tmp_path):
    (tmp_path / "t.hgt.zip").write_bytes(TILE.read_bytes())
    lonlat, expected = _known_samples()
    data = {"dem": "t.hgt.zip",
            "landmarks": [{"id": f"L{i}", "lonlat": ll.tolist()} for i, ll in enumerate(lonlat[:6])]
                         + [{"id": "Z", "lonlat": [11.05, 49.45], "z": 400.0, "sigma_z": 2.0},
                            {"id": "far", "lonlat": [12.5, 49.45]}],
            "photos": [{"id": "p", "station": "s", "sigma": 1.0, "u": {f"L{i}": 100.0 * i for i in range(6)}}]}
    problem = adjust.from_dict(data, base=tmp_path)
    assert problem.terrain is not None and problem.terrain.driver == "SRTMHGT"
    for i in range(6):
        lm = problem.landmarks[f"L{i}"]
        assert lm.z == pytest.approx(expected[i], abs=0.05 + 1e-9) and lm.z_variance == pytest.approx(DEM_SIGMA_M ** 2)
    assert problem.landmarks["Z"].z == 400.0 and problem.landmarks["Z"].z_variance == 4.0     # given: kept
    assert problem.landmarks["far"].z is None                                                # off the tile
    assert problem.terrain_heights == tuple(f"L{i}" for i in range(6))
    # a DEM that no frame photo uses changes no estimate, and says so; the heights it gave are listed as defaults
    solution = adjust.solve(problem)
    assert any("changes no estimate: only frame photos" in w for w in solution.warnings)
    assert any(d.startswith("6 landmarks (L0, L1, L2, L3, L4, L5): height from the DEM") for d in solution.defaults)


@pytest.mark.parametrize("change, message", [
    ({"dem": "missing.tif"}, r"<problem>: dem: .*missing.tif: no such DEM file"),
    ({"dem": "."}, r"<problem>: dem: .*: a directory, not a DEM file"),
    ({"landmarks": [{"id": "A", "xy": [0.0, 0.0], "sigma": 1.0}]}, "a DEM needs a geographic problem"),
])
def test_bad_dem_fields_name_the_field(tmp_path, change, message):
    (tmp_path / "t.tif").write_bytes(CROP.read_bytes())
    data = {"dem": "t.tif", "landmarks": [{"id": "A", "lonlat": [11.05, 49.45], "sigma": 1.0}],
            "photos": [{"id": "p", "station": "s", "sigma": 1.0, "u": {"A": 1.0}}], **change}
    with pytest.raises(ProblemError, match=message):
        adjust.from_dict(data, base=tmp_path)


def test_a_zip_of_two_rasters_and_no_rasterio_are_named(tmp_path, monkeypatch):
    with zipfile.ZipFile(tmp_path / "two.zip", "w") as archive:
        archive.writestr("a.hgt", b"x")
        archive.writestr("b.hgt", b"y")
    with pytest.raises(ProblemError, match="must hold exactly one raster"):
        read_dem(tmp_path / "two.zip")
    monkeypatch.setitem(__import__("sys").modules, "rasterio", None)
    with pytest.raises(ProblemError, match=r"needs rasterio: pip install 'adjust-engine\[dem\]'"):
        read_dem(CROP)


def test_a_dem_that_declares_too_many_pixels_is_refused_before_it_is_read(tmp_path):
    """A hostile file: 20 000 × 20 000 pixels declared (4e8, 3.2 GB as heights) in a few kB of empty tiles."""
    from rasterio.transform import Affine
    from adjust.problem.dem import MAX_PIXELS
    path = tmp_path / "huge.tif"
    with rasterio.open(path, "w", driver="GTiff", height=20000, width=20000, count=1, dtype="int16",
                       crs="EPSG:4326", transform=Affine(1e-4, 0, 10.0, 0, -1e-4, 50.0), tiled=True,
                       compress="deflate", sparse_ok=True):
        pass
    assert path.stat().st_size < 10 ** 6 and 20000 * 20000 > MAX_PIXELS
    with pytest.raises(ProblemError, match=r"20000 × 20000 pixels is more than a DEM read here may have"):
        read_dem(path)


def test_a_one_dimensional_photos_camera_height_is_its_z_or_the_dem_under_it(tmp_path):
    """The height the level check of :mod:`adjust.location.caveats` puts a 1-D photo's camera at: the station's z,
    else the DEM's ground under the solved station plus above_ground (EYE_HEIGHT_M when not given)."""
    from adjust.location.caveats import EYE_HEIGHT_M, camera_height

    (tmp_path / "t.hgt.zip").write_bytes(TILE.read_bytes())
    lonlat, _ = _known_samples()
    data = {"dem": "t.hgt.zip", "landmarks": [{"id": f"L{i}", "lonlat": ll.tolist()} for i, ll in enumerate(lonlat[:6])],
            "photos": [{"id": "p", "station": "s", "sigma": 1.0, "u": {f"L{i}": 100.0 * i for i in range(6)}}]}
    station_lonlat = lonlat[6]
    problem = adjust.from_dict(data, base=tmp_path)
    xy = problem.georeference.from_wgs84([station_lonlat])[0]
    ground = float(read_dem(TILE).heights_at(np.array([station_lonlat]))[0])
    assert camera_height(problem, "s", xy) == (pytest.approx(ground + EYE_HEIGHT_M), "1.6 m above the DEM's ground")
    data["stations"] = [{"id": "s", "above_ground": 30.0, "sigma_above_ground": 1.0}]
    problem = adjust.from_dict(data, base=tmp_path)
    assert camera_height(problem, "s", xy) == (pytest.approx(ground + 30.0), "30 m above the DEM's ground")
    data["stations"] = [{"id": "s", "z": 420.0}]
    assert camera_height(adjust.from_dict(data, base=tmp_path), "s", xy) == (420.0, "its station's z")
    data["stations"] = [{"id": "s", "z0": 420.0}]
    with pytest.raises(ProblemError, match="z0 given, but no frame photo is taken from this station"):
        adjust.from_dict(data, base=tmp_path)
