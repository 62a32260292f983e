"""A tilted mountain photo: how far the one-dimensional model is off, and the 3-D model.

Run:  python examples/tilted_photo.py            (prints the comparison)
      python examples/tilted_photo.py --write    (rewrites examples/tilted_mountains.toml)

Synthetic, seeded (SEED): a photographer on a 1500 m col photographs ten summits 3–14 km
away, 900–3100 m high, with the camera pitched up 6° and rolled 2°, a principal distance
of 2000 px and a slight barrel distortion (k₁ = −0.03), on a round Earth with refraction (the model's
EARTH_CURVATURE, 13 m at 14 km).  Image coordinates to 1 px, map
positions to 10 m, heights to 5 m.  The article's one-dimensional model (u only, a vertical
image plane) is solved from the same u; the frame model from u and v with the station's
height, the tilt, the focal length and k₁ free.
"""

import sys
from pathlib import Path

import numpy as np

import adjust
from adjust.models.tilted import EARTH_CURVATURE, TiltedPhoto

SEED = 314159
HERE = Path(__file__).resolve().parent
TARGET = HERE / "tilted_mountains.toml"
TRUTH = {"station": np.array([0.0, 0.0]), "z": 1500.0, "attitude": np.radians([70.0, 6.0, 2.0]),
         "interior": np.array([2000.0, 1500.0, 1000.0]), "k1": -0.03}


def scene():
    """Noisy map and image data of the summits."""
    rng = np.random.default_rng(SEED)
    bearings = np.radians(70.0 + np.linspace(-30, 30, 10) + rng.uniform(-2, 2, 10))
    distance = rng.uniform(3000.0, 14000.0, 10)
    xy = np.column_stack([distance * np.cos(bearings), distance * np.sin(bearings)])
    z = rng.uniform(900.0, 3100.0, 10)
    blocks = [TRUTH["station"], np.array([TRUTH["z"]]), TRUTH["attitude"], TRUTH["interior"], np.array([TRUTH["k1"]])]
    for p, h in zip(xy, z):
        blocks += [p, np.array([h])]
    uv = TiltedPhoto(10, curvature=EARTH_CURVATURE).predict(*blocks).reshape(-1, 2) + rng.normal(size=(10, 2))
    return xy + 10.0 * rng.normal(size=xy.shape), z + 5.0 * rng.normal(size=10), uv


def problem_data(camera):
    """The problem as a mapping: ``camera`` "frame" (u, v, heights) or "projective" (u only)."""
    xy, z, uv = scene()
    landmarks = [{"id": f"S{i + 1}", "xy": [round(float(a), 1), round(float(b), 1)], "sigma": 10.0,
                  **({"z": round(float(h), 1), "sigma_z": 5.0} if camera == "frame" else {})}
                 for i, ((a, b), h) in enumerate(zip(xy, z))]
    photo = {"id": "summits", "station": "col", "camera": camera, "sigma": 1.0,
             "u": {f"S{i + 1}": round(float(u), 1) for i, u in enumerate(uv[:, 0])}}
    if camera == "frame":
        photo["v"] = {f"S{i + 1}": round(float(v), 1) for i, v in enumerate(uv[:, 1])}
        photo["distortion"] = True
    return {"title": f"Ten summits from a col, {camera} model", "landmarks": landmarks, "photos": [photo]}


def render():
    """The TOML text of the frame-model problem."""
    data = problem_data("frame")
    lines = ["# A tilted mountain photo (synthetic; written by examples/tilted_photo.py, seed %d)." % SEED,
             "# Truth: station (0, 0), height 1500 m; heading 70°, pitch 6°, roll 2°; c 2000, u0 1500, v0 1000;",
             "# k1 = -0.03.  v grows upwards.", f'title = "{data["title"]}"', ""]
    for lm in data["landmarks"]:
        lines += ["[[landmarks]]", f'id = "{lm["id"]}"', f"xy = [{lm['xy'][0]}, {lm['xy'][1]}]",
                  f"sigma = {lm['sigma']}", f"z = {lm['z']}", f"sigma_z = {lm['sigma_z']}", ""]
    photo = data["photos"][0]
    lines += ["[[photos]]", f'id = "{photo["id"]}"', f'station = "{photo["station"]}"', 'camera = "frame"',
              "distortion = true", f"sigma = {photo['sigma']}",
              "u = { " + ", ".join(f"{k} = {v}" for k, v in photo["u"].items()) + " }",
              "v = { " + ", ".join(f"{k} = {v}" for k, v in photo["v"].items()) + " }", ""]
    return "\n".join(lines)


def solve_both():
    """(one-dimensional solution, frame solution)."""
    return (adjust.solve(adjust.from_dict(problem_data("projective"))),
            adjust.solve(adjust.from_dict(problem_data("frame"))))


def main(argv=None):
    if argv is None:
        argv = sys.argv[1:]
    if "--write" in argv:
        TARGET.write_text(render())
        print(f"wrote {TARGET}")
        return
    flat, tilted = solve_both()
    for name, solution in (("one-dimensional (u only)", flat), ("frame (u, v, heights)", tilted)):
        st = solution.stations["col"]
        off = np.linalg.norm(st.xy - TRUTH["station"])
        e = st.ellipse
        height = f", z {st.z:.1f} ± {st.sigma_z:.1f} m" if st.z is not None else ""
        print(f"{name:<26} station ({st.xy[0]:8.1f}, {st.xy[1]:8.1f}) m, {off:6.1f} m from the truth; "
              f"1σ ellipse {e['semi_major']:.1f} × {e['semi_minor']:.1f} m{height}; σ̂0 {solution.sigma0_post:.2f}")
    p = tilted.photos["summits"]["parameters"]
    print("frame camera: " + ", ".join(f"{k} {v['value']:.4g} ± {v['sigma']:.2g}" for k, v in p.items()))


if __name__ == "__main__":
    main()
