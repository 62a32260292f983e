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
  combined σ, the compass taken to :data:`COMPASS_SIGMA_DEG`).
"""

from __future__ import annotations

import numpy as np

from adjust.location.frame_photos import reported_behind
from adjust.models import HorizontalPhoto
from adjust.models.geometry import compass_bearing
from adjust.problem.defaults import FIELD_OF_VIEW_DEG

__all__ = ["caveats", "camera_faults", "global_test_caveat", "redundancy_caveat", "camera_caveats", "exif_caveats",
           "SMALL_REDUNDANCY", "FAR", "COMPASS_SIGMA_DEG"]

#: Below this redundancy the region is called unchecked (r = 0) or barely checked (r = 1, 2).
SMALL_REDUNDANCY = 3
#: A difference beyond this many of its combined σ is called far (a 3σ rule: 0.3 % by chance).
FAR = 3.0
#: σ [°] of a phone's GPSImgDirection (its compass): an assumption, stated in the caveat.
COMPASS_SIGMA_DEG = 10.0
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
    rows = [o for o in solution.observations if "uncontrolled" in o]
    blind = sum(1 for o in rows if o["uncontrolled"])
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
    problem, out = solution.problem, []
    camera = solution.cameras.get(photo.id)
    station = solution.stations.get(photo.station)
    if camera is None or station is None or camera.principal_distance is None:
        return out
    c = camera.principal_distance
    mirrored, behind = camera_faults(problem, photo, station, camera)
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


def caveats(solution):
    """``{station id: [sentence, …]}`` for every station of a solution (an empty list: none)."""
    shared = [c for c in (global_test_caveat(solution), redundancy_caveat(solution)) if c]
    out = {sid: list(shared) for sid in solution.stations}
    for photo in solution.problem.photos:
        if photo.station in out:
            out[photo.station] += camera_caveats(solution, photo) + exif_caveats(solution, photo)
    return out
