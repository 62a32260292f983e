"""Problem files: parsing, validation, and one clear message per kind of bad input."""

import json

import numpy as np
import pytest

import adjust
from adjust.errors import ProblemError
from helpers import GOOD




def write(tmp_path, text, name="problem.toml"):
    path = tmp_path / name
    path.write_text(text)
    return path


def test_good_file_loads(tmp_path):
    problem = adjust.load(write(tmp_path, GOOD))
    assert problem.title == "t" and problem.sigma0 == 1.0
    assert problem.landmarks["C"].fixed
    assert np.allclose(problem.landmarks["B"].covariance, [[4, 1], [1, 9]])
    assert np.allclose(problem.landmarks["A"].covariance, 9 * np.eye(2))
    (photo,) = problem.photos
    assert photo.landmarks == ("A", "B", "C", "D", "E") and photo.camera == "projective"
    assert np.allclose(photo.covariance, 4 * np.eye(5))
    assert set(problem.stations) == {"S"}
    assert problem.landmarks["A"].name == "" and photo.name == ""


def test_names_are_kept(tmp_path):
    text = GOOD.replace('id = "A"', 'id = "A"\nname = "the tower"').replace(
        'station = "S"', 'station = "S"\nname = "from the hill"') + '[[stations]]\nid = "S"\nname = "the hill"\n'
    problem = adjust.load(write(tmp_path, text))
    assert problem.landmarks["A"].name == "the tower" and problem.photos[0].name == "from the hill"
    assert problem.stations["S"].name == "the hill"


def test_json_with_the_same_structure(tmp_path):
    import tomllib
    data = tomllib.loads(GOOD)
    problem = adjust.load(write(tmp_path, json.dumps(data), "problem.json"))
    assert problem.photos[0].u.tolist() == [100.0, 300.0, 520.0, 800.0, 1100.0]


def test_photo_covariance_in_the_order_of_the_u_keys(tmp_path):
    text = GOOD.replace("sigma = 2.0\nu =", "cov = [[4,1,0,0,0],[1,4,0,0,0],[0,0,4,0,0],[0,0,0,4,0],[0,0,0,0,4]]\nu =")
    photo = adjust.load(write(tmp_path, text)).photos[0]
    assert photo.covariance[0, 1] == 1.0


BAD = [
    # (what, replace this, with this, message must contain)
    ("unknown landmark id", "E = 1100.0 }", "E = 1100.0, Z = 5.0 }", "photos[0].u.Z: unknown landmark 'Z'"),
    ("missing field", 'xy = [300.0, 1100.0]\n', "", "landmarks[1]: missing field 'xy'"),
    ("non-numeric value", "A = 100.0", 'A = "left"', "photos[0].u.A: expected a number, got 'left'"),
    ("non-numeric coordinate", "xy = [0.0, 1000.0]", 'xy = [0.0, "north"]', "landmarks[0].xy[1]: expected a number"),
    ("wrong length", "xy = [0.0, 1000.0]", "xy = [0.0]", "landmarks[0].xy: expected a list of 2 numbers"),
    ("too few landmarks (4 for a projective photo)", ", E = 1100.0 }", " }", "station 'S' is not determined"),
    ("far too few landmarks", ", D = 800.0, E = 1100.0 }", " }", "photos[0].u: 3 landmarks give 3 image coordinates: a projective camera needs at least 4"),
    ("negative sigma", "sigma = 2.0\nu", "sigma = -2.0\nu", "photos[0].sigma: must be positive"),
    ("not positive definite", "cov = [[4.0, 1.0], [1.0, 9.0]]", "cov = [[4.0, 7.0], [7.0, 9.0]]",
     "landmarks[1].cov: covariance matrix is not positive definite"),
    ("not symmetric", "cov = [[4.0, 1.0], [1.0, 9.0]]", "cov = [[4.0, 1.0], [0.0, 9.0]]",
     "landmarks[1].cov: covariance matrix is not symmetric"),
    ("duplicate id", 'id = "B"', 'id = "A"', "landmarks[1].id: duplicate landmark id 'A'"),
    ("unknown field", 'title = "t"', 'title = "t"\nsigam0 = 2', "problem.sigam0: unknown field"),
    ("two stochastic models", "sigma = 3.0\n[[landmarks]]\nid = \"B\"", "sigma = 3.0\nfixed = true\n[[landmarks]]\nid = \"B\"",
     "landmarks[0]: give only one of sigma / fixed"),
    ("bad camera", 'station = "S"', 'station = "S"\ncamera = "pinhole"', "photos[0].camera: expected 'projective', 'calibrated' or 'frame'"),
    ("calibrated without focal", 'station = "S"', 'station = "S"\ncamera = "calibrated"\nu0 = 500.0',
     "photos[0]: missing field 'focal'"),
    ("focal on a projective camera", 'station = "S"', 'station = "S"\nfocal = 1000.0',
     "photos[0].focal: only a calibrated or frame camera takes focal and u0"),
    ("misspelt photos", "[[photos]]", "[[photoz]]", "problem.photoz: unknown field"),
    ("invalid TOML", "xy = [0.0, 1000.0]", "xy = [0.0, 1000.0", "invalid TOML"),
    ("camera not a string", 'station = "S"', 'station = "S"\ncamera = ["projective"]', "photos[0].camera: expected"),
    ("stations not an array", 'title = "t"', 'title = "t"\nstations = 5', "stations: expected an array of tables"),
    ("station no photo uses", 'title = "t"', 'title = "t"\n[[stations]]\nid = "s"\nxy0 = [0.0, 0.0]',
     "stations[0].id: no photo and no observation uses station 's' (the photos name 'S')"),
    ("landmark name not a string", 'id = "B"', 'id = "B"\nname = 7', "landmarks[1].name: expected a string, got 7"),
    ("photo name not a string", 'station = "S"', 'station = "S"\nname = ["p"]', "photos[0].name: expected a string"),
]


@pytest.mark.parametrize("what, old, new, message", BAD, ids=[b[0] for b in BAD])
def test_bad_input_names_file_and_field(tmp_path, what, old, new, message):
    assert old in GOOD, what
    path = write(tmp_path, GOOD.replace(old, new, 1))
    with pytest.raises(ProblemError) as info:
        adjust.load(path)
    text = str(info.value)
    assert text.startswith(str(path)), text
    assert message in text, text
    assert "\n" not in text


def test_missing_file(tmp_path):
    with pytest.raises(ProblemError, match="no such file"):
        adjust.load(tmp_path / "nothing.toml")


def test_invalid_json(tmp_path):
    with pytest.raises(ProblemError, match=r"problem\.json: invalid JSON"):
        adjust.load(write(tmp_path, "{landmarks: ", "problem.json"))


def test_binary_file(tmp_path):
    path = tmp_path / "photo.toml"
    path.write_bytes(b"\xff\xd8\xff\xe0 not a problem")
    with pytest.raises(ProblemError, match="not a text file"):
        adjust.load(path)


# ------------------------------------------------------------------ [[landmark_covariance]]
JOINT = GOOD.replace("sigma = 3.0\n[[landmarks]]\nid = \"B\"", "[[landmarks]]\nid = \"B\"", 1).replace(
    "xy = [1000.0, 600.0]\nsigma = 3.0", "xy = [1000.0, 600.0]", 1) + """
[[landmark_covariance]]
ids = ["A", "D"]
cov = [[9.0, 0.0, 4.0, 0.0], [0.0, 9.0, 0.0, 4.0], [4.0, 0.0, 9.0, 0.0], [0.0, 4.0, 0.0, 9.0]]
"""


def test_landmark_covariance_block_loads(tmp_path):
    problem = adjust.load(write(tmp_path, JOINT))
    block = problem.landmark_covariances[0]
    assert block.ids == ("A", "D") and block.name == "landmark_covariance[0]"
    assert block.covariance[0, 2] == 4.0
    # each landmark carries its marginal 2×2 block
    assert np.array_equal(problem.landmarks["D"].covariance, 9.0 * np.eye(2))
    assert not problem.landmarks["A"].fixed


BAD_JOINT = [
    ("own sigma as well", 'xy = [0.0, 1000.0]\n', 'xy = [0.0, 1000.0]\nsigma = 2.0\n',
     "landmarks[0].sigma: landmark 'A' has its covariance in landmark_covariance[0]"),
    ("unknown id", 'ids = ["A", "D"]', 'ids = ["A", "D", "Q"]', "landmark_covariance[0].ids[2]: unknown landmark 'Q'"),
    ("listed twice", 'ids = ["A", "D"]', 'ids = ["A", "A"]', "landmark_covariance[0].ids[1]: landmark 'A' is already"),
    ("wrong size", "cov = [[9.0, 0.0, 4.0, 0.0], [0.0, 9.0, 0.0, 4.0], [4.0, 0.0, 9.0, 0.0], [0.0, 4.0, 0.0, 9.0]]",
     "cov = [[9.0, 0.0], [0.0, 9.0]]", "landmark_covariance[0].cov: expected a 4×4 matrix"),
    ("not positive definite", "[4.0, 0.0, 9.0, 0.0]", "[12.0, 0.0, 9.0, 0.0]",
     "landmark_covariance[0].cov: covariance matrix is not symmetric"),
    ("indefinite", "[[9.0, 0.0, 4.0, 0.0], [0.0, 9.0, 0.0, 4.0], [4.0, 0.0, 9.0, 0.0]",
     "[[9.0, 0.0, 12.0, 0.0], [0.0, 9.0, 0.0, 4.0], [12.0, 0.0, 9.0, 0.0]",
     "landmark_covariance[0].cov: covariance matrix is not positive definite"),
    ("empty ids", 'ids = ["A", "D"]', "ids = []", "landmark_covariance[0].ids: expected a non-empty list"),
    ("unknown field", 'ids = ["A", "D"]', 'ids = ["A", "D"]\nsigma = 2.0', "landmark_covariance[0].sigma: unknown field"),
]


@pytest.mark.parametrize("what, old, new, message", BAD_JOINT, ids=[b[0] for b in BAD_JOINT])
def test_bad_landmark_covariance_names_the_block(tmp_path, what, old, new, message):
    assert old in JOINT, what
    path = write(tmp_path, JOINT.replace(old, new, 1))
    with pytest.raises(ProblemError) as info:
        adjust.load(path)
    assert message in str(info.value) and str(info.value).startswith(str(path)), str(info.value)


def test_landmark_missing_from_every_covariance_gets_the_default_sigma(tmp_path):
    from adjust.problem.defaults import MAP_SIGMA_M
    text = JOINT.replace('ids = ["A", "D"]', 'ids = ["D"]').replace(
        "cov = [[9.0, 0.0, 4.0, 0.0], [0.0, 9.0, 0.0, 4.0], [4.0, 0.0, 9.0, 0.0], [0.0, 4.0, 0.0, 9.0]]",
        "cov = [[9.0, 0.0], [0.0, 9.0]]")
    problem = adjust.load(write(tmp_path, text))
    assert problem.landmarks["A"].sigma_default and not problem.landmarks["D"].sigma_default
    assert np.array_equal(problem.landmarks["A"].covariance, MAP_SIGMA_M ** 2 * np.eye(2))


