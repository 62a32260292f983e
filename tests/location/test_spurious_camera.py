"""A projective photo whose rays bunch in two degrees, at a station started from another photo of it.

Station S0342 of the 1,200-photo benchmark (``benchmarks/large.py --photos 1200 --stations 600
--landmarks 3000 --seed 1``): photo P0700 (projective) sees five of its six landmarks within 2° and
the sixth 21° away; the station's start comes from photo P0701 (calibrated, Chasles), 26 m off.
Fitted linearly there, P0700's camera came out with c = −43 and κ 75° off, and Gauss-Newton went
to a spurious stationary point (c ≈ −5, landmark L0519 at the pole of tan(κ − θ), behind the
camera) where it ran a two-cycle for ever, and Ceres stopped at the same cost.
"""

from dataclasses import replace

import numpy as np
import pytest

import adjust
from adjust.location.initial import initial_camera, start_camera
from adjust.models import HorizontalPhoto
from helpers import need

LANDMARKS = [("L0050", [1523.38, 2900.63], 1.0), ("L0329", [938.75, 3398.4], 0.5),
             ("L0358", [1184.65, 1547.16], 3.0), ("L0376", [2846.3, 3491.85], 3.0),
             ("L0439", [1198.92, 1873.09], 1.0), ("L0519", [1935.89, 3855.67], 3.0),
             ("L0804", [1620.42, 3412.17], 0.5), ("L0991", [2020.9, 3592.81], 0.5),
             ("L1641", [2366.54, 3643.96], 1.0), ("L1666", [1798.61, 1300.79], 0.5),
             ("L1994", [2451.539, 3460.722], None), ("L2462", [1149.21, 3018.78], 2.0),
             ("L2693", [320.64, 3270.86], 0.5)]
PHOTOS = [{"id": "P0700", "station": "S0342", "sigma": 1.0, "camera": "projective",
           "u": {"L0329": -198.35, "L0376": -274.48, "L0519": 623.36, "L0804": -228.95, "L1994": -252.25,
                 "L2693": -278.08}},
          {"id": "P0701", "station": "S0342", "sigma": 0.8, "camera": "calibrated", "focal": 822.77, "u0": -33.1,
           "u": {"L0050": 116.08, "L0358": -248.92, "L0439": -172.7, "L0991": 585.45, "L1641": 755.8,
                 "L1666": -484.05, "L2462": 227.6}}]
TRUTH = np.array([3032.54394386, 3503.92505943])
START = np.array([3055.98758922, 3492.53839083])        # Chasles on photo P0701


@pytest.fixture
def problem():
    marks = [{"id": k, "xy": xy, "fixed": True} if s is None else {"id": k, "xy": xy, "sigma": s}
             for k, xy, s in LANDMARKS]
    return adjust.from_dict({"landmarks": marks, "photos": PHOTOS}, source="S0342")


def _photo(problem, pid):
    photo = next(p for p in problem.photos if p.id == pid)
    return photo, np.array([problem.landmarks[k].xy for k in photo.landmarks])


def test_the_check_names_a_mirrored_camera_and_a_landmark_behind_it():
    model = HorizontalPhoto(2)
    station, landmarks = np.zeros(2), (np.array([100.0, 0.0]), np.array([-100.0, 1.0]))
    assert model.check(station, [0.0], [1500.0, 0.0], landmarks[0], landmarks[0]) == []
    problems = model.check(station, [0.0], [-5.0, 0.0], *landmarks)
    assert problems[0] == (None, "principal distance c = -5 ≤ 0 (a mirrored camera)")
    assert problems[1][0] == 1 and "behind the camera" in problems[1][1]


def test_the_start_camera_is_a_camera(problem):
    photo, points = _photo(problem, "P0700")
    kappa, c, _ = initial_camera(photo, points, START)
    assert c < 0                                    # the linear fit: no camera
    kappa, c, u0 = start_camera(photo, points, START)
    assert c > 0 and HorizontalPhoto(len(points)).check(START, [kappa], [c, u0], *points) == []
    assert abs(np.degrees(np.angle(np.exp(1j * (kappa - np.radians(-182.72)))))) < 10     # truth −182.72°


def test_the_station_converges_from_its_start(problem):
    solution = adjust.solve(problem)
    assert np.hypot(*(solution.stations["S0342"].xy - TRUTH)) < 10


def test_a_spurious_solution_is_named(problem):
    adjustment, _ = adjust.build_adjustment(problem)
    photo, points = _photo(problem, "P0700")
    kappa, c, u0 = initial_camera(photo, points, START)         # the start before start_camera
    blocks = [replace(b, start=np.array([kappa])) if name == "photo:P0700:orientation"
              else replace(b, start=np.array([c, u0])) if name == "photo:P0700:interior" else b
              for name, b in adjustment.blocks.items()]
    bad = adjust.Adjustment(blocks, adjustment.groups, adjustment.sigma0)
    # plain Gauss-Newton circled the spurious point in a two-cycle for 50 iterations; relaxed (termination.relaxation)
    # it settles there, a stationary point that is no camera: the engine's domain check names it, and the
    # Solution built on such a point says so first (its caveat, test_a_converged_spurious_solution_is_a_warning)
    result = bad.solve()
    x = np.concatenate([result.value(name) for name in bad.columns])
    problems = bad.domain_problems(x)
    assert [group for group, _ in problems] == ["photo:P0700", "photo:P0700"]
    assert problems[0][1].startswith("principal distance c = -4.8") and "L0519" in problems[1][1] \
        and "behind the camera" in problems[1][1]


def test_a_converged_spurious_solution_is_a_warning(problem, monkeypatch):
    """Ceres' function tolerance stops at the spurious point of the small problem: the solution says so
    (the Solution's camera warnings, by the photo model's check)."""
    need("pyceres")
    import adjust.location.solver
    monkeypatch.setattr(adjust.location.solver, "start_camera", initial_camera)       # the start before the fix
    solution = adjust.solve(problem, backend="ceres", max_iterations=200)
    assert any(w.startswith("photo P0700: landmark(s) L0519 behind the camera") and "spurious solution" in w
               for w in solution.warnings)
    # never a plain answer: the caveat comes first in the report and is in the JSON's answer
    assert any(c.startswith("photo P0700: landmark(s) L0519 behind the camera") for c in solution.caveats["S0342"])
    assert "CAVEAT" in solution.summary().split("\nwhere")[0]
    assert solution.to_dict()["answer"]["stations"]["S0342"]["caveats"] == solution.caveats["S0342"]


@pytest.fixture
def one_photo(problem):
    """P0700 alone, its station given at the start of the two-photo problem (where its linear fit is c < 0)."""
    data = {"landmarks": [{"id": k, "xy": xy, "fixed": True} if s is None else {"id": k, "xy": xy, "sigma": s}
                          for k, xy, s in LANDMARKS if k in PHOTOS[0]["u"]],
            "stations": [{"id": "S0342", "xy0": START.tolist()}], "photos": PHOTOS[:1]}
    return adjust.from_dict(data, source="P0700")


def test_the_stacks_start_the_camera_by_the_same_rule(one_photo):
    """The stacks (numpy and compiled) take start_camera's camera where the linear fit is none: the single
    path's start, so the three paths iterate alike (tests/engine/test_termination.py)."""
    from adjust.location.stack import pack_stack
    adjustment, _ = adjust.build_adjustment(one_photo)
    kappa = adjustment.blocks["photo:P0700:orientation"].start
    interior = adjustment.blocks["photo:P0700:interior"].start
    assert interior[0] > 0
    for engine in ("numpy", "compiled"):
        stack, _ = pack_stack([one_photo], "projective", engine)
        assert np.allclose(stack.kappa[0], kappa, rtol=0, atol=1e-12), engine
        assert np.allclose(stack.interior[0], interior, rtol=1e-12), engine


def test_too_few_iterations_are_named_as_such(problem):
    """From the good start, 5 of the 7 iterations: the step is still shrinking and no model is out of its domain."""
    with pytest.raises(adjust.ConvergenceError, match="is still shrinking .*more iterations") as caught:
        adjust.solve(problem, max_iterations=5)
    assert "two-cycle" not in str(caught.value) and caught.value.problems == ()
    assert caught.value.blocks
