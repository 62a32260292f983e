"""Configurations that cannot work (exit 3, named) and weak ones (warnings, named)."""

import json

import numpy as np

import adjust
from adjust.cli import main
from helpers import fan_of_landmarks, image_coordinates, problem_dict


def _write(tmp_path, landmarks, photos, name="p.toml", sigma_map=1.0):
    data = problem_dict(landmarks, photos, sigma_map=sigma_map)
    path = tmp_path / name.replace(".toml", ".json")
    path.write_text(json.dumps(data))
    return path


def _photo(landmarks, station=(0.0, 0.0), kappa_deg=60.0, ids=None, pid="p", **extra):
    u = image_coordinates(np.asarray(station, float), landmarks, np.radians(kappa_deg), 1500.0, 300.0)
    ids = ids or [f"L{i}" for i in range(len(landmarks))]
    return {"id": pid, "station": "s", "sigma": 1.0, "u": {k: float(v) for k, v in zip(ids, u)}, **extra}


def _run(capsys, path, *args):
    status = main(["solve", str(path), "--quiet", *args])
    return status, capsys.readouterr().err


def test_coincident_landmarks_exit_3(tmp_path, capsys):
    landmarks = fan_of_landmarks(6)
    landmarks[4] = landmarks[2]
    status, err = _run(capsys, _write(tmp_path, landmarks, [_photo(landmarks)]))
    assert status == 3 and "landmarks L2 and L4 coincide on the map" in err and err.count("\n") == 1


def test_nearly_coincident_landmarks_warn(tmp_path, capsys):
    landmarks = fan_of_landmarks(7)
    landmarks[4] = landmarks[2] + [0.3, 0.0]
    status, err = _run(capsys, _write(tmp_path, landmarks, [_photo(landmarks)]))
    assert status == 0 and "landmarks L2 and L4 are only 0.3 m apart" in err


def test_all_landmarks_collinear_exit_3(tmp_path, capsys):
    landmarks = np.column_stack([np.linspace(-2000, 2000, 6), np.full(6, 3000.0)])
    status, err = _run(capsys, _write(tmp_path, landmarks, [_photo(landmarks, kappa_deg=90)]))
    assert status == 3 and "are on one line" in err and "L0, L1, L2, L3, L4, L5" in err


def test_four_collinear_landmarks_of_five_exit_3(tmp_path, capsys):
    landmarks = np.array([[-1500.0, 2000.0], [-500.0, 2000.0], [400.0, 2000.0], [1300.0, 2000.0], [200.0, 3500.0]])
    status, err = _run(capsys, _write(tmp_path, landmarks, [_photo(landmarks, kappa_deg=90)]))
    assert status == 3 and "landmarks L0, L1, L2, L3 are collinear" in err


def test_the_articles_direction_rule_is_named_when_the_station_is_weak(tmp_path, capsys):
    # AB parallel to CD (seed 000 §5): solvable, the ellipse is large, and the parallel pairs are named
    landmarks = np.array([[-800.0, 1500.0], [-200.0, 1400.0], [300.0, 2000.0], [1020.0, 1880.0], [100.0, 3000.0]])
    status, err = _run(capsys, _write(tmp_path, landmarks, [_photo(landmarks, kappa_deg=80)]))
    assert status == 0 and "station s is poorly determined" in err
    assert "the directions L0L1 ∥ L2L3 are nearly parallel" in err


def test_warnings_do_not_depend_on_the_order_of_the_landmarks(repo_root):
    from itertools import permutations
    base = adjust.load(repo_root / "examples/barcelona_eixample.toml")
    photo = base.photos[0]
    for order in list(permutations(range(5)))[::6]:
        keys = [photo.landmarks[i] for i in order]
        data = {"landmarks": [{"id": k, "xy": base.landmarks[k].xy.tolist(), "sigma": 3.0} for k in keys],
                "photos": [{"id": "p", "station": "s", "sigma": 4.88,
                            "u": {k: float(photo.u[photo.landmarks.index(k)]) for k in keys}}]}
        assert adjust.solve(adjust.from_dict(data)).warnings == [], keys


def test_calibrated_photo_on_its_danger_circle_exit_3(tmp_path, capsys):
    # three landmarks and the station on one circle: every point of the circle sees them alike
    angles = np.radians([20.0, 75.0, 140.0, 250.0])
    circle = 1500.0 * np.column_stack([np.cos(angles), np.sin(angles)])
    station, landmarks = circle[3], circle[:3]
    d = landmarks - station
    kappa = np.arctan2(*d.mean(axis=0)[::-1])
    u = 300.0 + 1500.0 * np.tan(kappa - np.arctan2(d[:, 1], d[:, 0]))
    data = problem_dict(landmarks, [{"id": "p", "station": "s", "camera": "calibrated", "focal": 1500.0, "u0": 300.0,
                                     "sigma": 1.0, "u": {f"L{i}": float(v) for i, v in enumerate(u)}}],
                        stations=[{"id": "s", "xy0": (station + [5.0, -3.0]).tolist()}])
    path = tmp_path / "circle.json"
    path.write_text(json.dumps(data))
    status, err = _run(capsys, path)
    assert status == 3 and "danger circle" in err and err.count("\n") == 1


def test_vce_without_redundancy_solves_and_says_so(repo_root, capsys):
    status, err = _run(capsys, repo_root / "examples/barcelona_port.toml", "--vce")
    assert status == 0 and "vce ignored: no variance component can be estimated" in err and "-0.00" not in err


def test_station_on_a_landmark_exit_3(tmp_path, capsys):
    landmarks = np.vstack([fan_of_landmarks(7), [[0.0, 0.0]]])
    photo = _photo(landmarks[:7])
    photo["u"]["L7"] = 500.0
    status, err = _run(capsys, _write(tmp_path, landmarks, [photo]))
    assert status == 3 and "station 's' coincides with landmark L7" in err


def test_a_photo_whose_landmarks_do_not_determine_its_camera_exit_3(tmp_path, capsys):
    # photo q sees four landmarks on one ray from the station: its κ, c, u0 are not determined
    landmarks = np.vstack([fan_of_landmarks(6), [[300.0 * k, 400.0 * k] for k in (1, 2, 3, 4)]])
    first = _photo(landmarks[:6])
    ray = {"id": "q", "station": "s", "sigma": 1.0, "u": {f"L{i}": 700.0 for i in range(6, 10)}}
    status, err = _run(capsys, _write(tmp_path, landmarks, [first, ray]))
    assert status == 3 and "normal matrix is singular (condition number" in err
    assert "photo:q" in err and "aligned" in err


def test_aneto_like_example_solves_with_warnings(repo_root, capsys):
    status, err = _run(capsys, repo_root / "examples/aneto_aligned.toml")
    assert status == 0
    assert "landmarks P1, P2, P3, P4, P5 are nearly aligned" in err
    assert "station picada is poorly determined" in err
    assert "the normal matrix is ill-conditioned (condition number" in err
    solution = adjust.solve(adjust.load(repo_root / "examples/aneto_aligned.toml"))
    assert solution.stations["picada"].ellipse["semi_major"] > 1000
    assert len(solution.warnings) >= 2


def test_article_examples_have_no_warnings(repo_root):
    for name in ("barcelona_port.toml", "barcelona_eixample.toml", "two_photos_one_station.toml"):
        assert adjust.solve(adjust.load(repo_root / "examples" / name)).warnings == [], name


def test_close_pairs_are_the_same_among_all_pairs_and_by_the_k_d_tree(monkeypatch):
    # 300 landmarks with pairs at, just inside and just outside the warning distance: the brute-force
    # candidates (≤ ALL_PAIRS points) and the k-d tree's (more) lead to the same warnings, in the same order
    from adjust.location import configuration
    from adjust.location.configuration import check_problem

    landmarks = fan_of_landmarks(300, seed=5)
    extent = float(np.max(np.ptp(landmarks, axis=0)))
    for k, factor in ((10, 0.5), (40, 0.999999), (70, 1.0), (100, 1.000001), (130, 0.01)):
        landmarks[k + 1] = landmarks[k] + [configuration.NEAR_POINT * extent * factor, 0.0]
    extent = float(np.max(np.ptp(landmarks, axis=0)))
    problem = adjust.from_dict(problem_dict(landmarks, [_photo(landmarks)]), source="pairs")
    found = {}
    for limit in (10 ** 6, 10):
        monkeypatch.setattr(configuration, "ALL_PAIRS", limit)
        found[limit] = [w for w in check_problem(problem) if "apart on the map" in w]
    assert found[10 ** 6] == found[10] and len(found[10]) >= 3
