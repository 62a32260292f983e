"""A stereo pair in the normal case: eight points intersected, with their error ellipsoids.

Run:  python examples/stereo_pair.py

c = 150 mm, 60 % overlap of a 23 cm frame at 1:10 000 (H = 1500 m, B = 920 m); image
coordinates to 0.01 mm (seed 7).  Each point: four observations (x₁, y₁, x₂, y₂), three
unknowns, redundancy 1.  The ellipsoid semi-axes are the square roots of the eigenvalues
of the point's 3×3 covariance; σZ is compared with the source's formula.
"""

import numpy as np

from adjust import Adjustment, ObservationGroup, ParameterBlock
from adjust.models.collinearity import FramePhoto
from adjust.models.stereo import normal_case, normal_restitution, rigorous_errors

C, SCALE, OVERLAP, FRAME, SIGMA = 0.150, 10000, 0.6, 0.230, 1e-5      # metres
H, B = C * SCALE, (1 - OVERLAP) * FRAME * SCALE


def intersect(point, rng):
    """Adjusted point and covariance from noisy image coordinates of a true ``point``."""
    e1, e2 = normal_case(B)
    model = FramePhoto(1)
    observed = [model.predict(e, np.array([C]), point) + SIGMA * rng.normal(size=2) for e in (e1, e2)]
    (x1, y1), (x2, y2) = observed
    start = np.array(normal_restitution(x1, y1, x2, y2, B, C))[[0, 1, 3]]     # the restitution as start
    blocks = [ParameterBlock("photo1", e1, ("X0", "Y0", "Z0", "w", "p", "k"), "fixed"),
              ParameterBlock("photo2", e2, ("X0", "Y0", "Z0", "w", "p", "k"), "fixed"),
              ParameterBlock("interior", [C], ("c",), "fixed"),
              ParameterBlock("point", start, ("X", "Y", "Z"))]
    groups = [ObservationGroup(f"photo{k}", model, (f"photo{k}", "interior", "point"), obs, SIGMA ** 2 * np.eye(2),
                               ("x", "y")) for k, obs in ((1, observed[0]), (2, observed[1]))]
    result = Adjustment(blocks, groups).solve()
    return result.value("point"), result.covariance("point"), result.redundancy


def main():
    rng = np.random.default_rng(7)
    half = FRAME * SCALE / 2
    print(f"normal case: B = {B:.0f} m, H = {H:.0f} m, σ = {SIGMA * 1e6:.0f} µm;  σZ by the formula "
          f"{rigorous_errors(0.0, 0.0, -H, B, C, SIGMA)[2]:.3f} m")
    print(f"{'point':<6} {'X':>9} {'Y':>9} {'Z':>9}   {'σX':>6} {'σY':>6} {'σZ':>6}   ellipsoid semi-axes [m]  r")
    for i in range(8):
        truth = np.array([rng.uniform(B - half, half), rng.uniform(-half, half), -H + rng.uniform(-20, 40)])
        xyz, cov, r = intersect(truth, rng)
        axes = np.sqrt(np.linalg.eigvalsh(cov))[::-1]
        s = np.sqrt(np.diag(cov))
        print(f"P{i + 1:<5} {xyz[0]:9.2f} {xyz[1]:9.2f} {xyz[2]:9.2f}   {s[0]:6.3f} {s[1]:6.3f} {s[2]:6.3f}   "
              f"{axes[0]:6.3f} {axes[1]:6.3f} {axes[2]:6.3f}     {r}")


if __name__ == "__main__":
    main()
