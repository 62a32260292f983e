"""Measurement: how often the one-dimensional start rule accepts the first five-subset of a redundant photo,
with the subset's own uncertainty counted (the program's rule) and without it (the rule before).

Run:  python benchmarks/redundant_start.py [--count 2000] [--first 8]

The problems are benchmarks/batch.py's: noisy copies of examples/design_candidates.toml with the photo's
first ``--first`` landmarks (6 m of map noise at ~200 m).  For each, the closed form on the first five
landmarks gives a station, the camera is fitted there (kernels.initial.fit_cameras), and the start rule
(kernels.acceptance) is applied twice: as the program applies it (the median |u − û| of all landmarks
within √median(Σ_u,ii + gᵢᵀΣᵢgᵢ + aᵢᵀQ₅aᵢ), Q₅ the five's covariance: kernels.acceptance.candidate_variances),
and without the last term.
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
    args = parser.parse_args()
    copies = problems(args.count, ROOT / "examples" / "design_candidates.toml", first=args.first)
    u = np.array([p.photos[0].u for p in copies])
    landmarks = np.array([[p.landmarks[k].xy for k in p.photos[0].landmarks] for p in copies])
    u_cov = np.array([p.photos[0].covariance for p in copies])
    map_cov = np.array([[p.landmarks[k].covariance for k in p.photos[0].landmarks] for p in copies])
    station = closed_form_stations(landmarks[:, :5], u[:, :5])
    kappa, c, u0, _, _ = fit_cameras(landmarks, u, station)
    behind, error = reprojection_scores(station, kappa, c, u0, landmarks, u)
    variances = np.einsum("bii->bi", u_cov)
    without = expected_errors(station, kappa, c, landmarks, variances, map_cov)
    own = candidate_variances(station, kappa, c, landmarks, np.broadcast_to(np.arange(5), (len(u), 5)), u_cov,
                              map_cov, True)
    with_own = expected_errors(station, kappa, c, landmarks, variances, map_cov, own)
    print(f"{args.count} copies of examples/design_candidates.toml, first {args.first} landmarks: the first "
          f"five-subset accepted")
    print(f"  by the program's rule (the five's own uncertainty counted): "
          f"{np.mean((behind == 0) & (error <= with_own)):7.2%}")
    print(f"  without it (the rule before):                               "
          f"{np.mean((behind == 0) & (error <= without)):7.2%}")
    print(f"  median expected size, with / without: {np.median(with_own / without):.2f}")


if __name__ == "__main__":
    main()
