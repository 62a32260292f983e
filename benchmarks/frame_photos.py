"""Benchmark: one calibrated frame photo without a start, against OpenCV's solvePnP + solvePnPRefineLM.

Run:  python benchmarks/frame_photos.py [--count 200] [--points 10] [--repeat 3] [--seed 20261224]

The peer needs OpenCV, which the package does not: ``pip install opencv-python-headless``
(Apache-2.0; measured with 5.1.0).

The photos are synthetic and seeded: a 4000 × 3000 px camera, c = 3000 px,
principal point at the centre (calibrated: c, u₀, v₀ known), at a random
heading, pitch within ±20°, roll within ±5°, 1.5 m above the ground, seeing
``--points`` landmarks 200–2,000 m away, spread over the frame, their heights
0–150 m; image coordinates with 1 px noise; the landmarks held (fixed, as
OpenCV holds them) and a plane world (``earth_curvature = false``: OpenCV's
model).  Coordinates are a projected CRS's: eastings about 430,000 m,
northings about 4,580,000 m, as a user's UTM file has them.

Three ways to get the pose of each photo, in one run:

* **OpenCV** — what an expert writes: ``cv2.solvePnP`` (SOLVEPNP_ITERATIVE:
  DLT or homography start, then Levenberg–Marquardt), then
  ``cv2.solvePnPRefineLM``, on the landmarks taken to their centroid (raw UTM
  coordinates lose digits in OpenCV's float arithmetic, and an expert knows
  it), pixels in OpenCV's convention (y down); no covariance.
* **adjust.solve** — one problem in process: the closed-form start (no xy0, z0,
  attitude0), the adjustment, its covariance and statistics, the Solution.
* **solve_many** — the whole list at once; the time per photo.

* **solve_many, one at a time** — ``adjust.solve_many([problem])`` per photo:
  one photo in process through the same kernels (the batch of one).

Each figure is the best of ``--repeat`` runs over all photos (CPU time of the
process; the machine is shared).  Every camera centre is checked against the
truth by the covariance ``adjust.solve`` states for it (a priori, 3 × 3 with the
height): a centre outside its 99.9 % region (χ²₃ = 16.27) is a wrong one, and
is counted; the largest distance from the truth and from ``adjust.solve``'s
centre are printed too.
"""

import os

for _name in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(_name, "1")

import argparse  # noqa: E402
import time  # noqa: E402

import numpy as np  # noqa: E402

import adjust  # noqa: E402
from adjust.models.rotation import attitude_rotation  # noqa: E402

WIDTH, HEIGHT, C = 4000.0, 3000.0, 3000.0
ORIGIN = np.array([430_000.0, 4_580_000.0, 0.0])
#: χ²₃ at 0.999: a centre farther from the truth, in its stated covariance, is a wrong one
OUTSIDE_999 = 16.266


def scene(rng, points):
    """(truth centre (3,), rotation (3, 3) camera → world, landmarks (n, 3), observed (u, v) (n, 2) with v up)."""
    heading, pitch, roll = rng.uniform(0, 360), rng.uniform(-20, 20), rng.uniform(-5, 5)
    rotation = attitude_rotation("heading-pitch-roll", np.radians([heading, pitch, roll]))
    centre = ORIGIN + np.r_[rng.uniform(-5000, 5000, 2), 1.5]
    # landmarks along rays through random pixels, at random distances, nudged to heights in 0–150 m
    uv = np.column_stack([rng.uniform(100, WIDTH - 100, points), rng.uniform(100, HEIGHT - 100, points)])
    rays = np.column_stack([uv[:, 0] - WIDTH / 2, uv[:, 1] - HEIGHT / 2, -C * np.ones(points)]) @ rotation.T
    rays /= np.linalg.norm(rays, axis=1)[:, None]
    landmarks = centre + rng.uniform(200, 2000, points)[:, None] * rays
    landmarks[:, 2] = np.clip(landmarks[:, 2], 0.0, 150.0) + rng.uniform(0, 5, points)
    q = (landmarks - centre) @ rotation
    observed = np.column_stack([WIDTH / 2 - C * q[:, 0] / q[:, 2], HEIGHT / 2 - C * q[:, 1] / q[:, 2]])
    in_front = -q[:, 2] > 0
    observed += rng.normal(size=observed.shape)
    return centre, rotation, landmarks[in_front], observed[in_front]


def problem_of(index, landmarks, observed):
    """The Problem of one photo: landmarks held, a calibrated frame camera, σ 1 px, a plane world."""
    ids = [f"L{i}" for i in range(len(landmarks))]
    return adjust.from_dict({
        "title": f"frame photo {index}",
        "landmarks": [{"id": k, "xy": [float(x), float(y)], "z": float(z), "fixed": True}
                      for k, (x, y, z) in zip(ids, landmarks)],
        "photos": [{"id": "p", "station": "s", "camera": "frame", "focal": C, "u0": WIDTH / 2, "v0": HEIGHT / 2,
                    "earth_curvature": False, "sigma": 1.0,
                    "u": {k: float(u) for k, u in zip(ids, observed[:, 0])},
                    "v": {k: float(v) for k, v in zip(ids, observed[:, 1])}}],
    }, source=f"frame photo {index}")


def opencv_centres(cases):
    """Camera centres by cv2.solvePnP (ITERATIVE) + cv2.solvePnPRefineLM, points about their centroid."""
    import cv2

    k = np.array([[C, 0, WIDTH / 2], [0, C, HEIGHT / 2], [0, 0, 1.0]])
    out = []
    for _, _, landmarks, observed in cases:
        mean = landmarks.mean(axis=0)
        obj = np.ascontiguousarray(landmarks - mean)
        img = np.ascontiguousarray(np.column_stack([observed[:, 0], HEIGHT - observed[:, 1]]))   # y down
        ok, rvec, tvec = cv2.solvePnP(obj, img, k, None, flags=cv2.SOLVEPNP_ITERATIVE)
        rvec, tvec = cv2.solvePnPRefineLM(obj, img, k, None, rvec, tvec)
        r, _ = cv2.Rodrigues(rvec)
        out.append(mean - r.T @ tvec.ravel() if ok else np.full(3, np.nan))
    return np.array(out)


def adjust_centres(problems):
    """Camera centres by adjust.solve, one problem at a time."""
    out = []
    for p in problems:
        s = adjust.solve(p).stations["s"]
        out.append(np.r_[s.xy, s.z])
    return np.array(out)


def batch_centres(problems):
    """Camera centres by adjust.solve_many over the whole list."""
    return np.array([np.r_[r.stations["s"].xy, r.stations["s"].z] for r in adjust.solve_many(problems)])


def batch_of_one_centres(problems):
    """Camera centres by adjust.solve_many, one problem per call."""
    out = []
    for p in problems:
        (r,) = adjust.solve_many([p])
        out.append(np.r_[r.xy, r.station().z])
    return np.array(out)


def stated_covariances(problems):
    """The 3 × 3 a-priori covariance of each centre, as adjust.solve states it (x, y and the height)."""
    out = []
    for p in problems:
        solution = adjust.solve(p)
        result = solution.adjustment
        names = ["station:s", "station:s:z"]
        out.append(np.block([[result.covariance(a, b) for b in names] for a in names]))
    return np.array(out)


def timed(function, argument, repeat):
    """(best CPU seconds over ``repeat`` runs, the last output)."""
    best, out = np.inf, None
    for _ in range(repeat):
        start = time.process_time()
        out = function(argument)
        best = min(best, time.process_time() - start)
    return best, out


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--count", type=int, default=200)
    parser.add_argument("--points", type=int, default=10)
    parser.add_argument("--repeat", type=int, default=3)
    parser.add_argument("--seed", type=int, default=20261224)
    args = parser.parse_args()
    try:
        import cv2  # noqa: F401
    except ImportError:
        parser.exit(2, "frame_photos.py: the peer is OpenCV: pip install opencv-python-headless\n")
    rng = np.random.default_rng(args.seed)
    cases = [scene(rng, args.points) for _ in range(args.count)]
    problems = [problem_of(i, landmarks, observed) for i, (_, _, landmarks, observed) in enumerate(cases)]
    truth = np.array([c[0] for c in cases])
    adjust.solve(problems[0])                       # imports, caches and compilation out of the timing
    adjust.solve_many(problems[:2])
    opencv_centres(cases[:2])
    rows, reference = [], None
    for name, function, argument in (("OpenCV solvePnP + RefineLM", opencv_centres, cases),
                                     ("adjust.solve, one at a time", adjust_centres, problems),
                                     ("adjust.solve_many", batch_centres, problems),
                                     ("solve_many, one at a time", batch_of_one_centres, problems)):
        seconds, centres = timed(function, argument, args.repeat)
        reference = centres if reference is None and function is adjust_centres else reference
        rows.append((name, seconds / args.count, centres))
    weight = np.linalg.inv(stated_covariances(problems))
    print(f"{args.count} calibrated frame photos of {args.points} landmarks, no start; best of {args.repeat} "
          f"(CPU time per photo)")
    print(f"{'method':<30} {'per photo':>11} {'× OpenCV':>9} {'max |S − truth|':>16} {'outside 99.9 %':>15} "
          f"{'max |S − adjust.solve|':>23}")
    for name, seconds, centres in rows:
        miss = centres - truth
        outside = int(np.sum(~(np.einsum("bi,bij,bj->b", miss, weight, miss) <= OUTSIDE_999)))
        worst = np.nanmax(np.linalg.norm(miss, axis=1))
        apart = np.nanmax(np.linalg.norm(centres - reference, axis=1))
        print(f"{name:<30} {seconds * 1e3:>8.3f} ms {seconds / rows[0][1]:>9.1f} {worst:>14.3f} m {outside:>15} "
              f"{apart:>21.2e} m")


if __name__ == "__main__":
    main()
