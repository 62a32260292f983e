"""The page's problem ↔ the problem file: what ``adjust serve`` solves is the TOML it exports.

The page holds one or more photos — 1-D ones (docs/conventions.md: u only) or frame photos (u, v and the
landmarks' heights) — and their landmarks::

    {"title": "…", "sigma0": 1.0, "frame": "plane" | "lonlat",
     "photo": {"id": "photo1", "station": "station", "station_name": "…",
               "camera": "projective" | "calibrated" | "frame", "focal": c, "u0": u0, "v0": v0, "sigma": 2.0,
               "size": [W, H], "horizon": [[col, row], [col, row]], "distortion": false, "earth_curvature": true,
               "exif": {"name": "photo.jpg", "info": {…ExifInfo.to_dict()…}} or null},
     "others": [{…another photo, as "photo"…}, …],
     "landmarks": [{"id": "A", "name": "…", "map": [x, y] or [lon, lat], "sigma": 3.0, "z": z, "sigma_z": σ,
                    "pick": [col, row] or null, "u": u or null, "v": v or null,
                    "photos": {"<id of another photo>": {"pick": …, "u": …, "v": …}}}, …]}

``photo`` is the photo shown (the landmark's ``pick``, ``u``, ``v`` are on it), ``others`` the session's other
photos (the landmark's values on them under ``photos``): two photos of one station share its ``station`` id.
Survey sections of a file (``[[positions]]``, ``[[directions]]`` …: :data:`adjust.problem.survey.SECTIONS`) are kept
in ``"survey"`` as they were read, shown and written back (the reader validates them with the rest).
A problem in a projected CRS has ``"crs"`` and is drawn in lon/lat; a landmark not moved on the map keeps the
file's own coordinates in ``map_crs``, which the problem file gets back.

A landmark's ``u`` is its click's abscissa in the photo levelled on the horizon
(:func:`adjust.output.pick.level_u`, the same as ``adjust pick``), or the ``u`` typed or loaded
when it has no click; a frame photo's click is (u, v) = (column, H − row) as it is (its model
has the roll).  ``exif`` names the photo and holds the EXIF the server read from the photo the
user chose (``/api/photo``): the problem file says ``exif = "photo.jpg"``, and is read with that
EXIF as ``adjust solve`` reads it beside the photo (:func:`problem_images`).  :func:`problem_text` writes the problem file (TOML); :func:`read_page`
parses that text with :func:`adjust.problem.file.loads`, the reader of ``adjust solve``, so the
page cannot solve anything other than the file it exports.
"""

from __future__ import annotations

import math

import tomli_w

from adjust.errors import ProblemError
from adjust.output.pick import level_u
from adjust.problem.crs import transformer
from adjust.problem.file import loads, parse
from adjust.problem.text import refusal

__all__ = ["FRAMES", "CAMERAS", "SOURCE", "problem_data", "problem_text", "problem_images", "read_page",
           "page_from_file"]

#: the map frames the page draws: plane x, y in metres (Leaflet's L.CRS.Simple) or WGS 84 lon/lat
FRAMES = ("plane", "lonlat")
#: the cameras the page offers: the 1-D ones and the frame camera
CAMERAS = ("projective", "calibrated", "frame")
#: the name of the page's problem in messages (and of its exported file)
SOURCE = "page.toml"
#: the fields of a photo the page edits
PHOTO_FIELDS = ("id", "station", "camera", "sigma", "u", "v", "focal", "u0", "v0", "distortion", "earth_curvature",
                "exif", "name")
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
    others = page.get("others", [])
    if not isinstance(others, list):
        _fail("others", "expected a list of photos")
    photos = [(_table(page.get("photo", {}), "photo"), "photo")] + [
        (_table(o, f"others[{k}]"), f"others[{k}]") for k, o in enumerate(others)]
    ids = [_text(photo.get("id"), f"{where}.id", "photo1") for photo, where in photos]
    if len(set(ids)) != len(ids):
        _fail("photos", f"two photos are called {next(i for i in ids if ids.count(i) > 1)!r}")
    landmarks = page.get("landmarks", [])
    if not isinstance(landmarks, list):
        _fail("landmarks", "expected a list")
    crs = page.get("crs")
    if crs is not None:
        from adjust.problem.crs import horizontal_crs
        crs = _text(crs, "crs")
        try:
            horizontal_crs(crs)                            # refused as a problem file's crs is
        except ValueError as exc:
            _fail("crs", str(exc))
        if frame != "lonlat":
            _fail("crs", "a problem in a CRS is drawn on the lon/lat map")
        to_crs = transformer("EPSG:4326", crs)
    entries, seen, left_out, tilts = [], [{} for _ in photos], [], []
    for i, entry in enumerate(landmarks):
        where = f"landmarks[{i}]"
        entry = _table(entry, where)
        ident = _text(entry.get("id"), f"{where}.id")
        per_photo = _table(entry.get("photos") or {}, f"{where}.photos")
        values = [entry] + [_table(per_photo.get(pid) or {}, f"{where}.photos.{pid}") for pid in ids[1:]]
        observed = [k for k, (photo, _) in enumerate(photos) if _observed(values[k], photo)]
        framed = any(photos[k][0].get("camera") == "frame" for k in observed)
        missing = "map position" if entry.get("map") is None else \
            ("u on the photo" if len(photos) == 1 and photos[0][0].get("camera", "projective") != "frame" else
             "u and v on the photo" if len(photos) == 1 else "observation on any photo") if not observed else \
            "height z" if framed and entry.get("z") is None else None
        if missing:
            left_out.append(f"{ident}: no {missing}")
            continue
        for k in observed:
            seen[k][ident] = (values[k], f"{where}" if k == 0 else f"{where}.photos.{ids[k]}")
        landmark = {"id": ident}
        if entry.get("name"):
            landmark["name"] = _text(entry["name"], f"{where}.name")
        if crs is not None:           # the file's own coordinates while the landmark was not moved on the map
            kept = entry.get("map_crs")
            landmark["xy"] = (_pair(kept, f"{where}.map_crs") if kept is not None else
                              [round(v, 4) for v in to_crs.transform(*_pair(entry["map"], f"{where}.map"))])
        else:
            landmark["lonlat" if frame == "lonlat" else "xy"] = _pair(entry["map"], f"{where}.map")
        landmark["sigma"] = _number(entry.get("sigma", 1.0), f"{where}.sigma", positive=True)
        if entry.get("z") is not None:
            landmark["z"] = _number(entry["z"], f"{where}.z")
            if entry.get("sigma_z") is not None:
                landmark["sigma_z"] = _number(entry["sigma_z"], f"{where}.sigma_z", positive=True)
        entries.append(landmark)
    data = {"title": _text(page.get("title"), "title", "adjust serve"),
            "sigma0": _number(page.get("sigma0", 1.0), "sigma0", positive=True),
            **({"crs": crs} if crs is not None else {}), "landmarks": entries}
    out, stations = [], {}
    for (photo, where), pid, observations in zip(photos, ids, seen):
        photo_out, tilt = _photo_entry(photo, where, pid, observations)
        tilts.append(tilt)
        if photo_out["u"] or where == "photo":
            out.append(photo_out)
        if photo.get("station_name"):
            stations[photo_out["station"]] = _text(photo["station_name"], f"{where}.station_name")
    if stations:
        data["stations"] = [{"id": sid, "name": name} for sid, name in stations.items()]
    data["photos"] = out
    survey = page.get("survey") or {}
    from adjust.problem.survey import SECTIONS
    for key, entries in _table(survey, "survey").items():      # the file's survey sections, as they were read
        if key not in SECTIONS:
            _fail(f"survey.{key}", f"expected one of {', '.join(SECTIONS)}")
        data[key] = entries
    return data, tilts[0], left_out


def _observed(values, photo):
    """Whether a landmark's values on a photo (its click, or typed u — and v on a frame photo) observe it."""
    if values.get("pick") is not None:
        return True
    return values.get("u") is not None and (photo.get("camera") != "frame" or values.get("v") is not None)


def _photo_entry(photo, where, pid, observations):
    """A photo of the problem file from the page's photo and its landmarks' values, with the horizon's tilt."""
    camera = photo.get("camera", "projective")
    if camera not in CAMERAS:
        _fail(f"{where}.camera", f"expected one of {', '.join(CAMERAS)}, got {camera!r}"[:200])
    framed = camera == "frame"
    horizon = photo.get("horizon")
    horizon = LEVEL if horizon is None else [_pair(p, f"{where}.horizon[{i}]") for i, p in enumerate(_list(horizon))]
    if len(horizon) != 2 or horizon[0] == horizon[1]:
        _fail(f"{where}.horizon", "expected two distinct points")
    picks, u, v = {}, {}, {}
    for ident, (values, at) in observations.items():
        if values.get("pick") is not None:
            picks[ident] = _pair(values["pick"], f"{at}.pick")
        else:
            u[ident] = _number(values["u"], f"{at}.u")
            if framed:
                v[ident] = _number(values["v"], f"{at}.v")
    tilt = 0.0
    if picks:
        size = photo.get("size")
        if size is None:
            _fail(f"{where}.size", "the photo's width and height are needed for v = H − row" if framed else
                  "the photo's width and height are needed to level its clicks")
        size = _pair(size, f"{where}.size")
        if framed:
            for ident, (column, row) in picks.items():
                u[ident], v[ident] = round(column, 3), round(size[1] - row, 3)
        else:
            values, tilt = level_u(list(picks.values()), horizon, size)
            u.update({ident: round(float(value), 3) for ident, value in zip(picks, values)})
    photo_out = {"id": pid, "station": _text(photo.get("station"), f"{where}.station", "station"),
                 "camera": camera, "sigma": _number(photo.get("sigma", 1.0), f"{where}.sigma", positive=True)}
    exif = photo.get("exif")
    if exif is not None:
        photo_out["exif"] = _text(_table(exif, f"{where}.exif").get("name"), f"{where}.exif.name")
    given = [k for k in ("focal", "u0", "v0") if photo.get(k) is not None]
    if camera == "calibrated" and (exif is None or given):
        photo_out["focal"] = _number(photo.get("focal"), f"{where}.focal", positive=True)
        photo_out["u0"] = _number(photo.get("u0"), f"{where}.u0")
    if framed and given:
        for key in ("focal", "u0", "v0"):      # all three (a calibrated frame camera) or none
            photo_out[key] = _number(photo.get(key), f"{where}.{key}", positive=key == "focal")
    if framed:
        for key in ("distortion", "earth_curvature"):
            if key in photo and photo[key] is not None:
                if not isinstance(photo[key], bool):
                    _fail(f"{where}.{key}", f"expected true or false, got {photo[key]!r}"[:200])
                photo_out[key] = photo[key]
    order = list(observations)
    photo_out["u"] = {ident: u[ident] for ident in order}
    if framed:
        photo_out["v"] = {ident: v[ident] for ident in order}
    return photo_out, tilt


def _list(value):
    if not isinstance(value, (list, tuple)):
        _fail("photo.horizon", "expected two points")
    return value


def problem_text(data, tilt_deg=0.0):
    """The problem file (TOML) of :func:`problem_data`, with a comment on how u was measured."""
    if data["photos"][0].get("camera") == "frame":
        head = "# written by adjust serve; u, v: pixels from the photo's left and bottom edges (v = H - row)\n"
    else:
        head = ("# written by adjust serve; u: pixels from the left edge of the photo levelled on its horizon "
                f"(tilt {tilt_deg:+.3f} deg), growing to the right\n")
    return head + tomli_w.dumps(data)


def problem_images(page):
    """``{name: ExifInfo}`` of the photos the page names in ``exif`` (their EXIF as the server read it from the
    photos the user chose), for :func:`adjust.problem.file.loads`; empty when none names one or none is read yet."""
    from adjust.problem.exif import ExifInfo
    if not isinstance(page, dict):
        return {}
    others = page.get("others") if isinstance(page.get("others"), list) else []
    images = {}
    for k, photo in enumerate([page.get("photo")] + others):
        exif = photo.get("exif") if isinstance(photo, dict) else None
        if isinstance(exif, dict) and exif.get("info") is not None:
            where = "photo" if k == 0 else f"others[{k - 1}]"
            images[_text(exif.get("name"), f"{where}.exif.name")] = ExifInfo.from_dict(exif["info"], f"{where}.exif.info")
    return images


def read_page(page):
    """(problem, TOML text, tilt [°], left-out notes) of the page: the text parsed as ``adjust solve`` parses a file."""
    data, tilt, left_out = problem_data(page)
    text = problem_text(data, tilt)
    return loads(text, SOURCE, files=False, images=problem_images(page)), text, tilt, left_out


def page_from_file(text, name):
    """The page's state of a problem file's text (TOML, or JSON when ``name`` ends in .json).

    The file is first read and validated by :func:`~adjust.problem.file.loads` (the CLI's message on
    an error; a photo that names its image, ``exif = …``, is read when the page has that photo); the page
    edits problems of one photo — 1-D, or a frame photo with the landmarks' heights — whose landmarks give
    ``xy`` (plane) or ``lonlat`` / ``latlon`` and an isotropic ``sigma`` — anything else is refused, naming
    the field.
    """
    kind = "json" if name.lower().endswith(".json") else "toml"
    data = parse(text, name, kind)
    photos = data.get("photos", [])
    if not (isinstance(photos, list) and any(isinstance(ph, dict) and "exif" in ph for ph in photos)):
        loads(text, name, kind, files=False)          # with exif: read once the page has the photo

    def refuse(where, what):
        raise ProblemError(f"{name}: {where}: the page edits {what}; edit this file in a text editor")

    from adjust.problem.survey import SECTIONS
    for key in data:
        if key not in ("title", "sigma0", "landmarks", "photos", "stations", "crs") + SECTIONS:
            refuse(key, "problems of landmarks, photos and survey observations (no DEM, correlations or correlated "
                        "landmarks)")
    if not photos or any(not isinstance(ph, dict) or ph.get("camera", "projective") not in CAMERAS or "cov" in ph
                         for ph in photos):
        refuse("photos", "projective, calibrated or frame photos, each with one σ")
    for k, photo in enumerate(photos):
        for key in photo:
            if key not in PHOTO_FIELDS:
                refuse(f"photos[{k}].{key}", f"photos with {', '.join(PHOTO_FIELDS)}")
    crs = data.get("crs")
    geographic = crs is not None or any("lonlat" in lm or "latlon" in lm for lm in data.get("landmarks", []))
    to_lonlat = transformer(crs, "EPSG:4326") if crs is not None else None
    pages = [_page_photo(photo, data) for photo in photos]
    landmarks = []
    for i, lm in enumerate(data.get("landmarks", [])):
        if "cov" in lm or lm.get("fixed") or set(lm) & {"z0", "cov_z"}:
            refuse(f"landmarks[{i}]", "landmarks with an isotropic σ and a height z (with sigma_z)")
        position = lm.get("lonlat") or (lm["latlon"][::-1] if "latlon" in lm else lm.get("xy"))
        in_crs = {}
        if to_lonlat is not None and "xy" in lm:      # shown in lon/lat; the file's own coordinates kept
            in_crs = {"map_crs": list(lm["xy"])}
            position = list(to_lonlat.transform(*lm["xy"]))
        values = [_landmark_values(photo, lm["id"]) for photo in photos]
        landmarks.append({"id": lm["id"], "name": lm.get("name", ""), "map": list(position), **in_crs,
                          "sigma": lm.get("sigma", 1.0), "z": lm.get("z"), "sigma_z": lm.get("sigma_z"),
                          **values[0], "photos": {photo["id"]: v for photo, v in zip(photos[1:], values[1:])
                                                   if v["u"] is not None}})
    return {"title": data.get("title", ""), "sigma0": data.get("sigma0", 1.0),
            "frame": "lonlat" if geographic else "plane", "photo": pages[0], "others": pages[1:],
            "landmarks": landmarks, **({"crs": crs} if crs is not None else {}),
            "survey": {key: data[key] for key in SECTIONS if key in data}}



def _landmark_values(photo, ident):
    """A landmark's values on one photo of a file: its typed u (and v), no click."""
    framed = photo.get("camera") == "frame"
    return {"pick": None, "u": photo["u"].get(ident), "v": photo.get("v", {}).get(ident) if framed else None}


def _page_photo(photo, data):
    """The page's photo of a file's photo."""
    framed = photo.get("camera") == "frame"
    station = photo.get("station", photo["id"])
    return {"id": photo["id"], "station": station,
            "station_name": next((st.get("name", "") for st in data.get("stations", []) if st.get("id") == station), ""),
            "camera": photo.get("camera", "projective"), "focal": photo.get("focal"),
            "u0": photo.get("u0"), "v0": photo.get("v0"), "sigma": photo.get("sigma", 1.0),
            "distortion": photo.get("distortion") if framed else None,
            "earth_curvature": photo.get("earth_curvature") if framed else None, "size": None, "horizon": None,
            "exif": {"name": photo["exif"], "info": None} if "exif" in photo else None}
