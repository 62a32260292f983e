"""What a photo's EXIF says about its camera and its station (Pillow).

:func:`read_exif` returns an :class:`ExifInfo`: the image size as displayed (the ``Orientation``
tag applied), the focal length and from it the **principal distance in pixels with a stated σ**,
the GPS position with its σ when the file gives one, and ``GPSImgDirection``.  Tag numbers and
meanings are those of CIPA DC-008-2019 (Exif 2.32), §4.6.

The principal distance c [px], in order of preference:

1. ``FocalLength`` f [mm] × ``FocalPlaneXResolution`` R [px per unit of ``FocalPlaneResolutionUnit``]:
   c = f · R, scaled by the stored width / ``PixelXDimension`` when the image was resized.
   σ = 2 % of c: a nominal focal length, not a calibration (focusing, lens tolerances) — an
   assumption, stated.
2. ``FocalLengthIn35mmFilm`` f₃₅ [mm, an integer]: Exif does not say whether the equivalence is
   on the diagonal or the width of the 24 × 36 mm frame; c is taken on the diagonal,
   c = f₃₅ · √(W² + H²) / 43.27 mm (as ExifTool's ``ScaleFactor35efl``), and σ combines the
   rounding of f₃₅ to a millimetre (uniform: 1/√12 mm) with half the difference to the width
   definition, c_w = f₃₅ · max(W, H) / 36 mm — 2.2 % for a 4:3 photo at 26 mm.

The principal point is taken at the centre of the displayed image, u0 = W/2 (the origin of
``adjust pick``'s u), with σ = :data:`PRINCIPAL_POINT_SIGMA` · W.  A calibrated camera from EXIF is known
to these σ, not exactly: (c, u0) become a stochastic block — a pseudo-observation, the adjustment
estimates both and propagates their uncertainty.  A GPS position without ``GPSHPositioningError`` gets no σ here: the
problem file's ``gps_sigma_m`` or :data:`DEFAULT_GPS_SIGMA_M` supply it.
"""

from __future__ import annotations

import io
import math
from dataclasses import asdict, dataclass

from adjust.errors import ProblemError
from adjust.problem.text import refusal
from adjust.problem.inputs import image_head

__all__ = ["ExifInfo", "PhotoExif", "read_exif", "apply_exif", "EXIF_FIELDS", "DEFAULT_GPS_SIGMA_M", "FOCAL_SIGMA",
           "PRINCIPAL_POINT_SIGMA", "GPS_ALTITUDE_SIGMA_FACTOR"]

#: σ [m] of an EXIF GPS position that states none: a phone's fix outdoors (an assumption; set gps_sigma_m).
DEFAULT_GPS_SIGMA_M = 10.0
#: relative σ of c from FocalLength × FocalPlaneXResolution (a nominal focal length, not a calibration).
FOCAL_SIGMA = 0.02
#: σ of the principal point of a camera that is not calibrated, relative to the image width: u0 = W/2 ± 2 % W
#: (an assumption: the two phone photos of examples/real_photos whose u fit a camera, Nürnberg and Frankfurt,
#: fitted at their stated positions put u0 at −2.3 % and +0.9 % of the width from the centre, docs/validation.md).
PRINCIPAL_POINT_SIGMA = 0.02
#: σ of a GPS altitude as a multiple of the fix's horizontal σ (GNSS heights are 1.5–2 times worse than
#: positions); the altitude is taken as EXIF defines it, above sea level, as a DEM's heights are.
GPS_ALTITUDE_SIGMA_FACTOR = 2.0
#: diagonal of the 24 × 36 mm frame [mm]
FULL_FRAME_DIAGONAL = math.hypot(24.0, 36.0)

# tags (CIPA DC-008-2019): IFD0, the Exif IFD and the GPS IFD
_ORIENTATION, _MAKE, _MODEL, _DATETIME = 0x0112, 0x010F, 0x0110, 0x0132
_EXIF_IFD, _GPS_IFD = 0x8769, 0x8825
_FOCAL, _FOCAL_35, _PLANE_X, _PLANE_UNIT, _PIXEL_X = 0x920A, 0xA405, 0xA20E, 0xA210, 0xA002
_DATETIME_ORIGINAL = 0x9003
_LAT_REF, _LAT, _LON_REF, _LON, _ALT_REF, _ALT = 1, 2, 3, 4, 5, 6
_DIR_REF, _DIR, _H_ERROR = 16, 17, 31
#: millimetres per FocalPlaneResolutionUnit (2 inch, 3 cm, 4 mm, 5 µm)
_UNIT_MM = {2: 25.4, 3: 10.0, 4: 1.0, 5: 1e-3}


@dataclass(frozen=True)
class ExifInfo:
    """The EXIF of one photo, as far as locating it goes; None where the file says nothing.

    ``width`` × ``height`` [px] are those of the displayed image (``orientation`` applied: 5–8 turn
    it by 90°); ``principal_distance`` c and its σ [px] with ``principal_distance_source`` saying
    which tags gave it; ``lon``, ``lat`` [°] (WGS 84), ``altitude`` [m]; ``gps_sigma_m`` from
    ``GPSHPositioningError``; ``image_direction_deg`` a compass bearing, ``image_direction_ref``
    "T" (true north) or "M" (magnetic).
    """

    path: str
    width: int
    height: int
    orientation: int = 1
    make: str | None = None
    model: str | None = None
    datetime: str | None = None
    focal_mm: float | None = None
    focal_35mm: float | None = None
    principal_distance: float | None = None
    principal_distance_sigma: float | None = None
    principal_distance_source: str | None = None
    lon: float | None = None
    lat: float | None = None
    altitude: float | None = None
    gps_sigma_m: float | None = None
    image_direction_deg: float | None = None
    image_direction_ref: str | None = None

    @property
    def principal_point(self):
        """u0 [px]: the centre of the displayed image, W/2."""
        return self.width / 2

    @property
    def has_gps(self):
        return self.lon is not None and self.lat is not None

    def summary(self):
        """What ``adjust exif`` prints: one line per fact."""
        lines = [f"{self.path}: {self.width} × {self.height} px as displayed (EXIF orientation {self.orientation}"
                 f"{', turned by 90°' if self.orientation in (5, 6, 7, 8) else ''})"]
        if self.make or self.model:
            lines.append(f"camera        {' '.join(v for v in (self.make, self.model) if v)}")
        if self.datetime:
            lines.append(f"taken         {self.datetime}")
        if self.principal_distance is not None:
            lines.append(f"focal length  {self.principal_distance_source}: principal distance c = "
                         f"{self.principal_distance:.1f} ± {self.principal_distance_sigma:.1f} px, u0 = "
                         f"{self.principal_point:g} px (the image centre): camera = \"calibrated\" can use them")
        else:
            lines.append("focal length  — (no FocalLength with FocalPlaneXResolution, no FocalLengthIn35mmFilm): "
                         "a projective camera")
        if self.has_gps:
            sigma = f" ± {self.gps_sigma_m:g} m (GPSHPositioningError)" if self.gps_sigma_m is not None else \
                " (no σ given: GPSHPositioningError absent)"
            altitude = "" if self.altitude is None else f", altitude {self.altitude:.1f} m"
            lines.append(f"GPS           lat {self.lat:.6f}°, lon {self.lon:.6f}°{sigma}{altitude}")
        else:
            lines.append("GPS           — (no GPSLatitude/GPSLongitude)")
        if self.image_direction_deg is not None:
            north = {"T": "true north", "M": "magnetic north"}.get(self.image_direction_ref, "north, reference unstated")
            lines.append(f"direction     GPSImgDirection {self.image_direction_deg:.1f}° (from {north})")
        return "\n".join(lines) + "\n"

    def to_dict(self):
        out = asdict(self)
        out["principal_point"] = self.principal_point
        return out

    @classmethod
    def from_dict(cls, data, where="exif"):
        """The ExifInfo a :meth:`to_dict` wrote (the page keeps the EXIF the server read from its photo);
        ProblemError naming the field that is no such value."""
        from dataclasses import fields

        if not isinstance(data, dict):
            raise ProblemError(f"{where}: expected the EXIF as an object")
        values = {}
        for item in fields(cls):
            value = data.get(item.name)
            name = f"{where}.{item.name}"
            if item.name in ("width", "height", "orientation"):
                if isinstance(value, bool) or not isinstance(value, int) or value < 1 or \
                        item.name == "orientation" and value > 8 or value > 10 ** 6:
                    raise ProblemError(f"{name}: expected a whole number of pixels, got {str(value)[:40]}")
            elif item.name == "path" or item.type == "str | None":
                if value is not None and not isinstance(value, str) or item.name == "path" and not value:
                    raise ProblemError(f"{name}: expected a text, got {value!r}"[:200])
                if value is not None and refusal(value) is not None:
                    raise ProblemError(f"{name}: {refusal(value)}")
            elif value is not None and (isinstance(value, bool) or not isinstance(value, (int, float))
                                        or isinstance(value, int) and not -1e308 < value < 1e308
                                        or not math.isfinite(value)):
                raise ProblemError(f"{name}: expected a finite number, got {str(value)[:40]}")
            values[item.name] = float(value) if isinstance(value, int) and item.type == "float | None" else value
        return cls(**values)


def _number(value):
    """A rational, int or float tag value as a float; None if it is no finite number."""
    try:
        number = float(value)
    except (TypeError, ValueError, ZeroDivisionError):
        return None
    return number if math.isfinite(number) else None


def _text(value):
    if isinstance(value, bytes):
        value = value.decode("ascii", "replace")
    return value.strip("\x00 ").strip() or None if isinstance(value, str) else None


def _degrees(dms, ref, negative):
    """Degrees from the (degrees, minutes, seconds) rationals and the N/S or E/W reference."""
    try:
        d, m, s = (_number(v) for v in dms)
    except (TypeError, ValueError):
        return None
    if None in (d, m, s):
        return None
    value = d + m / 60 + s / 3600
    return -value if _text(ref) == negative else value


def _principal_distance(exif, stored_width, width, height):
    """(c, σ, source) [px] from the focal-length tags (module docstring), or (None, None, None)."""
    focal, focal_35 = _number(exif.get(_FOCAL)), _number(exif.get(_FOCAL_35))
    resolution, unit = _number(exif.get(_PLANE_X)), exif.get(_PLANE_UNIT, 2)
    if focal and focal > 0 and resolution and resolution > 0 and unit in _UNIT_MM:
        stored = _number(exif.get(_PIXEL_X))
        rescale = stored_width / stored if stored and stored > 0 else 1.0
        c = focal * resolution / _UNIT_MM[unit] * rescale
        return c, FOCAL_SIGMA * c, (f"FocalLength {focal:g} mm × FocalPlaneXResolution {resolution:g} px per "
                                    f"{ {2: 'inch', 3: 'cm', 4: 'mm', 5: 'µm'}[unit]}")
    if focal_35 and focal_35 > 0:
        diagonal = focal_35 * math.hypot(width, height) / FULL_FRAME_DIAGONAL
        along_width = focal_35 * max(width, height) / 36.0
        rounding = diagonal / focal_35 / math.sqrt(12)
        sigma = math.hypot(rounding, (diagonal - along_width) / 2)
        return diagonal, sigma, f"FocalLengthIn35mmFilm {focal_35:g} mm (on the diagonal)"
    return None, None, None


def read_exif(path):
    """The :class:`ExifInfo` of an image file; ProblemError naming the file if it is no readable image."""
    return exif_from_head(image_head(path), path)   # a regular file, and of a JPEG only its head: not the pixels


def exif_from_head(head, path):
    """The :class:`ExifInfo` of an image's first bytes (a JPEG's first MiB holds its EXIF and size: a page
    sends no more), ``path`` its name in messages and in the result."""
    from PIL import Image, UnidentifiedImageError
    try:
        with Image.open(io.BytesIO(head)) as image:
            stored_width, stored_height = image.size
            tags = image.getexif()
            exif = dict(tags.get_ifd(_EXIF_IFD))
            gps = dict(tags.get_ifd(_GPS_IFD))
            base = dict(tags)
    except Image.DecompressionBombError as exc:
        raise ProblemError(f"{path}: {exc}") from None
    except (UnidentifiedImageError, OSError, ValueError, SyntaxError, EOFError) as exc:
        raise ProblemError(f"{path}: cannot read the image's EXIF ({exc})") from None
    orientation = base.get(_ORIENTATION, 1)
    orientation = orientation if orientation in range(1, 9) else 1
    turned = orientation in (5, 6, 7, 8)
    width, height = (stored_height, stored_width) if turned else (stored_width, stored_height)
    c, sigma, source = _principal_distance(exif, stored_width, width, height)
    lat = _degrees(gps.get(_LAT, ()), gps.get(_LAT_REF), "S") if _LAT in gps else None
    lon = _degrees(gps.get(_LON, ()), gps.get(_LON_REF), "W") if _LON in gps else None
    if lat is not None and not -90 <= lat <= 90 or lon is not None and not -180 <= lon <= 180:
        lat = lon = None
    altitude = _number(gps.get(_ALT))
    if altitude is not None and gps.get(_ALT_REF) in (1, b"\x01"):
        altitude = -altitude
    error = _number(gps.get(_H_ERROR))
    direction = _number(gps.get(_DIR))
    return ExifInfo(path=str(path), width=width, height=height, orientation=orientation,
                    make=_text(base.get(_MAKE)), model=_text(base.get(_MODEL)),
                    datetime=_text(exif.get(_DATETIME_ORIGINAL, base.get(_DATETIME))),
                    focal_mm=_number(exif.get(_FOCAL)), focal_35mm=_number(exif.get(_FOCAL_35)),
                    principal_distance=c, principal_distance_sigma=sigma, principal_distance_source=source,
                    lon=lon, lat=lat, altitude=altitude,
                    gps_sigma_m=error if error is not None and error > 0 else None,
                    image_direction_deg=None if direction is None else direction % 360.0,
                    image_direction_ref=_text(gps.get(_DIR_REF)))


# ------------------------------------------------------------------ problem files
#: the fields of a ``[[photos]]`` entry this module reads (``exif`` the image's path, relative to the file)
EXIF_FIELDS = ("exif", "gps_sigma_m", "gps_prior_sigma_m")


@dataclass(frozen=True)
class PhotoExif:
    """A photo's EXIF as the problem uses it: the tags, the GPS σ [m] and where it came from,
    whether the GPS is a prior of the station (``gps_prior_sigma_m``) and whether c, u0 came from EXIF."""

    info: ExifInfo
    gps_sigma_m: float
    gps_sigma_source: str
    prior: bool
    calibrated: bool
    #: a frame photo without an EXIF focal length: its principal point put at the image centre to a σ
    #: (:data:`PRINCIPAL_POINT_SIGMA` · W), c estimated
    centred: bool = False

    @property
    def principal_point_sigma(self):
        """σ [px] of u0 = W/2 given to a camera calibrated from EXIF."""
        return PRINCIPAL_POINT_SIGMA * self.info.width


def apply_exif(rd, data, georeference, base, images=None):
    """Read the ``exif`` of each photo of a (plane) problem mapping.

    A ``camera = "calibrated"`` photo without ``focal`` and ``u0`` takes them from EXIF, and so does a
    ``camera = "frame"`` photo without ``focal``, ``u0``, ``v0`` whose EXIF has a focal length (v0 = H/2):
    as priors with their σ (``sigma_focal`` …), not as constants; such a frame photo without a focal length
    in its EXIF gets the principal point (W/2, H/2) to the same σ, c estimated; a photo
    with ``gps_prior_sigma_m`` adds a ``[[positions]]`` fix of its station at the EXIF GPS (in the
    problem's plane: it must be geographic) and, with an altitude, the station's ``z`` = GPSAltitude ±
    :data:`GPS_ALTITUDE_SIGMA_FACTOR` × its σ (unless the file gives the station a height).  Returns ``(data, {photo index: PhotoExif})``: a copy
    without the EXIF fields, which :func:`adjust.problem.file.from_dict` validates as usual.
    ``base`` None: no file may be named (``adjust serve`` reads no file the user did not give it), unless
    ``images`` (``{name: the image's first bytes}``: the photos the page's user chose) holds it.
    """
    photos = data.get("photos")
    if not isinstance(photos, list) or not any(isinstance(e, dict) and set(EXIF_FIELDS) & set(e) for e in photos):
        return data, {}
    out, used, positions, altitudes = dict(data), {}, [], {}
    out["photos"] = []
    for i, entry in enumerate(photos):
        if not isinstance(entry, dict) or not set(EXIF_FIELDS) & set(entry):
            out["photos"].append(entry)
            continue
        where = f"photos[{i}]"
        entry = dict(entry)
        if "exif" not in entry:
            rd.fail(where, f"{', '.join(k for k in EXIF_FIELDS[1:] if k in entry)} given without exif "
                           f"(the photo's image file)")
        name = rd.text(entry.pop("exif"), f"{where}.exif")
        if base is None and images is not None:
            if name not in images:
                rd.fail(f"{where}.exif", f"choose the photo {name} on the page: its EXIF is read from the photo")
            info = images[name]
        elif base is None:
            rd.fail(f"{where}.exif", "a problem read here may not name a file: the photo's EXIF must come from "
                                     "the photo itself")
        else:
            info = read_exif(base / name)
        prior_sigma = entry.pop("gps_prior_sigma_m", None)
        check_sigma = entry.pop("gps_sigma_m", None)
        if prior_sigma is not None and check_sigma is not None:
            rd.fail(where, "give gps_prior_sigma_m (the GPS as a prior) or gps_sigma_m (a check only), not both")
        sigma, source = info.gps_sigma_m, "EXIF GPSHPositioningError"
        if prior_sigma is not None or check_sigma is not None:
            key = "gps_prior_sigma_m" if prior_sigma is not None else "gps_sigma_m"
            sigma, source = rd.number(prior_sigma if prior_sigma is not None else check_sigma, f"{where}.{key}",
                                      positive=True), f"the problem's {key}"
        elif sigma is None:
            sigma, source = DEFAULT_GPS_SIGMA_M, "assumed: no gps_sigma_m, no GPSHPositioningError"
        calibrated = entry.get("camera") == "calibrated" and "focal" not in entry and "u0" not in entry
        centred = False
        framed = entry.get("camera") == "frame" and not {"focal", "u0", "v0"} & set(entry) \
            and info.principal_distance is not None
        if framed:          # a frame camera from EXIF: c, u0 and v0 = H/2 (v up from the bottom row) as priors
            entry["focal"], entry["u0"], entry["v0"] = info.principal_distance, info.principal_point, info.height / 2
            entry["sigma_focal"] = info.principal_distance_sigma
            entry["sigma_u0"] = entry["sigma_v0"] = PRINCIPAL_POINT_SIGMA * info.width
            calibrated = True
        elif entry.get("camera") == "frame" and not {"focal", "u0", "v0"} & set(entry):
            # no focal length: c is estimated, but the principal point of an uncropped photo is near its centre
            entry["u0"], entry["v0"] = info.principal_point, info.height / 2
            entry["sigma_u0"] = entry["sigma_v0"] = PRINCIPAL_POINT_SIGMA * info.width
            centred = True
        elif calibrated:
            if info.principal_distance is None:
                rd.fail(f"{where}.exif", f"{name} gives no focal length (FocalLength with FocalPlaneXResolution, "
                                         f"or FocalLengthIn35mmFilm): give focal and u0, or camera = "
                                         f"\"projective\"")
            entry["focal"], entry["u0"] = info.principal_distance, info.principal_point
            # known to the EXIF's σ, not exactly: (c, u0) a stochastic block (a prior), not a constant
            entry["sigma_focal"] = info.principal_distance_sigma
            entry["sigma_u0"] = PRINCIPAL_POINT_SIGMA * info.width
        if prior_sigma is not None:
            if georeference is None:
                rd.fail(f"{where}.gps_prior_sigma_m", "the EXIF GPS is a lon/lat: the problem must be geographic "
                                                      "(landmarks in lonlat, or a crs)")
            if not info.has_gps:
                rd.fail(f"{where}.gps_prior_sigma_m", f"{name} has no GPS position")
            xy = georeference.from_wgs84([[info.lon, info.lat]])[0]
            k = float(georeference.scale(xy)[0])
            positions.append({"point": entry.get("station"), "xy": xy.tolist(), "sigma": k * sigma})
            if info.altitude is not None:
                altitudes[entry.get("station")] = (info.altitude, GPS_ALTITUDE_SIGMA_FACTOR * sigma)
        used[i] = PhotoExif(info, sigma, source, prior_sigma is not None, calibrated, centred)
        out["photos"].append(entry)
    if positions:
        given = data.get("positions", [])
        out["positions"] = (given if isinstance(given, list) else []) + positions
    if altitudes:
        out["stations"] = _with_altitudes(data.get("stations"), altitudes)
    return out, used


def _with_altitudes(stations, altitudes):
    """The ``[[stations]]`` entries with each station's EXIF GPS altitude as ``z`` ± ``sigma_z`` (a prior),
    unless the file gives the station a height already (``z``, ``z0`` or ``above_ground``)."""
    entries = list(stations) if isinstance(stations, list) else []
    named = {e["id"]: i for i, e in enumerate(entries) if isinstance(e, dict) and isinstance(e.get("id"), str)}
    for station, (altitude, sigma) in altitudes.items():
        if station in named:
            entry = entries[named[station]]
            if not {"z", "z0", "above_ground"} & set(entry):
                entries[named[station]] = {**entry, "z": altitude, "sigma_z": sigma}
        else:
            entries.append({"id": station, "z": altitude, "sigma_z": sigma})
    return entries
