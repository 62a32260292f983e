"""Swapped and implausible coordinates (adjust/problem/crs.py, adjust/location/solver.py): ``lonlat = [lat, lon]``
is caught and named; ``latlon = [lat, lon]`` is its explicit alternative; a station farther from its landmarks
than a photo could see is a warning."""

import json
import tomllib

import numpy as np
import pytest

import adjust
from adjust.cli import main


@pytest.fixture
def lonlat_example(repo_root):
    with open(repo_root / "examples" / "barcelona_port_lonlat.toml", "rb") as handle:
        return tomllib.load(handle)


def test_lat_lon_given_as_lonlat_is_an_input_error_naming_the_swap(lonlat_example):
    """Was: exit 0 with the camera near the Kenya–Somalia border and only a 'mirrored image' warning."""
    truth = adjust.solve(adjust.from_dict(lonlat_example, "right.toml"))
    for landmark in lonlat_example["landmarks"]:
        landmark["lonlat"] = landmark["lonlat"][::-1]
    with pytest.raises(adjust.ProblemError, match=r"look like \[lat, lon\].*latlon = \[lat, lon\]") as caught:
        adjust.solve(adjust.from_dict(lonlat_example, "swapped.toml"))
    lon, lat = truth.problem.georeference.lonlat(truth.stations["mirador"].xy)[0]
    assert f"lon {lon:.6f}, lat {lat:.6f}" in str(caught.value)     # where the station is, read the right way


def test_the_command_line_exits_2_with_one_line(capsys, tmp_path, lonlat_example):
    for landmark in lonlat_example["landmarks"]:
        landmark["lonlat"] = landmark["lonlat"][::-1]
    path = tmp_path / "swapped.json"
    path.write_text(json.dumps(lonlat_example))
    assert main(["solve", str(path), "--quiet"]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "[lat, lon]" in err


def test_latlon_is_the_explicit_alternative(lonlat_example):
    expected = adjust.solve(adjust.from_dict(lonlat_example)).stations["mirador"].xy
    for landmark in lonlat_example["landmarks"]:
        landmark["latlon"] = landmark.pop("lonlat")[::-1]
    assert np.array_equal(adjust.solve(adjust.from_dict(lonlat_example)).stations["mirador"].xy, expected)
    landmark = lonlat_example["landmarks"][0]
    landmark["lonlat"] = landmark["latlon"][::-1]
    with pytest.raises(adjust.ProblemError, match="give one of xy, lonlat or latlon"):
        adjust.from_dict(lonlat_example)


def test_a_latitude_out_of_range_names_the_order(lonlat_example):
    lonlat_example["landmarks"][0]["latlon"] = [120.0, 2.0]
    del lonlat_example["landmarks"][0]["lonlat"]
    with pytest.raises(adjust.ProblemError, match=r"latlon\[0\].*\[lat, lon\]"):
        adjust.from_dict(lonlat_example)


def test_a_station_beyond_sight_of_its_landmarks_is_a_warning():
    # the article's example 1 scaled by 100: the station is ~190 km from its nearest landmark
    data = {"landmarks": [{"id": k, "xy": [100 * x, 100 * y], "sigma": 300.0} for k, (x, y) in
                          {"A": (-2691.0, -1631.0), "B": (-1514.0, -1605.0), "C": (-754.0, -1834.0),
                           "D": (-2844.0, -2058.0), "E": (-2305.0, -2431.0)}.items()],
            "photos": [{"id": "p", "station": "m", "sigma": 2.0,
                        "u": {"A": 66.0, "B": 216.0, "C": 401.0, "D": 757.0, "E": 1044.0}}]}
    solution = adjust.solve(adjust.from_dict(data))
    assert any("farther than a photo shows landmarks (100 km)" in w for w in solution.warnings)
    assert not any("farther" in w for w in adjust.solve(adjust.from_dict(data), max_sight=500e3).warnings)
    with pytest.raises(adjust.ProblemError, match="max_sight"):
        adjust.solve(adjust.from_dict(data), max_sight=-1)
