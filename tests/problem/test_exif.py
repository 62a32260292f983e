"""EXIF (adjust.problem.exif): the tags read, the principal distance and its σ, the problem fields, the check."""

import json
import math
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from PIL.TiffImagePlugin import IFDRational

import adjust
from adjust.cli import main
from adjust.errors import ProblemError
from adjust.problem.exif import DEFAULT_GPS_SIGMA_M, FOCAL_SIGMA, read_exif
from helpers import write_jpeg

ROOT = Path(__file__).resolve().parents[2]
NURNBERG = ROOT / "examples/nurnberg"


def test_orientation_turns_the_size_and_35mm_focal_is_on_the_diagonal(tmp_path):
    info = read_exif(write_jpeg(tmp_path / "p.jpg", (4032, 3024), orientation=6, exif_tags={0xA405: 26}))
    assert (info.width, info.height, info.orientation) == (3024, 4032, 6)
    assert info.principal_distance == pytest.approx(26 * 5040 / math.hypot(24, 36))
    # σ: the integer mm (1/√12 mm) and half the gap to the width definition (26 · 4032 / 36)
    width_c = 26 * 4032 / 36
    expected = math.hypot(info.principal_distance / 26 / math.sqrt(12), (info.principal_distance - width_c) / 2)
    assert info.principal_distance_sigma == pytest.approx(expected)
    assert info.principal_point == 3024 / 2 and not info.has_gps


def test_focal_plane_resolution_is_preferred_and_rescaled(tmp_path):
    # 5.6 mm on a sensor of 1000 px per cm (unit 3); the stored image is half the recorded width
    tags = {0x920A: IFDRational(56, 10), 0xA20E: IFDRational(1000, 1), 0xA210: 3, 0xA405: 30, 0xA002: 1280}
    info = read_exif(write_jpeg(tmp_path / "p.jpg", (640, 480), exif_tags=tags))
    assert info.principal_distance == pytest.approx(5.6 * 100 * 0.5)
    assert info.principal_distance_sigma == pytest.approx(FOCAL_SIGMA * info.principal_distance)
    assert "FocalPlaneXResolution" in info.principal_distance_source


def test_gps_south_west_and_direction(tmp_path):
    gps = {1: "S", 2: (IFDRational(33, 1), IFDRational(52, 1), IFDRational(1234, 100)), 3: "W",
           4: (IFDRational(151, 1), IFDRational(12, 1), IFDRational(30, 1)), 16: "M", 17: IFDRational(4105, 10),
           31: IFDRational(5, 1)}
    info = read_exif(write_jpeg(tmp_path / "p.jpg", gps=gps))
    assert info.lat == pytest.approx(-(33 + 52 / 60 + 12.34 / 3600))
    assert info.lon == pytest.approx(-(151 + 12 / 60 + 30 / 3600))
    assert info.image_direction_deg == pytest.approx(50.5) and info.image_direction_ref == "M"
    assert info.gps_sigma_m == 5.0
    assert "GPSImgDirection 50.5° (from magnetic north)" in info.summary()


def test_no_tags_and_bad_files(tmp_path):
    info = read_exif(write_jpeg(tmp_path / "p.jpg"))
    assert info.principal_distance is None and not info.has_gps and info.orientation == 1
    assert "a projective camera" in info.summary()
    (tmp_path / "x.jpg").write_bytes(b"not a jpeg")
    with pytest.raises(ProblemError, match="x.jpg: cannot read"):
        read_exif(tmp_path / "x.jpg")
    with pytest.raises(ProblemError, match="no such image"):
        read_exif(tmp_path / "missing.jpg")


def test_cli_prints_and_writes_json_and_refuses_junk(tmp_path, capsys):
    out = tmp_path / "e.json"
    assert main(["exif", str(NURNBERG / "nurnberg.jpg"), "--json", str(out)]) == 0
    text = capsys.readouterr().out
    # the real photo's tags (an iPhone XR): 26 mm-equivalent, GPS 49°27'27.22" N 11°04'37.23" E ± 7.95 m
    assert "GPSImgDirection 206.0° (from true north)" in text and "c = 3028.7 ± 67.3 px" in text
    assert "camera        Apple iPhone XR" in text
    doc = json.loads(out.read_text())
    assert doc["focal_35mm"] == 26 and doc["focal_mm"] == 4.25
    assert (doc["lat"], doc["lon"]) == pytest.approx((49.457561111, 11.077008333), abs=1e-8)
    assert doc["gps_sigma_m"] == pytest.approx(7.9546, abs=1e-4)
    (tmp_path / "junk.jpg").write_bytes(b"\xff\xd8junk")
    result = subprocess.run([sys.executable, "-m", "adjust.cli", "exif", str(tmp_path / "junk.jpg")],
                            cwd=tmp_path, capture_output=True, text=True)
    assert result.returncode == 2 and result.stderr.count("\n") == 1 and "Traceback" not in result.stderr


@pytest.fixture(scope="module")
def nurnberg():
    return adjust.solve(adjust.load(NURNBERG / "nurnberg.toml"))


def test_nurnberg_is_solved_through_exif_with_the_gps_distance_in_the_report(nurnberg):
    reference = json.loads((ROOT / "examples/real_photos/real_photos.json").read_text())
    photo = nurnberg.problem.photos[0]
    assert photo.camera == "calibrated" and photo.exif.calibrated
    assert photo.focal == pytest.approx(photo.exif.info.principal_distance) and photo.principal_point == 2016
    check = nurnberg.gps_checks["photographer"]
    answer = nurnberg.summary().split("\nproblem")[0]
    assert f"lies {check['distance_m']:.1f} m from the solution" in answer
    assert "the solution's 95% region" in answer and "GPS's 95% circle" in answer
    # the distance, by the geodesic between the reported lon/lat and the EXIF GPS
    from pyproj import Geod
    doc = nurnberg.to_dict()["answer"]["stations"]["photographer"]
    _, _, distance = Geod(ellps="WGS84").inv(doc["lon_deg"], doc["lat_deg"], check["lon_deg"], check["lat_deg"])
    assert check["distance_m"] == pytest.approx(distance, abs=0.01)
    assert doc["gps_check"]["distance_m"] == check["distance_m"]
    # the tests say what the numbers say
    station = nurnberg.stations["photographer"]
    gps = nurnberg.problem.georeference.from_wgs84([[check["lon_deg"], check["lat_deg"]]])[0]
    delta = gps - station.xy
    assert check["inside_solution_ellipse"] == station.inside_stated_region(gps)
    assert station.inside_stated_region(gps) == (delta @ np.linalg.solve(station.covariance, delta)
                                                 <= station.region_scale[0] ** 2)
    sigma = check["gps_sigma_m"] * nurnberg.problem.georeference.scale(gps[None])[0]
    assert check["gps_sigma_source"] == "EXIF GPSHPositioningError"
    assert check["inside_gps_circle"] == (np.hypot(*delta) <= sigma * math.sqrt(check["chi2_quantile"]) + 1e-9)
    # the phone's GPS is 10.2 m from the position the case states (its 'truth'), within its own 2σ
    from pyproj import Geod
    lat, lon = reference["cases"]["nurnberg"]["truth"]
    assert Geod(ellps="WGS84").inv(lon, lat, check["lon_deg"], check["lat_deg"])[2] == pytest.approx(10.21, abs=0.01)
    assert "GPSImgDirection 206.0° (true north)" in nurnberg.summary()


def _copy_case(tmp_path, replace):
    shutil.copy(NURNBERG / "nurnberg.jpg", tmp_path)
    text = (NURNBERG / "nurnberg.toml").read_text()
    for old, new in replace:
        assert old in text
        text = text.replace(old, new)
    (tmp_path / "case.toml").write_text(text)
    return tmp_path / "case.toml"


def test_gps_prior_pulls_the_station_and_says_it_is_no_check(tmp_path, nurnberg):
    path = _copy_case(tmp_path, [("sigma = 3.0\n", "sigma = 3.0\ngps_prior_sigma_m = 2.0\n")])
    solution = adjust.solve(adjust.load(path))
    check = solution.gps_checks["photographer"]
    assert check["prior"] and check["distance_m"] < nurnberg.gps_checks["photographer"]["distance_m"] / 2
    assert solution.redundancy == nurnberg.redundancy + 2
    assert "the GPS is a prior of this solution, not an independent check" in solution.summary()


def test_default_gps_sigma_and_projective_offer(tmp_path):
    path = _copy_case(tmp_path, [('camera = "calibrated"', 'camera = "projective"')])
    write_jpeg(tmp_path / "nurnberg.jpg", (4032, 3024), exif_tags={0xA405: 26},
               gps={1: "N", 2: (IFDRational(49, 1), IFDRational(27, 1), IFDRational(2722, 100)), 3: "E",
                    4: (IFDRational(11, 1), IFDRational(4, 1), IFDRational(3723, 100))})
    solution = adjust.solve(adjust.load(path))
    check = solution.gps_checks["photographer"]
    assert check["gps_sigma_m"] == DEFAULT_GPS_SIGMA_M and check["gps_sigma_source"].startswith("assumed")
    assert 'offered: camera = "calibrated" would use them' in solution.summary()


@pytest.mark.parametrize("replace, message", [
    ([('exif = "nurnberg.jpg"', 'exif = "missing.jpg"')], "missing.jpg: no such image file"),
    ([("sigma = 3.0\n", "sigma = 3.0\ngps_sigma_m = -1\n")], "gps_sigma_m: must be positive"),
    ([("sigma = 3.0\n", "sigma = 3.0\ngps_sigma_m = 1\ngps_prior_sigma_m = 1\n")], "not both"),
    ([('exif = "nurnberg.jpg"', 'gps_sigma_m = 5.0')], "given without exif"),
])
def test_bad_exif_fields_name_the_field(tmp_path, replace, message):
    with pytest.raises(ProblemError, match=message):
        adjust.load(_copy_case(tmp_path, replace))


def test_calibrated_without_a_focal_length_in_exif_fails(tmp_path):
    path = _copy_case(tmp_path, [])
    write_jpeg(tmp_path / "nurnberg.jpg", (4032, 3024))
    with pytest.raises(ProblemError, match=r"photos\[0\]\.exif: nurnberg.jpg gives no focal length"):
        adjust.load(path)


def test_a_frame_photo_takes_its_camera_from_exif_as_priors(tmp_path):
    """c, u0 = W/2 and v0 = H/2 (v up from the bottom row) from the EXIF, each to its σ: a stochastic interior."""
    from adjust.problem.exif import PRINCIPAL_POINT_SIGMA
    write_jpeg(tmp_path / "f.jpg", (2000, 1500), exif_tags={0xA405: 26})
    landmarks = [{"id": f"S{i}", "xy": [1000.0 * i, 3000.0 + 200 * i], "z": 100.0 * (i % 3), "sigma": 1.0}
                 for i in range(6)]
    photo = {"id": "f", "station": "s", "camera": "frame", "exif": "f.jpg", "sigma": 1.0,
             "u": {f"S{i}": 100.0 + 300 * i for i in range(6)}, "v": {f"S{i}": 700.0 + 10 * i for i in range(6)}}
    problem = adjust.from_dict({"landmarks": landmarks, "photos": [photo]}, base=tmp_path)
    loaded = problem.photos[0]
    info = read_exif(tmp_path / "f.jpg")
    assert (loaded.focal, loaded.principal_point, loaded.principal_point_v) == (info.principal_distance, 1000.0, 750.0)
    assert np.allclose(np.sqrt(np.diag(loaded.interior_covariance)),
                       [info.principal_distance_sigma, PRINCIPAL_POINT_SIGMA * 2000, PRINCIPAL_POINT_SIGMA * 2000])
    assert loaded.exif.calibrated
    adjustment, _ = adjust.build_adjustment(problem)
    assert adjustment.blocks["photo:f:interior"].status == "stochastic"


@pytest.mark.parametrize("field, value, message", [
    ("width", 0, "exif.width: expected a whole number of pixels, got 0"),
    ("orientation", 9, "exif.orientation: expected a whole number of pixels, got 9"),
    ("lat", 10 ** 400, "exif.lat: expected a finite number, got 1000"),
    ("lon", "11", "exif.lon: expected a finite number, got 11"),
    ("make", "a\u202eb", "exif.make:"),
    ("path", "", "exif.path: expected a text"),
])
def test_the_exif_a_page_keeps_reads_back_as_it_was_written_or_is_refused(repo_root, field, value, message):
    """ExifInfo.from_dict(to_dict()) is the same EXIF (the page keeps the server's reading of its photo); a value
    that no reading gives is refused naming the field."""
    from adjust.problem.exif import ExifInfo, read_exif
    info = read_exif(repo_root / "examples" / "nurnberg" / "nurnberg.jpg")
    assert ExifInfo.from_dict(json.loads(json.dumps(info.to_dict()))) == info
    with pytest.raises(ProblemError) as caught:
        ExifInfo.from_dict({**info.to_dict(), field: value})
    assert str(caught.value).startswith(message)
