"""Real photos with known camera positions: does the stated 95 % region hold the truth?

Run:  python benchmarks/real_photos.py [--measure] [--json OUT]

Every case of ``examples/real_photos`` (the nine photos of the project SylvainRoy/photographer, their
landmarks read off a web map) is solved as a user would give it — the landmarks' [lat, lon], the
photo's u (``exif = …`` naming the photo where it is shipped), a projective camera — and, tenth, the
real Nürnberg photo calibrated through its EXIF (``examples/nurnberg``), and beyond the ten the Frankfurt
and Osterhofen phone photos calibrated through their EXIF the same way. Each configuration is one
choice of σ: ``defaults`` (σ left out: :mod:`adjust.problem.defaults`), ``leave-one-out`` (the same, the
image angle measured on the other eight photos only: the default checked on a photo it was not fitted
on), ``how-to`` (the advice the how-to gave before: 2 px, 5 m in a city, 20 m for summits), ``frame``
(the six mountain photos as a frame camera: u, v and the landmarks' heights, σ left out) and ``level check``
(the mountain photos whose landmarks all have heights, u alone as ``defaults``, with those heights and the
camera's true height plus 1.6 m as a DEM under it would give it: whether the level caveat fires). Per case:
the error (geodesic, m), the stated region (semi-axes, which basis), the truth's M² = δᵀΣ⁻¹δ against the region's k², whether it
holds the truth, σ̂0, r, the caveats that fired, and the peer's error beside it.

``--measure`` prints the measurement behind the default image σ: at each case's stated camera
position the 1-D camera (κ, c, u0) is fitted to the landmarks' directions (``fit_camera``) and the rms
of the angular residuals taken on n − 3 degrees of freedom; the default is their median, rounded up
to a whole arcminute. It also gives each leave-one-out median (the default had that case not been
measured) and the principal points' offsets from the image centre.
"""

from __future__ import annotations

import argparse
import json
import math
import sys
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
DATA = ROOT / "examples" / "real_photos"
NURNBERG = ROOT / "examples" / "nurnberg"

#: cases in a city (the how-to's 5 m); the others are summits (20 m)
CITY = ("nurnberg", "frankfurt")


def _heights():
    """``{case: {(lat, lon): height or None}}``: the recommended height of each landmark (real_photos_heights.json)."""
    cases = json.loads((DATA / "real_photos_heights.json").read_text())["cases"]
    return {name: {tuple(lm["latlng"]): (lm["recommended"] or {}).get("height_m") for lm in case["landmarks"]}
            for name, case in cases.items()}


def load_cases():
    """``{case: {"latlng", "col", "row", "z", "truth", "photo" (path or None), "peer_error_m"}}`` from the data folder
    (``z``: each landmark's recommended height, None where there is none)."""
    peer = json.loads((DATA / "real_photos.json").read_text())["peer_error_m"]
    heights = _heights()
    out = {}
    for path in sorted((DATA / "cases").glob("*.json")):
        case = json.loads(path.read_text())
        name = path.stem
        photo = NURNBERG / "nurnberg.jpg" if name == "nurnberg" else DATA / "photos" / f"{name}.jpg"
        projections = np.array(case["projections"], dtype=float)
        out[name] = {"latlng": [list(map(float, ll)) for ll in case["latlngs"]], "col": projections[:, 0],
                     "row": projections[:, 1], "truth": [float(v) for v in case["photographer_latlng"]],
                     "z": [heights[name].get(tuple(ll)) for ll in case["latlngs"]],
                     "photo": photo if photo.exists() else None, "peer_error_m": peer[name]}
    return out


def problem_of(name, case, configuration, held_out_arcmin=None):
    """The problem mapping a user would write for a case (``configuration``: "defaults", "how-to", or
    "leave-one-out": the default angle replaced by ``held_out_arcmin``, measured without this case)."""
    sigma_map = 5.0 if name in CITY else 20.0
    landmarks = [{"id": f"L{i + 1}", "latlon": ll} for i, ll in enumerate(case["latlng"])]
    photo = {"id": "photo", "station": "camera", "camera": "projective",
             "u": {f"L{i + 1}": float(u) for i, u in enumerate(case["col"])}}
    if configuration == "how-to":
        photo["sigma"] = 2.0
        for lm in landmarks:
            lm["sigma"] = sigma_map
    if configuration == "leave-one-out":        # as the default does it, with the angle of the other cases
        import adjust
        from adjust.problem.defaults import provisional_principal_distance
        plane = adjust.from_dict({"landmarks": landmarks, "photos": [photo]})
        points = [plane.landmarks[k].xy for k in photo["u"]]
        c = provisional_principal_distance(points, list(photo["u"].values()))
        photo["sigma"] = c * math.radians(held_out_arcmin / 60)
    if configuration == "frame":      # u, v and the landmarks that have a height (v up: the photo's height − row)
        from PIL import Image
        height = Image.open(case["photo"]).size[1]
        keep = [i for i, z in enumerate(case["z"]) if z is not None]
        landmarks = [{**landmarks[i], "z": case["z"][i]} for i in keep]
        photo.update(camera="frame", u={f"L{i + 1}": float(case["col"][i]) for i in keep},
                     v={f"L{i + 1}": float(height - case["row"][i]) for i in keep})
    stations = []
    if configuration == "level check":  # u alone, the heights, the camera's height as a DEM under it would give it
        from adjust.location.caveats import EYE_HEIGHT_M
        heights = json.loads((DATA / "real_photos_heights.json").read_text())["cases"]
        landmarks = [{**lm, "z": z} for lm, z in zip(landmarks, case["z"])]
        stations = [{"id": "camera", "z": heights[name]["camera"]["recommended"]["height_m"] + EYE_HEIGHT_M}]
    if case["photo"] is not None:
        photo["exif"] = case["photo"].name
    return ({"title": f"{name} ({configuration})", "landmarks": landmarks, "photos": [photo],
             **({"stations": stations} if stations else {})}, case["photo"])


#: the cases the frame configuration takes: a shipped photo (its height for v) and summits with heights (the
#: city cases' heights are the ground under towers whose tops were clicked: v would not fit them)
FRAME_CASES = ("aiguillemidi1", "aiguillemidi2", "aiguillemidi3", "brevent2", "brevent3", "planpraz")


def nurnberg_exif():
    """The Nürnberg photo calibrated through its EXIF, σ left out (the example file without its σ)."""
    import tomllib
    data = tomllib.loads((NURNBERG / "nurnberg.toml").read_text())
    for lm in data["landmarks"]:
        lm.pop("sigma", None)
    data["photos"][0].pop("sigma", None)
    data["title"] = "nurnberg through its EXIF (defaults)"
    return data, NURNBERG / "nurnberg.jpg"


def evaluate(solution, truth_latlng):
    """The row of one solution against the true camera position [lat, lon]."""
    from pyproj import Geod

    from adjust.location import caveats as rules

    station = next(iter(solution.stations.values()))
    answer = solution.answer.stations[0]
    lon, lat = answer.lonlat
    error = Geod(ellps="WGS84").inv(lon, lat, truth_latlng[1], truth_latlng[0])[2]
    truth = solution.problem.georeference.from_wgs84([[truth_latlng[1], truth_latlng[0]]])[0]
    delta = truth - station.xy
    m2 = float(delta @ np.linalg.solve(station.covariance, delta))
    k, basis = station.region_scale
    photo = solution.problem.photos[0]
    fired = {"global test": rules.global_test_caveat(solution), "redundancy": rules.redundancy_caveat(solution),
             "camera": rules.camera_caveats(solution, photo), "EXIF": rules.exif_caveats(solution, photo),
             "level": rules.level_caveat(solution, photo), "ground": rules.ground_caveat(solution, station.id)}
    return {"error_m": error, "semi_major_m": answer.ellipse["semi_major_m"],
            "semi_minor_m": answer.ellipse["semi_minor_m"], "basis": basis, "m2": m2, "k2": k * k,
            "holds": m2 <= k * k, "sigma0_post": solution.sigma0_post, "redundancy": solution.redundancy,
            "caveats": [name for name, text in fired.items() if text], "caveat_text": solution.caveats[station.id]}


def solve_case(data, photo):
    import adjust
    base = photo.parent if photo is not None else None
    return adjust.solve(adjust.from_dict(data, source=data["title"], base=base))


def run(configurations=("defaults", "leave-one-out", "how-to", "frame", "level check")):
    """``[(configuration, case, row)]`` for every case and configuration, and the Nürnberg EXIF solution."""
    cases = load_cases()
    rows = []
    scatter = ({name: math.degrees(angular_scatter(case)[0]) * 60 for name, case in cases.items()}
               if "leave-one-out" in configurations else {})
    for configuration in configurations:
        for name, case in cases.items():
            if configuration == "frame" and name not in FRAME_CASES:
                continue
            if configuration == "level check" and (name not in FRAME_CASES or None in case["z"]):
                continue
            held_out = math.ceil(np.median([v for k, v in scatter.items() if k != name])) if scatter else None
            data, photo = problem_of(name, case, configuration, held_out)
            try:
                row = evaluate(solve_case(data, photo), case["truth"])
            except Exception as exc:           # a case that cannot be solved is a row too
                row = {"failed": f"{type(exc).__name__}: {exc}"}
            rows.append((configuration, name, {**row, "peer_error_m": case["peer_error_m"]}))
    data, photo = nurnberg_exif()
    rows.append(("defaults, EXIF", "nurnberg", {**evaluate(solve_case(data, photo), cases["nurnberg"]["truth"]),
                                                 "peer_error_m": cases["nurnberg"]["peer_error_m"]}))
    # beyond the ten: the other phone photos with an EXIF focal length, calibrated through it the same way
    for name in ("frankfurt", "osterhofen"):
        data, photo = problem_of(name, cases[name], "defaults")
        data["photos"][0]["camera"] = "calibrated"
        rows.append(("defaults, EXIF", name, {**evaluate(solve_case(data, photo), cases[name]["truth"]),
                                               "peer_error_m": cases[name]["peer_error_m"]}))
    return rows


def table(rows):
    lines = ["| configuration | case | r | error [m] | peer [m] | 95 % region [m] | basis | M² / k² | holds | σ̂0 | caveats |",
             "|---|---|---|---|---|---|---|---|---|---|---|"]
    for configuration, name, row in rows:
        if "failed" in row:
            failed = row["failed"] if len(row["failed"]) <= 90 else row["failed"][:90] + " …"
            lines.append(f"| {configuration} | {name} | | failed (exit 3): {failed} | {row['peer_error_m']} | | | | | | |")
            continue
        s0 = "—" if row["sigma0_post"] is None else f"{row['sigma0_post']:.2f}"
        lines.append(f"| {configuration} | {name} | {row['redundancy']} | {row['error_m']:.0f} | {row['peer_error_m']} | "
                     f"{row['semi_major_m']:.0f} × {row['semi_minor_m']:.0f} | {row['basis']} | "
                     f"{row['m2']:.1f} / {row['k2']:.1f} | {'yes' if row['holds'] else '**no**'} | {s0} | "
                     f"{', '.join(row['caveats']) or '—'} |")
    lines.append("")
    for configuration in dict.fromkeys(c for c, _, _ in rows):
        chosen = [r for c, _, r in rows if c == configuration and "failed" not in r]
        if not chosen:
            continue
        errors = np.array([r["error_m"] for r in chosen])
        peers = np.array([r["peer_error_m"] for r in chosen])
        held = sum(r["holds"] for r in chosen)
        unexplained = [r for r in chosen if not r["holds"] and not r["caveats"]]
        lines.append(f"- **{configuration}**: {len(chosen)} solutions, mean error {errors.mean():.0f} m "
                     f"(peer {peers.mean():.0f} m), median {np.median(errors):.0f} m; the region holds the truth in "
                     f"{held} of {len(chosen)}; misses without a caveat: {len(unexplained)}")
    fired = {}
    for configuration, _, row in rows:
        for name in row.get("caveats", []):
            fired.setdefault(configuration, {}).setdefault(name, 0)
            fired[configuration][name] += 1
    for configuration, counts in fired.items():
        lines.append(f"- caveats fired ({configuration}): " + ", ".join(f"{k} {v}" for k, v in counts.items()))
    return "\n".join(lines)


def angular_scatter(case):
    """(rms angular residual [rad] at the true station on n − 3 dof, c, u0) of the 1-D camera fitted there."""
    from adjust.models import fit_camera
    from adjust.problem.crs import WGS84, Georeference

    lonlat = np.array([[ll[1], ll[0]] for ll in case["latlng"]])
    georeference = Georeference.centred(WGS84, lonlat)
    points = georeference.from_wgs84(lonlat)
    station = georeference.from_wgs84([[case["truth"][1], case["truth"][0]]])[0]
    kappa, c, u0 = fit_camera(station, points, case["col"])
    d = points - station
    theta = np.arctan2(d[:, 1], d[:, 0])
    predicted = np.arctan((case["col"] - u0) / c)        # κ − θ of each ray, from the image
    residual = (predicted - (kappa - theta) + np.pi) % (2 * np.pi) - np.pi
    return float(np.sqrt(np.sum(residual ** 2) / (len(theta) - 3))), c, u0


def measure():
    from PIL import Image

    cases = load_cases()
    scatter = {}
    print("case            n   rms [arcmin]   c [px]   u0 − W/2 [% of W]")
    for name, case in cases.items():
        rms, c, u0 = angular_scatter(case)
        scatter[name] = math.degrees(rms) * 60
        width = Image.open(case["photo"]).size[0] if case["photo"] is not None else None
        offset = f"{100 * (u0 - width / 2) / width:+.1f}" if width else "—"
        print(f"{name:14s} {len(case['col']):2d}   {scatter[name]:12.1f}   {c:6.0f}   {offset}")
    values = np.array(list(scatter.values()))
    print(f"median {np.median(values):.2f}′ → default {math.ceil(np.median(values)):d}′ (rounded up)")
    for name in scatter:
        others = np.array([v for k, v in scatter.items() if k != name])
        print(f"  without {name:14s} median {np.median(others):5.2f}′")
    print("\nframe camera at the true position (its height from real_photos_heights.json), c free, principal point "
          "at the centre ± 2 % W")
    print("case             n   rms [arcmin]   c [px]   pitch [deg]")
    for name in FRAME_CASES:
        rms, c, pitch = frame_scatter_at_truth(name, cases[name])
        print(f"{name:14s} {int(sum(z is not None for z in cases[name]['z'])):2d}   {rms:12.1f}   {c:6.0f}   {pitch:6.1f}")
    return scatter


def frame_scatter_at_truth(name, case):
    """(rms angular residual [arcmin] of u and v on 2n − 4 dof, c, pitch [deg]) of the frame camera fitted with
    the station held at the true position and height: the frame configuration's own model and defaults."""
    heights = json.loads((DATA / "real_photos_heights.json").read_text())["cases"]
    data, photo = problem_of(name, case, "frame")
    import adjust
    plane = adjust.from_dict(data, source=name, base=photo.parent).georeference
    xy = plane.from_wgs84([[case["truth"][1], case["truth"][0]]])[0]
    data["stations"] = [{"id": "camera", "z": heights[name]["camera"]["recommended"]["height_m"]}]
    data["positions"] = [{"point": "camera", "xy": [float(xy[0]), float(xy[1])], "sigma": 1e-3}]
    solution = solve_case(data, photo)
    assert np.allclose(solution.stations["camera"].xy, xy, atol=0.01)
    rows = [o for o in solution.to_dict()["observations"] if o.get("kind") == "image_coordinate"]
    parameters = solution.cameras["photo"].parameters
    c = parameters["principal_distance"].value
    rms = math.sqrt(sum(o["residual"] ** 2 for o in rows) / (len(rows) - 4)) / c
    return math.degrees(rms) * 60, c, math.degrees(parameters["pitch"].value)


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--measure", action="store_true", help="the measurement behind the default image σ")
    parser.add_argument("--json", help="write the rows as JSON")
    args = parser.parse_args(argv)
    if args.measure:
        measure()
        return 0
    rows = run()
    print(table(rows))
    if args.json:
        Path(args.json).write_text(json.dumps([{"configuration": c, "case": n, **{k: v for k, v in r.items()}}
                                               for c, n, r in rows], indent=1, default=float))
    return 0


if __name__ == "__main__":
    sys.exit(main())
