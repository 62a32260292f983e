"""The photo-location problem: its data, read and validated once, at the boundary.

A problem file (TOML, or JSON of the same structure) holds::

    title = "…"                       # optional
    sigma0 = 1.0                      # optional a-priori σ0
    [[landmarks]]                     # map points, metres, x east, y north
    id = "A"
    xy = [-2691.0, -1631.0]
    sigma = 3.0                       # or cov = [[…], […]] or fixed = true
    [[photos]]
    id = "photo1"
    station = "X"                     # photos naming one station share it
    camera = "projective"             # or "calibrated" (needs focal, u0)
    sigma = 2.0                       # or cov = n×n in the order of u's keys
    u = { A = 66.0, B = 216.0, … }    # image coordinates, growing to the right
    [[stations]]                      # optional
    id = "X"
    xy0 = [-3900.0, -1850.0]          # initial value

Every check names the file and the field (``landmarks[2].xy``); after loading,
the rest of the program trusts the data.
"""

from __future__ import annotations

import json
import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from .errors import ProblemError

try:
    import tomllib
except ModuleNotFoundError:  # pragma: no cover - Python < 3.11
    import tomli as tomllib

__all__ = ["Landmark", "Photo", "Station", "Problem", "load", "from_dict", "CAMERA_UNKNOWNS"]

#: Camera parameters a photo adds to the adjustment, by camera type.
CAMERA_UNKNOWNS = {"projective": 3, "calibrated": 1}


@dataclass(frozen=True)
class Landmark:
    """A map point: ``xy`` [m] with a-priori covariance ``covariance`` (None if fixed)."""

    id: str
    xy: np.ndarray
    covariance: np.ndarray | None

    @property
    def fixed(self) -> bool:
        return self.covariance is None


@dataclass(frozen=True)
class Photo:
    """One photograph: image coordinates ``u`` of named landmarks.

    ``landmarks`` and ``u`` are in the file's order; ``covariance`` is Σ_u.
    ``focal`` (principal distance c) and ``principal_point`` (u0) are set for a
    calibrated camera only.
    """

    id: str
    station: str
    camera: str
    landmarks: tuple
    u: np.ndarray
    covariance: np.ndarray
    focal: float | None = None
    principal_point: float | None = None


@dataclass(frozen=True)
class Station:
    """A camera station; ``xy0`` is an optional initial value [m]."""

    id: str
    xy0: np.ndarray | None = None


@dataclass(frozen=True)
class Problem:
    """A validated photo-location problem."""

    landmarks: dict
    photos: tuple
    stations: dict
    sigma0: float = 1.0
    title: str = ""
    source: str = "<problem>"

    def photos_of(self, station):
        """Photos taken from ``station``."""
        return [p for p in self.photos if p.station == station]


def load(path):
    """Read and validate a problem file (``.toml`` or ``.json``).

    Raises
    ------
    ProblemError
        With a one-line message naming the file and the field.
    """
    path = Path(path)
    name = str(path)
    try:
        text = path.read_bytes()
    except FileNotFoundError:
        raise ProblemError(f"{name}: no such file") from None
    except OSError as exc:
        raise ProblemError(f"{name}: cannot read ({exc.strerror})") from None
    try:
        if path.suffix.lower() == ".json":
            data = json.loads(text.decode("utf-8"))
        else:
            data = tomllib.loads(text.decode("utf-8"))
    except UnicodeDecodeError:
        raise ProblemError(f"{name}: not a text file (UTF-8 expected)") from None
    except json.JSONDecodeError as exc:
        raise ProblemError(f"{name}: invalid JSON: {exc.msg} at line {exc.lineno}") from None
    except tomllib.TOMLDecodeError as exc:
        raise ProblemError(f"{name}: invalid TOML: {exc}") from None
    return from_dict(data, source=name)


class _Reader:
    """Typed access to a nested mapping, with errors that name the field."""

    def __init__(self, source):
        self.source = source

    def fail(self, where, message):
        raise ProblemError(f"{self.source}: {where}: {message}")

    def table(self, value, where):
        if not isinstance(value, dict):
            self.fail(where, f"expected a table, got {_show(value)}")
        return value

    def keys(self, table, where, required, optional):
        missing = [k for k in required if k not in table]
        if missing:
            self.fail(where, f"missing field {missing[0]!r}")
        unknown = [k for k in table if k not in required and k not in optional]
        if unknown:
            allowed = ", ".join(sorted(set(required) | set(optional)))
            self.fail(f"{where}.{unknown[0]}", f"unknown field (allowed: {allowed})")

    def number(self, value, where, positive=False):
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            self.fail(where, f"expected a number, got {_show(value)}")
        value = float(value)
        if not math.isfinite(value):
            self.fail(where, f"expected a finite number, got {value}")
        if positive and value <= 0:
            self.fail(where, f"must be positive, got {value:g}")
        return value

    def text(self, value, where):
        if not isinstance(value, str) or not value:
            self.fail(where, f"expected a non-empty string, got {_show(value)}")
        return value

    def vector(self, value, where, size):
        if not isinstance(value, list) or len(value) != size:
            self.fail(where, f"expected a list of {size} numbers, got {_show(value)}")
        return np.array([self.number(v, f"{where}[{i}]") for i, v in enumerate(value)])

    def matrix(self, value, where, size):
        if not isinstance(value, list) or len(value) != size:
            self.fail(where, f"expected a {size}×{size} matrix (list of {size} rows), got {_show(value)}")
        m = np.array([self.vector(row, f"{where}[{i}]", size) for i, row in enumerate(value)])
        if not np.allclose(m, m.T, rtol=1e-12, atol=0):
            self.fail(where, "covariance matrix is not symmetric")
        if np.any(np.linalg.eigvalsh(m) <= 0):
            self.fail(where, "covariance matrix is not positive definite")
        return m

    def covariance(self, table, where, size, allow_fixed):
        """Σ from ``sigma`` (isotropic), ``cov`` (full) or ``fixed = true`` (None)."""
        given = [k for k in ("sigma", "cov", "fixed") if k in table]
        if "fixed" in table:
            if not allow_fixed:
                self.fail(f"{where}.fixed", "not allowed here")
            if not isinstance(table["fixed"], bool):
                self.fail(f"{where}.fixed", f"expected true or false, got {_show(table['fixed'])}")
            if not table["fixed"]:
                given.remove("fixed")
        if len(given) > 1:
            self.fail(where, f"give only one of {' / '.join(given)}")
        if not given:
            options = "'sigma', 'cov' or 'fixed = true'" if allow_fixed else "'sigma' or 'cov'"
            self.fail(where, f"missing field: give {options}")
        if given[0] == "sigma":
            sigma = self.number(table["sigma"], f"{where}.sigma", positive=True)
            return sigma ** 2 * np.eye(size)
        if given[0] == "cov":
            return self.matrix(table["cov"], f"{where}.cov", size)
        return None


def _show(value):
    text = repr(value)
    return text if len(text) <= 40 else text[:37] + "..."


def from_dict(data, source="<problem>"):
    """Validate a problem given as a mapping (the parsed file); see the module docstring."""
    rd = _Reader(source)
    rd.table(data, "problem")
    rd.keys(data, "problem", required=("landmarks", "photos"), optional=("title", "sigma0", "stations"))
    title = rd.text(data["title"], "title") if "title" in data else ""
    sigma0 = rd.number(data["sigma0"], "sigma0", positive=True) if "sigma0" in data else 1.0

    landmarks = {}
    if not isinstance(data["landmarks"], list) or not data["landmarks"]:
        rd.fail("landmarks", "expected a non-empty array of tables [[landmarks]]")
    for i, entry in enumerate(data["landmarks"]):
        where = f"landmarks[{i}]"
        rd.table(entry, where)
        rd.keys(entry, where, required=("id", "xy"), optional=("sigma", "cov", "fixed", "name"))
        ident = rd.text(entry["id"], f"{where}.id")
        if ident in landmarks:
            rd.fail(f"{where}.id", f"duplicate landmark id {ident!r}")
        landmarks[ident] = Landmark(ident, rd.vector(entry["xy"], f"{where}.xy", 2),
                                    rd.covariance(entry, where, 2, allow_fixed=True))

    stations = {}
    if "stations" in data and not isinstance(data["stations"], list):
        rd.fail("stations", f"expected an array of tables [[stations]], got {_show(data['stations'])}")
    for i, entry in enumerate(data.get("stations", [])):
        where = f"stations[{i}]"
        rd.table(entry, where)
        rd.keys(entry, where, required=("id",), optional=("xy0", "name"))
        ident = rd.text(entry["id"], f"{where}.id")
        if ident in stations:
            rd.fail(f"{where}.id", f"duplicate station id {ident!r}")
        xy0 = rd.vector(entry["xy0"], f"{where}.xy0", 2) if "xy0" in entry else None
        stations[ident] = Station(ident, xy0)

    photos = []
    if not isinstance(data["photos"], list) or not data["photos"]:
        rd.fail("photos", "expected a non-empty array of tables [[photos]]")
    seen = set()
    for i, entry in enumerate(data["photos"]):
        photos.append(_photo(rd, entry, f"photos[{i}]", landmarks, seen))
    used = {photo.station for photo in photos}
    for i, ident in enumerate(stations):
        if ident not in used:
            rd.fail(f"stations[{i}].id", f"no photo is taken from station {ident!r} "
                    f"(the photos name {', '.join(repr(s) for s in sorted(used))})")
    for photo in photos:
        stations.setdefault(photo.station, Station(photo.station))
    problem = Problem(landmarks=landmarks, photos=tuple(photos), stations=stations,
                      sigma0=sigma0, title=title, source=source)
    _check_counts(rd, problem)
    return problem


def _photo(rd, entry, where, landmarks, seen):
    rd.table(entry, where)
    rd.keys(entry, where, required=("id", "station", "u"),
            optional=("camera", "sigma", "cov", "focal", "u0", "name"))
    ident = rd.text(entry["id"], f"{where}.id")
    if ident in seen:
        rd.fail(f"{where}.id", f"duplicate photo id {ident!r}")
    seen.add(ident)
    station = rd.text(entry["station"], f"{where}.station")
    camera = entry.get("camera", "projective")
    if not isinstance(camera, str) or camera not in CAMERA_UNKNOWNS:
        rd.fail(f"{where}.camera", f"expected 'projective' or 'calibrated', got {_show(camera)}")
    u_table = rd.table(entry["u"], f"{where}.u")
    if not u_table:
        rd.fail(f"{where}.u", "no image coordinates")
    for key in u_table:
        if key not in landmarks:
            rd.fail(f"{where}.u.{key}", f"unknown landmark {key!r} (not in [[landmarks]])")
    u = np.array([rd.number(v, f"{where}.u.{k}") for k, v in u_table.items()])
    covariance = rd.covariance(entry, where, u.size, allow_fixed=False)
    focal = principal_point = None
    if camera == "calibrated":
        for key in ("focal", "u0"):
            if key not in entry:
                rd.fail(where, f"missing field {key!r} (a calibrated camera needs focal and u0)")
        focal = rd.number(entry["focal"], f"{where}.focal", positive=True)
        principal_point = rd.number(entry["u0"], f"{where}.u0")
    else:
        for key in ("focal", "u0"):
            if key in entry:
                rd.fail(f"{where}.{key}", "only a calibrated camera takes focal and u0")
    return Photo(ident, station, camera, tuple(u_table), u, covariance, focal, principal_point)


def _check_counts(rd, problem):
    """Each photo must over-determine its camera; each station needs ≥ 2 conditions."""
    for i, photo in enumerate(problem.photos):
        need = CAMERA_UNKNOWNS[photo.camera] + 1
        if len(photo.landmarks) < need:
            rd.fail(f"photos[{i}].u", f"{len(photo.landmarks)} landmarks: a {photo.camera} camera needs at "
                    f"least {need} (and {CAMERA_UNKNOWNS[photo.camera] + 2} to locate a station alone)")
    for station in problem.stations.values():
        photos = problem.photos_of(station.id)
        if not photos:
            continue
        conditions = sum(len(p.landmarks) - CAMERA_UNKNOWNS[p.camera] for p in photos)
        if conditions < 2:
            names = ", ".join(p.id for p in photos)
            rd.fail(f"photos ({names})",
                    f"station {station.id!r} is not determined: its photos give {conditions} condition(s) "
                    f"for its 2 coordinates (a projective photo needs 5 landmarks, a calibrated one 3)")
