"""Problems of the common shape as arrays for the stacked kernels (:mod:`adjust.kernels`).

The common shape: one horizontal photo (projective or calibrated) of n landmarks, every landmark of the
problem seen in it, each stochastic or fixed, no survey observations, no heights.  :func:`stack_shape`
says whether a problem has it, :func:`pack_stack` packs problems of one shape into a
:class:`~adjust.kernels.gauss_newton.PhotoStack` with the single path's initial values, and
:func:`solve_stacked` solves a list of problems chunk by chunk, reporting the rows the kernels could not
solve.  :func:`adjust.batch.many.solve_many` and the multi-station starts of
:func:`adjust.location.solver.build_adjustment` both go through it.
"""

from __future__ import annotations

import logging
from functools import lru_cache, partial
from operator import attrgetter

import numpy as np

from adjust.engine.numba_cache import announce_compilation
from adjust.engine.threads import blas_threads
from adjust.about import has_extra, install_hint
from adjust.errors import ProblemError, SolveError, missing_extra
from adjust.kernels import gauss_newton as stack_numpy
from adjust.kernels import initial as stack_initial
from adjust.kernels.gauss_newton import PhotoStack
from adjust.kernels import frame as stack_frame
from adjust.kernels.frame import FrameStack
from adjust.kernels.initial import fit_cameras
from adjust.engine.covariance import dense, is_diagonal
from adjust.location.frame_photos import START_SOURCES, point_covariance, uv_blocks
from adjust.location.initial import initial_station, start_camera
from adjust.models.photo1d import camera_faults
from adjust.models.tilted import EARTH_CURVATURE

__all__ = ["stack_shape", "frame_shape", "pack_stack", "pack_frame_stack", "frame_kernels", "prepare_stack", "solve_stacked", "kernel_engine", "default_engine",
           "engine_name", "stacked_solver", "ENGINES", "CHUNK"]


log = logging.getLogger(__name__)

#: The implementations of the stacked solver: machine code (numba), or numpy vectorised over the problems.
ENGINES = ("compiled", "numpy")

#: Problems per stack: the arrays of a few thousand problems stay in the processor's cache (measured best
#: between 2000 and 5000 on the reference machine: ~10 % faster per problem than 20000 at once).
CHUNK = 4096


_height = attrgetter("z")


def stack_shape(problem):
    """(n, camera) of a problem the stack takes, or None."""
    if len(problem.photos) != 1 or problem.survey or problem.landmark_covariances:
        return None     # the stack holds one 2 × 2 covariance per landmark, no cross-covariances
    photo = problem.photos[0]
    if photo.camera not in ("projective", "calibrated") or problem.landmarks.keys() != set(photo.landmarks):
        return None
    if photo.interior_covariance is not None:
        return None     # the stack holds c, u0 free or fixed, not known to a σ
    if list(map(_height, problem.landmarks.values())).count(None) != len(problem.landmarks):
        return None     # a landmark with a height (no genexpr: this runs once per problem of a batch)
    return len(photo.landmarks), photo.camera


def frame_shape(problem):
    """(n, curvature) of a problem the frame stack takes (:mod:`adjust.kernels.frame`), or None.

    The shape: one calibrated frame photo (``focal``, ``u0``, ``v0`` held, no distortion) of n landmarks, each
    with a height, every landmark of the problem seen in it, each coordinate held or known to a σ (no
    ``z_free``, no cross-covariances), the image coordinates correlated within a landmark only; the station
    and the attitude given no start, height or prior (the closed-form start, as the single path's); no
    survey observations, no DEM.
    """
    if len(problem.photos) != 1 or problem.survey or problem.landmark_covariances or problem.terrain is not None:
        return None
    photo = problem.photos[0]
    if (photo.camera != "frame" or photo.focal is None or photo.distortion or photo.attitude0 is not None
            or photo.interior_covariance is not None or photo.principal_point_covariance is not None
            or set(photo.landmarks) != set(problem.landmarks)):
        return None
    station = problem.stations[photo.station]
    if any(x is not None for x in (station.xy0, station.z, station.z0, station.above_ground)):
        return None
    if any(lm.z is None or lm.z_free for lm in problem.landmarks.values()):
        return None
    n = len(photo.landmarks)
    if not is_diagonal(photo.u_covariance):
        blocks = np.kron(np.eye(n, dtype=bool), np.ones((2, 2), dtype=bool))
        if np.any(photo.u_covariance[~blocks] != 0):
            return None      # the stack holds one 2 × 2 covariance of (u, v) per landmark
    return n, EARTH_CURVATURE if photo.earth_curvature else 0.0


def frame_kernels(name=None, threads=1):
    """(initial_values, solve_frame_stack) of the engine ``name`` for frame stacks: the compiled
    (:mod:`adjust.kernels.frame_compiled`) or the numpy one (:mod:`adjust.kernels.frame`); arguments as
    :func:`kernel_engine`'s (validated there)."""
    if engine_name(name, threads) != "compiled":
        return stack_frame.frame_initial_values, stack_frame.solve_frame_stack
    announce_compilation("adjust.kernels.frame_compiled", "the numba kernels of the frame stack")
    from adjust.kernels import frame_compiled   # imports numba; compiles, or loads the cached kernels, on first use
    return (partial(frame_compiled.frame_initial_values, threads=threads),
            partial(frame_compiled.solve_frame_stack, threads=threads))


def pack_frame_stack(problems, curvature, engine=None, threads=1):
    """The :class:`~adjust.kernels.frame.FrameStack` of problems of one frame shape, started by the single
    path's closed form, and the sources of their starts (None: no start; the single path says why)."""
    photos = [p.photos[0] for p in problems]
    count = len(problems)
    uv = np.array([np.column_stack([ph.u, ph.v]) for ph in photos]).reshape(count, -1, 2)
    n = uv.shape[1]
    uv_covariance = np.array([uv_blocks(ph) for ph in photos]).reshape(count, n, 2, 2)
    landmarks = np.array([[(*p.landmarks[k].xy, p.landmarks[k].z) for k in ph.landmarks]
                          for p, ph in zip(problems, photos)], dtype=float).reshape(count, n, 3)
    landmark_covariance = np.array([[point_covariance(p.landmarks[k]) for k in ph.landmarks]
                                    for p, ph in zip(problems, photos)]).reshape(count, n, 3, 3)
    interior = np.array([(ph.focal, ph.principal_point, ph.principal_point_v) for ph in photos], dtype=float)
    initial_values, _ = frame_kernels(engine, threads)
    reference, centre, source = initial_values(uv, uv_covariance, landmarks, landmark_covariance, interior,
                                               curvature)
    sources = [f"{START_SOURCES[code]} (photo {ph.id})" if code else None for code, ph in zip(source, photos)]
    stack = FrameStack(uv=uv, uv_covariance=uv_covariance, landmarks=landmarks,
                       landmark_covariance=landmark_covariance, interior=interior, reference=reference,
                       centre=centre, curvature=curvature)
    return stack, sources


def default_engine():
    """The engine ``engine=None`` means: "compiled" when numba (the ``fast`` extra) is installed, else "numpy"
    (said once per process, as a note: the numpy kernels are 4–5 times slower)."""
    if has_extra("fast"):
        return "compiled"
    _note_numpy_kernels()
    return "numpy"


@lru_cache(maxsize=1)
def _note_numpy_kernels():
    log.info(f"numba is not installed: the stacked kernels run in numpy, 4–5 times slower; {install_hint('fast')}")


def engine_name(name=None, threads=1):
    """The engine that runs for ``engine=name``: ``name``, or for None :func:`default_engine` (the compiled
    one when ``threads`` are asked: they are its)."""
    if name is None:
        return "compiled" if threads != 1 else default_engine()
    return name


def stacked_solver(name=None, threads=1):
    """The ``made_by`` solver of results of the stacked kernels (:func:`adjust.about.made_by`)."""
    return {"backend": f"stacked gauss-newton ({engine_name(name, threads)} kernels)",
            "linear_solver": "stacked (landmarks eliminated in closed form)"}


def kernel_engine(name=None, threads=1):
    """(initial_values, solve_stack) of the engine ``name`` (None: :func:`default_engine`), as functions of the
    arrays and the options."""
    name = engine_name(name, threads)
    if name not in ENGINES:
        raise ProblemError(f"engine must be one of {', '.join(ENGINES)}, got {name!r}")
    if isinstance(threads, bool) or not (isinstance(threads, (int, np.integer)) and threads >= 1):
        raise ProblemError(f"threads must be a positive integer, got {threads!r}")
    if name == "compiled":
        if not has_extra("fast"):
            raise missing_extra("the compiled engine", "fast")
        announce_compilation("adjust.kernels.compiled", "the numba kernels of the stacked solver")
        from adjust.kernels import compiled   # imports numba; compiles, or loads the cached kernels, on first use
        return (partial(compiled.initial_values, threads=threads),
                partial(compiled.solve_stack, threads=threads))
    if threads != 1:
        raise ProblemError("threads apply to the compiled engine; the numpy engine runs in one thread")
    return stack_initial.initial_values, stack_numpy.solve_stack


def _packed(arrays, shape):
    """One array of the given shape from a flat list of small arrays (concatenated: faster than nested np.array)."""
    return np.concatenate(arrays).reshape(shape)


def _packed_covariances(covariances):
    """(B, n, n) Σ_u of photos of n image coordinates, each held as a matrix or as its diagonal
    (:mod:`adjust.engine.covariance`; diagonals are not made into B matrices one by one)."""
    if all(is_diagonal(c) for c in covariances):
        variances = np.array(covariances)
        count, n = variances.shape
        stacked = np.zeros((count, n, n))
        stacked[:, np.arange(n), np.arange(n)] = variances
        return stacked
    return np.array([dense(c) for c in covariances])


def pack_stack(problems, camera, engine=None, threads=1):
    """The :class:`PhotoStack` of problems of one shape, and the sources of their starts."""
    photos = [p.photos[0] for p in problems]
    count, zero = len(problems), np.zeros((2, 2))
    calibrated = camera == "calibrated"
    xy0 = [p.stations[ph.station].xy0 for p, ph in zip(problems, photos)]
    points = [p.landmarks[k] for p, ph in zip(problems, photos) for k in ph.landmarks]
    stack, accepted = prepare_stack(
        u=np.array([ph.u for ph in photos]), u_covariance=_packed_covariances([ph.u_covariance for ph in photos]),
        landmarks=_packed([lm.xy for lm in points], (count, -1, 2)),
        landmark_covariance=_packed([zero if lm.covariance is None else lm.covariance for lm in points],
                                    (count, -1, 2, 2)),
        xy0=np.array([x if x is not None else (np.nan, np.nan) for x in xy0], dtype=float).reshape(-1, 2),
        focal=np.array([ph.focal for ph in photos]) if calibrated else None,
        principal_point=np.array([ph.principal_point for ph in photos]) if calibrated else None, engine=engine,
        threads=threads)
    sources = ["xy0" if x is not None else
               f"{'three-ray resection' if three else 'chasles'} (photo {ph.id})"
               for x, ph, three in zip(xy0, photos, stack.three_ray)]
    rejected = np.flatnonzero(~accepted)
    for row in rejected:   # the single path's search over subsets (or the three-ray resection), in Python
        try:
            stack.station[row], sources[row] = initial_station(problems[row], photos[row].station)
        except SolveError:
            stack.station[row] = np.nan     # the stack flags it; the single path raises the error
    if rejected.size:
        s, rows = stack, rejected
        kappa, c, u0, *_ = fit_cameras(s.landmarks[rows], s.u[rows], s.station[rows],
                                       s.interior[rows, 0] if calibrated else None,
                                       s.interior[rows, 1] if calibrated else None)
        s.kappa[rows], s.interior[rows] = kappa, np.column_stack([c, u0])
    if not calibrated:      # the single path's camera start where the linear fit is no camera (start_camera)
        mirrored, behind = camera_faults(stack.station, stack.kappa, stack.interior[:, 0], stack.landmarks)
        for row in np.flatnonzero(np.all(np.isfinite(stack.station), axis=1) & (mirrored | np.any(behind, axis=1))):
            points = stack.landmarks[row]
            kappa, c, u0 = start_camera(photos[row], points, stack.station[row])
            stack.kappa[row], stack.interior[row] = kappa, (c, u0)
    return stack, sources


def prepare_stack(u, u_covariance, landmarks, landmark_covariance, xy0=None, focal=None, principal_point=None,
                  engine=None, threads=1):
    """A :class:`PhotoStack` with the single path's initial values, from arrays.

    Parameters
    ----------
    u : (B, n) image coordinates;  u_covariance : (B, n, n) Σ_u
    landmarks : (B, n, 2) map positions;  landmark_covariance : (B, n, 2, 2) Σ_i, zero for fixed landmarks
    xy0 : (B, 2), optional
        Initial stations; NaN rows (or None: all) start from the closed form: the single path's search
        over five-subsets (compiled engine), or the first five landmarks only (numpy engine).
    focal, principal_point : (B,), optional
        c and u0 of calibrated photos (None: projective, c and u0 estimated).
    engine : {"compiled", "numpy"}, optional
        None (default): :func:`default_engine`.
    threads : int
        As for :func:`solve_many`.

    Returns
    -------
    stack : PhotoStack
    accepted : (B,) bool
        Whether the start is the single path's: a given ``xy0``; or a candidate passing
        :func:`adjust.location.initial.initial_station`'s rule (all landmarks in front, median reprojection error
        at most its expected size, image and map noise), or with the compiled engine the best five-subset
        of a projective photo.  Solve the rejected rows from another start (:func:`solve_many` uses the
        single path's search in Python).
    """
    initial_values, _ = kernel_engine(engine, threads)
    station, kappa, interior, accepted, three_ray = initial_values(u, u_covariance, landmarks, landmark_covariance,
                                                                   xy0, focal, principal_point)
    stack = PhotoStack(u=u, u_covariance=u_covariance, landmarks=landmarks, landmark_covariance=landmark_covariance,
                       station=station, kappa=kappa, interior=interior, interior_free=focal is None,
                       three_ray=three_ray)
    return stack, accepted


def solve_stacked(problems, engine=None, threads=1, frames=False, **options):
    """Solve the problems of the common shape in stacks; yields (indices, stack, solved, starts) per chunk.

    ``indices`` are positions in ``problems`` (a list); problems of another shape are left out (see
    :func:`stack_shape`; with ``frames``, also those of :func:`frame_shape`, in
    :class:`~adjust.kernels.frame.FrameStack` chunks solved by the engine's frame kernels, :func:`frame_kernels`).  ``solved.failed[row]`` marks rows the kernel could not solve (singular, not
    converging, no start), for the caller to solve another way.  ``options``: ``max_iterations``, ``xtol``,
    ``ftol``.
    """
    _, solve_stack = kernel_engine(engine, threads)
    groups = {}
    for i, problem in enumerate(problems):
        shape = stack_shape(problem)
        if shape is not None:
            groups.setdefault(shape, []).append(i)
        elif frames:
            shape = frame_shape(problem)
            if shape is not None:
                groups.setdefault(("frame", *shape), []).append(i)
    for key, members in groups.items():
        for start in range(0, len(members), CHUNK):
            chunk = members[start:start + CHUNK]
            with blas_threads():     # arrays of small matrices: one BLAS thread (adjust.engine.threads)
                if key[0] == "frame":
                    stack, starts = pack_frame_stack([problems[i] for i in chunk], key[2], engine, threads)
                    solved = frame_kernels(engine, threads)[1](stack, **options)
                    solved.failed |= np.array([start is None for start in starts])
                else:
                    stack, starts = pack_stack([problems[i] for i in chunk], key[1], engine, threads)
                    solved = solve_stack(stack, **options)
            yield chunk, stack, solved, starts
