"""The answer first (adjust.output.answer): the report's first lines, as a person reads them, and the JSON."""

import math
import re
from pathlib import Path

import numpy as np
import pytest

import adjust
from adjust.models.geometry import axis_bearing, compass_bearing
from adjust.output.answer import MAX_LISTED, compass_point, map_links

ROOT = Path(__file__).resolve().parents[2]


@pytest.fixture(scope="module")
def lonlat():
    return adjust.solve(adjust.load(ROOT / "examples/barcelona_port_lonlat.toml"))


def first_lines(text, n=10):
    return text.splitlines()[:n]


def test_compass_bearing_of_the_issue_and_the_axes():
    # issue 15: κ = −113.53° (ccw from east) is the compass bearing 203.53°
    assert compass_bearing(math.radians(-113.53)) == pytest.approx(203.53)
    assert [compass_bearing(math.radians(k)) for k in (90, 0, -90, 180)] == pytest.approx([0, 90, 180, 270])
    assert compass_bearing(math.radians(90.0 + 1e-15)) == 0.0          # never 360
    assert compass_bearing(math.radians(90), convergence_deg=-1.5) == pytest.approx(358.5)
    assert axis_bearing(0.0) == 90.0 and axis_bearing(90.0) == 0.0 and axis_bearing(-45.0) == 135.0
    assert [compass_point(b) for b in (0, 11.2, 11.3, 203.53, 350)] == ["N", "N", "NNE", "SSW", "N"]


def test_map_links_are_lat_then_lon():
    links = map_links(2.140583, 41.386576, 127.03)
    assert links["osm_url"] == ("https://www.openstreetmap.org/?mlat=41.386576&mlon=2.140583"
                                "#map=17/41.386576/2.140583")
    assert links["geo_uri"] == "geo:41.386576,2.140583;u=127"


def test_geographic_report_opens_with_lon_lat_ellipse_bearing_and_link(lonlat):
    lines = first_lines(lonlat.summary())
    station = lonlat.to_dict()["georeference"]["stations"]["mirador"]
    lon, lat = station["lonlat"]
    where = next(line for line in lines if line.startswith("where"))
    assert f"lat {lat:.6f}°" in where and f"lon {lon:.6f}°" in where
    sure = next(line for line in lines if line.startswith("how sure"))
    e = lonlat.stations["mirador"].ellipse_stated      # r = 0: the a-priori confidence ellipse
    assert e == {**lonlat.stations["mirador"].ellipse_confidence, "basis": "a priori"}
    assert f"{e['semi_major']:.1f} m × {e['semi_minor']:.1f} m" in sure and "95%" in sure
    looking = next(line for line in lines if line.startswith("looking"))
    kappa = math.degrees(lonlat.cameras["photo1"].kappa)
    bearing = float(re.search(r"photo1 ([0-9.]+)°", looking).group(1))
    # true north: 90° − κ plus the meridian convergence at the station (−0.015° here)
    assert bearing == pytest.approx((90 - kappa + station["convergence_deg"]) % 360, abs=0.05)
    assert "true north" in looking
    assert any(f"openstreetmap.org/?mlat={lat:.6f}&mlon={lon:.6f}" in line for line in lines)
    assert any(f"geo:{lat:.6f},{lon:.6f}" in line for line in lines)
    # the caveats come first (r = 0: nothing checks the σ), the local plane's x, y only later
    caveats = lonlat.caveats["mirador"]
    assert len(caveats) == 1 and caveats[0].startswith("redundancy r = 0") and lines[4].startswith("CAVEAT")
    assert lines.index(where) < 5 + len(caveats) and not any("1911.650" in line for line in lines)


def test_the_bearing_is_true_north_by_the_geodesic(lonlat):
    """The station's answer bearing of the ellipse axis and of a ray agree with pyproj's geodesic azimuth."""
    from pyproj import Geod
    georeference = lonlat.problem.georeference
    station = lonlat.stations["mirador"].xy
    target = station + 1000.0 * np.array([math.cos(0.3), math.sin(0.3)])
    (lon1, lat1), (lon2, lat2) = georeference.lonlat(np.array([station, target]))
    azimuth, _, _ = Geod(ellps="WGS84").inv(lon1, lat1, lon2, lat2)
    assert compass_bearing(0.3, georeference.convergence_deg(station)) == pytest.approx(azimuth % 360, abs=2e-3)


def test_plane_report_gives_x_y_and_no_link():
    solution = adjust.solve(adjust.load(ROOT / "examples/barcelona_port.toml"))
    lines = first_lines(solution.summary())
    x, y = solution.stations["X"].xy if "X" in solution.stations else next(iter(solution.stations.values())).xy
    assert any(line.startswith("where") and f"x {x:.3f} m, y {y:.3f} m" in line for line in lines)
    assert not any("openstreetmap" in line or "geo:" in line for line in lines)
    assert any("grid north" in line for line in lines)
    md = solution.summary("markdown").splitlines()
    assert md[2] == "## Answer" and any(f"x {x:.3f} m" in line for line in md[:12])
    assert "where" in solution._repr_html_().split("problem")[0]


def test_json_answer_has_named_fields(lonlat):
    doc = lonlat.to_dict()["answer"]["stations"]["mirador"]
    lon, lat = lonlat.to_dict()["georeference"]["stations"]["mirador"]["lonlat"]
    assert doc["lon_deg"] == pytest.approx(lon) and doc["lat_deg"] == pytest.approx(lat)
    assert doc["ellipse"]["semi_major_m"] == pytest.approx(lonlat.stations["mirador"].ellipse_confidence["semi_major"])
    assert 0 <= doc["ellipse"]["major_axis_bearing_deg"] < 180 and doc["north"] == "true"
    assert 0 <= doc["photos"]["photo1"]["bearing_deg"] < 360 and doc["osm_url"].startswith("https://www.openstreetmap")


def test_many_stations_are_listed_up_to_a_bound_then_summarised():
    solution = adjust.solve(adjust.load(ROOT / "examples/city_archive/city_archive.toml"))
    answer = solution.summary().split("\nproblem")[0].splitlines()
    assert sum(line.startswith("where") for line in answer) == MAX_LISTED
    assert len(answer) < 6 * MAX_LISTED
    summary = next(line for line in answer if "more stations" in line)
    assert f"and {len(solution.stations) - MAX_LISTED} more stations" in summary
    majors = [s.ellipse_stated["semi_major"] for s in solution.stations.values()]
    assert f"largest {max(majors):.1f} m" in summary
    assert len(solution.to_dict()["answer"]["stations"]) == len(solution.stations)
