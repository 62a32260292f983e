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


def test_the_articles_direction_rule_warns(tmp_path, capsys):
    # AB parallel to CD (seed 000 §5): solvable, with a warning naming the pairs
    landmarks = np.array([[-800.0, 1500.0], [-200.0, 1400.0], [300.0, 2000.0], [1020.0, 1880.0], [100.0, 3000.0]])
    status, err = _run(capsys, _write(tmp_path, landmarks, [_photo(landmarks, kappa_deg=80)]))
    assert status == 0 and "the direction L0L1 is nearly that of L2L3" in err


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
    solution = adjust.solve(adjust.load(repo_root / "examples/aneto_aligned.toml"))
    assert solution.stations["picada"].ellipse["semi_major"] > 1000
    assert len(solution.warnings) >= 2


def test_article_examples_have_no_warnings(repo_root):
    for name in ("barcelona_port.toml", "barcelona_eixample.toml", "two_photos_one_station.toml"):
        assert adjust.solve(adjust.load(repo_root / "examples" / name)).warnings == [], name
