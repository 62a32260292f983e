"""Initial values: subsets, sources, failures."""

import numpy as np
import pytest

import adjust
from adjust.errors import SolveError
from adjust.location.initial import initial_station, subsets
from helpers import fan_of_landmarks, image_coordinates, problem_dict


def test_all_subsets_below_the_limit_and_a_seeded_sample_above():
    assert len(subsets(8, 5)) == 56
    big = subsets(30, 5, limit=300)
    assert len(big) == 300 and big == subsets(30, 5, limit=300)
    assert all(len(set(s)) == 5 for s in big)


def test_projective_photo_with_more_landmarks_starts_from_chasles():
    station = np.array([10.0, 20.0])
    landmarks = fan_of_landmarks(9, station=station)
    u = image_coordinates(station, landmarks, np.radians(60), 1500.0, 400.0)
    problem = adjust.from_dict(problem_dict(landmarks, [{"id": "p", "station": "s", "sigma": 1.0,
                                                        "u": {f"L{i}": float(v) for i, v in enumerate(u)}}]))
    xy, source = initial_station(problem, "s")
    assert source == "chasles (photo p)" and np.allclose(xy, station, atol=1e-6)


def test_a_blunder_does_not_spoil_the_start():
    station = np.zeros(2)
    landmarks = fan_of_landmarks(8, station=station, seed=3)
    u = image_coordinates(station, landmarks, np.radians(60), 1500.0, 400.0)
    u[2] += 80.0  # one grossly wrong image coordinate
    problem = adjust.from_dict(problem_dict(landmarks, [{"id": "p", "station": "s", "sigma": 1.0,
                                                        "u": {f"L{i}": float(v) for i, v in enumerate(u)}}]))
    xy, _ = initial_station(problem, "s")
    # a five-subset without L2 fits the other seven exactly: median error 0
    assert np.linalg.norm(xy) < 1e-6


def test_no_usable_configuration_asks_for_xy0():
    landmarks = np.column_stack([np.linspace(0, 4000, 5), np.full(5, 3000.0)])
    u = image_coordinates(np.zeros(2), landmarks, np.radians(60), 1000.0, 0.0)
    problem = adjust.from_dict(problem_dict(landmarks, [{"id": "p", "station": "s", "sigma": 1.0,
                                                        "u": {f"L{i}": float(v) for i, v in enumerate(u)}}]))
    with pytest.raises(SolveError, match="give \\[\\[stations\\]\\] xy0"):
        initial_station(problem, "s")
