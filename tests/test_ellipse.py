"""Error ellipse: semi-axes, direction of the major axis, the article's principal directions."""

import numpy as np
import pytest

from adjust.ellipse import error_ellipse


@pytest.mark.parametrize("angle", [-89.0, -45.0, -2.18, 0.0, 30.0, 89.9, 90.0])
def test_rotated_ellipse_is_recovered(angle):
    t = np.radians(angle)
    rot = np.array([[np.cos(t), -np.sin(t)], [np.sin(t), np.cos(t)]])
    cov = rot @ np.diag([25.0, 4.0]) @ rot.T
    e = error_ellipse(cov)
    assert np.isclose(e["semi_major"], 5.0) and np.isclose(e["semi_minor"], 2.0)
    assert -90 < e["angle_deg"] <= 90
    assert np.isclose(e["angle_deg"], angle if angle > -90 else angle + 180, atol=1e-9)


def test_agrees_with_the_articles_tan_2theta():
    # seed 000 §5: tan 2θ = 2 Cov / (Var x − Var y); example 1 gives −2.18° for the maximum
    cov = np.array([[2688.792, -101.467], [-101.467, 30.287]])
    theta = np.degrees(0.5 * np.arctan(2 * cov[0, 1] / (cov[0, 0] - cov[1, 1])))
    e = error_ellipse(cov)
    assert np.isclose(e["angle_deg"], theta) and round(e["angle_deg"], 2) == -2.18
    assert np.isclose(e["semi_major"] ** 2, 2692.659, atol=5e-4)
    assert np.isclose(e["semi_minor"] ** 2, 26.420, atol=5e-4)


def test_circle_has_equal_axes():
    e = error_ellipse(9 * np.eye(2))
    assert e["semi_major"] == e["semi_minor"] == 3.0
