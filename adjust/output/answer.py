"""The answer a person asked for, before the details: where, how sure, which way the camera looked, a link.

:func:`answer` reads a solved problem by its public attributes (``stations``, ``cameras``,
``problem.georeference``, ``gps_checks``) and returns an :class:`Answer`: one
:class:`StationAnswer` per station, the report's first section (:func:`answer_pairs`, every
renderer) and the JSON's ``answer`` (:meth:`Answer.to_dict`).

Bearings are compass bearings, clockwise from north in [0°, 360°) (docs/conventions.md,
"Compass bearings"): :func:`compass_bearing` is the one conversion from the engine's
counter-clockwise-from-east angles.  On a geographic problem the north is true north: the
grid bearing in the local transverse Mercator plus the meridian convergence γ at the station
(α = β + γ; Snyder 1987, *Map Projections — A Working Manual*, §8, eq. 8-15's γ).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from adjust.models.geometry import axis_bearing, compass_bearing
from adjust.output.files import FrozenMapping

__all__ = ["compass_bearing", "axis_bearing", "compass_point", "map_links", "PhotoDirection", "StationAnswer",
           "Answer", "answer", "answer_pairs", "MAX_LISTED"]

#: Stations listed one by one at the top of a report; beyond, one summary line (the JSON has them all).
MAX_LISTED = 5
#: Photos whose direction is listed on a station's line; beyond, "and N more".
MAX_DIRECTIONS = 4
_POINTS = ("N", "NNE", "NE", "ENE", "E", "ESE", "SE", "SSE", "S", "SSW", "SW", "WSW", "W", "WNW", "NW", "NNW")


def compass_point(bearing_deg):
    """The nearest of the 16 compass points (N, NNE, …) of a bearing [°]."""
    return _POINTS[int(np.floor((bearing_deg % 360.0) / 22.5 + 0.5)) % 16]


def map_links(lon, lat, uncertainty_m=None):
    """An OpenStreetMap URL (a marker at zoom 17) and a ``geo:`` URI (RFC 5870, ``u`` = uncertainty [m])."""
    at = f"{lat:.6f}", f"{lon:.6f}"         # 1e-6° ≈ 0.1 m
    geo = f"geo:{at[0]},{at[1]}" + ("" if uncertainty_m is None else f";u={uncertainty_m:.0f}")
    return {"osm_url": f"https://www.openstreetmap.org/?mlat={at[0]}&mlon={at[1]}#map=17/{at[0]}/{at[1]}",
            "geo_uri": geo}


@dataclass(frozen=True)
class PhotoDirection:
    """Which way a photo looked: the compass bearing [°] of its optical axis κ and its a-priori σ [°]."""

    photo: str
    bearing_deg: float
    sigma_deg: float | None

    def text(self):
        sigma = "" if self.sigma_deg is None else f" ± {self.sigma_deg:.{1 if self.sigma_deg >= 0.1 else 2}f}°"
        return f"{self.photo} {self.bearing_deg:.1f}° ({compass_point(self.bearing_deg)}){sigma}"

    def to_dict(self):
        return {"bearing_deg": self.bearing_deg, "sigma_deg": self.sigma_deg,
                "compass_point": compass_point(self.bearing_deg)}


@dataclass(frozen=True)
class StationAnswer:
    """One station's answer: position, the confidence ellipse in metres, the photos' directions, links.

    ``lonlat`` (WGS 84 [°]) and the links are None on a plane problem; ``north`` is "true" (geographic)
    or "grid" (the map's +y).  ``ellipse`` is the **stated region**: the larger of the a-priori confidence
    ellipse (σ0²·Q, ``ellipse_prior``) and the a-posteriori one (σ̂0²·Q with the F quantile,
    ``ellipse_posterior``, None when r = 0), its ``basis`` saying which; all with ``major_axis_bearing_deg``.
    ``caveats`` are the sentences that say why the region may not hold the truth (first in every
    report; empty when none), ``defaults`` the σ the problem left out.
    """

    id: str
    xy: tuple
    lonlat: tuple | None
    crs: str | None
    xy_crs: tuple | None
    confidence: float
    ellipse: FrozenMapping
    ellipse_posterior: FrozenMapping | None
    directions: tuple
    north: str
    links: FrozenMapping | None
    gps: FrozenMapping | None = None
    ellipse_prior: FrozenMapping | None = None
    caveats: tuple = ()
    defaults: tuple = ()

    def where(self):
        """'lat 49.457771°, lon 11.076944° (WGS 84)', or 'x 758.700 m, y 1461.763 m (the problem's plane)'."""
        if self.lonlat is None:
            return f"x {self.xy[0]:.3f} m, y {self.xy[1]:.3f} m (the problem's plane, x east, y north)"
        text = f"lat {self.lonlat[1]:.6f}°, lon {self.lonlat[0]:.6f}° (WGS 84)"
        if self.crs not in (None, "EPSG:4326"):
            text += f"; {self.crs} {self.xy_crs[0]:.3f} {self.xy_crs[1]:.3f}"
        return text

    def how_sure(self):
        e = self.ellipse
        text = (f"{self.confidence:.0%} region {_length(e['semi_major_m'])} × {_length(e['semi_minor_m'])} (semi-axes), "
                f"major axis bearing {e['major_axis_bearing_deg']:.0f}°: the {e['basis']} ellipse")
        if self.ellipse_posterior is None:
            return text + " (r = 0: no a-posteriori one)"
        other = self.ellipse_posterior if e["basis"] == "a priori" else self.ellipse_prior
        name = "a posteriori, σ̂0²·Q" if e["basis"] == "a priori" else "a priori, σ0²·Q"
        return text + f", the larger (the {name}: {_length(other['semi_major_m'])} × {_length(other['semi_minor_m'])})"

    def looking(self):
        shown = [d.text() for d in self.directions[:MAX_DIRECTIONS]]
        more = len(self.directions) - MAX_DIRECTIONS
        return "; ".join(shown) + (f"; and {more} more photos" if more > 0 else "") + \
            f" (optical axis, clockwise from {self.north} north)"

    def to_dict(self):
        out = {"xy_m": list(self.xy), "lon_deg": None if self.lonlat is None else self.lonlat[0],
               "lat_deg": None if self.lonlat is None else self.lonlat[1], "crs": self.crs,
               "xy_crs": None if self.xy_crs is None else list(self.xy_crs), "confidence": self.confidence,
               "caveats": list(self.caveats), "defaults": list(self.defaults),
               "ellipse": dict(self.ellipse),
               "ellipse_prior": None if self.ellipse_prior is None else dict(self.ellipse_prior),
               "ellipse_posterior": None if self.ellipse_posterior is None else dict(self.ellipse_posterior),
               "north": self.north, "photos": {d.photo: d.to_dict() for d in self.directions}}
        out.update(dict(self.links) if self.links else {"osm_url": None, "geo_uri": None})
        if self.gps is not None:
            out["gps_check"] = dict(self.gps)
        return out


@dataclass(frozen=True)
class Answer:
    """The answer of every station, in the solution's order."""

    stations: tuple

    def to_dict(self):
        """The JSON's ``answer``: ``{"stations": {id: {...}}, "bearings": how they are measured}``."""
        return {"stations": {s.id: s.to_dict() for s in self.stations},
                "bearings": "compass bearings, degrees clockwise from north (true north on a geographic problem, "
                            "the plane's +y otherwise) in [0, 360); the photo's is its optical axis κ"}


def _ellipse(covariance, confidence, dof, convergence, scale=None, basis=None):
    """The JSON's ellipse: the confidence ellipse (χ² or F quantile), or ``scale`` times the standard one."""
    from adjust.stats.ellipse import error_ellipse
    e = error_ellipse(covariance, confidence if scale is None else None, dof)
    k = 1.0 if scale is None else scale
    out = {"semi_major_m": k * e["semi_major"], "semi_minor_m": k * e["semi_minor"],
           "major_axis_bearing_deg": axis_bearing(e["angle_deg"], convergence)}
    if basis is not None:
        out["basis"] = basis
    return FrozenMapping(out)


def answer(solution, gps_checks=None, caveats=None, defaults=()):
    """The :class:`Answer` of a solved problem (a :class:`~adjust.location.solution.Solution`'s stations, cameras
    and problem), with what the location layer found of it: ``gps_checks`` ({station: the EXIF GPS check}),
    ``caveats`` ({station: why its region may not hold}) and ``defaults`` (the σ the file left out)."""
    georeference = solution.problem.georeference
    checks = gps_checks or {}
    caveats = caveats or {}
    defaults = tuple(defaults or ())
    photos_of = {}
    for pid, camera in solution.cameras.items():
        photos_of.setdefault(camera.station, []).append((pid, camera))
    stations = []
    for sid, st in solution.stations.items():
        convergence, lonlat, crs, xy_crs, links = 0.0, None, None, None, None
        if georeference is not None:
            convergence = georeference.convergence_deg(st.xy)
            lonlat = tuple(float(v) for v in georeference.lonlat(st.xy)[0])
            crs = georeference.crs
            xy_crs = tuple(float(v) for v in georeference.from_plane(st.xy)[0])
        prior = _ellipse(st.covariance, st.confidence, None, convergence)
        posterior = (None if st.covariance_posterior is None else
                     _ellipse(st.covariance_posterior, st.confidence, st.dof, convergence))
        scale, basis = st.region_scale
        ellipse = _ellipse(st.covariance, st.confidence, None, convergence, scale, basis)
        if lonlat is not None:
            links = FrozenMapping(map_links(*lonlat, ellipse["semi_major_m"]))
        directions = []
        for pid, camera in photos_of.get(sid, []):
            angle = camera.parameters.get("kappa", camera.parameters.get("heading"))
            if angle is None:
                continue
            sigma = None if angle.sigma is None else float(np.degrees(angle.sigma))
            directions.append(PhotoDirection(pid, compass_bearing(angle.value, convergence), sigma))
        gps = checks.get(sid)
        stations.append(StationAnswer(sid, tuple(float(v) for v in st.xy), lonlat, crs, xy_crs, st.confidence,
                                      ellipse, posterior, tuple(directions), "true" if georeference else "grid",
                                      links, None if gps is None else FrozenMapping(gps), prior,
                                      tuple(caveats.get(sid, ())), defaults))
    return Answer(tuple(stations))


def _gps_text(gps):
    if gps.get("distance_m") is None:
        return gps["note"]
    verdict = lambda inside: "inside" if inside else "OUTSIDE"   # noqa: E731
    text = (f"{gps['photo']}: EXIF GPS (lat {gps['lat_deg']:.6f}°, lon {gps['lon_deg']:.6f}°) lies "
            f"{gps['distance_m']:.1f} m from the solution, bearing {gps['bearing_deg']:.0f}°: "
            f"{verdict(gps['inside_solution_ellipse'])} the solution's {gps['confidence']:.0%} region, "
            f"{verdict(gps['inside_gps_circle'])} the GPS's {gps['confidence']:.0%} circle "
            f"(σ {gps['gps_sigma_m']:g} m, {gps['gps_sigma_source']}); together (Σ + σ²I): "
            f"{'consistent' if gps['consistent'] else 'NOT consistent'}")
    if gps.get("prior"):
        text += "; the GPS is a prior of this solution, not an independent check"
    return text


def answer_pairs(result):
    """The report's first section as (key, value) lines: per station (at most :data:`MAX_LISTED`), then a summary."""
    stations = result.stations
    pairs = []
    for st in stations[:MAX_LISTED]:
        name = f"{st.id}: " if len(stations) > 1 else ""
        for i, caveat in enumerate(st.caveats):
            pairs.append(("CAVEAT" if i == 0 else "", name + caveat))
        pairs.append(("where", name + st.where()))
        pairs.append(("how sure", st.how_sure()))
        if st.directions:
            pairs.append(("looking", st.looking()))
        if st.links is not None:
            pairs.append(("map", st.links["osm_url"]))
            pairs.append(("", st.links["geo_uri"]))
        if st.gps is not None:
            pairs.append(("EXIF GPS", _gps_text(st.gps)))
    for i, default in enumerate(result.stations[0].defaults if stations else ()):
        pairs.append(("σ defaults" if i == 0 else "", default))
    rest = stations[MAX_LISTED:]
    if rest:
        majors = np.array([s.ellipse["semi_major_m"] for s in stations])
        worst = stations[int(np.argmax(majors))]
        pairs.append(("", f"and {len(rest)} more stations (all in the Stations table and the JSON's 'answer'): "
                          f"{stations[0].confidence:.0%} semi-major axes median {np.median(majors):.1f} m, largest "
                          f"{majors.max():.1f} m at {worst.id}"))
    return pairs


def _length(metres):
    """A semi-axis as a person reads it: metres to 0.1 m from 1 m up, millimetres to 0.1 mm below (a survey
    network's region is millimetres, which "0.0 m" would hide)."""
    return f"{metres:.1f} m" if metres >= 1.0 else f"{metres * 1e3:.1f} mm" if metres >= 1e-3 else \
        f"{metres * 1e3:.3f} mm"
