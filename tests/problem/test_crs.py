"""Geographic problems: lon/lat and CRS input, the local conformal plane, results back in the CRS."""

import math

import numpy as np
import pytest

try:
    import tomllib
except ModuleNotFoundError:  # pragma: no cover
    import tomli as tomllib

import adjust
from adjust.location.georeference import station_shift_bound
from adjust.problem.crs import WGS84
from adjust.errors import ProblemError
from adjust.problem.file import from_dict

import pyproj  # noqa: E402
#: PROJ's get_factors gives the derivatives of the projection of the unit ellipsoid (a = 1)
WGS84_A = 6378137.0


@pytest.fixture(scope="module")
def twins():
    """Example 1 on the Earth: the lon/lat file and its EPSG:25831 twin, solved."""
    root = __import__("pathlib").Path(__file__).resolve().parents[2] / "examples"
    lonlat = adjust.solve(adjust.load(root / "barcelona_port_lonlat.toml"))
    utm = adjust.solve(adjust.load(root / "barcelona_port_utm.toml"))
    return lonlat, utm, root


def _utm_of(lonlat):
    return np.array(pyproj.Transformer.from_crs(WGS84, "EPSG:25831", always_xy=True).transform(*lonlat))


def test_lonlat_problem_solves_to_the_station_of_its_projected_twin(twins):
    lonlat, utm, _ = twins
    station_ll = lonlat.georeference["stations"]["mirador"]
    station_utm = utm.georeference["stations"]["mirador"]
    difference = np.linalg.norm(_utm_of(station_ll["xy_crs"]) - np.array(station_utm["xy_crs"]))
    # Both are solved in the same local transverse Mercator (GRS 80 and WGS 84 differ by 1e-10 in
    # flattening).  What differs is the rounding of the file's lon/lat to 1e-9° (≤ 0.11 mm per
    # coordinate): by Σ_X ⪰ K Σ_P Kᵀ the station moves by ≤ a·‖ΔP‖/σ_P, a the 1σ semi-major axis.
    a = lonlat.stations["mirador"].ellipse["semi_major"]
    rounding = math.radians(0.5e-9) * WGS84_A * math.sqrt(2 * 5)
    smallest = min(math.sqrt(lm.covariance[0, 0]) for lm in lonlat.problem.landmarks.values())
    assert difference <= a * rounding / smallest
    assert station_ll["projection_shift_bound_m"] < 1e-2 < a   # the stated projection error, here < 1 cm
    # the rounding changes the geometry by ~1e-7 relative (0.1 mm on 1 km), amplified in Σ by at most the
    # condition of the station's normal matrix, (a/b)² ≈ 100 here
    e = lonlat.stations["mirador"].ellipse
    np.testing.assert_allclose(lonlat.stations["mirador"].covariance, utm.stations["mirador"].covariance,
                               rtol=1.1e-7 * (e["semi_major"] / e["semi_minor"]) ** 2)


def test_plane_of_the_article_is_within_the_stated_projection_error(twins):
    """The UTM grid used as a plane (the article's assumption f) against the rigorous lon/lat solution."""
    lonlat, _, root = twins
    data = tomllib.loads((root / "barcelona_port_utm.toml").read_text())
    data.pop("crs")
    plane = adjust.solve(from_dict(data))
    rigorous = _utm_of(lonlat.georeference["stations"]["mirador"]["xy_crs"])
    difference = np.linalg.norm(plane.stations["mirador"].xy - rigorous)
    radius2 = lonlat.problem.georeference.radius2
    bound = (station_shift_bound(plane, "mirador", radius2, false_easting=500000.0, k0=0.9996)
             ["projection_shift_bound_m"]
             + station_shift_bound(lonlat, "mirador", radius2)["projection_shift_bound_m"])
    assert 1e-4 < difference <= bound   # the plane does move the station (mm), within the bound (dm)


def test_arc_to_chord_corrections_are_what_the_geodesics_say(twins):
    """Plane angle between two rays − the geodesic angle (pyproj.Geod) = δᵢ − δⱼ."""
    lonlat, _, _ = twins
    g = lonlat.problem.georeference
    station = lonlat.stations["mirador"].xy
    points = np.array([lonlat.landmarks[k]["xy"] for k in "ABCDE"])
    lon, lat = g.lonlat(station)[0]
    plon, plat = g.lonlat(points).T
    azimuth, _, _ = pyproj.Geod(ellps="WGS84").inv(np.full(5, lon), np.full(5, lat), plon, plat)
    theta = np.arctan2(points[:, 1] - station[1], points[:, 0] - station[0])
    delta = g.ray_distortion(station, points)
    i, j = np.triu_indices(5, 1)
    measured = (theta[i] - theta[j]) + np.radians(azimuth[i] - azimuth[j])   # θ ccw from east, azimuth cw from north
    # the formula drops terms O(x/R) ≈ 1e-3 relative; PROJ's tmerc is good to ~5 nm (2.5e-12 rad on 2 km)
    np.testing.assert_allclose(measured, delta[i] - delta[j], rtol=1e-2, atol=5e-12)


def test_covariance_in_the_input_crs_is_the_jacobian_of_the_projection(twins):
    lonlat, utm, _ = twins
    estimate = lonlat.stations["mirador"]
    g = lonlat.problem.georeference
    report = lonlat.georeference["stations"]["mirador"]
    lon, lat = report["lonlat"]
    factors = pyproj.Proj(g.plane_crs).get_factors(lon, lat)
    forward = WGS84_A * np.array([[factors.dx_dlam, factors.dx_dphi], [factors.dy_dlam, factors.dy_dphi]])
    jacobian = np.degrees(np.linalg.inv(forward))     # ∂(lon, lat)/∂(x, y) [°/m]
    np.testing.assert_allclose(report["cov_crs"], jacobian @ estimate.covariance @ jacobian.T, rtol=1e-6)
    # UTM ← local plane: both conformal, so J = s·R(γ_local − γ_UTM), s = k_UTM / k_local
    u = utm.problem.georeference
    station = utm.stations["mirador"]
    utm_report = utm.georeference["stations"]["mirador"]
    f_utm = pyproj.Proj("EPSG:25831").get_factors(*utm_report["lonlat"])
    f_loc = pyproj.Proj(u.plane_crs).get_factors(*utm_report["lonlat"])
    gamma = math.radians(f_loc.meridian_convergence - f_utm.meridian_convergence)
    s = f_utm.meridional_scale / f_loc.meridional_scale
    rotation = s * np.array([[math.cos(gamma), math.sin(gamma)], [-math.sin(gamma), math.cos(gamma)]])
    np.testing.assert_allclose(utm_report["cov_crs"], rotation @ station.covariance @ rotation.T, rtol=1e-6)


def _file(root, name):
    return tomllib.loads((root / name).read_text(encoding="utf-8"))


def test_landmark_sigma_is_metres_on_the_ground(twins):
    lonlat, _, root = twins
    g = lonlat.problem.georeference
    sigma = {lm["id"]: lm["sigma"] for lm in _file(root, "barcelona_port_lonlat.toml")["landmarks"]}
    for lid, landmark in lonlat.problem.landmarks.items():
        k = g.scale(landmark.xy)[0]
        np.testing.assert_allclose(landmark.covariance, (sigma[lid] * k) ** 2 * np.eye(2), rtol=1e-12)


def test_report_and_json_state_the_projection(twins):
    lonlat, _, root = twins
    text = lonlat.summary()
    assert "+proj=tmerc" in text and "EPSG:4326" in text and "arc-to-chord" in text
    doc = lonlat.to_dict()["georeference"]
    assert doc["crs"] == WGS84 and doc["projection"].startswith("+proj=tmerc")
    lon0, lat0 = doc["origin_lonlat"]
    centroid = np.mean([lm["lonlat"] for lm in _file(root, "barcelona_port_lonlat.toml")["landmarks"]], axis=0)
    np.testing.assert_allclose([lon0, lat0], centroid, atol=1e-12)     # the landmarks' centroid
    assert doc["scale_error"] < 1e-7     # (≤ 3 km)² / (2 ρν) ≈ 1e-7


BASE = {"photos": [{"id": "p", "station": "X", "sigma": 2.0,
                    "u": {"A": 66.0, "B": 216.0, "C": 401.0, "D": 757.0, "E": 1044.0}}]}
LONLAT = [[2.155399407, 41.388678317], [2.169472945, 41.389014956], [2.178627802, 41.386985837],
          [2.153639185, 41.384831245], [2.160134963, 41.381507826]]


def _lonlat_problem(**changes):
    landmarks = [{"id": k, "lonlat": list(p), "sigma": 3.0} for k, p in zip("ABCDE", LONLAT)]
    return {**BASE, "landmarks": landmarks, **changes}


@pytest.mark.parametrize("change, field", [
    (lambda d: d.update(crs="EPSG:999999"), "crs"),
    (lambda d: d.update(crs="EPSG:5773"), "crs"),                          # a vertical CRS
    (lambda d: d["landmarks"][1].update(lonlat=[41.4, 200.0]), "landmarks[1].lonlat[1]"),
    (lambda d: d["landmarks"][2].update(lonlat=[2.1]), "landmarks[2].lonlat"),
    (lambda d: d["landmarks"][3].update(xy=[1.0, 2.0]), "landmarks[3]"),   # both xy and lonlat
    (lambda d: d["landmarks"][4].pop("lonlat") and d["landmarks"][4].update(xy=[0.0, 0.0]), "landmarks[4]"),
    (lambda d: d.update(stations=[{"id": "X", "xy0": [0.0, 0.0]}]), "stations[0].xy0"),
    (lambda d: d["landmarks"][0].update(lonlat=[12.0, 41.4]), "landmarks"),   # 800 km away: no local plane
])
def test_geographic_input_errors_name_the_field(change, field):
    data = _lonlat_problem()
    change(data)
    with pytest.raises(ProblemError) as info:
        from_dict(data, source="f.toml")
    assert str(info.value).startswith(f"f.toml: {field}:")


def test_station_start_may_be_given_in_lonlat():
    data = _lonlat_problem(stations=[{"id": "X", "lonlat0": [2.1406, 41.3866]}])
    problem = from_dict(data)
    lon, lat = problem.georeference.lonlat(problem.stations["X"].xy0)[0]
    assert abs(lon - 2.1406) < 1e-9 and abs(lat - 41.3866) < 1e-9


def test_a_geographic_crs_takes_xy_as_lon_lat():
    landmarks = [{"id": k, "xy": list(p), "sigma": 3.0} for k, p in zip("ABCDE", LONLAT)]
    by_crs = adjust.solve(from_dict({**BASE, "crs": "EPSG:4326", "landmarks": landmarks}))
    by_lonlat = adjust.solve(from_dict(_lonlat_problem()))
    np.testing.assert_allclose(by_crs.stations["X"].xy, by_lonlat.stations["X"].xy, atol=1e-6)


def test_a_landmark_id_that_is_no_text_is_named_beside_a_joint_covariance():
    """Found by the generated requests of tests/serve/test_serve_hostile.py: a lon/lat problem with a joint covariance
    and a landmark whose id is a list raised TypeError (unhashable) while its blocks were scaled."""
    data = {"landmarks": [{"id": ["a"], "lonlat": [2.1, 41.3]}, {"id": "B", "lonlat": [2.2, 41.3]}],
            "landmark_covariance": [{"ids": ["B"], "cov": [[1.0, 0.0], [0.0, 1.0]]}],
            "photos": [{"id": "p", "station": "s", "u": {"B": 1.0}}]}
    with pytest.raises(adjust.ProblemError, match=r"landmarks\[0\].id: expected a non-empty string"):
        adjust.from_dict(data)


def test_each_transformation_is_made_once_per_solve(repo_root, tmp_path, monkeypatch):
    """A PROJ transformation costs ~20 ms to make (a database search): a solve with its report, JSON, GeoJSON
    and KML makes each one (source, target) once — the meridian convergence of every bearing made one per
    call (27 for example 1 in UTM, 0.8 s against 0.4 s for the whole command; benchmarks/georeferenced.py), and the
    input CRS → plane one was made for every problem though reading a problem never uses it."""
    import threading

    from adjust.cli import main
    made = []
    original = pyproj.Transformer.from_crs

    def counted(source, target, *args, **kwargs):
        made.append((str(source), str(target)))
        return original(source, target, *args, **kwargs)

    monkeypatch.setattr(pyproj.Transformer, "from_crs", staticmethod(counted))
    argv = ["solve", str(repo_root / "examples" / "barcelona_port_utm.toml"), "-q", "--json", str(tmp_path / "a.json"),
            "--geojson", str(tmp_path / "a.geojson"), "--kml", str(tmp_path / "a.kml")]
    status = []
    for _ in range(2):        # in a new thread: the transformations are kept per thread (problem.crs.transformer)
        thread = threading.Thread(target=lambda: status.append(main(argv)))
        thread.start()
        thread.join()
        assert made and len(made) == len(set(made)), made
        first, made[:] = len(made), []
    assert status == [0, 0] and first == 6
