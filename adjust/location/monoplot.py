"""Monoplotting with uncertainty: features drawn on a posed frame photo, placed on the map by the terrain.

With a solved frame photo (its pose and covariance from the adjustment) and a DEM, each vertex drawn
on the photo is the first meeting of its ray with the terrain (:mod:`adjust.models.monoplot`), with its
3 × 3 covariance from three sources, independent of each other:

* the **pose** — station, height, attitude, interior orientation, k₁ — with its joint covariance from
  the adjustment; a priori, or a posteriori when σ̂0 > σ0 (the same choice as the station's stated
  region, :func:`adjust.stats.ellipse.stated_scale`, here by the variance factor alone), shared by every
  vertex (so the vertices of a feature are correlated: lengths and areas take it into account);
* the **click**: σ of the drawn u and v (the photo's own image σ unless the file or the call says);
* the **DEM**: σ of its height at the point (:data:`adjust.problem.dem.DEM_SIGMA_M` unless said), its
  effect on the map position through the ray's slope against the terrain's.  A DEM's errors are
  correlated over some distance; each vertex is given its own, so a feature's length and area count
  none of that correlation (a length on terrain that the DEM lifts as a whole is better than said).

The stated region is the ``confidence`` ellipse of the horizontal 2 × 2 block, k = √χ²₂(p).  It is a
first-order region: where the terrain or the ray bends within it, it promises nothing, and the vertex
says so (:data:`FIRST_ORDER_TOLERANCE`): the exact ground point is recomputed at the region's edge along
every independent direction of the inputs, and a departure from the linear one of more than that
fraction of the region, or a ray there that meets no terrain, marks the vertex.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from adjust.errors import ProblemError
from adjust.models.geometry import ring_area
from adjust.models.monoplot import (MARCH_STEPS_PER_CELL, first_hits, ground_jacobians, ray_directions,
                                    ray_points)
from adjust.output.files import json_list
from adjust.output.monoplot import monoplot_text, plot_monoplot
from adjust.problem.dem import DEM_SIGMA_M, PlaneSurface
from adjust.problem.features import check_frame
from adjust.stats.ellipse import confidence_scale, error_ellipse

__all__ = ["Monoplot", "GroundVertex", "GroundFeature", "Footprint", "PhotoPose", "monoplot", "photo_pose", "frame_photo_id", "vertex_covariances", "joint_covariance",
           "FIRST_ORDER_TOLERANCE", "MAX_RANGE_M", "FOOTPRINT_COLUMNS", "image_size"]

#: a vertex's region is first order only while the exact ground point at its edge stays within this fraction
#: of the region's size from the linear one (module docstring)
FIRST_ORDER_TOLERANCE = 0.1
#: farthest ground a ray is followed to [m] (beyond the visible horizon of a 3 km mountain)
MAX_RANGE_M = 250_000.0
#: columns of the image sampled for the footprint
FOOTPRINT_COLUMNS = 24
#: halvings of a column's image height that find its highest ray on the ground (H/2¹² < 1 px for H ≤ 4096)
HORIZON_BISECTIONS = 12

GROUND, NO_GROUND, NOT_FIRST_ORDER = "ground", "no ground", "not first order"


@dataclass(frozen=True)
class PhotoPose:
    """A solved frame photo as monoplotting needs it: its model, the five pose blocks' values and their
    joint covariance (10 × 10: x, y, z, θ₁₋₃, c, u₀, v₀, k₁; zero rows for held blocks), and its basis."""

    photo: str
    station: str
    model: object
    values: tuple
    covariance: np.ndarray
    basis: str


@dataclass(frozen=True)
class GroundVertex:
    """One vertex placed on the ground: its image point, plane position xy [m] and height z [m], the
    3 × 3 covariance of (x, y, z) [m²], the distance from the camera, the angle of its ray to the terrain."""

    feature: str
    index: int
    uv: np.ndarray
    xy: np.ndarray
    z: float
    covariance: np.ndarray
    range_m: float
    grazing_deg: float
    status: str
    confidence: float
    note: str = ""

    @property
    def ellipse(self):
        """The stated (``confidence``) ellipse of the horizontal position (None without ground)."""
        if self.status == NO_GROUND:
            return None
        return error_ellipse(self.covariance[:2, :2], self.confidence)

    @property
    def sigma_z(self):
        return float(np.sqrt(self.covariance[2, 2])) if self.status != NO_GROUND else None

    def inside(self, xy):
        """Whether a plane point is inside the stated ellipse."""
        if self.status == NO_GROUND:
            return False
        d = np.asarray(xy, dtype=float) - self.xy
        return bool(d @ np.linalg.solve(self.covariance[:2, :2], d) <= confidence_scale(self.confidence) ** 2)

    def to_dict(self):
        ellipse = self.ellipse
        return {"feature": self.feature, "index": self.index, "uv": json_list(self.uv), "status": self.status,
                "xy": json_list(self.xy) if self.status != NO_GROUND else None,
                "z": self.z if self.status != NO_GROUND else None,
                "covariance": json_list(self.covariance) if self.status != NO_GROUND else None,
                "sigma_z_m": self.sigma_z, "range_m": self.range_m if self.status != NO_GROUND else None,
                "grazing_deg": self.grazing_deg if self.status != NO_GROUND else None,
                "ellipse": None if ellipse is None else {k: ellipse[k] for k in ("semi_major", "semi_minor",
                                                                                 "angle_deg", "confidence")},
                "note": self.note}


@dataclass(frozen=True)
class GroundFeature:
    """A feature on the ground: its vertices (indices into :attr:`Monoplot.vertices`), the horizontal length
    of a line or a ring [m] and the area of a polygon [m²] with their σ (None where a vertex has no ground)."""

    id: str
    name: str
    geometry: str
    vertices: tuple
    length_m: float | None = None
    sigma_length_m: float | None = None
    area_m2: float | None = None
    sigma_area_m2: float | None = None

    def to_dict(self):
        return {"id": self.id, "name": self.name, "geometry": self.geometry, "vertices": list(self.vertices),
                "length_m": self.length_m, "sigma_length_m": self.sigma_length_m, "area_m2": self.area_m2,
                "sigma_area_m2": self.sigma_area_m2}


@dataclass(frozen=True)
class Footprint:
    """The ground the photo shows: a ring of plane points (n, 2) [m] along its bottom, sides and the highest
    ground of each sampled column, its area [m²], and how many columns see only sky or leave the DEM."""

    ring: np.ndarray
    area_m2: float
    columns: int
    empty_columns: int

    def to_dict(self):
        return {"ring": json_list(self.ring), "area_m2": self.area_m2, "columns": self.columns,
                "empty_columns": self.empty_columns}


@dataclass(frozen=True)
class Monoplot:
    """Features drawn on a frame photo, placed on the terrain, with their uncertainty; immutable.

    ``vertices`` (:class:`GroundVertex`), ``features`` (:class:`GroundFeature`), ``footprint``
    (:class:`Footprint` or None), ``caveats``: why a stated region may not hold — the solution's own first.
    """

    title: str
    photo: str
    station: str
    #: the camera's plane position [m] and height [m] (the adjustment's)
    station_xy: np.ndarray
    station_z: float
    confidence: float
    pose_basis: str
    sigma_dem_m: float
    dem: str
    vertices: tuple
    features: tuple
    footprint: Footprint | None
    caveats: tuple
    #: the problem file, its SHA-256 and the solve's made-by record (the pose comes from it)
    source: str = ""
    source_sha256: str | None = None
    made_by: dict = field(default_factory=dict)
    georeference: object = field(repr=False, default=None)
    pose_jacobians: np.ndarray | None = field(repr=False, default=None)
    pose_covariance: np.ndarray | None = field(repr=False, default=None)
    own_covariances: np.ndarray | None = field(repr=False, default=None)

    def feature_covariance(self, feature_id):
        """Joint covariance (2n × 2n) [m²] of the horizontal positions of one feature's n vertices: the pose's
        share G_i Σ_p G_jᵀ between every pair, plus each vertex's own (click and DEM)."""
        feature = next(f for f in self.features if f.id == feature_id)
        return joint_covariance(feature.vertices, self.pose_jacobians, self.pose_covariance, self.own_covariances)

    def lonlat(self, xy):
        """WGS 84 (lon, lat) of plane points (None for a problem in a plane of its own)."""
        return None if self.georeference is None else self.georeference.lonlat(xy)

    def to_dict(self):
        return {"title": self.title, "source": self.source, "source_sha256": self.source_sha256,
                "made_by": self.made_by, "photo": self.photo, "station": self.station,
                "station_xy": json_list(self.station_xy), "station_z": self.station_z, "confidence": self.confidence,
                "pose_covariance": self.pose_basis, "sigma_dem_m": self.sigma_dem_m, "dem": self.dem,
                "caveats": list(self.caveats), "features": [f.to_dict() for f in self.features],
                "vertices": [self._vertex_dict(v) for v in self.vertices],
                "footprint": None if self.footprint is None else self.footprint.to_dict()}

    def _vertex_dict(self, vertex):
        """A vertex's JSON with its position in the problem's CRS and in WGS 84 lon/lat (``xy`` and the covariance
        are in the problem's local plane, east and north in metres: docs/conventions.md)."""
        out = vertex.to_dict()
        if self.georeference is not None and vertex.status != NO_GROUND:
            out["xy_crs"] = json_list(self.georeference.from_plane(vertex.xy)[0])
            out["lonlat"] = json_list(self.georeference.lonlat(vertex.xy)[0])
        return out

    def summary(self):
        """The monoplot as text: caveats first, then each feature and its vertices."""
        return monoplot_text(self)

    def plot(self, ax=None, surface=None):
        """The map of the monoplot (:func:`adjust.output.monoplot.plot_monoplot`); ``surface``: terrain contours."""
        return plot_monoplot(self, ax=ax, surface=surface)


def frame_photo_id(problem, photo=None):
    """The id of the frame photo features are drawn on: ``photo``, or the problem's only one; ProblemError when
    the problem has none, several (and ``photo`` is None), or none of that id."""
    frames = [p.id for p in problem.photos if p.camera == "frame"]
    source = problem.source
    if not frames:
        raise ProblemError(f"{source}: monoplotting needs a frame photo (camera = \"frame\", u and v); the problem "
                           f"has none")
    if photo is None:
        if len(frames) > 1:
            raise ProblemError(f"{source}: the problem has {len(frames)} frame photos ({', '.join(frames)}): name "
                               f"the one the features were drawn on")
        return frames[0]
    if photo not in frames:
        raise ProblemError(f"{source}: no frame photo {photo!r} (frame photos: {', '.join(frames)})")
    return photo


def photo_pose(solution, photo=None):
    """The :class:`PhotoPose` of a frame photo (:func:`frame_photo_id`) of an adjusted ``solution``."""
    photo = frame_photo_id(solution.problem, photo)
    if solution.adjustment is None:
        raise ProblemError(f"{solution.problem.source}: monoplotting needs the adjustment's pose and covariance, not "
                           f"the closed form")
    result = solution.adjustment
    group = result.group(f"photo:{photo}")
    names = group.blocks[:5]
    values = tuple(np.asarray(result.value(b), dtype=float) for b in names)
    sizes = [v.size for v in values]
    offsets = np.cumsum([0] + sizes)
    covariance = np.zeros((offsets[-1], offsets[-1]))
    basis = "a priori"
    scale = 1.0
    if result.variance_factor is not None and result.variance_factor > result.sigma0_prior ** 2:
        basis, scale = "a posteriori", result.variance_factor / result.sigma0_prior ** 2
    for i, a in enumerate(names):
        for j, b in enumerate(names):
            covariance[offsets[i]:offsets[i + 1], offsets[j]:offsets[j + 1]] = result.covariance(a, b)
    covariance = 0.5 * (covariance + covariance.T) * scale
    station = next(p.station for p in solution.problem.photos if p.id == photo)
    return PhotoPose(photo, station, group.model, values, covariance, basis)


def vertex_covariances(pose, points, gradients, sigma_px, sigma_dem):
    """The 3 × 3 covariances [m²] of ground points (n, 3) of a :class:`PhotoPose` on terrain of gradients (n, 2).

    Σ_L = G_p Σ_p G_pᵀ + G_o diag(σ_u², σ_v², σ_e²) G_oᵀ (:func:`adjust.models.monoplot.ground_jacobians`),
    σ_u = σ_v = ``sigma_px`` (n,) of each vertex, σ_e = ``sigma_dem``.  Returns ``(Σ_L, G_p (n, 3, 10),
    G_o (n, 3, 3), the own part G_o diag(…) G_oᵀ, the sines of the rays against the terrain)``.
    """
    g_pose, g_click, g_dem, sines = ground_jacobians(pose.model, pose.values, points, gradients)
    g_own = np.concatenate([g_click, g_dem[:, :, None]], axis=2)
    inputs = np.column_stack([sigma_px, sigma_px, np.full(len(points), float(sigma_dem))]) ** 2
    own = np.einsum("nij,nj,nkj->nik", g_own, inputs, g_own)
    covariances = np.einsum("nij,jk,nlk->nil", g_pose, pose.covariance, g_pose) + own
    return covariances, g_pose, g_own, own, sines


def joint_covariance(rows, pose_jacobians, pose_covariance, own_covariances):
    """Joint covariance (2n × 2n) [m²] of the horizontal positions of vertices ``rows``: G_i Σ_p G_jᵀ between every
    pair (the pose they share), plus each vertex's own part on the diagonal blocks (its click and its DEM)."""
    rows = np.asarray(rows)
    g = pose_jacobians[rows, :2, :].reshape(2 * len(rows), -1)
    out = g @ pose_covariance @ g.T
    for k, i in enumerate(rows):
        out[2 * k:2 * k + 2, 2 * k:2 * k + 2] += own_covariances[i, :2, :2]
    return out


def _photo_sigma(solution, photo):
    """The σ [px] of the photo's own image coordinates (the root mean of their variances)."""
    from adjust.engine.covariance import variances
    p = next(p for p in solution.problem.photos if p.id == photo)
    return float(np.sqrt(np.mean(variances(p.u_covariance))))


class _Ground:
    """Exact ground points of rays of a pose (the reference values of the first-order check and the footprint)."""

    def __init__(self, pose, surface, step):
        self.pose, self.surface, self.step = pose, surface, step

    def rays(self, values, uv):
        station, height, attitude, interior, distortion = values
        directions = ray_directions(self.pose.model, attitude, interior, distortion, uv)
        centres = np.tile(np.r_[station, height], (len(directions), 1))
        return centres, directions

    def points(self, centres, directions, offsets=None):
        lam = first_hits(centres, directions, self.surface.heights, step=self.step, max_range=MAX_RANGE_M,
                         curvature=self.pose.model.curvature, offsets=offsets)
        return ray_points(centres, directions, lam, self.pose.model.curvature)


def _pose_values(pose, vector):
    out, k = [], 0
    for v in pose.values:
        out.append(vector[k:k + v.size])
        k += v.size
    return out


def _first_order(ground, pose, uv, points, own_inputs, g_pose, g_own, covariances, k):
    """The largest departure (fraction of the region) of the exact ground points from the linear ones at the
    region's edge, over every independent input direction; inf where such a ray meets no terrain."""
    n = len(uv)
    eigenvalues, eigenvectors = np.linalg.eigh(pose.covariance)
    keep = eigenvalues > 1e-12 * max(eigenvalues.max(), 0.0) if eigenvalues.size else []
    directions = (eigenvectors[:, keep] * np.sqrt(eigenvalues[keep])).T           # (m, 10)
    centres, rays, expected, offsets = [], [], [], []
    flat = np.concatenate(pose.values)
    for delta in directions:
        for sign in (1.0, -1.0):
            c, d = ground.rays(_pose_values(pose, flat + sign * k * delta), uv)
            centres.append(c), rays.append(d), offsets.append(np.zeros(n))
            expected.append(points + sign * k * (g_pose @ delta))
    base_c, base_d = ground.rays(pose.values, uv)
    for column in range(3):                                                       # u, v, the DEM's e
        for sign in (1.0, -1.0):
            shift = sign * k * own_inputs[:, column]
            if column < 2:
                moved = uv.copy()
                moved[:, column] += shift
                c, d = ground.rays(pose.values, moved)
                offset = np.zeros(n)
            else:
                c, d, offset = base_c, base_d, shift
            centres.append(c), rays.append(d), offsets.append(offset)
            expected.append(points + g_own[:, :, column] * shift[:, None])
    exact = ground.points(np.vstack(centres), np.vstack(rays), np.concatenate(offsets)).reshape(-1, n, 3)
    departure = exact[:, :, :2] - np.array(expected)[:, :, :2]                    # (trials, n, 2)
    out = np.empty(n)
    for i in range(n):
        chol = np.linalg.cholesky(covariances[i, :2, :2])
        scaled = np.linalg.solve(chol, departure[:, i, :].T)                      # in σ of the region
        size = np.sqrt(np.sum(scaled ** 2, axis=0)) / k
        out[i] = np.inf if not np.all(np.isfinite(size)) else float(size.max())
    return out


def _length(xy, closed):
    """Horizontal length of a polyline (a ring when ``closed``) and its gradient (n, 2)."""
    pts = np.vstack([xy, xy[:1]]) if closed else xy
    seg = np.diff(pts, axis=0)
    lengths = np.linalg.norm(seg, axis=1)
    unit = seg / np.where(lengths > 0, lengths, 1.0)[:, None]
    gradient = np.zeros((len(pts), 2))
    gradient[:-1] -= unit
    gradient[1:] += unit
    if closed:
        gradient[0] += gradient[-1]
        gradient = gradient[:-1]
    return float(lengths.sum()), gradient


def _footprint(ground, pose, size):
    """The :class:`Footprint` of the photo's image (W, H): bottom edge, sides and each column's highest ground."""
    width, height = size
    columns = np.linspace(0.0, width, FOOTPRINT_COLUMNS)
    c, d = ground.rays(pose.values, np.column_stack([columns, np.zeros_like(columns)]))
    bottom = ground.points(c, d)
    c, d = ground.rays(pose.values, np.column_stack([columns, np.full_like(columns, height)]))
    top = ground.points(c, d)
    low = np.where(np.isfinite(top[:, 0]), height, 0.0)
    high = np.full_like(columns, height)
    search = np.isfinite(bottom[:, 0]) & ~np.isfinite(top[:, 0])
    for _ in range(HORIZON_BISECTIONS):
        if not search.any():
            break
        mid = 0.5 * (low + high)
        c, d = ground.rays(pose.values, np.column_stack([columns[search], mid[search]]))
        hit = np.isfinite(ground.points(c, d)[:, 0])
        idx = np.flatnonzero(search)
        low[idx[hit]], high[idx[~hit]] = mid[idx[hit]], mid[idx[~hit]]
    seen = np.isfinite(bottom[:, 0])
    if seen.sum() < 2:
        return None
    c, d = ground.rays(pose.values, np.column_stack([columns, low]))
    upper = ground.points(c, d)
    ring = np.vstack([bottom[seen, :2], upper[seen, :2][::-1]])
    area, _ = ring_area(ring)
    if area < 0:
        ring = ring[::-1]
    return Footprint(ring, abs(area), FOOTPRINT_COLUMNS, int((~seen).sum()))


def monoplot(solution, features, *, photo=None, terrain=None, sigma_px=None, sigma_dem_m=None, confidence=0.95,
             footprint=True):
    """Place features drawn on a solved frame photo on the terrain, each vertex with its covariance.

    Parameters
    ----------
    solution : Solution
        An adjusted problem with the frame photo the features were drawn on.
    features : ImageFeatures
        From :func:`adjust.problem.features.read_image_features` (positions in the photo's (u, v)).
    photo : str, optional
        The frame photo's id (needed when the problem has several).
    terrain : Terrain or callable, optional
        The DEM (default: the problem's ``dem``); a :class:`~adjust.problem.dem.Terrain` is taken on the
        problem's plane through :class:`~adjust.problem.dem.PlaneSurface`; any object with ``heights(xy)``,
        ``__call__(xy) → (z, ∇z)`` and ``cell_size_m`` is used as it is (a surface in the plane).
    sigma_px, sigma_dem_m : float, optional
        σ of a drawn vertex [px] (a feature's own ``sigma_px`` first; default the photo's image σ) and of the
        DEM's heights [m] (default :data:`~adjust.problem.dem.DEM_SIGMA_M`).
    confidence : float
        Probability of the stated ellipses.
    footprint : bool
        Also trace the ground the photo shows (needs the image's size: the photo's EXIF or the features file).
    """
    pose = photo_pose(solution, photo)
    problem = solution.problem
    terrain = problem.terrain if terrain is None else terrain
    if terrain is None:
        raise ProblemError(f"{problem.source}: monoplotting needs a DEM: give dem = \"terrain.tif\" in the problem "
                           f"file (or --dem)")
    if hasattr(terrain, "heights") and callable(terrain):
        surface, step, dem_name = terrain, terrain.cell_size_m / MARCH_STEPS_PER_CELL, getattr(terrain, "name", "")
    else:
        surface = PlaneSurface(terrain, problem.georeference)
        step, dem_name = terrain.cell_size_m / MARCH_STEPS_PER_CELL, terrain.path
    sigma_dem = DEM_SIGMA_M if sigma_dem_m is None else float(sigma_dem_m)
    default_sigma = _photo_sigma(solution, pose.photo) if sigma_px is None else float(sigma_px)
    k = confidence_scale(confidence)
    ground = _Ground(pose, surface, step)

    size = image_size(problem, pose.photo, features)
    check_frame(features, size)
    uv = np.vstack([f.uv for f in features.features])
    owner = [(f, j) for f in features.features for j in range(len(f.uv))]
    sigmas = np.array([f.sigma_px if f.sigma_px is not None else default_sigma for f, _ in owner])
    centres, directions = ground.rays(pose.values, uv)
    points = ground.points(centres, directions)
    found = np.isfinite(points[:, 0])
    n = len(uv)
    own_inputs = np.column_stack([sigmas, sigmas, np.full(n, sigma_dem)])
    g_pose = np.full((n, 3, pose.covariance.shape[0]), np.nan)
    g_own = np.full((n, 3, 3), np.nan)
    covariances = np.full((n, 3, 3), np.nan)
    own = np.zeros((n, 3, 3))
    sines = np.full(n, np.nan)
    if found.any():
        _, gradients = surface(points[found, :2])
        covariances[found], g_pose[found], g_own[found], own[found], sines[found] = vertex_covariances(
            pose, points[found], gradients, sigmas[found], sigma_dem)
    departures = np.full(n, np.inf)
    if found.any():
        departures[found] = _first_order(ground, pose, uv[found], points[found], own_inputs[found], g_pose[found],
                                         g_own[found], covariances[found], k)
    ranges = np.linalg.norm(points - centres, axis=1)
    vertices = []
    for i, (feature, j) in enumerate(owner):
        if not found[i]:
            status, note = NO_GROUND, "its ray meets no terrain (sky, or it leaves the DEM)"
        elif departures[i] > FIRST_ORDER_TOLERANCE:
            status = NOT_FIRST_ORDER
            note = ("a ray within its region meets no terrain: its ellipse promises nothing" if not np.isfinite(departures[i])
                    else f"the terrain bends within its region (at its edge the ground point is off the first-order "
                         f"one by {_share(departures[i])} of the region): its ellipse promises nothing")
        else:
            status, note = GROUND, ""
        vertices.append(GroundVertex(feature.id, j, uv[i].copy(), points[i, :2].copy(), float(points[i, 2]),
                                     covariances[i], float(ranges[i]),
                                     float(np.degrees(np.arcsin(min(sines[i], 1.0)))) if found[i] else float("nan"),
                                     status, confidence, note))
    # features: lengths and areas with the joint covariance (the pose shared)
    ground_features, start = [], 0
    result_args = dict(pose_jacobians=g_pose, pose_covariance=pose.covariance, own_covariances=own)
    for feature in features.features:
        rows = tuple(range(start, start + len(feature.uv)))
        start += len(feature.uv)
        ground_features.append(GroundFeature(feature.id, feature.name, feature.geometry, rows))
    measured = []
    for feature in ground_features:
        rows = np.array(feature.vertices)
        if feature.geometry not in ("LineString", "Polygon") or not found[rows].all():
            measured.append(feature)
            continue
        cov = joint_covariance(rows, g_pose, pose.covariance, own)
        closed = feature.geometry == "Polygon"
        length, grad = _length(points[rows, :2], closed)
        values = {"length_m": length, "sigma_length_m": float(np.sqrt(grad.ravel() @ cov @ grad.ravel()))}
        if closed:
            area, agrad = ring_area(points[rows, :2])
            values.update(area_m2=abs(area), sigma_area_m2=float(np.sqrt(agrad.ravel() @ cov @ agrad.ravel())))
        measured.append(GroundFeature(feature.id, feature.name, feature.geometry, feature.vertices, **values))
    trace = _footprint(ground, pose, size) if footprint and size is not None else None
    caveats = list(solution.caveats.get(pose.station, []))
    missing = [f"{v.feature}[{v.index}]" for v in vertices if v.status == NO_GROUND]
    bent = [f"{v.feature}[{v.index}]" for v in vertices if v.status == NOT_FIRST_ORDER]
    if missing:
        caveats.append(f"{_count(len(missing), 'vertex meets', 'vertices meet')} no terrain (sky, or beyond the DEM): "
                       f"{_few(missing)}")
        cut = [f.id for f in measured if any(vertices[i].status == NO_GROUND for i in f.vertices)]
        caveats.append(f"{_count(len(cut), 'feature has', 'features have')} a vertex without ground: {_few(cut)} — "
                       f"no length or area, and in the GIS files only its vertices with ground")
    if bent:
        caveats.append(f"{_count(len(bent), 'vertex has', 'vertices have')} no first-order region (a grazing ray or "
                       f"bending terrain within it): {_few(bent)} — their ellipses promise nothing")
    if size is None:
        caveats.append("the photo's size is unknown (no image_size in the features file, no image named by the "
                       "photo): the vertices are not checked against its frame, and no footprint is traced")
    return Monoplot(problem.title, pose.photo, pose.station, pose.values[0].copy(), float(pose.values[1][0]), confidence, pose.basis, sigma_dem, dem_name,
                    tuple(vertices), tuple(measured), trace, tuple(caveats), problem.source, problem.source_sha256,
                    dict(solution.made_by), georeference=problem.georeference, **result_args)


def image_size(problem, photo, features):
    """(W, H) [px] of the photo the features were drawn on: the features file's ``image_size``, else the photo's
    image (its EXIF); None when neither says."""
    if features.image_size is not None:
        return features.image_size
    record = next(p for p in problem.photos if p.id == photo)
    return None if record.exif is None else (record.exif.info.width, record.exif.info.height)


def _share(fraction):
    return f"{fraction:.0%}".replace("%", " %") if fraction < 1 else f"{fraction:.1f} times the size"


def _count(n, one, many):
    return f"{n} {one if n == 1 else many}"


def _few(names, limit=8):
    return ", ".join(names[:limit]) + (f" and {len(names) - limit} more" if len(names) > limit else "")
