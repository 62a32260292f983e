"""Google Earth: a KMZ of the solution with each photo hung where it was taken, seen from its station.

The KMZ (a zip: ``doc.kml`` and ``files/``, OGC 07-147r2 §6.3) holds the KML of :mod:`adjust.output.kml` and,
for each photo whose image the problem names (``exif = "photo.jpg"``), a ``PhotoOverlay``: the image in
the frustum of the solved camera, its ``Camera`` at the station (lon, lat; the height when the solution
has one, else 1.6 m above the ground), heading the compass bearing of the optical axis from true north,
tilt 90° + pitch (KML: 0° looks straight down, 90° at the horizon), roll the photo's roll (a frame photo;
0 for a one-dimensional one, which is level by its model), and a ``ViewVolume`` from the principal
distance c and principal point:

    leftFov = −atan(u₀ / c),  rightFov = atan((W − u₀) / c),  bottomFov = −atan(v₀ / c),  topFov = atan((H − v₀) / c)

in degrees (v up from the bottom edge; a 1-D photo's v₀ = H/2), ``near`` half the distance to its nearest
landmark (5–2,000 m), where Google Earth draws the image.  The document opens on the first station's
camera.  The sense of KML's roll is not stated by the specification; the photo's roll is counter-clockwise
seen from behind the camera (docs/conventions.md).
"""

from __future__ import annotations

import math
import time
import zipfile
from io import BytesIO
from pathlib import Path

import numpy as np

from adjust.about import run_date
from adjust.models.geometry import compass_bearing
from adjust.models.rotation import ANGLE_LABELS, attitude_angles, attitude_rotation
from adjust.output.kml import to_kml

__all__ = ["to_kmz", "write_kmz", "camera_views", "EYE_HEIGHT_M", "NEAR_RANGE_M"]

#: the camera's height above the ground when the solution gives the station none [m]
EYE_HEIGHT_M = 1.6
#: the near plane of a PhotoOverlay's frustum: half the nearest landmark's distance, within these [m]
NEAR_RANGE_M = (5.0, 2000.0)


def _hpr(photo, camera):
    """(heading [rad, ccw from +x], pitch [rad], roll [rad]) of a photo's camera."""
    p = camera.parameters
    if photo.camera != "frame":
        return camera.kappa, 0.0, 0.0
    angles = [p[a].value for a in ANGLE_LABELS[photo.attitude]]
    return tuple(attitude_angles("heading-pitch-roll", attitude_rotation(photo.attitude, angles)))


def camera_views(solution):
    """``[{photo, station, lon, lat, altitude, altitude_mode, heading, tilt, roll, fov, near, image}]``: the
    KML camera of each photo with an estimated camera (module docstring; angles in degrees, ``fov``
    (left, right, bottom, top) or None without the image's size, ``image`` its path or None)."""
    problem = solution.problem
    georeference = problem.georeference
    views = []
    for photo in problem.photos:
        camera = solution.cameras.get(photo.id)
        station = solution.stations.get(photo.station)
        if camera is None or station is None or camera.kappa is None:
            continue
        heading, pitch, roll = _hpr(photo, camera)
        lon, lat = georeference.lonlat(station.xy)[0]
        info = photo.exif.info if photo.exif is not None else None
        fov = None
        c = camera.principal_distance
        if info is not None and c:
            u0 = camera.parameters.get("principal_point_u", camera.parameters.get("principal_point"))
            u0 = info.width / 2 if u0 is None else u0.value
            v0 = camera.parameters.get("principal_point_v")
            v0 = info.height / 2 if v0 is None else v0.value
            fov = tuple(math.degrees(v) for v in (-math.atan(u0 / c), math.atan((info.width - u0) / c),
                                                  -math.atan(v0 / c), math.atan((info.height - v0) / c)))
        nearest = min(np.hypot(*(np.asarray(solution.landmark_estimates[k].xy) - station.xy)) for k in photo.landmarks)
        views.append({"photo": photo.id, "station": photo.station, "lon": float(lon), "lat": float(lat),
                      "altitude": EYE_HEIGHT_M if station.z is None else float(station.z),
                      "altitude_mode": "relativeToGround" if station.z is None else "absolute",
                      "heading": compass_bearing(heading, georeference.convergence_deg(station.xy)),
                      "tilt": 90.0 + math.degrees(pitch), "roll": math.degrees(roll), "fov": fov,
                      "near": float(np.clip(nearest / 2, *NEAR_RANGE_M)),
                      "image": info.path if info is not None else None})
    return views


def _camera(view):
    return (f"<Camera><longitude>{view['lon']!r}</longitude><latitude>{view['lat']!r}</latitude>"
            f"<altitude>{view['altitude']!r}</altitude><heading>{view['heading']!r}</heading>"
            f"<tilt>{view['tilt']!r}</tilt><roll>{view['roll']!r}</roll>"
            f"<altitudeMode>{view['altitude_mode']}</altitudeMode></Camera>")


def _overlay(view, href):
    left, right, bottom, top = view["fov"]
    return (f"<PhotoOverlay><name>photo {view['photo']} from {view['station']}</name>{_camera(view)}"
            f"<Icon><href>{href}</href></Icon>"
            f"<ViewVolume><leftFov>{left!r}</leftFov><rightFov>{right!r}</rightFov><bottomFov>{bottom!r}</bottomFov>"
            f"<topFov>{top!r}</topFov><near>{view['near']!r}</near></ViewVolume>"
            f"<Point><altitudeMode>{view['altitude_mode']}</altitudeMode>"
            f"<coordinates>{view['lon']!r},{view['lat']!r},{view['altitude']!r}</coordinates></Point>"
            f"<shape>rectangle</shape></PhotoOverlay>")


def to_kmz(solution):
    """The KMZ (bytes) of a solution: ``doc.kml`` opening on the first camera, a Folder "Photos" of
    PhotoOverlays, and the images they show under ``files/``."""
    from adjust.output.geojson import require_georeference
    require_georeference(solution.problem, "the KMZ export")
    views = camera_views(solution)
    images, overlays = {}, []
    for view in views:
        if view["image"] is None or view["fov"] is None:
            continue
        href = f"files/{len(images) + 1}{Path(view['image']).suffix.lower()}"
        images[href] = view["image"]
        overlays.append(_overlay(view, href))
    kml = to_kml(solution)
    if views:
        kml = kml.replace("</description>", f"</description>{_camera(views[0])}", 1)
    if overlays:
        kml = kml.replace("\n</Document></kml>", "\n<Folder><name>Photos</name>" + "".join(overlays)
                          + "</Folder>\n</Document></kml>")
    buffer = BytesIO()
    stamp = max(time.strptime(run_date(), "%Y-%m-%dT%H:%M:%SZ")[:6], (1980, 1, 1, 0, 0, 0))   # zip's epoch: 1980
    with zipfile.ZipFile(buffer, "w") as archive:
        for name, content, method in [("doc.kml", kml.encode("utf-8"), zipfile.ZIP_DEFLATED)] + [
                (href, Path(path).read_bytes(), zipfile.ZIP_STORED) for href, path in images.items()]:
            entry = zipfile.ZipInfo(name, date_time=stamp)       # doc.kml first: the file Google Earth opens
            entry.external_attr = 0o644 << 16
            entry.compress_type = method                        # a JPEG does not shrink
            archive.writestr(entry, content)
    return buffer.getvalue()


def write_kmz(path, solution):
    """Write :func:`to_kmz` atomically."""
    import os

    from adjust.output.files import write_file
    data = to_kmz(solution)

    def fill(tmp):
        with open(tmp, "wb") as handle:
            handle.write(data)
            handle.flush()
            os.fsync(handle.fileno())
    write_file(path, fill)
