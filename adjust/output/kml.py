"""GIS export for Google Earth: the solution as KML 2.2 (OGC 07-147r2), valid against its schema.

The features of the GeoJSON (:func:`adjust.output.geojson.features`) in one Folder
per group — stations, ellipses, views, rays, landmarks — so that each can be
switched on and off; the station as a Point, its ellipses as Polygons (outer
boundary counter-clockwise, as KML asks), the views and rays as LineStrings and
the landmarks as Points.  Each Placemark has a description with its key figures
(position, σ, the 1σ and confidence semi-axes, bearings; a station lists the
bearing of view of each of its photos) and its properties in ExtendedData.
Positions are ``lon,lat`` (WGS 84), elements in the order the schema
(ogckml22.xsd) prescribes.
"""

from __future__ import annotations

import html
from xml.sax.saxutils import escape, quoteattr

from adjust.about import made_by_text
from adjust.output.geojson import features
from adjust.problem.text import xml_safe

__all__ = ["to_kml", "write_kml", "kml_document", "schemas", "FOLDERS", "MONOPLOT_FOLDERS", "SCHEMA_PREFIX"]

def _xml(text):
    """Text for an XML element: escaped, and the characters XML 1.0 cannot hold replaced (a file name may
    hold them; no problem text may: :mod:`adjust.problem.text`)."""
    return escape(xml_safe(text))


#: the Folders, in order: (title, group); the group is the kind, "ellipse" for every ellipse_* kind
FOLDERS = (("Stations", "station"), ("Ellipses", "ellipse"), ("Views", "view"), ("Rays", "ray"),
           ("Landmarks", "landmark"), ("EXIF GPS", "exif_gps"), ("EXIF direction", "exif_direction"))
#: the ids of the Schemas (one per group of features: ``#schema-station``, …)
SCHEMA_PREFIX = "schema-"
#: the Folders of a monoplot (:mod:`adjust.output.monoplot`)
MONOPLOT_FOLDERS = (("Features", "feature"), ("Vertices", "vertex"), ("Ellipses", "vertex_ellipse"),
                    ("Footprint", "footprint"))

#: line and polygon styles: grey-scale-safe (width and dash differ, not only the colour); KML colours are aabbggrr
_STYLES = {"station": '<IconStyle><scale>1.2</scale></IconStyle>',
           "landmark": '<IconStyle><scale>0.9</scale></IconStyle>',
           "view": '<LineStyle><color>ff00a0ff</color><width>3</width></LineStyle>',
           "ray": '<LineStyle><color>ff404040</color><width>1.5</width></LineStyle>',
           "ellipse": '<LineStyle><color>ff0000c0</color><width>2.5</width></LineStyle>'
                      '<PolyStyle><color>400000c0</color></PolyStyle>',
           "exif_gps": '<IconStyle><scale>1.0</scale></IconStyle>',
           "exif_direction": '<LineStyle><color>ff2080ff</color><width>2</width></LineStyle>',
           "feature": '<LineStyle><color>ff00d0ff</color><width>3</width></LineStyle>'
                      '<PolyStyle><color>3000d0ff</color></PolyStyle>',
           "vertex": '<IconStyle><scale>0.6</scale></IconStyle>',
           "vertex_ellipse": '<LineStyle><color>ff0000c0</color><width>1.5</width></LineStyle>'
                             '<PolyStyle><color>300000c0</color></PolyStyle>',
           "footprint": '<LineStyle><color>ffc08000</color><width>2</width></LineStyle>'
                        '<PolyStyle><color>20c08000</color></PolyStyle>'}

#: how a description shows each property: label and unit (properties not listed are left to ExtendedData;
#: ``{level}`` is the confidence, ``{bearing}`` what the bearing is of)
_LABELS = {"name": ("name", ""), "sigma_x_m": ("σx", "m"),
           "sigma_y_m": ("σy", "m"), "semi_major_m": ("semi-axis a", "m"),
           "semi_minor_m": ("semi-axis b", "m"), "bearing_deg": ("{bearing}", "°"),
           "semi_major_conf_m": ("{level} semi-axis a", "m"), "semi_minor_conf_m": ("{level} semi-axis b", "m"),
           "z_m": ("height z", "m"), "sigma_z_m": ("σz", "m"), "shift_bound_m": ("plane moves it by ≤", "m"),
           "covariance": ("covariance", ""), "probability": ("probability", ""), "camera": ("camera", ""),
           "sigma_bearing_deg": ("σ of the bearing", "°"), "length_m": ("length", "m"),
           "distance_m": ("distance", "m"), "image_residual": ("image residual v (u)", ""),
           "image_residual_v": ("image residual v (v)", ""), "status": ("status", ""),
           "map_residual_x_m": ("map residual east", "m"), "map_residual_y_m": ("map residual north", "m"),
           "sigma_length_m": ("σ of the length", "m"), "area_m2": ("area", "m²"), "sigma_area_m2": ("σ of the area", "m²"),
           "range_m": ("distance from the camera", "m"), "grazing_deg": ("ray to the terrain", "°"),
           "note": ("note", ""), "sigma_m": ("σ", "m"), "direction_deg": ("direction", "°"),
           "direction_ref": ("north of the direction (T true, M magnetic)", ""),
           "consistent": ("agrees with the solution", "")}


def _group(kind):
    return "ellipse" if kind.startswith("ellipse_") else kind


def _coordinates(positions):
    return " ".join(f"{lon!r},{lat!r},0" for lon, lat in positions)


def _geometry(kind, positions):
    if kind == "Point":
        return f"<Point><coordinates>{_coordinates([positions])}</coordinates></Point>"
    if kind == "MultiPoint":
        return "<MultiGeometry>" + "".join(_geometry("Point", p) for p in positions) + "</MultiGeometry>"
    if kind == "LineString":
        return f"<LineString><tessellate>1</tessellate><coordinates>{_coordinates(positions)}</coordinates></LineString>"
    ring = positions[0]
    return (f"<Polygon><outerBoundaryIs><LinearRing><coordinates>{_coordinates(ring)}</coordinates>"
            "</LinearRing></outerBoundaryIs></Polygon>")


def _name(properties):
    kind = properties["kind"]
    if kind in ("vertex", "vertex_ellipse"):
        return f"{properties['feature']}[{properties['index']}]" + (" ellipse" if kind == "vertex_ellipse" else "")
    if kind == "footprint":
        return f"{properties['photo']}: footprint"
    if kind == "exif_gps":
        return f"{properties['photo']}: EXIF GPS"
    if kind == "exif_direction":
        return f"{properties['photo']}: EXIF direction {properties['direction_deg']}° ({properties['direction_ref']})"
    if kind == "ray":
        return f"{properties['photo']}: {properties['station']} → {properties['landmark']}"
    if kind == "view":
        return f"{properties['photo']}: view from {properties['station']}"
    if kind.startswith("ellipse_"):
        level = "1σ" if kind == "ellipse_1sigma" else f"{properties['probability']:.0%}"
        return f"{properties['station']} {level} ellipse ({properties['covariance']})"
    return properties["id"] if not properties.get("name") else f"{properties['id']}: {properties['name']}"


def _description(properties, position, extra=()):
    """The description (HTML, as Google Earth shows it) of a Placemark: its key figures, one per row."""
    kind = properties["kind"]
    rows = []
    if kind in ("station", "landmark", "vertex", "exif_gps"):
        rows.append(("lon, lat (WGS 84)", f"{position[0]!r}°, {position[1]!r}°"))
        if kind == "station" and properties["crs"] != "EPSG:4326":
            rows.append((f"in {properties['crs']}", f"{properties['x_crs']!r}, {properties['y_crs']!r}"))
    level = f"{properties.get('confidence') or 0:.0%}"
    bearing = {"view": "bearing of view", "ray": "bearing"}.get(kind, "bearing of the major axis")
    for key, value in properties.items():
        if key in _LABELS and value is not None:
            label, unit = _LABELS[key]
            rows.append((label.format(level=level, bearing=bearing), f"{value} {unit}".strip()))
    rows.extend(extra)
    cells = "".join(f"<tr><td>{html.escape(label)}</td><td>{html.escape(str(value))}</td></tr>" for label, value in rows)
    return f"<table>{cells}</table>"


def _value(value):
    """A property's text in SimpleData: booleans as xsd:boolean, numbers as Python writes them."""
    return ("true" if value else "false") if isinstance(value, bool) else str(value)


def _placemark(geometry, positions, properties, extra=()):
    data = "".join(f"<SimpleData name={quoteattr(key)}>{_xml(_value(value))}</SimpleData>"
                   for key, value in properties.items() if value is not None)
    point = positions if geometry == "Point" else None
    return (f"<Placemark><name>{_xml(_name(properties))}</name>"
            f"<description>{_xml(_description(properties, point, extra))}</description>"
            f"<styleUrl>#{_group(properties['kind'])}</styleUrl>"
            f"<ExtendedData><SchemaData schemaUrl=\"#{SCHEMA_PREFIX}{_group(properties['kind'])}\">{data}</SchemaData>"
            f"</ExtendedData>{_geometry(geometry, positions)}</Placemark>")


def _type(values):
    """The KML SimpleField type of a property's values (null ones left out): bool, int, double or string."""
    present = [v for v in values if v is not None]
    if present and all(isinstance(v, bool) for v in present):
        return "bool"
    if present and all(isinstance(v, int) and not isinstance(v, bool) for v in present):
        return "int"
    if present and all(isinstance(v, (int, float)) and not isinstance(v, bool) for v in present):
        return "double"
    return "string"


def schemas(found):
    """The ``<Schema>`` of each group of features: its properties as typed SimpleFields, so that a GIS reads a
    number as a number (the types of the values the features hold)."""
    fields = {}
    for _, _, properties in found:
        group = fields.setdefault(_group(properties["kind"]), {})
        for key, value in properties.items():
            group.setdefault(key, []).append(value)
    return "".join(f'<Schema name="{group}" id="{SCHEMA_PREFIX}{group}">'
                   + "".join(f'<SimpleField type="{_type(values)}" name={quoteattr(key)}/>' for key, values in keys.items())
                   + "</Schema>" for group, keys in fields.items())


def to_kml(solution):
    """The KML document (text) of the solution: one Folder per group of :data:`FOLDERS`."""
    found = features(solution, "the KML export")
    views = {}
    for _, _, properties in found:
        if properties["kind"] == "view":
            views.setdefault(properties["station"], []).append(
                (f"bearing of view, {properties['photo']}", f"{properties['bearing_deg']} °"
                 + ("" if properties["sigma_bearing_deg"] is None else f" ± {properties['sigma_bearing_deg']} °")))
    made = solution.made_by
    record = {"source": solution.problem.source, "source_sha256": solution.problem.source_sha256,
              **{f"made_by_{key}": made[key] for key in ("program", "date", "backend", "linear_solver")}}
    return kml_document(found, FOLDERS, solution.title or solution.problem.source,
                        f"made by {made_by_text(made, solution.problem.source_sha256)}", record,
                        lambda p: views.get(p["id"], ()) if p["kind"] == "station" else ())


def kml_document(found, folders, title, description, record, extra=lambda properties: ()):
    """A KML document of ``(geometry type, positions, properties)`` features: one Folder per ``(title, group)``
    of ``folders`` holding the features of that group, the document's ``title`` and ``description``, and
    ``record`` (the source and made-by fields) in its ExtendedData; ``extra(properties)``: more rows of a
    Placemark's description."""
    parts = []
    for name, group in folders:
        placemarks = [_placemark(geometry, positions, properties, extra(properties))
                      for geometry, positions, properties in found if _group(properties["kind"]) == group]
        if placemarks:
            parts.append(f"<Folder><name>{name}</name>\n" + "\n".join(placemarks) + "\n</Folder>")
    styles = "".join(f'<Style id="{kind}">{style}</Style>' for kind, style in _STYLES.items())
    data = "".join(f'<Data name="{key}"><value>{_xml(str(value))}</value></Data>'
                   for key, value in record.items() if value)
    return ('<?xml version="1.0" encoding="UTF-8"?>\n<kml xmlns="http://www.opengis.net/kml/2.2"><Document>'
            f"<name>{_xml(title)}</name><description>{_xml(description)}</description>{styles}"
            f"<ExtendedData>{data}</ExtendedData>{schemas(found)}\n" + "\n".join(parts) + "\n</Document></kml>\n")


def write_kml(path, solution):
    """Write :func:`to_kml` atomically."""
    from adjust.output.files import write_atomic
    write_atomic(path, to_kml(solution))
