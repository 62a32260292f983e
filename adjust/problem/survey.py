"""Survey observations in problem files: their sections and validation.

Sections (all optional; points are stations or landmarks, by id)::

    [[directions]]            # one set of horizontal directions at a station
    station = "S1"
    set = "a"                 # optional name; each set has its own orientation unknown
    unit = "gon"              # "gon", "deg" (default) or "rad"
    sigma = 0.0003            # in unit
    values = { A = 12.3456, B = 98.7654 }
                              # or values = [["A", 12.3456], ["B", 98.7654], ["A", 212.3458]]: a target twice

    [[angles]]     at = "S1", from = "A", to = "B", value, sigma, unit      (clockwise A → B)
    [[azimuths]]   from = "S1", to = "A", value, sigma, unit                (clockwise from north)
    [[distances]]  from = "S1", to = "A", value, sigma, instrument = "EDM1"  (metres, horizontal;
                                                                              instrument optional)
    [[positions]]  point = "S1", xy = [x, y], sigma or cov                  (a GNSS fix)
                   point = "S1", xyz = [x, y, z], sigma or cov (3 × 3)     (a fix in space)
    [[coordinate_differences]]  from = "A", to = "S1", dxy = [Δx, Δy], sigma or cov
                                                                (B − A, e.g. a GNSS baseline in the plane)
    [[height_differences]]  from = "A", to = "B", value, sigma  (levelling: z_B − z_A, metres)
    [[slope_distances]]  from = "A", to = "B", value, sigma, instrument_height, target_height   (metres)
    [[zenith_angles]]    from = "A", to = "B", value, unit, sigma, instrument_height, target_height
                                                (0 at the zenith; a face-II value v > 180° is read as 360° − v)
    [[vectors]]          from = "A", to = "B", dxyz = [Δx, Δy, Δz], sigma or cov (3 × 3)   (a GNSS baseline)

    [[correlations]]     observations = ["angles[0]", "angles[1]"], correlation = [[1, ρ], [ρ, 1]]
                         (a correlated cluster: ρ over the values of the entries named, in their order;
                          each entry keeps its own σ, Σ = D ρ D)

    [[instruments]]           # an EDM whose distances share a scale m and an additive constant k
    id = "EDM1"
    estimate = ["scale", "constant"]   # the unknowns among the two (default: none, m and k held)
    scale = 1.0               # value held, or the start / prior value of an estimated one (default 1)
    constant = 0.0            # [m] (default 0)
    sigma_scale = 5e-6        # optional: an estimated component with a σ is stochastic (a prior
    sigma_constant = 0.002    # from a calibration), without one it is free

A distance observes d = m·|B − A| + k (:class:`~adjust.models.survey.Distances`);
distances naming no instrument have m = 1, k = 0.  Directions, angles and azimuths
are clockwise from north (grid +y), as surveyors measure them; the units are
converted explicitly to radians for the engine and back for the report.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from adjust.engine.parameters import FIXED, FREE, STOCHASTIC

__all__ = ["SurveyObservations", "SurveyCluster", "Instrument", "parse_survey", "parse_instruments",
           "parse_correlations", "SECTIONS", "UNITS",
           "INSTRUMENT_PARAMETERS", "HEIGHT_KINDS", "SPACE_KINDS"]

SECTIONS = ("directions", "angles", "azimuths", "distances", "positions", "coordinate_differences",
            "height_differences", "slope_distances", "zenith_angles", "vectors")
#: the kinds of observation that see only the points' heights (their points need z, not x, y)
HEIGHT_KINDS = ("height difference",)
#: the kinds of observation that see the points in space (x, y and z)
SPACE_KINDS = ("slope distance", "zenith angle", "vector", "space position")
#: the parameters of a distance instrument, with their default values
INSTRUMENT_PARAMETERS = {"scale": 1.0, "constant": 0.0}
#: radians per unit
UNITS = {"rad": 1.0, "deg": np.pi / 180, "gon": np.pi / 200}


@dataclass(frozen=True)
class SurveyObservations:
    """One group of survey observations, validated: ``kind``, the points, values [rad or m], Σ, unit."""

    kind: str
    name: str
    points: tuple          # (station, target, …) per observation, by id
    values: np.ndarray
    covariance: np.ndarray
    unit: str = "m"
    station: str | None = None
    #: distances: the id of their instrument (None: m = 1, k = 0)
    instrument: str | None = None
    #: lines in space: (instrument height h_i, target height h_t) above the marks [m], one pair per observation
    #: (None: both 0)
    mark_heights: tuple | None = None
    #: where the file gives it, "section[index]" (how ``[[correlations]]`` names it)
    entry: str = ""

    @property
    def offsets(self):
        """h_t − h_i per observation [m] (what the line in space rises beyond its marks' heights)."""
        if self.mark_heights is None:
            return np.zeros(len(self.points))
        return np.array([t - i for i, t in self.mark_heights], dtype=float)


@dataclass(frozen=True)
class SurveyCluster:
    """Survey observations whose errors correlate (``[[correlations]]``): one covariance over the values of
    its ``members`` (:attr:`SurveyObservations.name` each), in their order [the members' units, rad or m]."""

    name: str
    members: tuple
    covariance: np.ndarray


@dataclass(frozen=True)
class Instrument:
    """A distance meter: ``values`` of scale and constant, the ``estimated`` ones, their a-priori ``sigmas``."""

    id: str
    values: dict
    estimated: tuple = ()
    #: {parameter: σ} of the stochastic ones; an estimated parameter without a σ is free
    sigmas: dict = field(default_factory=dict)

    def status(self, parameter):
        """"fixed" (not estimated), "stochastic" (estimated with a σ) or "free"."""
        if parameter not in self.estimated:
            return FIXED
        return STOCHASTIC if parameter in self.sigmas else FREE


def parse_instruments(rd, data):
    """The ``[[instruments]]`` section: ``{id: Instrument}``."""
    if "instruments" in data and not isinstance(data["instruments"], list):
        rd.fail("instruments", "expected an array of tables [[instruments]]")
    instruments = {}
    for i, entry in enumerate(data.get("instruments", [])):
        where = f"instruments[{i}]"
        rd.table(entry, where)
        rd.keys(entry, where, required=("id",),
                optional=("estimate", "name") + tuple(INSTRUMENT_PARAMETERS) +
                tuple(f"sigma_{p}" for p in INSTRUMENT_PARAMETERS))
        ident = rd.text(entry["id"], f"{where}.id")
        if ident in instruments:
            rd.fail(f"{where}.id", f"duplicate instrument id {ident!r}")
        if ident == "none":     # the held scale and constant of distances that name no instrument
            rd.fail(f"{where}.id", "'none' is reserved (distances without an instrument); choose another id")
        estimate = entry.get("estimate", [])
        if not isinstance(estimate, list) or any(not isinstance(e, str) or e not in INSTRUMENT_PARAMETERS
                                                 for e in estimate) \
                or len(set(estimate)) < len(estimate):
            rd.fail(f"{where}.estimate", f"expected a list of distinct names among 'scale', 'constant', "
                                         f"got {estimate!r}")
        values = {p: rd.number(entry[p], f"{where}.{p}", positive=p == "scale") if p in entry else default
                  for p, default in INSTRUMENT_PARAMETERS.items()}
        sigmas = {}
        for p in INSTRUMENT_PARAMETERS:
            if f"sigma_{p}" in entry:
                if p not in estimate:
                    rd.fail(f"{where}.sigma_{p}", f"given, but {p!r} is not in 'estimate' (a held value has no σ)")
                sigmas[p] = rd.number(entry[f"sigma_{p}"], f"{where}.sigma_{p}", positive=True)
        instruments[ident] = Instrument(ident, values, tuple(estimate), sigmas)
    return instruments


def _unit(rd, entry, where):
    unit = entry.get("unit", "deg")
    if unit not in UNITS:
        rd.fail(f"{where}.unit", f"expected 'gon', 'deg' or 'rad', got {unit!r}")
    return unit


def _readings(rd, values, where):
    """A set's directions as (target, value, where) from its table ``{target = value}``, or from an array of
    ``[target, value]`` pairs (a target may then come twice: both faces, or a repeated pointing)."""
    if isinstance(values, list):
        out = []
        for k, item in enumerate(values):
            if not (isinstance(item, list) and len(item) == 2):
                rd.fail(f"{where}[{k}]", f"expected [target, value], got {item!r}")
            out.append((item[0], item[1], f"{where}[{k}]"))
        return out
    table = rd.table(values, where)
    return [(k, v, f"{where}.{k}") for k, v in table.items()]


def _zenith(rd, value, unit, where):
    """A zenith angle [rad] in [0, π]: a face-II reading v in (π, 2π) is 2π − v; outside [0, 2π) refused."""
    if not 0.0 <= value < 2 * np.pi:
        rd.fail(where, f"a zenith angle is in [0, 400) gon / [0, 360) degrees / [0, 2π) rad, got "
                       f"{value / UNITS[unit]:g} {unit}")
    return 2 * np.pi - value if value > np.pi else value


def _point(rd, value, where, known):
    name = rd.text(value, where)
    if name not in known:
        rd.fail(where, f"unknown point {name!r} (not a station or a landmark)")
    return name


def parse_survey(rd, data, known, instruments=None):
    """The survey sections of a problem mapping; ``known`` is the set of point ids, ``instruments``
    those of :func:`parse_instruments` (each must be used by a distance)."""
    instruments = instruments or {}
    out = []
    for i, entry in enumerate(data.get("directions", [])):
        where = f"directions[{i}]"
        rd.table(entry, where)
        rd.keys(entry, where, required=("station", "values"), optional=("set", "unit", "sigma", "cov"))
        station = _point(rd, entry["station"], f"{where}.station", known)
        unit = _unit(rd, entry, where)
        readings = _readings(rd, entry["values"], f"{where}.values")
        if len(readings) < 2:
            rd.fail(f"{where}.values", "a set needs at least two directions (one fixes only its orientation)")
        targets = [_point(rd, k, f"{here}", known) for k, _, here in readings]
        values = np.array([rd.number(v, here) for _, v, here in readings]) * UNITS[unit]
        cov = rd.covariance(entry, where, len(values), allow_fixed=False) * UNITS[unit] ** 2
        name = f"directions:{station}:{entry.get('set', i)}"
        out.append(SurveyObservations("direction", name, tuple((station, t) for t in targets), values, cov, unit,
                                      station, entry=where))
    for kind, section, fields in (("angle", "angles", ("at", "from", "to")), ("azimuth", "azimuths", ("from", "to")),
                                  ("distance", "distances", ("from", "to")),
                                  ("height difference", "height_differences", ("from", "to")),
                                  ("slope distance", "slope_distances", ("from", "to")),
                                  ("zenith angle", "zenith_angles", ("from", "to"))):
        metres = kind in ("distance", "height difference", "slope distance")
        space = kind in SPACE_KINDS
        for i, entry in enumerate(data.get(section, [])):
            where = f"{section}[{i}]"
            rd.table(entry, where)
            rd.keys(entry, where, required=fields + ("value",),
                    optional=("sigma", "unit") + (("instrument",) if kind == "distance" else ()) +
                    (("instrument_height", "target_height") if space else ()))
            points = tuple(_point(rd, entry[f], f"{where}.{f}", known) for f in fields)
            if len(set(points)) < len(points):
                rd.fail(where, f"the points of a {kind} must differ, got {', '.join(points)}")
            unit = "m" if metres else _unit(rd, entry, where)
            if metres and "unit" in entry:
                rd.fail(f"{where}.unit", f"{section.replace('_', ' ')} are in metres")
            if "sigma" not in entry:
                rd.fail(where, "missing field 'sigma'")
            value = rd.number(entry["value"], f"{where}.value", positive=kind in ("distance", "slope distance")) * \
                UNITS.get(unit, 1.0)
            if kind == "zenith angle":
                value = _zenith(rd, value, unit, f"{where}.value")
            sigma = rd.number(entry["sigma"], f"{where}.sigma", positive=True) * UNITS.get(unit, 1.0)
            instrument = None
            if "instrument" in entry:
                instrument = rd.text(entry["instrument"], f"{where}.instrument")
                if instrument not in instruments:
                    rd.fail(f"{where}.instrument", f"unknown instrument {instrument!r} (declare it in [[instruments]])")
            marks = ((rd.number(entry.get("instrument_height", 0.0), f"{where}.instrument_height"),
                      rd.number(entry.get("target_height", 0.0), f"{where}.target_height")),) if space else None
            out.append(SurveyObservations(kind, f"{section}:{i}", (points,), np.array([value]),
                                          np.array([[sigma ** 2]]), unit, instrument=instrument, mark_heights=marks,
                                          entry=where))
    for i, entry in enumerate(data.get("positions", [])):
        where = f"positions[{i}]"
        rd.table(entry, where)
        rd.keys(entry, where, required=("point",), optional=("xy", "xyz", "sigma", "cov"))
        if ("xy" in entry) == ("xyz" in entry):
            rd.fail(where, "give xy (a position in the plane) or xyz (in space, with its height), one of them")
        point = _point(rd, entry["point"], f"{where}.point", known)
        field, size = ("xy", 2) if "xy" in entry else ("xyz", 3)
        out.append(SurveyObservations("position" if size == 2 else "space position", f"positions:{i}", ((point,),),
                                      rd.vector(entry[field], f"{where}.{field}", size),
                                      rd.covariance(entry, where, size, allow_fixed=False), entry=where))
    for kind, section, field, size in (("coordinate difference", "coordinate_differences", "dxy", 2),
                                       ("vector", "vectors", "dxyz", 3)):
        for i, entry in enumerate(data.get(section, [])):
            where = f"{section}[{i}]"
            rd.table(entry, where)
            rd.keys(entry, where, required=("from", "to", field), optional=("sigma", "cov"))
            points = tuple(_point(rd, entry[f], f"{where}.{f}", known) for f in ("from", "to"))
            if points[0] == points[1]:
                rd.fail(where, f"the points of a {kind} must differ, got {points[0]} twice")
            out.append(SurveyObservations(kind, f"{section}:{i}", (points,),
                                          rd.vector(entry[field], f"{where}.{field}", size),
                                          rd.covariance(entry, where, size, allow_fixed=False), entry=where))
    used = {s.instrument for s in out}
    for i, ident in enumerate(instruments):
        if ident not in used:
            rd.fail(f"instruments[{i}].id", f"no distance uses instrument {ident!r}")
    return tuple(out)


def parse_correlations(rd, data, survey):
    """The ``[[correlations]]`` section: a :class:`SurveyCluster` per entry.

    ``correlation`` is ρ over the values of the entries named (a set's directions, a position's x and y, a
    vector's x, y, z, one value for the others), symmetric with a unit diagonal; where it relates two values
    of one entry it must equal that entry's own correlation.  Σ = D ρ D with D the entries' σ (ρ positive
    definite).  An observation belongs to one cluster at most.
    """
    if "correlations" in data and not isinstance(data["correlations"], list):
        rd.fail("correlations", "expected an array of tables [[correlations]]")
    by_entry = {s.entry: s for s in survey}
    taken, out = {}, []
    for i, entry in enumerate(data.get("correlations", [])):
        where = f"correlations[{i}]"
        rd.table(entry, where)
        rd.keys(entry, where, required=("observations", "correlation"), optional=())
        members = entry["observations"]
        if not isinstance(members, list) or len(members) < 2 or not all(isinstance(m, str) for m in members):
            rd.fail(f"{where}.observations", "expected two or more entries named as \"section[index]\", e.g. "
                                             "[\"angles[0]\", \"angles[1]\"]")
        observations = []
        for k, member in enumerate(members):
            if member not in by_entry:
                rd.fail(f"{where}.observations[{k}]", f"no survey entry {member!r} (name one as \"angles[0]\")")
            if member in taken:
                rd.fail(f"{where}.observations[{k}]", f"{member} is already in {taken[member]}")
            taken[member] = where
            observations.append(by_entry[member])
        size = sum(len(o.values) for o in observations)
        rho = rd.matrix(entry["correlation"], f"{where}.correlation", size)      # symmetric, positive definite
        if not np.allclose(np.diag(rho), 1.0, rtol=0, atol=1e-12):
            rd.fail(f"{where}.correlation", "a correlation matrix has a unit diagonal")
        sigmas = np.concatenate([np.sqrt(np.diag(o.covariance)) for o in observations])
        covariance = rho * np.outer(sigmas, sigmas)
        start = 0
        for member, o in zip(members, observations):
            block = slice(start, start + len(o.values))
            if not np.allclose(covariance[block, block], o.covariance, rtol=1e-9, atol=0):
                rd.fail(f"{where}.correlation", f"its block of {member} differs from that entry's own correlation")
            start += len(o.values)
        out.append(SurveyCluster(f"correlations:{i}", tuple(o.name for o in observations), covariance))
    return tuple(out)
