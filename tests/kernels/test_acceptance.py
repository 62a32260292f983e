"""The start-acceptance rule (adjust.kernels.acceptance): its median and the rule on a stack of one."""

import numpy as np
import pytest

from adjust.kernels.acceptance import accepts, expected_errors, finite_median, reprojection_scores
from helpers import fan_of_landmarks, image_coordinates


@pytest.mark.parametrize("values", [[3.0], [2.0, 1.0], [5.0, -1.0, 4.0, 4.0, 0.5], [1.0, 2.0, 3.0, 9.0],
                                    [1.0, np.nan, 2.0], [np.inf, 1.0, 2.0, -np.inf, 7.0]])
def test_finite_median_is_numpys_median_of_the_finite_values(values):
    values = np.array(values)
    expected = np.median(values[np.isfinite(values)])
    assert finite_median(np.vstack([values, values[::-1]])).tolist() == [expected, expected]
    assert np.isnan(finite_median(np.array([[np.nan, np.inf]])))[0]


def test_an_exact_camera_is_accepted_and_a_landmark_behind_is_not():
    station, kappa, c, u0 = np.array([10.0, -20.0]), 0.7, 1500.0, 5.0
    landmarks = fan_of_landmarks(6, station=station, heading_deg=np.degrees(kappa))
    u = image_coordinates(station, landmarks, kappa, c, u0)
    one = (station[None], np.array([kappa]), np.array([c]), np.array([u0]))
    behind, error = reprojection_scores(*one, landmarks[None], u[None])
    expected = expected_errors(*one[:3], landmarks[None], np.ones((1, 6)), np.zeros((1, 6, 2, 2)))
    assert behind[0] == 0 and error[0] < 1e-9 and expected[0] == 1.0 and accepts(behind, error, expected)[0]
    landmarks[2] = 2 * station - landmarks[2]                      # mirrored through the station: behind
    behind, _ = reprojection_scores(*one, landmarks[None], u[None])
    assert behind[0] == 1 and not accepts(behind, error, expected)[0]
    # the map noise carried into the image: σ_i² = Σ_u,ii + g_iᵀ Σ_P g_i > Σ_u,ii
    assert expected_errors(*one[:3], landmarks[None], np.ones((1, 6)), np.tile(9 * np.eye(2), (1, 6, 1, 1)))[0] > 1
