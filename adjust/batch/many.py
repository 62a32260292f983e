"""Many photo-location problems at once: :func:`solve_many`.

Problems of the common shape — one horizontal photo (projective or calibrated)
of n landmarks, every landmark of the problem seen in it, each stochastic or
fixed, no survey observations, no heights — are grouped by (n, camera) and
solved together by :func:`adjust.kernels.compiled.solve_stack` (machine code,
one problem at a time; ``engine="numpy"``: :func:`adjust.kernels.gauss_newton.solve_stack`,
numpy vectorised over the problems).  Problems of one calibrated frame photo
(:func:`adjust.location.stack.frame_shape`) are grouped by (n, curvature) and
solved by :func:`adjust.kernels.frame_compiled.solve_frame_stack` (machine
code; ``engine="numpy"``: :func:`adjust.kernels.frame.solve_frame_stack`), their
results :class:`FrameStackedResult`.  Every other problem, and
every problem a stack flags as failed (singular, not converging, a landmark
behind the camera), goes through the single-problem path :func:`adjust.solve`.

Initial values are those of the single path: the station's ``xy0``, or
:func:`adjust.location.initial.initial_station`'s search — the article's closed form
on each five-subset in turn (for a calibrated photo then the three-ray
resection of each three-subset), stopping at the first with every landmark in
front and the median reprojection error at its expected size, else the best.
The compiled engine runs that whole search; the numpy engine tries the first
five landmarks and hands a problem whose first candidate fails the rule to
:func:`~adjust.location.initial.initial_station` itself.  The cameras start from the linear fit at that station,
as in :func:`adjust.location.initial.initial_camera`.

Results are :class:`BatchResult` objects in one of two roles: a
:class:`StackedResult`, a light per-problem view of the stacked arrays, built
without copying, or a :class:`SingleResult`, the single path's
:class:`~adjust.location.solution.Solution`; :meth:`BatchResult.to_dict`
carries the single path's keys for the fields it holds (station, camera,
landmarks, observations, redundancy, σ̂0; not the tests of
:mod:`adjust.stats.diagnostics`, the warnings or the report — for those, solve the
problem with :func:`adjust.solve`).
"""

from __future__ import annotations

from abc import ABC, abstractmethod
from collections.abc import Iterable
from typing import TYPE_CHECKING, Any, Literal, overload

import numpy as np

import adjust.about as about
from adjust.engine.covariance import correlated
from adjust.engine.parameters import FIXED, FREE, STOCHASTIC
from adjust.errors import ProblemError, SolveError
from adjust.engine.termination import MESSAGES
from adjust.output.estimates import (CameraEstimate, LandmarkEstimate, ObservationEstimate, ParameterEstimate,
                                       image_observation, result_document)
from adjust.output.estimates import StationEstimate
from adjust.location.solver import solve
from adjust.kernels.frame import FrameStack
from adjust.location.frame_photos import attitude_estimates
from adjust.location.stack import ENGINES, kernel_engine, prepare_stack, solve_stacked, stacked_solver
from adjust.output.files import json_list

if TYPE_CHECKING:
    from numpy.typing import NDArray

    from adjust.location.solution import Solution
    from adjust.problem.file import Problem

__all__ = ["solve_many", "prepare_stack", "noisy_copies", "BatchResult", "StackedResult", "FrameStackedResult",
           "SingleResult", "ENGINES"]


@overload
def solve_many(problems: Iterable[Problem], *, confidence: float = 0.95, errors: Literal["raise"] = "raise",
               engine: Literal["compiled", "numpy"] | None = None, threads: int = 1,
               **options: Any) -> list[BatchResult]: ...


@overload
def solve_many(problems: Iterable[Problem], *, confidence: float = 0.95, errors: Literal["return"],
               engine: Literal["compiled", "numpy"] | None = None, threads: int = 1,
               **options: Any) -> list[BatchResult | SolveError]: ...


def solve_many(problems: Iterable[Problem], *, confidence: float = 0.95, errors: Literal["raise", "return"] = "raise",
               engine: Literal["compiled", "numpy"] | None = None, threads: int = 1,
               **options: Any) -> list[BatchResult] | list[BatchResult | SolveError]:
    """Solve many problems; the list of :class:`BatchResult`, in the order given.

    Parameters
    ----------
    problems : sequence of Problem
    confidence : float
        Probability of the confidence ellipses (default 0.95).
    errors : {"raise", "return"}
        On a problem that cannot be solved, raise its :class:`~adjust.errors.SolveError`
        (naming the problem's index and source), or put the exception in its place in the list.
    engine : {"compiled", "numpy"}, optional
        The stacked kernels: machine code (numba, the ``fast`` extra) or numpy; None (default): compiled when
        numba is installed (:func:`adjust.location.stack.default_engine`).
    threads : int
        Threads of the compiled engine (default 1).
    **options
        ``max_iterations``, ``xtol``, ``ftol``, as for :func:`adjust.solve`.

    Notes
    -----
    The results equal those of ``adjust.solve(problem)`` (the same Gauss-Markov
    model, start and stopping rule) to the rounding of the reduced normal
    equations; ``tests/batch/test_batch.py`` checks the station to 1e-9 and the
    covariances to 1e-7, relative.

    Examples
    --------
    From the root of a clone of the repository (its ``examples/`` folder is not installed):

    >>> import adjust
    >>> problem = adjust.load("examples/barcelona_port.toml")
    >>> results = adjust.solve_many([problem, problem])
    >>> results[0].xy.round(1), results[0].redundancy
    (array([-3932.1, -1852.2]), 0)
    """
    if errors not in ("raise", "return"):
        raise ProblemError(f"errors must be 'raise' or 'return', got {errors!r}")
    if not 0 < confidence < 1:
        raise ProblemError(f"confidence must be between 0 and 1, got {confidence}")
    unknown = sorted(set(options) - {"max_iterations", "xtol", "ftol"})
    if unknown:
        raise ProblemError(f"solve_many takes max_iterations, xtol and ftol, not {', '.join(unknown)}")
    kernel_engine(engine, threads)     # validates both before any work
    problems = list(problems)
    results: list[Any] = [None] * len(problems)      # each place filled below
    single, stacked = [], np.zeros(len(problems), dtype=bool)
    made_by = about.made_by(stacked_solver(engine, threads))
    for chunk, stack, solved, starts in solve_stacked(problems, engine, threads, frames=True, **options):
        kind = FrameStackedResult if isinstance(stack, FrameStack) else StackedResult
        store = _Store(stack, solved, starts, made_by)
        stacked[chunk] = True
        for row, (i, failed) in enumerate(zip(chunk, solved.failed.tolist())):
            if failed:
                single.append(i)
            else:
                results[i] = kind(problems[i], store, row, confidence)
    single.extend(np.flatnonzero(~stacked).tolist())          # of neither shape (solve_stacked leaves them out)
    for i in sorted(single):
        try:
            results[i] = SingleResult(solve(problems[i], confidence=confidence, **options))
        except SolveError as exc:
            if errors == "raise":
                raise type(exc)(f"problem {i} ({_named(problems[i])}): {exc}") from None
            results[i] = exc
    return results


def noisy_copies(problem, count, seed=0):
    """``count`` copies of ``problem`` with every observation drawn anew from its stated covariance.

    u ~ N(u, Σ_u) for each photo (a frame photo's u₁, v₁, u₂, v₂, … jointly), ℓ ~ N(ℓ, Σ_ℓ) for each
    stochastic landmark (2 × 2), and jointly ℓ_block ~ N(ℓ_block, Σ_block) for the landmarks of each
    ``[[landmark_covariance]]`` block; fixed landmarks are kept; then z ~ N(z, σ_z²) for each landmark
    whose height has a σ.  Draws are x + L z with Σ = L Lᵀ (Cholesky) and z standard normal, from
    ``numpy.random.default_rng(seed)``: a Monte Carlo sample for :func:`solve_many`, whose spread the
    a-priori covariance predicts.
    """
    from dataclasses import replace

    rng = np.random.default_rng(seed)
    u = []
    for photo in problem.photos:
        if photo.v is None:
            u.append(photo.u + correlated(photo.u_covariance, rng.standard_normal((count, len(photo.u)))))
        else:
            uv = np.column_stack([photo.u, photo.v]).ravel()
            u.append(uv + correlated(photo.u_covariance, rng.standard_normal((count, uv.size))))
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
    heights = {k: lm.z + np.sqrt(lm.z_variance) * rng.standard_normal(count)
               for k, lm in problem.landmarks.items() if lm.z is not None and lm.z_variance is not None}
    copies = []
    for run in range(count):
        landmarks = {k: replace(lm, **({"xy": drawn[k][run]} if k in drawn else {}),
                                **({"z": float(heights[k][run])} if k in heights else {}))
                     for k, lm in problem.landmarks.items()}
        photos = tuple(replace(photo, u=values[run]) if photo.v is None else
                       replace(photo, u=values[run][0::2], v=values[run][1::2])
                       for photo, values in zip(problem.photos, u))
        copies.append(replace(problem, landmarks=landmarks, photos=photos))
    return copies


def _named(problem):
    """What names a problem in an error: its source (a file), else its title, else the default source."""
    return problem.title if problem.source == "<problem>" and problem.title else problem.source


class _Store:
    """The arrays of one solved stack, shared by its :class:`BatchResult` views."""

    def __init__(self, stack, solved, starts, made_by):
        self.stack, self.solved, self.starts, self.made_by = stack, solved, starts, made_by
        if isinstance(stack, FrameStack):
            self.redundancy, self.projective = 2 * stack.uv.shape[1] - 6, False
        else:
            self.redundancy = stack.u.shape[1] - stack.n_core
            self.projective = stack.interior_free


class BatchResult(ABC):
    """One problem's result in :func:`solve_many`: the interface of its two roles.

    :class:`StackedResult` is a view of the stacked arrays, :class:`SingleResult` wraps the
    :class:`~adjust.location.solution.Solution` of the single path (a problem of another shape, or one
    the stack flagged).  Both carry the single path's names: ``station_id``, ``xy``, ``covariance``
    (a priori, σ0²Q_xx), ``covariance_posterior`` (σ̂0²Q_xx, None when r = 0), ``redundancy``,
    ``variance_factor``, ``sigma0_prior``, ``sigma0_post``, ``residuals`` (image coordinates,
    v = f(x̂) − u), ``redundancy_numbers``, ``converged``, ``iterations``, ``message``, ``start``,
    ``solved_by``, ``stations`` and ``landmark_estimates`` (typed, by id), :meth:`station`, and
    :meth:`to_dict` the single path's JSON keys for these fields.

    Examples
    --------
    From the root of a clone of the repository (its ``examples/`` folder is not installed):

    >>> import adjust
    >>> (result,) = adjust.solve_many([adjust.load("examples/barcelona_port.toml")])
    >>> result.station_id, result.solved_by in ("batch", "single")
    ('mirador', True)
    >>> sorted(result.to_dict())[:3]
    ['converged', 'initial', 'iterations']
    """

    problem: Problem
    solved_by: str | None = None            # "batch" (the stacked kernel) or "single" (adjust.solve)

    @classmethod
    def from_solution(cls, solution: Solution) -> BatchResult:
        """Wrap a :class:`~adjust.location.solution.Solution` of the single path (an odd-shaped problem)."""
        return SingleResult(solution)

    @property
    def station_id(self) -> str:
        return self.problem.photos[0].station if self.problem.photos else next(iter(self.stations))

    @property
    def sigma0_prior(self) -> float:
        """σ0, the a-priori standard deviation of unit weight."""
        return self.problem.sigma0

    @property
    def sigma0_post(self) -> float | None:
        """σ̂0, None when r = 0."""
        factor = self.variance_factor
        return None if factor is None else float(np.sqrt(factor))

    @property
    @abstractmethod
    def xy(self) -> NDArray[np.float64]:
        """Adjusted station [m]."""

    @property
    @abstractmethod
    def covariance(self) -> NDArray[np.float64]:
        """Σ_xx of the station, a priori [m²]."""

    @property
    @abstractmethod
    def covariance_posterior(self) -> NDArray[np.float64] | None:
        """Σ̂_xx = σ̂0² Q_xx of the station, None when r = 0."""

    @property
    @abstractmethod
    def redundancy(self) -> int:
        """r = n − u."""

    @property
    @abstractmethod
    def variance_factor(self) -> float | None:
        """σ̂0² = vᵀPv / r, None when r = 0."""

    @property
    @abstractmethod
    def residuals(self) -> NDArray[np.float64]:
        """v = f(x̂) − u of the image coordinates, in the photo's order."""

    @property
    @abstractmethod
    def redundancy_numbers(self) -> NDArray[np.float64]:
        """r_i of the image coordinates, in the photo's order."""

    @property
    @abstractmethod
    def observations(self) -> tuple[ObservationEstimate, ...]:
        """The image coordinates with their fit, in the JSON's order (:class:`ObservationEstimate`; the stacks
        compute no local tests)."""

    @property
    @abstractmethod
    def converged(self) -> bool:
        """Whether the iteration met its stopping rule."""

    @property
    @abstractmethod
    def iterations(self) -> int:
        """Gauss-Newton iterations."""

    @property
    @abstractmethod
    def message(self) -> str:
        """How the iteration ended."""

    @property
    @abstractmethod
    def start(self) -> tuple[NDArray[np.float64], str]:
        """(initial station, its source): the ``to_dict()["initial"]`` entry, e.g. ``"chasles (photo p)"``."""

    @property
    @abstractmethod
    def stations(self) -> dict[str, StationEstimate]:
        """``{station id: StationEstimate}``."""

    @property
    @abstractmethod
    def landmark_estimates(self) -> dict[str, LandmarkEstimate]:
        """``{landmark id: LandmarkEstimate}``: the adjusted landmarks."""

    @abstractmethod
    def station(self) -> StationEstimate:
        """The :class:`~adjust.output.estimates.StationEstimate` (ellipses, pedal curve)."""

    @property
    def centre_covariance(self) -> NDArray[np.float64] | None:
        """Σ (3, 3) of the camera centre (x, y, z), a priori [m²], for a station with a height (a frame
        photo's); None for a station in the plane only."""
        return None

    @abstractmethod
    def to_dict(self) -> dict[str, Any]:
        """The single path's JSON keys for the fields held (no tests, warnings, report)."""

    def __repr__(self):
        x, y = self.xy
        return f"<BatchResult {self.station_id}=({x:.2f}, {y:.2f}); r={self.redundancy}; {self.solved_by}>"


class SingleResult(BatchResult):
    """A :class:`BatchResult` of the single path: a view of its :class:`~adjust.location.solution.Solution`."""

    solved_by = "single"

    def __init__(self, solution):
        self.solution = solution
        self.problem = solution.problem

    xy = property(lambda self: self.station().xy)
    covariance = property(lambda self: self.station().covariance)
    covariance_posterior = property(lambda self: self.station().covariance_posterior)
    redundancy = property(lambda self: self.solution.redundancy)
    sigma0_prior = property(lambda self: self.solution.sigma0_prior)
    sigma0_post = property(lambda self: self.solution.sigma0_post)
    converged = property(lambda self: self.solution.converged)
    iterations = property(lambda self: self.solution.iterations)
    message = property(lambda self: self.solution.message)
    stations = property(lambda self: self.solution.stations)
    landmark_estimates = property(lambda self: self.solution.landmark_estimates)

    @property
    def variance_factor(self):
        post = self.solution.sigma0_post
        return None if post is None else post ** 2

    @property
    def residuals(self):
        return np.array([o.residual for o in self.solution.observations])

    @property
    def redundancy_numbers(self):
        return np.array([o.redundancy_number for o in self.solution.observations])

    @property
    def start(self):
        entry = self.solution.initial[self.station_id]
        return np.asarray(entry["xy"], dtype=float), entry["source"]

    def station(self):
        return self.solution.stations[self.station_id]

    @property
    def centre_covariance(self):
        result, name = self.solution.adjustment, f"station:{self.station_id}"
        if result is None or f"{name}:z" not in result.adjustment.blocks:
            return None
        names = [name, f"{name}:z"]
        return np.block([[result.covariance(a, b) for b in names] for a in names])

    @property
    def observations(self):
        return self.solution.observations

    def to_dict(self):
        full = self.solution.to_dict()
        return {key: full[key] for key in _KEYS if key in full}


class StackedResult(BatchResult):
    """A :class:`BatchResult` of the stacked kernels: a view of row ``row`` of a solved stack's arrays."""

    solved_by = "batch"

    def __init__(self, problem, store, row, confidence=0.95):
        self.problem, self._store, self._row, self.confidence = problem, store, row, confidence

    @property
    def xy(self):
        return self._store.solved.station[self._row]

    @property
    def covariance(self):
        return self._store.solved.core_covariance[self._row, :2, :2]

    @property
    def redundancy(self):
        return self._store.redundancy

    @property
    def variance_factor(self):
        if self.redundancy <= 0:
            return None
        return float(self.problem.sigma0 ** 2 * self._store.solved.chi2[self._row] / self.redundancy)

    @property
    def covariance_posterior(self):
        factor = self.variance_factor
        return None if factor is None else factor / self.problem.sigma0 ** 2 * self.covariance

    @property
    def residuals(self):
        return self._store.solved.u_residuals[self._row]

    @property
    def redundancy_numbers(self):
        return self._store.solved.u_redundancy[self._row]

    @property
    def converged(self):
        return bool(self._store.solved.status[self._row] in CONVERGED)

    @property
    def iterations(self):
        return int(self._store.solved.iterations[self._row])

    @property
    def message(self):
        return MESSAGES[int(self._store.solved.status[self._row])]

    @property
    def start(self):
        return self._store.stack.station[self._row].copy(), self._store.starts[self._row]

    @property
    def stations(self):
        return {self.station_id: self.station()}

    def station(self):
        post = self.covariance_posterior
        return StationEstimate(self.station_id, self.xy.copy(), self.covariance.copy(),
                               None if post is None else post.copy(), self.confidence,
                               self.redundancy if post is not None else None)

    @property
    def _scale(self):
        """σ̂0²/σ0², the factor from the a-priori to the a-posteriori covariances (None when r = 0)."""
        return None if self.variance_factor is None else self.variance_factor / self.problem.sigma0 ** 2

    @property
    def camera(self):
        """The :class:`~adjust.output.estimates.CameraEstimate` of the photo (κ [rad], c, u0)."""
        solved, row, photo = self._store.solved, self._row, self.problem.photos[0]
        sd = np.sqrt(np.diag(solved.core_covariance[row]))
        scale = self._scale
        values = (solved.kappa[row], solved.interior[row, 0], solved.interior[row, 1])
        parameters = {}
        for i, name in enumerate(("kappa", "principal_distance", "principal_point")):
            estimated = i == 0 or self._store.projective
            sigma = float(sd[i + 2]) if estimated else 0.0
            sigma_post = None if scale is None else (float(sd[i + 2] * np.sqrt(scale)) if estimated else 0.0)
            parameters[name] = ParameterEstimate(float(values[i]), sigma, sigma_post, FREE if estimated else FIXED,
                                                 angle=i == 0)
        return CameraEstimate(photo.station, photo.camera, parameters)

    @property
    def landmark_estimates(self):
        """The adjusted landmarks; those of a frame stack with their heights."""
        solved, row, scale = self._store.solved, self._row, self._scale
        index = {k: i for i, k in enumerate(self.problem.photos[0].landmarks)}
        heights = solved.landmarks.shape[2] == 3
        landmarks = {}
        for lid, landmark in self.problem.landmarks.items():
            i = index[lid]
            stochastic = not landmark.fixed
            cov = solved.landmark_covariance[row, i] if stochastic or heights else np.zeros((2, 2))
            fit = ({"residual": solved.landmark_residuals[row, i, :2],
                    "redundancy_numbers": solved.landmark_redundancy[row, i, :2]} if stochastic else {})
            if heights:
                sigma_z, sigma_z_post = self._sigma(cov[2, 2])
                fit.update(z=float(solved.landmarks[row, i, 2]), given_z=landmark.z, sigma_z=sigma_z,
                           sigma_z_post=sigma_z_post)
            landmarks[lid] = LandmarkEstimate(solved.landmarks[row, i, :2], landmark.xy,
                                              STOCHASTIC if stochastic else FIXED, cov[:2, :2],
                                              None if scale is None else scale * cov[:2, :2], **fit)
        return landmarks

    def _sigma(self, variance):
        """(σ, σ_post or None) of a variance of the a-priori covariance."""
        scale = self._scale
        sd = float(np.sqrt(variance))
        return sd, None if scale is None else float(sd * np.sqrt(scale))

    @property
    def observations(self):
        photo = self.problem.photos[0]
        return tuple(image_observation(photo.id, k, u, s, v, r) for k, u, s, v, r in
                     zip(photo.landmarks, photo.u, np.sqrt(photo.variances), self.residuals,
                         self.redundancy_numbers))

    def _initial(self):
        """The ``initial`` entry of the station: its start and where it came from."""
        start, source = self.start
        return {"xy": json_list(start), "source": source}

    def to_dict(self):
        photo = self.problem.photos[0]
        return result_document(self, self.problem, made_by=self._store.made_by, method="adjustment",
                               model="collinearity", stations=self.stations, cameras={photo.id: self.camera},
                               landmarks=self.landmark_estimates, observations=self.observations,
                               initial={self.station_id: self._initial()})


class FrameStackedResult(StackedResult):
    """A :class:`BatchResult` of the frame stack (:mod:`adjust.kernels.frame`): a view of row ``row`` of a
    solved :class:`~adjust.kernels.frame.FrameStack`, with the single path's station height, attitude angles
    and landmark heights."""

    @property
    def xy(self):
        return self._store.solved.core[self._row, :2]

    @property
    def covariance(self):
        return self._store.solved.core_covariance[self._row, :2, :2]

    @property
    def centre_covariance(self):
        """Σ (3, 3) of the camera centre (x, y, z), a priori [m²]: the station's with its height."""
        return self._store.solved.core_covariance[self._row, :3, :3]

    @property
    def landmark_redundancy_numbers(self):
        """r (n, 3) of the landmarks' (x, y, z) pseudo-observations, in the photo's order (0 where held)."""
        return self._store.solved.landmark_redundancy[self._row]

    @property
    def residuals(self):
        """v of (u₁, v₁, u₂, v₂, …), the photo's order."""
        return self._store.solved.uv_residuals[self._row].ravel()

    @property
    def redundancy_numbers(self):
        return self._store.solved.uv_redundancy[self._row].ravel()

    @property
    def start(self):
        return self._store.stack.centre[self._row, :2].copy(), self._store.starts[self._row]

    def station(self):
        post = self.covariance_posterior
        sigma_z, sigma_z_post = self._sigma(self._store.solved.core_covariance[self._row, 2, 2])
        return StationEstimate(self.station_id, self.xy.copy(), self.covariance.copy(),
                               None if post is None else post.copy(), self.confidence,
                               self.redundancy if post is not None else None,
                               float(self._store.solved.core[self._row, 2]), sigma_z, sigma_z_post)

    @property
    def camera(self):
        """The :class:`~adjust.output.estimates.CameraEstimate` of the photo: its angles in the photo's
        convention, the held interior orientation and k₁ = 0."""
        solved, row, photo = self._store.solved, self._row, self.problem.photos[0]
        q_theta = solved.core_covariance[row, 3:, 3:]
        scale = self._scale
        parameters = attitude_estimates(photo, solved.rotation[row], solved.core[row, 3:], q_theta,
                                        None if scale is None else scale * q_theta)
        values = (*self._store.stack.interior[row], 0.0)
        for name, value in zip(("principal_distance", "principal_point_u", "principal_point_v", "k1"), values):
            parameters[name] = ParameterEstimate(float(value), 0.0, None if scale is None else 0.0, FIXED)
        return CameraEstimate(photo.station, photo.camera, parameters)

    @property
    def observations(self):
        photo = self.problem.photos[0]
        return tuple(image_observation(photo.id, k, value, sigma, v, r, axis)
                     for (k, axis), value, sigma, v, r in
                     zip(((k, a) for k in photo.landmarks for a in "uv"),
                         np.column_stack([photo.u, photo.v]).ravel(), np.sqrt(photo.variances), self.residuals,
                         self.redundancy_numbers))

    def _initial(self):
        return {**super()._initial(), "z": float(self._store.stack.centre[self._row, 2])}


#: The kernels' status codes of a converged iteration (the keys of MESSAGES but "not converged").
CONVERGED = frozenset(code for code in MESSAGES if code != 0)

#: The keys of the single path's JSON a :class:`BatchResult` carries.
_KEYS = ("title", "source", "source_sha256", "made_by", "method", "model", "converged", "iterations", "message", "redundancy", "sigma0_prior",
         "sigma0_post", "stations", "photos", "landmarks", "observations", "initial")
