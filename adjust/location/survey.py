"""Survey observations in an adjustment: their blocks and groups, their rows in the JSON, the datum check.

The sections of a problem file are read by :mod:`adjust.problem.survey`; this module turns them into
parameter blocks (set orientations, instrument constants) and observation groups of the survey models
(:mod:`adjust.models.survey`), names the motions a network without datum leaves free, and hands the
inner-constraint datum (:mod:`adjust.engine.datum`) the blocks that are points, orientations and scales.
"""

from __future__ import annotations

import numpy as np

from adjust.engine.datum import NetworkBlocks, plane_motions
from adjust.engine.model import Identity, ObservationGroup, join_groups
from adjust.engine.parameters import FIXED, ParameterBlock
from adjust.errors import ProblemError
from adjust.output.estimates import ObservationEstimate
from adjust.models.survey import (Angles, Azimuths, CoordinateDifferences, Directions, Distances, HeightDifferences,
                                  SlopeDistances, SpacePosition, Vectors, ZenithAngles, bearing)
from adjust.problem.survey import HEIGHT_KINDS, INSTRUMENT_PARAMETERS, SPACE_KINDS, UNITS

__all__ = ["planar_points", "height_points", "in_plane", "require_plane", "survey_layout", "survey_groups", "survey_rows", "terrain_rows",
           "instrument_estimates", "network_blocks", "datum_defect", "datum_reason"]


def _block(problem, point):
    return f"landmark:{point}" if point in problem.landmarks else f"station:{point}"


def planar_points(problem):
    """The ids of the points that survey observations see in the plane (their x, y)."""
    return {p for s in problem.survey if s.kind not in HEIGHT_KINDS for pts in s.points for p in pts}


def in_plane(problem):
    """Whether the problem has anything in the plane (landmarks, photos, points seen in x, y): False for a
    levelling network, which has no map."""
    return bool(problem.landmarks or problem.photos or planar_points(problem))


def require_plane(problem, what):
    """ProblemError unless the problem has a map to draw (:func:`in_plane`); ``what`` asked for one."""
    if not in_plane(problem):
        raise ProblemError(f"{what}: {problem.source} is a levelling network: no plane positions to draw (its "
                           f"heights are in the report and the JSON)")


def height_points(problem):
    """The ids of the points whose heights survey observations see (levelling, lines in space), and of the
    stations that are only an observed height (z with ``sigma_z``, no photo, nothing seen in the plane)."""
    planar = planar_points(problem)
    return {p for s in problem.survey if s.kind in HEIGHT_KINDS + SPACE_KINDS for pts in s.points for p in pts} | \
        {sid for sid, st in problem.stations.items()
         if st.z_variance is not None and not problem.photos_of(sid) and sid not in planar}


def survey_groups(problem, start):
    """Blocks (set orientations, the instrument of distances) and groups of the survey observations.

    ``start``: ``{block name: initial value}`` of the points, for the orientation starts.
    """
    blocks, groups = [], []
    if any(s.kind == "distance" and s.instrument is None for s in problem.survey):
        blocks += [ParameterBlock(f"instrument:none:{p}", [v], (p,), FIXED) for p, v in INSTRUMENT_PARAMETERS.items()]
    for instrument in problem.instruments.values():
        for p in INSTRUMENT_PARAMETERS:
            sigma = instrument.sigmas.get(p)
            blocks.append(ParameterBlock(f"instrument:{instrument.id}:{p}", [instrument.values[p]], (p,),
                                         instrument.status(p), None if sigma is None else np.array([[sigma ** 2]])))
    for obs in problem.survey:
        if obs.kind == "space position":
            block = _block(problem, obs.points[0][0])
            groups.append(ObservationGroup(obs.name, SpacePosition(), (block, block + ":z"), obs.values,
                                           obs.covariance, ("x", "y", "z")))
            continue
        if obs.kind in SPACE_KINDS:     # each point two blocks, its plane position and its height
            points = list(dict.fromkeys(p for pts in obs.points for p in pts))
            names = [n for p in points for n in (_block(problem, p), _block(problem, p) + ":z")]
            pairs = [[points.index(p) for p in pts] for pts in obs.points]
            space = {"slope distance": SlopeDistances, "zenith angle": ZenithAngles, "vector": Vectors}[obs.kind]
            labels = ("Δx", "Δy", "Δz") if obs.kind == "vector" else tuple("→".join(pts) for pts in obs.points)
            groups.append(ObservationGroup(obs.name, space(pairs, len(points), obs.offsets), tuple(names),
                                           obs.values, obs.covariance, labels))
            continue
        height = ":z" if obs.kind in HEIGHT_KINDS else ""
        names = list(dict.fromkeys(_block(problem, p) + height for pts in obs.points for p in pts))
        index = {n: i for i, n in enumerate(names)}
        pairs = [[index[_block(problem, p) + height] for p in pts] for pts in obs.points]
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
            instrument = obs.instrument or "none"
            model = Distances(pairs, len(names))
            block_names = (f"instrument:{instrument}:scale", f"instrument:{instrument}:constant", *names)
        elif obs.kind == "height difference":
            model, block_names = HeightDifferences(pairs, len(names)), tuple(names)
        elif obs.kind == "coordinate difference":
            model, block_names, labels = CoordinateDifferences(pairs, len(names)), tuple(names), ("Δx", "Δy")
        else:
            model, block_names, labels = Identity(2), tuple(names), ("x", "y")
        groups.append(ObservationGroup(obs.name, model, block_names, obs.values, obs.covariance, labels))
    if problem.survey_clusters:          # correlated observations: one group each cluster, its covariance
        by_name = {g.name: g for g in groups}
        for cluster in problem.survey_clusters:
            by_name[cluster.name] = join_groups(cluster.name, [by_name.pop(n) for n in cluster.members],
                                                cluster.covariance)
        groups = list(by_name.values())
    return blocks, groups


def survey_layout(problem):
    """``{observation name: (group name, first row)}``: where each survey entry's values are in the groups of
    :func:`survey_groups` (its own group, or its cluster's)."""
    layout = {obs.name: (obs.name, 0) for obs in problem.survey}
    sizes = {obs.name: len(obs.values) for obs in problem.survey}
    for cluster in problem.survey_clusters:
        start = 0
        for member in cluster.members:
            layout[member] = (cluster.name, start)
            start += sizes[member]
    return layout


def survey_rows(problem, result, test_fields):
    """The observations of the survey groups (:class:`~adjust.output.estimates.ObservationEstimate`), in
    their declared units."""
    rows = []
    layout = survey_layout(problem)
    for obs in problem.survey:
        factor = UNITS.get(obs.unit, 1.0)
        group, start = layout[obs.name]
        own = slice(start, start + len(obs.values))
        residuals = result.residuals(group)[own]
        numbers = result.redundancy_numbers(group)[own]
        sigmas = np.sqrt(result.group(group).variances)[own]
        axes = {"position": "xy", "coordinate difference": "xy", "vector": "xyz",
                "space position": "xyz"}.get(obs.kind)       # a row per axis
        for i, pts in enumerate([obs.points[0]] * len(axes) if axes else obs.points):
            fields = test_fields(group, start + i)
            for key in ("sigma_residual", "estimated_error", "mdb"):
                if fields.get(key) is not None:
                    fields[key] = fields[key] / factor
            rows.append(ObservationEstimate(
                obs.kind, float(obs.values[i] / factor), float(sigmas[i] / factor),
                float((obs.values[i] + residuals[i]) / factor), float(residuals[i] / factor), float(numbers[i]),
                points=tuple(pts), unit=obs.unit, axis=axes[i] if axes else None, instrument=obs.instrument,
                mark_heights=None if obs.mark_heights is None else tuple(float(h) for h in obs.mark_heights[i]),
                tests=fields))
    return rows


def terrain_rows(problem, result, test_fields):
    """The observations of the stations on the terrain (``above_ground``: h = z − s(x, y), in m)."""
    rows = []
    for station in problem.stations.values():
        name = f"terrain:{station.id}"
        if station.above_ground is None or name not in result.adjustment.group_by_name:
            continue
        residual = float(result.residuals(name)[0])
        rows.append(ObservationEstimate(
            "height above terrain", float(station.above_ground), float(np.sqrt(station.above_ground_variance)),
            station.above_ground + residual, residual, float(result.redundancy_numbers(name)[0]),
            points=(station.id,), unit="m", tests=test_fields(name, 0)))
    return rows


def instrument_estimates(problem, result):
    """``{instrument: {parameter: {value, sigma, sigma_post, status}}}`` for the JSON and the report."""
    post = result.variance_factor is not None      # r > 0 (not covariance_posterior: the u × u matrix)
    out = {}
    for instrument in problem.instruments.values():
        entry = {}
        for p in INSTRUMENT_PARAMETERS:
            block = f"instrument:{instrument.id}:{p}"
            entry[p] = {"value": float(result.value(block)[0]),
                        "sigma": float(np.sqrt(result.covariance(block)[0, 0])),
                        "sigma_post": float(np.sqrt(result.covariance(block, posterior=True)[0, 0])) if post else None,
                        "status": result.adjustment.blocks[block].status}
        out[instrument.id] = entry
    return out


def network_blocks(adjustment, problem=None):
    """The :class:`~adjust.engine.datum.NetworkBlocks` of a location adjustment, from its block names.

    Points are the 2-D ``station:`` and ``landmark:`` blocks, heights their ``…:z`` blocks, orientations the
    ``orientation:`` blocks of the direction sets, scales the ``instrument:…:scale`` blocks (the names
    :func:`survey_groups` and :func:`adjust.location.solver.build_adjustment` give them); the constrained
    points those of the problem's ``datum_points``, in the plane and in height (all points without them,
    or without a problem).
    """
    names = list(adjustment.columns)
    chosen = None if problem is None or not problem.datum_points else \
        tuple(b for p in problem.datum_points for b in (_block(problem, p), _block(problem, p) + ":z"))
    return NetworkBlocks(
        points=tuple(n for n in names if n.startswith(("station:", "landmark:")) and adjustment.blocks[n].size == 2),
        orientations=tuple(n for n in names if n.startswith("orientation:")),
        scales=tuple(n for n in names if n.startswith("instrument:") and n.endswith(":scale")),
        heights=tuple(n for n in names if n.startswith(("station:", "landmark:")) and n.endswith(":z")),
        constrained=chosen)


def datum_defect(adjustment, network):
    """The motions (names) the network's observations and held points leave free; empty if it has a datum."""
    return plane_motions(adjustment, adjustment.start_vector(), network)[1]


def datum_reason(adjustment):
    """The sentence for a singular network without a datum (None if it has one): what is free, and the remedies."""
    defect = datum_defect(adjustment, network_blocks(adjustment))
    if not defect:
        return None
    plane = [m for m in defect if m != "translation in z"]
    remedies = []
    if plane:
        scale = "; a distance fixes the scale" if "scale" in defect else ""
        remedies.append(f"hold points ([[landmarks]] with fixed = true: two points, or one and an azimuth to "
                        f"another) or give some of them a position with a σ ([[positions]], or [[landmarks]] "
                        f"with sigma / cov){scale}")
    if "translation in z" in defect:
        remedies.append("hold a height (a station's z, a landmark's z) or give one a σ (sigma_z)")
    return (f"the network has no datum: nothing fixes its {', '.join(defect)}; {'; '.join(remedies)}; or "
            f"datum = \"inner\" for a free network")
