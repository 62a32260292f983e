"""Features drawn on a photo, to be monoplotted: a GeoJSON FeatureCollection in image coordinates.

Each feature is a ``Point``, ``MultiPoint``, ``LineString`` or ``Polygon`` (its outer ring; a hole is
refused) whose positions are **image coordinates** of the photo, not lon/lat:

* by default the problem file's own (u, v) of a frame photo: u to the right, v **up**, in pixels
  (v = H − row for an image H pixels high, docs/conventions.md);
* with the foreign member ``"image_axes": "column-row"``, [column, row] as an image editor or QGIS'
  pixel grid gives them (row down from the top edge); the image's height then comes from
  ``"image_size": [W, H]`` in the same file, or the photo's EXIF.

``properties`` may give ``id``/``name`` (text, as a problem's names) and ``sigma_px``, the σ of the
digitised vertices in pixels (default: the σ of the photo's own image coordinates).  ``"image_size":
[W, H]`` also gives the frame of the photo's footprint when the photo names no image.
"""

from __future__ import annotations

import json
import math
from dataclasses import dataclass

import numpy as np

from adjust.errors import ProblemError
from adjust.problem.inputs import regular_file
from adjust.problem.text import refusal, strict_json

__all__ = ["ImageFeature", "ImageFeatures", "read_image_features", "parse_image_features", "check_frame", "GEOMETRIES", "AXES",
           "MAX_VERTICES"]

#: the geometries a feature drawn on a photo may have
GEOMETRIES = ("Point", "MultiPoint", "LineString", "Polygon")
#: the image axes a file may declare (``image_axes``)
AXES = ("u-v", "column-row")
#: most vertices read from one file (each vertex is a ray marched across the DEM)
MAX_VERTICES = 20000


@dataclass(frozen=True)
class ImageFeature:
    """One feature drawn on the photo: its id, name, geometry and vertices (n, 2) as the problem's (u, v)."""

    id: str
    name: str
    geometry: str
    uv: np.ndarray
    #: σ of each vertex's u and v [px] (None: the photo's own)
    sigma_px: float | None = None


@dataclass(frozen=True)
class ImageFeatures:
    """The features of one file, and the image's size [px] (W, H) when the file gives it."""

    source: str
    features: tuple
    image_size: tuple | None = None


def _text(value, where):
    if not isinstance(value, (str, int)) or isinstance(value, bool):
        raise ProblemError(f"{where}: expected a text, got {value!r}"[:200])
    reason = refusal(str(value))
    if reason is not None:
        raise ProblemError(f"{where}: {reason}")
    return str(value)


def _number(value, where, positive=False):
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        raise ProblemError(f"{where}: expected a number, got {value!r}"[:200])
    number = float(value)
    if not math.isfinite(number) or (positive and not number > 0):
        raise ProblemError(f"{where}: expected a {'positive ' if positive else ''}finite number, got {value!r}"[:200])
    return number


def _positions(value, where, least):
    if not isinstance(value, list) or len(value) < least:
        raise ProblemError(f"{where}: expected a list of at least {least} position{'s' if least > 1 else ''}")
    out = []
    for j, position in enumerate(value):
        if not isinstance(position, list) or len(position) != 2:
            raise ProblemError(f"{where}[{j}]: a position is [u, v] (image coordinates: no third number)")
        out.append([_number(position[k], f"{where}[{j}][{k}]") for k in range(2)])
    return np.array(out, dtype=float)


def _vertices(geometry, where):
    kind = geometry.get("type")
    if kind not in GEOMETRIES:
        raise ProblemError(f"{where}.type: expected one of {', '.join(GEOMETRIES)}, got {kind!r}"[:200])
    coordinates = geometry.get("coordinates")
    if kind == "Point":
        return kind, _positions([coordinates], f"{where}.coordinates", 1)
    if kind in ("MultiPoint", "LineString"):
        return kind, _positions(coordinates, f"{where}.coordinates", 1 if kind == "MultiPoint" else 2)
    if not isinstance(coordinates, list) or not coordinates:
        raise ProblemError(f"{where}.coordinates: a Polygon is a list of rings")
    if len(coordinates) > 1:
        raise ProblemError(f"{where}.coordinates: a Polygon with a hole cannot be monoplotted here: draw the hole "
                           "as a Polygon of its own")
    ring = _positions(coordinates[0], f"{where}.coordinates[0]", 4)
    if not np.array_equal(ring[0], ring[-1]):
        raise ProblemError(f"{where}.coordinates[0]: the ring is not closed: its last position {ring[-1].tolist()} "
                           f"is not its first {ring[0].tolist()} (RFC 7946 §3.1.6: repeat the first at the end)")
    return kind, ring[:-1]


def parse_image_features(text, source):
    """The :class:`ImageFeatures` of a GeoJSON text (module docstring); ProblemError naming ``source`` and the
    member at fault."""
    try:
        data = strict_json(text)
    except (json.JSONDecodeError, RecursionError) as exc:
        raise ProblemError(f"{source}: invalid GeoJSON ({getattr(exc, 'msg', 'nested too deeply')})") from None
    except ValueError as exc:
        raise ProblemError(f"{source}: invalid GeoJSON ({str(exc).split(';')[0]})") from None
    if not isinstance(data, dict) or data.get("type") not in ("FeatureCollection", "Feature"):
        raise ProblemError(f"{source}: not a GeoJSON FeatureCollection or Feature")
    items = data.get("features") if data["type"] == "FeatureCollection" else [data]
    if not isinstance(items, list) or not items:
        raise ProblemError(f"{source}: features: expected a list of at least one feature")
    size = None
    if "image_size" in data:
        value = data["image_size"]
        if not isinstance(value, list) or len(value) != 2:
            raise ProblemError(f"{source}: image_size: expected [width, height] in pixels")
        size = tuple(_number(v, f"{source}: image_size[{k}]", positive=True) for k, v in enumerate(value))
    axes = data.get("image_axes", "u-v")
    if axes not in AXES:
        raise ProblemError(f"{source}: image_axes: expected one of {', '.join(AXES)}, got {axes!r}"[:200])
    if axes == "column-row" and size is None:
        raise ProblemError(f"{source}: image_axes: [column, row] needs the image's height: give "
                           "\"image_size\": [width, height]")
    features, ids, total = [], set(), 0
    for i, item in enumerate(items):
        where = f"{source}: features[{i}]"
        if not isinstance(item, dict) or not isinstance(item.get("geometry"), dict):
            raise ProblemError(f"{where}: a feature needs a geometry")
        properties = item.get("properties") or {}
        if not isinstance(properties, dict):
            raise ProblemError(f"{where}.properties: expected an object")
        fid = _text(properties.get("id", item.get("id", f"F{i + 1}")), f"{where}.properties.id")
        if fid in ids:
            raise ProblemError(f"{where}.properties.id: {fid!r} names two features")
        ids.add(fid)
        name = _text(properties.get("name", ""), f"{where}.properties.name")
        sigma = properties.get("sigma_px")
        sigma = None if sigma is None else _number(sigma, f"{where}.properties.sigma_px", positive=True)
        kind, uv = _vertices(item["geometry"], f"{where}.geometry")
        total += len(uv)
        if total > MAX_VERTICES:
            raise ProblemError(f"{source}: more than {MAX_VERTICES} vertices: split the file")
        if axes == "column-row":
            uv = np.column_stack([uv[:, 0], size[1] - uv[:, 1]])
        uv.flags.writeable = False
        features.append(ImageFeature(fid, name, kind, uv, sigma))
    return ImageFeatures(str(source), tuple(features), size)


def check_frame(features, size):
    """ProblemError when a vertex lies outside the photo's frame (W, H) [px] — image coordinates that no click on
    the photo gives (lon/lat by mistake, another image's pixels); nothing when the size is unknown (None)."""
    if size is None:
        return
    width, height = size
    for feature in features.features:
        outside = np.flatnonzero((feature.uv[:, 0] < 0) | (feature.uv[:, 0] > width) | (feature.uv[:, 1] < 0)
                                 | (feature.uv[:, 1] > height))
        if outside.size:
            u, v = feature.uv[outside[0]]
            raise ProblemError(f"{features.source}: feature {feature.id}: vertex {outside[0]} at u {u:g}, v {v:g} is "
                               f"outside the photo's {width:g} × {height:g} px (positions are the photo's image "
                               f"coordinates u, v — not lon/lat)")


def read_image_features(path):
    """:func:`parse_image_features` of a file (a regular file, UTF-8)."""
    path = regular_file(path, "features file (GeoJSON)")
    try:
        text = path.read_text(encoding="utf-8-sig")
    except UnicodeDecodeError:
        raise ProblemError(f"{path}: not UTF-8 text") from None
    except OSError as exc:
        raise ProblemError(f"{path}: cannot read ({exc.strerror})") from None
    return parse_image_features(text, path)
