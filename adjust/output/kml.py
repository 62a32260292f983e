"""GIS export for Google Earth: the solution as KML 2.2 (OGC 07-147r2).

The same features as the GeoJSON (:func:`adjust.output.geojson.features`): the station
as a Point, its ellipses as Polygons (outer boundary counter-clockwise, as KML
asks), the rays as LineStrings and the landmarks as Points; the properties go
into each Placemark's ExtendedData.  Positions are ``lon,lat`` (WGS 84).
"""

from __future__ import annotations

import json
from xml.sax.saxutils import escape, quoteattr

from adjust.output.geojson import features

__all__ = ["to_kml", "write_kml"]

#: line and polygon styles: grey-scale-safe (width and dash differ, not only the colour); KML colours are aabbggrr
_STYLES = {"station": '<IconStyle><scale>1.2</scale></IconStyle>',
           "landmark": '<IconStyle><scale>0.9</scale></IconStyle>',
           "ray": '<LineStyle><color>ff404040</color><width>1.5</width></LineStyle>',
           "ellipse": '<LineStyle><color>ff0000c0</color><width>2.5</width></LineStyle>'
                      '<PolyStyle><color>400000c0</color></PolyStyle>'}


def _coordinates(positions):
    return " ".join(f"{lon!r},{lat!r},0" for lon, lat in positions)


def _geometry(kind, positions):
    if kind == "Point":
        return f"<Point><coordinates>{_coordinates([positions])}</coordinates></Point>"
    if kind == "LineString":
        return f"<LineString><tessellate>1</tessellate><coordinates>{_coordinates(positions)}</coordinates></LineString>"
    ring = positions[0]
    return (f"<Polygon><outerBoundaryIs><LinearRing><coordinates>{_coordinates(ring)}</coordinates>"
            "</LinearRing></outerBoundaryIs></Polygon>")


def _name(properties):
    kind = properties["kind"]
    if kind == "ray":
        return f"{properties['photo']}: {properties['station']} → {properties['landmark']}"
    if kind == "ellipse":
        return f"{properties['station']} {properties['level']} ellipse ({properties['covariance']})"
    return properties["id"]


def to_kml(solution):
    """The KML document (text) of the solution."""
    placemarks = []
    for kind, positions, properties in features(solution, "the KML export"):
        data = "".join(f"<Data name={quoteattr(key)}><value>{escape(value if isinstance(value, str) else json.dumps(value, ensure_ascii=False))}"
                       f"</value></Data>" for key, value in properties.items())
        placemarks.append(f"<Placemark><name>{escape(_name(properties))}</name>"
                          f"<styleUrl>#{properties['kind']}</styleUrl>"
                          f"<ExtendedData>{data}</ExtendedData>{_geometry(kind, positions)}</Placemark>")
    styles = "".join(f'<Style id="{kind}">{style}</Style>' for kind, style in _STYLES.items())
    title = escape(solution.title or solution.problem.source)
    return ('<?xml version="1.0" encoding="UTF-8"?>\n<kml xmlns="http://www.opengis.net/kml/2.2"><Document>'
            f"<name>{title}</name>{styles}\n" + "\n".join(placemarks) + "\n</Document></kml>\n")


def write_kml(path, solution):
    """Write :func:`to_kml` atomically."""
    from adjust.output.files import write_atomic
    write_atomic(path, to_kml(solution))
