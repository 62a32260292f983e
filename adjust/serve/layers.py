"""Map layers the page loads: named candidate landmarks and a background to draw.

Read from the text of a file the user chose in the page (never from a path):

* **GeoJSON** (RFC 7946): Point and MultiPoint features become candidates, named by their
  property ``name`` (or ``id``, ``title``, ``label``); every feature is also drawn.
* **CSV** with a header: ``lon`` and ``lat`` columns (WGS 84, in whatever order they stand — the
  header says which is which, so nothing is swapped), or ``x`` and ``y`` (the plane of the problem,
  or a CRS given with the layer: they are then taken to lon/lat by PROJ), and optionally ``id`` and
  ``name``.
* **KML** Placemarks with a Point, and **GPX** waypoints (``wpt``).

Positions come back in the page's frame: [lon, lat] for ``lonlat``, [x, y] for ``plane``.
"""

from __future__ import annotations

import csv
import io
import json
import math
import xml.etree.ElementTree as ElementTree

from adjust.errors import ProblemError
from adjust.problem.text import refusal, strict_json

__all__ = ["read_layer", "KINDS", "MAX_CANDIDATES", "lonlat_position"]

#: suffixes read, and what they are
KINDS = {".geojson": "GeoJSON", ".json": "GeoJSON", ".csv": "CSV", ".kml": "KML", ".gpx": "GPX"}
#: candidates kept from one layer (a layer of more is a background, not a list to pick from)
MAX_CANDIDATES = 20000
NAME_KEYS = ("name", "id", "title", "label")


def _label(text, where):
    """A candidate's name, if it holds only what a problem's names may (:func:`adjust.problem.text.refusal`)."""
    reason = refusal(text)
    if reason is not None:
        raise ProblemError(f"{where}: name: {reason}")
    return text


def _finite(values, where):
    if any(isinstance(v, bool) for v in values):      # JSON's true and false are no coordinates (float(True) = 1)
        raise ProblemError(f"{where}: expected numbers, got {values!r}"[:200])
    try:
        out = [float(v) for v in values]
    except (TypeError, ValueError, OverflowError):
        raise ProblemError(f"{where}: expected numbers, got {values!r}"[:200]) from None
    if not all(math.isfinite(v) for v in out):
        raise ProblemError(f"{where}: expected finite numbers, got {values!r}"[:200])
    return out


def _lonlat(lon, lat, where):
    if not (-180 <= lon <= 180 and -90 <= lat <= 90):
        raise ProblemError(f"{where}: lon {lon:g}, lat {lat:g} is not a WGS 84 position")
    return [lon, lat]


def lonlat_position(value, where):
    """[lon, lat] of a position given as two numbers (the page's map positions), checked as a layer's are."""
    if not isinstance(value, list) or len(value) != 2:
        raise ProblemError(f"{where}: expected [lon, lat]")
    return _lonlat(*_finite(value, where), where)


def _geojson(text, name):
    try:
        data = strict_json(text)
    except (json.JSONDecodeError, RecursionError) as exc:
        raise ProblemError(f"{name}: invalid GeoJSON ({getattr(exc, 'msg', 'nested too deeply')})") from None
    except ValueError as exc:      # NotStrictJSON's reason, or an integer of more digits than Python converts
        raise ProblemError(f"{name}: invalid GeoJSON ({str(exc).split(';')[0]})") from None
    if not isinstance(data, dict) or data.get("type") not in ("FeatureCollection", "Feature"):
        raise ProblemError(f"{name}: not a GeoJSON FeatureCollection or Feature")
    items = data.get("features") if data["type"] == "FeatureCollection" else [data]
    if not isinstance(items, list):
        raise ProblemError(f"{name}: features: expected a list")
    candidates = []
    for i, feature in enumerate(items):
        geometry = feature.get("geometry") if isinstance(feature, dict) else None
        if not isinstance(geometry, dict):
            continue
        properties = feature.get("properties") if isinstance(feature.get("properties"), dict) else {}
        label = _label(next((str(properties[k]) for k in NAME_KEYS if properties.get(k) not in (None, "")),
                            f"#{i + 1}"), f"{name}: features[{i}]")
        kind = geometry.get("type") if isinstance(geometry.get("type"), str) else None
        points = {"Point": [geometry.get("coordinates")], "MultiPoint": geometry.get("coordinates")}.get(kind, [])
        if not isinstance(points, list):
            raise ProblemError(f"{name}: features[{i}]: a MultiPoint's coordinates are a list of positions")
        for j, position in enumerate(points):
            if not isinstance(position, list) or len(position) < 2:
                raise ProblemError(f"{name}: features[{i}]: a position needs two numbers")
            x, y = _finite(position[:2], f"{name}: features[{i}].geometry")
            candidates.append({"name": label if len(points) == 1 else f"{label} {j + 1}", "map": [x, y]})
    return candidates, data


def _csv(text, name, crs, frame):
    try:
        rows = list(csv.reader(io.StringIO(text)))
    except csv.Error as exc:        # a field beyond csv.field_size_limit(), a NUL
        raise ProblemError(f"{name}: invalid CSV ({exc})"[:300]) from None
    if not rows:
        raise ProblemError(f"{name}: an empty CSV file")
    header = [h.strip().lower() for h in rows[0]]
    repeated = sorted({h for h in header if h and header.count(h) > 1})
    if repeated:
        raise ProblemError(f"{name}: the header names {', '.join(repeated)} twice: which one is meant?"[:300])
    columns = {h: j for j, h in enumerate(header)}
    if {"lon", "lat"} <= columns.keys():
        keys, geographic = ("lon", "lat"), True
    elif {"x", "y"} <= columns.keys():
        keys, geographic = ("x", "y"), False
    else:
        raise ProblemError(f"{name}: the header needs columns lon and lat, or x and y (got {', '.join(header)})"[:300])
    points = []
    for line, row in enumerate(rows[1:], start=2):
        if not any(cell.strip() for cell in row):
            continue
        if len(row) != len(header):
            raise ProblemError(f"{name}: line {line}: {len(row)} fields, the header has {len(header)}")
        x, y = _finite([row[columns[k]] for k in keys], f"{name}: line {line}")
        label = _label(next((row[columns[k]].strip() for k in ("name", "id") if k in columns and row[columns[k]].strip()),
                            f"line {line}"), f"{name}: line {line}")
        points.append((label, x, y))
    if geographic and frame == "plane":
        raise ProblemError(f"{name}: lon/lat columns on a plane map; give x and y columns, or a geographic problem")
    if not geographic and frame == "lonlat":
        if not crs:
            raise ProblemError(f"{name}: x and y columns on a lon/lat map: give the layer's CRS (e.g. EPSG:25831)")
        from adjust.problem.crs import horizontal_crs, transformer
        try:
            transform = transformer(horizontal_crs(crs), "EPSG:4326").transform
        except ValueError as exc:
            raise ProblemError(f"{name}: crs: {exc}"[:300]) from None
        points = [(label, *transform(x, y)) for label, x, y in points]
        geographic = True
    out = []
    for label, x, y in points:
        out.append({"name": label, "map": _lonlat(x, y, f"{name}: {label}") if geographic else [x, y]})
    return out


def _xml(text, name):
    try:
        root = ElementTree.fromstring(text)
    except ElementTree.ParseError as exc:
        raise ProblemError(f"{name}: invalid XML ({exc})") from None
    return root


def _local(tag):
    return tag.rsplit("}", 1)[-1]


def _kml(text, name):
    out = []
    for placemark in (e for e in _xml(text, name).iter() if _local(e.tag) == "Placemark"):
        label = _label(next((e.text or "" for e in placemark if _local(e.tag) == "name"), "").strip(),
                       f"{name}: Placemark #{len(out) + 1}")
        for point in (e for e in placemark.iter() if _local(e.tag) == "Point"):
            coordinates = next((e.text or "" for e in point.iter() if _local(e.tag) == "coordinates"), "")
            parts = coordinates.strip().split(",")
            if len(parts) < 2:
                raise ProblemError(f"{name}: Placemark {label!r}: coordinates: expected lon,lat[,alt], got "
                                   f"{coordinates.strip()!r}"[:300])
            lon, lat = _finite(parts[:2], f"{name}: Placemark {label!r}")
            out.append({"name": label or f"#{len(out) + 1}", "map": _lonlat(lon, lat, f"{name}: {label!r}")})
    return out


def _gpx(text, name):
    out = []
    for point in (e for e in _xml(text, name).iter() if _local(e.tag) == "wpt"):
        label = _label(next((e.text or "" for e in point if _local(e.tag) == "name"), "").strip() or f"#{len(out) + 1}",
                       f"{name}: wpt #{len(out) + 1}")
        lon, lat = _finite([point.get("lon"), point.get("lat")], f"{name}: wpt {label!r}")
        out.append({"name": label, "map": _lonlat(lon, lat, f"{name}: wpt {label!r}")})
    return out


def read_layer(text, name, frame="lonlat", crs=None):
    """The candidates of a layer file's text, and the GeoJSON to draw (None for CSV, KML, GPX).

    Parameters
    ----------
    text : str
        The file's content.
    name : str
        Its name; the suffix chooses the reader (:data:`KINDS`).
    frame : {"lonlat", "plane"}
        The page's map frame.
    crs : str, optional
        The CRS of a CSV's x, y on a lon/lat map.

    Returns
    -------
    dict
        ``{"candidates": [{"name", "map"}, …], "geojson": dict or None, "kind": str}``.
    """
    suffix = "." + name.rsplit(".", 1)[-1].lower() if "." in name else ""
    if suffix not in KINDS:
        raise ProblemError(f"{name}: a layer must be {', '.join(sorted(KINDS))}")
    drawn = None
    if KINDS[suffix] == "GeoJSON":
        candidates, drawn = _geojson(text, name)
        if frame == "lonlat":
            for c in candidates:
                _lonlat(*c["map"], f"{name}: {c['name']}")
    elif suffix == ".csv":
        candidates = _csv(text, name, crs, frame)
    else:
        if frame == "plane":
            raise ProblemError(f"{name}: {KINDS[suffix]} is lon/lat; the map is a plane (x, y in metres)")
        candidates = _kml(text, name) if suffix == ".kml" else _gpx(text, name)
    if len(candidates) > MAX_CANDIDATES:
        raise ProblemError(f"{name}: {len(candidates)} points; at most {MAX_CANDIDATES} candidates in one layer")
    return {"candidates": candidates, "geojson": drawn, "kind": KINDS[suffix]}
