"""The result of locating a photo: one object, named access, ``to_dict()`` = the CLI's JSON.

Covariances are always labelled with their scale: ``covariance`` is
σ0² · Q_xx (a priori), ``covariance_posterior`` is σ̂0² · Q_xx (a posteriori,
None when the redundancy is 0).
"""

from __future__ import annotations

from collections.abc import Callable, Iterable, Mapping
from functools import cached_property
from typing import TYPE_CHECKING, Any, Literal

import numpy as np

import adjust.about as about
from adjust.location.georeference import station_report
from adjust.output.estimates import (CameraEstimate, HeightEstimate, LandmarkEstimate, ParameterEstimate,
                                     StationEstimate,
                                       ObservationEstimate, image_observation, named_record,
                                       result_document)
from adjust.location.caveats import camera_faults
from adjust.location.exif_check import gps_checks
from adjust.location.frame_photos import frame_parameters
from adjust.location.initial import initial_camera
from adjust.location.survey import in_plane, instrument_estimates, require_plane, survey_rows, terrain_rows
from adjust.output.answer import answer
from adjust.output.files import FrozenMapping, json_list

if TYPE_CHECKING:
    from matplotlib.axes import Axes

    from adjust.engine.result import AdjustmentResult
    from adjust.output.answer import Answer
    from adjust.problem.file import Problem
    from adjust.stats.diagnostics import Diagnostics, GlobalTest
    from adjust.stats.vce import VarianceComponent

__all__ = ["Solution"]


def _sigma_post(result, block):
    """σ̂ of a one-component block (a height), None when r = 0."""
    covariance = result.covariance(block, posterior=True)
    return None if covariance is None else float(np.sqrt(covariance[0, 0]))


def camera_fault_table(problem, stations, cameras):
    """{photo id: (mirrored, [landmarks behind])} of every photo with a camera at the solution
    (:func:`~adjust.location.caveats.camera_faults`), made once for the warnings, the caveats and the solver."""
    return {photo.id: camera_faults(problem, photo, stations[photo.station], cameras[photo.id])
            for photo in problem.photos if cameras[photo.id].principal_distance is not None}


def _camera_warnings(problem, cameras, faults):
    """Mirrored images (c < 0) and landmarks behind the camera, at the solution (``faults``: the table)."""
    warnings = []
    for photo in problem.photos:
        if photo.id not in faults:
            continue
        c = cameras[photo.id].principal_distance
        mirrored, behind = faults[photo.id]
        if mirrored:
            warnings.append(f"photo {photo.id}: the principal distance is not positive ({c:.1f}): the image is "
                            f"mirrored, or the map is (x must point east, y north, u grow to the right)")
        if behind:
            warnings.append(f"photo {photo.id}: landmark(s) {', '.join(behind)} behind the camera: no photograph "
                            f"is taken so (a spurious solution, from a wrong start of its camera, or a blunder); "
                            f"its station is not located")
    return warnings


#: The camera blocks of a horizontal photo: (block suffix, parameter names, angles?); frame photos:
#: :func:`~adjust.location.frame_photos.frame_parameters`.
_HORIZONTAL_LAYOUT = (("orientation", ("kappa",), True), ("interior", ("principal_distance", "principal_point"), False))


class Solution:
    """Stations, cameras, adjusted landmarks and observations of a solved problem; immutable.

    Build it with :meth:`from_adjustment` or :meth:`from_closed_form`; read it by
    name (``solution.stations["X"].covariance``, ``solution.cameras["p"].kappa``
    [rad], ``solution.landmark_estimates["A"].xy``), print :meth:`summary`, or
    write :meth:`to_dict` as JSON (``photos`` and ``landmarks`` are its sections).

    Examples
    --------
    From the root of a clone of the repository (its ``examples/`` folder is not installed):

    >>> import adjust
    >>> solution = adjust.solve(adjust.load("examples/barcelona_port.toml"))
    >>> station = solution.stations["mirador"]
    >>> station.xy.round(1), solution.redundancy
    (array([-3932.1, -1852.2]), 0)
    >>> solution.to_dict()["made_by"]["linear_solver"]
    'dense'
    """

    problem: Problem
    title: str
    method: str
    model: str
    converged: bool
    iterations: int
    message: str
    redundancy: int
    sigma0_prior: float
    sigma0_post: float | None
    stations: dict[str, StationEstimate]
    cameras: dict[str, CameraEstimate]
    landmark_estimates: dict[str, LandmarkEstimate]
    observations: tuple[ObservationEstimate, ...]
    initial: dict[str, dict[str, Any]] | None
    closed_form: dict[str, Any] | None
    adjustment: AdjustmentResult | None
    diagnostics: Diagnostics | None
    variance_components: dict[str, VarianceComponent] | None
    robust: dict[str, Any] | None
    instruments: dict[str, Any]
    heights: dict[str, HeightEstimate]
    warnings: list[str]
    camera_faults: Mapping[str, tuple[bool, list[str]]]
    made_by: dict[str, Any]

    def __init__(self, *, problem: Problem, method: str, model: str, converged: bool, iterations: int, message: str,
                 redundancy: int, sigma0_prior: float, sigma0_post: float | None,
                 stations: dict[str, StationEstimate], cameras: dict[str, CameraEstimate],
                 landmark_estimates: dict[str, LandmarkEstimate], observations: Iterable[ObservationEstimate],
                 initial: dict[str, dict[str, Any]] | None = None, closed_form: dict[str, Any] | None = None,
                 adjustment: AdjustmentResult | None = None, warnings: Iterable[str] = (),
                 diagnostics: Diagnostics | None = None, variance_components: dict[str, VarianceComponent] | None = None,
                 robust: dict[str, Any] | None = None, instruments: dict[str, Any] | None = None,
                 made_by: dict[str, Any] | None = None, heights: dict[str, HeightEstimate] | None = None,
                 camera_faults: dict[str, tuple[bool, list[str]]] | None = None) -> None:
        self.__dict__.update(
            problem=problem, title=problem.title, method=method, model=model, converged=converged,
            iterations=iterations, message=message, redundancy=redundancy, sigma0_prior=sigma0_prior,
            sigma0_post=sigma0_post,
            #: ``{station id: StationEstimate}``
            stations=stations,
            #: ``{photo id: CameraEstimate}`` (κ in radians)
            cameras=cameras,
            #: ``{landmark id: LandmarkEstimate}``
            landmark_estimates=landmark_estimates,
            #: the observations (image coordinates, cross-ratios, survey) with their fit and tests, in the
            #: order of the JSON's rows (:class:`~adjust.output.estimates.ObservationEstimate`)
            observations=tuple(observations),
            #: ``{station id: {"xy": [...], "source": ...}}``: the start values (None for the closed form)
            initial=initial, closed_form=closed_form,
            #: the engine's :class:`~adjust.engine.result.AdjustmentResult` (None for the closed form)
            adjustment=adjustment,
            #: the tests (:class:`~adjust.stats.diagnostics.Diagnostics`; None for the closed form)
            diagnostics=diagnostics,
            #: ``{name: VarianceComponent}`` when estimated
            variance_components=variance_components,
            #: ``{"estimator": …, "iterations": …}`` of a robust adjustment (weights are in the observations)
            robust=robust,
            #: ``{instrument: {"scale": {...}, "constant": {...}}}`` of the distance instruments (empty: none)
            instruments=instruments or {},
            #: ``{point id: HeightEstimate}`` of the points seen only in height (levelling); empty: none
            heights=heights or {},
            #: one line per condition the user should know of (weak geometry, mirrored image, …)
            warnings=list(warnings),
            #: ``{photo id: (mirrored, [landmarks behind])}`` of the cameras at the solution (camera_fault_table)
            camera_faults=FrozenMapping(camera_faults if camera_faults is not None
                                        else camera_fault_table(problem, stations, cameras)),
            #: program, version, date of the solve, backend and linear solver (:func:`adjust.about.made_by`)
            made_by=made_by if made_by is not None else about.made_by(
                {"backend": getattr(adjustment, "backend", "closed form"),
                 "linear_solver": getattr(adjustment, "linear_solver", None)}))

    def __setattr__(self, name, value):
        raise AttributeError(f"a Solution is immutable: cannot set {name!r}")

    def __delattr__(self, name):
        raise AttributeError(f"a Solution is immutable: cannot delete {name!r}")

    @property
    def global_test(self) -> GlobalTest | None:
        """The global test of the variance factor, or None (r = 0, closed form)."""
        return None if self.diagnostics is None else self.diagnostics.global_test

    @cached_property
    def photos(self) -> dict[str, dict[str, Any]]:
        """The JSON's ``photos``: ``{photo id: {"station", "camera", "parameters": {...}}}`` (angles in degrees)."""
        return {pid: camera.to_dict() for pid, camera in self.cameras.items()}

    @cached_property
    def georeference(self) -> dict[str, Any] | None:
        """The JSON's ``georeference``: the plane and each station in the input CRS
        (:func:`adjust.location.georeference.station_report`), None for a problem in a plane of its own."""
        g = self.problem.georeference
        return None if g is None else station_report(g, self)

    @cached_property
    def landmarks(self) -> dict[str, dict[str, Any]]:
        """The JSON's ``landmarks``: ``{landmark id: {"xy", "given", "status", "cov", "cov_post", …}}``."""
        return {lid: landmark.to_dict() for lid, landmark in self.landmark_estimates.items()}

    # ---------------------------------------------------------------- builders
    @classmethod
    def from_adjustment(cls, problem: Problem, result: AdjustmentResult, model: str,
                        initial: dict[str, dict[str, Any]], *, diagnostics: Diagnostics | None = None,
                        confidence: float = 0.95, variance_components: dict[str, VarianceComponent] | None = None,
                        robust: dict[str, Any] | None = None, warnings: Iterable[str] = (),
                        checks: Callable[[dict[str, StationEstimate]], list[str]] | None = None) -> Solution:
        """Collect a solved adjustment of a photo-location problem (and its tests).

        ``warnings`` are the problem's; ``checks(stations)``, given the station estimates, returns the
        warnings at the solution, written after those of the cameras.
        """
        post = result.variance_factor is not None      # r > 0 (not covariance_posterior: the u × u matrix)
        tests = {} if diagnostics is None else {(t.group, t.index): t for t in diagnostics.observations}
        station_blocks = [f"station:{sid}" for sid in initial]

        def test_fields(group, i):
            test = tests.get((group, i))
            if test is None:
                return {}
            fields = test.to_dict(station_blocks)
            if fields["mdb_shift"] is not None:
                fields["mdb_shift"] = {name.split(":", 1)[1]: shift for name, shift in fields["mdb_shift"].items()}
            if robust is not None:
                fields["weight"] = float(robust["weights"][group][i])
            return fields

        def sd(cov):
            return np.sqrt(np.diag(cov))

        stations = {}
        for sid in initial:
            name = f"station:{sid}"
            z = sigma_z = sigma_z_post = None
            if f"{name}:z" in result.adjustment.blocks:
                z = float(result.value(f"{name}:z")[0])
                sigma_z = float(np.sqrt(result.covariance(f"{name}:z")[0, 0]))
                sigma_z_post = _sigma_post(result, f"{name}:z")
            stations[sid] = StationEstimate(sid, result.value(name).copy(), result.covariance(name),
                                            result.covariance(name, posterior=True) if post else None,
                                            confidence, result.redundancy if post else None, z, sigma_z,
                                            sigma_z_post)
        cameras = {}
        for photo in problem.photos:
            parameters = {}
            if photo.camera == "frame":
                parameters = frame_parameters(result, photo)
            elif model == "collinearity":
                for suffix, names, angle in _HORIZONTAL_LAYOUT:
                    block = f"photo:{photo.id}:{suffix}"
                    value = result.value(block)
                    status = result.adjustment.blocks[block].status
                    s_prior = sd(result.covariance(block))
                    s_post = sd(result.covariance(block, posterior=True)) if post else None
                    for i, name in enumerate(names):
                        parameters[name] = ParameterEstimate(float(value[i]), float(s_prior[i]),
                                                             None if s_post is None else float(s_post[i]),
                                                             status, angle)
            if model == "cross-ratio" and photo.camera != "frame":
                # the cross-ratios eliminate the camera; report the one the adjusted geometry implies
                points = np.array([result.value(f"landmark:{k}") for k in photo.landmarks])
                camera = initial_camera(photo, points, result.value(f"station:{photo.station}"))
                for name, value in zip(("kappa", "principal_distance", "principal_point"), camera):
                    parameters[name] = ParameterEstimate(float(value), None, None, "derived", name == "kappa")
            cameras[photo.id] = CameraEstimate(photo.station, photo.camera, parameters)
        landmarks = {}
        result.block_covariances([f"landmark:{lid}" for lid in problem.landmarks])    # all at once, then cached
        for lid, landmark in problem.landmarks.items():
            name = f"landmark:{lid}"
            status = result.adjustment.blocks[name].status
            heights: dict[str, Any] = {}
            if f"{name}:z" in result.adjustment.blocks:
                heights = {"z": float(result.value(f"{name}:z")[0]), "given_z": landmark.z,
                           "sigma_z": float(np.sqrt(result.covariance(f"{name}:z")[0, 0])),
                           "sigma_z_post": _sigma_post(result, f"{name}:z")}
            fit: dict[str, Any] = {}
            if status == "stochastic":
                group, rows = result.adjustment.prior_rows[name]
                fit = {"residual": result.residuals(group)[rows],
                       "redundancy_numbers": result.redundancy_numbers(group)[rows],
                       "tests": {axis: test_fields(group, rows.start + i) for i, axis in enumerate(("x", "y"))}
                       if tests else None}
            landmarks[lid] = LandmarkEstimate(result.value(name).copy(), landmark.xy, status,
                                              result.covariance(name),
                                              result.covariance(name, posterior=True) if post else None,
                                              **fit, **heights)
        observations = []
        for photo in problem.photos:
            group = f"photo:{photo.id}"
            values = result.group(group)
            residuals = result.residuals(group)
            numbers = result.redundancy_numbers(group)
            sigmas = np.sqrt(values.variances)
            if robust is not None:  # report the stated σ, not the reweighted one
                sigmas = sigmas * np.sqrt(robust["weights"][group])
            for i, label in enumerate(values.labels):
                if photo.camera == "frame" or model == "collinearity":
                    landmark, axis = label.rsplit(".", 1) if photo.camera == "frame" else (label, "u")
                    observations.append(image_observation(photo.id, landmark, values.values[i], sigmas[i],
                                                          residuals[i], numbers[i], axis, test_fields(group, i)))
                else:
                    observations.append(ObservationEstimate(
                        "cross_ratio", float(values.values[i]), float(sigmas[i]),
                        float(values.values[i] + residuals[i]), float(residuals[i]), float(numbers[i]),
                        photo=photo.id, landmark=photo.landmarks[3 + i],
                        landmarks=(*photo.landmarks[:3], photo.landmarks[3 + i]), tests=test_fields(group, i)))
        if problem.survey:
            observations += survey_rows(problem, result, test_fields)
        observations += terrain_rows(problem, result, test_fields)
        faults = camera_fault_table(problem, stations, cameras)
        warnings = [*warnings, *_camera_warnings(problem, cameras, faults)]
        warnings += checks(stations) if checks is not None else []
        return cls(problem=problem, method="adjustment", model=model, converged=result.converged,
                   iterations=result.iterations, message=result.message, redundancy=result.redundancy,
                   sigma0_prior=result.sigma0_prior, sigma0_post=result.sigma0_post, stations=stations,
                   cameras=cameras, landmark_estimates=landmarks, observations=observations, initial=initial,
                   adjustment=result, warnings=warnings, diagnostics=diagnostics,
                   variance_components=variance_components, robust=robust,
                   instruments=instrument_estimates(problem, result), heights=_heights(problem, result, initial),
                   camera_faults=faults)

    @classmethod
    def from_closed_form(cls, problem: Problem, chasles: Any, propagation: dict[str, Any],
                         camera: tuple[float, float, float], *, confidence: float = 0.95,
                         warnings: Iterable[str] = (),
                         checks: Callable[[dict[str, StationEstimate]], list[str]] | None = None) -> Solution:
        """Collect the article's closed form (one projective photo, five landmarks); ``checks`` as in
        :meth:`from_adjustment`."""
        photo = problem.photos[0]
        kappa, c, u0 = camera
        stations = {photo.station: StationEstimate(photo.station, chasles.station.copy(), propagation["covariance"],
                                                   None, confidence)}
        cameras = {photo.id: CameraEstimate(photo.station, photo.camera, {
            "kappa": ParameterEstimate(float(kappa), None, None, "free", angle=True),
            "principal_distance": ParameterEstimate(float(c), None, None, "free"),
            "principal_point": ParameterEstimate(float(u0), None, None, "free")})}
        landmarks = {lid: LandmarkEstimate(l.xy, l.xy, "fixed" if l.fixed else "stochastic",
                                           np.zeros((2, 2)) if l.covariance is None else l.covariance, None)
                     for lid, l in problem.landmarks.items()}
        sigmas = np.sqrt(photo.variances)
        observations = [image_observation(photo.id, k, u, s, 0.0, 0.0, axis=None)
                        for k, u, s in zip(photo.landmarks, photo.u, sigmas)]
        names = [photo.landmarks[i] for i in chasles.order]
        closed_form = {
            "labels": dict(zip("ABCDE", names)), "r": chasles.r, "s": chasles.s,
            "conics": {"r": json_list(chasles.conics[0]), "s": json_list(chasles.conics[1]),
                       "terms": ["x^2", "y^2", "xy", "x", "y", "1"]},
            "h": propagation["h"], "j": propagation["j"], "k": propagation["k"],
            "M": json_list(propagation["M"]), "det_M": propagation["det_M"]}
        faults = camera_fault_table(problem, stations, cameras)
        warnings = [*warnings, *_camera_warnings(problem, cameras, faults)]
        warnings += checks(stations) if checks is not None else []
        return cls(problem=problem, method="closed-form", model="chasles", converged=True, iterations=0,
                   message="closed form (intersection of two Chasles conics)", redundancy=0,
                   sigma0_prior=problem.sigma0, sigma0_post=None, stations=stations,
                   cameras=cameras, landmark_estimates=landmarks, observations=observations,
                   initial=None, closed_form=closed_form, warnings=warnings, camera_faults=faults)

    # ----------------------------------------------------------------- output
    def to_dict(self) -> dict[str, Any]:
        """The JSON document written by ``adjust solve --json``."""
        out = result_document(self, self.problem, made_by=self.made_by, method=self.method, model=self.model,
                              stations=self.stations, cameras=self.cameras, landmarks=self.landmark_estimates,
                              observations=self.observations, warnings=self.warnings, initial=self.initial)
        if self.closed_form is not None:
            out["closed_form"] = self.closed_form
        if self.diagnostics is not None:
            test = self.diagnostics.global_test
            out["global_test"] = None if test is None else test.to_dict()
            out["testing"] = self.diagnostics.to_dict()
        if self.variance_components is not None:
            out["variance_components"] = {name: c.to_dict() for name, c in self.variance_components.items()}
        if self.instruments:
            out["instruments"] = self.instruments
        if self.heights:
            out["heights"] = {pid: named_record(getattr(self.problem.stations.get(pid), "name", ""), h.to_dict())
                              for pid, h in self.heights.items()}
        if self.robust is not None:
            out["robust"] = {key: self.robust[key] for key in ("estimator", "iterations", "scale", "rejected")}
        if self.georeference is not None:
            out["georeference"] = self.georeference
        exif = {p.id: {**p.exif.info.to_dict(), "gps_sigma_used_m": p.exif.gps_sigma_m,
                       "gps_sigma_source": p.exif.gps_sigma_source, "gps_prior": p.exif.prior,
                       "calibrated_from_exif": p.exif.calibrated} for p in self.problem.photos if p.exif is not None}
        if exif:
            out["exif"] = exif
        out["answer"] = self.answer.to_dict()
        return out

    @cached_property
    def gps_checks(self) -> dict[str, Any]:
        """``{station: {...}}``: the distance to the photos' EXIF GPS and its tests
        (:func:`adjust.location.exif_check.gps_checks`)."""
        return gps_checks(self)

    @cached_property
    def caveats(self) -> dict[str, list[str]]:
        """``{station id: [sentence, …]}``: why a station's stated region may not hold the truth
        (:func:`adjust.location.caveats.caveats`; an empty list when there is no such reason)."""
        from adjust.location.caveats import caveats
        return caveats(self)

    @cached_property
    def defaults(self) -> list[str]:
        """The σ the problem left out and got by default (:mod:`adjust.problem.defaults`), one sentence each."""
        out = [f"photo {p.id}: image σ {p.sigma_default}" for p in self.problem.photos if p.sigma_default]
        from adjust.problem.exif import PRINCIPAL_POINT_SIGMA
        out += [f"photo {p.id}: principal point at the image centre ({p.principal_point:g}, {p.principal_point_v:g}) "
                f"± {np.sqrt(p.principal_point_covariance[0, 0]):.3g} px ({100 * PRINCIPAL_POINT_SIGMA:g} % of the "
                f"width: an uncropped photo), c estimated" for p in self.problem.photos
                if p.exif is not None and p.exif.centred and p.principal_point_covariance is not None]
        ids = [k for k, lm in self.problem.landmarks.items() if lm.sigma_default]
        if ids:
            from adjust.problem.defaults import MAP_SIGMA_M
            out.append(f"{len(ids)} landmark{'s' if len(ids) > 1 else ''} ({', '.join(ids)}): map σ default "
                       f"{MAP_SIGMA_M:g} m (a point read off a web map)")
        dem = [k for k in self.problem.terrain_heights if k in self.problem.landmarks]
        if dem:
            from adjust.problem.dem import DEM_SIGMA_M
            out.append(f"{len(dem)} landmark{'s' if len(dem) > 1 else ''} ({', '.join(dem)}): height from the DEM "
                       f"{self.problem.terrain.path}, σ {DEM_SIGMA_M:.1f} m unless given")
        return out

    @cached_property
    def answer(self) -> Answer:
        """Where, how sure, which way the camera looked, map links (:func:`adjust.output.answer.answer`)."""
        return answer(self, self.gps_checks, self.caveats, self.defaults)

    def plot(self, ax: Axes | None = None, **options: Any) -> Axes:
        """The map (landmarks, rays, station ellipse and glòbul, Chasles conics); returns the Axes.

        See :func:`adjust.output.plot.plot_solution` for the options.  A levelling network has no map
        (:attr:`in_plane` False): ProblemError.
        """
        require_plane(self.problem, "no map to draw")
        from adjust.output.plot import plot_solution
        return plot_solution(self, ax=ax, **options)

    @property
    def in_plane(self) -> bool:
        """Whether the problem has anything in the plane to draw (False: a levelling network)."""
        return in_plane(self.problem)

    def summary(self, format: Literal["text", "markdown", "html"] = "text") -> str:
        """The report: ``format`` "text" (what ``adjust solve`` prints), "markdown" (GitHub tables) or "html"
        (a self-contained page with the map, :func:`adjust.output.report.render_document`)."""
        from adjust.output.report import render_document, render_markdown, render_text
        renderers = {"text": render_text, "markdown": render_markdown, "html": render_document}
        if format not in renderers:
            raise ValueError(f"format: expected 'text', 'markdown' or 'html', got {format!r}")
        return renderers[format](self, self.answer)

    def _repr_html_(self):
        """Notebook summary: header, stations, warnings (:func:`adjust.output.report.render_html`)."""
        from adjust.output.report import render_html
        return render_html(self, self.answer)

    def __repr__(self):
        from adjust.output.report import model_description
        stations = ", ".join(f"{sid}=({s.xy[0]:.2f}, {s.xy[1]:.2f})" for sid, s in self.stations.items())
        return (f"<Solution {self.method} ({model_description(self)}): {stations}; r={self.redundancy}"
                f"{'' if self.converged else ', NOT converged'}>")


def _heights(problem, result, initial):
    """``{point id: HeightEstimate}`` of the stations seen only in height (no x, y block, not in ``initial``)."""
    post = result.variance_factor is not None
    out = {}
    for sid in problem.stations:
        block = f"station:{sid}:z"
        if sid in initial or block not in result.adjustment.blocks:
            continue
        out[sid] = HeightEstimate(sid, float(result.value(block)[0]), float(np.sqrt(result.covariance(block)[0, 0])),
                                  _sigma_post(result, block) if post else None, result.adjustment.blocks[block].status)
    return out
