"""A monoplot for people and GIS: the text report, GeoJSON (RFC 7946) and KML of features placed on the terrain.

Rendered from a :class:`adjust.location.monoplot.Monoplot` by its public attributes (this layer imports no
result class).  The GeoJSON is one FeatureCollection in WGS 84 lon/lat, as the solution's
(:mod:`adjust.output.geojson`: rounding, bearings from true north, closed counter-clockwise rings), with the
kinds of :data:`FIELDS`:

* ``feature`` — each drawn feature on the ground (Point, MultiPoint, LineString, Polygon), its horizontal
  length and area with their σ (the vertices' joint covariance, the pose shared);
* ``vertex`` — a Point per vertex: its image point, CRS position, height and σ, the stated ellipse's
  semi-axes and the bearing of its major axis, its distance from the camera, the angle of its ray to the
  terrain and its status (``ground``, ``not first order``: the ellipse promises nothing, ``no ground``);
* ``vertex_ellipse`` — the stated ellipse of each vertex with ground, as a Polygon;
* ``footprint`` — the ground the photo shows (a Polygon), when the image's size is known.
"""

from __future__ import annotations

import json

import numpy as np

from adjust.about import made_by_text
from adjust.models.geometry import ring_area
from adjust.output.files import ANGLE_DECIMALS, DEGREE_DECIMALS, LENGTH_DECIMALS, json_text, rounded, write_atomic
from adjust.output.geojson import (azimuth_deg, ellipse_ring, feature_collection, lonlat_positions, schema_feature)
from adjust.output.kml import MONOPLOT_FOLDERS, kml_document
from adjust.problem.text import visible

__all__ = ["FIELDS", "monoplot_features", "monoplot_geojson", "monoplot_kml", "monoplot_text", "write_monoplot", "WRITERS",
           "plot_monoplot"]

#: the properties of each kind, in order
FIELDS = {
    "feature": ("kind", "id", "name", "photo", "geometry", "vertices", "length_m", "sigma_length_m", "area_m2",
                "sigma_area_m2", "confidence"),
    "vertex": ("kind", "feature", "index", "u", "v", "crs", "x_crs", "y_crs", "z_m", "sigma_z_m", "semi_major_m",
               "semi_minor_m", "bearing_deg", "confidence", "range_m", "grazing_deg", "status", "note"),
    "vertex_ellipse": ("kind", "feature", "index", "probability", "semi_major_m", "semi_minor_m", "bearing_deg",
                       "status"),
    "footprint": ("kind", "photo", "area_m2", "columns", "empty_columns"),
}


def _metres(value):
    return rounded(value, LENGTH_DECIMALS)


def _crs_position(monoplot, xy):
    georeference = monoplot.georeference
    geographic = georeference.crs == "EPSG:4326"
    x, y = georeference.from_plane(xy)[0]
    decimals = DEGREE_DECIMALS if geographic else LENGTH_DECIMALS
    return georeference.crs, rounded(x, decimals), rounded(y, decimals)


def _ellipse_values(monoplot, vertex, ellipse):
    axis = np.radians(ellipse["angle_deg"])
    end = vertex.xy + np.array([np.cos(axis), np.sin(axis)])
    return {"semi_major_m": _metres(ellipse["semi_major"]), "semi_minor_m": _metres(ellipse["semi_minor"]),
            "bearing_deg": azimuth_deg(monoplot.georeference, vertex.xy, end, axis=True)}


def monoplot_features(monoplot):
    """The features of the export as ``(geometry type, positions, properties)``, lon/lat positions (module
    docstring): the drawn features, then every vertex, the ellipses, the footprint."""
    georeference = monoplot.georeference
    vertices = monoplot.vertices
    out = []
    for feature in monoplot.features:
        rows = [vertices[i] for i in feature.vertices]
        if any(v.status == "no ground" for v in rows):
            continue
        xy = np.array([v.xy for v in rows])
        if feature.geometry == "Point":
            positions = lonlat_positions(georeference, xy)[0]
        elif feature.geometry == "Polygon":
            ring = xy if ring_area(xy)[0] > 0 else xy[::-1]
            positions = [lonlat_positions(georeference, np.vstack([ring, ring[:1]]))]
        else:
            positions = lonlat_positions(georeference, xy)
        out.append(schema_feature(
            FIELDS["feature"], "feature", feature.geometry, positions, id=feature.id, name=feature.name or None,
            photo=monoplot.photo, geometry=feature.geometry, vertices=len(rows), length_m=_metres(feature.length_m),
            sigma_length_m=_metres(feature.sigma_length_m), area_m2=_metres(feature.area_m2),
            sigma_area_m2=_metres(feature.sigma_area_m2), confidence=monoplot.confidence))
    for vertex in vertices:
        if vertex.status == "no ground":
            continue
        crs, x_crs, y_crs = _crs_position(monoplot, vertex.xy)
        ellipse = vertex.ellipse
        out.append(schema_feature(
            FIELDS["vertex"], "vertex", "Point", lonlat_positions(georeference, vertex.xy)[0], feature=vertex.feature,
            index=vertex.index, u=rounded(vertex.uv[0], 3), v=rounded(vertex.uv[1], 3), crs=crs, x_crs=x_crs,
            y_crs=y_crs, z_m=_metres(vertex.z), sigma_z_m=_metres(vertex.sigma_z),
            **_ellipse_values(monoplot, vertex, ellipse), confidence=monoplot.confidence,
            range_m=_metres(vertex.range_m), grazing_deg=rounded(vertex.grazing_deg, ANGLE_DECIMALS),
            status=vertex.status, note=vertex.note or None))
    for vertex in vertices:
        if vertex.status == "no ground":
            continue
        ellipse = vertex.ellipse
        out.append(schema_feature(
            FIELDS["vertex_ellipse"], "vertex_ellipse", "Polygon",
            [lonlat_positions(georeference, ellipse_ring(vertex.xy, ellipse))], feature=vertex.feature,
            index=vertex.index, probability=monoplot.confidence, **_ellipse_values(monoplot, vertex, ellipse),
            status=vertex.status))
    if monoplot.footprint is not None:
        ring = monoplot.footprint.ring
        out.append(schema_feature(
            FIELDS["footprint"], "footprint", "Polygon", [lonlat_positions(georeference, np.vstack([ring, ring[:1]]))],
            photo=monoplot.photo, area_m2=_metres(monoplot.footprint.area_m2), columns=monoplot.footprint.columns,
            empty_columns=monoplot.footprint.empty_columns))
    return out


def monoplot_geojson(monoplot):
    """The FeatureCollection (a dict) of a monoplot; its caveats, source and made-by record as foreign members."""
    return feature_collection(monoplot_features(monoplot), title=monoplot.title or monoplot.source,
                              photo=monoplot.photo, caveats=list(monoplot.caveats), source=monoplot.source,
                              source_sha256=monoplot.source_sha256, made_by=monoplot.made_by)


def monoplot_kml(monoplot):
    """The KML document (text) of a monoplot: one Folder each for the features, vertices, ellipses, footprint."""
    made = monoplot.made_by
    description = "; ".join(monoplot.caveats + (f"made by {made_by_text(made, monoplot.source_sha256)}",))
    record = {"source": monoplot.source, "source_sha256": monoplot.source_sha256, "photo": monoplot.photo,
              **{f"made_by_{key}": made.get(key) for key in ("program", "date", "backend", "linear_solver")}}
    return kml_document(monoplot_features(monoplot), MONOPLOT_FOLDERS, monoplot.title or monoplot.source,
                        description, record)


#: the writers of :func:`write_monoplot`, by kind
WRITERS = {"geojson": lambda m: json.dumps(monoplot_geojson(m), ensure_ascii=False, allow_nan=False) + "\n",
           "kml": monoplot_kml, "json": lambda m: json_text(m.to_dict())}


def write_monoplot(path, monoplot, kind):
    """Write the monoplot as ``kind`` (a key of :data:`WRITERS`; "json": :meth:`Monoplot.to_dict`) atomically."""
    write_atomic(path, WRITERS[kind](monoplot))


def _fmt(value, digits=1):
    return "—" if value is None or not np.isfinite(value) else f"{value:.{digits}f}"


def monoplot_text(monoplot):
    """The monoplot as a text report: caveats first, the features with their lengths and areas, the vertices."""
    title = f"adjust monoplot — {visible(monoplot.title or monoplot.photo)}"
    lines = [title, "=" * len(title), ""]
    for caveat in monoplot.caveats:
        lines.append(f"CAVEAT   {caveat}")
    k = f"{monoplot.confidence:.0%}"
    lines += [f"photo    {monoplot.photo} from station {monoplot.station} (pose covariance {monoplot.pose_basis})",
              f"terrain  {visible(str(monoplot.dem))} (σ {monoplot.sigma_dem_m:.2g} m)",
              f"regions  {k} ellipses of each vertex (first order; 'not first order': the ellipse promises nothing)",
              "", "Features [m, m²]   (horizontal lengths and areas, σ from the vertices' joint covariance)",
              f"  {'id':<14} {'geometry':<11} {'vertices':>8} {'length':>10} {'σ':>8} {'area':>12} {'σ':>10}"]
    for feature in monoplot.features:
        lines.append(f"  {visible(feature.id):<14} {feature.geometry:<11} {len(feature.vertices):>8} "
                     f"{_fmt(feature.length_m):>10} {_fmt(feature.sigma_length_m):>8} {_fmt(feature.area_m2, 0):>12} "
                     f"{_fmt(feature.sigma_area_m2, 0):>10}")
    crs = monoplot.georeference.crs if monoplot.georeference is not None else "the plane"
    lines += ["", f"Vertices   (x, y in {crs}; z and σz [m]; {k} semi-axes a, b [m], bearing of a [°] from true "
                  f"north; range [m] from the camera; the ray's angle [°] to the terrain)",
              f"  {'vertex':<12} {'u':>8} {'v':>8} {'x':>13} {'y':>13} {'z':>8} {'σz':>6} {'a':>8} {'b':>7} "
              f"{'bearing':>7} {'range':>8} {'angle°':>6}  status"]
    for vertex in monoplot.vertices:
        name = f"{visible(vertex.feature)}[{vertex.index}]"
        if vertex.status == "no ground":
            lines.append(f"  {name:<12} {vertex.uv[0]:>8.1f} {vertex.uv[1]:>8.1f}  {vertex.note}")
            continue
        _, x, y = _crs_position(monoplot, vertex.xy) if monoplot.georeference is not None else (None, *vertex.xy)
        values = _ellipse_values(monoplot, vertex, vertex.ellipse) if monoplot.georeference is not None else {
            "semi_major_m": vertex.ellipse["semi_major"], "semi_minor_m": vertex.ellipse["semi_minor"],
            "bearing_deg": None}
        status = vertex.status if not vertex.note else f"{vertex.status}: {vertex.note}"
        lines.append(f"  {name:<12} {vertex.uv[0]:>8.1f} {vertex.uv[1]:>8.1f} {x:>13.3f} {y:>13.3f} {vertex.z:>8.1f} "
                     f"{vertex.sigma_z:>6.2f} {values['semi_major_m']:>8.1f} {values['semi_minor_m']:>7.1f} "
                     f"{_fmt(values['bearing_deg'], 0):>7} {vertex.range_m:>8.0f} {vertex.grazing_deg:>6.1f}  {status}")
    if monoplot.footprint is not None:
        fp = monoplot.footprint
        lines += ["", f"Footprint  {fp.area_m2 / 1e6:.2f} km² of ground seen ({fp.columns} image columns sampled"
                      + (f", {fp.empty_columns} with no ground)" if fp.empty_columns else ")")]
    return "\n".join(lines) + "\n"


def plot_monoplot(monoplot, ax=None, surface=None):
    """Draw a monoplot on a map: the footprint, each feature (a line's length, a polygon's area with their σ),
    each vertex's stated ellipse (dashed red where it promises nothing) and the camera, framed on the vertices
    and the camera; with ``surface`` (plane heights: ``heights(xy)``) contour lines of the terrain.  Axes in
    the problem's CRS when it is projected, else in the local plane [m]."""
    import matplotlib.pyplot as plt
    from matplotlib.patches import Polygon as Patch

    if ax is None:
        _, ax = plt.subplots(figsize=(8, 8))
    georeference = monoplot.georeference
    projected = georeference is not None and georeference.crs != "EPSG:4326"

    def to_axes(xy):
        xy = np.atleast_2d(xy)
        return georeference.from_plane(xy) if projected else xy

    vertices = [v for v in monoplot.vertices if v.status != "no ground"]
    points = np.array([v.xy for v in vertices]) if vertices else np.empty((0, 2))
    extent = np.vstack([points, monoplot.station_xy[None]] +
                       ([monoplot.footprint.ring] if monoplot.footprint is not None else []))
    if surface is not None:
        low, high = extent.min(axis=0), extent.max(axis=0)
        gx, gy = np.meshgrid(np.linspace(low[0], high[0], 160), np.linspace(low[1], high[1], 160))
        heights = surface.heights(np.column_stack([gx.ravel(), gy.ravel()])).reshape(gx.shape)
        shown = to_axes(np.column_stack([gx.ravel(), gy.ravel()]))
        contours = ax.contour(shown[:, 0].reshape(gx.shape), shown[:, 1].reshape(gx.shape), heights, levels=15,
                              colors="0.65", linewidths=0.6)
        ax.clabel(contours, fontsize=7, fmt="%.0f m")
    if monoplot.footprint is not None:
        ring = to_axes(monoplot.footprint.ring)
        ax.add_patch(Patch(ring, closed=True, facecolor="#e8f0ff", edgecolor="#4060a0", linewidth=1.0,
                           label=f"footprint ({monoplot.footprint.area_m2 / 1e6:.1f} km²)", zorder=0))
    k = f"{monoplot.confidence:.0%}"
    drawn_bad = drawn_good = False
    for vertex in vertices:
        ring = to_axes(ellipse_ring(vertex.xy, vertex.ellipse))
        bad = vertex.status != "ground"
        label = None
        if bad and not drawn_bad:
            label, drawn_bad = f"{k} ellipse that promises nothing", True
        elif not bad and not drawn_good:
            label, drawn_good = f"{k} ellipse of a vertex", True
        ax.plot(ring[:, 0], ring[:, 1], color="#c00000" if bad else "#d07000", linewidth=1.0,
                linestyle="--" if bad else "-", label=label)
    for feature in monoplot.features:
        rows = [monoplot.vertices[i] for i in feature.vertices if monoplot.vertices[i].status != "no ground"]
        if not rows:
            continue
        xy = to_axes(np.array([v.xy for v in rows]))
        if feature.geometry == "Polygon":
            xy = np.vstack([xy, xy[:1]])
        style = {"marker": "o", "markersize": 3} if feature.geometry in ("Point", "MultiPoint") else {}
        linestyle = "none" if feature.geometry in ("Point", "MultiPoint") else "-"
        if feature.area_m2 is not None:
            length = f": {feature.area_m2 / 1e4:,.2f} ± {feature.sigma_area_m2 / 1e4:,.2f} ha"
        elif feature.length_m is not None:
            length = f": {feature.length_m:,.0f} ± {feature.sigma_length_m:,.0f} m"
        else:
            length = ""
        ax.plot(xy[:, 0], xy[:, 1], color="black", linewidth=1.4, linestyle=linestyle,
                label=f"{feature.name or feature.id}{length}", **style)
    camera = to_axes(monoplot.station_xy)[0]
    ax.plot(*camera, marker="^", color="black", markersize=9, linestyle="none", label=f"camera ({monoplot.station})")
    if len(points):                       # the view: what was drawn and the camera, the footprint beyond
        shown = to_axes(np.vstack([points, monoplot.station_xy[None]]))
        low, high = shown.min(axis=0), shown.max(axis=0)
        pad = 0.08 * max(high - low)
        ax.set_xlim(low[0] - pad, high[0] + pad)
        ax.set_ylim(low[1] - pad, high[1] + pad)
    ax.set_aspect("equal")
    ax.set_xlabel(f"east [m] ({georeference.crs})" if projected else "east [m] (local plane)")
    ax.set_ylabel(f"north [m] ({georeference.crs})" if projected else "north [m] (local plane)")
    ax.ticklabel_format(useOffset=False, style="plain")
    ax.set_title(f"{monoplot.title or monoplot.photo}: features from photo {monoplot.photo}", fontsize=10)
    ax.legend(loc="best", fontsize=8)
    ax.grid(True, linewidth=0.3, color="0.85")
    return ax
