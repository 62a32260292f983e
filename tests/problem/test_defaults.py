"""The σ a problem leaves out (adjust.problem.defaults): how they are made, said, and measured."""

import importlib.util
import math

import numpy as np
import pytest

import adjust
from adjust.problem.defaults import IMAGE_SIGMA_ARCMIN, IMAGE_SIGMA_RAD, MAP_SIGMA_M, provisional_principal_distance
from helpers import fan_of_landmarks, image_coordinates


def _benchmark(repo_root):
    spec = importlib.util.spec_from_file_location("real_photos", repo_root / "benchmarks/real_photos.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def _data(camera="projective", n=7, **photo):
    landmarks = fan_of_landmarks(n, seed=3)
    u = image_coordinates((0.0, 0.0), landmarks, math.radians(60.0), 1500.0, 1000.0)
    entry = {"id": "p", "station": "s", "camera": camera, "u": {f"L{i}": float(v) for i, v in enumerate(u)}, **photo}
    return {"landmarks": [{"id": f"L{i}", "xy": xy.tolist()} for i, xy in enumerate(landmarks)], "photos": [entry]}


def test_a_projective_photo_without_sigma_gets_the_default_angle_times_its_resection_c():
    problem = adjust.from_dict(_data())
    photo = problem.photos[0]
    # exact u: the 1-D DLT's camera is the true one, c = 1500
    assert np.allclose(np.sqrt(photo.variances), 1500.0 * IMAGE_SIGMA_RAD, rtol=1e-8)
    assert photo.sigma_default.startswith(f"default {IMAGE_SIGMA_ARCMIN:g}′ of angle = 4.36 px at c = 1500 px")
    assert all(lm.sigma_default and np.array_equal(lm.covariance, MAP_SIGMA_M ** 2 * np.eye(2))
               for lm in problem.landmarks.values())


def test_a_calibrated_photo_scales_the_default_by_its_focal():
    photo = adjust.from_dict(_data("calibrated", focal=1200.0, u0=1000.0)).photos[0]
    assert np.allclose(np.sqrt(photo.variances), 1200.0 * IMAGE_SIGMA_RAD)
    assert "the given principal distance" in photo.sigma_default


def test_given_sigma_is_no_default():
    photo = adjust.from_dict(_data(sigma=2.0)).photos[0]
    assert photo.sigma_default == "" and np.all(photo.variances == 4.0)


def test_the_answer_lists_the_defaults_it_used():
    solution = adjust.solve(adjust.from_dict(_data()))
    doc = solution.to_dict()["answer"]["stations"]["s"]
    assert doc["defaults"] == solution.defaults and len(doc["defaults"]) == 2
    assert doc["defaults"][0].startswith("photo p: image σ default 10′") and "map σ default 5 m" in doc["defaults"][1]
    assert "σ defaults" in solution.summary().split("\nproblem")[0]


def test_no_resection_no_default():
    data = _data(n=4, camera="projective")
    with pytest.raises(adjust.ProblemError):           # four landmarks: refused before, and no DLT either
        adjust.from_dict(data)
    assert provisional_principal_distance(fan_of_landmarks(4), np.arange(4.0)) is None


def test_the_default_image_sigma_is_the_measured_median_rounded_up(repo_root):
    """IMAGE_SIGMA_ARCMIN = ⌈median over the real photos of the rms angular scatter at the stated positions⌉."""
    bench = _benchmark(repo_root)
    scatter = [math.degrees(bench.angular_scatter(case)[0]) * 60 for case in bench.load_cases().values()]
    assert len(scatter) == 9
    assert math.ceil(np.median(scatter)) == IMAGE_SIGMA_ARCMIN
    assert IMAGE_SIGMA_RAD == pytest.approx(math.radians(IMAGE_SIGMA_ARCMIN / 60))
