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
    blind = sum(1 for o in solution.observations if o.uncontrolled)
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
    sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "examples"))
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


# --------------------------------------------------------------------- the level assumption of a 1-D photo
def _upward_scene(pitch_deg, n, seed, spread=0.9, c=3000.0):
    """Summits 5–12 km from a camera at 500 m seen by a 3000 × 2000 px frame camera (c, principal point at the
    centre) pitched ``pitch_deg``: every landmark inside the image, its elevation within ±``spread`` of the half
    view about the axis. Returns (xy, z, uv)."""
    from adjust.models.tilted import EARTH_CURVATURE, TiltedPhoto
    rng = np.random.default_rng(seed)
    half = np.degrees(np.arctan(1000.0 / c))
    bearings = np.radians(70 + np.linspace(-25, 25, n) + rng.uniform(-2, 2, n))
    d = rng.uniform(5000.0, 12000.0, n)
    elevation = np.radians(pitch_deg + rng.uniform(-spread, spread, n) * half)
    xy = np.column_stack([d * np.cos(bearings), d * np.sin(bearings)])
    z = 500.0 + d * np.tan(elevation) + EARTH_CURVATURE * d ** 2
    blocks = [np.zeros(2), np.array([500.0]), np.radians([70.0, pitch_deg, 0.0]), np.array([c, 1500.0, 1000.0]),
              np.zeros(1)]
    for p, h in zip(xy, z):
        blocks += [p, np.array([h])]
    uv = TiltedPhoto(n, curvature=EARTH_CURVATURE).predict(*blocks).reshape(-1, 2)
    assert np.all((uv > 0) & (uv < [3000.0, 2000.0]))
    return xy, z, uv


def _level_solution(tmp_path, xy, z, uv, station=None, sigma=None):
    write_jpeg(tmp_path / "p.jpg", (3000, 2000))
    landmarks = [{"id": f"S{i}", "xy": p.tolist(), "z": float(h)} for i, (p, h) in enumerate(zip(xy, z))]
    photo = {"id": "p", "station": "col", "camera": "projective", "exif": "p.jpg",
             "u": {f"S{i}": float(u) for i, u in enumerate(uv[:, 0])}, **({} if sigma is None else {"sigma": sigma})}
    data = {"landmarks": landmarks, "photos": [photo], "stations": [station or {"id": "col", "z": 500.0}]}
    return adjust.solve(adjust.from_dict(data, base=tmp_path))


def test_least_pitch_is_the_nearest_to_level_that_shows_every_elevation():
    half = np.radians(18.0)
    assert rules.least_pitch(np.radians([-10.0, 15.0]), half) == 0.0
    assert rules.least_pitch(np.radians([5.0, 30.0]), half) == pytest.approx(np.radians(12.0))
    assert rules.least_pitch(np.radians([-30.0, -5.0]), half) == pytest.approx(np.radians(-12.0))
    assert rules.least_pitch(np.radians([-20.0, 17.0]), half) is None


def test_the_level_shift_at_the_true_pitch_is_the_level_models_bias(tmp_path):
    """Twenty summits seen pitched 15°: the 1-D station is off the truth (0, 0) by b; the station moves by about b
    again when the u of the camera at the solution pitched 15° replace the level ones (first order: the shift is
    taken at the solution, ~1 % of the range away from the truth, hence 10 %)."""
    solution = _level_solution(tmp_path, *_upward_scene(15.0, 20, 5, spread=0.8))
    bias = solution.stations["col"].xy
    assert np.hypot(*bias) > 100
    shift = rules.level_shift(solution, solution.problem.photos[0], np.radians(15.0), 500.0)
    assert np.hypot(*(shift - bias)) < 0.1 * np.hypot(*bias)


def test_a_pitched_photo_the_level_model_misses_says_why(tmp_path):
    """Seven summits up to 32° above a camera pitched 20° (a level camera's view is ±17.6°), σ left out: the 1-D
    model misses the truth (M² 124 against k² 48) and the caveat names the landmarks no level camera could see."""
    solution = _level_solution(tmp_path, *_upward_scene(20.0, 7, 4))
    station = solution.stations["col"]
    assert not station.inside_stated_region([0.0, 0.0])
    (caveat,) = [c for c in solution.caveats["col"] if "level camera" in c]
    assert caveat.startswith("photo p: the one-dimensional model assumes a level camera, but from the station "
                             "(camera at 500 m, its station's z) the landmarks lie at elevation angles")
    assert "does not reach S0, S2, S3, S5, S6" in caveat and "give v with camera = \"frame\"" in caveat
    assert caveat in solution.to_dict()["answer"]["stations"]["col"]["caveats"]


def test_a_level_photo_or_one_without_heights_has_no_level_caveat(tmp_path):
    level = _level_solution(tmp_path, *_upward_scene(0.0, 7, 4))
    assert not [c for c in level.caveats["col"] if "level" in c]
    xy, z, uv = _upward_scene(20.0, 7, 4)
    unknown = _level_solution(tmp_path, xy, z, uv, station={"id": "col"})       # no camera height: no check
    assert not [c for c in unknown.caveats["col"] if "level" in c]


def test_landmarks_spread_wider_than_the_view_are_named_at_any_pitch(tmp_path):
    xy, z, uv = _upward_scene(0.0, 7, 4)
    z = z.copy()
    z[1] = 500.0 + 0.7 * np.hypot(*xy[1])        # 35° up while another lies 16° down: more than the 36° of view
    z[2] = 500.0 - 0.3 * np.hypot(*xy[2])
    solution = _level_solution(tmp_path, xy, z, uv)
    (caveat,) = [c for c in solution.caveats["col"] if "at any pitch" in c]
    assert "a height or a landmark is wrong" in caveat
