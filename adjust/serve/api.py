"""What the page's requests do, as functions of their JSON: no HTTP here (:mod:`adjust.serve.server` has that).

Each takes the decoded request body and returns a JSON-ready dict, or raises
:class:`~adjust.errors.ProblemError` / :class:`~adjust.errors.SolveError`, which the server turns
into the CLI's one-line message (:func:`adjust.errors.one_line`).
"""

from __future__ import annotations

import json

import numpy as np

from adjust.errors import ProblemError, one_line
from adjust.location.solver import solve
from adjust.output.geojson import geojson_text, to_geojson
from adjust.output.kml import to_kml
from adjust.output.report import render_document
from adjust.problem.file import loads
from adjust.problem.text import NotStrictJSON, strict_json
from adjust.serve.document import SOURCE, page_from_file, problem_data, problem_images, problem_text, read_page
from adjust.serve.layers import lonlat_position, read_layer

__all__ = ["PlaneFrame", "parse_body", "problem", "photo", "position", "dem", "monoplot", "solve_page", "load_file", "layer", "export", "EXPORTS"]

#: export kind → (file name, media type)
EXPORTS = {"toml": (SOURCE, "application/toml"), "json": ("page.json", "application/json"),
           "geojson": ("page.geojson", "application/geo+json"),
           "kml": ("page.kml", "application/vnd.google-earth.kml+xml"), "html": ("page.html", "text/html")}


class PlaneFrame:
    """A stand-in georeference that keeps plane x, y (for :func:`adjust.output.geojson.features`).

    The page draws a plane problem in Leaflet's ``L.CRS.Simple``, whose [lng, lat] are x, y.
    """

    crs = "plane"

    @staticmethod
    def lonlat(xy):
        return np.atleast_2d(np.asarray(xy, dtype=float))

    @staticmethod
    def convergence_deg(xy):
        """No meridian convergence: the page's plane has grid north for north."""
        return 0.0


def parse_body(raw):
    """The JSON of a request body (bytes), as strictly as a problem file is read: UTF-8, JSON (no NaN or
    Infinity, no number beyond a float's range) and no lone surrogate in any text (JSON's ``\\ud800`` escapes
    allow them; no text can hold one). ProblemError naming what is wrong."""
    try:
        return strict_json(raw.decode("utf-8"))
    except UnicodeDecodeError:
        raise ProblemError("request: the body must be JSON (UTF-8)") from None
    except (json.JSONDecodeError, RecursionError):
        raise ProblemError("request: the body must be JSON (UTF-8)") from None
    except NotStrictJSON as exc:
        raise ProblemError(f"request: {exc}") from None
    except ValueError as exc:        # an integer of more digits than Python converts
        raise ProblemError(f"request: {str(exc).split(';')[0]}") from None


def _frame(page):
    return None if page.get("frame") == "lonlat" else PlaneFrame()


def problem(page):
    """The problem file the page's state makes: ``{"toml", "u", "tilt_deg", "left_out", "error"}``.

    ``error`` is the one line ``adjust solve`` would print for that file (None when it reads), so the
    page shows an unfinished problem and why it cannot be solved yet.
    """
    data, tilt, left_out = problem_data(page)
    text = problem_text(data, tilt)
    try:
        loads(text, SOURCE, files=False, images=problem_images(page))
        error = None
    except ProblemError as exc:
        error = one_line(exc, SOURCE)
    return {"toml": text, "u": data["photos"][0]["u"], "tilt_deg": tilt, "left_out": left_out, "error": error}


def position(body):
    """A pasted position: ``{"text"}`` in, ``{"lon", "lat"}`` out (:func:`adjust.serve.coordinates.parse_position`)."""
    from adjust.serve.coordinates import parse_position
    if not isinstance(body, dict):
        raise ProblemError("request: expected {\"text\": the pasted position}")
    lon, lat = parse_position(body.get("text"))
    return {"lon": lon, "lat": lat}


def dem(body):
    """Terrain heights for the page's landmarks from a DEM the user chose: ``{"name", "data"}`` (the file, base64),
    ``"frame"`` and ``"landmarks"`` ([{"id", "map"}]) in; ``{"name", "crs", "size", "sigma_m", "heights": {id: z or
    None}}`` out — bilinear, as ``dem = …`` gives a problem file's landmarks (:meth:`Terrain.heights_at`)."""
    from adjust.problem.dem import DEM_SIGMA_M, read_dem_bytes
    if not isinstance(body, dict) or not isinstance(body.get("name"), str) or not isinstance(body.get("data"), str):
        raise ProblemError("request: expected {\"name\": the DEM's file name, \"data\": the file, base64}")
    name = body["name"].replace("\n", " ")[:200] or "dem.tif"
    if body.get("frame") != "lonlat":
        raise ProblemError(f"{name}: a DEM needs the lon/lat map: a plane's x, y cannot be placed on it")
    terrain = read_dem_bytes(_file_bytes(body["data"], f"{name}: data"), name)
    landmarks = body.get("landmarks") if isinstance(body.get("landmarks"), list) else []
    ids, positions = [], []
    for i, entry in enumerate(landmarks):
        if not isinstance(entry, dict) or entry.get("map") is None:
            continue
        ids.append(_named_id(entry, i))
        positions.append(lonlat_position(entry["map"], f"landmarks[{i}].map"))
    heights = terrain.heights_at(np.array(positions)) if positions else []
    return {"name": name, "crs": terrain.crs, "size": list(terrain.shape[::-1]), "sigma_m": DEM_SIGMA_M,
            "heights": {k: (float(z) if np.isfinite(z) else None) for k, z in zip(ids, heights)}}


def _file_bytes(text, where):
    """The bytes of a file the page sends as base64 (a DEM, a photo's head); ProblemError naming ``where``."""
    import base64
    import binascii
    try:
        return base64.b64decode(text if isinstance(text, str) else "", validate=True)
    except (binascii.Error, ValueError):
        raise ProblemError(f"{where}: expected base64") from None


def _named_id(entry, i):
    ident = entry.get("id")
    if not isinstance(ident, str) or not ident:
        raise ProblemError(f"landmarks[{i}].id: expected a text")
    return ident


def monoplot(body):
    """Features drawn on the page's frame photo placed on a DEM the user chose, as ``adjust monoplot`` places
    them: ``{"page", "dem": {"name", "data"}, "features": GeoJSON in the photo's (u, v), "sigma_dem_m"}`` in;
    ``{"geojson", "summary", "caveats"}`` out (:func:`adjust.location.monoplot.monoplot` of the page's solution,
    written by :func:`adjust.output.monoplot.monoplot_geojson`)."""
    from adjust.location.monoplot import monoplot as place
    from adjust.output.monoplot import monoplot_geojson
    from adjust.problem.dem import read_dem_bytes
    from adjust.problem.features import parse_image_features
    if not isinstance(body, dict) or not isinstance(body.get("dem"), dict):
        raise ProblemError("request: expected {\"page\", \"dem\": {\"name\", \"data\"}, \"features\"}")
    dem = body["dem"]
    name = dem.get("name") if isinstance(dem.get("name"), str) else "dem.tif"
    data = _file_bytes(dem.get("data"), f"{name}: data")
    features = parse_image_features(json.dumps(body.get("features"), allow_nan=False), "the page's drawing")
    sigma = body.get("sigma_dem_m")
    if sigma is not None and (isinstance(sigma, bool) or not isinstance(sigma, (int, float)) or not sigma >= 0):
        raise ProblemError("sigma_dem_m: expected a non-negative number")
    solution = _solution(body.get("page"))[0]
    result = place(solution, features, terrain=read_dem_bytes(data, name), sigma_dem_m=sigma)
    return {"geojson": monoplot_geojson(result), "summary": result.summary(), "caveats": list(result.caveats)}


def photo(body):
    """The EXIF of the photo the user chose: ``{"name", "head"}`` (its first bytes, base64: at most
    :data:`adjust.problem.inputs.HEAD_BYTES`) in, ``{"exif": ExifInfo.to_dict()}`` out — read by the reader of
    ``adjust exif`` and ``exif = …``, so that the page's problem is read as ``adjust solve`` reads it beside the
    photo."""
    from adjust.problem.exif import exif_from_head
    from adjust.problem.inputs import HEAD_BYTES
    if not isinstance(body, dict) or not isinstance(body.get("name"), str) or not isinstance(body.get("head"), str):
        raise ProblemError("request: expected {\"name\": the photo's file name, \"head\": its first bytes, base64}")
    name = body["name"].replace("\n", " ")[:200] or "photo"
    head = _file_bytes(body["head"], f"{name}: head")
    if len(head) > HEAD_BYTES:
        raise ProblemError(f"{name}: head: at most the first {HEAD_BYTES} bytes of the photo")
    return {"exif": exif_from_head(head, name).to_dict()}


def _solution(page):
    parsed, text, tilt, left_out = read_page(page)
    return solve(parsed), parsed, text, tilt, left_out


def solve_page(page):
    """Solve the page's problem as ``adjust solve`` does (defaults of the CLI).

    Returns ``toml`` (what was solved), ``result`` (the ``--json`` document), ``features`` (the
    GeoJSON of the stations, ellipses, rays and landmarks, in the page's frame), ``image`` (per
    landmark and image axis — u, and v of a frame photo — the observed value, its residual and the adjusted
    value, the value of ``u`` and ``u_adjusted`` whatever the axis), ``tilt_deg``, ``summary``
    (the text report), ``warnings`` and ``left_out``.
    """
    solution, parsed, text, tilt, left_out = _solution(page)
    image = [{"id": row.landmark, "axis": row.axis or "u", "u": row.value, "residual": row.residual,
              "u_adjusted": row.adjusted, "w": row.w, "flagged": row.flagged}
             for row in solution.observations if row.kind == "image_coordinate"]
    return {"toml": text, "result": solution.to_dict(), "features": to_geojson(solution, _frame(page)),
            "image": image, "tilt_deg": tilt, "summary": solution.summary(), "warnings": list(solution.warnings),
            "left_out": left_out}


def load_file(body):
    """The page's state of a problem file the user chose: ``{"page": …}`` from ``{"name", "text"}``."""
    name, text = _named_text(body)
    return {"page": page_from_file(text, name)}


def layer(body):
    """Candidates and a drawable GeoJSON of a layer file: ``{"name", "text", "frame", "crs"}`` in."""
    name, text = _named_text(body)
    frame = body.get("frame", "lonlat")
    crs = body.get("crs") or None
    if crs is not None and not isinstance(crs, str):
        raise ProblemError(f"{name}: crs: expected a text such as EPSG:25831")
    return read_layer(text, name, "plane" if frame == "plane" else "lonlat", crs)


def _named_text(body):
    if not isinstance(body, dict) or not isinstance(body.get("name"), str) or not isinstance(body.get("text"), str):
        raise ProblemError("request: expected {\"name\": file name, \"text\": its content}")
    return body["name"].replace("\n", " ")[:200] or "file", body["text"]


def export(kind, page):
    """(file name, media type, text) of an export of the page's problem: :data:`EXPORTS`.

    ``toml`` is the problem file; the others are of its solution, written by the same functions as
    ``adjust solve --json / --geojson / --kml / --format html`` (GeoJSON and KML need lon/lat).
    """
    if kind not in EXPORTS:
        raise ProblemError(f"export: expected one of {', '.join(EXPORTS)}, got {kind!r}"[:200])
    name, media = EXPORTS[kind]
    if kind == "toml":       # written as it stands, also when it cannot be solved yet (unfinished work)
        data, tilt, _ = problem_data(page)
        return name, media, problem_text(data, tilt)
    solution = _solution(page)[0]
    if kind == "json":
        from adjust.output.files import json_text
        text = json_text(solution.to_dict())
    elif kind == "geojson":
        text = geojson_text(solution)
    elif kind == "kml":
        text = to_kml(solution)
    else:
        text = render_document(solution, solution.answer)
    return name, media, text
