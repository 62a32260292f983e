"""The page's problem ↔ the problem file: what ``adjust serve`` solves is the TOML it exports.

The page holds one 1-D photo (docs/conventions.md: u only) and its landmarks::

    {"title": "…", "sigma0": 1.0, "frame": "plane" | "lonlat",
     "photo": {"id": "photo1", "station": "station", "station_name": "…", "camera": "projective" | "calibrated",
               "focal": c, "u0": u0, "sigma": 2.0, "size": [W, H], "horizon": [[col, row], [col, row]]},
     "landmarks": [{"id": "A", "name": "…", "map": [x, y] or [lon, lat], "sigma": 3.0,
                    "pick": [col, row] or null, "u": u or null}, …]}

A landmark's ``u`` is its click's abscissa in the photo levelled on the horizon
(:func:`adjust.output.pick.level_u`, the same as ``adjust pick``), or the ``u`` typed or loaded
when it has no click.  :func:`problem_text` writes the problem file (TOML); :func:`read_page`
parses that text with :func:`adjust.problem.file.loads`, the reader of ``adjust solve``, so the
page cannot solve anything other than the file it exports.
"""

from __future__ import annotations

import math

import tomli_w

from adjust.errors import ProblemError
from adjust.output.pick import level_u
from adjust.problem.file import loads, parse
from adjust.problem.text import refusal

__all__ = ["FRAMES", "CAMERAS", "SOURCE", "problem_data", "problem_text", "read_page", "page_from_file"]

#: the map frames the page draws: plane x, y in metres (Leaflet's L.CRS.Simple) or WGS 84 lon/lat
FRAMES = ("plane", "lonlat")
#: the 1-D cameras the page offers
CAMERAS = ("projective", "calibrated")
#: the name of the page's problem in messages (and of its exported file)
SOURCE = "page.toml"
#: a level horizon: u is then the click's column
LEVEL = ((0.0, 0.0), (1.0, 0.0))


def _fail(where, message):
    raise ProblemError(f"{SOURCE}: {where}: {message}")


def _number(value, where, positive=False):
    if isinstance(value, int) and not isinstance(value, bool) and not -1e308 < value < 1e308:
        _fail(where, "expected a finite number, got an integer beyond the range of a float")
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value):
        _fail(where, f"expected a finite number, got {value!r}"[:200])
    if positive and value <= 0:
        _fail(where, f"must be positive, got {value!r}")
    return float(value)


def _pair(value, where):
    if not isinstance(value, (list, tuple)) or len(value) != 2:
        _fail(where, f"expected two numbers, got {value!r}"[:200])
    return [_number(v, f"{where}[{i}]") for i, v in enumerate(value)]


def _text(value, where, default=None):
    if (value is None or isinstance(value, str) and not value.strip()) and default is not None:
        return default
    if not isinstance(value, str) or not value.strip():
        _fail(where, "expected a non-empty text")
    reason = refusal(value.strip())
    if reason is not None:
        _fail(where, reason)
    return value.strip()


def _table(value, where):
    if not isinstance(value, dict):
        _fail(where, "expected an object")
    return value


def problem_data(page):
    """The problem mapping (as a problem file holds it) of the page's state, and the notes on what was left out.

    Returns
    -------
    data : dict
        ``title``, ``sigma0``, ``landmarks`` (``xy`` or ``lonlat``, ``sigma``), one photo (``u``).
    tilt_deg : float
        The horizon's tilt θ that levelling removed (0 without a horizon).
    left_out : list of str
        Landmarks without a map position or without a u, which the problem leaves out.
    """
    page = _table(page, "page")
    frame = page.get("frame", "plane")
    if frame not in FRAMES:
        _fail("frame", f"expected one of {', '.join(FRAMES)}, got {frame!r}"[:200])
    photo = _table(page.get("photo", {}), "photo")
    camera = photo.get("camera", "projective")
    if camera not in CAMERAS:
        _fail("photo.camera", f"expected one of {', '.join(CAMERAS)}, got {camera!r}"[:200])
    landmarks = page.get("landmarks", [])
    if not isinstance(landmarks, list):
        _fail("landmarks", "expected a list")
    horizon = photo.get("horizon")
    horizon = LEVEL if horizon is None else [_pair(p, f"photo.horizon[{i}]") for i, p in enumerate(_list(horizon))]
    if len(horizon) != 2 or horizon[0] == horizon[1]:
        _fail("photo.horizon", "expected two distinct points")
    picks, u, left_out, entries = {}, {}, [], []
    for i, entry in enumerate(landmarks):
        where = f"landmarks[{i}]"
        entry = _table(entry, where)
        ident = _text(entry.get("id"), f"{where}.id")
        if entry.get("pick") is not None:
            picks[ident] = _pair(entry["pick"], f"{where}.pick")
        elif entry.get("u") is not None:
            u[ident] = _number(entry["u"], f"{where}.u")
        if entry.get("map") is None or ident not in picks and ident not in u:
            left_out.append(f"{ident}: no {'map position' if entry.get('map') is None else 'u on the photo'}")
            picks.pop(ident, None)
            u.pop(ident, None)
            continue
        landmark = {"id": ident}
        if entry.get("name"):
            landmark["name"] = _text(entry["name"], f"{where}.name")
        landmark["lonlat" if frame == "lonlat" else "xy"] = _pair(entry["map"], f"{where}.map")
        landmark["sigma"] = _number(entry.get("sigma", 1.0), f"{where}.sigma", positive=True)
        entries.append(landmark)
    tilt = 0.0
    if picks:
        size = photo.get("size")
        if size is None:
            _fail("photo.size", "the photo's width and height are needed to level its clicks")
        size = _pair(size, "photo.size")
        values, tilt = level_u(list(picks.values()), horizon, size)
        u.update({ident: round(float(v), 3) for ident, v in zip(picks, values)})
    order = [e["id"] for e in entries]
    data = {"title": _text(page.get("title"), "title", "adjust serve"),
            "sigma0": _number(page.get("sigma0", 1.0), "sigma0", positive=True),
            "landmarks": entries}
    photo_out = {"id": _text(photo.get("id"), "photo.id", "photo1"),
                 "station": _text(photo.get("station"), "photo.station", "station"),
                 "camera": camera, "sigma": _number(photo.get("sigma", 1.0), "photo.sigma", positive=True)}
    if camera == "calibrated":
        photo_out["focal"] = _number(photo.get("focal"), "photo.focal", positive=True)
        photo_out["u0"] = _number(photo.get("u0"), "photo.u0")
    photo_out["u"] = {ident: u[ident] for ident in order}
    if photo.get("station_name"):
        data["stations"] = [{"id": photo_out["station"],
                             "name": _text(photo["station_name"], "photo.station_name")}]
    data["photos"] = [photo_out]
    return data, tilt, left_out


def _list(value):
    if not isinstance(value, (list, tuple)):
        _fail("photo.horizon", "expected two points")
    return value


def problem_text(data, tilt_deg=0.0):
    """The problem file (TOML) of :func:`problem_data`, with a comment on how u was measured."""
    head = ("# written by adjust serve; u: pixels from the left edge of the photo levelled on its horizon "
            f"(tilt {tilt_deg:+.3f} deg), growing to the right\n")
    return head + tomli_w.dumps(data)


def read_page(page):
    """(problem, TOML text, tilt [°], left-out notes) of the page: the text parsed as ``adjust solve`` parses a file."""
    data, tilt, left_out = problem_data(page)
    text = problem_text(data, tilt)
    return loads(text, SOURCE, files=False), text, tilt, left_out


def page_from_file(text, name):
    """The page's state of a problem file's text (TOML, or JSON when ``name`` ends in .json).

    The file is first read and validated by :func:`~adjust.problem.file.loads` (the CLI's message on
    an error); the page edits problems of one 1-D photo whose landmarks give ``xy`` (plane) or
    ``lonlat`` / ``latlon`` and an isotropic ``sigma`` — anything else is refused, naming the field.
    """
    kind = "json" if name.lower().endswith(".json") else "toml"
    loads(text, name, kind, files=False)
    data = parse(text, name, kind)

    def refuse(where, what):
        raise ProblemError(f"{name}: {where}: the page edits {what}; edit this file in a text editor")

    for key in data:
        if key not in ("title", "sigma0", "landmarks", "photos", "stations"):
            refuse(key, "problems of landmarks and one photo (no crs, survey or correlated landmarks)")
    photos = data.get("photos", [])
    if len(photos) != 1 or photos[0].get("camera", "projective") not in CAMERAS or "cov" in photos[0]:
        refuse("photos", "one projective or calibrated 1-D photo with one σ")
    photo = photos[0]
    geographic = any("lonlat" in lm or "latlon" in lm for lm in data.get("landmarks", []))
    landmarks = []
    for i, lm in enumerate(data.get("landmarks", [])):
        if "cov" in lm or lm.get("fixed"):
            refuse(f"landmarks[{i}]", "landmarks with an isotropic σ")
        position = lm.get("lonlat") or (lm["latlon"][::-1] if "latlon" in lm else lm.get("xy"))
        landmarks.append({"id": lm["id"], "name": lm.get("name", ""), "map": list(position),
                          "sigma": lm.get("sigma", 1.0), "pick": None, "u": photo["u"].get(lm["id"])})
    return {"title": data.get("title", ""), "sigma0": data.get("sigma0", 1.0),
            "frame": "lonlat" if geographic else "plane",
            "photo": {"id": photo["id"], "station": photo.get("station", photo["id"]),
                      "station_name": next((st.get("name", "") for st in data.get("stations", [])
                                            if st.get("id") == photo.get("station", photo["id"])), ""),
                      "camera": photo.get("camera", "projective"), "focal": photo.get("focal"),
                      "u0": photo.get("u0"), "sigma": photo.get("sigma", 1.0), "size": None, "horizon": None},
            "landmarks": landmarks}
