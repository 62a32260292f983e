"""GIS export: the solution as GeoJSON (RFC 7946), for QGIS, GeoPackage, Shapefile and web maps.

A FeatureCollection in WGS 84 lon/lat (RFC 7946 §4: no ``crs`` member, positions
[lon, lat]) named ``adjust`` (the layer name OGR gives it; the problem's title is
the foreign member ``title``).  Every feature has a ``kind`` and the flat,
numeric-where-possible properties of :data:`FIELDS` (one list per kind, the same
keys on every feature of a kind, null where a value does not exist):

* ``station`` — a Point: name, position in the problem's CRS, σ, the 1σ and the
  confidence ellipse's semi-axes and the bearing of the major axis;
* ``ellipse_1sigma``, ``ellipse_95`` (``ellipse_99`` for ``confidence = 0.99``, …) —
  Polygons of the standard and the confidence ellipse, a priori and — when r > 0 —
  a posteriori (``covariance``); rings closed, exterior counter-clockwise (§3.1.6);
* ``view`` — a LineString per photo along its optical axis (bearing of view, its σ),
  as long as its farthest landmark;
* ``ray`` — a LineString station → landmark per photo (bearing, distance, image residual);
* ``landmark`` — a Point with its name, status, σ and map residual (adjusted − given,
  m east/north in the local plane);
* ``exif_gps`` — a photo's EXIF GPS position, its σ, and whether it agrees with the solution (the answer's
  GPS check); ``exif_direction`` — the direction its GPSImgDirection gives, a LineString from the GPS.

Positions in the CRS, σ and residuals are east/north components in the problem's
plane (the local conformal projection, :mod:`adjust.problem.crs`), the σ a priori;
names are null where the file gives none.

Bearings are geodetic azimuths, degrees clockwise from true north (pyproj.Geod on
WGS 84); numbers are rounded by :func:`adjust.output.files.rounded` (the rule is in
docs/conventions.md).  GeoPackage takes the file as it is (one layer of mixed
geometry); a Shapefile holds one geometry type with field names of ≤ 10 characters:
:func:`shapefile_sql` is the ``ogr2ogr -sql`` that selects one kind under the short
names of :data:`SHAPEFILE_NAMES`.

Only a georeferenced problem (``crs`` or ``lonlat``, :mod:`adjust.problem.crs`) can be
placed on the Earth; a plane problem raises :class:`~adjust.errors.ProblemError`.
"""

from __future__ import annotations

import json
import math

import numpy as np

from adjust.errors import ProblemError
from adjust.models.geometry import axis_bearing, compass_bearing
from adjust.output.files import ANGLE_DECIMALS, DEGREE_DECIMALS, LENGTH_DECIMALS, rounded

__all__ = ["features", "to_geojson", "geojson_text", "write_geojson", "ellipse_ring", "require_georeference", "FIELDS",
           "SHAPEFILE_NAMES", "LAYER", "shapefile_sql", "ellipse_kind", "RING_VERTICES", "ONE_SIGMA", "lonlat_positions",
           "azimuth_deg", "feature_collection", "schema_feature"]

#: vertices of an ellipse ring (the closing vertex repeats the first)
RING_VERTICES = 72
#: the FeatureCollection's name: the layer name OGR (QGIS, ogr2ogr) gives the file
LAYER = "adjust"
#: probability that a 2-D normal point lies in its standard (1σ) ellipse: 1 − e^(−1/2)
ONE_SIGMA = 1.0 - math.exp(-0.5)

_ELLIPSE = ("kind", "station", "covariance", "probability", "semi_major_m", "semi_minor_m", "bearing_deg")
#: the properties of each kind, in order (every ellipse kind has those of ``"ellipse"``)
FIELDS = {
    "station": ("kind", "id", "name", "crs", "x_crs", "y_crs", "sigma_x_m", "sigma_y_m", "semi_major_m",
                "semi_minor_m", "bearing_deg", "confidence", "semi_major_conf_m", "semi_minor_conf_m",
                "z_m", "sigma_z_m", "shift_bound_m"),
    "ellipse": _ELLIPSE,
    "view": ("kind", "photo", "name", "station", "camera", "bearing_deg", "sigma_bearing_deg", "length_m"),
    "ray": ("kind", "photo", "station", "landmark", "name", "bearing_deg", "distance_m", "image_residual",
            "image_residual_v"),
    "landmark": ("kind", "id", "name", "status", "sigma_x_m", "sigma_y_m", "map_residual_x_m",
                 "map_residual_y_m"),
    "exif_gps": ("kind", "photo", "station", "sigma_m", "sigma_source", "direction_deg", "direction_ref",
                 "distance_m", "consistent"),
    "exif_direction": ("kind", "photo", "station", "direction_deg", "direction_ref", "length_m"),
}
#: Shapefile (dBASE) field names, ≤ 10 characters, of the properties longer than that
SHAPEFILE_NAMES = {"semi_major_m": "smajor_m", "semi_minor_m": "sminor_m", "bearing_deg": "bearing",
                   "confidence": "conf", "semi_major_conf_m": "cmajor_m", "semi_minor_conf_m": "cminor_m",
                   "shift_bound_m": "shift_m", "probability": "prob", "sigma_bearing_deg": "s_bearing",
                   "image_residual": "img_res_u", "image_residual_v": "img_res_v",
                   "map_residual_x_m": "map_res_x", "map_residual_y_m": "map_res_y", "direction_deg": "dir_deg",
                   "direction_ref": "dir_ref", "sigma_source": "sigma_src"}


def ellipse_kind(probability):
    """``"ellipse_1sigma"`` for the standard ellipse (None), ``"ellipse_95"`` for p = 0.95, and so on."""
    return "ellipse_1sigma" if probability is None else f"ellipse_{100 * probability:g}"


def _schema(kind):
    return FIELDS["ellipse" if kind.startswith("ellipse_") else kind]


def shapefile_sql(collection, kind):
    """The OGR SQL selecting the features of one ``kind`` of a FeatureCollection with Shapefile field names.

    For ``ogr2ogr -f "ESRI Shapefile" OUT.shp IN.geojson -sql "…"``: a Shapefile holds one geometry
    type, and dBASE field names are at most 10 characters long (:data:`SHAPEFILE_NAMES`).  The columns
    are the properties the collection's features of that kind have (:func:`to_geojson` leaves out a
    field that is null on all of them); ValueError if it has none of that kind.
    """
    first = next((f for f in collection["features"] if f["properties"]["kind"] == kind), None)
    if first is None:
        raise ValueError(f"the collection has no feature of kind {kind!r}")
    columns = ", ".join(f"{name} AS {SHAPEFILE_NAMES[name]}" if name in SHAPEFILE_NAMES else name
                        for name in first["properties"])
    return f"SELECT {columns} FROM {collection['name']} WHERE kind = '{kind}'"


def ellipse_ring(centre, ellipse, vertices=RING_VERTICES):
    """Closed counter-clockwise ring (vertices + 1, 2) of an ellipse dict (``semi_major``, ``semi_minor``, ``angle_deg``)."""
    t = np.linspace(0.0, 2 * np.pi, vertices, endpoint=False)
    a, b, angle = ellipse["semi_major"], ellipse["semi_minor"], np.radians(ellipse["angle_deg"])
    local = np.column_stack([a * np.cos(t), b * np.sin(t)])
    rotation = np.array([[np.cos(angle), -np.sin(angle)], [np.sin(angle), np.cos(angle)]])
    ring = np.asarray(centre, dtype=float) + local @ rotation.T
    return np.vstack([ring, ring[:1]])


def require_georeference(problem, what="the GIS export"):
    """The problem's :class:`~adjust.problem.crs.Georeference`; ProblemError naming the fields to give if it has none."""
    if problem.georeference is None:
        raise ProblemError(f"{problem.source}: {what} needs geographic coordinates: give the problem "
                           "a field 'crs' (e.g. crs = \"EPSG:25831\") or its landmarks 'lonlat = [lon, lat]'")
    return problem.georeference


def lonlat_positions(georeference, xy):
    """Plane points (n, 2) → [[lon, lat], …] rounded to :data:`~adjust.output.files.DEGREE_DECIMALS`."""
    return rounded(georeference.lonlat(xy), DEGREE_DECIMALS)


def azimuth_deg(georeference, start, end, axis=False):
    """Azimuth [deg, clockwise from true north] of the direction from plane point ``start`` to ``end``.

    The grid bearing plus the meridian convergence at ``start``
    (:func:`adjust.models.geometry.compass_bearing`, the one rule of every report); [0, 360), an
    ``axis`` (no sense of direction) in [0, 180).
    """
    (dx, dy) = np.asarray(end, dtype=float) - np.asarray(start, dtype=float)
    convergence = georeference.convergence_deg(start)
    azimuth = (axis_bearing(math.degrees(math.atan2(dy, dx)), convergence) if axis
               else compass_bearing(math.atan2(dy, dx), convergence))
    return rounded(azimuth, ANGLE_DECIMALS) % (180.0 if axis else 360.0)


def _along(xy, angle_deg, length=1.0):
    """The plane point ``length`` m from ``xy`` in the direction ``angle_deg`` (ccw from +x)."""
    angle = math.radians(angle_deg)
    return np.asarray(xy, dtype=float) + length * np.array([math.cos(angle), math.sin(angle)])


def _feature(kind, geometry, positions, **values):
    """``(geometry, positions, properties)`` with the properties of ``kind`` in :data:`FIELDS` order."""
    return schema_feature(_schema(kind), kind, geometry, positions, **values)


def schema_feature(schema, kind, geometry, positions, /, **values):
    """``(geometry, positions, properties)`` with exactly the properties of ``schema`` (its order), ``kind`` first."""
    if set(values) | {"kind"} != set(schema):           # a programming error, not an input one
        raise AssertionError(f"{kind}: properties {sorted(values)} are not {schema}")
    return geometry, positions, {name: kind if name == "kind" else values[name] for name in schema}


def _metres(value):
    return rounded(value, LENGTH_DECIMALS)


def _ellipse_values(georeference, xy, ellipse):
    return {"semi_major_m": _metres(ellipse["semi_major"]), "semi_minor_m": _metres(ellipse["semi_minor"]),
            "bearing_deg": azimuth_deg(georeference, xy, _along(xy, ellipse["angle_deg"]), axis=True)}


def _stations(solution, georeference, report):
    out = []
    geographic = georeference.crs == "EPSG:4326"
    for sid, estimate in solution.stations.items():
        where = report[sid]
        ellipse, conf = estimate.ellipse, estimate.ellipse_confidence
        x_crs, y_crs = (rounded(v, DEGREE_DECIMALS if geographic else LENGTH_DECIMALS) for v in where["xy_crs"])
        out.append(_feature(
            "station", "Point", lonlat_positions(georeference, estimate.xy)[0], id=sid,
            name=getattr(solution.problem.stations.get(sid), "name", "") or None, crs=georeference.crs,
            x_crs=x_crs, y_crs=y_crs, sigma_x_m=_metres(estimate.sigma[0]), sigma_y_m=_metres(estimate.sigma[1]),
            **_ellipse_values(georeference, estimate.xy, ellipse), confidence=estimate.confidence,
            semi_major_conf_m=_metres(conf["semi_major"]), semi_minor_conf_m=_metres(conf["semi_minor"]),
            z_m=_metres(estimate.z), sigma_z_m=_metres(estimate.sigma_z),
            shift_bound_m=_metres(where["projection_shift_bound_m"])))
        rings = [(None, "a priori", ellipse), (estimate.confidence, "a priori", conf)]
        if estimate.covariance_posterior is not None:
            rings += [(None, "a posteriori", estimate.ellipse_posterior),
                      (estimate.confidence, "a posteriori", estimate.ellipse_confidence_posterior)]
        for probability, scale, e in rings:
            out.append(_feature(ellipse_kind(probability), "Polygon",
                                [lonlat_positions(georeference, ellipse_ring(estimate.xy, e))], station=sid,
                                covariance=scale, probability=rounded(ONE_SIGMA if probability is None
                                                                      else probability, ANGLE_DECIMALS),
                                **_ellipse_values(georeference, estimate.xy, e)))
    return out


def _views(solution, georeference):
    """The optical axis of each photo whose model estimates one (κ, or a frame photo's heading)."""
    out = []
    for photo in solution.problem.photos:
        camera = solution.cameras.get(photo.id)
        if camera is None or camera.kappa is None:
            continue
        station = solution.stations[photo.station].xy
        length = max(np.linalg.norm(solution.landmark_estimates[k].xy - station) for k in photo.landmarks)
        end = _along(station, math.degrees(camera.kappa), length)
        axis = camera.parameters.get("kappa", camera.parameters.get("heading"))
        out.append(_feature("view", "LineString", lonlat_positions(georeference, np.vstack([station, end])),
                            photo=photo.id, name=photo.name or None, station=photo.station, camera=camera.kind,
                            bearing_deg=azimuth_deg(georeference, station, end),
                            sigma_bearing_deg=rounded(None if axis.sigma is None else math.degrees(axis.sigma),
                                                      ANGLE_DECIMALS),
                            length_m=_metres(length)))
    return out


def _rays(solution, georeference):
    residuals = {}
    for row in solution.observations:
        if row.kind == "image_coordinate":
            residuals[(row.photo, row.landmark, row.axis or "u")] = row.residual
    out = []
    for photo in solution.problem.photos:
        station = solution.stations[photo.station].xy
        for lid in photo.landmarks:
            point = np.asarray(solution.landmark_estimates[lid].xy, dtype=float)
            out.append(_feature("ray", "LineString", lonlat_positions(georeference, np.vstack([station, point])),
                                photo=photo.id, station=photo.station, landmark=lid,
                                name=solution.problem.landmarks[lid].name or None,
                                bearing_deg=azimuth_deg(georeference, station, point),
                                distance_m=_metres(np.linalg.norm(point - station)),
                                image_residual=_metres(residuals.get((photo.id, lid, "u"))),
                                image_residual_v=_metres(residuals.get((photo.id, lid, "v")))))
    return out


def _landmarks(solution, georeference):
    out = []
    for lid, entry in solution.landmark_estimates.items():
        residual = np.asarray(entry.xy) - np.asarray(entry.given)
        sigma = np.sqrt(np.diag(np.asarray(entry.covariance, dtype=float)))
        out.append(_feature("landmark", "Point", lonlat_positions(georeference, entry.xy)[0], id=lid,
                            name=solution.problem.landmarks[lid].name or None, status=entry.status,
                            sigma_x_m=_metres(sigma[0]), sigma_y_m=_metres(sigma[1]),
                            map_residual_x_m=_metres(residual[0]), map_residual_y_m=_metres(residual[1])))
    return out


def _exif(solution, georeference):
    """Each photo's EXIF GPS (a Point, with its σ and the check against the solution) and the direction its
    GPSImgDirection gives (a LineString from the GPS as long as the photo's farthest landmark; ``T`` true
    north, ``M`` magnetic, drawn as given)."""
    out = []
    checks = solution.gps_checks
    for photo in solution.problem.photos:
        info = None if photo.exif is None else photo.exif.info
        if info is None or not info.has_gps:
            continue
        check = checks.get(photo.station, {})
        mine = check.get("photo") == photo.id
        direction = info.image_direction_deg
        gps = georeference.from_wgs84([[info.lon, info.lat]])[0]
        out.append(_feature("exif_gps", "Point", rounded([info.lon, info.lat], DEGREE_DECIMALS), photo=photo.id,
                            station=photo.station, sigma_m=_metres(photo.exif.gps_sigma_m),
                            sigma_source=photo.exif.gps_sigma_source, direction_deg=rounded(direction, ANGLE_DECIMALS),
                            direction_ref=info.image_direction_ref,
                            distance_m=_metres(check.get("distance_m")) if mine else None,
                            consistent=check.get("consistent") if mine else None))
        if direction is not None:
            length = max(np.linalg.norm(solution.landmark_estimates[k].xy - gps) for k in photo.landmarks)
            angle = math.radians(90.0 - direction - georeference.convergence_deg(gps))     # bearing → ccw from +x
            end = gps + length * np.array([math.cos(angle), math.sin(angle)])
            out.append(_feature("exif_direction", "LineString", lonlat_positions(georeference, np.vstack([gps, end])),
                                photo=photo.id, station=photo.station, direction_deg=rounded(direction, ANGLE_DECIMALS),
                                direction_ref=info.image_direction_ref, length_m=_metres(length)))
    return out


def features(solution, what="the GIS export", frame=None):
    """The features of the export as ``(geometry type, positions, properties)`` with lon/lat positions.

    Shared by GeoJSON and KML, in the order stations and their ellipses, views, rays, landmarks.
    Polygons are one closed counter-clockwise ring.  ``frame`` replaces the problem's georeference (its
    ``lonlat``, ``convergence_deg`` and ``crs``; the stations then in its plane x, y): ``adjust serve`` passes
    one that keeps plane x, y, to draw a plane problem on a map in ``L.CRS.Simple``.
    """
    georeference = require_georeference(solution.problem, what) if frame is None else frame
    report = (solution.georeference["stations"] if frame is None else
              {sid: {"xy_crs": np.asarray(s.xy, dtype=float).tolist(), "projection_shift_bound_m": None}
               for sid, s in solution.stations.items()})
    return (_stations(solution, georeference, report) + _views(solution, georeference)
            + _rays(solution, georeference) + _landmarks(solution, georeference)
            + (_exif(solution, georeference) if frame is None else []))


def to_geojson(solution, frame=None):
    """The FeatureCollection (a dict) of the solution (module docstring); ``frame`` as in :func:`features`.

    A field null on every feature of its kind (the heights of a problem without frame photos, say) is
    left out of them: OGR would give such a column no type but String.
    """
    found = features(solution, "the GeoJSON export", frame)
    return feature_collection(found, title=solution.title or solution.problem.source, source=solution.problem.source,
                              source_sha256=solution.problem.source_sha256 or None, made_by=solution.made_by)


def feature_collection(found, **members):
    """A FeatureCollection named :data:`LAYER` of ``(geometry type, positions, properties)`` features, with the
    foreign ``members``; a field null on every feature of its kind is left out of them (OGR would give such a
    column no type but String)."""
    present = {}
    for _, _, properties in found:
        keep = present.setdefault(properties["kind"], set())
        keep.update(name for name, value in properties.items() if value is not None)
    collection = [{"type": "Feature", "geometry": {"type": kind, "coordinates": positions},
                   "properties": {name: value for name, value in properties.items()
                                  if name in present[properties["kind"]]}}
                  for kind, positions, properties in found]
    return {"type": "FeatureCollection", "name": LAYER, **members, "features": collection}


def geojson_text(solution):
    """The text of :func:`to_geojson` as a file holds it (UTF-8, NaN refused)."""
    return json.dumps(to_geojson(solution), ensure_ascii=False, allow_nan=False) + "\n"


def write_geojson(path, solution):
    """Write :func:`geojson_text` atomically."""
    from adjust.output.files import write_atomic
    write_atomic(path, geojson_text(solution))
