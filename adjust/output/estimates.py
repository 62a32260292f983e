"""Typed estimates of a located photo and the JSON built from them, in one place (the output layer: the
location layer builds them, the writers of results read them).

A :class:`~adjust.location.solution.Solution` (the single path) and a
:class:`~adjust.batch.many.BatchResult` (the stacked kernels) hold their
cameras and landmarks as the records here — angles in radians, covariances as
arrays — and write their JSON with these builders: ``to_dict()`` of a record,
:class:`ObservationEstimate` for an observation, :func:`result_document` for the
keys both documents share.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any, Protocol, runtime_checkable

import numpy as np

from adjust.output.files import FrozenMapping, json_list, wrapped_degrees
from adjust.stats.ellipse import error_ellipse, pedal_curve, sigma_in_direction, stated_scale

if TYPE_CHECKING:
    from numpy.typing import NDArray

__all__ = ["LocatedResult", "StationEstimate", "ParameterEstimate", "CameraEstimate", "LandmarkEstimate", "HeightEstimate",
           "ObservationEstimate",
           "image_observation",
           "result_document", "named_record"]


@dataclass(frozen=True)
class ParameterEstimate:
    """One camera parameter: its value and a-priori / a-posteriori σ (None: not propagated).

    Angles (``angle=True``) are in radians here; the JSON writes them in degrees,
    the value wrapped to [−180°, 180°).
    """

    value: float
    sigma: float | None
    sigma_post: float | None
    status: str
    angle: bool = False

    def to_dict(self):
        convert = np.degrees if self.angle else (lambda v: v)
        return {"value": wrapped_degrees(self.value) if self.angle else float(self.value),
                "sigma": None if self.sigma is None else float(convert(self.sigma)),
                "sigma_post": None if self.sigma_post is None else float(convert(self.sigma_post)),
                "status": self.status}


@dataclass(frozen=True)
class HeightEstimate:
    """The height of a point seen only in height (a levelling point): z [m], its σ a priori and a posteriori
    (None: r = 0), and its status ("free", "fixed", "stochastic")."""

    id: str
    z: float
    sigma: float
    sigma_post: float | None
    status: str

    def to_dict(self):
        return {"z": float(self.z), "sigma_z": float(self.sigma),
                "sigma_z_post": None if self.sigma_post is None else float(self.sigma_post), "status": self.status}


def _label(name, parameter):
    """The JSON key of a parameter: angles carry their unit (``kappa_deg``)."""
    return f"{name}_deg" if parameter.angle else name


@dataclass(frozen=True)
class CameraEstimate:
    """The camera of one photo: its station, kind (projective, calibrated, frame) and parameters by name.

    ``parameters`` names: ``kappa`` (horizontal photos) or ``heading``, ``pitch``, ``roll`` (frame photos),
    ``principal_distance``, ``principal_point`` (or ``principal_point_u``, ``_v``), ``k1``; empty when the
    model estimates no camera.
    """

    station: str
    kind: str
    parameters: Mapping[str, ParameterEstimate]      # a FrozenMapping once made

    def __post_init__(self):
        object.__setattr__(self, "parameters", FrozenMapping(dict(self.parameters)))

    @property
    def kappa(self):
        """κ [rad]: the azimuth of the camera axis, ccw from +x (a frame photo's heading), or None."""
        angle = self.parameters.get("kappa", self.parameters.get("heading"))
        return None if angle is None else angle.value

    @property
    def principal_distance(self):
        """c [px], or None."""
        c = self.parameters.get("principal_distance")
        return None if c is None else c.value

    @property
    def principal_point(self):
        """u0 [px] of a horizontal photo, or None."""
        u0 = self.parameters.get("principal_point")
        return None if u0 is None else u0.value

    def to_dict(self):
        return {"station": self.station, "camera": self.kind,
                "parameters": {_label(name, p): p.to_dict() for name, p in self.parameters.items()}}


@dataclass(frozen=True)
class LandmarkEstimate:
    """An adjusted landmark [m] with its covariances [m²], its map position and, when stochastic, its tests.

    ``residual`` and ``redundancy_numbers`` are those of the map coordinates (stochastic landmarks);
    ``tests`` the JSON fields of their tests, by axis; ``z`` and its σ for landmarks of frame photos.
    """

    xy: np.ndarray
    given: np.ndarray
    status: str
    covariance: np.ndarray
    covariance_posterior: np.ndarray | None
    residual: np.ndarray | None = None
    redundancy_numbers: np.ndarray | None = None
    tests: FrozenMapping | None = None
    z: float | None = None
    given_z: float | None = None
    sigma_z: float | None = None
    sigma_z_post: float | None = None

    def to_dict(self):
        out = {"xy": json_list(self.xy), "given": json_list(self.given), "status": self.status,
               "cov": json_list(self.covariance), "cov_post": json_list(self.covariance_posterior)}
        if self.z is not None:
            out.update({"z": self.z, "given_z": self.given_z, "z_residual": self.z - self.given_z,
                        "sigma_z": self.sigma_z, "sigma_z_post": self.sigma_z_post})
        if self.residual is not None:
            out["residual"] = json_list(self.residual)
            out["redundancy_numbers"] = json_list(self.redundancy_numbers)
            if self.tests is not None:
                out["tests"] = dict(self.tests)
        return out


@dataclass(frozen=True)
class ObservationEstimate:
    """One observation of a solution: what was observed, its fit and its local test.

    ``kind``: ``"image_coordinate"``, ``"cross_ratio"``, a survey kind (``"direction"``, ``"distance"``, …) or
    ``"height above terrain"``.  ``value`` (observed), ``sigma`` (stated), ``adjusted`` and ``residual``
    v = adjusted − observed are in the observation's unit: image units, 1 for a cross-ratio, a survey
    observation's declared unit; ``redundancy_number`` r_i.  Which one: ``photo`` and ``landmark`` (an image
    coordinate on ``axis`` "u" or "v"; a cross-ratio of the four ``landmarks``), or the survey ``points``
    with ``unit`` (positions and vectors a row per ``axis`` "x", "y", "z"), its ``instrument`` and
    ``mark_heights`` (instrument, target).  ``tests``: the JSON fields of its local test and reliability
    (:meth:`adjust.stats.diagnostics.ObservationTest.to_dict`, in its unit) and the robust ``weight``; empty
    when it is not tested.
    """

    kind: str
    value: float
    sigma: float
    adjusted: float
    residual: float
    redundancy_number: float
    photo: str | None = None
    landmark: str | None = None
    axis: str | None = None
    landmarks: tuple[str, ...] | None = None
    points: tuple[str, ...] | None = None
    unit: str | None = None
    instrument: str | None = None
    mark_heights: tuple[float, float] | None = None
    tests: Mapping[str, Any] = field(default_factory=FrozenMapping)

    def __post_init__(self):
        object.__setattr__(self, "tests", FrozenMapping(self.tests))

    @property
    def w(self) -> float | None:
        """The normalised residual w_i of the local test (None: not tested, or uncontrolled)."""
        return self.tests.get("w")

    @property
    def mdb(self) -> float | None:
        """The minimal detectable bias, in the observation's unit (None: not tested)."""
        return self.tests.get("mdb")

    @property
    def flagged(self) -> bool:
        """Whether data snooping flags it."""
        return bool(self.tests.get("flagged"))

    @property
    def uncontrolled(self) -> bool:
        """Whether r_i ≈ 0: no test can see a blunder in it."""
        return bool(self.tests.get("uncontrolled"))

    @property
    def tested(self) -> bool:
        """Whether it carries a local test (a solution with redundancy, tests on)."""
        return "uncontrolled" in self.tests

    @property
    def weight(self) -> float | None:
        """Its weight in a robust adjustment (None: not robust)."""
        return self.tests.get("weight")

    def to_dict(self):
        """The JSON row: ``kind``, which observation, the observed value (an image coordinate's under its axis'
        name, ``u`` or ``v``), ``sigma``, ``adjusted``, ``residual``, ``redundancy_number``, then the tests."""
        if self.kind in ("image_coordinate", "cross_ratio"):
            row = {"kind": self.kind, "photo": self.photo, "landmark": self.landmark}
            if self.landmarks is not None:
                row["landmarks"] = list(self.landmarks)
            if self.axis is not None:
                row["axis"] = self.axis
            key = (self.axis or "u") if self.kind == "image_coordinate" else "value"
        else:
            row, key = {"kind": self.kind, "points": list(self.points or ()), "unit": self.unit}, "value"
        row.update({key: float(self.value), "sigma": float(self.sigma), "adjusted": float(self.adjusted),
                    "residual": float(self.residual), "redundancy_number": float(self.redundancy_number)})
        if self.points is not None and self.axis is not None:
            row["axis"] = self.axis
        if self.mark_heights is not None:
            row["instrument_height"], row["target_height"] = (float(h) for h in self.mark_heights)
        if self.instrument is not None:
            row["instrument"] = self.instrument
        row.update(self.tests)
        return row


def image_observation(photo, landmark, value, sigma, residual, redundancy_number, axis="u", tests=()):
    """The :class:`ObservationEstimate` of one image coordinate: observed ``value`` [px], σ, v and r_i
    (``axis`` None: a 1-D photo's u written without its axis)."""
    return ObservationEstimate("image_coordinate", float(value), float(sigma), float(value + residual),
                               float(residual), float(redundancy_number), photo=photo, landmark=landmark, axis=axis,
                               tests=tests)


def named_record(name, record):
    """``record`` with the file's ``name`` first (null when the file gives none)."""
    return {"name": name or None, **record}


@runtime_checkable
class LocatedResult(Protocol):
    """What every result of a located problem gives, whichever path solved it: a
    :class:`~adjust.location.solution.Solution` (the single path) and a :class:`~adjust.batch.many.BatchResult`
    (either of its roles) alike, by the same names; :func:`result_document` writes their shared JSON from it.

    ``stations``, ``landmark_estimates``: the typed records by id (:class:`StationEstimate`,
    :class:`LandmarkEstimate`); ``observations``: :class:`ObservationEstimate` in the JSON's order; the
    iteration's ``converged``, ``iterations``, ``message``; ``redundancy`` r, ``sigma0_prior`` σ0 and
    ``sigma0_post`` σ̂0 (None when r = 0); ``to_dict()`` the JSON document.

    Examples
    --------
    From the root of a clone of the repository (its ``examples/`` folder is not installed):

    >>> import adjust
    >>> problem = adjust.load("examples/barcelona_port.toml")
    >>> results = [adjust.solve(problem), *adjust.solve_many([problem])]
    >>> all(isinstance(r, adjust.LocatedResult) for r in results)
    True
    >>> [r.stations["mirador"].xy.round(1).tolist() for r in results]
    [[-3932.1, -1852.2], [-3932.1, -1852.2]]
    """

    @property
    def stations(self) -> Mapping[str, StationEstimate]: ...

    @property
    def landmark_estimates(self) -> Mapping[str, LandmarkEstimate]: ...

    @property
    def observations(self) -> tuple[ObservationEstimate, ...]: ...

    @property
    def converged(self) -> bool: ...

    @property
    def iterations(self) -> int: ...

    @property
    def message(self) -> str: ...

    @property
    def redundancy(self) -> int: ...

    @property
    def sigma0_prior(self) -> float: ...

    @property
    def sigma0_post(self) -> float | None: ...

    def to_dict(self) -> dict[str, Any]: ...


def result_document(result, problem, *, made_by, method, model, stations, cameras, landmarks, observations,
                    warnings=None, initial=None):
    """The keys a Solution's and a BatchResult's JSON share, from ``title`` to ``initial``, in order
    (``result``: a :class:`LocatedResult`).

    ``made_by`` is the record of the program, the date and the solver (:func:`adjust.about.made_by`).

    ``result`` gives ``converged``, ``iterations``, ``message``, ``redundancy``, ``sigma0_prior`` and
    ``sigma0_post``; ``stations``, ``cameras`` and ``landmarks`` are records by id, ``observations`` the
    :class:`ObservationEstimate` records; ``warnings`` (a list) and ``initial`` ({station: {"xy": [...], "source": ...}}) are written
    when given.  Each station, photo and landmark starts with its ``name`` from the file (null if none).
    """
    photo_names = {p.id: p.name for p in problem.photos}
    out = {"title": problem.title, "source": problem.source, "source_sha256": problem.source_sha256 or None,
           "made_by": made_by, "method": method, "model": model,
           "converged": result.converged, "iterations": result.iterations, "message": result.message,
           "redundancy": result.redundancy, "sigma0_prior": result.sigma0_prior, "sigma0_post": result.sigma0_post,
           "stations": {sid: named_record(getattr(problem.stations.get(sid), "name", ""), s.to_dict()) for sid, s in stations.items()},
           "photos": {pid: named_record(photo_names.get(pid), c.to_dict()) for pid, c in cameras.items()},
           "landmarks": {lid: named_record(getattr(problem.landmarks.get(lid), "name", ""), lm.to_dict()) for lid, lm in landmarks.items()},
           "observations": [o.to_dict() for o in observations]}
    if warnings is not None:
        out["warnings"] = warnings
    if initial is not None:
        out["initial"] = {"stations": initial}
    return out


@dataclass(frozen=True)
class StationEstimate:
    """Adjusted position of a station [m] with its covariances [m²]."""

    id: str
    xy: NDArray[np.float64]
    covariance: NDArray[np.float64]
    covariance_posterior: NDArray[np.float64] | None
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
    def variance_ratio(self):
        """σ̂0²/σ0² of the solution (None when r = 0): the a-posteriori covariance over the a-priori one."""
        if self.covariance_posterior is None:
            return None
        return float(np.trace(self.covariance_posterior) / np.trace(self.covariance))

    @property
    def region_scale(self):
        """(k, basis) of the stated region: k times the a-priori standard ellipse (:func:`stated_scale`)."""
        return stated_scale(self.confidence, self.dof, self.variance_ratio)

    @property
    def ellipse_stated(self):
        """The region the answer states: the larger of the a-priori and a-posteriori confidence ellipses."""
        k, basis = self.region_scale
        e = error_ellipse(self.covariance)
        return {"semi_major": k * e["semi_major"], "semi_minor": k * e["semi_minor"], "angle_deg": e["angle_deg"],
                "confidence": self.confidence, "scale": k, "basis": basis}

    def inside_stated_region(self, xy):
        """Whether a point [m] lies in the stated region: (x − x̂)ᵀ Σ⁻¹ (x − x̂) ≤ k² (Σ a priori)."""
        delta = np.asarray(xy, dtype=float) - self.xy
        return float(delta @ np.linalg.solve(self.covariance, delta)) <= self.region_scale[0] ** 2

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
               "ellipse_conf_post": self.ellipse_confidence_posterior, "ellipse_stated": self.ellipse_stated}
        if self.z is not None:
            out.update({"z": self.z, "sigma_z": self.sigma_z, "sigma_z_post": self.sigma_z_post})
        return out
