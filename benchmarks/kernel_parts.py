"""Where the compiled batch's time goes: each part of adjust/kernels/compiled.py timed alone.

Run:  python benchmarks/kernel_parts.py [--count 4096] [--repeat 5] [--problem examples/barcelona_port.toml]
                                        [--first 8]

On ``--count`` noisy copies of the problem (one stack; its photo's first ``--first`` landmarks only, as
benchmarks/batch.py's), each part is called
once per problem inside a compiled loop (so that no Python call is timed),
ten times over, best of ``--repeat``; printed per problem in µs:

* the closed-form station (24 directions), the camera fit with its score, the
  residuals' first-order variances and the expected reprojection error — the
  start, per candidate five-subset;
* one linearisation (reduced normal equations, their equilibrated inverse,
  diag Z) and one cost evaluation — the Gauss-Newton iteration's pieces;
* the two kernels whole (``initial_values``, ``solve_stack``), as
  ``benchmarks/batch.py`` times them together.
"""

import os

for _name in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(_name, "1")

import argparse  # noqa: E402
import sys  # noqa: E402
import time  # noqa: E402
from pathlib import Path  # noqa: E402

import numpy as np  # noqa: E402
from numba import njit  # noqa: E402

from adjust.kernels import compiled as bc  # noqa: E402
from adjust.location.stack import pack_stack  # noqa: E402
from adjust.models.chasles import CUBIC_DIRECTIONS as _DIRECTIONS  # noqa: E402

ROOT = Path(__file__).resolve().parent.parent
REPS = 10
sys.path.insert(0, str(ROOT / "benchmarks"))
from batch import problems as noisy_problems  # noqa: E402


@njit(error_model="numpy")

def _closed_forms(landmarks, u, directions, reps):
    total = 0.0
    for _ in range(reps):
        for b in range(u.shape[0]):
            total += bc._closed_form(landmarks[b, :5], u[b, :5], directions)[0]
    return total


@njit(error_model="numpy")
def _camera_fits(landmarks, u, station, reps):
    n = u.shape[1]
    scratch, vectors = np.empty((5, n)), np.zeros((5, 4))
    m3, m4 = np.empty((3, 3)), np.empty((2, 4, 4))
    chol, inv, out = np.zeros((4, 4)), np.zeros((4, 4)), np.zeros((4, 4))
    total = 0.0
    for _ in range(reps):
        for b in range(u.shape[0]):
            total += bc._fit_camera(landmarks[b], u[b], station[b, 0], station[b, 1], False, 0.0, 0.0, scratch,
                                    vectors, m3, m4, chol, inv, out)[0]
    return total


@njit(error_model="numpy")
def _candidate_variances(landmarks, u_covariance, landmark_covariance, station, kappa, interior, reps):
    n = landmarks.shape[1]
    own, design, m5, s5 = np.empty(n), np.empty((n, 5)), np.empty((7, 5, 5)), np.empty(5)
    v, kn = np.empty((n, n)), np.empty((9, n))
    five = np.arange(5)
    total = 0.0
    for _ in range(reps):
        for b in range(landmarks.shape[0]):
            bc._candidate_variances(landmarks[b], station[b, 0], station[b, 1], kappa[b], interior[b, 0], five, 5,
                                    False, False, u_covariance[b], landmark_covariance[b], own, design, m5, s5, v, kn)
            total += own[0]
    return total


@njit(error_model="numpy")
def _expected_errors(landmarks, u_covariance, landmark_covariance, station, kappa, interior, reps):
    n = landmarks.shape[1]
    variance, work, own = np.empty(n), np.empty(n), np.ones(n)
    total = 0.0
    for _ in range(reps):
        for b in range(landmarks.shape[0]):
            total += bc._expected_error(u_covariance[b], own, variance, work)
    return total


@njit(error_model="numpy")
def _linearisations(u, u_covariance, landmarks, landmark_covariance, station, kappa, interior, reps):
    w = bc._workspace(u.shape[1], 5)
    total = 0.0
    for _ in range(reps):
        for b in range(u.shape[0]):
            total += bc._linearize(u[b], u_covariance[b], landmarks[b], landmark_covariance[b], station[b, 0],
                                   station[b, 1], kappa[b], interior[b, 0], interior[b, 1], landmarks[b], 5, w,
                                   True)
    return total


@njit(error_model="numpy")
def _costs(u, u_covariance, landmarks, station, kappa, interior, reps):
    n = u.shape[1]
    weight, landmark_weight, e_u, e_l = np.zeros((n, n)), np.zeros((n, 2, 2)), np.empty(n), np.empty((n, 2))
    total = 0.0
    for _ in range(reps):
        for b in range(u.shape[0]):
            for i in range(n):
                weight[i, i] = 1.0 / u_covariance[b, i, i]
            total += bc._cost(u[b], weight, landmarks[b], landmark_weight, station[b, 0], station[b, 1], kappa[b],
                              interior[b, 0], interior[b, 1], landmarks[b], e_u, e_l, True)
    return total


def best(repeat, count, function, *args):
    function(*args[:-1], 1)                 # compile
    times = []
    for _ in range(repeat):
        start = time.perf_counter()
        function(*args)
        times.append(time.perf_counter() - start)
    return min(times) / (count * args[-1]) * 1e6


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--count", type=int, default=4096)
    parser.add_argument("--repeat", type=int, default=5)
    parser.add_argument("--problem", default=str(ROOT / "examples" / "barcelona_port.toml"))
    parser.add_argument("--first", type=int, help="keep only the photo's first N landmarks")
    args = parser.parse_args(argv)
    problems = noisy_problems(args.count, args.problem, args.first)
    s = pack_stack(problems, "projective")[0]
    if not np.all(s.u_covariance[:, ~np.eye(s.u.shape[1], dtype=bool)] == 0):
        raise SystemExit("kernel_parts.py times the diagonal-Σ_u path: give a problem with independent u")
    arrays = (s.u, s.u_covariance, s.landmarks, s.landmark_covariance)
    rows = [
        ("start: closed form on five landmarks (24 directions)", best(args.repeat, args.count, _closed_forms,
                                                                       s.landmarks, s.u, _DIRECTIONS, REPS)),
        ("start: camera fit and its score", best(args.repeat, args.count, _camera_fits, s.landmarks, s.u,
                                                 s.station, REPS)),
        ("start: the residuals' variances (candidate_variances)", best(args.repeat, args.count, _candidate_variances,
                                                               s.landmarks, s.u_covariance, s.landmark_covariance,
                                                               s.station, s.kappa, s.interior, REPS)),
        ("start: expected reprojection error", best(args.repeat, args.count, _expected_errors, s.landmarks,
                                                    s.u_covariance, s.landmark_covariance, s.station, s.kappa,
                                                    s.interior, REPS)),
        ("iteration: one linearisation (reduced N, Q, diag Z)",
         best(args.repeat, args.count, _linearisations, *arrays, s.station, s.kappa, s.interior, REPS)),
        ("iteration: one cost evaluation", best(args.repeat, args.count, _costs, s.u, s.u_covariance,
                                                s.landmarks, s.station, s.kappa, s.interior, REPS)),
    ]
    for name, function in (("whole: initial_values", lambda: bc.initial_values(*arrays)),
                           ("whole: solve_stack", lambda: bc.solve_stack(s))):
        function()
        times = []
        for _ in range(args.repeat):
            start = time.perf_counter()
            function()
            times.append(time.perf_counter() - start)
        rows.append((name, min(times) / args.count * 1e6))
    solved = bc.solve_stack(s)
    print(f"{os.path.relpath(args.problem, ROOT)}: {args.count} copies, {s.u.shape[1]} landmarks, iterations "
          f"{np.bincount(solved.iterations).tolist()} (count per number)")
    for name, micro in rows:
        print(f"{name:56s} {micro:7.3f} µs")


if __name__ == "__main__":
    main()
