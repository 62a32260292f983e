"""A synthetic valley for monoplotting with known truth: a DEM, a frame photo of ten landmarks, a road drawn on it.

Run:  python examples/make_monoplot.py     (rewrites examples/monoplot/: terrain.tif, valley.toml, road.geojson,
                                            truth.json, valley_lonlat.toml; needs the dem extra, rasterio)

Synthetic, seeded (SEED): a valley in EPSG:25832 (a tilted plain, a ridge and a hill, 25 m cells), photographed
from a castle's tower 20 m above a hill 160 m over the valley, looking north-east and 9° down, by a calibrated camera (c = 3000 px,
4000 × 3000 px, the principal point at the centre); ten landmarks (church towers and crossroads) 700–4,300 m
away, their map positions to 1 m, heights to 0.5 m, their image points to 1 px.  A road of 25 vertices
700–3,300 m away, a field (a polygon) and a chapel (a point) lie on the terrain; their true image points
with 1 px of noise are the file drawn on the photo.  The truth (pose, ground points, clicks) is in
truth.json: tests/location/test_monoplot_solution.py checks the monoplot against it.
"""

import json
import sys
from pathlib import Path

import numpy as np

SEED = 20261227
HERE = Path(__file__).resolve().parent / "monoplot"
CRS = "EPSG:25832"
ORIGIN = np.array([640000.0, 5470000.0])         # the camera's foot, E/N
CELL = 25.0
EXTENT = (-1500.0, 6500.0)                        # local metres of the grid's edges, both axes
WIDTH, HEIGHT, FOCAL = 4000, 3000, 3000.0
TOWER = 30.0
ATTITUDE_DEG = (45.0, -9.0, 0.8)                  # heading (ccw from east), pitch, roll
SIGMA_MAP, SIGMA_Z, SIGMA_PX = 1.0, 0.5, 1.0


def terrain_height(x, y):
    """The valley [m] at local coordinates (x, y) [m] from the camera's foot."""
    castle = 160.0 * np.exp(-(x ** 2 + y ** 2) / (2 * 300.0 ** 2))
    ridge = 70.0 * np.exp(-((x - y - 1800.0) / 500.0) ** 2 / 2)
    hill = 120.0 * np.exp(-((x - 4200.0) ** 2 + (y - 1500.0) ** 2) / (2 * 600.0 ** 2))
    return 300.0 + 0.01 * x - 0.006 * y + castle + ridge + hill + 5.0 * np.sin(x / 310.0) * np.cos(y / 270.0)


def grid():
    """The DEM's heights (rows from the north edge) and its GDAL geotransform in CRS."""
    centres = np.arange(EXTENT[0] + CELL / 2, EXTENT[1], CELL)
    x, y = np.meshgrid(centres, centres[::-1])
    heights = terrain_height(x, y).astype(np.float32)
    transform = (CELL, 0.0, ORIGIN[0] + EXTENT[0], 0.0, -CELL, ORIGIN[1] + EXTENT[1])
    return heights, transform


def landmarks_and_features(rng, terrain):
    """True E/N of the landmarks, their heights above the DEM, and the road, field and chapel vertices."""
    bearings = np.radians(45.0 + np.linspace(-28, 28, 10) + rng.uniform(-2, 2, 10))
    distance = rng.uniform(700.0, 4300.0, 10)
    local = np.column_stack([distance * np.cos(bearings), distance * np.sin(bearings)])
    above = np.where(np.arange(10) % 2 == 0, rng.uniform(25.0, 60.0, 10), 0.0)   # towers and crossroads
    t = np.linspace(0.0, 1.0, 25)
    road = np.column_stack([500.0 + 1900.0 * t + 150.0 * np.sin(5 * t), 700.0 + 1500.0 * t ** 1.3])
    field = np.array([[1300.0, 1800.0], [1650.0, 1750.0], [1700.0, 2100.0], [1350.0, 2150.0]])
    chapel = np.array([[2100.0, 1500.0]])
    return local, above, {"road": road, "field": field, "chapel": chapel}


def build():
    """The files' contents: terrain (heights, transform), the problem text, the drawn features, the truth."""
    import adjust
    from adjust.models.monoplot import first_hits, ray_directions, ray_points
    from adjust.models.rotation import attitude_rotation
    from adjust.models.tilted import EARTH_CURVATURE, TiltedPhoto
    from adjust.problem.dem import PlaneSurface, Terrain

    rng = np.random.default_rng(SEED)
    heights, transform = grid()
    terrain = Terrain("terrain.tif", heights.astype(float), transform, CRS, "GTiff")
    local, above, shapes = landmarks_and_features(rng, terrain)
    truth_en = ORIGIN + local
    ground = terrain.sample(truth_en[:, 0], truth_en[:, 1])
    z = ground + above
    station_en = ORIGIN.copy()
    station_z = float(terrain.sample(*station_en)[0]) + TOWER
    map_en = truth_en + SIGMA_MAP * rng.normal(size=truth_en.shape)
    map_z = z + SIGMA_Z * rng.normal(size=z.shape)
    ids = [f"L{i + 1}" for i in range(10)]
    data = {"title": "A synthetic valley for monoplotting (examples/make_monoplot.py)", "crs": CRS,
            "dem": "terrain.tif",
            "landmarks": [{"id": k, "xy": [round(float(a), 3), round(float(b), 3)], "sigma": SIGMA_MAP,
                           "z": round(float(h), 3), "sigma_z": SIGMA_Z} for k, (a, b), h in zip(ids, map_en, map_z)],
            "stations": [{"id": "tower"}],
            "photos": [{"id": "view", "station": "tower", "camera": "frame", "focal": FOCAL,
                        "u0": WIDTH / 2, "v0": HEIGHT / 2, "sigma": SIGMA_PX,
                        "u": {k: 0.0 for k in ids}, "v": {k: 0.0 for k in ids}}]}
    georeference = adjust.from_dict(
        {k: v for k, v in data.items() if k != "dem"}, files=False).georeference
    plane = georeference.to_plane
    rotation = attitude_rotation("heading-pitch-roll", np.radians(ATTITUDE_DEG))
    station_plane = plane(station_en)[0]
    pose = [station_plane, np.array([station_z]), np.zeros(3), np.array([FOCAL, WIDTH / 2, HEIGHT / 2]),
            np.zeros(1)]

    def project(en, heights_):
        points = plane(en)
        model = TiltedPhoto(len(points), reference=rotation, curvature=EARTH_CURVATURE)
        blocks = list(pose)
        for p, h in zip(points, heights_):
            blocks += [p, np.array([h])]
        return model.predict(*blocks).reshape(-1, 2)

    surface = PlaneSurface(terrain, georeference)
    model = TiltedPhoto(1, reference=rotation, curvature=EARTH_CURVATURE)

    def first_ground(clicks):
        """Where the true camera's rays through ``clicks`` meet the terrain first (a hidden vertex is elsewhere)."""
        d = ray_directions(model, pose[2], pose[3], pose[4], clicks)
        c = np.tile(np.r_[pose[0], pose[1]], (len(d), 1))
        lam = first_hits(c, d, surface.heights, step=CELL / 4, max_range=20000.0, curvature=EARTH_CURVATURE)
        return ray_points(c, d, lam, EARTH_CURVATURE)

    uv = project(truth_en, z) + SIGMA_PX * rng.normal(size=(10, 2))
    photo = data["photos"][0]
    photo["u"] = {k: round(float(a), 2) for k, a in zip(ids, uv[:, 0])}
    photo["v"] = {k: round(float(b), 2) for k, b in zip(ids, uv[:, 1])}
    features, truth_features = [], {}
    for name, vertices in shapes.items():
        en = ORIGIN + vertices
        zg = terrain.sample(en[:, 0], en[:, 1])
        clicks = project(en, zg)
        seen = first_ground(clicks)
        hidden = np.linalg.norm(seen[:, :2] - plane(en), axis=1) > 0.01
        if hidden.any():
            raise SystemExit(f"{name}: vertices {np.flatnonzero(hidden).tolist()} are hidden from the camera")
        drawn = clicks + SIGMA_PX * rng.normal(size=clicks.shape)
        positions = [[round(float(a), 2), round(float(b), 2)] for a, b in drawn]
        geometry = ({"type": "Point", "coordinates": positions[0]} if name == "chapel" else
                    {"type": "Polygon", "coordinates": [positions + positions[:1]]} if name == "field" else
                    {"type": "LineString", "coordinates": positions})
        features.append({"type": "Feature", "properties": {"id": name, "name": name}, "geometry": geometry})
        truth_features[name] = {"en": en.tolist(), "z": zg.tolist(), "clicks": clicks.tolist()}
    truth = {"seed": SEED, "crs": CRS, "station_en": station_en.tolist(), "station_z": station_z,
             "attitude_deg": list(ATTITUDE_DEG), "interior": [FOCAL, WIDTH / 2, HEIGHT / 2],
             "sigma_px": SIGMA_PX, "features": truth_features,
             "landmarks": {k: {"en": e.tolist(), "z": float(h)} for k, e, h in zip(ids, truth_en, z)}}
    drawn = {"type": "FeatureCollection", "image_size": [WIDTH, HEIGHT], "features": features}
    return heights, transform, render(data), drawn, truth


def render(data):
    """The problem's TOML text, with a header."""
    import tomli_w
    header = ("# A synthetic valley for monoplotting, written by examples/make_monoplot.py (seed "
              f"{SEED}): ten landmarks of a\n# calibrated frame photo from a tower, heights to 0.5 m, map "
              "positions to 1 m, image points to 1 px.\n# The DEM terrain.tif is the true terrain; truth.json "
              "holds the true pose and ground points.\n\n")
    return header + tomli_w.dumps(data)


def lonlat_twin(text):
    """valley.toml with its landmarks in WGS 84 lon/lat and no crs or dem (the page's problem: it takes the DEM
    from its DEM… button; the same photo, the same σ)."""
    import tomllib

    import tomli_w
    from pyproj import Transformer
    data = tomllib.loads(text)
    to_wgs84 = Transformer.from_crs(CRS, "EPSG:4326", always_xy=True)
    for landmark in data["landmarks"]:
        lon, lat = to_wgs84.transform(*landmark.pop("xy"))
        landmark["lonlat"] = [round(lon, 9), round(lat, 9)]
    data = {k: v for k, v in data.items() if k not in ("crs", "dem")}
    data["title"] = "A synthetic valley for monoplotting, in lon/lat (examples/make_monoplot.py)"
    return ("# valley.toml with its landmarks in WGS 84 lon/lat (pyproj from EPSG:25832) and no dem: for the page,\n"
            "# which takes the DEM (terrain.tif) from its DEM… button.  Written by examples/make_monoplot.py.\n\n"
            + tomli_w.dumps(data))


def write():
    import rasterio
    from rasterio.transform import Affine

    heights, transform, text, drawn, truth = build()
    HERE.mkdir(exist_ok=True)
    a, b, c, d, e, f = transform
    with rasterio.open(HERE / "terrain.tif", "w", driver="GTiff", width=heights.shape[1], height=heights.shape[0],
                       count=1, dtype="float32", crs=CRS, transform=Affine(a, b, c, d, e, f), compress="deflate",
                       predictor=3) as out:
        out.write(heights, 1)
    (HERE / "valley.toml").write_text(text)
    (HERE / "valley_lonlat.toml").write_text(lonlat_twin(text))
    (HERE / "road.geojson").write_text(json.dumps(drawn, indent=1) + "\n")
    (HERE / "truth.json").write_text(json.dumps(truth, indent=1) + "\n")


if __name__ == "__main__":
    write()
    sys.exit(0)
