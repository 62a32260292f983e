"""Caveats (adjust.location.caveats): each one firing, and not firing, on problems made to tell them apart."""

import math

import numpy as np
import pytest
from PIL.TiffImagePlugin import IFDRational

import adjust
from adjust.location import caveats as rules
from adjust.models.geometry import compass_bearing
from adjust.problem.defaults import FIELD_OF_VIEW_DEG
from helpers import fan_of_landmarks, image_coordinates, problem_dict, write_jpeg

KAPPA, C, U0 = np.radians(60.0), 1500.0, 1000.0


def _plane(n, sigma_u, noise=0.0, seed=5, sigma_map=3.0):
    landmarks = fan_of_landmarks(n, seed=seed)
    u = image_coordinates((0.0, 0.0), landmarks, KAPPA, C, U0)
    u = u + noise * np.random.default_rng(seed).normal(size=n)
    photo = {"id": "p", "station": "s", "sigma": sigma_u, "u": {f"L{i}": float(v) for i, v in enumerate(u)}}
    return adjust.solve(adjust.from_dict(problem_dict(landmarks, [photo], sigma_map=sigma_map)))


def test_global_test_caveat_fires_when_the_test_rejects_and_only_then():
    right = _plane(12, 2.0, noise=2.0, sigma_map=0.05)
    assert right.global_test.passed and rules.global_test_caveat(right) is None
    optimistic = _plane(12, 0.2, noise=2.0, sigma_map=0.05)
    assert not optimistic.global_test.passed
    assert rules.global_test_caveat(optimistic).startswith("the global test rejects the σ")
    assert optimistic.caveats["s"][0] == rules.global_test_caveat(optimistic)
    pessimistic = _plane(12, 20.0, noise=0.2)
    assert not pessimistic.global_test.passed and "pessimistic" in rules.global_test_caveat(pessimistic)


@pytest.mark.parametrize("n, fires, words", [(5, True, "r = 0"), (6, True, "one degree"), (7, True, "two degrees"),
                                             (8, False, None)])
def test_redundancy_caveat_below_three(n, fires, words):
    solution = _plane(n, 2.0)
    assert solution.redundancy == n - 5
    caveat = rules.redundancy_caveat(solution)
    assert (caveat is not None) == fires and (not fires or words in caveat)
    assert rules.SMALL_REDUNDANCY == 3
    blind = sum(1 for o in solution.observations if o.get("uncontrolled"))
    if fires and solution.redundancy > 0 and blind:      # names how many observations no test can see
        assert f"{blind} of the {len(solution.observations)} observations are uncontrolled" in caveat


def _geographic(tmp_path, kappa_deg=60.0, c=C, u0=U0, width=2000, exif_c_35mm=None, gps_offset_m=None,
                direction_deg=None, n=8, noise=0.0):
    """A geographic problem whose photo names a JPEG carrying the given EXIF (the station at lon 11.07, lat 49.45)."""
    from adjust.problem.crs import WGS84, Georeference
    local = fan_of_landmarks(n, seed=2, heading_deg=kappa_deg)
    georeference = Georeference.centred(WGS84, np.array([[11.07, 49.45]]))
    lonlat = georeference.lonlat(local)
    station = georeference.lonlat(np.zeros(2))[0]
    tags = {} if exif_c_35mm is None else {0xA405: exif_c_35mm}
    gps = {}
    if gps_offset_m is not None:
        lon, lat = georeference.lonlat(np.array([gps_offset_m, 0.0]))[0]
        dms = lambda v: (IFDRational(int(v), 1), IFDRational(int(v * 60) % 60, 1),      # noqa: E731
                         IFDRational(round((v * 3600) % 60 * 1e6), 1000000))
        gps.update({1: "N", 2: dms(lat), 3: "E", 4: dms(lon), 31: IFDRational(5, 1)})
    if direction_deg is not None:
        gps.update({16: "T", 17: IFDRational(round(direction_deg * 100), 100)})
    write_jpeg(tmp_path / "p.jpg", (width, width * 3 // 4), exif_tags=tags, gps=gps)
    landmarks = [{"id": f"L{i}", "lonlat": ll.tolist(), "sigma": 0.01} for i, ll in enumerate(lonlat)]
    data = {"landmarks": landmarks, "photos": [{"id": "p", "station": "s", "sigma": 1.0, "exif": "p.jpg",
                                               "u": {f"L{i}": 0.0 for i in range(n)}}]}
    first = adjust.from_dict(data, base=tmp_path)       # the plane the problem is solved in
    points = np.array([first.landmarks[f"L{i}"].xy for i in range(n)])
    origin = first.georeference.from_wgs84(station[None])[0]
    u = image_coordinates(origin, points, math.radians(kappa_deg), c, u0)
    u = u + noise * np.random.default_rng(7).normal(size=n)
    data["photos"][0]["u"] = {f"L{i}": float(v) for i, v in enumerate(u)}
    return adjust.solve(adjust.from_dict(data, base=tmp_path)), origin


@pytest.mark.parametrize("u0, fires", [(1000.0, False), (-600.0, True), (2600.0, True)])
def test_principal_point_outside_the_image(tmp_path, u0, fires):
    solution, _ = _geographic(tmp_path, u0=u0, width=2000)
    found = [c for c in rules.camera_caveats(solution, solution.problem.photos[0]) if "principal point" in c]
    assert bool(found) == fires and (not fires or f"u0 = {u0:.0f} px lies outside the image (0 to 2000 px)" in found[0])


@pytest.mark.parametrize("c, fires", [(1500.0, False), (800.0, True)])
def test_principal_distance_far_from_the_exif_one(tmp_path, c, fires):
    # 26 mm-equivalent on a 2000 × 1500 image: c = 26 · 2500 / 43.27 = 1502 px ± 33 px
    solution, _ = _geographic(tmp_path, c=c, exif_c_35mm=26)
    found = [s for s in rules.camera_caveats(solution, solution.problem.photos[0]) if "principal distance" in s]
    assert bool(found) == fires


@pytest.mark.parametrize("offset, fires", [(3.0, False), (400.0, True)])
def test_exif_gps_not_consistent_with_the_solution(tmp_path, offset, fires):
    solution, _ = _geographic(tmp_path, gps_offset_m=offset)
    assert solution.gps_checks["s"]["consistent"] != fires
    found = [s for s in rules.exif_caveats(solution, solution.problem.photos[0]) if "EXIF GPS" in s]
    assert bool(found) == fires


@pytest.mark.parametrize("turn, fires", [(5.0, False), (20.0, False), (40.0, True), (180.0, True)])
def test_viewing_direction_far_from_gps_img_direction(tmp_path, turn, fires):
    """The optical axis (κ = 60° ccw from east, bearing ≈ 30°) against GPSImgDirection turned by ``turn``: the
    compass is taken to ±10°, so 3σ is about 30°."""
    first, origin = _geographic(tmp_path)
    convergence = first.problem.georeference.convergence_deg(origin)
    bearing = compass_bearing(math.radians(60.0), convergence)
    solution, _ = _geographic(tmp_path, direction_deg=(bearing + turn) % 360)
    found = [s for s in rules.exif_caveats(solution, solution.problem.photos[0]) if "GPSImgDirection" in s]
    assert bool(found) == fires


def test_a_clean_photo_has_no_caveat(tmp_path):
    solution, _ = _geographic(tmp_path, exif_c_35mm=26, gps_offset_m=2.0, n=9, noise=1.0)
    assert solution.global_test.passed and solution.redundancy == 4
    assert solution.caveats == {"s": []}
    assert solution.to_dict()["answer"]["stations"]["s"]["caveats"] == []


@pytest.mark.parametrize("c, width, fires", [(1500.0, 2000, False), (300.0, 2000, True), (40000.0, 300, True)])
def test_principal_distance_implausible_for_the_image_size(tmp_path, c, width, fires):
    """c against the image width: 2·atan(W/2c) = 67° (a phone), 146° (c = 300 on 2000 px), 0.4° (c = 40000 on 300 px)."""
    solution, _ = _geographic(tmp_path, c=c, width=width, u0=width / 2)
    found = [s for s in rules.camera_caveats(solution, solution.problem.photos[0]) if "field of view" in s]
    assert bool(found) == fires
    assert FIELD_OF_VIEW_DEG == (1.0, 140.0)


@pytest.mark.parametrize("shift, fires", [(0.0, False), (1500.0, True)])
def test_a_frame_photos_principal_point_outside_the_image_height(tmp_path, shift, fires):
    """examples/tilted_photo.py's frame photo (v0 = 1000 on a 3000 × 2000 image) with every v moved by ``shift``:
    its principal point known to no more than 10⁶ px (not the image centre's 2 % that its EXIF would give),
    v0 follows, to 2500 px, above the image."""
    import sys
    from pathlib import Path
    sys.path.insert(0, str(Path(__file__).resolve().parent.parent / "examples"))
    try:
        import tilted_photo as scene
    finally:
        sys.path.pop(0)
    write_jpeg(tmp_path / "m.jpg", (3000, 2000))
    data = scene.problem_data("frame")
    photo = data["photos"][0]
    photo.update(exif="m.jpg", u0=1500.0, v0=1000.0, sigma_u0=1e6, sigma_v0=1e6)
    photo["v"] = {k: v + shift for k, v in photo["v"].items()}
    solution = adjust.solve(adjust.from_dict(data, base=tmp_path))
    found = [s for s in rules.camera_caveats(solution, solution.problem.photos[0]) if "principal point v0" in s]
    assert bool(found) == fires and (not fires or "(0 to 2000 px)" in found[0])
