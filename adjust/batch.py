"""Many photo-location problems at once: :func:`solve_many`.

Problems of the common shape — one horizontal photo (projective or calibrated)
of n landmarks, every landmark of the problem seen in it, each stochastic or
fixed, no survey observations, no heights — are grouped by (n, camera) and
solved together by :func:`adjust.batched_compiled.solve_stack` (machine code,
one problem at a time; ``engine="numpy"``: :func:`adjust.batched_gauss_newton.solve_stack`,
numpy vectorised over the problems); every other problem, and every problem
the stack flags as failed (singular, not converging), goes through the
single-problem path :func:`adjust.solve`.

Initial values are those of the single path: the station's ``xy0``, or
:func:`adjust.initial.initial_station`'s search — the article's closed form
on each five-subset in turn, stopping at the first with every landmark in
front and the median reprojection error at its expected size, else the best.
The compiled engine runs that whole search; the numpy engine tries the first
five landmarks and hands a problem whose first candidate fails the rule to
:func:`~adjust.initial.initial_station` itself, as does the compiled engine a
calibrated photo whose five-subsets all fail (the single path goes on to
three-ray resections).  The cameras start from the linear fit at that station,
as in :func:`adjust.initial.initial_camera`.

Results are :class:`BatchResult` objects: light per-problem views of the
stacked arrays, built without copying, whose :meth:`BatchResult.to_dict`
carries the single path's keys for the fields it holds (station, camera,
landmarks, observations, redundancy, σ̂0; not the tests of
:mod:`adjust.diagnostics`, the warnings or the report — for those, solve the
problem with :func:`adjust.solve`).
"""

from __future__ import annotations

from functools import partial

import numpy as np

from . import batched_gauss_newton, batched_initial
from .batched_gauss_newton import MESSAGES, PhotoStack
from .batched_initial import fit_cameras
from .errors import ProblemError, SolveError
from .initial import initial_station
from .location import solve
from .parameters import FIXED, FREE, STOCHASTIC
from .solution import StationEstimate, _deg, _list

__all__ = ["solve_many", "prepare_stack", "noisy_copies", "BatchResult"]


#: The implementations of the stacked solver: machine code (numba), or numpy vectorised over the problems.
ENGINES = ("compiled", "numpy")

#: Problems per stack: the arrays of a few thousand problems stay in the processor's cache (measured best
#: between 2000 and 5000 on the reference machine: ~10 % faster per problem than 20000 at once).
CHUNK = 4096


def _shape(problem):
    """(n, camera) of a problem the stack takes, or None."""
    if len(problem.photos) != 1 or problem.survey or problem.landmark_covariances:
        return None     # the stack holds one 2 × 2 covariance per landmark, no cross-covariances
    photo = problem.photos[0]
    if photo.camera not in ("projective", "calibrated") or set(photo.landmarks) != set(problem.landmarks):
        return None
    if any(lm.z is not None for lm in problem.landmarks.values()):
        return None
    return len(photo.landmarks), photo.camera


def _engine(name, threads=1):
    """(initial_values, solve_stack) of the engine ``name``, as functions of the arrays and the options."""
    if name not in ENGINES:
        raise ProblemError(f"engine must be one of {', '.join(ENGINES)}, got {name!r}")
    if isinstance(threads, bool) or not (isinstance(threads, (int, np.integer)) and threads >= 1):
        raise ProblemError(f"threads must be a positive integer, got {threads!r}")
    if name == "compiled":
        from . import batched_compiled   # imports numba; compiles, or loads the cached kernels, on first use
        return (partial(batched_compiled.initial_values, threads=threads),
                partial(batched_compiled.solve_stack, threads=threads))
    if threads != 1:
        raise ProblemError("threads apply to the compiled engine; the numpy engine runs in one thread")
    return batched_initial.initial_values, batched_gauss_newton.solve_stack


def solve_many(problems, *, confidence=0.95, errors="raise", engine="compiled", threads=1, **options):
    """Solve many problems; the list of :class:`BatchResult`, in the order given.

    Parameters
    ----------
    problems : sequence of Problem
    confidence : float
        Probability of the confidence ellipses (default 0.95).
    errors : {"raise", "return"}
        On a problem that cannot be solved, raise its :class:`~adjust.errors.SolveError`
        (naming the problem's index and source), or put the exception in its place in the list.
    **options
        ``max_iterations``, ``xtol``, ``ftol``, as for :func:`adjust.solve`.

    Notes
    -----
    The results equal those of ``adjust.solve(problem)`` (the same Gauss-Markov
    model, start and stopping rule) to the rounding of the reduced normal
    equations; ``tests/test_batch.py`` checks the station to 1e-9 and the
    covariances to 1e-7, relative.
    """
    if errors not in ("raise", "return"):
        raise ProblemError(f"errors must be 'raise' or 'return', got {errors!r}")
    if not 0 < confidence < 1:
        raise ProblemError(f"confidence must be between 0 and 1, got {confidence}")
    unknown = sorted(set(options) - {"max_iterations", "xtol", "ftol"})
    if unknown:
        raise ProblemError(f"solve_many takes max_iterations, xtol and ftol, not {', '.join(unknown)}")
    _, solve_stack = _engine(engine, threads)
    problems = list(problems)
    results = [None] * len(problems)
    groups = {}
    for i, problem in enumerate(problems):
        shape = _shape(problem)
        groups.setdefault(shape, []).append(i)
    single = groups.pop(None, [])
    for (_, camera), members in groups.items():
        for start in range(0, len(members), CHUNK):
            chunk = members[start:start + CHUNK]
            stack, starts = _stack([problems[i] for i in chunk], camera, engine, threads)
            solved = solve_stack(stack, **options)
            store = _Store(stack, solved, starts)
            for row, i in enumerate(chunk):
                if solved.failed[row]:
                    single.append(i)
                else:
                    results[i] = BatchResult(problems[i], store, row, confidence)
    for i in sorted(single):
        try:
            results[i] = BatchResult.from_solution(solve(problems[i], confidence=confidence, **options))
        except SolveError as exc:
            if errors == "raise":
                raise type(exc)(f"problem {i} ({problems[i].source}): {exc}") from None
            results[i] = exc
    return results


def noisy_copies(problem, count, seed=0):
    """``count`` copies of ``problem`` with every observation drawn anew from its stated covariance.

    u ~ N(u, Σ_u) for each photo, ℓ ~ N(ℓ, Σ_ℓ) for each stochastic landmark (2 × 2), and jointly
    ℓ_block ~ N(ℓ_block, Σ_block) for the landmarks of each ``[[landmark_covariance]]`` block; fixed
    landmarks are kept.  Draws are x + L z with Σ = L Lᵀ (Cholesky) and z standard normal, from
    ``numpy.random.default_rng(seed)``: a Monte Carlo sample for :func:`solve_many`, whose spread the
    a-priori covariance predicts.
    """
    from dataclasses import replace

    rng = np.random.default_rng(seed)
    u = [photo.u + rng.standard_normal((count, len(photo.u))) @ np.linalg.cholesky(photo.covariance).T
         for photo in problem.photos]
    drawn = {}
    joint = {ident for block in problem.landmark_covariances for ident in block.ids}
    for block in problem.landmark_covariances:
        mean = np.concatenate([problem.landmarks[k].xy for k in block.ids])
        values = mean + rng.standard_normal((count, mean.size)) @ np.linalg.cholesky(block.covariance).T
        for i, ident in enumerate(block.ids):
            drawn[ident] = values[:, 2 * i:2 * i + 2]
    for ident, landmark in problem.landmarks.items():
        if not landmark.fixed and ident not in joint:
            drawn[ident] = landmark.xy + rng.standard_normal((count, 2)) @ np.linalg.cholesky(landmark.covariance).T
    copies = []
    for run in range(count):
        landmarks = {k: replace(lm, xy=drawn[k][run]) if k in drawn else lm for k, lm in problem.landmarks.items()}
        photos = tuple(replace(photo, u=values[run]) for photo, values in zip(problem.photos, u))
        copies.append(replace(problem, landmarks=landmarks, photos=photos))
    return copies


def _packed(arrays, shape):
    """One array of the given shape from a flat list of small arrays (concatenated: faster than nested np.array)."""
    return np.concatenate(arrays).reshape(shape)


def _stack(problems, camera, engine="compiled", threads=1):
    """The :class:`PhotoStack` of problems of one shape, and the sources of their starts."""
    photos = [p.photos[0] for p in problems]
    count, zero = len(problems), np.zeros((2, 2))
    calibrated = camera == "calibrated"
    xy0 = [p.stations[ph.station].xy0 for p, ph in zip(problems, photos)]
    stack, accepted = prepare_stack(
        u=np.array([ph.u for ph in photos]), u_covariance=np.array([ph.covariance for ph in photos]),
        landmarks=_packed([p.landmarks[k].xy for p, ph in zip(problems, photos) for k in ph.landmarks],
                          (count, -1, 2)),
        landmark_covariance=_packed([zero if p.landmarks[k].fixed else p.landmarks[k].covariance
                                     for p, ph in zip(problems, photos) for k in ph.landmarks], (count, -1, 2, 2)),
        xy0=np.array([x if x is not None else (np.nan, np.nan) for x in xy0], dtype=float).reshape(-1, 2),
        focal=np.array([ph.focal for ph in photos]) if calibrated else None,
        principal_point=np.array([ph.principal_point for ph in photos]) if calibrated else None, engine=engine,
        threads=threads)
    sources = ["xy0" if x is not None else f"chasles (photo {ph.id})" for x, ph in zip(xy0, photos)]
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
    return stack, sources


def prepare_stack(u, u_covariance, landmarks, landmark_covariance, xy0=None, focal=None, principal_point=None,
                  engine="compiled", threads=1):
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
    engine : {"compiled", "numpy"}
    threads : int
        As for :func:`solve_many`.

    Returns
    -------
    stack : PhotoStack
    accepted : (B,) bool
        Whether the start is the single path's: a given ``xy0``; or a candidate passing
        :func:`adjust.initial.initial_station`'s rule (all landmarks in front, median reprojection error
        at most its expected size, image and map noise), or with the compiled engine the best five-subset
        of a projective photo.  Solve the rejected rows from another start (:func:`solve_many` uses the
        single path's search in Python).
    """
    initial_values, _ = _engine(engine, threads)
    station, kappa, interior, accepted = initial_values(u, u_covariance, landmarks, landmark_covariance, xy0,
                                                        focal, principal_point)
    stack = PhotoStack(u=u, u_covariance=u_covariance, landmarks=landmarks, landmark_covariance=landmark_covariance,
                       station=station, kappa=kappa, interior=interior, interior_free=focal is None)
    return stack, accepted


class _Store:
    """The arrays of one solved stack, shared by its :class:`BatchResult` views."""

    def __init__(self, stack, solved, starts):
        self.stack, self.solved, self.starts = stack, solved, starts
        self.redundancy = stack.u.shape[1] - stack.n_core
        self.projective = stack.interior_free


class BatchResult:
    """One problem's result in :func:`solve_many`: a view of the stacked arrays.

    Attributes and properties carry the single path's names: ``station_id``,
    ``xy``, ``covariance`` (a priori, σ0²Q_xx), ``covariance_posterior``
    (σ̂0²Q_xx, None when r = 0), ``redundancy``, ``variance_factor``,
    ``sigma0_post``, ``residuals`` (image coordinates, v = f(x̂) − u),
    ``redundancy_numbers``, ``converged``, ``iterations``, ``message``;
    :meth:`to_dict` the single path's JSON keys for these fields.
    """

    def __init__(self, problem, store, row, confidence=0.95):
        self.problem, self._store, self._row, self.confidence = problem, store, row, confidence

    @classmethod
    def from_solution(cls, solution):
        """Wrap a :class:`~adjust.solution.Solution` of the single path (an odd-shaped problem)."""
        result = cls(solution.problem, None, 0)
        result._solution = solution
        return result

    _solution = None

    @property
    def station_id(self):
        return self.problem.photos[0].station if self.problem.photos else next(iter(self._solution.stations))

    @property
    def xy(self):
        """Adjusted station [m]."""
        if self._solution is not None:
            return self._solution.stations[self.station_id].xy
        return self._store.solved.station[self._row]

    @property
    def covariance(self):
        """Σ_xx of the station, a priori [m²]."""
        if self._solution is not None:
            return self._solution.stations[self.station_id].covariance
        return self._store.solved.core_covariance[self._row, :2, :2]

    @property
    def redundancy(self):
        """r = n − u."""
        return self._solution.redundancy if self._solution is not None else self._store.redundancy

    @property
    def variance_factor(self):
        """σ̂0² = vᵀPv / r, None when r = 0."""
        if self._solution is not None:
            return None if self._solution.sigma0_post is None else self._solution.sigma0_post ** 2
        if self.redundancy <= 0:
            return None
        return float(self.problem.sigma0 ** 2 * self._store.solved.chi2[self._row] / self.redundancy)

    @property
    def sigma0_post(self):
        """σ̂0, None when r = 0."""
        factor = self.variance_factor
        return None if factor is None else float(np.sqrt(factor))

    @property
    def covariance_posterior(self):
        """Σ̂_xx = σ̂0² Q_xx of the station, None when r = 0."""
        if self._solution is not None:
            return self._solution.stations[self.station_id].covariance_posterior
        factor = self.variance_factor
        return None if factor is None else factor / self.problem.sigma0 ** 2 * self.covariance

    @property
    def residuals(self):
        """v = f(x̂) − u of the image coordinates, in the photo's order."""
        if self._solution is not None:
            return np.array([row["residual"] for row in self._solution.observations])
        return self._store.solved.u_residuals[self._row]

    @property
    def redundancy_numbers(self):
        """r_i of the image coordinates, in the photo's order."""
        if self._solution is not None:
            return np.array([row["redundancy_number"] for row in self._solution.observations])
        return self._store.solved.u_redundancy[self._row]

    @property
    def converged(self):
        return True if self._solution is None else self._solution.converged

    @property
    def iterations(self):
        return self._solution.iterations if self._solution is not None else int(self._store.solved.iterations[self._row])

    @property
    def message(self):
        if self._solution is not None:
            return self._solution.message
        return MESSAGES[int(self._store.solved.status[self._row])]

    @property
    def start(self):
        """(initial station, its source): the ``to_dict()["initial"]`` entry, e.g. ``"chasles (photo p)"``."""
        if self._solution is not None:
            entry = self._solution.initial[self.station_id]
            return np.asarray(entry["xy"], dtype=float), entry["source"]
        return self._store.stack.station[self._row].copy(), self._store.starts[self._row]

    @property
    def solved_by(self):
        """"batch" (the stacked kernel) or "single" (:func:`adjust.solve`)."""
        return "single" if self._solution is not None else "batch"

    def station(self):
        """The :class:`~adjust.solution.StationEstimate` (ellipses, pedal curve)."""
        if self._solution is not None:
            return self._solution.stations[self.station_id]
        post = self.covariance_posterior
        return StationEstimate(self.station_id, self.xy.copy(), self.covariance.copy(),
                               None if post is None else post.copy(), self.confidence,
                               self.redundancy if post is not None else None)

    def to_dict(self):
        """The single path's JSON keys for the fields held (no tests, warnings, report)."""
        if self._solution is not None:
            full = self._solution.to_dict()
            return {key: full[key] for key in _KEYS if key in full}
        problem, solved, row = self.problem, self._store.solved, self._row
        photo = problem.photos[0]
        scale = None if self.variance_factor is None else self.variance_factor / problem.sigma0 ** 2
        core = solved.core_covariance[row]
        sd = np.sqrt(np.diag(core))
        sd_post = None if scale is None else sd * np.sqrt(scale)
        values = [solved.kappa[row], solved.interior[row, 0], solved.interior[row, 1]]
        parameters = {}
        for i, label in enumerate(("kappa_deg", "principal_distance", "principal_point")):
            estimated = i == 0 or self._store.projective
            sigma = sd[i + 2] if estimated else 0.0
            sigma_post = None if sd_post is None else (sd_post[i + 2] if estimated else 0.0)
            convert = np.degrees if i == 0 else float
            parameters[label] = {"value": _deg(values[i]) if i == 0 else float(values[i]),
                                 "sigma": float(convert(sigma)),
                                 "sigma_post": None if sigma_post is None else float(convert(sigma_post)),
                                 "status": FREE if estimated else FIXED}
        index = {k: i for i, k in enumerate(photo.landmarks)}
        landmarks = {}
        for lid, landmark in problem.landmarks.items():
            i = index[lid]
            stochastic = not landmark.fixed
            cov = solved.landmark_covariance[row, i] if stochastic else np.zeros((2, 2))
            entry = {"xy": _list(solved.landmarks[row, i]), "given": _list(landmark.xy),
                     "status": STOCHASTIC if stochastic else FIXED, "cov": _list(cov),
                     "cov_post": None if scale is None else _list(scale * cov)}
            if stochastic:
                entry["residual"] = _list(solved.landmark_residuals[row, i])
                entry["redundancy_numbers"] = _list(solved.landmark_redundancy[row, i])
            landmarks[lid] = entry
        sigmas = np.sqrt(np.diag(photo.covariance))
        residuals = solved.u_residuals[row]
        observations = [{"kind": "image_coordinate", "photo": photo.id, "landmark": k, "axis": "u", "u": float(u),
                         "sigma": float(s), "adjusted": float(u + v), "residual": float(v),
                         "redundancy_number": float(r)}
                        for k, u, s, v, r in zip(photo.landmarks, photo.u, sigmas, residuals,
                                                 solved.u_redundancy[row])]
        start, start_source = self.start
        return {"title": problem.title, "source": problem.source, "method": "adjustment", "model": "collinearity",
                "converged": True, "iterations": self.iterations, "message": self.message,
                "redundancy": self.redundancy, "sigma0_prior": problem.sigma0, "sigma0_post": self.sigma0_post,
                "stations": {self.station_id: self.station().to_dict()},
                "photos": {photo.id: {"station": photo.station, "camera": photo.camera, "parameters": parameters}},
                "landmarks": landmarks, "observations": observations,
                "initial": {"stations": {self.station_id: {"xy": _list(start), "source": start_source}}}}

    def __repr__(self):
        x, y = self.xy
        return f"<BatchResult {self.station_id}=({x:.2f}, {y:.2f}); r={self.redundancy}; {self.solved_by}>"


#: The keys of the single path's JSON a :class:`BatchResult` carries.
_KEYS = ("title", "source", "method", "model", "converged", "iterations", "message", "redundancy", "sigma0_prior",
         "sigma0_post", "stations", "photos", "landmarks", "observations", "initial")
