"""Measurement: how often the one-dimensional start rule accepts the first five-subset of a redundant photo,
with the candidate's own uncertainty counted (the program's rule) and without it (the rule before) — on clean
photos, and with a blunder in one image coordinate, inside the five or outside them.

Run:  python benchmarks/redundant_start.py [--count 2000] [--first 8] [--blunder 150]

The problems are benchmarks/batch.py's: noisy copies of examples/design_candidates.toml with the photo's
first ``--first`` landmarks (6 m of map noise at ~200 m).  For each, the closed form on the first five
landmarks gives a station, the camera is fitted there (kernels.initial.fit_cameras), and the start rule
(kernels.acceptance) is applied twice: as the program applies it (the median |u − û| of all landmarks
within the expected size of those residuals to first order, kernels.acceptance.candidate_variances), and with
σ_i² = Σ_u,ii + gᵢᵀΣᵢgᵢ (the rule before).  With a blunder in the five the first subset should be refused
(the search then goes on to another); with one outside, the median should let a clean five pass.
"""

import os

for _name in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(_name, "1")

import argparse  # noqa: E402
import sys  # noqa: E402
from pathlib import Path  # noqa: E402

import numpy as np  # noqa: E402

from adjust.kernels.acceptance import candidate_variances, expected_errors, reprojection_scores  # noqa: E402
from adjust.kernels.initial import fit_cameras  # noqa: E402
from adjust.models.chasles import closed_form_stations  # noqa: E402

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "benchmarks"))
from batch import problems  # noqa: E402


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--count", type=int, default=2000)
    parser.add_argument("--first", type=int, default=8)
    parser.add_argument("--blunder", type=float, default=150.0, help="image units (σ_u = 1.5 here)")
    args = parser.parse_args()
    copies = problems(args.count, ROOT / "examples" / "design_candidates.toml", first=args.first)
    u = np.array([p.photos[0].u for p in copies])
    landmarks = np.array([[p.landmarks[k].xy for k in p.photos[0].landmarks] for p in copies])
    u_cov = np.array([p.photos[0].covariance for p in copies])
    map_cov = np.array([[p.landmarks[k].covariance for k in p.photos[0].landmarks] for p in copies])
    print(f"{args.count} copies of examples/design_candidates.toml, first {args.first} landmarks: the first "
          f"five-subset accepted")
    print(f"{'':34s} {'program':>8s} {'before':>8s}   median error / expected (program)")
    first_five = np.broadcast_to(np.arange(5), (len(u), 5))
    for label, index in (("clean", None), (f"{args.blunder:g} units on landmark 0 (in)", 0),
                         (f"{args.blunder:g} units on landmark 6 (out)", 6)):
        observed = u.copy()
        if index is not None:
            observed[:, index] += args.blunder
        station = closed_form_stations(landmarks[:, :5], observed[:, :5])
        kappa, c, u0, _, _ = fit_cameras(landmarks, observed, station)
        behind, error = reprojection_scores(station, kappa, c, u0, landmarks, observed)
        variances = np.einsum("bii->bi", u_cov)
        before = expected_errors(station, kappa, c, landmarks, variances, map_cov)
        own = candidate_variances(station, kappa, c, landmarks, first_five, u_cov, map_cov, True)
        program = expected_errors(station, kappa, c, landmarks, variances, map_cov, candidate_variance=own)
        print(f"  {label:32s} {np.mean((behind == 0) & (error <= program)):8.2%} "
              f"{np.mean((behind == 0) & (error <= before)):8.2%}   {np.median(error / program):.2f}")

if __name__ == "__main__":
    main()
