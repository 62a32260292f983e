"""The result of locating a photo: one object, named access, ``to_dict()`` = the CLI's JSON.

Covariances are always labelled with their scale: ``covariance`` is
σ0² · Q_xx (a priori), ``covariance_posterior`` is σ̂0² · Q_xx (a posteriori,
None when the redundancy is 0).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from adjust.stats.ellipse import error_ellipse, pedal_curve, sigma_in_direction
from adjust.location.frame_photos import frame_parameters, reported_behind
from adjust.location.initial import initial_camera
from adjust.location.survey import instrument_estimates, survey_rows
from adjust.output.files import json_list, wrapped_degrees

__all__ = ["Solution", "StationEstimate"]


@dataclass(frozen=True)
class StationEstimate:
    """Adjusted position of a station [m] with its covariances [m²]."""

    id: str
    xy: np.ndarray
    covariance: np.ndarray
    covariance_posterior: np.ndarray | None
    #: probability of the confidence ellipses ``ellipse_conf`` and ``ellipse_conf_post``
    confidence: float = 0.95
    #: degrees of freedom of the a-posteriori covariance (the redundancy r)
    dof: int | None = None
    #: height [m] and its a-priori σ, for stations of frame photos (None otherwise)
    z: float | None = None
    sigma_z: float | None = None
    sigma_z_post: float | None = None

    @property
    def ellipse(self):
        """Standard (1σ) error ellipse of the a-priori covariance."""
        return error_ellipse(self.covariance)

    @property
    def ellipse_posterior(self):
        """Standard error ellipse of the a-posteriori covariance, or None."""
        return None if self.covariance_posterior is None else error_ellipse(self.covariance_posterior)

    @property
    def ellipse_confidence(self):
        """Confidence ellipse of the a-priori covariance: scaled by √χ²₂(p)."""
        return error_ellipse(self.covariance, self.confidence)

    @property
    def ellipse_confidence_posterior(self):
        """Confidence ellipse of the a-posteriori covariance: scaled by √(2 F₂,ᵣ(p)); None when r = 0."""
        if self.covariance_posterior is None:
            return None
        return error_ellipse(self.covariance_posterior, self.confidence, self.dof)

    @property
    def sigma(self):
        """(σx, σy) a priori [m]."""
        return np.sqrt(np.diag(self.covariance))

    def sigma_in_direction(self, angle_deg, posterior=False):
        """Standard deviation [m] along the direction ``angle_deg`` (ccw from +x): √(nᵀ Σ n)."""
        cov = self.covariance_posterior if posterior else self.covariance
        return sigma_in_direction(cov, np.radians(angle_deg))

    def pedal_curve(self, points=361, posterior=False):
        """The article's "glòbul": σ(θ)·(cos θ, sin θ) around the station, shape (points, 2) [m]."""
        if posterior and self.covariance_posterior is None:
            raise ValueError(f"station {self.id}: no a-posteriori covariance (redundancy 0)")
        return self.xy + pedal_curve(self.covariance_posterior if posterior else self.covariance, points)

    def to_dict(self):
        out = {"xy": json_list(self.xy), "sigma": json_list(self.sigma), "cov": json_list(self.covariance),
               "cov_post": json_list(self.covariance_posterior), "ellipse": self.ellipse,
               "ellipse_post": self.ellipse_posterior, "ellipse_conf": self.ellipse_confidence,
               "ellipse_conf_post": self.ellipse_confidence_posterior}
        if self.z is not None:
            out.update({"z": self.z, "sigma_z": self.sigma_z, "sigma_z_post": self.sigma_z_post})
        return out


def _camera_warnings(problem, stations, photos):
    """Mirrored images (c < 0) and landmarks behind the camera, at the solution."""
    warnings = []
    for photo in problem.photos:
        params = photos[photo.id]["parameters"]
        if "principal_distance" not in params:
            continue
        c = params["principal_distance"]["value"]
        heading = params.get("kappa_deg")
        if c < 0:
            warnings.append(f"photo {photo.id}: the principal distance is negative ({c:.1f}): the image is "
                            f"mirrored, or the map is (x must point east, y north, u grow to the right)")
        if photo.camera == "frame":     # the 3-D optical axis, not the heading
            behind = reported_behind(problem, photo, stations[photo.station], params)
        else:
            kappa = np.radians(heading["value"])
            axis = np.array([np.cos(kappa), np.sin(kappa)])
            xy = stations[photo.station].xy
            behind = [k for k in photo.landmarks if (problem.landmarks[k].xy - xy) @ axis <= 0]
        if behind:
            warnings.append(f"photo {photo.id}: landmark(s) {', '.join(behind)} behind the camera")
    return warnings


class Solution:
    """Stations, cameras, adjusted landmarks and observations of a solved problem.

    Build it with :meth:`from_adjustment` or :meth:`from_closed_form`; read it by
    name (``solution.stations["X"].covariance``), print :meth:`summary`, or
    write :meth:`to_dict` as JSON.
    """

    def __init__(self, *, problem, method, model, converged, iterations, message, redundancy,
                 sigma0_prior, sigma0_post, stations, photos, landmarks, observations,
                 initial=None, closed_form=None, adjustment=None, warnings=(), diagnostics=None,
                 variance_components=None, robust=None, instruments=None):
        self.problem = problem
        self.title = problem.title
        self.method = method
        self.model = model
        self.converged = converged
        self.iterations = iterations
        self.message = message
        self.redundancy = redundancy
        self.sigma0_prior = sigma0_prior
        self.sigma0_post = sigma0_post
        self.stations = stations
        self.photos = photos
        self.landmarks = landmarks
        self.observations = observations
        self.initial = initial
        self.closed_form = closed_form
        #: the engine's :class:`~adjust.engine.result.AdjustmentResult` (None for the closed form)
        self.adjustment = adjustment
        #: the tests (:class:`~adjust.stats.diagnostics.Diagnostics`; None for the closed form)
        self.diagnostics = diagnostics
        #: ``{name: VarianceComponent}`` when estimated
        self.variance_components = variance_components
        #: ``{"estimator": …, "iterations": …}`` of a robust adjustment (weights are in the observations)
        self.robust = robust
        #: ``{instrument: {"scale": {...}, "constant": {...}}}`` of the distance instruments (empty: none)
        self.instruments = instruments or {}
        #: one line per condition the user should know of (weak geometry, mirrored image, …)
        self.warnings = list(warnings) + _camera_warnings(problem, stations, photos)

    @property
    def global_test(self):
        """The global test of the variance factor, or None (r = 0, closed form)."""
        return None if self.diagnostics is None else self.diagnostics.global_test

    # ---------------------------------------------------------------- builders
    @classmethod
    def from_adjustment(cls, problem, result, model, initial, *, diagnostics=None, confidence=0.95,
                        variance_components=None, robust=None, warnings=()):
        """Collect a solved adjustment of a photo-location problem (and its tests)."""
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
                sigma_z_post = (float(np.sqrt(result.covariance(f"{name}:z", posterior=True)[0, 0]))
                                if post else None)
            stations[sid] = StationEstimate(sid, result.value(name).copy(), result.covariance(name),
                                            result.covariance(name, posterior=True) if post else None,
                                            confidence, result.redundancy if post else None, z, sigma_z,
                                            sigma_z_post)
        photos = {}
        for photo in problem.photos:
            entry = {"station": photo.station, "camera": photo.camera, "parameters": {}}
            if photo.camera == "frame":
                entry["parameters"] = frame_parameters(result, photo)
                layout = ()
            else:
                layout = ((f"photo:{photo.id}:orientation", ("kappa_deg",), np.degrees),
                          (f"photo:{photo.id}:interior", ("principal_distance", "principal_point"), None))
            if model == "collinearity" or photo.camera == "frame":
                for block, labels, to_unit in layout:
                    value = result.value(block)
                    status = result.adjustment.blocks[block].status
                    s_prior = sd(result.covariance(block))
                    s_post = sd(result.covariance(block, posterior=True)) if post else None
                    for i, label in enumerate(labels):
                        conv = to_unit or (lambda v: v)
                        entry["parameters"][label] = {
                            "value": wrapped_degrees(value[i]) if to_unit is not None else float(value[i]),
                            "sigma": float(conv(s_prior[i])),
                            "sigma_post": None if s_post is None else float(conv(s_post[i])),
                            "status": status}
            if model == "cross-ratio" and photo.camera != "frame":
                # the cross-ratios eliminate the camera; report the one the adjusted geometry implies
                points = np.array([result.value(f"landmark:{k}") for k in photo.landmarks])
                camera = initial_camera(photo, points, result.value(f"station:{photo.station}"))
                for label, value in zip(("kappa_deg", "principal_distance", "principal_point"), camera):
                    entry["parameters"][label] = {
                        "value": wrapped_degrees(value) if label == "kappa_deg" else float(value),
                        "sigma": None, "sigma_post": None, "status": "derived"}
            photos[photo.id] = entry
        landmarks = {}
        for lid, landmark in problem.landmarks.items():
            name = f"landmark:{lid}"
            status = result.adjustment.blocks[name].status
            entry = {"xy": json_list(result.value(name)), "given": json_list(landmark.xy), "status": status,
                     "cov": json_list(result.covariance(name)),
                     "cov_post": json_list(result.covariance(name, posterior=True)) if post else None}
            if f"{name}:z" in result.adjustment.blocks:
                entry["z"] = float(result.value(f"{name}:z")[0])
                entry["given_z"] = landmark.z
                entry["z_residual"] = entry["z"] - landmark.z
                entry["sigma_z"] = float(np.sqrt(result.covariance(f"{name}:z")[0, 0]))
                entry["sigma_z_post"] = (float(np.sqrt(result.covariance(f"{name}:z", posterior=True)[0, 0]))
                                         if post else None)
            if status == "stochastic":
                group, rows = result.adjustment.prior_rows[name]
                entry["residual"] = json_list(result.residuals(group)[rows])
                entry["redundancy_numbers"] = json_list(result.redundancy_numbers(group)[rows])
                if tests:
                    entry["tests"] = {axis: test_fields(group, rows.start + i) for i, axis in enumerate(("x", "y"))}
            landmarks[lid] = entry
        observations = []
        for photo in problem.photos:
            group = f"photo:{photo.id}"
            values = result.group(group)
            residuals = result.residuals(group)
            numbers = result.redundancy_numbers(group)
            sigmas = np.sqrt(np.diag(values.covariance))
            if robust is not None:  # report the stated σ, not the reweighted one
                sigmas = sigmas * np.sqrt(robust["weights"][group])
            for i, label in enumerate(values.labels):
                if photo.camera == "frame":
                    landmark, axis = label.rsplit(".", 1)
                    row = {"kind": "image_coordinate", "photo": photo.id, "landmark": landmark, "axis": axis,
                           axis: float(values.values[i])}
                elif model == "collinearity":
                    row = {"kind": "image_coordinate", "photo": photo.id, "landmark": label, "axis": "u",
                           "u": float(values.values[i])}
                else:
                    row = {"kind": "cross_ratio", "photo": photo.id, "landmark": photo.landmarks[3 + i],
                           "landmarks": list(photo.landmarks[:3]) + [photo.landmarks[3 + i]],
                           "value": float(values.values[i])}
                row.update({"sigma": float(sigmas[i]), "adjusted": float(values.values[i] + residuals[i]),
                            "residual": float(residuals[i]), "redundancy_number": float(numbers[i])})
                row.update(test_fields(group, i))
                observations.append(row)
        if problem.survey:
            observations += survey_rows(problem, result, test_fields)
        return cls(problem=problem, method="adjustment", model=model, converged=result.converged,
                   iterations=result.iterations, message=result.message, redundancy=result.redundancy,
                   sigma0_prior=result.sigma0_prior, sigma0_post=result.sigma0_post, stations=stations,
                   photos=photos, landmarks=landmarks, observations=observations, initial=initial,
                   adjustment=result, warnings=warnings, diagnostics=diagnostics,
                   variance_components=variance_components, robust=robust,
                   instruments=instrument_estimates(problem, result))

    @classmethod
    def from_closed_form(cls, problem, chasles, propagation, camera, *, confidence=0.95, warnings=()):
        """Collect the article's closed form (one projective photo, five landmarks)."""
        photo = problem.photos[0]
        kappa, c, u0 = camera
        station = StationEstimate(photo.station, chasles.station.copy(), propagation["covariance"], None,
                                  confidence)
        not_propagated = {"sigma": None, "sigma_post": None, "status": "free"}
        photos = {photo.id: {"station": photo.station, "camera": photo.camera, "parameters": {
            "kappa_deg": {"value": wrapped_degrees(kappa), **not_propagated},
            "principal_distance": {"value": float(c), **not_propagated},
            "principal_point": {"value": float(u0), **not_propagated}}}}
        landmarks = {lid: {"xy": json_list(l.xy), "given": json_list(l.xy), "status": "fixed" if l.fixed else "stochastic",
                           "cov": json_list(np.zeros((2, 2)) if l.fixed else l.covariance), "cov_post": None}
                     for lid, l in problem.landmarks.items()}
        sigmas = np.sqrt(np.diag(photo.covariance))
        observations = [{"kind": "image_coordinate", "photo": photo.id, "landmark": k, "u": float(u),
                         "sigma": float(s), "adjusted": float(u), "residual": 0.0, "redundancy_number": 0.0}
                        for k, u, s in zip(photo.landmarks, photo.u, sigmas)]
        names = [photo.landmarks[i] for i in chasles.order]
        closed_form = {
            "labels": dict(zip("ABCDE", names)), "r": chasles.r, "s": chasles.s,
            "conics": {"r": json_list(chasles.conics[0]), "s": json_list(chasles.conics[1]),
                       "terms": ["x^2", "y^2", "xy", "x", "y", "1"]},
            "h": propagation["h"], "j": propagation["j"], "k": propagation["k"],
            "M": json_list(propagation["M"]), "det_M": propagation["det_M"]}
        return cls(problem=problem, method="closed-form", model="chasles", converged=True, iterations=0,
                   message="closed form (intersection of two Chasles conics)", redundancy=0,
                   sigma0_prior=problem.sigma0, sigma0_post=None, stations={photo.station: station},
                   photos=photos, landmarks=landmarks, observations=observations,
                   initial=None, closed_form=closed_form, warnings=warnings)

    # ----------------------------------------------------------------- output
    def to_dict(self):
        """The JSON document written by ``adjust solve --json``."""
        out = {"title": self.title, "source": self.problem.source, "method": self.method, "model": self.model,
               "converged": self.converged, "iterations": self.iterations, "message": self.message,
               "redundancy": self.redundancy, "sigma0_prior": self.sigma0_prior,
               "sigma0_post": self.sigma0_post,
               "stations": {sid: s.to_dict() for sid, s in self.stations.items()},
               "photos": self.photos, "landmarks": self.landmarks, "observations": self.observations,
               "warnings": self.warnings}
        if self.initial is not None:
            out["initial"] = {"stations": self.initial}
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
        if self.robust is not None:
            out["robust"] = {key: self.robust[key] for key in ("estimator", "iterations", "scale", "rejected")}
        if self.problem.georeference is not None:
            out["georeference"] = self.problem.georeference.station_report(self)
        return out

    def plot(self, ax=None, **options):
        """The map (landmarks, rays, station ellipse and glòbul, Chasles conics); returns the Axes.

        See :func:`adjust.output.plot.plot_solution` for the options.
        """
        from adjust.output.plot import plot_solution
        return plot_solution(self, ax=ax, **options)

    def summary(self, format="text"):
        """The report: ``format`` "text" (what ``adjust solve`` prints) or "markdown" (GitHub tables)."""
        from adjust.output.report import render_markdown, render_text
        renderers = {"text": render_text, "markdown": render_markdown}
        if format not in renderers:
            raise ValueError(f"format: expected 'text' or 'markdown', got {format!r}")
        return renderers[format](self)

    def _repr_html_(self):
        """Notebook summary: header, stations, warnings (:func:`adjust.output.report.render_html`)."""
        from adjust.output.report import render_html
        return render_html(self)

    def __repr__(self):
        from adjust.output.report import model_description
        stations = ", ".join(f"{sid}=({s.xy[0]:.2f}, {s.xy[1]:.2f})" for sid, s in self.stations.items())
        return (f"<Solution {self.method} ({model_description(self)}): {stations}; r={self.redundancy}"
                f"{'' if self.converged else ', NOT converged'}>")
