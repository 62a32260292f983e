"""Measurement: how often the one-dimensional start rule accepts the first five-subset of a redundant photo,
as it is and with the subset's own uncertainty counted (a proposal, not the program's rule).

Run:  python benchmarks/redundant_start.py [--count 2000] [--first 8]

The problems are benchmarks/batch.py's: noisy copies of examples/design_candidates.toml with the photo's
first ``--first`` landmarks (6 m of map noise at ~200 m).  For each, the closed form on the first five
landmarks gives a station, the camera is fitted there (kernels.initial.fit_cameras), and the start rule
(kernels.acceptance) is applied twice: as the program applies it (the median |u − û| of all landmarks
within √median(Σ_u,ii + gᵢᵀΣᵢgᵢ)), and with the prediction variance aᵢᵀ Q₅ aᵢ of the five-point solution
added to each expected variance (Q₅ from the numpy stack's reduced normal equations of the five).
"""

import os

for _name in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(_name, "1")

import argparse  # noqa: E402
import sys  # noqa: E402
from pathlib import Path  # noqa: E402

import numpy as np  # noqa: E402

from adjust.kernels.acceptance import expected_errors, finite_median, reprojection_scores  # noqa: E402
from adjust.kernels.gauss_newton import HorizontalModel, PhotoStack  # noqa: E402
from adjust.kernels.initial import fit_cameras  # noqa: E402
from adjust.models.chasles import closed_form_stations  # noqa: E402
from adjust.models.photo1d import jacobian_terms  # noqa: E402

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
    expected = expected_errors(station, kappa, c, landmarks, np.einsum("bii->bi", u_cov), map_cov)
    core = np.column_stack([station, kappa, c, u0])
    interior = np.column_stack([c, u0])
    five = PhotoStack(u=u[:, :5], u_covariance=u_cov[:, :5, :5], landmarks=landmarks[:, :5],
                      landmark_covariance=map_cov[:, :5], station=station, kappa=kappa, interior=interior,
                      interior_free=True)
    every = PhotoStack(u=u, u_covariance=u_cov, landmarks=landmarks, landmark_covariance=map_cov, station=station,
                       kappa=kappa, interior=interior, interior_free=True)
    q5 = HorizontalModel(five).linearize(None, core, landmarks[:, :5]).q_core
    design = HorizontalModel(every).linearize(None, core, landmarks).design
    _, _, g = jacobian_terms(station, kappa, c, landmarks)
    variance = (np.einsum("bii->bi", u_cov) + np.einsum("bni,bnij,bnj->bn", g, map_cov, g)
                + np.einsum("bnk,bkl,bnl->bn", design, q5, design))
    with_own = np.sqrt(finite_median(variance))
    print(f"{args.count} copies of examples/design_candidates.toml, first {args.first} landmarks: the first "
          f"five-subset accepted")
    print(f"  by the program's rule:                      {np.mean((behind == 0) & (error <= expected)):7.2%}")
    print(f"  with the subset's prediction variance added: {np.mean((behind == 0) & (error <= with_own)):7.2%}")


if __name__ == "__main__":
    main()
