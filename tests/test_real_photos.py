"""The real-photo benchmark (benchmarks/real_photos.py) as a regression: the promise of the stated region.

The nine photos of examples/real_photos solved as a user gives them, with σ left out (the defaults),
and the real Nürnberg photo through its EXIF: the stated 95 % region must hold the true camera position
in at least 9 of the 10, every miss must carry a caveat, and the mean error over the nine must stay below
the peer's (docs/validation.md, "Real photos").
"""

import importlib.util

import numpy as np
import pytest

import adjust


@pytest.fixture(scope="module")
def bench():
    """benchmarks/real_photos.py as a module."""
    from pathlib import Path
    root = Path(__file__).resolve().parent.parent
    spec = importlib.util.spec_from_file_location("real_photos", root / "benchmarks/real_photos.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


@pytest.fixture(scope="module")
def rows(bench):
    return [(c, n, r) for c, n, r in bench.run(configurations=("defaults",))]


def _ten(rows):
    """The nine photographer cases from u alone and the Nürnberg photo through its EXIF (Frankfurt's and
    Osterhofen's are extra)."""
    return [r for c, n, r in rows if c == "defaults" or (c, n) == ("defaults, EXIF", "nurnberg")]


def test_every_case_is_solved(rows):
    assert len(rows) == 12 and len(_ten(rows)) == 10 and not [r for _, _, r in rows if "failed" in r]


def test_the_stated_region_holds_the_truth_in_nine_of_ten_and_no_miss_is_silent(rows):
    assert sum(r["holds"] for r in _ten(rows)) >= 9
    assert all(r["caveats"] for _, _, r in rows if not r["holds"])


def test_the_mean_error_is_below_the_peers(rows):
    nine = [r for c, _, r in rows if c == "defaults"]
    assert len(nine) == 9
    assert np.mean([r["error_m"] for r in nine]) < np.mean([r["peer_error_m"] for r in nine]) == pytest.approx(528.4, abs=0.1)


def test_the_exif_calibrated_nurnberg_photo_is_within_25_m_with_the_truth_inside(rows):
    (row,) = [r for c, n, r in rows if (c, n) == ("defaults, EXIF", "nurnberg")]
    assert row["error_m"] < 25 and row["holds"] and row["redundancy"] == 3


def test_the_exif_calibrated_frankfurt_photo_holds_the_truth(rows):
    """The issue's case of 45 m off with the truth at M² 48.7 (c held at the EXIF value): c now a prior."""
    (row,) = [r for c, n, r in rows if (c, n) == ("defaults, EXIF", "frankfurt")]
    assert row["holds"] and row["m2"] < 3 and row["error_m"] < 60


def test_osterhofen_calibrated_through_its_exif_is_no_plain_answer(rows):
    """The issue's case of a calibrated real photo 2.34 km off with a landmark behind the camera and exit 0: the
    answer now says first that a landmark is behind the camera, and why else it cannot be trusted."""
    (row,) = [r for c, n, r in rows if (c, n) == ("defaults, EXIF", "osterhofen")]
    assert row["error_m"] > 2000
    texts = row["caveat_text"]
    assert any("behind the camera" in c for c in texts) and any("GPSImgDirection" in c for c in texts)
    assert {"global test", "camera", "EXIF"} <= set(row["caveats"])



def test_every_mountain_photo_solves_as_a_frame_camera_with_its_principal_point_at_the_centre(bench):
    """u, v and heights, σ left out: the photo named, its principal point is (W/2, H/2) ± 2 % W and c estimated.
    Free, (c, u0, v0) with pitch are near-singular on distant summits: two of the six did not converge."""
    rows = bench.run(configurations=("frame",))
    frame = [(n, r) for c, n, r in rows if c == "frame"]
    assert [n for n, _ in frame] == list(bench.FRAME_CASES)
    assert not [n for n, r in frame if "failed" in r]
    assert sum(r["holds"] for _, r in frame) >= 4


def test_a_dlt_principal_distance_no_lens_has_is_no_scale_for_the_default_sigma(bench):
    """brevent3's seven summits: the 3-D DLT's c (≈ 32 px on a 1000 px photo) would spread them over ≈ 170°;
    the default σ takes the 1-D DLT's c of u alone instead (838 px), within 10 % of the c fitted at the true position
    (779 px, the principal point at the centre): a scale for σ, which moves σ̂0 by as much and no region."""
    from adjust.models.space_resection import dlt_frame
    from adjust.problem.defaults import FIELD_OF_VIEW_DEG, provisional_principal_distance

    case = bench.load_cases()["brevent3"]
    data, photo = bench.problem_of("brevent3", case, "frame")
    problem = adjust.from_dict(data, base=photo.parent)
    p = problem.photos[0]
    points = np.array([[*problem.landmarks[k].xy, problem.landmarks[k].z] for k in p.landmarks])
    c_dlt = dlt_frame(points, np.column_stack([p.u, p.v]))[2][0]
    extent = max(np.ptp(p.u), np.ptp(p.v))
    assert np.degrees(2 * np.arctan(extent / (2 * abs(c_dlt)))) > FIELD_OF_VIEW_DEG[1]
    c = provisional_principal_distance(points, p.u, p.v)
    assert c == pytest.approx(provisional_principal_distance(points[:, :2], p.u))
    assert abs(c / 779.0 - 1) < 0.10
