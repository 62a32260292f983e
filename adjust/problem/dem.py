"""Terrain heights from a digital elevation model: GeoTIFF, SRTM ``.hgt`` (also zipped), any raster GDAL reads.

The file is read with **rasterio** (BSD-3-Clause; its wheels carry GDAL, so no system library is needed),
the optional extra ``pip install 'adjust-engine[dem]'``: GDAL knows every DEM format a user meets (GeoTIFF and
Cloud-Optimised GeoTIFF, SRTM's ``.hgt`` by its SRTMHGT driver, ESRI grids, VRT mosaics) and each file's
georeferencing; our code would know two formats and get the others wrong. A ``.zip`` holding one raster
(SRTM tiles are distributed as ``N49E011.hgt.zip``) is read through GDAL's ``/vsizip/``.

Heights are **bilinear** between the four nearest pixel centres (pixel-is-point registration, as SRTM's
samples are: GDAL's geotransform puts the corner half a pixel outside the first sample), in the DEM's own
CRS (a lon/lat point is transformed with pyproj first). A void (the file's nodata, −32768 for SRTM)
among the four, or a point outside the grid, gives NaN: the caller names the landmark.

Vertical datum: what the file holds — for SRTM, heights above the EGM96 geoid ("above sea level"), the
datum of map and gazetteer heights; :data:`DEM_SIGMA_M` is its σ (SRTM3's 16 m LE90 absolute vertical
accuracy, ÷ 1.645 for a normal error; Farr et al. 2007, *The Shuttle Radar Topography Mission*, Rev.
Geophys. 45, table 2). A summit is under-read by a 3″ DEM (a 90 m pixel averages the needle with its
slopes): give a summit's published height as the landmark's ``z``.
"""

from __future__ import annotations

import zipfile
from dataclasses import dataclass
from io import BytesIO
from pathlib import Path

import numpy as np

from adjust.about import install_hint
from adjust.errors import ProblemError
from adjust.models.tilted import EARTH_RADIUS
from adjust.problem.inputs import regular_file

__all__ = ["Terrain", "PlaneSurface", "read_dem", "read_dem_bytes", "apply_dem", "DEM_SIGMA_M", "MAX_PIXELS", "RASTER_SUFFIXES"]

#: σ [m] of a DEM height: SRTM3's 16 m LE90 as a standard deviation (module docstring).
DEM_SIGMA_M = 16.0 / 1.645
#: Largest DEM read [pixels] (800 MB as heights): nine SRTM1 tiles; a file declaring more is refused before
#: it is read (crop it to the area of the photo).
MAX_PIXELS = 10 ** 8
#: members of a ``.zip`` taken as its raster
RASTER_SUFFIXES = (".hgt", ".tif", ".tiff", ".dem", ".asc", ".img", ".vrt")


@dataclass(frozen=True)
class Terrain:
    """A DEM in memory: heights (rows, cols) [m] with NaN for voids, the affine geotransform, its CRS."""

    path: str
    heights: np.ndarray
    transform: tuple          # (a, b, c, d, e, f): x = a·col + b·row + c, y = d·col + e·row + f (pixel corners)
    crs: str
    driver: str

    @property
    def shape(self):
        return self.heights.shape

    def pixel(self, x, y):
        """(column, row) of points (x, y) in the DEM's CRS, as fractional indices of the pixel *centres*."""
        a, b, c, d, e, f = self.transform
        det = a * e - b * d
        dx, dy = np.asarray(x, dtype=float) - c, np.asarray(y, dtype=float) - f
        col = (e * dx - b * dy) / det
        row = (-d * dx + a * dy) / det
        return col - 0.5, row - 0.5

    def _cells(self, x, y):
        """The bilinear cell of each point: (inside (n,), first row r₀, first column c₀, fractions t_r, t_c,
        the four corner heights z₀₀ z₀₁ z₁₀ z₁₁), points on the last row or column in the cell before."""
        col, row = self.pixel(x, y)
        col, row = np.atleast_1d(col), np.atleast_1d(row)
        rows, cols = self.heights.shape
        inside = (col >= 0) & (row >= 0) & (col <= cols - 1) & (row <= rows - 1)
        c0 = np.clip(np.floor(col).astype(int), 0, cols - 2)
        r0 = np.clip(np.floor(row).astype(int), 0, rows - 2)
        z = self.heights
        return inside, col - c0, row - r0, (z[r0, c0], z[r0, c0 + 1], z[r0 + 1, c0], z[r0 + 1, c0 + 1])

    def sample(self, x, y):
        """Bilinear heights [m] at points (x, y) in the DEM's CRS; NaN outside the grid or next to a void."""
        inside, tc, tr, corners = self._cells(x, y)
        weights = ((1 - tr) * (1 - tc), (1 - tr) * tc, tr * (1 - tc), tr * tc)
        # a corner of weight 0 (the point on a grid line) does not count, even a void
        total = sum(np.where(w == 0, 0.0, w * z) for w, z in zip(weights, corners))
        return np.where(inside, total, np.nan)

    def sample_with_gradient(self, x, y):
        """(heights, ∂z/∂x, ∂z/∂y) at points (x, y) in the DEM's CRS: the bilinear surface and its gradient in
        the cell each point falls in (per unit of the CRS; NaN where :meth:`sample` is NaN)."""
        value = self.sample(x, y)
        _, tc, tr, (z00, z01, z10, z11) = self._cells(x, y)
        dz_dcol = (1 - tr) * (z01 - z00) + tr * (z11 - z10)
        dz_drow = (1 - tc) * (z10 - z00) + tc * (z11 - z01)
        a, b, c, d, e, f = self.transform
        det = a * e - b * d
        bad = ~np.isfinite(value)
        # col = (e·Δx − b·Δy)/det, row = (−d·Δx + a·Δy)/det
        dz_dx = np.where(bad, np.nan, dz_dcol * e / det - dz_drow * d / det)
        dz_dy = np.where(bad, np.nan, -dz_dcol * b / det + dz_drow * a / det)
        return value, dz_dx, dz_dy

    @property
    def cell_size_m(self):
        """The smaller side of a pixel [m]: the transform's in a projected CRS (metres), on a geographic one
        the arc of its degrees at the grid's centre on a sphere of the Earth's mean radius."""
        a, b, c, d, e, f = self.transform
        across, down = np.hypot(a, d), np.hypot(b, e)
        if self.crs not in ("EPSG:4326", "OGC:CRS84"):
            return float(min(across, down))
        rows, cols = self.heights.shape
        latitude = np.radians(d * cols / 2 + e * rows / 2 + f)
        metres = np.radians(1.0) * EARTH_RADIUS
        return float(min(across * metres * np.cos(latitude), down * metres))

    def heights_at(self, lonlat):
        """Bilinear heights [m] at WGS 84 points (n, 2) [lon, lat]; NaN outside the DEM or at a void."""
        lonlat = np.atleast_2d(np.asarray(lonlat, dtype=float))
        if self.crs in ("EPSG:4326", "OGC:CRS84"):
            return self.sample(lonlat[:, 0], lonlat[:, 1])
        from adjust.problem.crs import transformer
        x, y = transformer("EPSG:4326", self.crs).transform(lonlat[:, 0], lonlat[:, 1])
        return self.sample(x, y)


class PlaneSurface:
    """The terrain as a function of a problem's plane coordinates: ``surface(xy (n, 2))`` → (z (n,), ∇z (n, 2)).

    A plane point goes to lon/lat (the :class:`~adjust.problem.crs.Georeference`) and on to the DEM's CRS;
    the gradient is the bilinear cell's (:meth:`Terrain.sample_with_gradient`) times ∂(DEM CRS)/∂(plane),
    the projection's Jacobian by central differences (smooth: its error is far below the DEM's).
    """

    def __init__(self, terrain, georeference):
        self.terrain, self.georeference = terrain, georeference
        if terrain.crs in ("EPSG:4326", "OGC:CRS84"):
            self._to_dem = georeference.lonlat
        else:
            from adjust.problem.crs import transformer
            to_dem = transformer("EPSG:4326", terrain.crs)

            def plane_to_dem(xy):
                lonlat = georeference.lonlat(xy)
                return np.column_stack(to_dem.transform(lonlat[:, 0], lonlat[:, 1]))
            self._to_dem = plane_to_dem

    def heights(self, xy):
        """The terrain's heights [m] at plane points (n, 2), without the gradient; NaN off the DEM."""
        at = self._to_dem(np.atleast_2d(np.asarray(xy, dtype=float)))
        return self.terrain.sample(at[:, 0], at[:, 1])

    def __call__(self, xy):
        xy = np.atleast_2d(np.asarray(xy, dtype=float))
        at = self._to_dem(xy)
        z, dx, dy = self.terrain.sample_with_gradient(at[:, 0], at[:, 1])
        jacobians = self.georeference.jacobians_from_plane(xy, transform=self._to_dem)   # ∂(DEM)/∂(plane)
        return z, np.einsum("ni,nij->nj", np.column_stack([dx, dy]), jacobians)


def _zip_member(source, name):
    """The one raster member of a zipped DEM (a path or a file object); ProblemError naming ``name`` otherwise."""
    try:
        with zipfile.ZipFile(source) as archive:
            members = [n for n in archive.namelist() if n.lower().endswith(RASTER_SUFFIXES)]
    except zipfile.BadZipFile:
        raise ProblemError(f"{name}: not a zip archive") from None
    if len(members) != 1:
        raise ProblemError(f"{name}: a zipped DEM must hold exactly one raster ({', '.join(RASTER_SUFFIXES)}); "
                           f"found {len(members)}")
    return members[0]


def _gdal_path(path):
    """The path GDAL opens: a ``.zip``'s one raster member through ``/vsizip/``."""
    if path.suffix.lower() != ".zip":
        return str(path)
    return f"/vsizip/{path.resolve()}/{_zip_member(path, path)}"


def read_dem(path):
    """The :class:`Terrain` of a DEM file; ProblemError naming the file when it cannot be read."""
    path = regular_file(path, "DEM file (GeoTIFF, .hgt, a zipped one)")
    rasterio = _rasterio(path)
    return _terrain(lambda: rasterio.open(_gdal_path(path)), path, rasterio)


def read_dem_bytes(data, name):
    """The :class:`Terrain` of a DEM file's bytes (``adjust serve``: a DEM the page's user chose), ``name`` its
    file name — which tells GDAL the format, and an SRTM ``.hgt`` its place (``N49E011.hgt``); a ``.zip``
    holds one raster, as for :func:`read_dem`."""
    rasterio = _rasterio(name)
    from rasterio.io import MemoryFile, ZipMemoryFile
    if str(name).lower().endswith(".zip"):
        member = _zip_member(BytesIO(data), name)
        memory = ZipMemoryFile(data)
        return _terrain(lambda: memory.open(member), name, rasterio, memory)
    memory = MemoryFile(data, filename=Path(str(name)).name)
    return _terrain(memory.open, name, rasterio, memory)


def _rasterio(path):
    try:
        import rasterio
    except ImportError:
        raise ProblemError(f"{path}: reading a DEM needs rasterio: {install_hint('dem')}") from None
    return rasterio


def _terrain(opened, path, rasterio, memory=None):
    """The :class:`Terrain` of the dataset ``opened()`` gives (closed after), ``memory`` a MemoryFile to close."""
    try:
        with opened() as dataset:
            if dataset.crs is None:
                raise ProblemError(f"{path}: the DEM has no coordinate reference system")
            if dataset.width * dataset.height > MAX_PIXELS:
                raise ProblemError(f"{path}: {dataset.width} × {dataset.height} pixels is more than a DEM read here "
                                   f"may have ({MAX_PIXELS:.0e}): crop it to the area of the photo")
            band = dataset.read(1, masked=True).astype(float)
            heights = np.where(np.ma.getmaskarray(band), np.nan, np.ma.getdata(band))
            t = dataset.transform
            crs = dataset.crs.to_string()
            driver = dataset.driver
    except rasterio.errors.RasterioError as exc:
        raise ProblemError(f"{path}: cannot read the DEM ({exc})") from None
    finally:
        if memory is not None:
            memory.close()
    heights.flags.writeable = False
    return Terrain(str(path), heights, (t.a, t.b, t.c, t.d, t.e, t.f), crs, driver)


def apply_dem(rd, data, georeference, base):
    """A problem mapping's ``dem = "terrain.tif"``: each landmark without ``z`` takes its DEM height.

    The landmark's ``sigma_z`` is :data:`DEM_SIGMA_M` unless it gives one; a landmark outside the DEM or
    at a void keeps no height (a frame photo then names it).  The problem must be geographic (``lonlat``
    or ``crs``): the DEM is georeferenced, the plane is not.  Returns ``(data without dem, Terrain or None,
    the ids of the landmarks that took a DEM height)``.
    """
    if "dem" not in data:
        return data, None, ()
    name = rd.text(data["dem"], "dem")
    if base is None:
        rd.fail("dem", "a problem read here may not name a file: give the landmarks' heights as z")
    if georeference is None:
        rd.fail("dem", "a DEM needs a geographic problem (landmarks in lonlat or latlon, or a crs): a plane's x, y "
                       "cannot be placed on it")
    try:
        terrain = read_dem(Path(base) / name)
    except ProblemError as exc:              # the file's own message, under the problem file and the field
        rd.fail("dem", str(exc))
    out = {k: v for k, v in data.items() if k != "dem"}
    entries = out.get("landmarks")
    filled = []
    if not isinstance(entries, list):
        return out, terrain, ()
    wanted = [i for i, e in enumerate(entries) if isinstance(e, dict) and "z" not in e and "xy" in e]
    if wanted:
        xy = np.array([[rd.number(v, f"landmarks[{i}].xy[{j}]") for j, v in enumerate(entries[i]["xy"][:2])]
                       for i in wanted])
        heights = terrain.heights_at(georeference.lonlat(xy))
        entries = list(entries)
        for i, z in zip(wanted, heights):
            if np.isfinite(z):
                entries[i] = {**entries[i], "z": float(z), "sigma_z": entries[i].get("sigma_z", DEM_SIGMA_M)}
                filled.append(entries[i].get("id"))
        out["landmarks"] = entries
    return out, terrain, tuple(filled)
