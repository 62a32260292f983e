"""Reproduce the figures printed in González, Homes & Solsona (seed 000, §6–7).

Run:  python examples/reproduce_article.py

For each figure: the printed value, ours (the adjustment, at the exact station),
ours evaluated at the station as the article printed it (which is what its QBasic
program was fed), and the differences.
"""

from pathlib import Path

import numpy as np

import adjust
from adjust.stats.ellipse import error_ellipse
from adjust.models import closed_form_covariance

HERE = Path(__file__).resolve().parent

PRINTED = {
    "barcelona_port.toml": {
        "station": (-3932.11, -1852.18),
        "figures": {"Var(x)": 2688.792, "Var(y)": 30.287, "Cov(x,y)": -101.467, "sd x": 51.85, "sd y": 5.50,
                    "max direction [deg]": -2.18, "max variance": 2692.659, "min direction [deg]": 87.82,
                    "min variance": 26.420, "trace": 2719.079}},
    "barcelona_eixample.toml": {
        "station": (-4463.48, 398.192),
        "figures": {"Var(x)": 186.247, "Var(y)": 115.611, "Cov(x,y)": -139.767, "sd x": 13.65, "sd y": 10.75,
                    "max direction [deg]": -37.91, "max variance": 295.089, "min direction [deg]": 52.09,
                    "min variance": 6.769, "trace": 301.858}},
    "barcelona_eixample_4units.toml": {
        "station": (-4463.48, 398.192),
        "figures": {"trace": 295.472}},
}


def figures(cov):
    e = error_ellipse(cov)
    return {"Var(x)": cov[0, 0], "Var(y)": cov[1, 1], "Cov(x,y)": cov[0, 1], "sd x": np.sqrt(cov[0, 0]),
            "sd y": np.sqrt(cov[1, 1]), "max direction [deg]": e["angle_deg"],
            "max variance": e["semi_major"] ** 2, "min direction [deg]": e["angle_deg"] + 90,
            "min variance": e["semi_minor"] ** 2, "trace": np.trace(cov)}


def main():
    for name, printed in PRINTED.items():
        problem = adjust.load(HERE / name)
        solution = adjust.solve(problem)
        closed = adjust.solve(problem, method="closed-form")
        (station,) = solution.stations.values()
        photo = problem.photos[0]
        points = np.array([problem.landmarks[k].xy for k in photo.landmarks])
        cov_lm = np.array([problem.landmarks[k].covariance for k in photo.landmarks])
        at_printed = figures(closed_form_covariance(points, photo.u, printed["station"], photo.covariance,
                                                    cov_lm)["covariance"])
        ours = figures(station.covariance)
        print(f"\n{problem.title}")
        print(f"  station: ours ({station.xy[0]:.5f}, {station.xy[1]:.5f}), printed {printed['station']}, "
              f"closed form − adjustment {np.abs(closed.stations[station.id].xy - station.xy).max():.1e} m")
        print(f"  {'figure':<22}{'printed':>12}{'ours':>14}{'diff':>11}{'at printed X':>14}{'diff':>11}")
        for key, value in printed["figures"].items():
            print(f"  {key:<22}{value:12.3f}{ours[key]:14.4f}{ours[key] - value:11.4f}"
                  f"{at_printed[key]:14.4f}{at_printed[key] - value:11.4f}")


if __name__ == "__main__":
    main()
