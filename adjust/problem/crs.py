"""Geographic coordinates: landmarks in lon/lat or in any CRS, solved in a local conformal plane.

The article computes on a map as if it were a plane (seed 000, §0, assumption f:
"a map, the plane image of a curved surface, cannot keep both angles and
distances").  Here that plane is a stated projection: a transverse Mercator
with scale factor 1 at the landmarks' centroid (φc, λc), on the ellipsoid of the
input's geodetic datum.  It is conformal, so the directions that a horizontal
photo measures at the station are kept up to the arc-to-chord correction of
each ray (a straight line in the plane is not the image of the geodesic)::

    δ₁₂ ≈ (y₂ − y₁)(2 x₁ + x₂) / (6 k₀² ρ ν)          [rad]

(x from the central meridian, y northing, ρ ν the Gaussian radius² at φc;
Ordnance Survey, *A guide to coordinate systems in Great Britain*, §C.2 "(t − T)"),
and its scale factor k = 1 + x²/(2 ρ ν) + … differs from 1 by ~1e-7 over 3 km.
A priori σ of map points are metres *on the ground*: their covariance in the
plane is k²·Σ.  The station and its covariance come back in the input CRS through
the inverse projection and its Jacobian, Σ_crs = J Σ Jᵀ.

A first-order bound of what the projection does to a station seen by 1-D
photos: a direction error δᵢ is an image-coordinate error Δuᵢ = c sec²(κ − θᵢ) δᵢ,
the station moves by K Δu, and K Σ_u Kᵀ ⪯ Σ_X (the u's share of the station's
a-priori covariance), hence ::

    |ΔX| ≤ a · ‖Δu‖ / √λ_min(Σ_u),     a the a-priori semi-major axis.
"""

from __future__ import annotations

import math
import threading
from dataclasses import dataclass, field

import numpy as np


__all__ = ["Georeference", "georeference_problem", "arc_to_chord", "transformer", "WGS84"]

#: lon/lat on WGS 84, the CRS of ``lonlat = [lon, lat]`` and of GeoJSON (RFC 7946) and KML
WGS84 = "EPSG:4326"
#: step [m] of the central differences of the Jacobian; the truncation error h²/6·|f'''| is ~1e-15 relative
_JACOBIAN_STEP = 1.0


def arc_to_chord(start, end, radius2, k0=1.0):
    """Arc-to-chord corrections δ [rad] of the plane lines ``start`` → ``end`` of a transverse Mercator.

    ``start``, ``end`` (n, 2) are (x from the central meridian, y) [m]; ``radius2`` = ρ ν [m²].
    """
    start, end = np.atleast_2d(start), np.atleast_2d(end)
    return (end[:, 1] - start[:, 1]) * (2 * start[:, 0] + end[:, 0]) / (6 * k0 ** 2 * radius2)


def gaussian_radius2(ellipsoid, latitude_deg):
    """ρ ν [m²] at the latitude: meridian × prime-vertical radius of curvature."""
    a, e2 = ellipsoid.semi_major_metre, 1 - (ellipsoid.semi_minor_metre / ellipsoid.semi_major_metre) ** 2
    w2 = 1 - e2 * math.sin(math.radians(latitude_deg)) ** 2
    return a * a * (1 - e2) / w2 ** 2


#: PROJ's transformations made so far in this thread: each costs ~20 ms to make (a search of PROJ's database),
#: and neither a Transformer nor a Proj is to be shared between threads (pyproj's advice)
_TRANSFORMERS = threading.local()
#: transformations kept per thread (a problem makes up to 8)
KEPT_TRANSFORMERS = 64


def _kept(key, make):
    """``make()``, made once per ``key`` and thread; the KEPT_TRANSFORMERS most recent are kept (each problem
    has a plane of its own)."""
    made = _TRANSFORMERS.__dict__.setdefault("made", {})
    if key in made:
        made[key] = made.pop(key)                   # the most recent last
    else:
        made[key] = make()
        if len(made) > KEPT_TRANSFORMERS:
            made.pop(next(iter(made)))
    return made[key]


def transformer(source, target):
    """The always-xy ``pyproj.Transformer`` from ``source`` to ``target`` (CRS objects or names), made once per
    pair and thread."""
    from pyproj import CRS, Transformer
    key = (CRS.from_user_input(source), CRS.from_user_input(target))
    return _kept(key, lambda: Transformer.from_crs(key[0], key[1], always_xy=True))


def projection(crs):
    """The ``pyproj.Proj`` of a projected CRS (its scale factors and meridian convergence), once per thread."""
    from pyproj import CRS, Proj
    crs = CRS.from_user_input(crs)
    return _kept(("factors", crs), lambda: Proj(crs))


@dataclass(frozen=True)
class Georeference:
    """How a problem's coordinates relate to the Earth: input CRS ↔ local conformal plane.

    ``crs`` is the CRS of the file's ``xy`` (``"EPSG:4326"`` for ``lonlat``);
    ``origin`` the (lon, lat) of the plane's origin (the landmarks' centroid);
    ``scale_error`` max |k − 1| at the landmarks; ``radius2`` ρ ν at the origin [m²].
    """

    crs: str
    origin: tuple
    ellipsoid: str
    scale_error: float
    radius2: float
    _plane_crs: object = field(repr=False, compare=False, default=None)

    @property
    def plane_crs(self):
        """The pyproj CRS of the computation plane (the local projection or the given projected CRS)."""
        return self._plane_crs

    @classmethod
    def centred(cls, crs, lonlat_points):
        """The transverse Mercator (k₀ = 1) at the centroid of ``lonlat_points`` (lon, lat in ``crs``'s datum)."""
        from pyproj import CRS
        from pyproj.crs import ProjectedCRS
        from pyproj.crs.coordinate_operation import TransverseMercatorConversion

        source = CRS.from_user_input(crs)
        lon, lat = np.mean(np.asarray(lonlat_points, dtype=float), axis=0)
        plane = ProjectedCRS(name=f"local transverse Mercator at {lat:.6f}N {lon:.6f}E",
                             conversion=TransverseMercatorConversion(float(lat), float(lon), 0.0, 0.0, 1.0),
                             geodetic_crs=source.geodetic_crs)
        ellipsoid = source.ellipsoid
        radius2 = gaussian_radius2(ellipsoid, lat)
        x, _ = transformer(source.geodetic_crs, plane).transform(*np.asarray(lonlat_points, dtype=float).T)
        # k of a transverse Mercator with k₀ = 1: 1 + x²/(2ρν) to the order that matters here
        scale_error = float(np.max(np.asarray(x) ** 2) / (2 * radius2))
        return cls(crs=str(crs), origin=(float(lon), float(lat)), ellipsoid=ellipsoid.name,
                   scale_error=scale_error, radius2=radius2, _plane_crs=plane)

    @property
    def projection(self):
        """The plane of the adjustment, as a PROJ string."""
        lon, lat = self.origin
        ellipsoid = self._plane_crs.ellipsoid
        return (f"+proj=tmerc +lat_0={lat:.9f} +lon_0={lon:.9f} +k_0=1 +x_0=0 +y_0=0 "
                f"+a={ellipsoid.semi_major_metre:.3f} +rf={ellipsoid.inverse_flattening:.9f} +units=m")

    def from_geodetic(self, lonlat):
        """(lon, lat) (n, 2) on the plane's own datum → plane (n, 2) [m]."""
        lonlat = np.atleast_2d(np.asarray(lonlat, dtype=float))
        t = transformer(self._plane_crs.geodetic_crs, self._plane_crs)
        return np.column_stack(t.transform(lonlat[:, 0], lonlat[:, 1]))

    def from_wgs84(self, lonlat):
        """WGS 84 (lon, lat) (n, 2) [°] → plane (n, 2) [m] (a GPS position; an ETRS89 plane by PROJ's
        transformation)."""
        lonlat = np.atleast_2d(np.asarray(lonlat, dtype=float))
        return np.column_stack(transformer(WGS84, self._plane_crs).transform(lonlat[:, 0], lonlat[:, 1]))

    def to_plane(self, xy):
        """Input-CRS coordinates (n, 2) → plane (n, 2) [m]."""
        xy = np.atleast_2d(np.asarray(xy, dtype=float))
        return np.column_stack(transformer(self.crs, self._plane_crs).transform(xy[:, 0], xy[:, 1]))

    def from_plane(self, xy):
        """Plane (n, 2) [m] → input-CRS coordinates (n, 2)."""
        xy = np.atleast_2d(np.asarray(xy, dtype=float))
        return np.column_stack(transformer(self._plane_crs, self.crs).transform(xy[:, 0], xy[:, 1]))

    def lonlat(self, xy):
        """Plane (n, 2) [m] → WGS 84 (lon, lat) (n, 2) [°], for GeoJSON and KML."""
        xy = np.atleast_2d(np.asarray(xy, dtype=float))
        return np.column_stack(transformer(self._plane_crs, WGS84).transform(xy[:, 0], xy[:, 1]))

    def scale(self, xy):
        """Point scale factor k of the plane at plane points (n,) — 1 + x²/(2ρν)."""
        xy = np.atleast_2d(np.asarray(xy, dtype=float))
        return 1 + xy[:, 0] ** 2 / (2 * self.radius2)

    def jacobian_from_plane(self, xy, transform=None):
        """∂(output)/∂(plane) at one plane point by central differences (2×2)."""
        return self.jacobians_from_plane(np.asarray(xy, dtype=float)[None], transform)[0]

    def jacobians_from_plane(self, xy, transform=None):
        """∂(output)/∂(plane) at plane points (n, 2) by central differences: (n, 2, 2), four calls of
        ``transform`` (default :meth:`from_plane`) over all points."""
        transform = self.from_plane if transform is None else transform
        xy = np.atleast_2d(np.asarray(xy, dtype=float))
        h = _JACOBIAN_STEP
        columns = [(transform(xy + h * e) - transform(xy - h * e)) / (2 * h) for e in np.eye(2)]
        return np.stack(columns, axis=2)

    def ray_distortion(self, station, landmarks):
        """Arc-to-chord corrections δ [rad] of the rays station → landmarks in the plane."""
        landmarks = np.atleast_2d(landmarks)
        return arc_to_chord(np.broadcast_to(station, landmarks.shape), landmarks, self.radius2)

    def convergence_deg(self, xy):
        """Meridian convergence [°] at a plane point: the angle from grid north to true north."""
        lon, lat = transformer(self._plane_crs, self._plane_crs.geodetic_crs).transform(*np.asarray(xy, dtype=float))
        return float(projection(self._plane_crs).get_factors(lon, lat).meridian_convergence)


# ------------------------------------------------------------------ problem files
def horizontal_crs(name):
    """The pyproj CRS named ``name`` if it is a 2-D projected or geographic one (a problem's ``crs``, a layer's);
    ValueError with the reason otherwise (unknown, vertical, compound, 3-D)."""
    from pyproj import CRS
    from pyproj.exceptions import CRSError
    try:
        crs = CRS.from_user_input(name)
    except CRSError:
        raise ValueError(f"unknown coordinate reference system {name!r} (give e.g. 'EPSG:25831')") from None
    if not (crs.is_projected or crs.is_geographic) or len(crs.axis_info) != 2:
        raise ValueError(f"{name!r} is not a 2-D projected or geographic CRS")
    return crs


def georeference_problem(rd, data):
    """Rewrite a problem mapping with ``crs`` / ``lonlat`` into plane coordinates.

    Returns ``(data, Georeference)``: a copy whose landmarks have ``xy`` in the
    local plane [m] and ``cov`` = k²·Σ (σ are metres on the ground), and whose
    stations have ``xy0`` in the plane.  Errors name the file and the field.
    """
    from pyproj import CRS

    crs = None
    if "crs" in data:
        name = rd.text(data["crs"], "crs")
        try:
            crs = horizontal_crs(name)
        except ValueError as exc:
            rd.fail("crs", str(exc))
    landmarks = data.get("landmarks")
    if not isinstance(landmarks, list) or not landmarks:
        rd.fail("landmarks", "expected a non-empty array of tables [[landmarks]]")
    wgs84 = CRS.from_user_input(WGS84)
    source = crs if crs is not None else wgs84
    lonlat = []        # (lon, lat) of every landmark on the datum of the plane
    to_geodetic = transformer(source, source.geodetic_crs)
    from_wgs84 = transformer(wgs84, source.geodetic_crs)
    for i, entry in enumerate(landmarks):
        where = f"landmarks[{i}]"
        rd.table(entry, where)
        given = [k for k in ("xy", "lonlat", "latlon") if k in entry]
        if len(given) > 1:
            rd.fail(where, f"give one of xy, lonlat or latlon, not {' and '.join(given)}")
        if "lonlat" in entry:
            lon, lat = _lonlat(rd, entry["lonlat"], f"{where}.lonlat")
            lonlat.append(from_wgs84.transform(lon, lat))
        elif "latlon" in entry:            # the order web maps copy: [lat, lon]
            lat, lon = _lonlat(rd, entry["latlon"], f"{where}.latlon", latitude_first=True)
            lonlat.append(from_wgs84.transform(lon, lat))
        elif crs is None:
            rd.fail(where, "missing field 'lonlat' or 'latlon' (the other landmarks give lon/lat; "
                           "or give 'crs' for the problem's xy)")
        elif "xy" in entry:
            xy = rd.vector(entry["xy"], f"{where}.xy", 2)
            if crs.is_geographic:
                _lonlat(rd, entry["xy"], f"{where}.xy")
            point = to_geodetic.transform(*xy)
            if not np.all(np.isfinite(point)):
                rd.fail(f"{where}.xy", f"outside the area of {data['crs']!r}")
            lonlat.append(point)
        else:
            rd.fail(where, "missing field 'xy' (or 'lonlat')")
    georeference = Georeference.centred(data["crs"] if crs is not None else WGS84, lonlat)
    plane = georeference.from_geodetic(lonlat)
    extent = float(np.max(np.linalg.norm(plane, axis=1)))
    if extent > 200e3:
        rd.fail("landmarks", f"the landmarks lie up to {extent / 1e3:.0f} km from their centroid: "
                             "too far for one local plane (200 km at most)")
    k = georeference.scale(plane)
    out = dict(data)
    out.pop("crs", None)
    out["landmarks"] = []
    for i, entry in enumerate(landmarks):
        entry = dict(entry)
        entry.pop("lonlat", None)
        entry.pop("latlon", None)
        entry["xy"] = plane[i].tolist()
        if "sigma" in entry:
            sigma = rd.number(entry.pop("sigma"), f"landmarks[{i}].sigma", positive=True)
            entry["cov"] = (k[i] ** 2 * sigma ** 2 * np.eye(2)).tolist()
            if "z" in entry and "sigma_z" not in entry:
                entry["sigma_z"] = sigma
        elif "cov" in entry and isinstance(entry["cov"], list):
            entry["cov"] = (k[i] ** 2 * np.asarray(rd.matrix(entry["cov"], f"landmarks[{i}].cov", 2))).tolist()
        out["landmarks"].append(entry)
    out["landmark_covariance"] = _scaled_joint(rd, data, landmarks, k)
    if not out["landmark_covariance"]:
        out.pop("landmark_covariance")
    out["stations"] = [_station(rd, entry, f"stations[{i}]", georeference, crs is not None, from_wgs84)
                       for i, entry in enumerate(data.get("stations", []) if isinstance(data.get("stations"), list)
                                                 else [])]
    if "stations" not in data:
        out.pop("stations")
    elif not isinstance(data["stations"], list):
        out["stations"] = data["stations"]   # let the plane validation name the error
    return out, georeference


def _lonlat(rd, value, where, latitude_first=False):
    """(lon, lat) of ``lonlat = [lon, lat]``, or (lat, lon) of ``latlon = [lat, lon]`` (``latitude_first``)."""
    first, second = rd.vector(value, where, 2)
    lon, lat = (second, first) if latitude_first else (first, second)
    order = "[lat, lon]" if latitude_first else "[lon, lat]"
    lon_at, lat_at = (1, 0) if latitude_first else (0, 1)
    if not -180 <= lon <= 180:
        rd.fail(f"{where}[{lon_at}]", f"longitude must be in [-180, 180], got {lon:g} (the order is {order})")
    if not -90 <= lat <= 90:
        rd.fail(f"{where}[{lat_at}]", f"latitude must be in [-90, 90], got {lat:g} (the order is {order})")
    return (lat, lon) if latitude_first else (lon, lat)


def _scaled_joint(rd, data, landmarks, k):
    """``[[landmark_covariance]]`` blocks with Σ → D Σ D, D = diag(k of each landmark, twice)."""
    blocks = data.get("landmark_covariance", [])
    if not isinstance(blocks, list):
        return blocks
    index = {e["id"]: i for i, e in enumerate(landmarks) if isinstance(e, dict) and isinstance(e.get("id"), str)}
    out = []
    for b, entry in enumerate(blocks):
        rd.table(entry, f"landmark_covariance[{b}]")
        ids = entry.get("ids")
        if not isinstance(ids, list) or any(i not in index for i in ids) or "cov" not in entry:
            out.append(entry)  # the plane validation names what is wrong
            continue
        cov = rd.matrix(entry["cov"], f"landmark_covariance[{b}].cov", 2 * len(ids))
        scale = np.repeat([k[index[i]] for i in ids], 2)
        out.append({**entry, "cov": (scale[:, None] * cov * scale[None, :]).tolist()})
    return out


def _station(rd, entry, where, georeference, has_crs, from_wgs84):
    rd.table(entry, where)
    entry = dict(entry)
    given = [k for k in ("xy0", "lonlat0", "latlon0") if k in entry]
    if len(given) > 1:
        rd.fail(where, f"give one of xy0, lonlat0 or latlon0, not {' and '.join(given)}")
    if "lonlat0" in entry or "latlon0" in entry:
        if "lonlat0" in entry:
            lon, lat = _lonlat(rd, entry.pop("lonlat0"), f"{where}.lonlat0")
        else:
            lat, lon = _lonlat(rd, entry.pop("latlon0"), f"{where}.latlon0", latitude_first=True)
        entry["xy0"] = georeference.from_geodetic([from_wgs84.transform(lon, lat)])[0].tolist()
    elif "xy0" in entry:
        if not has_crs:
            rd.fail(f"{where}.xy0", "the landmarks are given in lon/lat: give the start as lonlat0 = [lon, lat]")
        entry["xy0"] = georeference.to_plane(rd.vector(entry["xy0"], f"{where}.xy0", 2))[0].tolist()
    return entry
