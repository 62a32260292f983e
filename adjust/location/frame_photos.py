"""Frame photos (tilted 3-D, aerial or terrestrial) in the photo-location problem: blocks, starts, the checks.

A frame photo observes both image coordinates (u right, v up) of landmarks with
heights, through :class:`~adjust.models.tilted.TiltedPhoto`.  Heights are blocks
of their own (``station:<id>:z``, ``landmark:<id>:z``), so one-dimensional photos
of the same station and landmarks share the horizontal blocks.

The attitude block is the rotation vector θ of R = R₀ exp([θ]×) about the start
rotation R₀ (:mod:`adjust.models.rotation`): the iteration meets no gimbal lock,
whichever way the camera looks.  The result reports R in the photo's
``attitude`` convention (heading-pitch-roll or omega-phi-kappa), its covariance
carried by ∂(angles)/∂θ.

The start, in order of preference: what the file gives (the station's ``xy0``
and ``z0`` or ``z``, the photo's ``attitude0``), the rest from a closed-form
resection — for a calibrated photo, Grunert's three-point resection on every
triple (or a seeded sample) with the pose that all landmarks agree with best
(none behind the camera, the smallest rms reprojection error), and the DLT too
from six landmarks on; for a free interior orientation, the DLT (six landmarks
not on one plane).  Only a free camera with too few or coplanar landmarks falls
back to the level start of the one-dimensional machinery: the station and
heading from u, then v_i ≈ A − c (z_S − z_i)/d_i, linear in (A, z_S).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from adjust.models import fit_camera
from adjust.models.rotation import ANGLE_LABELS, angle_jacobian, attitude_angles, attitude_rotation, exp_rotation
from adjust.models.space_resection import best_pose, depths, dlt_frame, pose_score
from adjust.models.tilted import EARTH_CURVATURE, TiltedPhoto

from adjust.engine.model import Identity, ObservationGroup, Selection
from adjust.engine.covariance import is_diagonal
from adjust.engine.parameters import FIXED, FREE, STOCHASTIC, ParameterBlock
from adjust.errors import SolveError
from adjust.kernels.frame import frame_initial_values
from adjust.kernels.search import subsets
from adjust.output.estimates import ParameterEstimate
from adjust.location.initial import initial_station

__all__ = ["FrameStart", "START_SOURCES", "collinear", "attitude_estimates", "point_covariance", "uv_blocks", "photo_curvature", "height_blocks", "frame_photo", "frame_starts", "initial_height_and_level",
           "frame_parameters", "landmarks_behind", "behind_in_result", "require_in_front"]


#: The closed-form starts of a calibrated photo, by the code of :func:`~adjust.models.space_resection.calibrated_starts`.
START_SOURCES = {1: "three-point resection", 2: "DLT"}


@dataclass(frozen=True)
class FrameStart:
    """The start of one frame photo: R₀ (camera → world), the centre S [m], (c, u₀, v₀) and where they come from."""

    rotation: np.ndarray
    centre: np.ndarray
    interior: tuple
    source: str


def height_blocks(problem, heights):
    """Blocks for the heights of the landmarks that have one, and of the stations in ``heights``.

    ``heights``: ``{station id: (z, fixed)}``; a station's height known to a σ (``sigma_z``) is a stochastic
    block with that prior.
    """
    blocks = []
    for lid, landmark in problem.landmarks.items():
        if landmark.z is not None:
            status = FREE if landmark.z_free else FIXED if landmark.z_variance is None else STOCHASTIC
            blocks.append(ParameterBlock(f"landmark:{lid}:z", [landmark.z], ("z",), status,
                                         None if status == FIXED else [[landmark.z_variance]]))
    for sid, (z, fixed) in heights.items():
        variance = problem.stations[sid].z_variance
        if variance is not None and not fixed:
            blocks.append(ParameterBlock(f"station:{sid}:z", [z], ("z",), STOCHASTIC, [[variance]]))
        else:
            blocks.append(ParameterBlock(f"station:{sid}:z", [z], ("z",), FIXED if fixed else FREE))
    return blocks


def initial_height_and_level(photo, points, heights, station_xy, c, station_z=None):
    """(z_S, A) from v_i ≈ A − c (z_S − z_i)/d_i by linear least squares (z_S given: A only)."""
    d = np.linalg.norm(points - station_xy, axis=1)
    rhs = photo.v - c * heights / d
    if station_z is not None:
        return station_z, float(np.mean(rhs + c * station_z / d))
    design = np.column_stack([np.ones_like(d), -c / d])
    (level, z), *_ = np.linalg.lstsq(design, rhs, rcond=None)
    return float(z), float(level)


#: The second singular value of centred points, relative to the first, below which they lie on one line.
LINE_TOLERANCE = 1e-9


def collinear(points):
    """Whether points (n, 3) lie on one line in space (or coincide): their spread has no second direction."""
    sv = np.linalg.svd(np.asarray(points, dtype=float) - np.mean(points, axis=0), compute_uv=False)
    return not sv[1] > LINE_TOLERANCE * sv[0]


def point_covariance(landmark):
    """Σ (3, 3) of a landmark's (x, y, z): its map covariance and its height's variance, zero where held."""
    out = np.zeros((3, 3))
    if not landmark.fixed:
        out[:2, :2] = landmark.covariance
    if landmark.z_variance is not None:
        out[2, 2] = landmark.z_variance
    return out


def uv_blocks(photo):
    """The 2 × 2 covariance (n, 2, 2) of each landmark's (u, v) in a frame photo (the diagonal blocks of Σ_uv)."""
    cov, n = photo.u_covariance, len(photo.landmarks)
    if is_diagonal(cov):
        out = np.zeros((n, 2, 2))
        out[:, 0, 0], out[:, 1, 1] = cov[0::2], cov[1::2]
        return out
    return np.array([cov[2 * i:2 * i + 2, 2 * i:2 * i + 2] for i in range(n)])


def _points(problem, photo):
    return np.array([[*problem.landmarks[k].xy, problem.landmarks[k].z] for k in photo.landmarks])


def _level_start(problem, photo):
    """The start of a free camera from the one-dimensional machinery (u), pitch 0 and v's level."""
    points = _points(problem, photo)
    xy, source = initial_station(problem, photo.station)
    kappa, c, u0 = fit_camera(xy, points[:, :2], photo.u)
    z, v0 = initial_height_and_level(photo, points[:, :2], points[:, 2], xy, c, problem.stations[photo.station].z)
    return FrameStart(attitude_rotation("heading-pitch-roll", [kappa, 0.0, 0.0]), np.r_[xy, z], (c, u0, v0),
                      f"{source}, level")


def _trial_principal_distances(problem, photo, dlt):
    """The c's a camera with c free and its principal point known is started at: the DLT's (when it has one)
    and the one-dimensional camera's fitted to u at the station's start."""
    xy, _ = initial_station(problem, photo.station)
    trials = [fit_camera(xy, _points(problem, photo)[:, :2], photo.u)[1]]
    if dlt is not None:
        trials.append(dlt[2][0])
    return [c for c in trials if np.isfinite(c) and c > 0]


def closed_form_start(problem, photo):
    """The :class:`FrameStart` of a frame photo from its own landmarks alone (see the module docstring)."""
    points, uv = _points(problem, photo), np.column_stack([photo.u, photo.v])
    if photo.focal is not None:
        interior = (photo.focal, photo.principal_point, photo.principal_point_v)
        covariances = np.array([[point_covariance(problem.landmarks[k]) for k in photo.landmarks]])
        rotation, centre, source = frame_initial_values(uv[None], uv_blocks(photo)[None], points[None], covariances,
                                                        np.array([interior]), photo_curvature(photo))
        if source[0] == 0:
            if collinear(points):
                raise SolveError(f"photo {photo.id!r}: its landmarks ({', '.join(photo.landmarks)}) lie on one line "
                                 f"in space, which leaves the camera's turn about that line free: no start helps; "
                                 f"add a landmark off the line")
            raise SolveError(f"photo {photo.id!r}: no closed-form resection (no three of its landmarks are seen "
                             f"along distinct rays); give the station's xy0 and z0 and the photo's attitude0")
        return FrameStart(rotation[0], centre[0], interior, f"{START_SOURCES[source[0]]} (photo {photo.id})")
    candidates = []
    dlt = dlt_frame(points, uv)
    if photo.principal_point_covariance is not None:     # c free: three-point resections at the trial c's
        for c in _trial_principal_distances(problem, photo, dlt):
            trial = (c, photo.principal_point, photo.principal_point_v)
            pose = best_pose(points, uv, trial, subsets(len(points), 3))
            if pose is not None:
                candidates.append((pose[2:], FrameStart(pose[0], pose[1], trial,
                                                        f"three-point resection at c = {c:.0f} (photo {photo.id})")))
    if dlt is not None:
        interior = dlt[2]
        candidates.append((pose_score(dlt[0], dlt[1], interior, points, uv),
                           FrameStart(dlt[0], dlt[1], interior, f"DLT (photo {photo.id})")))
    candidates = [c for c in candidates if np.isfinite(c[0][1])]
    if not candidates:
        return _level_start(problem, photo)
    return min(candidates, key=lambda c: c[0])[1]


def frame_starts(problem, given=True):
    """``{photo id: FrameStart}`` of every frame photo: the file's start where given (``given``), else closed form.

    The station's given ``z`` is always used: it is known, not a start.
    """
    starts = {}
    for photo in problem.photos:
        if photo.camera != "frame":
            continue
        station = problem.stations[photo.station]
        xy0 = station.xy0 if given else None
        z0 = station.z if station.z is not None else (station.z0 if given else None)
        attitude0 = photo.attitude0 if given else None
        complete = xy0 is not None and z0 is not None and attitude0 is not None and photo.focal is not None
        closed = None if complete else closed_form_start(problem, photo)
        centre = closed.centre.copy() if closed is not None else np.zeros(3)
        sources = []
        if xy0 is not None:
            centre[:2] = xy0
            sources.append("xy0")
        if z0 is not None:
            centre[2] = z0
            sources.append("z" if station.z is not None else "z0")
        if attitude0 is not None:
            rotation = attitude_rotation(photo.attitude, attitude0)
            sources.append("attitude0")
        else:
            rotation = closed.rotation
        interior = ((photo.focal, photo.principal_point, photo.principal_point_v) if photo.focal is not None
                    else closed.interior)
        if closed is not None and (attitude0 is None or xy0 is None or z0 is None or photo.focal is None):
            sources.append(closed.source)
        starts[photo.id] = FrameStart(rotation, centre, interior, ", ".join(sources))
    return starts


def frame_photo(problem, photo, start):
    """Parameter blocks and the observation groups of one frame photo started from ``start`` (:class:`FrameStart`).

    Returns ``(blocks, groups)``: the photo's (u, v), and, for a principal point known to a σ with c free,
    the pseudo-observation ``prior:photo:<id>:principal_point`` of the interior block's (u0, v0); the attitude
    block is the rotation vector θ about ``start.rotation``.
    """
    pid = photo.id
    blocks = [ParameterBlock(f"photo:{pid}:attitude", [0.0, 0.0, 0.0], ("theta_x", "theta_y", "theta_z")),
              ParameterBlock(f"photo:{pid}:interior", list(start.interior),
                             ("principal_distance", "principal_point_u", "principal_point_v"), *photo.interior_status),
              ParameterBlock(f"photo:{pid}:distortion", [0.0], ("k1",), FREE if photo.distortion else FIXED)]
    names = (f"station:{photo.station}", f"station:{photo.station}:z", f"photo:{pid}:attitude",
             f"photo:{pid}:interior", f"photo:{pid}:distortion")
    for k in photo.landmarks:
        names += (f"landmark:{k}", f"landmark:{k}:z")
    values = np.column_stack([photo.u, photo.v]).ravel()
    labels = tuple(f"{k}.{axis}" for k in photo.landmarks for axis in "uv")
    model = TiltedPhoto(len(photo.landmarks), reference=start.rotation, curvature=photo_curvature(photo))
    groups = [ObservationGroup(f"photo:{pid}", model, names, values, photo.u_covariance, labels)]
    if photo.principal_point_covariance is not None:
        groups.append(ObservationGroup(
            f"prior:photo:{pid}:principal_point", Selection(Identity(3), [1, 2]), (f"photo:{pid}:interior",),
            np.array([photo.principal_point, photo.principal_point_v]), photo.principal_point_covariance,
            (f"photo:{pid}:interior.principal_point_u", f"photo:{pid}:interior.principal_point_v")))
    return blocks, groups


def photo_curvature(photo):
    """κ of a frame photo's model: the Earth's curvature and refraction (:data:`EARTH_CURVATURE`), or 0 for a
    photo with ``earth_curvature = false`` (a plane world)."""
    return EARTH_CURVATURE if photo.earth_curvature else 0.0


def _rotation(result, photo):
    """(R, θ) of a frame photo in an adjustment result."""
    group = next(g for g in result.adjustment.groups if g.name == f"photo:{photo.id}")
    theta = result.value(f"photo:{photo.id}:attitude")
    return group.model.reference @ exp_rotation(theta), theta


def frame_parameters(result, photo):
    """The reported camera of a frame photo: its angles in the photo's convention, interior, k₁.

    ``{name: ParameterEstimate}`` (angles in radians, written in degrees in the JSON); the angles'
    covariance is J Σ_θ Jᵀ with J = ∂(angles)/∂θ (:func:`~adjust.models.rotation.angle_jacobian`).
    """
    post = result.variance_factor is not None
    rotation, theta = _rotation(result, photo)
    name = f"photo:{photo.id}:attitude"
    out = attitude_estimates(photo, rotation, theta, result.covariance(name),
                             result.covariance(name, posterior=True) if post else None)
    for block, labels in ((f"photo:{photo.id}:interior",
                           ("principal_distance", "principal_point_u", "principal_point_v")),
                          (f"photo:{photo.id}:distortion", ("k1",))):
        value = result.value(block)
        status = result.adjustment.blocks[block].status
        sd = np.sqrt(np.diag(result.covariance(block)))
        sd_post = np.sqrt(np.diag(result.covariance(block, posterior=True))) if post else None
        for i, label in enumerate(labels):
            prior = label.startswith("principal_point") and photo.principal_point_covariance is not None
            out[label] = ParameterEstimate(float(value[i]), float(sd[i]),
                                           None if sd_post is None else float(sd_post[i]),
                                           STOCHASTIC if prior else status)
    return out


def attitude_estimates(photo, rotation, theta, covariance, covariance_post=None):
    """``{angle label: ParameterEstimate}`` of a frame photo's attitude R = R₀ exp([θ]×) in the photo's
    convention, from the covariance of θ (a priori, and a posteriori or None): J Σ_θ Jᵀ with
    J = ∂(angles)/∂θ (:func:`~adjust.models.rotation.angle_jacobian`)."""
    jacobian = angle_jacobian(photo.attitude, rotation, theta)
    angles = attitude_angles(photo.attitude, rotation)
    s_prior, s_post = (None if c is None else np.sqrt(np.diag(jacobian @ c @ jacobian.T))
                       for c in (covariance, covariance_post))
    return {label: ParameterEstimate(float(angles[i]), float(s_prior[i]), None if s_post is None else float(s_post[i]),
                                     FREE, angle=True)
            for i, label in enumerate(ANGLE_LABELS[photo.attitude])}


def landmarks_behind(photo, rotation, centre, points):
    """Ids of the photo's landmarks (points (n, 3)) not in front of the camera (R, S): depth f·(X − S) ≤ 0.

    f is the optical axis in the world frame (the full 3-D direction of view, not its heading).
    """
    return [k for k, d in zip(photo.landmarks, depths(rotation, centre, points)) if not d > 0]


def reported_behind(problem, photo, station, camera):
    """:func:`landmarks_behind` at a reported solution: the station estimate and the photo's typed camera."""
    angles = [camera.parameters[a].value for a in ANGLE_LABELS[photo.attitude]]
    return landmarks_behind(photo, attitude_rotation(photo.attitude, angles), np.r_[station.xy, station.z],
                            _points(problem, photo))


def behind_in_result(problem, result):
    """``{photo id: [landmarks behind]}`` of the frame photos of an adjustment result (adjusted landmarks)."""
    out = {}
    for photo in problem.photos:
        if photo.camera != "frame":
            continue
        rotation, _ = _rotation(result, photo)
        centre = np.r_[result.value(f"station:{photo.station}"), result.value(f"station:{photo.station}:z")]
        points = np.array([np.r_[result.value(f"landmark:{k}"), result.value(f"landmark:{k}:z")]
                           for k in photo.landmarks])
        behind = landmarks_behind(photo, rotation, centre, points)
        if behind:
            out[photo.id] = behind
    return out


def require_in_front(problem, behind, tried):
    """Raise :class:`~adjust.errors.SolveError` naming the landmarks behind each frame photo (``behind``)."""
    if behind:
        named = "; ".join(f"photo {pid}: {', '.join(ids)}" for pid, ids in behind.items())
        raise SolveError(f"{problem.source}: the adjustment ends with landmarks behind the camera ({named}), "
                         f"started from {tried}: a false minimum; give the station's xy0 and z0 and the photo's "
                         f"attitude0 nearer the truth, or check the image coordinates (u right, v up)")
