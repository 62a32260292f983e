"""How closely ``--backend ceres`` agrees with Gauss-Newton on every example (the figures in docs/validation.md).

Run:  python benchmarks/ceres_agreement.py

For each example file and model: the largest relative difference of a station, of a station's a-priori
covariance, and of Ceres' own covariance (``pyceres.Covariance``) against ours — Gauss-Newton run with
``ftol=0`` as in tests/engine/test_backends_ceres.py.
"""

import os
from pathlib import Path

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")

import numpy as np  # noqa: E402

import adjust  # noqa: E402
from adjust.engine.backends.ceres import ceres_covariance  # noqa: E402
from adjust.errors import ProblemError  # noqa: E402
from adjust.location.solver import MODELS  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]


def relative(a, b):
    return float(np.max(np.abs(a - b)) / np.max(np.abs(b)))


def main():
    files = sorted(ROOT.glob("examples/*.toml")) + sorted(ROOT.glob("examples/*/*.toml"))
    print(f"{'example':<34} {'model':<13} {'station':>9} {'covariance':>11} {'Ceres cov':>10}")
    worst = np.zeros(3)
    for path in files:
        for model in MODELS:
            try:
                adjustment, _ = adjust.build_adjustment(adjust.load(path), model)
            except ProblemError:
                continue              # the cross-ratio model takes projective photos only
            gn, ce = adjustment.solve(ftol=0.0), adjustment.solve(backend="ceres")
            stations = [n for n in adjustment.columns if n.startswith("station:") and ":z" not in n]
            row = np.array([max(relative(ce.value(n), gn.value(n)) for n in stations),
                            max(relative(ce.covariance(n), gn.covariance(n)) for n in stations),
                            relative(ceres_covariance(adjustment, gn.x, list(adjustment.columns)),
                                     gn.covariance_prior)])
            worst = np.maximum(worst, row)
            print(f"{path.stem:<34} {model:<13} {row[0]:>9.1e} {row[1]:>11.1e} {row[2]:>10.1e}")
    print(f"{'largest':<48} {worst[0]:>9.1e} {worst[1]:>11.1e} {worst[2]:>10.1e}")


if __name__ == "__main__":
    main()
