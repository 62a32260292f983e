"""Approximate coordinates of new survey points (adjust/models/approximate.py), one construction at a time.

Noise-free observations of a made-up network: each construction must return the true point to round-off.
"""

import numpy as np
import pytest

from adjust.models.approximate import MIN_INTERSECTION, approximate_heights, approximate_points
from adjust.models.survey import wrap

KNOWN = {"A": (1000.0, 2000.0), "B": (2500.0, 1500.0), "C": (1800.0, 300.0)}
TRUE = {"P": np.array([1500.0, 1100.0]), "Q": np.array([2200.0, 900.0])}
EVERY = {**{k: np.array(v) for k, v in KNOWN.items()}, **TRUE}


def bearing(a, b):
    d = EVERY[b] - EVERY[a]
    return float(np.arctan2(d[0], d[1]))


def distance(a, b):
    return float(np.linalg.norm(EVERY[b] - EVERY[a]))


def directions(station, targets, orientation=0.7):
    return station, {t: float(wrap(bearing(station, t) - orientation)) for t in targets}


def check(found, expected):
    for point, how in expected.items():
        xy, made = found[point]
        assert made == how
        assert np.allclose(xy, TRUE[point], rtol=0, atol=1e-8)


def test_polar_point_from_an_oriented_set_and_a_distance():
    found, missing = approximate_points(KNOWN, ["P"], direction_sets=[directions("A", ["B", "P"])],
                                        distances=[("A", "P", distance("A", "P"))])
    check(found, {"P": "polar point"})
    assert missing == []


def test_forward_intersection_of_two_rays():
    found, _ = approximate_points(KNOWN, ["P"], direction_sets=[directions("A", ["B", "P"]),
                                                                directions("C", ["A", "P"], 2.0)])
    check(found, {"P": "intersection"})


def test_resection_of_a_station_seeing_three_known_points():
    found, _ = approximate_points(KNOWN, ["P"], direction_sets=[directions("P", ["A", "B", "C"], -1.1)])
    check(found, {"P": "resection"})


def test_arcs_with_the_side_chosen_by_a_third_distance():
    found, _ = approximate_points(KNOWN, ["P"], distances=[("A", "P", distance("A", "P")),
                                                           ("B", "P", distance("B", "P")),
                                                           ("P", "C", distance("C", "P"))])
    check(found, {"P": "arcs"})


def test_two_arcs_alone_are_ambiguous_and_reported_missing():
    found, missing = approximate_points(KNOWN, ["P"], distances=[("A", "P", distance("A", "P")),
                                                                 ("B", "P", distance("B", "P"))])
    assert found == {} and missing == ["P"]


def test_angles_make_rays_and_an_azimuth_is_one():
    alpha = float(np.mod(bearing("A", "P") - bearing("A", "B"), 2 * np.pi))      # clockwise from B to P at A
    found, _ = approximate_points(KNOWN, ["P"], angles=[("A", "B", "P", alpha)],
                                  azimuths=[("C", "P", bearing("C", "P"))])
    check(found, {"P": "intersection"})


def test_a_traverse_is_found_point_by_point():
    # A → P → Q: sets at A (oriented on B) and at P (oriented by the back-sight to A), two legs
    found, missing = approximate_points(KNOWN, ["Q", "P"],
                                        direction_sets=[directions("A", ["B", "P"]), directions("P", ["A", "Q"], 1.3)],
                                        distances=[("A", "P", distance("A", "P")), ("P", "Q", distance("P", "Q"))])
    check(found, {"P": "polar point", "Q": "polar point"})
    assert missing == []


def test_the_back_sight_orients_a_new_points_own_set():
    # a ray reaches P from A (an azimuth); P's own set then sends rays back to its other targets: B → P
    found, _ = approximate_points(KNOWN, ["P"], azimuths=[("A", "P", bearing("A", "P"))],
                                  direction_sets=[directions("P", ["A", "B"], 0.4)])
    check(found, {"P": "intersection"})


def test_a_chain_hanging_from_new_points_is_built_in_a_local_frame():
    # angles measured at the new points P and Q only, and the base P–Q: no ray leaves a known point, and
    # neither P nor Q sees three known points; the frame on P–Q finds A and B, and the similarity moves it
    def angle(at, a, b):
        return (at, a, b, float(np.mod(bearing(at, b) - bearing(at, a), 2 * np.pi)))
    angles = [angle("P", "Q", "A"), angle("Q", "A", "P"), angle("P", "Q", "B"), angle("Q", "B", "P")]
    found, missing = approximate_points(KNOWN, ["P", "Q"], angles=angles, distances=[("P", "Q", distance("P", "Q"))])
    assert missing == []
    for point in ("P", "Q"):
        xy, how = found[point]
        assert how == "local frame and similarity transformation"
        assert np.allclose(xy, TRUE[point], rtol=0, atol=1e-6)


def test_unreachable_points_are_named():
    found, missing = approximate_points(KNOWN, ["P", "Q"], distances=[("A", "P", distance("A", "P"))])
    assert found == {} and missing == ["P", "Q"]


@pytest.mark.parametrize("share", [0.9, 1.1])
def test_rays_meeting_below_the_minimum_angle_make_no_intersection(share):
    theta = share * MIN_INTERSECTION         # the angle between the rays at P
    found, _ = approximate_points({"A": (0.0, 0.0), "B": (10.0, 0.0)}, ["P"],
                                  azimuths=[("A", "P", 0.0), ("B", "P", -theta)])
    assert (found == {}) == (share < 1)
    if found:
        assert np.allclose(found["P"][0], [0.0, 10.0 / np.tan(theta)], rtol=1e-12)


def test_heights_follow_levelled_lines_from_the_known_ones():
    lines = [("BM", "A", 1.5), ("B", "A", 0.25), ("C", "D", 2.0)]
    found, missing = approximate_heights({"BM": 100.0}, ["A", "B", "C", "D"], lines)
    assert found == {"A": 101.5, "B": 101.25}          # B − A = −0.25 inverted along the line B→A
    assert missing == ["C", "D"]                         # no line joins them to a known height


def test_a_free_levelling_network_starts_at_zero_from_its_first_point():
    found, missing = approximate_heights({}, ["A", "B", "C"], [("A", "B", 1.0), ("B", "C", -3.0)])
    assert found == {"A": 0.0, "B": 1.0, "C": -2.0} and missing == []
