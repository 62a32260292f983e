"""The photo-location problem: its data, read and validated once, at the boundary.

A problem file (TOML, or JSON of the same structure) holds::

    title = "…"                       # optional
    sigma0 = 1.0                      # optional a-priori σ0
    datum = "inner"                   # optional: a free survey network in the inner-constraint datum
    datum_points = ["A", "B"]         # optional with it: the points whose minimum norm fixes it (default all)
    [[landmarks]]                     # map points, metres, x east, y north (a survey network may have none)
    id = "A"
    xy = [-2691.0, -1631.0]
    sigma = 3.0                       # or cov = [[…], […]] or fixed = true
    [[photos]]
    id = "photo1"
    station = "X"                     # photos naming one station share it
    camera = "projective"             # or "calibrated" (needs focal, u0)
    sigma = 2.0                       # or cov = n×n in the order of u's keys
    u = { A = 66.0, B = 216.0, … }    # image coordinates, growing to the right
    [[stations]]                      # optional
    id = "X"
    xy0 = [-3900.0, -1850.0]          # initial value
    [[landmark_covariance]]           # optional: landmarks correlated with each other
    ids = ["A", "B"]                  # these landmarks give no sigma/cov of their own
    cov = [[…4×4…]]                   # order x_A, y_A, x_B, y_B (m²)

A photo may give ``exif = "photo.jpg"`` (its image, relative to the problem file): a calibrated
camera without ``focal`` and ``u0`` takes them from EXIF, ``gps_prior_sigma_m = 10`` makes the EXIF
GPS a prior of the station, ``gps_sigma_m`` sets the σ of the check beside the solution
(:mod:`adjust.problem.exif`).

Geographic problems (:mod:`adjust.problem.crs`): ``crs = "EPSG:25831"`` at the top makes
every ``xy`` / ``xy0`` a coordinate of that CRS; a landmark may give
``lonlat = [lon, lat]`` (WGS 84) instead of ``xy`` (or ``latlon = [lat, lon]``, the order web maps copy),
a station ``lonlat0`` (``latlon0``).  The
problem is then solved in a local transverse Mercator (``Problem.georeference``).

Every check names the file and the field (``landmarks[2].xy``); after loading,
the rest of the program trusts the data.  Numbers are finite, their magnitudes within
[:data:`SMALLEST`, :data:`LARGEST`] (so that their squares and products stay normal floats), and a
coordinate is representable to its own σ (its float spacing below the σ); tuples and numpy arrays are
taken wherever a list is, nesting is limited to :data:`MAX_DEPTH` levels.
"""

from __future__ import annotations

import hashlib
import json
import math
import tomllib
import os
from collections.abc import Mapping
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np

from adjust.errors import ProblemError
from adjust.engine.covariance import (block as covariance_block, dense, smallest_variance, subset as covariance_subset,
                                      variances)
from adjust.models.rotation import ANGLE_LABELS, ATTITUDES
from adjust.problem.survey import (HEIGHT_KINDS, SECTIONS, SPACE_KINDS, SurveyCluster, parse_correlations,
                                   parse_instruments, parse_survey)
from adjust.problem.inputs import regular_file
from adjust.problem.text import refusal

if TYPE_CHECKING:
    from adjust.problem.dem import PlaneSurface
    from adjust.problem.exif import PhotoExif
    from adjust.problem.survey import Instrument, SurveyObservations

__all__ = ["Landmark", "LandmarkCovariance", "Photo", "Station", "Problem", "load", "loads", "parse", "from_dict",
           "CAMERAS",
           "camera_unknowns", "Reader", "LARGEST", "SMALLEST", "MAX_DEPTH"]

#: Largest magnitude of a number in a problem: its square, and products of two such numbers, stay finite.
LARGEST = 1e150
#: Smallest magnitude of a positive number (a σ, a focal length): its square stays a normal float.
SMALLEST = 1e-150
#: Deepest nesting of tables and lists a problem may have (a real one has four levels).
MAX_DEPTH = 32
#: Float spacing relative to a value: np.spacing(x) ≤ SPACING·|x| for normal floats.
SPACING = float(np.finfo(float).eps)

#: Camera types: one-dimensional (u only) projective or calibrated, and the tilted 3-D "frame" (u, v).
CAMERAS = ("projective", "calibrated", "frame")
#: Relative asymmetry |m − mᵀ| of a covariance matrix in a problem file beyond which it is rejected.
SYMMETRY = 1e-12


def camera_unknowns(photo):
    """Camera parameters the photo adds: 3 (projective), 1 (calibrated), 3–7 (frame: attitude,
    interior unless calibrated, k₁ if ``distortion``)."""
    if photo.camera == "frame":
        interior = 0 if photo.focal is not None else 1 if photo.principal_point_covariance is not None else 3
        return 3 + interior + (1 if photo.distortion else 0)
    return {"projective": 3, "calibrated": 1}[photo.camera]


@dataclass(frozen=True)
class Landmark:
    """A map point: ``xy`` [m] with a-priori covariance ``covariance`` (None if fixed)."""

    id: str
    xy: np.ndarray
    covariance: np.ndarray | None
    #: height [m] (needed by frame photos) and its a-priori variance (None: the height is fixed)
    z: float | None = None
    z_variance: float | None = None
    #: what the landmark is, as the file names it ("" when not given); written to every output
    name: str = ""
    #: the file gave no σ: ``covariance`` is the default of a web-map point (:mod:`adjust.problem.defaults`)
    sigma_default: bool = False
    #: the height is unknown (the file's ``z0``): ``z`` is its start, and it is estimated without a prior
    z_free: bool = False

    @property
    def fixed(self) -> bool:
        return self.covariance is None


@dataclass(frozen=True)
class LandmarkCovariance:
    """A joint a-priori covariance of several landmarks (2n × 2n, order x₁, y₁, x₂, y₂, …) [m²], or of several
    points' heights (n × n, ``[[height_covariance]]``)."""

    name: str              # "landmark_covariance[k]", as in the file
    ids: tuple
    covariance: np.ndarray


@dataclass(frozen=True)
class Photo:
    """One photograph: image coordinates ``u`` of named landmarks.

    ``landmarks`` and ``u`` are in the file's order; ``u_covariance`` is Σ_u as
    the file gave it: an m × m matrix (``cov``), or its diagonal σ_i² for
    uncorrelated image coordinates (``sigma``; no m × m array for a photo of
    many landmarks, see :mod:`adjust.engine.covariance`).  ``focal`` (principal
    distance c) and ``principal_point`` (u0) are set for a calibrated camera only.
    """

    id: str
    station: str
    camera: str
    landmarks: tuple
    u: np.ndarray
    u_covariance: np.ndarray
    focal: float | None = None
    principal_point: float | None = None
    #: frame photos: the vertical image coordinates (up), v0, and whether k₁ is estimated;
    #: ``covariance`` is then 2n × 2n in the order u₁, v₁, u₂, v₂, …
    v: np.ndarray | None = None
    principal_point_v: float | None = None
    distortion: bool = False
    #: frame photos: the convention the attitude is reported in (:data:`adjust.models.rotation.ATTITUDES`)
    #: and its start [rad] in that convention (None: from the closed-form resection)
    attitude: str = "heading-pitch-roll"
    attitude0: np.ndarray | None = None
    #: what the photo shows, as the file names it ("" when not given)
    name: str = ""
    #: a calibrated camera known only to a σ: the a-priori covariance of (c, u0) — 1-D photos — or of
    #: (c, u0, v0) — frame photos — [units of u²]; None: ``focal`` and the principal point are held
    interior_covariance: np.ndarray | None = None
    #: how the default σ of the image coordinates was made ("" when the file gave ``sigma`` or ``cov``;
    #: :mod:`adjust.problem.defaults`)
    sigma_default: str = ""
    #: frame photos: whether the model bends the landmarks' heights by the Earth's curvature and refraction
    #: (:data:`adjust.models.tilted.EARTH_CURVATURE`; false: a plane world, as aerial textbook cases)
    earth_curvature: bool = True
    #: the photo's EXIF as the problem uses it (:class:`adjust.problem.exif.PhotoExif`; None: no ``exif``)
    exif: PhotoExif | None = None
    #: frame photos with c free: the 2 × 2 a-priori covariance of the principal point (u0, v0) =
    #: (``principal_point``, ``principal_point_v``) [units of u²] — a pseudo-observation of the interior
    #: block's u0, v0 — or None (no prior: the principal point free with c, or held with it)
    principal_point_covariance: np.ndarray | None = None

    @property
    def n_observations(self) -> int:
        return len(self.landmarks) * (2 if self.camera == "frame" else 1)

    @property
    def covariance(self):
        """Σ_u as an m × m matrix (made on each call when the file gave ``sigma``)."""
        return dense(self.u_covariance)

    @property
    def variances(self):
        """σ_i² of the image coordinates (the diagonal of Σ_u)."""
        return variances(self.u_covariance)

    def covariance_block(self, rows):
        """Σ_u[rows, rows] (image coordinates by position), without forming Σ_u."""
        return covariance_block(self.u_covariance, rows)

    @property
    def interior_status(self):
        """(status, prior covariance) of the camera's interior block: free without ``focal`` (a projective or a
        free frame camera), fixed with it, stochastic with its σ as well (``sigma_focal`` …, an EXIF focal)."""
        from adjust.engine.parameters import FIXED, FREE, STOCHASTIC
        if self.focal is None:
            return FREE, None
        if self.interior_covariance is None:
            return FIXED, None
        return STOCHASTIC, self.interior_covariance

    def select(self, rows):
        """This photo with only the landmarks at positions ``rows`` (their u, v and block of Σ_u)."""
        rows = np.asarray(rows, dtype=np.intp)
        coordinates = np.column_stack([2 * rows, 2 * rows + 1]).ravel() if self.camera == "frame" else rows
        return replace(self, landmarks=tuple(self.landmarks[i] for i in rows), u=self.u[rows],
                       u_covariance=covariance_subset(self.u_covariance, coordinates),
                       v=None if self.v is None else self.v[rows])


@dataclass(frozen=True)
class Station:
    """A camera station; ``xy0`` an optional initial value [m]; ``z`` a known height (with ``z_variance``: known
    to a σ, a prior) or ``z0`` a start."""

    id: str
    xy0: np.ndarray | None = None
    z: float | None = None
    z0: float | None = None
    #: the place, as the file names it ("" when not given)
    name: str = ""
    #: the camera's height above the DEM's ground [m] and its variance [m²], observed (``above_ground``,
    #: ``sigma_above_ground``; :mod:`adjust.models.terrain`); None: the height is not tied to the terrain
    above_ground: float | None = None
    above_ground_variance: float | None = None
    #: the variance [m²] of ``z`` (``sigma_z``: a height known to a σ, e.g. a GPS altitude); None: z is held
    z_variance: float | None = None


@dataclass(frozen=True)
class Problem:
    """A validated photo-location problem.

    Examples
    --------
    From the root of a clone of the repository (its ``examples/`` folder is not installed):

    >>> import adjust
    >>> problem = adjust.load("examples/barcelona_port.toml")
    >>> problem.title
    "Example 1: port of Barcelona from the Mirador de l'Alcalde"
    >>> [photo.id for photo in problem.photos_of("mirador")]
    ['photo1']
    """

    landmarks: dict[str, Landmark]
    photos: tuple[Photo, ...]
    stations: dict[str, Station]
    sigma0: float = 1.0
    title: str = ""
    source: str = "<problem>"
    #: SHA-256 (hex) of the bytes of the file the problem was read from ("" when not read from a file): which
    #: input a result came from (``source_sha256`` in its JSON; ``adjust batch`` decides "done before" by it)
    source_sha256: str = ""
    #: survey observations (:mod:`adjust.problem.survey`)
    survey: tuple[SurveyObservations, ...] = ()
    #: correlated clusters of survey observations (``[[correlations]]``)
    survey_clusters: tuple[SurveyCluster, ...] = ()
    #: joint covariances of correlated landmarks (their ``Landmark.covariance`` is the marginal 2×2 block)
    landmark_covariances: tuple[LandmarkCovariance, ...] = ()
    #: joint covariances of observed heights (``[[height_covariance]]``, n × n over the points' z; their
    #: ``z_variance`` is the marginal)
    height_covariances: tuple[LandmarkCovariance, ...] = ()
    #: :class:`~adjust.problem.crs.Georeference` of a problem given with ``crs`` or ``lonlat`` (None: a plane)
    georeference: Any = None
    #: distance instruments ``{id: Instrument}`` (:mod:`adjust.problem.survey`)
    instruments: dict[str, Instrument] = field(default_factory=dict)
    #: "inner": a survey network without datum solved in the inner-constraint datum (:mod:`adjust.engine.datum`)
    datum: str | None = None
    #: what reading the file dropped, one line each (a ``.gkf``'s observations of unused points, as Gama drops them)
    notes: tuple = ()
    #: the points (ids) of the inner constraints — Gama's constrained points; empty: every adjusted point
    datum_points: tuple = ()
    #: the DEM the file names (``dem = …``; :class:`adjust.problem.dem.Terrain`), None without one
    terrain: Any = None
    #: the landmarks whose height came from that DEM (ids, in file order)
    terrain_heights: tuple = ()

    @property
    def surface(self) -> PlaneSurface | None:
        """The DEM as a function of the problem's plane (:class:`adjust.problem.dem.PlaneSurface`); None without."""
        if self.terrain is None:
            return None
        from adjust.problem.dem import PlaneSurface
        return PlaneSurface(self.terrain, self.georeference)

    def photos_of(self, station: str) -> list[Photo]:
        """Photos taken from ``station``."""
        return [p for p in self.photos if p.station == station]


def load(path: str | os.PathLike[str]) -> Problem:
    """Read and validate a problem file (``.toml``, ``.json``, or GNU Gama's ``.gkf``: :mod:`adjust.problem.gama`).

    Raises
    ------
    ProblemError
        With a one-line message naming the file and the field.

    Examples
    --------
    From the root of a clone of the repository (its ``examples/`` folder is not installed):

    >>> import adjust
    >>> problem = adjust.load("examples/barcelona_port.toml")
    >>> len(problem.landmarks), [photo.id for photo in problem.photos], list(problem.stations)
    (5, ['photo1'], ['mirador'])
    """
    file: Path = regular_file(path)
    name = str(file)
    try:
        text = file.read_bytes()
    except FileNotFoundError:
        raise ProblemError(f"{name}: no such file") from None
    except OSError as exc:
        raise ProblemError(f"{name}: cannot read ({exc.strerror})") from None
    kind = {".json": "json", ".gkf": "gkf"}.get(file.suffix.lower(), "toml")
    return loads(text, name, kind, base=file.parent)


def loads(text, source="<problem>", kind="toml", base=None, files=True, images=None):
    """Read and validate a problem file's text (bytes or str), as :func:`load` does with a file's.

    ``kind`` is "toml", "json" or "gkf"; ``source`` names the problem in messages; ``base``, ``files``, ``images`` as
    in :func:`from_dict`.  ``adjust serve`` parses the page's problem with it (``files=False``), so the
    page and ``adjust solve`` read the same text the same way.  ``source_sha256`` is the SHA-256 of the
    text's bytes (a str as UTF-8): of the file, or of the page's problem file as its export writes it.
    """
    notes = []
    if kind == "gkf":
        from adjust.problem.gama import gkf_to_dict

        mapping, notes = gkf_to_dict(text, source)
    else:
        mapping = parse(text, source, kind)
    problem = replace(from_dict(mapping, source=source, base=base, files=files, images=images), notes=tuple(notes))
    data = text if isinstance(text, bytes) else text.encode("utf-8", "surrogatepass")
    return replace(problem, source_sha256=hashlib.sha256(data).hexdigest())


def parse(text, source="<problem>", kind="toml"):
    """The mapping of a problem file's text (bytes or str; a byte-order mark dropped), not yet validated:
    :func:`loads` and the page read a file's text with it; ProblemError naming ``source`` when it is no TOML
    or JSON (or holds a number beyond what Python converts)."""
    name = source
    try:
        decoded = text.decode("utf-8-sig") if isinstance(text, bytes) else text.removeprefix("\ufeff")
        if kind == "json":
            data = json.loads(decoded)
        else:
            data = tomllib.loads(decoded)
    except RecursionError:
        raise ProblemError(f"{name}: nested more deeply than a problem file can be (at most {MAX_DEPTH} levels)") \
            from None
    except UnicodeDecodeError:
        raise ProblemError(f"{name}: not a text file (UTF-8 expected)") from None
    except json.JSONDecodeError as exc:
        raise ProblemError(f"{name}: invalid JSON: {exc.msg} at line {exc.lineno}") from None
    except tomllib.TOMLDecodeError as exc:
        raise ProblemError(f"{name}: invalid TOML: {exc}") from None
    except ValueError as exc:     # an integer of more digits than Python converts (sys.get_int_max_str_digits)
        raise ProblemError(f"{name}: a number beyond what a problem file can hold ({str(exc).split(';')[0]})") \
            from None
    return data


class Reader:
    """Typed access to a nested mapping, with errors that name the field."""

    def __init__(self, source):
        self.source = source

    def fail(self, where, message):
        raise ProblemError(f"{self.source}: {where}: {message}")

    def table(self, value, where):
        if not isinstance(value, dict):
            self.fail(where, f"expected a table, got {_show(value)}")
        return value

    def keys(self, table, where, required, optional):
        missing = [k for k in required if k not in table]
        if missing:
            self.fail(where, f"missing field {missing[0]!r}")
        unknown = [k for k in table if k not in required and k not in optional]
        if unknown:
            allowed = ", ".join(sorted(set(required) | set(optional)))
            self.fail(f"{where}.{unknown[0]}", f"unknown field (allowed: {allowed})")

    def number(self, value, where, positive=False):
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            self.fail(where, f"expected a number, got {_show(value)}")
        try:
            value = float(value)
        except OverflowError:       # an int beyond the float range
            self.fail(where, f"expected a number of magnitude at most {LARGEST:g}, got {_show(value)}")
        if not math.isfinite(value):
            self.fail(where, f"expected a finite number, got {value}")
        if positive and value <= 0:
            self.fail(where, f"must be positive, got {value:g}")
        if abs(value) > LARGEST:
            self.fail(where, f"{value:g} is beyond the magnitude a computation can square ({LARGEST:g})")
        if positive and value < SMALLEST:
            self.fail(where, f"{value:g} is below the magnitude a computation can square ({SMALLEST:g})")
        return value

    def resolvable(self, values, covariance, where):
        """Fail unless the float spacing of the values is below their σ (the smallest σ of ``covariance``)."""
        if covariance is None:
            return
        if not np.all(np.isfinite(covariance)):
            return
        sigma = math.sqrt(max(smallest_variance(covariance), 0.0))
        largest = float(np.max(np.abs(values))) if np.size(values) else 0.0
        if SPACING * largest > sigma:
            self.fail(where, f"{largest:g} cannot be held to its σ {sigma:g}: floating point spaces numbers "
                             f"{SPACING * largest:.2g} apart there (subtract a local origin, or give a larger σ)")

    def text(self, value, where):
        if not isinstance(value, str) or not value:
            self.fail(where, f"expected a non-empty string, got {_show(value)}")
        return self.printable(value, where)

    def name(self, entry, where):
        """The optional ``name`` of a landmark, station or photo: a string ("" when absent)."""
        if "name" not in entry:
            return ""
        value = entry["name"]
        if not isinstance(value, str):
            self.fail(f"{where}.name", f"expected a string, got {_show(value)}")
        return self.printable(value, f"{where}.name")

    def printable(self, value, where):
        """``value`` if it holds no character a text may not (:func:`adjust.problem.text.refusal`)."""
        reason = refusal(value)
        if reason is not None:
            self.fail(where, reason)
        return value

    def vector(self, value, where, size):
        if not isinstance(value, list) or len(value) != size:
            self.fail(where, f"expected a list of {size} numbers, got {_show(value)}")
        return np.array([self.number(v, f"{where}[{i}]") for i, v in enumerate(value)])

    def matrix(self, value, where, size):
        if not isinstance(value, list) or len(value) != size:
            self.fail(where, f"expected a {size}×{size} matrix (list of {size} rows), got {_show(value)}")
        m = np.array([self.vector(row, f"{where}[{i}]", size) for i, row in enumerate(value)])
        if not np.allclose(m, m.T, rtol=SYMMETRY, atol=0):
            self.fail(where, "covariance matrix is not symmetric")
        eigenvalues = np.linalg.eigvalsh(m)
        if np.any(eigenvalues <= SMALLEST ** 2 / SPACING) or np.max(eigenvalues) > LARGEST:
            self.fail(where, "covariance matrix is not positive definite (or beyond the range a computation "
                             "can factor)")
        return m

    def covariance(self, table, where, size, allow_fixed, diagonal=False):
        """Σ from ``sigma`` (isotropic), ``cov`` (full) or ``fixed = true`` (None).

        With ``diagonal``, an isotropic Σ is returned as its diagonal (1-D, read-only).
        """
        given = [k for k in ("sigma", "cov", "fixed") if k in table]
        if "fixed" in table:
            if not allow_fixed:
                self.fail(f"{where}.fixed", "not allowed here")
            if not isinstance(table["fixed"], bool):
                self.fail(f"{where}.fixed", f"expected true or false, got {_show(table['fixed'])}")
            if not table["fixed"]:
                given.remove("fixed")
        if len(given) > 1:
            self.fail(where, f"give only one of {' / '.join(given)}")
        if not given:
            options = "'sigma', 'cov' or 'fixed = true'" if allow_fixed else "'sigma' or 'cov'"
            self.fail(where, f"missing field: give {options}")
        if given[0] == "sigma":
            sigma = self.number(table["sigma"], f"{where}.sigma", positive=True)
            covariance = np.full(size, sigma ** 2)
            if not diagonal:
                covariance = np.diag(covariance)
            covariance.flags.writeable = False          # the adjustment shares it, not copies it
            return covariance
        if given[0] == "cov":
            return self.matrix(table["cov"], f"{where}.cov", size)
        return None


def _plain(rd, value, where, depth):
    """``value`` with tuples and numpy arrays as lists and numpy scalars as Python numbers; nesting limited."""
    if depth > MAX_DEPTH:
        rd.fail(where, f"nested more deeply than a problem can be (at most {MAX_DEPTH} levels)")
    if isinstance(value, dict):
        return {k: _plain(rd, v, f"{where}.{k}", depth + 1) for k, v in value.items()}
    if isinstance(value, np.ndarray):
        value = value.tolist()
    if isinstance(value, (list, tuple)):
        return [_plain(rd, v, f"{where}[{i}]", depth + 1) for i, v in enumerate(value)]
    if isinstance(value, np.bool_):
        return bool(value)
    if isinstance(value, np.generic):
        return value.item()
    return value


def _show(value):
    text = repr(value)
    return text if len(text) <= 40 else text[:37] + "..."


def from_dict(data: Mapping[str, Any], source: str = "<problem>", base: str | os.PathLike[str] | None = None,
              files: bool = True, images: Mapping[str, Any] | None = None) -> Problem:
    """Validate a problem given as a mapping (the parsed file); see the module docstring.

    ``base`` is the folder a photo's ``exif`` path is relative to (default: the working directory);
    with ``files=False`` a problem that names a file (``exif``) is refused, unless ``images`` holds that
    photo's EXIF (``{name: ExifInfo}``: ``adjust serve`` passes those of the photos its page's user chose).

    Examples
    --------
    >>> import adjust
    >>> problem = adjust.from_dict({"landmarks": [{"id": c, "xy": [100.0 * i, 500.0 + 40 * i * i], "sigma": 1.0}
    ...                                           for i, c in enumerate("ABCDE")],
    ...                             "photos": [{"id": "p", "station": "s", "sigma": 0.5,
    ...                                         "u": {c: 100.0 * i for i, c in enumerate("ABCDE")}}]})
    >>> problem.photos[0].camera, problem.source
    ('projective', '<problem>')
    """
    rd = Reader(source)
    if isinstance(data, Mapping) and not data:
        raise ProblemError(f"{source}: holds no problem (an empty file, only comments, or {{}}): a problem file gives "
                           f"[[landmarks]] and [[photos]] or survey observations (docs/usage.md)")
    data = _plain(rd, data, "problem", 0)
    rd.table(data, "problem")
    georeference = None
    if "crs" in data or any(isinstance(e, dict) and ("lonlat" in e or "latlon" in e)
                            for e in _list_or_empty(data.get("landmarks"))):
        from adjust.problem.crs import georeference_problem
        data, georeference = georeference_problem(rd, data)   # xy in the local conformal plane from here on
    from adjust.problem.exif import apply_exif
    folder = None if not files else Path(base) if base is not None else Path.cwd()
    data, exif = apply_exif(rd, data, georeference, folder, images)
    terrain, terrain_heights = None, ()
    if "dem" in data:
        from adjust.problem.dem import apply_dem
        data, terrain, terrain_heights = apply_dem(rd, data, georeference, folder)   # landmarks without z: the DEM's
    # observed heights of stations (z with sigma_z) are observations too: a levelling network may be only those
    surveyed = any(k in data for k in SECTIONS + ("height_covariance",)) or any(
        isinstance(e, Mapping) and "sigma_z" in e for e in _list_or_empty(data.get("stations")))
    # a survey network may consist of stations only (a free network, or one held by [[positions]])
    rd.keys(data, "problem", required=() if surveyed else ("landmarks",),
            optional=("landmarks", "title", "sigma0", "stations", "photos", "instruments", "datum", "datum_points",
                      "correlations",
                      "landmark_covariance", "height_covariance") + SECTIONS)
    if "photos" not in data and not surveyed:
        rd.fail("problem", "missing field 'photos' (or survey observations: " + ", ".join(SECTIONS) +
                ", or stations' observed heights z with sigma_z)")
    title = rd.text(data["title"], "title") if "title" in data else ""
    sigma0 = rd.number(data["sigma0"], "sigma0", positive=True) if "sigma0" in data else 1.0

    landmarks = {}
    if "landmarks" in data and (not isinstance(data["landmarks"], list) or not data["landmarks"]):
        rd.fail("landmarks", "expected a non-empty array of tables [[landmarks]]")
    joint = _joint_ids(rd, data)
    for i, entry in enumerate(data.get("landmarks", [])):
        where = f"landmarks[{i}]"
        rd.table(entry, where)
        rd.keys(entry, where, required=("id", "xy"), optional=("sigma", "cov", "fixed", "name", "z", "sigma_z", "z0"))
        ident = rd.text(entry["id"], f"{where}.id")
        if ident in landmarks:
            rd.fail(f"{where}.id", f"duplicate landmark id {ident!r}")
        # no σ, no cov, not fixed, not in a joint covariance: the default of a web-map point
        sigma_default = ident not in joint and not any(k in entry for k in ("sigma", "cov", "fixed"))
        if ident in joint:
            given = [k for k in ("sigma", "cov", "fixed") if k in entry]
            if given:
                rd.fail(f"{where}.{given[0]}", f"landmark {ident!r} has its covariance in {joint[ident]}; "
                        f"give no {given[0]} here")
            covariance = np.full((2, 2), np.nan)   # the marginal block of the joint covariance, below
        elif sigma_default:
            covariance = _default_map_covariance()
        else:
            covariance = rd.covariance(entry, where, 2, allow_fixed=True)
        z = rd.number(entry["z"], f"{where}.z") if "z" in entry else None
        z_variance = None
        if "sigma_z" in entry:
            if z is None:
                rd.fail(f"{where}.sigma_z", "given without z")
            z_variance = rd.number(entry["sigma_z"], f"{where}.sigma_z", positive=True) ** 2
        elif z is not None and covariance is not None:
            if "sigma" not in entry and not sigma_default:
                rd.fail(where, "missing field 'sigma_z' (the σ of the height, needed with 'cov')")
            z_variance = covariance[0, 0]
        z_free = "z0" in entry          # a known position with an unknown height (e.g. a trig-heighted point)
        if z_free:
            if "z" in entry or "sigma_z" in entry:
                rd.fail(f"{where}.z0", "a start of an unknown height: give z0 or z (with sigma_z), not both")
            z, z_variance = rd.number(entry["z0"], f"{where}.z0"), None
        xy = rd.vector(entry["xy"], f"{where}.xy", 2)
        rd.resolvable(xy, covariance, f"{where}.xy")
        landmarks[ident] = Landmark(ident, xy, covariance, z, z_variance, rd.name(entry, where), sigma_default, z_free)
    landmark_covariances = _landmark_covariances(rd, data, landmarks)
    for block in landmark_covariances:
        for k, ident in enumerate(block.ids):
            marginal = block.covariance[2 * k:2 * k + 2, 2 * k:2 * k + 2].copy()
            old = landmarks[ident]
            landmarks[ident] = Landmark(ident, old.xy, marginal, old.z, old.z_variance, old.name, z_free=old.z_free)

    stations = {}
    if "stations" in data and not isinstance(data["stations"], list):
        rd.fail("stations", f"expected an array of tables [[stations]], got {_show(data['stations'])}")
    for i, entry in enumerate(data.get("stations", [])):
        where = f"stations[{i}]"
        rd.table(entry, where)
        rd.keys(entry, where, required=("id",), optional=("xy0", "name", "z", "sigma_z", "z0", "above_ground",
                                                          "sigma_above_ground"))
        ident = rd.text(entry["id"], f"{where}.id")
        if ident in stations:
            rd.fail(f"{where}.id", f"duplicate station id {ident!r}")
        xy0 = rd.vector(entry["xy0"], f"{where}.xy0", 2) if "xy0" in entry else None
        if "z" in entry and "z0" in entry:
            rd.fail(where, "give z (a known height) or z0 (a start), not both")
        z = rd.number(entry["z"], f"{where}.z") if "z" in entry else None
        z0 = rd.number(entry["z0"], f"{where}.z0") if "z0" in entry else None
        z_variance = None
        if "sigma_z" in entry:
            if z is None:
                rd.fail(f"{where}.sigma_z", "sigma_z needs z (the height it is the σ of)")
            z_variance = rd.number(entry["sigma_z"], f"{where}.sigma_z", positive=True) ** 2
        above = variance = None
        if "above_ground" in entry or "sigma_above_ground" in entry:
            for key in ("above_ground", "sigma_above_ground"):
                if key not in entry:
                    rd.fail(where, f"missing field {key!r} (a camera on the terrain needs above_ground and "
                                   f"sigma_above_ground)")
            if terrain is None:
                rd.fail(f"{where}.above_ground", "needs a DEM: give dem = \"terrain.tif\" at the top of the file")
            if z is not None:
                rd.fail(where, "give z (a known height) or above_ground (a height above the DEM), not both")
            above = rd.number(entry["above_ground"], f"{where}.above_ground")
            variance = rd.number(entry["sigma_above_ground"], f"{where}.sigma_above_ground", positive=True) ** 2
        stations[ident] = Station(ident, xy0, z, z0, rd.name(entry, where), above, variance, z_variance)

    photos = []
    if "photos" in data and (not isinstance(data["photos"], list) or not data["photos"]):
        rd.fail("photos", "expected a non-empty array of tables [[photos]]")
    for section in SECTIONS:
        if section in data and not isinstance(data[section], list):
            rd.fail(section, f"expected an array of tables [[{section}]]")
    seen: set[str] = set()
    for i, entry in enumerate(data.get("photos", [])):
        photo = _photo(rd, entry, f"photos[{i}]", landmarks, seen)
        photos.append(photo if i not in exif else replace(photo, exif=exif[i]))
    for photo in photos:
        stations.setdefault(photo.station, Station(photo.station))
    clash = sorted(set(stations) & set(landmarks))
    if clash:
        rd.fail("stations", f"{clash[0]!r} is both a station and a landmark")
    height_covariances, landmarks, stations = _height_covariances(rd, data, landmarks, stations)
    datum = data.get("datum")
    if datum is not None and datum != "inner":
        rd.fail("datum", f"expected 'inner' (inner constraints: a free network), got {_show(datum)}")
    datum_points = _datum_points(rd, data, datum, set(stations) | set(landmarks))
    instruments = parse_instruments(rd, data)
    survey = parse_survey(rd, data, set(stations) | set(landmarks), instruments)
    clusters = parse_correlations(rd, data, survey)
    for s in survey:          # a landmark whose height an observation sees needs one
        if s.kind in HEIGHT_KINDS + SPACE_KINDS:
            flat = [p for pts in s.points for p in pts if p in landmarks and landmarks[p].z is None]
            if flat:
                rd.fail(f"landmarks[{list(landmarks).index(flat[0])}]",
                        f"landmark {flat[0]!r} has no z, but {s.kind}s see its height: give z (held, or with "
                        f"sigma_z) or z0 (a start: its height is estimated)")
    used = {photo.station for photo in photos} | {p for s in survey for pts in s.points for p in pts} | \
        {sid for sid, st in stations.items() if st.z_variance is not None and st.xy0 is None}   # observed heights
    for i, ident in enumerate(stations):
        if ident not in used:
            named = sorted({photo.station for photo in photos})
            hint = f" (the photos name {', '.join(repr(n) for n in named)})" if named else ""
            rd.fail(f"stations[{i}].id", f"no photo and no observation uses station {ident!r}{hint}")
    problem = Problem(landmarks=landmarks, photos=tuple(photos), stations=stations,
                      sigma0=sigma0, title=title, source=source, survey=survey, survey_clusters=clusters,
                      landmark_covariances=landmark_covariances, height_covariances=height_covariances,
                      georeference=georeference,
                      instruments=instruments, datum=datum, datum_points=datum_points, terrain=terrain, terrain_heights=terrain_heights)
    _check_counts(rd, problem)
    return problem


def _datum_points(rd, data, datum, points):
    """The ids of ``datum_points`` (needs ``datum = "inner"``), each a point of the problem, none twice."""
    if "datum_points" not in data:
        return ()
    if datum != "inner":
        rd.fail("datum_points", "needs datum = 'inner' (the points whose minimum norm is the datum)")
    value = data["datum_points"]
    if not isinstance(value, list) or not value or not all(isinstance(v, str) for v in value):
        rd.fail("datum_points", f"expected a non-empty list of point ids, got {_show(value)}")
    for i, ident in enumerate(value):
        if ident not in points:
            rd.fail(f"datum_points[{i}]", f"no point {ident!r} in the problem")
        if ident in value[:i]:
            rd.fail(f"datum_points[{i}]", f"{ident!r} is named twice")
    return tuple(value)


def _list_or_empty(value):
    return value if isinstance(value, list) else []


def _joint_ids(rd, data):
    """``{landmark id: "landmark_covariance[k]"}`` of the landmarks with a joint covariance."""
    section = data.get("landmark_covariance", [])
    if not isinstance(section, list):
        rd.fail("landmark_covariance", "expected an array of tables [[landmark_covariance]]")
    owner = {}
    for k, entry in enumerate(section):
        where = f"landmark_covariance[{k}]"
        rd.table(entry, where)
        rd.keys(entry, where, required=("ids", "cov"), optional=("name",))
        ids = entry["ids"]
        if not isinstance(ids, list) or not ids:
            rd.fail(f"{where}.ids", f"expected a non-empty list of landmark ids, got {_show(ids)}")
        for i, ident in enumerate(ids):
            rd.text(ident, f"{where}.ids[{i}]")
            if ident in owner:
                rd.fail(f"{where}.ids[{i}]", f"landmark {ident!r} is already in {owner[ident]}")
            owner[ident] = where
    return owner


def _landmark_covariances(rd, data, landmarks):
    """The validated ``[[landmark_covariance]]`` blocks (symmetric positive definite, 2n × 2n)."""
    blocks = []
    for k, entry in enumerate(data.get("landmark_covariance", [])):
        where = f"landmark_covariance[{k}]"
        ids = tuple(entry["ids"])
        for i, ident in enumerate(ids):
            if ident not in landmarks:
                rd.fail(f"{where}.ids[{i}]", f"unknown landmark {ident!r} (not in [[landmarks]])")
        blocks.append(LandmarkCovariance(where, ids, rd.matrix(entry["cov"], f"{where}.cov", 2 * len(ids))))
    return tuple(blocks)


def _height_covariances(rd, data, landmarks, stations):
    """The validated ``[[height_covariance]]`` blocks — ``ids`` of stations or landmarks with a ``z`` and no
    ``sigma_z`` (their σ is the block's), ``cov`` n × n [m²], symmetric positive definite — and the points
    with their marginal z variances."""
    if "height_covariance" in data and not isinstance(data["height_covariance"], list):
        rd.fail("height_covariance", "expected an array of tables [[height_covariance]]")
    blocks, taken = [], {}
    landmarks, stations = dict(landmarks), dict(stations)
    for k, entry in enumerate(data.get("height_covariance", [])):
        where = f"height_covariance[{k}]"
        rd.table(entry, where)
        rd.keys(entry, where, required=("ids", "cov"), optional=())
        ids = entry["ids"]
        if not isinstance(ids, list) or not ids:
            rd.fail(f"{where}.ids", "expected a non-empty list of point ids")
        cov = rd.matrix(entry["cov"], f"{where}.cov", len(ids))
        for i, ident in enumerate(ids):
            point = stations.get(ident) if isinstance(ident, str) else None
            point = point if point is not None else landmarks.get(ident) if isinstance(ident, str) else None
            if point is None:
                rd.fail(f"{where}.ids[{i}]", f"unknown point {ident!r} (not a station or a landmark)")
            if ident in taken:
                rd.fail(f"{where}.ids[{i}]", f"{ident!r} is already in {taken[ident]}")
            if point.z is None or point.z_variance is not None or getattr(point, "z_free", False):
                rd.fail(f"{where}.ids[{i}]", f"{ident!r} needs a z and no sigma_z (its σ is in {where})")
            taken[ident] = where
            table = stations if ident in stations else landmarks
            table[ident] = replace(point, z_variance=float(cov[i, i]))
        blocks.append(LandmarkCovariance(where, tuple(ids), cov))
    return tuple(blocks), landmarks, stations


def _photo(rd, entry, where, landmarks, seen):
    rd.table(entry, where)
    rd.keys(entry, where, required=("id", "station", "u"),
            optional=("camera", "sigma", "cov", "focal", "u0", "name", "v", "v0", "distortion", "attitude",
                      "attitude0", "sigma_focal", "sigma_u0", "sigma_v0", "earth_curvature"))
    ident = rd.text(entry["id"], f"{where}.id")
    if ident in seen:
        rd.fail(f"{where}.id", f"duplicate photo id {ident!r}")
    seen.add(ident)
    station = rd.text(entry["station"], f"{where}.station")
    camera = entry.get("camera", "projective")
    if not isinstance(camera, str) or camera not in CAMERAS:
        rd.fail(f"{where}.camera", f"expected 'projective', 'calibrated' or 'frame', got {_show(camera)}")
    if camera == "frame":
        return _frame_photo(rd, entry, where, landmarks, ident, station)
    for key in ("v", "v0", "distortion", "attitude", "attitude0", "earth_curvature"):
        if key in entry:
            rd.fail(f"{where}.{key}", "only a frame camera takes v, v0, distortion, attitude, attitude0 and "
                                      "earth_curvature")
    u_table = _u_table(rd, entry, where, landmarks)
    u = np.array([rd.number(v, f"{where}.u.{k}") for k, v in u_table.items()])
    focal = principal_point = interior = None
    if "sigma_v0" in entry:
        rd.fail(f"{where}.sigma_v0", "only a frame camera takes v0 and sigma_v0")
    if camera == "calibrated":
        for key in ("focal", "u0"):
            if key not in entry:
                rd.fail(where, f"missing field {key!r} (a calibrated camera needs focal and u0)")
        focal = rd.number(entry["focal"], f"{where}.focal", positive=True)
        principal_point = rd.number(entry["u0"], f"{where}.u0")
        interior = _interior_covariance(rd, entry, where, ("focal", "u0"))
    else:
        for key in ("focal", "u0", "sigma_focal", "sigma_u0"):
            if key in entry:
                rd.fail(f"{where}.{key}", "only a calibrated or frame camera takes focal and u0" +
                        (" (and their sigma_focal, sigma_u0)" if key.startswith("sigma") else ""))
    covariance, made = _image_covariance(rd, entry, where, u.size, focal,
                                         [landmarks[k].xy for k in u_table], u)
    rd.resolvable(u, covariance, f"{where}.u")
    return Photo(ident, station, camera, tuple(u_table), u, covariance, focal, principal_point,
                 name=rd.name(entry, where), interior_covariance=interior, sigma_default=made)


def _default_map_covariance():
    """The default 2 × 2 Σ of a landmark that gives no σ (read-only)."""
    from adjust.problem.defaults import MAP_SIGMA_M
    covariance = np.diag(np.full(2, MAP_SIGMA_M ** 2))
    covariance.flags.writeable = False
    return covariance


def _image_covariance(rd, entry, where, size, focal, points, u, v=None):
    """(Σ_u as :meth:`Reader.covariance` gives it, how a default was made): the file's ``sigma``/``cov``, or
    the default angle of :mod:`adjust.problem.defaults` times the (provisional) principal distance."""
    if "sigma" in entry or "cov" in entry:
        return rd.covariance(entry, where, size, allow_fixed=False, diagonal=True), ""
    from adjust.problem.defaults import IMAGE_SIGMA_ARCMIN, default_image_sigma, provisional_principal_distance
    c, source = focal, "the given principal distance"
    if c is None:
        c, source = provisional_principal_distance(points, u, v), "the closed-form resection's principal distance"
    if c is None:
        rd.fail(where, "missing field: give 'sigma' or 'cov' (no default: the photo has no closed-form resection "
                       "to scale the default angle by)")
    sigma = default_image_sigma(c)
    covariance = np.full(size, sigma ** 2)
    covariance.flags.writeable = False
    return covariance, (f"default {IMAGE_SIGMA_ARCMIN:g}′ of angle = {sigma:.3g} px at c = {c:.0f} px "
                        f"({source})")


def _interior_covariance(rd, entry, where, keys):
    """diag(σ²) of a calibrated camera's (c, principal point) from ``sigma_<key>`` (all of them, or none: held)."""
    names = [f"sigma_{k}" for k in keys]
    given = [n for n in names if n in entry]
    if not given:
        return None
    if len(given) < len(names):
        missing = next(n for n in names if n not in entry)
        rd.fail(where, f"missing field {missing!r} (an interior orientation known to a σ needs {', '.join(names)})")
    return np.diag([rd.number(entry[n], f"{where}.{n}", positive=True) ** 2 for n in names])


def _u_table(rd, entry, where, landmarks):
    """The photo's ``u`` table: non-empty, of known landmarks."""
    u_table = rd.table(entry["u"], f"{where}.u")
    if not u_table:
        rd.fail(f"{where}.u", "no image coordinates")
    for key in u_table:
        if key not in landmarks:
            rd.fail(f"{where}.u.{key}", f"unknown landmark {key!r} (not in [[landmarks]])")
    return u_table


def _frame_photo(rd, entry, where, landmarks, ident, station):
    """A tilted 3-D photo: u and v of landmarks that have heights."""
    u_table = _u_table(rd, entry, where, landmarks)
    if "v" not in entry:
        rd.fail(where, "missing field 'v' (a frame camera needs both image coordinates)")
    v_table = rd.table(entry["v"], f"{where}.v")
    for key in u_table:
        if key not in v_table:
            rd.fail(f"{where}.v", f"no v for landmark {key!r} (v needs the same landmarks as u)")
        if landmarks[key].z is None:
            rd.fail(f"{where}.u.{key}", f"landmark {key!r} has no height z, which a frame photo needs (nor one from "
                                        f"a DEM: outside it, on a void, or no dem = … given)")
    for key in v_table:
        if key not in u_table:
            rd.fail(f"{where}.v.{key}", f"no u for landmark {key!r}")
    keys = tuple(u_table)
    u = np.array([rd.number(u_table[k], f"{where}.u.{k}") for k in keys])
    v = np.array([rd.number(v_table[k], f"{where}.v.{k}") for k in keys])
    given = [k for k in ("focal", "u0", "v0") if k in entry]
    point_prior = None
    if given == ["u0", "v0"]:       # c free, the principal point known to a σ
        if "sigma_focal" in entry:
            rd.fail(f"{where}.sigma_focal", "sigma_focal needs focal (without it c is estimated freely)")
        point_prior = _interior_covariance(rd, entry, where, ("u0", "v0"))
        if point_prior is None:
            rd.fail(where, "u0 and v0 without focal need sigma_u0 and sigma_v0 (a principal point known to a σ, "
                           "c estimated), or give focal too (a calibrated frame camera)")
    elif given and len(given) < 3:
        rd.fail(where, "a calibrated frame camera needs all of focal, u0 and v0 (give none to estimate them, or "
                       "u0 and v0 with sigma_u0 and sigma_v0 for a principal point known to a σ)")
    focal = rd.number(entry["focal"], f"{where}.focal", positive=True) if "focal" in given else None
    u0 = rd.number(entry["u0"], f"{where}.u0") if given else None
    v0 = rd.number(entry["v0"], f"{where}.v0") if given else None
    interior = _interior_covariance(rd, entry, where, ("focal", "u0", "v0")) if focal is not None else None
    covariance, made = _image_covariance(rd, entry, where, 2 * len(keys), focal,
                                         [[*landmarks[k].xy, landmarks[k].z] for k in keys], u, v)
    if not given and any(f"sigma_{k}" in entry for k in ("focal", "u0", "v0")):
        rd.fail(where, "sigma_focal, sigma_u0 and sigma_v0 need focal, u0 and v0 (a calibrated frame camera)")
    distortion = entry.get("distortion", False)
    if not isinstance(distortion, bool):
        rd.fail(f"{where}.distortion", f"expected true or false, got {_show(distortion)}")
    curvature = entry.get("earth_curvature", True)
    if not isinstance(curvature, bool):
        rd.fail(f"{where}.earth_curvature", f"expected true or false, got {_show(curvature)}")
    attitude = entry.get("attitude", ATTITUDES[0])
    if not isinstance(attitude, str) or attitude not in ATTITUDES:
        rd.fail(f"{where}.attitude", f"expected {' or '.join(repr(a) for a in ATTITUDES)}, got {_show(attitude)}")
    attitude0 = None
    if "attitude0" in entry:
        given = entry["attitude0"]
        if not isinstance(given, list) or len(given) != 3:
            rd.fail(f"{where}.attitude0", f"expected three angles [deg] ({', '.join(ANGLE_LABELS[attitude])}), "
                    f"got {_show(given)}")
        attitude0 = np.radians([rd.number(a, f"{where}.attitude0[{i}]") for i, a in enumerate(given)])
    return Photo(ident, station, "frame", keys, u, covariance, focal, u0, v, v0, distortion, attitude, attitude0,
                 name=rd.name(entry, where), interior_covariance=interior, sigma_default=made,
                 earth_curvature=curvature, principal_point_covariance=point_prior)


def _check_counts(rd, problem):
    """Each photo must over-determine its camera; each station needs ≥ 2 conditions."""
    for i, photo in enumerate(problem.photos):
        need = camera_unknowns(photo) + 1
        if photo.n_observations < need:
            alone = camera_unknowns(photo) + 2 + (1 if photo.camera == "frame" else 0)
            rd.fail(f"photos[{i}].u", f"{len(photo.landmarks)} landmarks give {photo.n_observations} image "
                    f"coordinates: a {photo.camera} camera needs at least {need} (and more than {alone} to locate "
                    f"a station alone with redundancy)")
    for station in problem.stations.values():
        photos = problem.photos_of(station.id)
        if not photos:
            continue
        unknowns = 2 + (1 if station.z is None and any(p.camera == "frame" for p in photos) else 0)
        conditions = sum(p.n_observations - camera_unknowns(p) for p in photos)
        if conditions < unknowns:
            names = ", ".join(p.id for p in photos)
            hint = ("a frame photo needs at least (camera unknowns + 3)/2 landmarks" if unknowns == 3 else
                    "a projective photo needs 5 landmarks, a calibrated one 3")
            rd.fail(f"photos ({names})",
                    f"station {station.id!r} is not determined: its photos give {conditions} condition(s) "
                    f"for its {unknowns} coordinates ({hint})")
        if station.z0 is not None and not any(p.camera == "frame" for p in photos):
            rd.fail(f"stations ({station.id})", "z0 given, but no frame photo is taken from this station: only frame "
                    "photos estimate a height (a one-dimensional photo's station takes z or above_ground, the "
                    "camera's height for the check of its level assumption)")
