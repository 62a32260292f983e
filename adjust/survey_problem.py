"""Survey observations in problem files: sections, validation, groups, and their rows in the JSON.

Sections (all optional; points are stations or landmarks, by id)::

    [[directions]]            # one set of horizontal directions at a station
    station = "S1"
    set = "a"                 # optional name; each set has its own orientation unknown
    unit = "gon"              # "gon", "deg" (default) or "rad"
    sigma = 0.0003            # in unit
    values = { A = 12.3456, B = 98.7654 }

    [[angles]]     at = "S1", from = "A", to = "B", value, sigma, unit      (clockwise A → B)
    [[azimuths]]   from = "S1", to = "A", value, sigma, unit                (clockwise from north)
    [[distances]]  from = "S1", to = "A", value, sigma                      (metres, horizontal)
    [[positions]]  point = "S1", xy = [x, y], sigma or cov                  (a GNSS fix)

Directions, angles and azimuths are clockwise from north (grid +y), as surveyors
measure them; the units are converted explicitly to radians for the engine and
back for the report.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from adjust.models.survey import Angles, Azimuths, Directions, Distances, bearing

from .model import Identity, ObservationGroup
from .parameters import FIXED, ParameterBlock

__all__ = ["SurveyObservations", "parse_survey", "survey_groups", "survey_rows", "SECTIONS", "UNITS"]

SECTIONS = ("directions", "angles", "azimuths", "distances", "positions")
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


def _unit(rd, entry, where):
    unit = entry.get("unit", "deg")
    if unit not in UNITS:
        rd.fail(f"{where}.unit", f"expected 'gon', 'deg' or 'rad', got {unit!r}")
    return unit


def _point(rd, value, where, known):
    name = rd.text(value, where)
    if name not in known:
        rd.fail(where, f"unknown point {name!r} (not a station or a landmark)")
    return name


def parse_survey(rd, data, known):
    """The survey sections of a problem mapping; ``known`` is the set of point ids."""
    out = []
    for i, entry in enumerate(data.get("directions", [])):
        where = f"directions[{i}]"
        rd.table(entry, where)
        rd.keys(entry, where, required=("station", "values"), optional=("set", "unit", "sigma", "cov"))
        station = _point(rd, entry["station"], f"{where}.station", known)
        unit = _unit(rd, entry, where)
        table = rd.table(entry["values"], f"{where}.values")
        if len(table) < 2:
            rd.fail(f"{where}.values", "a set needs at least two directions (one fixes only its orientation)")
        targets = [_point(rd, k, f"{where}.values.{k}", known) for k in table]
        values = np.array([rd.number(v, f"{where}.values.{k}") for k, v in table.items()]) * UNITS[unit]
        cov = rd.covariance(entry, where, len(values), allow_fixed=False) * UNITS[unit] ** 2
        name = f"directions:{station}:{entry.get('set', i)}"
        out.append(SurveyObservations("direction", name, tuple((station, t) for t in targets), values, cov, unit,
                                      station))
    for kind, section, fields in (("angle", "angles", ("at", "from", "to")), ("azimuth", "azimuths", ("from", "to")),
                                  ("distance", "distances", ("from", "to"))):
        for i, entry in enumerate(data.get(section, [])):
            where = f"{section}[{i}]"
            rd.table(entry, where)
            rd.keys(entry, where, required=fields + ("value",), optional=("sigma", "unit"))
            points = tuple(_point(rd, entry[f], f"{where}.{f}", known) for f in fields)
            if len(set(points)) < len(points):
                rd.fail(where, f"the points of a {kind} must differ, got {', '.join(points)}")
            unit = _unit(rd, entry, where) if kind != "distance" else "m"
            if kind == "distance" and "unit" in entry:
                rd.fail(f"{where}.unit", "distances are in metres")
            if "sigma" not in entry:
                rd.fail(where, "missing field 'sigma'")
            value = rd.number(entry["value"], f"{where}.value", positive=kind == "distance") * UNITS.get(unit, 1.0)
            sigma = rd.number(entry["sigma"], f"{where}.sigma", positive=True) * UNITS.get(unit, 1.0)
            out.append(SurveyObservations(kind, f"{section}:{i}", (points,), np.array([value]),
                                          np.array([[sigma ** 2]]), unit))
    for i, entry in enumerate(data.get("positions", [])):
        where = f"positions[{i}]"
        rd.table(entry, where)
        rd.keys(entry, where, required=("point", "xy"), optional=("sigma", "cov"))
        point = _point(rd, entry["point"], f"{where}.point", known)
        out.append(SurveyObservations("position", f"positions:{i}", ((point,),), rd.vector(entry["xy"], f"{where}.xy", 2),
                                      rd.covariance(entry, where, 2, allow_fixed=False)))
    return tuple(out)


def _block(problem, point):
    return f"landmark:{point}" if point in problem.landmarks else f"station:{point}"


def survey_groups(problem, start):
    """Blocks (set orientations, the instrument of distances) and groups of the survey observations.

    ``start``: ``{block name: initial value}`` of the points, for the orientation starts.
    """
    blocks, groups = [], []
    if any(s.kind == "distance" for s in problem.survey):
        blocks.append(ParameterBlock("instrument:distances", [1.0, 0.0], ("scale", "constant"), FIXED))
    for obs in problem.survey:
        names = list(dict.fromkeys(_block(problem, p) for pts in obs.points for p in pts))
        index = {n: i for i, n in enumerate(names)}
        pairs = [[index[_block(problem, p)] for p in pts] for pts in obs.points]
        labels = tuple("→".join(pts) for pts in obs.points)
        if obs.kind == "direction":
            p = np.array([start[n] for n in names])
            t, _ = bearing(p[[b for _, b in pairs]] - p[[a for a, _ in pairs]])
            orientation = float(np.angle(np.mean(np.exp(1j * (t - obs.values)))))
            blocks.append(ParameterBlock(f"orientation:{obs.name}", [orientation], ("o",)))
            model, block_names = Directions(pairs, len(names)), (f"orientation:{obs.name}", *names)
        elif obs.kind == "angle":
            model, block_names = Angles(pairs, len(names)), tuple(names)
        elif obs.kind == "azimuth":
            model, block_names = Azimuths(pairs, len(names)), tuple(names)
        elif obs.kind == "distance":
            model, block_names = Distances(pairs, len(names)), ("instrument:distances", *names)
        else:
            model, block_names, labels = Identity(2), tuple(names), ("x", "y")
        groups.append(ObservationGroup(obs.name, model, block_names, obs.values, obs.covariance, labels))
    return blocks, groups


def survey_rows(problem, result, test_fields):
    """Observation rows of the JSON for the survey groups, in their declared units."""
    rows = []
    for obs in problem.survey:
        factor = UNITS.get(obs.unit, 1.0)
        residuals = result.residuals(obs.name)
        numbers = result.redundancy_numbers(obs.name)
        sigmas = np.sqrt(np.diag(result.group(obs.name).covariance))
        for i, pts in enumerate(obs.points if obs.kind != "position" else [obs.points[0]] * 2):
            row = {"kind": obs.kind, "points": list(pts), "unit": obs.unit,
                   "value": float(obs.values[i] / factor), "sigma": float(sigmas[i] / factor),
                   "adjusted": float((obs.values[i] + residuals[i]) / factor),
                   "residual": float(residuals[i] / factor), "redundancy_number": float(numbers[i])}
            if obs.kind == "position":
                row["axis"] = "xy"[i]
            fields = test_fields(obs.name, i)
            for key in ("sigma_residual", "estimated_error", "mdb"):
                if fields.get(key) is not None:
                    fields[key] = fields[key] / factor
            row.update(fields)
            rows.append(row)
    return rows
