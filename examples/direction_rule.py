"""Probe the article's rule "avoid the direction AB being that of a pair among C, D, E" (seed 000, §5).

Run:  python examples/direction_rule.py

A generic five-landmark configuration seen from (0, 0); for each pair of disjoint
pairs, the fourth landmark is moved so that the two directions become exactly
parallel, and the trace of the closed-form covariance (σ_u = 1, σ_map = 1) is
printed next to that of the generic configuration.
"""

import numpy as np

from adjust.models import HorizontalPhoto, chasles_station, closed_form_covariance

BASE = np.array([[-800.0, 1500.0], [-200.0, 1400.0], [300.0, 2000.0], [900.0, 1700.0], [100.0, 3000.0]])
NAMES = "ABCDE"


def trace(landmarks):
    u = HorizontalPhoto(5).predict(np.zeros(2), np.array([np.radians(80)]), np.array([1500.0, 0.0]), *landmarks)
    station = chasles_station(landmarks, u).station
    cov = closed_form_covariance(landmarks, u, station, np.eye(5), np.array([np.eye(2)] * 5))["covariance"]
    return float(np.trace(cov))


def main():
    generic = trace(BASE)
    print(f"generic configuration: trace {generic:.0f} m²")
    for (i, j), (k, m) in [((0, 1), (2, 3)), ((0, 1), (3, 4)), ((0, 2), (1, 3)), ((0, 3), (2, 4)), ((1, 4), (2, 3))]:
        landmarks = BASE.copy()
        landmarks[m] = landmarks[k] + 1.2 * (landmarks[j] - landmarks[i])
        t = trace(landmarks)
        rule = "article's rule" if {i, j} == {0, 1} else "another pair"
        print(f"{NAMES[i]}{NAMES[j]} ∥ {NAMES[k]}{NAMES[m]} ({rule}): trace {t:.0f} m², {t / generic:.2f}× generic")


if __name__ == "__main__":
    main()
