"""Shared test helpers: synthetic scenes with known truth."""

import importlib
import importlib.util
import json
import math
import os
from pathlib import Path

import numpy as np
import pytest

from adjust.models import HorizontalPhoto


def need(module):
    """The module ``module`` for a test, or a loud failure: the README's test command (``pip install '.[test]'``)
    installs every extra and tool the suite uses, so a missing one is a broken set-up, never a skipped test."""
    try:
        return importlib.import_module(module)
    except ImportError as exc:
        pytest.fail(f"{module} cannot be imported ({exc}); the test suite needs it: pip install '.[test]'",
                    pytrace=False)


def need_program(present, what):
    """Skip a test whose system program (``what``: what is missing, how to install it) is not ``present``, on a
    developer's machine; fail it on CI (``CI`` set, as by .ci/run), which installs every one."""
    if present:
        return
    if os.environ.get("CI"):
        pytest.fail(f"{what} is missing on CI (.ci/run installs it)", pytrace=False)
    pytest.skip(f"{what} is not installed")


def fan_of_landmarks(n, station=(0.0, 0.0), heading_deg=60.0, spread_deg=120.0, near=400.0, far=3000.0,
                     seed=1):
    """n landmarks in front of ``station``, spread over ``spread_deg`` around ``heading_deg``."""
    rng = np.random.default_rng(seed)
    angles = np.radians(heading_deg + np.linspace(-spread_deg / 2, spread_deg / 2, n))
    angles += np.radians(rng.uniform(-2, 2, n))
    dist = rng.uniform(near, far, n)
    return np.asarray(station) + np.column_stack([dist * np.cos(angles), dist * np.sin(angles)])


def image_coordinates(station, landmarks, kappa, c, u0):
    """Exact image coordinates u = u0 + c tan(κ − θ)."""
    model = HorizontalPhoto(len(landmarks))
    return model.predict(np.asarray(station, float), np.array([kappa]), np.array([c, u0]),
                         *np.asarray(landmarks, float))


def problem_dict(landmarks, photos, sigma_map=3.0, stations=None, sigma0=None):
    """A problem mapping (as parsed from a file). ``photos``: list of dicts with id, station, u (dict)…"""
    data = {"landmarks": [{"id": f"L{i}", "xy": [float(x), float(y)], "sigma": sigma_map}
                          for i, (x, y) in enumerate(landmarks)],
            "photos": photos}
    if stations:
        data["stations"] = stations
    if sigma0 is not None:
        data["sigma0"] = sigma0
    return data


def half_unit(printed):
    """Half a unit of the last digit of a printed number ("4.2293878e+02" → 5e-6; "319.959736" → 5e-7)."""
    mantissa, _, exponent = printed.lower().partition("e")
    decimals = len(mantissa.partition(".")[2])
    return 0.5 * 10.0 ** (int(exponent or 0) - decimals)


def gama_covariance(example):
    """GNU Gama's printed upper triangle (``example["cov_mm2"]``, tests/reference.py) as a full matrix [m²]
    in east–north axes, and its half units [m²]."""
    import reference as ref
    upper = example["cov_mm2"]
    n = int(round((np.sqrt(8 * len(upper) + 1) - 1) / 2))
    cov, tol = np.zeros((n, n)), np.zeros((n, n))
    rows, cols = np.triu_indices(n)
    cov[rows, cols] = [float(v) for v in upper]
    tol[rows, cols] = [half_unit(v) for v in upper]
    cov, tol = cov + np.triu(cov, 1).T, tol + np.triu(tol, 1).T
    axis = np.arange(n) % 2                                  # x, y, x, y, … of the points in order
    factor = np.where(axis[:, None] != axis[None, :], ref.GAMA_XY_SIGN, 1.0)
    return cov * factor * 1e-6, tol * 1e-6


def write_port_copies(folder, count, seed=3, digits=4):
    """``count`` noisy copies of examples/barcelona_port.toml (:func:`adjust.batch.many.noisy_copies`) written as
    JSON problem files ``folder``/pNNNN.json; their paths, as strings."""
    import json
    from pathlib import Path

    import adjust
    from adjust.batch.many import noisy_copies

    example = Path(__file__).resolve().parent.parent / "examples" / "barcelona_port.toml"
    data = adjust.problem.file.tomllib.loads(example.read_text())
    folder = Path(folder)
    folder.mkdir(parents=True, exist_ok=True)
    paths = []
    for i, problem in enumerate(noisy_copies(adjust.load(example), count, seed)):
        for entry in data["landmarks"]:
            entry["xy"] = problem.landmarks[entry["id"]].xy.tolist()
        data["photos"][0]["u"] = dict(zip(problem.photos[0].landmarks, problem.photos[0].u.tolist()))
        path = folder / f"p{i:0{digits}d}.json"
        path.write_text(json.dumps(data))
        paths.append(str(path))
    return paths


#: Keyword sets of :func:`one_photo_problem` that cover every branch of the stacks: each camera, Σ_u
#: diagonal and full, fixed landmarks, a given xy0, σ0 and a photo order other than the file's.
ONE_PHOTO_SCENES = {
    "projective": dict(n=8),
    "correlated-fixed": dict(n=7, correlated=True, fixed=(2,)),
    "calibrated": dict(n=6, camera="calibrated"),
    "calibrated-correlated-fixed": dict(n=9, camera="calibrated", correlated=True, fixed=(0, 5)),
    "xy0": dict(n=6, xy0=(300.0, -500.0)),
    "sigma0-reversed": dict(n=7, sigma0=2.0, reverse=True, fixed=(1,)),
}


def one_photo_problem(n, seed, camera="projective", fixed=(), correlated=False, xy0=None, sigma0=None,
                      reverse=False, blunders=None):
    """A synthetic one-photo problem with noise: n landmarks 400–3000 m away, σ_u 1.5, σ_map 4 m; ``blunders``
    ({landmark index: image units}) added to u."""
    import adjust

    rng = np.random.default_rng(seed)
    station = np.array([120.0, -340.0])
    landmarks = fan_of_landmarks(n, station=station, heading_deg=35.0, spread_deg=100.0, seed=seed)
    u = image_coordinates(station, landmarks, np.radians(35.0), 1800.0, 12.0) + rng.normal(0, 1.5, n)
    for i, size in (blunders or {}).items():
        u[i] += size
    entries = []
    for i, (x, y) in enumerate(landmarks + rng.normal(0, 4.0, landmarks.shape)):
        entry = {"id": f"L{i}", "xy": [float(x), float(y)]}
        entry.update({"fixed": True} if i in fixed else {"cov": [[16.0, 3.0], [3.0, 9.0]]} if i % 3 == 1
                     else {"sigma": 4.0})
        entries.append(entry)
    order = range(n - 1, -1, -1) if reverse else range(n)   # the photo's order need not be the file's
    photo = {"id": "p", "station": "S", "camera": camera, "u": {f"L{i}": float(u[i]) for i in order}}
    if correlated:   # Σ_u with a common scan error: 1.5² I + 0.8² 11ᵀ
        photo["cov"] = (2.25 * np.eye(n) + 0.64 * np.ones((n, n))).tolist()
    else:
        photo["sigma"] = 1.5
    if camera == "calibrated":
        photo.update({"focal": 1800.0, "u0": 12.0})
    data = {"landmarks": entries, "photos": [photo]}
    if xy0 is not None:
        data["stations"] = [{"id": "S", "xy0": list(xy0)}]
    if sigma0 is not None:
        data["sigma0"] = sigma0
    return adjust.from_dict(data, source=f"scene{seed}")


def port_copies(repo_root, count, seed):
    """Copies of example 1 with the map (σ 3 m) and the image (σ 2 units) drawn anew (adjust.batch.many.noisy_copies)."""
    import adjust
    from adjust.batch.many import noisy_copies
    return noisy_copies(adjust.load(repo_root / "examples" / "barcelona_port.toml"), count, seed)


def finite_json(value):
    """Whether every number in a JSON document (nested dicts and lists) is finite."""
    if isinstance(value, float):
        return math.isfinite(value)
    if isinstance(value, dict):
        return all(finite_json(v) for v in value.values())
    if isinstance(value, list):
        return all(finite_json(v) for v in value)
    return True


def seen_once(problem):
    """(the problem with its first photo's first landmark removed from every other photo, that landmark's id)."""
    photo = problem.photos[0]
    lonely = photo.landmarks[0]
    others = [p for p in problem.photos[1:] if lonely in p.landmarks]
    photos = [photo] + [type(p)(**{**p.__dict__, "landmarks": tuple(k for k in p.landmarks if k != lonely),
                                   "u": np.array([u for k, u in zip(p.landmarks, p.u) if k != lonely]),
                                   "u_covariance": np.array([c for k, c in zip(p.landmarks, p.variances)
                                                             if k != lonely])})
                        if p in others else p for p in problem.photos[1:]]
    return type(problem)(**{**problem.__dict__, "photos": tuple(photos)}), lonely


def city_archive(n_photos, n_stations, n_landmarks, seed):
    """The Problem of examples/city_archive/make_city_archive.py's scene of that size."""
    import adjust

    path = Path(__file__).resolve().parents[1] / "examples" / "city_archive" / "make_city_archive.py"
    spec = importlib.util.spec_from_file_location("make_city_archive", path)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    problem, _ = module.scene(n_photos=n_photos, n_stations=n_stations, n_landmarks=n_landmarks, seed=seed)
    return adjust.from_dict(problem, source="archive")


def write_jpeg(path, size=(640, 480), orientation=None, exif_tags=None, gps=None):
    """A plain JPEG carrying the given EXIF tags (Exif IFD ``exif_tags``, GPS IFD ``gps``)."""
    from PIL import Image
    exif = Image.Exif()
    if orientation is not None:
        exif[0x0112] = orientation
    for tag, value in (exif_tags or {}).items():
        exif.get_ifd(0x8769)[tag] = value
    for tag, value in (gps or {}).items():
        exif.get_ifd(0x8825)[tag] = value
    Image.new("RGB", size, (90, 100, 110)).save(path, exif=exif)
    return path


#: Quantities that can be zero up to rounding (r = 0) are compared by documents_close on their natural
#: scale: redundancy numbers on 1, residuals on 1 unit (the σ of the batch tests are 1–4 units).
FLOORS = {"redundancy_numbers": 1.0, "redundancy_number": 1.0, "residual": 1.0}


def documents_close(batch, single, path="", rtol=1e-7, floor=0.0):
    """Recursive comparison of two JSON documents; numbers to ``rtol`` of the largest of their siblings."""
    if isinstance(single, dict):
        assert set(batch) == set(single), f"{path}: keys {sorted(set(batch) ^ set(single))}"
        for key in single:
            documents_close(batch[key], single[key], f"{path}.{key}", rtol, FLOORS.get(key, 0.0))
    elif isinstance(single, list) and single and isinstance(single[0], dict):
        assert len(batch) == len(single), path
        for i, (b, s) in enumerate(zip(batch, single)):
            documents_close(b, s, f"{path}[{i}]", rtol)
    elif isinstance(single, (list, float)) and not isinstance(single, bool):
        b, s = np.asarray(batch, dtype=float), np.asarray(single, dtype=float)
        scale = max(float(np.max(np.abs(s))), floor, 1e-300) if s.size else 1.0
        np.testing.assert_allclose(b, s, rtol=0, atol=rtol * scale, err_msg=path)
    else:
        assert batch == single, f"{path}: {batch!r} != {single!r}"


#: The package's compiled modules (numba), each with its COMPILED_HOMES.
COMPILED_MODULES = ("adjust.kernels.compiled", "adjust.engine.schur_compiled", "adjust.kernels.frame_compiled")


def check_conformance(module, checks, repo_root):
    """Every numba function of ``module`` is in its COMPILED_HOMES, whose homes exist, and in ``checks``
    ({name: a test function, or "path::test" of a test that exists}): the conformance suite's rule."""
    from numba.core.registry import CPUDispatcher

    module = importlib.import_module(module)
    modules = [importlib.import_module(m) for m in COMPILED_MODULES]

    def owner(value):    # where the function is written; a home compiled as it is: the first module holding it
        written = value.py_func.__module__
        return written if written in COMPILED_MODULES else next(
            m.__name__ for m in modules if any(v is value for v in vars(m).values()))

    compiled_functions = {name for name, value in vars(module).items()
                          if isinstance(value, CPUDispatcher) and owner(value) == module.__name__}
    homes = module.COMPILED_HOMES
    assert compiled_functions == set(homes), sorted(compiled_functions ^ set(homes))
    assert set(checks) == compiled_functions, sorted(set(checks) ^ compiled_functions)
    for name, home in homes.items():
        where, _, attribute = home.partition(":")
        target = importlib.import_module(where)
        for part in attribute.split("."):
            target = getattr(target, part)
        check = checks[name]
        if isinstance(check, str):
            path, _, test = check.partition("::")
            assert f"def {test}(" in (repo_root / path).read_text(), check


#: A valid problem file: five landmarks (stochastic, a full covariance, one fixed), one photo
GOOD = """
title = "t"
[[landmarks]]
id = "A"
xy = [0.0, 1000.0]
sigma = 3.0
[[landmarks]]
id = "B"
xy = [300.0, 1100.0]
cov = [[4.0, 1.0], [1.0, 9.0]]
[[landmarks]]
id = "C"
xy = [700.0, 900.0]
fixed = true
[[landmarks]]
id = "D"
xy = [1000.0, 600.0]
sigma = 3.0
[[landmarks]]
id = "E"
xy = [1300.0, 100.0]
sigma = 3.0
[[photos]]
id = "p"
station = "S"
sigma = 2.0
u = { A = 100.0, B = 300.0, C = 520.0, D = 800.0, E = 1100.0 }
"""


def two_photos_problem(noise_seed=None, sigma_u=1.0):
    """Two photos of one station, 12 landmarks (8 each, 4 shared): a projective and a calibrated one; and the
    true station."""
    import adjust

    station = np.array([0.0, 0.0])
    landmarks = fan_of_landmarks(12, station=station, heading_deg=45, spread_deg=150, seed=8)
    u1 = image_coordinates(station, landmarks[:8], np.radians(18), 1800.0, 600.0)
    u2 = image_coordinates(station, landmarks[4:], np.radians(72), 2500.0, 1000.0)
    map_xy = landmarks
    if noise_seed is not None:
        rng = np.random.default_rng(noise_seed)
        u1 = u1 + sigma_u * rng.normal(size=u1.size)
        u2 = u2 + sigma_u * rng.normal(size=u2.size)
        map_xy = landmarks + 2.0 * rng.normal(size=landmarks.shape)
    photos = [{"id": "wide", "station": "roof", "camera": "projective", "sigma": sigma_u,
               "u": {f"L{i}": float(v) for i, v in enumerate(u1)}},
              {"id": "tele", "station": "roof", "camera": "calibrated", "focal": 2500.0, "u0": 1000.0,
               "sigma": sigma_u, "u": {f"L{i + 4}": float(v) for i, v in enumerate(u2)}}]
    return adjust.from_dict(problem_dict(map_xy, photos, sigma_map=2.0)), station


GEOMETRIES = {"Point", "MultiPoint", "LineString", "MultiLineString", "Polygon", "MultiPolygon",
              "GeometryCollection"}


def _position(p, where):
    assert isinstance(p, list) and len(p) in (2, 3), f"{where}: a position is 2 or 3 numbers (RFC 7946 §3.1.1)"
    assert all(isinstance(v, (int, float)) and not isinstance(v, bool) and math.isfinite(v) for v in p), where
    assert -180 <= p[0] <= 180 and -90 <= p[1] <= 90, f"{where}: [lon, lat] out of range (§4)"


def signed_area(ring):
    """The signed area of a closed ring of [x, y] positions (> 0: counter-clockwise)."""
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
                area = signed_area(ring)
                assert (area > 0) if r == 0 else (area < 0), f"{where}: right-hand rule (§3.1.6)"
        else:  # pragma: no cover - not written by adjust
            raise AssertionError(f"{where}: unexpected {kind}")


def singular_subset_scene(spread):
    """A projective photo whose first five landmarks lie on two rays but for ``spread`` [rad]: the station is
    well fixed (σ_S ≈ 12 m at 0.5–1.4 km) and the camera nearly not (two directions for κ, c, u0), so the five's
    normal matrix fails the singularity rule alone when spread = 1e-5 (κ ≈ 1.2e13 > 1e12; 1e-3: 1.2e9)."""
    station, kappa, c = np.array([0.0, 0.0]), 0.0, 1500.0
    angles = np.array([0.1, 0.1, 0.1 + spread, -0.2, -0.2 - 2 * spread])
    distance = np.array([500.0, 900.0, 1400.0, 700.0, 1200.0])
    landmarks = np.vstack([np.column_stack([distance * np.cos(angles), distance * np.sin(angles)]),
                           [[2000 * np.cos(0.3), 2000 * np.sin(0.3)], [1800 * np.cos(-0.35), 1800 * np.sin(-0.35)],
                            [2500.0, 100.0]]])
    return station, kappa, c, landmarks, np.eye(8), np.zeros((8, 2, 2))
