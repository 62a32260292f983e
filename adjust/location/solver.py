"""The photo-location problem as a Gauss-Markov adjustment, and its closed form.

Blocks (see docs/models.md):

==============================  ========  ====================================
``station:<id>``                (x, y)    free
``photo:<id>:orientation``      (κ)       free
``photo:<id>:interior``         (c, u0)   free (projective) / fixed (calibrated) / stochastic
                                          (calibrated to a σ: ``sigma_focal``, EXIF)
``landmark:<id>``               (x, y)    stochastic (``sigma``/``cov``) or fixed
==============================  ========  ====================================

Two functional models of the same photos:

``collinearity`` (default)
    each image coordinate is an observation of
    :class:`~adjust.models.HorizontalPhoto`;
``cross-ratio``
    each projective photo's n − 3 cross-ratios, with their covariance
    propagated from Σ_u, observe :class:`~adjust.models.PencilCrossRatio`
    (the article's formulation); the camera parameters are eliminated.
"""

from __future__ import annotations

import os

from typing import Any, Literal

import numpy as np

from adjust.models import HorizontalPhoto, PencilCrossRatio, chasles_station, closed_form_covariance
from adjust.models.cross_ratio import image_cross_ratios

from adjust.location.configuration import MAX_SIGHT, WEAK_CONDITION, check_problem, check_solution, check_station, explain_singularity
from adjust.engine.datum import InnerConstraintResult, solve_inner_constraints
from adjust.stats.diagnostics import Diagnostics
from adjust.engine.adjustment import Adjustment
from adjust.location.frame_photos import behind_in_result, frame_photo, frame_starts, height_blocks, require_in_front
from adjust.errors import ConvergenceError, ProblemError, SingularConfigurationError, SolveError
from adjust.location.initial import initial_camera, initial_station, start_camera
from adjust.engine.model import ObservationGroup
from adjust.engine.parameters import FIXED, STOCHASTIC, JointPrior, ParameterBlock
from adjust.engine.threads import blas_threads
from adjust.stats.robust import ESTIMATORS, robust_adjustment
from adjust.location.solution import Solution
from adjust.location.stack import solve_stacked, stack_shape
from adjust.problem.file import Problem, load
from adjust.models.approximate import approximate_heights, approximate_points, lines_in_space
from adjust.location.survey import (datum_defect, datum_reason, height_points, network_blocks, planar_points,
                                    survey_groups)
from adjust.stats.vce import NotEstimableError, estimate_variance_components

__all__ = ["solve", "build_adjustment", "unused_landmarks", "without_unused_landmarks", "variance_component_groups", "landmark_covariance_matrix", "METHODS",
           "MODELS"]

METHODS = ("adjustment", "closed-form")
#: A variance component with a smaller share of the redundancy is reported as poorly determined
#: (its relative standard deviation √(2/r_k) exceeds 45 %).
WEAK_COMPONENT = 10.0
#: A robust weight at or below this counts as a rejected observation (it no longer counts in r).
REJECTED_WEIGHT = 1e-6
MODELS = ("collinearity", "cross-ratio")


def _points(problem, photo):
    return np.array([problem.landmarks[k].xy for k in photo.landmarks])


def _require_distinct_image_coordinates(problem, photo, what):
    """Cross-ratios are 0, 1 or ∞ when two landmarks lie on one ray (equal u)."""
    order = np.argsort(photo.u)
    for i, j in zip(order[:-1], order[1:]):
        if photo.u[i] == photo.u[j]:
            raise SingularConfigurationError(
                f"{problem.source}: photo {photo.id!r}: landmarks {photo.landmarks[i]} and {photo.landmarks[j]} "
                f"have the same image coordinate ({photo.u[i]:g}), which {what} cannot take "
                f"(a cross-ratio would be 0, 1 or infinite); the collinearity model can")


#: How many ids of unused landmarks the warning names.
NAMED_UNUSED = 5


def unused_landmarks(problem):
    """Ids of the landmarks that no photo, no survey observation and no joint covariance uses, in file order.

    They would add a block and a pseudo-observation each and change nothing.
    """
    used = {k for photo in problem.photos for k in photo.landmarks}
    used |= {p for s in problem.survey for pts in s.points for p in pts}
    used |= {k for c in problem.landmark_covariances for k in c.ids}
    return [k for k in problem.landmarks if k not in used]


def without_unused_landmarks(problem):
    """(problem, warnings): the problem without its :func:`unused_landmarks`, and a warning naming them."""
    from dataclasses import replace

    unused = unused_landmarks(problem)
    if not unused:
        return problem, []
    named = _first_few(unused, quoted=False)
    drop = set(unused)
    kept = replace(problem, landmarks={k: v for k, v in problem.landmarks.items() if k not in drop})
    return kept, [f"{len(unused)} landmark{'s' if len(unused) > 1 else ''} that no photo or observation uses "
                  f"{'are' if len(unused) > 1 else 'is'} left out of the adjustment: {named}"]


def build_adjustment(problem: Problem, model: Literal["collinearity", "cross-ratio"] = "collinearity",
                     linear_solver: Literal["auto", "dense", "schur", "sparse"] = "auto",
                     given_starts: bool = True) -> tuple[Adjustment, dict[str, dict[str, Any]]]:
    """The :class:`~adjust.engine.adjustment.Adjustment` of a problem, with initial values.

    On the sparse path (``linear_solver``, see :class:`~adjust.engine.adjustment.Adjustment`)
    the landmarks are the blocks eliminated by the Schur complement.  Landmarks that no photo or
    observation uses (:func:`unused_landmarks`) get no block.  ``given_starts`` False: frame
    photos and their stations start from the closed-form resection, not from the file's xy0, z0, attitude0.

    Returns
    -------
    adjustment : Adjustment
    initial : dict
        ``{station id: {"xy": [...], "source": "..."}}``.

    Examples
    --------
    From the root of a clone of the repository (its ``examples/`` folder is not installed):

    >>> import adjust
    >>> adjustment, initial = adjust.build_adjustment(adjust.load("examples/barcelona_port.toml"))
    >>> adjustment.n_parameters, adjustment.n_observations, adjustment.redundancy
    (15, 15, 0)
    >>> initial["mirador"]["source"]
    'chasles (photo photo1)'
    """
    if model not in MODELS:
        raise ProblemError(f"unknown model {model!r}; choose one of {', '.join(MODELS)}")
    if model == "cross-ratio":
        for photo in problem.photos:
            if photo.camera == "frame":
                raise ProblemError(f"{problem.source}: photo {photo.id!r}: the cross-ratio model takes no frame "
                                   f"photos (it is one-dimensional); use the collinearity model")
            if photo.camera != "projective" or len(photo.landmarks) < 5:
                raise ProblemError(f"{problem.source}: photo {photo.id!r}: the cross-ratio model takes "
                                   f"projective photos with at least 5 landmarks")
            _require_distinct_image_coordinates(problem, photo, "the cross-ratio model")
    problem = without_unused_landmarks(problem)[0]
    blocks, initial = [], {}
    surveyed = planar_points(problem)
    # with several stations, each closed-form start (a minimal five, noisy) is first adjusted from its
    # own photos alone: the joint adjustment then starts from locally consistent stations
    refine = sum(1 for sid in problem.stations if problem.photos_of(sid)) > 1
    refined = _own_resections(problem) if refine else {}
    frames = frame_starts(problem, given_starts)
    survey_starts = _survey_starts(problem, [sid for sid in problem.stations
                                             if not problem.photos_of(sid) and sid in surveyed])
    for sid in problem.stations:
        if not problem.photos_of(sid) and sid not in surveyed:
            continue
        framed = [frames[p.id] for p in sorted(problem.photos_of(sid), key=lambda p: -len(p.landmarks))
                  if p.id in frames]
        if sid in refined:
            xy, source = refined[sid]
        elif framed:
            xy, source = framed[0].centre[:2], framed[0].source
        elif problem.photos_of(sid):
            xy, source = initial_station(problem, sid)
        else:
            xy, source = survey_starts[sid]
        if len(framed) < len(problem.photos_of(sid)):
            check_station(problem, sid, xy)  # a start on a landmark would divide by zero (a 1-D photo)
        initial[sid] = {"xy": [float(v) for v in xy], "source": source}
        blocks.append(ParameterBlock(f"station:{sid}", xy, ("x", "y")))
    for lid, landmark in problem.landmarks.items():
        blocks.append(ParameterBlock(f"landmark:{lid}", landmark.xy, ("x", "y"),
                                     FIXED if landmark.fixed else STOCHASTIC, landmark.covariance))
    heights = {**_levelled_heights(problem, initial), **_station_heights(problem, initial, frames)}
    if heights or any(lm.z is not None for lm in problem.landmarks.values()):
        blocks += height_blocks(problem, heights)
    groups = []
    for photo in problem.photos:
        points = _points(problem, photo)
        station = f"station:{photo.station}"
        landmark_blocks = tuple(f"landmark:{k}" for k in photo.landmarks)
        if photo.camera == "frame":
            frame_blocks, frame_groups = frame_photo(problem, photo, frames[photo.id])
            blocks += frame_blocks
            groups += frame_groups
        elif model == "collinearity":
            kappa, c, u0 = start_camera(photo, points, np.array(initial[photo.station]["xy"]))
            blocks.append(ParameterBlock(f"photo:{photo.id}:orientation", np.array([kappa]), ("kappa",)))
            blocks.append(ParameterBlock(f"photo:{photo.id}:interior", np.array([c, u0]),
                                         ("principal_distance", "principal_point"), *photo.interior_status))
            groups.append(ObservationGroup(
                f"photo:{photo.id}", HorizontalPhoto(len(points)),
                (station, f"photo:{photo.id}:orientation", f"photo:{photo.id}:interior") + landmark_blocks,
                photo.u, photo.u_covariance, tuple(photo.landmarks)))
        else:
            values, covariance = image_cross_ratios(photo.u, photo.covariance)
            a, b, c = photo.landmarks[:3]
            groups.append(ObservationGroup(
                f"photo:{photo.id}", PencilCrossRatio(len(points)), (station,) + landmark_blocks,
                values, covariance, tuple(f"({a},{b},{c},{k})" for k in photo.landmarks[3:])))
    groups += terrain_groups(problem)
    if problem.survey:
        start = {b.name: b.start for b in blocks}
        extra_blocks, extra_groups = survey_groups(problem, start)
        blocks += extra_blocks
        groups += extra_groups
    eliminated = [b.name for b in blocks if b.name.startswith("landmark:")]
    joint = [JointPrior(c.name, tuple(f"landmark:{k}" for k in c.ids), c.covariance)
             for c in problem.landmark_covariances]
    joint += [JointPrior(c.name, tuple(f"{'landmark' if k in problem.landmarks else 'station'}:{k}:z" for k in c.ids),
                         c.covariance) for c in problem.height_covariances]
    return Adjustment(blocks, groups, sigma0=problem.sigma0, linear_solver=linear_solver,
                      eliminate=eliminated, joint_priors=joint), initial


def terrain_groups(problem):
    """The observation of each station on the terrain (``above_ground``): h = z − s(x, y) with its σ
    (:class:`~adjust.models.terrain.HeightAboveSurface` on the problem's DEM)."""
    stations = [s for s in problem.stations.values() if s.above_ground is not None
                and any(p.camera == "frame" for p in problem.photos_of(s.id))]     # 1-D: the level check only
    if not stations:
        return []
    from adjust.models.terrain import HeightAboveSurface
    surface = problem.surface
    return [ObservationGroup(f"terrain:{s.id}", HeightAboveSurface(surface), (f"station:{s.id}", f"station:{s.id}:z"),
                             np.array([s.above_ground]), np.array([[s.above_ground_variance]]), ("above ground",))
            for s in stations]


def _own_problem(problem, sid):
    """The sub-problem of station ``sid``: its (one-dimensional) photos and their landmarks as given; None
    for a station with a frame photo."""
    from dataclasses import replace
    photos = problem.photos_of(sid)
    if any(p.camera == "frame" for p in photos):
        return None
    used = {k for p in photos for k in p.landmarks}
    joint = tuple(c for c in problem.landmark_covariances if used & set(c.ids))
    used |= {k for c in joint for k in c.ids}
    return replace(problem, photos=tuple(photos), survey=(), landmark_covariances=joint,
                   landmarks={k: v for k, v in problem.landmarks.items() if k in used},
                   stations={sid: problem.stations[sid]}, source=f"{problem.source}: station {sid}")


def _own_resections(problem):
    """{station: (xy, source)}: each station with photos adjusted from its own photos alone.

    Stations of one horizontal photo (the shape :func:`adjust.location.stack.stack_shape` accepts) are solved
    together in its compiled stack, from the single path's start; the others one by one, from
    :func:`~adjust.location.initial.initial_station`, without the statistics.  A station whose own adjustment
    fails keeps its closed-form start; a frame photo's station is left out (it has its own start).
    """
    from dataclasses import replace

    ids = [sid for sid in problem.stations if problem.photos_of(sid)]
    subs = {sid: _own_problem(problem, sid) for sid in ids}
    stacked = [sid for sid in ids if subs[sid] is not None and stack_shape(subs[sid]) is not None]
    out = {}
    for chunk, _, solved, starts in solve_stacked([subs[sid] for sid in stacked]):
        for row, i in enumerate(chunk):
            if not solved.failed[row]:
                out[stacked[i]] = (solved.station[row].copy(), f"{starts[row]}, then adjusted from its own photos")
    for sid in ids:
        if sid in out or subs[sid] is None:
            continue
        xy, source = initial_station(problem, sid)      # raises if there is no closed-form start
        out[sid] = (xy, source)
        start = replace(subs[sid], stations={sid: replace(problem.stations[sid], xy0=np.asarray(xy, dtype=float))})
        try:
            adjustment, _ = build_adjustment(start, linear_solver="dense")
            out[sid] = (adjustment.solve().value(f"station:{sid}").copy(),
                        f"{source}, then adjusted from its own photos")
        except SolveError:
            pass
    return out


def landmark_covariance_matrix(problem, ids):
    """The joint a-priori covariance (2n × 2n, order x₁, y₁, …) of landmarks ``ids``: their own 2×2
    blocks, the cross-covariances of a ``[[landmark_covariance]]``, zero for fixed landmarks."""
    position = {k: i for i, k in enumerate(ids)}
    cov = np.zeros((2 * len(ids), 2 * len(ids)))
    for i, k in enumerate(ids):
        if not problem.landmarks[k].fixed:
            cov[2 * i:2 * i + 2, 2 * i:2 * i + 2] = problem.landmarks[k].covariance
    for block in problem.landmark_covariances:
        for a, ka in enumerate(block.ids):
            for b, kb in enumerate(block.ids):
                if ka in position and kb in position:
                    i, j = position[ka], position[kb]
                    cov[2 * i:2 * i + 2, 2 * j:2 * j + 2] = block.covariance[2 * a:2 * a + 2, 2 * b:2 * b + 2]
    return cov


def _first_few(ids, quoted=True):
    """The first :data:`NAMED_UNUSED` ids for a message ("'A', 'B', …" when there are more)."""
    shown = [f"{i!r}" if quoted else str(i) for i in ids[:NAMED_UNUSED]]
    return ", ".join(shown) + (", …" if len(ids) > NAMED_UNUSED else "")


def _direct_start(problem, sid):
    """Start of a station seen by no photo from what names it directly: its xy0, the mean of its observed
    positions, or of the landmarks plus the coordinate differences (baselines) that join it to them; None."""
    station = problem.stations[sid]
    if station.xy0 is not None:
        return station.xy0.copy(), "xy0"
    fixes = [s.values[:2] for s in problem.survey if s.kind in ("position", "space position")
             and s.points[0][0] == sid]
    if fixes:
        return np.mean(fixes, axis=0), "position"
    ends = [(s.points[0], s.values) for s in problem.survey if s.kind == "coordinate difference"]
    baselines = [problem.landmarks[a].xy + d for (a, b), d in ends if b == sid and a in problem.landmarks]
    baselines += [problem.landmarks[b].xy - d for (a, b), d in ends if a == sid and b in problem.landmarks]
    if baselines:
        return np.mean(baselines, axis=0), "coordinate difference"
    return None


def _survey_starts(problem, sids):
    """``{station: (xy, source)}`` of the stations no photo sees: :func:`_direct_start`, else approximate
    coordinates from the observations (:func:`adjust.models.approximate.approximate_points`)."""
    starts = {sid: _direct_start(problem, sid) for sid in sids}
    missing = [sid for sid, start in starts.items() if start is None]
    if missing:
        known = {k: lm.xy for k, lm in problem.landmarks.items()}
        known.update({sid: start[0] for sid, start in starts.items() if start is not None})
        survey = problem.survey
        distances = [(*s.points[0], float(s.values[0])) for s in survey if s.kind == "distance"]
        found, unresolved = approximate_points(
            known, missing,
            direction_sets=[(s.station, {pts[1]: v for pts, v in zip(s.points, s.values)})
                            for s in survey if s.kind == "direction"],
            angles=[(*s.points[0], float(s.values[0])) for s in survey if s.kind == "angle"],
            azimuths=[(*s.points[0], float(s.values[0])) for s in survey if s.kind == "azimuth"],
            distances=distances + _space_lines(problem)[0],
            differences=[(*s.points[0], s.values[:2]) for s in survey if s.kind in ("coordinate difference", "vector")])
        if unresolved:
            named = _first_few(unresolved)
            raise SolveError(f"no initial value for station{'s' if len(unresolved) > 1 else ''} {named}: no photo, "
                             f"no [[positions]] fix or baseline, and the observations make no polar point, "
                             f"intersection, resection or arc intersection of it; give [[stations]] xy0")
        starts.update({sid: (xy, f"approximate coordinates ({how})") for sid, (xy, how) in found.items()})
    return starts


def _space_lines(problem, positions=None):
    """Horizontal distances and height differences from the problem's lines in space, for the starts
    (:func:`adjust.models.approximate.lines_in_space`; ``positions`` the plane starts found so far)."""
    def lines(kind):
        return [(*s.points[0], float(s.values[0]), float(s.offsets[0])) for s in problem.survey if s.kind == kind]
    return lines_in_space(lines("slope distance"), lines("zenith angle"),
                          [(*s.points[0], float(s.values[0])) for s in problem.survey if s.kind == "distance"],
                          [(*s.points[0], s.values) for s in problem.survey if s.kind == "vector"], positions)


def _levelled_heights(problem, initial=None):
    """``{station: (z, fixed)}`` for the stations whose heights survey observations see: the given z (held,
    or stochastic with ``sigma_z``), else z0, else a height along the levelled lines
    (:func:`adjust.models.approximate.approximate_heights`); ``initial`` the plane starts of the stations,
    for zenith angles on lines without a distance."""
    levelled = [sid for sid in problem.stations if sid in height_points(problem)]
    heights = {sid: (problem.stations[sid].z, problem.stations[sid].z_variance is None) for sid in levelled
               if problem.stations[sid].z is not None}
    heights.update({sid: (problem.stations[sid].z0, False) for sid in levelled
                    if sid not in heights and problem.stations[sid].z0 is not None})
    heights.update({s.points[0][0]: (float(s.values[2]), False) for s in problem.survey       # a fix in space
                    if s.kind == "space position" and s.points[0][0] in levelled and s.points[0][0] not in heights})
    missing = [sid for sid in levelled if sid not in heights]
    if missing:
        known = {k: lm.z for k, lm in problem.landmarks.items() if lm.z is not None}
        known.update({sid: z for sid, (z, _) in heights.items()})
        lines = [(*s.points[i], float(s.values[i])) for s in problem.survey if s.kind == "height difference"
                 for i in range(len(s.values))]
        positions = {**{k: lm.xy for k, lm in problem.landmarks.items()},
                     **{sid: start["xy"] for sid, start in (initial or {}).items()}}
        found, unresolved = approximate_heights(known, missing, lines + _space_lines(problem, positions)[1])
        if unresolved:
            named = _first_few(unresolved)
            raise SolveError(f"no initial height for {named}: no z or z0, and no levelled line, zenith angle or "
                             f"vector joins it to a known height; give [[stations]] z0")
        heights.update({sid: (z, False) for sid, z in found.items()})
    return heights


def _station_heights(problem, initial, frames):
    """``{station: (z, fixed)}`` for the stations of frame photos: the given z, else the start of its frame
    photo with the most landmarks (``frames``: :func:`~adjust.location.frame_photos.frame_starts`)."""
    heights = {}
    for sid, station in problem.stations.items():
        framed = [p for p in sorted(problem.photos_of(sid), key=lambda p: -len(p.landmarks)) if p.id in frames]
        if not framed:
            continue
        heights[sid] = ((station.z, station.z_variance is None) if station.z is not None
                        else (float(frames[framed[0].id].centre[2]), False))
        if station.above_ground is not None and station.z0 is None:      # the ground under the start, and above it
            ground = problem.surface(np.array(initial[sid]["xy"]))[0][0]
            if np.isfinite(ground):
                heights[sid] = (float(ground + station.above_ground), False)
        initial[sid]["z"] = heights[sid][0]
    return heights


def variance_component_groups(problem, model="collinearity"):
    """The default variance components: each photo's observations, and all map coordinates."""
    components = {f"photo {p.id}": [f"photo:{p.id}"] for p in problem.photos}
    joint = {k: c.name for c in problem.landmark_covariances for k in c.ids}
    stochastic = list(dict.fromkeys(f"prior:{joint.get(k, f'landmark:{k}')}"
                                    for k, lm in problem.landmarks.items() if not lm.fixed))
    stochastic += [f"prior:landmark:{k}:z" for k, lm in problem.landmarks.items()
                   if lm.z is not None and lm.z_variance is not None]
    if stochastic:
        components["map"] = stochastic
    return components


def _as_problem(problem):
    """A :class:`~adjust.problem.file.Problem` from a Problem or the path of a problem file."""
    if isinstance(problem, Problem):
        return problem
    if isinstance(problem, (str, os.PathLike)):
        return load(problem)
    raise ProblemError(f"solve takes a Problem (adjust.load, adjust.from_dict) or the path of a problem file, "
                       f"got {type(problem).__name__}")


def _closed_form_takes(problem, linear_solver, options):
    """Refuse what the closed form would silently drop: survey observations, a backend, solver options."""
    if problem.survey:
        kinds = ", ".join(sorted({s.kind for s in problem.survey}))
        raise ProblemError(f"{problem.source}: method 'closed-form' uses one photo only, but the problem has "
                           f"survey observations ({kinds}); solve it with method 'adjustment'")
    given = sorted(k for k, v in options.items() if not (k == "backend" and v == "gauss-newton"))
    if linear_solver != "auto":
        given = ["linear_solver"] + given
    if given:
        raise ProblemError(f"method 'closed-form' is not iterated: {', '.join(given)} "
                           f"{'applies' if len(given) == 1 else 'apply'} to method 'adjustment' only")


def solve(problem: Problem | str | os.PathLike[str], method: Literal["adjustment", "closed-form"] = "adjustment",
          model: Literal["collinearity", "cross-ratio"] = "collinearity", *, alpha: float = 0.05,
          alpha0: float = 0.001, beta0: float = 0.80, confidence: float = 0.95, vce: bool = False,
          robust: Literal["huber", "tukey"] | None = None,
          linear_solver: Literal["auto", "dense", "schur", "sparse"] = "auto", max_sight: float = MAX_SIGHT,
          **options: Any) -> Solution:
    """Locate the station(s) of a problem.

    Parameters
    ----------
    problem : Problem, str or path-like
        From :func:`adjust.load`, or the path of a problem file to load.
    method : {"adjustment", "closed-form"}
        The Gauss-Markov adjustment (any number of photos and landmarks), or
        the article's closed form (one projective photo, five landmarks).
    model : {"collinearity", "cross-ratio"}
        Functional model of the adjustment.
    alpha : float
        Significance level of the global test (two-sided χ²), default 0.05.
    alpha0, beta0 : float
        Significance level and power of data snooping (defaults 0.001, 0.80).
    confidence : float
        Probability of the confidence ellipses (default 0.95).
    vce : bool
        Estimate variance components (each photo, the map) — Förstner.
    robust : {None, "huber", "tukey"}
        Iteratively reweighted least squares with this estimator.
    linear_solver : {"auto", "dense", "schur", "sparse"}
        Dense normal equations, the sparse Schur-complement path, or a sparse Cholesky of the
        whole normal matrix (``"auto"``: see :class:`adjust.engine.adjustment.Adjustment`).
    max_sight : float
        A station farther than this [m] from its nearest landmark gets a warning (default 100 km).
    **options
        Passed to the solver backend: ``backend`` ("gauss-newton", the default, or "ceres", the ``ceres``
        extra), and its options: ``max_iterations``, ``xtol``, ``ftol``, ``progress`` (a callable of the
        iteration, the cost and the step); Ceres takes ``max_iterations``, ``losses``, ``linear_solver`` and its
        tolerances. Another name is refused (ProblemError).

    Returns
    -------
    Solution

    Raises
    ------
    ProblemError
        Bad options or a problem the method does not take (exit status 2); landmarks given as
        ``lonlat`` that are evidently ``[lat, lon]`` (see :func:`_check_lonlat_order`).
    SolveError
        A configuration that cannot be solved, with its reason (exit status 3).

    Examples
    --------
    From the root of a clone of the repository (its ``examples/`` folder is not installed):

    >>> import adjust
    >>> solution = adjust.solve("examples/barcelona_port.toml")
    >>> solution.stations["mirador"].xy.round(1)
    array([-3932.1, -1852.2])
    >>> closed = adjust.solve("examples/barcelona_port.toml", method="closed-form")   # the article's closed form
    >>> closed.stations["mirador"].xy.round(1)
    array([-3932.1, -1852.2])
    """
    problem = _as_problem(problem)
    if isinstance(max_sight, bool) or not (isinstance(max_sight, (int, float)) and 0 < max_sight < np.inf):
        raise ProblemError(f"max_sight must be a finite positive distance in metres, got {max_sight!r}")
    arguments = dict(method=method, model=model, alpha=alpha, alpha0=alpha0, beta0=beta0, confidence=confidence,
                     vce=vce, robust=robust, linear_solver=linear_solver, max_sight=max_sight, **options)
    with blas_threads():    # the solve and its statistics: small matrices, one BLAS thread (adjust.engine.threads)
        solution = _solve(problem, **arguments)
        _check_lonlat_order(problem, solution, arguments)
    return solution


def _mirrored(problem, solution):
    """Whether a horizontal photo of the solution is mirrored: c ≤ 0, or a landmark behind its camera
    (:func:`~adjust.location.caveats.camera_faults`)."""
    for photo in problem.photos:
        camera = solution.cameras[photo.id]
        if photo.camera == "frame" or camera.principal_distance is None:
            continue
        mirrored, behind = solution.camera_faults[photo.id]
        if mirrored or behind:
            return True
    return False


def _lonlat_swapped(problem):
    """The problem with every landmark's (lon, lat) read as (lat, lon) — None unless given in lon/lat.

    For the check of the order only: the map covariances are kept as they are (the scale factor of the
    swapped plane differs from the problem's by < 1e-3 within its 200 km) and stations start from the
    closed form.
    """
    from dataclasses import replace

    from adjust.problem.crs import WGS84, Georeference
    georeference = problem.georeference
    if georeference is None or georeference.crs != WGS84 or not problem.landmarks:
        return None
    ids = list(problem.landmarks)
    swapped = georeference.lonlat(np.array([problem.landmarks[k].xy for k in ids]))[:, ::-1]
    if np.any(np.abs(swapped[:, 1]) > 90):
        return None
    other = Georeference.centred(WGS84, swapped)
    plane = other.from_geodetic(swapped)
    landmarks = {k: replace(problem.landmarks[k], xy=plane[i]) for i, k in enumerate(ids)}
    stations = {sid: replace(st, xy0=None) for sid, st in problem.stations.items()}
    return replace(problem, landmarks=landmarks, stations=stations, georeference=other)


def _check_lonlat_order(problem, solution, arguments):
    """Raise when ``lonlat = [lat, lon]`` is evident: as given a photo comes out mirrored, swapped it does not."""
    if not _mirrored(problem, solution):
        return
    swapped = _lonlat_swapped(problem)
    if swapped is None:
        return
    try:
        other = _solve(swapped, **arguments)
    except (ProblemError, SolveError):
        return
    if _mirrored(swapped, other):
        return
    lon, lat = swapped.georeference.lonlat(next(iter(other.stations.values())).xy)[0]
    raise ProblemError(f"{problem.source}: the landmarks' lonlat look like [lat, lon] (the order web maps copy): "
                       f"read as [lon, lat] the photo comes out mirrored, read as [lat, lon] it does not and the "
                       f"station is at lon {lon:.6f}, lat {lat:.6f}; give lonlat = [lon, lat], or latlon = "
                       f"[lat, lon]")


def _solve(problem, method, model, alpha, alpha0, beta0, confidence, vce, robust, linear_solver, max_sight,
           **options):
    """:func:`solve` of a loaded problem, without the check of the lon/lat order."""
    if not 0 < confidence < 1:
        raise ProblemError(f"confidence must be between 0 and 1, got {confidence}")
    for name, value in (("alpha", alpha), ("alpha0", alpha0), ("beta0", beta0)):
        if not 0 < value < 1:
            raise ProblemError(f"{name} must be between 0 and 1, got {value}")
    if method not in METHODS:
        raise ProblemError(f"unknown method {method!r}; choose one of {', '.join(METHODS)}")
    if robust is not None and robust not in ESTIMATORS:
        raise ProblemError(f"unknown robust estimator {robust!r}; choose one of {', '.join(sorted(ESTIMATORS))}")
    if method == "closed-form" and (vce or robust):
        raise ProblemError("vce and robust need method='adjustment'")
    if vce and robust:
        raise ProblemError("choose either vce or robust, not both")
    if problem.datum == "inner" and (vce or robust or method != "adjustment"):
        raise ProblemError(f"{problem.source}: datum = 'inner' takes the plain adjustment (no vce, no robust, "
                           f"method='adjustment')")
    if method == "closed-form":
        _closed_form_takes(problem, linear_solver, options)
    problem, warnings = without_unused_landmarks(problem)
    warnings = list(problem.notes) + warnings
    warnings += check_problem(problem)
    if problem.terrain is not None and not any(p.camera == "frame" for p in problem.photos):
        warnings.append(f"{problem.source}: dem {problem.terrain.path} changes no estimate: only frame photos "
                        f"(camera = \"frame\", with v) use heights; it serves the check of the one-dimensional "
                        f"photos' level assumption (their caveats)")
    if method == "closed-form":
        return _closed_form(problem, confidence, warnings, max_sight)
    adjustment, initial = build_adjustment(problem, model, linear_solver)
    checked = list(warnings)
    try:
        result, components, robust_info, warnings = _adjust(problem, adjustment, initial, vce, robust, model,
                                                            checked, options)
        behind = behind_in_result(problem, result)
        failure = ("ended with landmarks behind the camera "
                   f"({'; '.join(f'photo {k}: ' + ', '.join(v) for k, v in behind.items())})")
    except ConvergenceError as exc:
        if not _given_frame_starts(problem):
            raise
        behind, failure = True, f"did not converge ({exc})"
    if behind and _given_frame_starts(problem):
        # a false minimum (or none) from the file's start: once more from the closed-form resection
        restart = [f"the file's start {failure}: restarted from the closed-form resection"]
        adjustment, initial = build_adjustment(problem, model, linear_solver, given_starts=False)
        result, components, robust_info, warnings = _adjust(problem, adjustment, initial, vce, robust, model,
                                                            checked + restart, options)
        behind = behind_in_result(problem, result)
        tried = "the file's start and from the closed-form resection"
    else:
        tried = ", ".join(dict.fromkeys(info["source"] for info in initial.values()))
    require_in_front(problem, behind, tried)
    diagnostics = Diagnostics(result, alpha=alpha, alpha0=alpha0, beta0=beta0,
                              reliability_blocks=[f"station:{sid}" for sid in initial], reliability_scope="concerned",
                              excluded=robust_info["rejected"] if robust_info else 0)
    normal = result.normal_equations
    weakest = normal.weakest() if normal.condition_number > WEAK_CONDITION else []

    def checks(stations):
        notes = []
        if isinstance(result, InnerConstraintResult):
            over = (f"the datum points {', '.join(problem.datum_points)}" if problem.datum_points
                    else "the start values")
            notes.append(f"datum = 'inner': what the observations leave free ({', '.join(result.free)}) is "
                         f"fixed by the least change (minimum norm) over {over}: the coordinates and their covariances refer to "
                         f"that choice (a free network: only distances, angles, height differences and "
                         f"residuals are independent of it)")
        notes += check_solution(problem, stations, normal.condition_number, weakest, max_sight)
        return notes + _component_warnings(components)

    return Solution.from_adjustment(problem, result, model, initial, diagnostics=diagnostics,
                                    confidence=confidence, variance_components=components,
                                    robust=robust_info, warnings=warnings, checks=checks)


def _component_warnings(components):
    """What the estimated variance components tell of the stated σ (none without --vce)."""
    notes = []
    for c in (components or {}).values():
        if c.at_boundary:
            notes.append(f"variance component {c.name!r} runs to zero and is held at {c.factor:g}: "
                         f"its stated σ are far too pessimistic, or its errors cannot be told "
                         f"apart from the others'")
        elif c.estimated and c.redundancy < WEAK_COMPONENT:
            notes.append(f"variance component {c.name!r} rests on a redundancy of only "
                         f"{c.redundancy:.1f}: its factor {c.factor:.3g} ± {c.sigma:.2g} is poorly "
                         f"determined")
        elif not c.estimated:
            notes.append(f"variance component {c.name!r} is not estimable (redundancy "
                         f"{c.redundancy:.2f}) and was held at 1")
    return notes


def _given_frame_starts(problem):
    """Whether a frame photo starts from something the file gives (xy0, z0, attitude0) rather than its closed form."""
    frames = [p for p in problem.photos if p.camera == "frame"]
    return any(problem.stations[p.station].xy0 is not None or problem.stations[p.station].z0 is not None
               or p.attitude0 is not None for p in frames)


def _adjust(problem, adjustment, initial, vce, robust, model, warnings, options):
    """(result, variance components, robust info, warnings) of the adjustment as asked for."""
    components = robust_info = None
    try:
        if vce:
            result, estimated, _ = estimate_variance_components(
                adjustment, variance_component_groups(problem, model), **options)
            components = {c.name: c for c in estimated}
        elif robust:
            result, weights, iterations, scale = robust_adjustment(adjustment, robust, **options)
            rejected = sum(int(np.sum(w <= REJECTED_WEIGHT)) for w in weights.values())
            robust_info = {"estimator": robust, "iterations": iterations, "weights": weights, "scale": scale,
                           "rejected": rejected}
        elif problem.datum == "inner":
            network = network_blocks(adjustment, problem)
            if problem.datum_points and not datum_defect(adjustment, network):
                warnings = warnings + ["datum_points ignored: the network has a datum of its own (held or "
                                       "stochastic points), so they are adjusted as the other points (as GNU Gama "
                                       "treats its constrained points in a network that is not free)"]
                result = adjustment.solve(**options)
            else:
                result = solve_inner_constraints(adjustment, network, **options)
        else:
            result = adjustment.solve(**options)
    except NotEstimableError as exc:   # vce on a problem without the redundancy for it
        result = adjustment.solve(**options)
        warnings = warnings + [f"vce ignored: {exc}"]
    except SingularConfigurationError as exc:
        start = {sid: np.array(info["xy"]) for sid, info in initial.items()}
        reasons = explain_singularity(problem, start)
        datum = datum_reason(adjustment) if problem.survey else None
        if datum:           # what the user can act on first; the undetermined parameters after it
            raise SingularConfigurationError(datum + "".join(f"; {r}" for r in reasons) + f" — {exc}") from None
        raise SingularConfigurationError(str(exc) + "".join(f"; {r}" for r in reasons)) from None
    return result, components, robust_info, warnings


def _closed_form(problem, confidence=0.95, warnings=(), max_sight=MAX_SIGHT):
    if len(problem.photos) != 1 or problem.photos[0].camera != "projective" \
            or len(problem.photos[0].landmarks) != 5:
        raise ProblemError(f"{problem.source}: the closed form takes exactly one projective photo "
                           f"with exactly five landmarks; use method='adjustment'")
    photo = problem.photos[0]
    _require_distinct_image_coordinates(problem, photo, "the closed-form covariance")
    points = _points(problem, photo)
    chasles = chasles_station(points, photo.u)
    order = list(chasles.order)
    landmark_cov = landmark_covariance_matrix(problem, [photo.landmarks[i] for i in order])
    propagation = closed_form_covariance(points[order], photo.u[order], chasles.station,
                                         photo.covariance_block(order), landmark_cov)
    camera = initial_camera(photo, points, chasles.station)
    return Solution.from_closed_form(problem, chasles, propagation, camera, confidence=confidence,
                                     warnings=warnings,
                                     checks=lambda stations: check_solution(problem, stations, 0.0, [], max_sight))
