"""A space resection: the exterior orientation of an aerial photo from six control points.

Run:  python examples/space_resection.py

Synthetic, seeded (20261213): a 23 cm frame camera, c = 153.2 mm, at about 1:10 000 over
a gently rolling terrain; six ground control points known to 5 cm, image coordinates
measured to 5 µm.  The collinearity model (seed 001, eq. 1) with the exterior block free,
the points stochastic; start from the photo's nominal position, level.
"""

import numpy as np

from adjust import Adjustment, ObservationGroup, ParameterBlock
from adjust.stats.diagnostics import Diagnostics
from adjust.models.collinearity import FramePhoto

SEED = 20261213
C = 153.2e-3                           # principal distance [m]: image coordinates in metres
TRUTH = np.array([4250.0, 7110.0, 1830.0, np.radians(1.2), np.radians(-0.8), np.radians(31.0)])
LABELS = ("X0", "Y0", "Z0", "omega", "phi", "kappa")


def scene():
    """Control points (truth and as surveyed) and the measured image coordinates."""
    rng = np.random.default_rng(SEED)
    xy = TRUTH[:2] + rng.uniform(-900.0, 900.0, (6, 2))
    points = np.column_stack([xy, rng.uniform(250.0, 320.0, 6)])
    observed = FramePhoto(6).predict(TRUTH, np.array([C]), *points) + 5e-6 * rng.normal(size=12)
    surveyed = points + 0.05 * rng.normal(size=points.shape)
    return points, surveyed, observed


def solve():
    """The adjusted orientation (AdjustmentResult) of the resection."""
    _, surveyed, observed = scene()
    start = np.array([TRUTH[0] + 150.0, TRUTH[1] - 120.0, 1800.0, 0.0, 0.0, np.radians(25.0)])
    blocks = [ParameterBlock("exterior", start, LABELS), ParameterBlock("interior", [C], ("c",), "fixed")]
    blocks += [ParameterBlock(f"gcp{i}", p, ("X", "Y", "Z"), "stochastic", 0.05 ** 2 * np.eye(3))
               for i, p in enumerate(surveyed)]
    group = ObservationGroup("photo", FramePhoto(6), ("exterior", "interior", *(f"gcp{i}" for i in range(6))),
                             observed, (5e-6) ** 2 * np.eye(12), tuple(f"{a}{i}" for i in range(6) for a in "xy"))
    return Adjustment(blocks, [group]).solve()


def main():
    result = solve()
    value, sigma = result.value("exterior"), np.sqrt(np.diag(result.covariance("exterior")))
    test = Diagnostics(result).global_test
    print(f"space resection: redundancy {result.redundancy}, {result.iterations} iterations, "
          f"σ̂0 = {result.sigma0_post:.3f}, global test {'passed' if test.passed else 'REJECTED'}")
    for name, v, s, t in zip(LABELS, value, sigma, TRUTH):
        if name in ("omega", "phi", "kappa"):
            v, s, t = np.degrees(v), np.degrees(s) * 3600, np.degrees(t)
            print(f"  {name:<6} {v:12.5f}°  ± {s:6.1f}″   (truth {t:.5f}°)")
        else:
            print(f"  {name:<6} {v:12.3f} m ± {s:6.3f} m  (truth {t:.3f} m)")


if __name__ == "__main__":
    main()
