"""The normal case: the source's error formulas against the adjustment (seed 001).

Run:  python examples/stereo_formulas_vs_adjustment.py

Esempio 1 at 1:5000 (c = 150 mm, 60 % overlap, 23 cm frame, σ = 0.01 mm): σX, σY, σZ
on the ground [m] of points imaged at (x₁, y₁), by the rigorous (2) and usual (3)
formulas and by the adjustment of three (x₁, x₂, y₁) and of four (x₁, y₁, x₂, y₂)
image coordinates; then with an uncertain principal distance and base.
"""

import numpy as np

from adjust import Adjustment, ObservationGroup, ParameterBlock
from adjust.engine.model import Selection
from adjust.models.collinearity import FramePhoto
from adjust.models.stereo import normal_case, rigorous_errors, usual_errors

C, SCALE, OVERLAP, FRAME, SIGMA = 150.0, 5000, 0.6, 230.0, 0.01        # mm
H, B = C * SCALE, (1 - OVERLAP) * FRAME * SCALE


def intersection(x1, y1, observe_y2, sigma_c=None, sigma_base=None):
    """σ of the point by space intersection; c and the second centre's X0 stochastic if σ given."""
    point = np.array([x1 * H / C, y1 * H / C, -H])
    e1, e2 = normal_case(B)
    model = FramePhoto(1)
    interior = ("stochastic", [[sigma_c ** 2]]) if sigma_c else ("fixed", None)
    second_centre = ("stochastic", np.diag([sigma_base ** 2, 1e-12, 1e-12, 1e-18, 1e-18, 1e-18])) \
        if sigma_base else ("fixed", None)
    blocks = [ParameterBlock("photo1", e1, ("X0", "Y0", "Z0", "w", "p", "k"), "fixed"),
              ParameterBlock("photo2", e2, ("X0", "Y0", "Z0", "w", "p", "k"), *second_centre),
              ParameterBlock("interior", [C], ("c",), *interior),
              ParameterBlock("point", point, ("X", "Y", "Z"))]
    second = model if observe_y2 else Selection(model, [0])
    groups = [ObservationGroup("photo1", model, ("photo1", "interior", "point"),
                               model.predict(e1, np.array([C]), point), SIGMA ** 2 * np.eye(2), ("x1", "y1")),
              ObservationGroup("photo2", second, ("photo2", "interior", "point"),
                               second.predict(e2, np.array([C]), point), SIGMA ** 2 * np.eye(2 if observe_y2 else 1),
                               ("x2", "y2")[:2 if observe_y2 else 1])]
    result = Adjustment(blocks, groups).solve()
    return result.redundancy, np.sqrt(np.diag(result.covariance("point")))


def main():
    def show(v):
        return " ".join(f"{x / 1000:.4f}" for x in v)

    print(f"{'x1, y1 [mm]':<12} {'rigorous (2)':<22} {'usual (3)':<22} {'adjusted x1 x2 y1':<22} "
          f"{'adjusted x1 y1 x2 y2':<22}")
    for x1, y1 in ((100.0, 100.0), (-100.0, 100.0), (0.0, 0.0)):
        _, three = intersection(x1, y1, False)
        _, four = intersection(x1, y1, True)
        print(f"{x1:5.0f},{y1:5.0f}  {show(rigorous_errors(x1, y1, -H, B, C, SIGMA)):<22} "
              f"{show(usual_errors(x1, y1, -H, B, C, SIGMA)):<22} {show(three):<22} {show(four):<22}")
    _, uncertain = intersection(100.0, 100.0, False, sigma_c=0.005, sigma_base=50.0)
    print(f"with σ_c = 5 µm and σ_B = 5 cm, x1 = y1 = 100 mm: {show(uncertain)}")


if __name__ == "__main__":
    main()
