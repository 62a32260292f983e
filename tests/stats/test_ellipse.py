"""Error ellipse: semi-axes, direction of the major axis, the article's principal directions."""

import numpy as np
import pytest

from adjust.stats.ellipse import error_ellipse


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


def test_confidence_scale_from_chi2_and_f_quantiles():
    from scipy.stats import chi2, f

    from adjust.stats.ellipse import confidence_scale
    assert np.isclose(confidence_scale(0.95), np.sqrt(chi2.ppf(0.95, 2)))          # 2.4477
    assert np.isclose(confidence_scale(0.3934693402873666), 1.0)                    # 1 − e^(−1/2): the 1σ ellipse
    assert np.isclose(confidence_scale(0.95, dof=7), np.sqrt(2 * f.ppf(0.95, 2, 7)))
    assert confidence_scale(0.95, dof=7) > confidence_scale(0.95)                   # σ0 estimated: wider
    assert np.isclose(confidence_scale(0.95, dof=10 ** 7), confidence_scale(0.95), rtol=1e-5)
    e = error_ellipse(np.diag([25.0, 4.0]), confidence=0.95)
    assert np.isclose(e["semi_major"], 5 * np.sqrt(chi2.ppf(0.95, 2))) and e["confidence"] == 0.95


def test_sigma_in_direction_is_the_articles_var_x_prime():
    # seed 000 §5: Var(x') = cos²θ Var(x) + 2 sinθ cosθ Cov + sin²θ Var(y)
    from adjust.stats.ellipse import pedal_curve, sigma_in_direction
    cov = np.array([[2688.792, -101.467], [-101.467, 30.287]])
    theta = np.radians(np.arange(0, 360, 7.5))
    expected = np.cos(theta) ** 2 * cov[0, 0] + 2 * np.sin(theta) * np.cos(theta) * cov[0, 1] \
        + np.sin(theta) ** 2 * cov[1, 1]
    assert np.allclose(sigma_in_direction(cov, theta) ** 2, expected)
    e = error_ellipse(cov)
    # its extremes are the principal axes, at the principal directions
    assert np.isclose(sigma_in_direction(cov, np.radians(e["angle_deg"])), e["semi_major"])
    assert np.isclose(sigma_in_direction(cov, np.radians(e["angle_deg"] + 90)), e["semi_minor"])
    curve = pedal_curve(cov, 721)
    radius = np.linalg.norm(curve, axis=1)
    assert np.isclose(radius.max(), e["semi_major"], rtol=1e-4) and np.isclose(radius.min(), e["semi_minor"],
                                                                                 rtol=1e-3)
    # the pedal curve of the ellipse touches it at the axes and lies outside elsewhere (the "glòbul")
    t = np.radians(e["angle_deg"])
    rot = np.array([[np.cos(t), -np.sin(t)], [np.sin(t), np.cos(t)]])
    local = curve @ rot
    inside = (local[:, 0] / e["semi_major"]) ** 2 + (local[:, 1] / e["semi_minor"]) ** 2
    assert np.all(inside >= 1 - 1e-9)


def test_station_estimate_offers_the_curve_and_directional_sigma(repo_root):
    import adjust
    station = adjust.solve(adjust.load(repo_root / "examples/barcelona_port.toml")).stations["mirador"]
    assert np.isclose(station.sigma_in_direction(0.0), station.sigma[0])
    assert np.isclose(station.sigma_in_direction(90.0), station.sigma[1])
    assert station.pedal_curve(points=9).shape == (9, 2)
    doc = station.to_dict()
    assert doc["ellipse_conf"]["confidence"] == 0.95 and doc["ellipse_conf_post"] is None


def test_stated_scale_is_the_larger_of_the_a_priori_and_a_posteriori_regions():
    from adjust.stats.ellipse import stated_scale
    from scipy import stats
    prior = np.sqrt(stats.chi2.ppf(0.95, 2))
    assert stated_scale(0.95) == (pytest.approx(prior), "a priori")          # r = 0
    assert stated_scale(0.95, 0, None) == (pytest.approx(prior), "a priori")
    # σ̂0 = σ0 on r = 4: √(2 F₂,₄) = 3.72 > 2.45, the a-posteriori region
    k, basis = stated_scale(0.95, 4, 1.0)
    assert basis == "a posteriori" and k == pytest.approx(np.sqrt(2 * stats.f.ppf(0.95, 2, 4)))
    # σ̂0 small on a large r: the a-priori region is the larger
    assert stated_scale(0.95, 200, 0.25)[1] == "a priori"
    k, basis = stated_scale(0.95, 200, 4.0)
    assert basis == "a posteriori" and k == pytest.approx(2 * np.sqrt(2 * stats.f.ppf(0.95, 2, 200)))
