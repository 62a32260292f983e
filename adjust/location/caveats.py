"""When the answer cannot be trusted as stated: the caveats, first in every report and in the JSON.

A caveat is a sentence about the *stated region* (docs/statistics.md, "The stated region"): a
reason why the region may not hold the true position with its probability. It is no way out of the
region — the benchmark of docs/validation.md counts how often each fires, and misses without one.
Each rule below is a function of the solution's public attributes with its threshold a constant:

* :func:`global_test_caveat` — the global test rejects the σ (σ̂0 too large: the residuals exceed what
  the σ allow; too small: the σ are pessimistic);
* :func:`redundancy_caveat` — r < :data:`SMALL_REDUNDANCY`: the σ (stated or default) are not checked
  (r = 0) or checked on one or two degrees of freedom only;
* :func:`camera_caveats` — a landmark behind the camera or a mirrored camera (the photo model's own
  check, as the warnings), a principal point outside the image (its width known from the photo file),
  a principal distance far from the EXIF one (beyond :data:`FAR` combined σ), or one whose field of view
  across the image no lens has (:data:`FIELD_OF_VIEW_DEG`);
* :func:`exif_caveats` — the EXIF GPS not consistent with the solution (the congruence test of
  :mod:`adjust.location.exif_check`), the optical axis far from GPSImgDirection (beyond :data:`FAR`
  combined σ, the compass taken to :data:`COMPASS_SIGMA_DEG`);
* :func:`level_caveat` — a one-dimensional photo whose heights say its camera cannot have been level
  (:func:`least_pitch`), pitched so its level model would put the station outside the stated region;
* :func:`ground_caveat` — a frame photo's camera estimated below the DEM's ground (beyond :data:`FAR`
  combined σ).
"""

from __future__ import annotations

import numpy as np

from adjust.errors import SolveError
from adjust.location.frame_photos import reported_behind
from adjust.models import HorizontalPhoto
from adjust.models.geometry import compass_bearing
from adjust.problem.defaults import FIELD_OF_VIEW_DEG

__all__ = ["caveats", "camera_faults", "global_test_caveat", "redundancy_caveat", "camera_caveats", "exif_caveats",
           "level_caveat", "least_pitch", "level_shift", "camera_height", "ground_caveat", "SMALL_REDUNDANCY", "FAR", "COMPASS_SIGMA_DEG",
           "EYE_HEIGHT_M"]

#: Below this redundancy the region is called unchecked (r = 0) or barely checked (r = 1, 2).
SMALL_REDUNDANCY = 3
#: A difference beyond this many of its combined σ is called far (a 3σ rule: 0.3 % by chance).
FAR = 3.0
#: σ [°] of a phone's GPSImgDirection (its compass): an assumption, stated in the caveat.
COMPASS_SIGMA_DEG = 10.0
#: The camera's height above the DEM's ground [m] for the level check when its station gives none (a hand
#: held camera; stated in the caveat).
EYE_HEIGHT_M = 1.6
# The horizontal field of view 2·atan(W / 2c) [°] a photo can have been taken with is
# adjust.problem.defaults.FIELD_OF_VIEW_DEG (a 1000 mm lens on a full frame sees 2.1°, a phone's ultra-wide
# 120°; a fisheye is no central projection): outside, the principal distance fitted is implausible.


def global_test_caveat(solution):
    """The sentence when the global test rejects, else None."""
    test = solution.global_test
    if test is None or test.passed:
        return None
    ratio = f"σ̂0/σ0 = {np.sqrt(test.statistic):.2f} on r = {test.dof}"
    if test.statistic > test.upper:
        return (f"the global test rejects the σ ({ratio}, above {np.sqrt(test.upper):.2f}): the residuals are larger "
                f"than the σ allow — a misidentified landmark, a wrong map point, or a photo the model does not fit "
                f"(tilted, distorted); the region is the a-posteriori one, scaled by σ̂0")
    return (f"the global test finds the σ pessimistic ({ratio}, below {np.sqrt(test.lower):.2f}): the region "
            f"(a priori) is larger than the data need")


def redundancy_caveat(solution):
    """The sentence when r < :data:`SMALL_REDUNDANCY`, else None."""
    r = solution.redundancy
    if r >= SMALL_REDUNDANCY:
        return None
    if r == 0:
        return ("redundancy r = 0: nothing checks the σ or the pairing — one misidentified landmark would go "
                "unseen; the region rests on the stated σ alone (add a landmark to check it)")
    rows = [o for o in solution.observations if o.tested]
    blind = sum(1 for o in rows if o.uncontrolled)
    unseen = (f"; {blind} of the {len(rows)} observations are uncontrolled (r_i ≈ 0): a blunder in them cannot "
              f"be seen at all" if blind else "")
    return (f"redundancy r = {r}: σ̂0 rests on {'one degree' if r == 1 else 'two degrees'} of freedom, which "
            f"barely checks the σ{unseen}")


def camera_faults(problem, photo, station, camera):
    """(mirrored, [landmarks behind]) of a photo's reported camera at its station: the photo model's own check
    (:meth:`HorizontalPhoto.check <adjust.models.HorizontalPhoto.check>`: c ≤ 0, a·d ≤ 0), or for a frame photo
    c ≤ 0 and the depth along its 3-D optical axis, not its heading."""
    if photo.camera == "frame":
        return camera.principal_distance <= 0, reported_behind(problem, photo, station, camera)
    points = np.array([problem.landmarks[k].xy for k in photo.landmarks])
    faults = HorizontalPhoto(len(points)).check(station.xy, [camera.kappa],
                                                [camera.principal_distance, camera.principal_point], *points)
    return any(i is None for i, _ in faults), [photo.landmarks[i] for i, _ in faults if i is not None]


def camera_caveats(solution, photo):
    """Sentences about one photo's camera at the solution (none: an empty list)."""
    out = []
    camera = solution.cameras.get(photo.id)
    station = solution.stations.get(photo.station)
    if camera is None or station is None or camera.principal_distance is None:
        return out
    c = camera.principal_distance
    mirrored, behind = solution.camera_faults[photo.id]
    if behind:
        out.append(f"photo {photo.id}: landmark(s) {', '.join(behind)} behind the camera at the solution: no "
                   f"photograph is taken so; the station is not located (a wrong start or a misidentified landmark)")
    if mirrored:
        out.append(f"photo {photo.id}: the principal distance is not positive ({c:.1f}): a mirrored image or map")
    info = photo.exif.info if photo.exif is not None else None
    parameters = camera.parameters
    u0 = parameters.get("principal_point", parameters.get("principal_point_u"))
    v0 = parameters.get("principal_point_v")
    for name, value, size in (("u0", u0, None if info is None else info.width),
                              ("v0", v0, None if info is None else info.height)):
        if size is not None and value is not None and not 0 <= value.value <= size:
            out.append(f"photo {photo.id}: the principal point {name} = {value.value:.0f} px lies outside the image "
                       f"(0 to {size} px): the camera fitted is no real camera; the geometry is too weak to fix it, "
                       f"or a landmark is misidentified")
    if info is not None and c > 0:
        view = 2 * np.degrees(np.arctan(info.width / (2 * c)))
        if not FIELD_OF_VIEW_DEG[0] <= view <= FIELD_OF_VIEW_DEG[1]:
            out.append(f"photo {photo.id}: the principal distance c = {c:.0f} px gives a {view:.1f}° field of view "
                       f"across its {info.width} px, which no ordinary lens has ({FIELD_OF_VIEW_DEG[0]:g}°–"
                       f"{FIELD_OF_VIEW_DEG[1]:g}°): the camera fitted is no real camera")
    if info is not None and info.principal_distance is not None:
        exif_c, exif_sigma = info.principal_distance, info.principal_distance_sigma
        # a camera calibrated from the EXIF has c = EXIF ± σ as its prior; a free one its own σ besides
        own = 0.0 if photo.exif.calibrated else (parameters["principal_distance"].sigma or 0.0)
        combined = float(np.hypot(exif_sigma, own))
        if abs(c - exif_c) > FAR * combined:
            out.append(f"photo {photo.id}: the principal distance c = {c:.0f} px is {abs(c - exif_c) / combined:.1f} σ "
                       f"from the EXIF's {exif_c:.0f} ± {exif_sigma:.0f} px: the camera fitted does not match the "
                       f"photo's lens")
    return out


def exif_caveats(solution, photo):
    """Sentences comparing a photo's EXIF GPS and GPSImgDirection with the solution."""
    out = []
    gps = solution.gps_checks.get(photo.station)
    if gps is not None and gps.get("photo") == photo.id and gps.get("distance_m") is not None \
            and not gps["prior"] and not gps["consistent"]:
        out.append(f"photo {photo.id}: its EXIF GPS lies {gps['distance_m']:.0f} m from the solution, not consistent "
                   f"with the region and the GPS's σ {gps['gps_sigma_m']:g} m together: the landmarks, the pairing "
                   f"or the GPS is wrong")
    info = photo.exif.info if photo.exif is not None else None
    camera = solution.cameras.get(photo.id)
    if info is None or info.image_direction_deg is None or camera is None:
        return out
    angle = camera.parameters.get("kappa", camera.parameters.get("heading"))
    if angle is None:
        return out
    georeference = solution.problem.georeference
    station = solution.stations[photo.station]
    convergence = georeference.convergence_deg(station.xy) if georeference is not None else 0.0
    bearing = compass_bearing(angle.value, convergence)
    difference = abs((bearing - info.image_direction_deg + 180.0) % 360.0 - 180.0)
    combined = np.hypot(np.degrees(angle.sigma or 0.0), COMPASS_SIGMA_DEG)
    if difference > FAR * combined:
        out.append(f"photo {photo.id}: it looks at {bearing:.0f}°, {difference:.0f}° from its EXIF GPSImgDirection "
                   f"{info.image_direction_deg:.0f}° (a compass taken to ±{COMPASS_SIGMA_DEG:g}°): the viewing "
                   f"direction is confidently wrong, or the photo was turned")
    return out


def least_pitch(elevations, half_view):
    """The pitch [rad] nearest to level at which a camera sees every elevation angle (rad) within ±``half_view``
    of its axis: 0 when a level camera sees them all, None when no pitch does (they span more than the view)."""
    low, high = float(np.min(elevations)), float(np.max(elevations))
    if high - low > 2 * half_view:
        return None
    return high - half_view if high > half_view else low + half_view if low < -half_view else 0.0


def camera_height(problem, station_id, xy):
    """(h [m], how it is known) of a one-dimensional photo's camera: its station's z, or the DEM's ground under
    ``xy`` plus ``above_ground`` (:data:`EYE_HEIGHT_M` when not given); None when neither is there."""
    station = problem.stations[station_id]
    if station.z is not None:
        return station.z, "its station's z"
    if problem.terrain is None:
        return None
    ground = float(problem.surface(np.asarray(xy, dtype=float)[None, :])[0][0])
    if not np.isfinite(ground):
        return None
    above = station.above_ground if station.above_ground is not None else EYE_HEIGHT_M
    return ground + above, f"{above:g} m above the DEM's ground"


def level_shift(solution, photo, pitch, height):
    """The station shift [m] (2,) when a 1-D photo's u are those of its camera at the solution pitched by
    ``pitch`` [rad] (camera at ``height`` [m], the landmarks at their z): the solution's adjustment observing
    u + δu (:meth:`~adjust.engine.adjustment.Adjustment.reobserved`, same weights, started at the solution) solved
    again, δu = u(pitch) − u(level) of the tilted model (:class:`~adjust.models.tilted.TiltedPhoto`, curvature
    and refraction), which at pitch 0 is the 1-D model. None when the photo's u are no observation group (the
    cross-ratio model) or the adjustment of u + δu does not converge."""
    from adjust.models.tilted import EARTH_CURVATURE, TiltedPhoto

    result = solution.adjustment
    group = f"photo:{photo.id}"
    if group not in result.adjustment.group_by_name or not isinstance(result.adjustment.group_by_name[group].model,
                                                                         HorizontalPhoto):
        return None
    problem = solution.problem
    station = solution.stations[photo.station]
    parameters = solution.cameras[photo.id].parameters
    kappa = parameters["kappa"].value
    interior = np.array([parameters["principal_distance"].value, parameters["principal_point"].value, 0.0])
    blocks = []
    for k in photo.landmarks:
        blocks += [problem.landmarks[k].xy, np.array([problem.landmarks[k].z])]
    model = TiltedPhoto(len(photo.landmarks), curvature=EARTH_CURVATURE)
    pitched, level = (model.predict(station.xy, np.array([height]), np.array([kappa, tilt, 0.0]), interior,
                                    np.zeros(1), *blocks)[0::2] for tilt in (pitch, 0.0))
    adjustment = result.adjustment
    start = {name: result.value(name) for name, block in adjustment.blocks.items() if block.estimated}
    again = adjustment.reobserved({group: adjustment.group_by_name[group].values + pitched - level}, start=start)
    try:
        moved = again.solve()
    except SolveError:               # the pitched u have no solution near this one: no shift to state
        return None
    return moved.value(f"station:{photo.station}") - station.xy


def level_caveat(solution, photo):
    """The sentence when the heights contradict a one-dimensional photo's level camera and it matters, else None.

    It needs the heights of all the photo's landmarks (``z`` or the DEM), the camera's (its station's ``z``, or
    the DEM under the station plus ``above_ground``) and the image's height H (the photo file: a level camera
    sees ±β = ±atan(H / 2c) about the horizon). When a level camera could not have seen the landmarks' elevation
    angles, the least pitch that shows them all (:func:`least_pitch`) is applied to the camera at the solution,
    and the caveat fires if the station the 1-D model then gives (:func:`level_shift`) lies outside the stated
    region. Problems with frame photos are not checked (a frame photo's pitch is solved).
    """
    problem = solution.problem
    if photo.camera == "frame" or any(p.camera == "frame" for p in problem.photos):
        return None
    station, camera = solution.stations.get(photo.station), solution.cameras.get(photo.id)
    if station is None or camera is None or "kappa" not in camera.parameters or photo.exif is None:
        return None
    if any(problem.landmarks[k].z is None for k in photo.landmarks):
        return None
    known = camera_height(problem, photo.station, station.xy)
    c = camera.principal_distance
    if known is None or not c or c <= 0:
        return None
    height, source = known
    from adjust.models.tilted import EARTH_CURVATURE
    points = np.array([problem.landmarks[k].xy for k in photo.landmarks])
    z = np.array([problem.landmarks[k].z for k in photo.landmarks])
    distance = np.linalg.norm(points - station.xy, axis=1)
    elevation = np.arctan2(z - height - EARTH_CURVATURE * distance ** 2, distance)
    half_view = float(np.arctan(photo.exif.info.height / (2 * c)))
    pitch = least_pitch(elevation, half_view)
    span = (f"from the station (camera at {height:.0f} m, {source}) the landmarks lie at elevation angles "
            f"{np.degrees(elevation.min()):+.1f}° to {np.degrees(elevation.max()):+.1f}°")
    if pitch is None:
        return (f"photo {photo.id}: {span}, more than its view of {np.degrees(2 * half_view):.1f}° (c = {c:.0f} px, "
                f"{photo.exif.info.height} px high) can hold at any pitch: a height or a landmark is wrong, or the "
                f"camera is not at this station")
    if pitch == 0.0:
        return None
    shift = level_shift(solution, photo, pitch, height)
    if shift is None:
        return None
    k, _ = station.region_scale
    if float(shift @ np.linalg.solve(station.covariance, shift)) <= k * k:
        return None
    outside = [name for name, e in zip(photo.landmarks, elevation) if abs(e) > half_view]
    return (f"photo {photo.id}: the one-dimensional model assumes a level camera, but {span}: a level camera's "
            f"view of ±{np.degrees(half_view):.1f}° does not reach {', '.join(outside)}; pitched the least that shows "
            f"them all ({np.degrees(pitch):+.1f}°) its station would be {np.hypot(*shift):.0f} m from this answer, "
            f"outside the {100 * station.confidence:g} % region — give v with camera = \"frame\" to solve the pitch")


def ground_caveat(solution, station_id):
    """The sentence when a station's estimated height (a frame photo's) lies more than :data:`FAR` combined σ
    below the DEM's ground under it (σ of the height and :data:`~adjust.problem.dem.DEM_SIGMA_M`), else None."""
    from adjust.problem.dem import DEM_SIGMA_M
    problem, station = solution.problem, solution.stations[station_id]
    if problem.terrain is None or station.z is None:
        return None
    ground = float(problem.surface(np.asarray(station.xy, dtype=float)[None, :])[0][0])
    if not np.isfinite(ground):
        return None
    combined = float(np.hypot(station.sigma_z or 0.0, DEM_SIGMA_M))
    if station.z >= ground - FAR * combined:
        return None
    return (f"station {station_id}: the camera's height {station.z:.0f} m is {ground - station.z:.0f} m below the DEM's "
            f"ground ({ground:.0f} m) under it, {(ground - station.z) / combined:.1f} combined σ: no camera stands "
            f"there — a misidentified landmark, a wrong height, or a station that is elsewhere")


def caveats(solution):
    """``{station id: [sentence, …]}`` for every station of a solution (an empty list: none)."""
    shared = [c for c in (global_test_caveat(solution), redundancy_caveat(solution)) if c]
    out = {sid: list(shared) + [c for c in (ground_caveat(solution, sid),) if c] for sid in solution.stations}
    for photo in solution.problem.photos:
        if photo.station in out:
            level = level_caveat(solution, photo)
            out[photo.station] += camera_caveats(solution, photo) + exif_caveats(solution, photo) + \
                ([level] if level else [])
    return out
