"""Cross-ratio observations: values, propagated covariance, pencil model and its Jacobian."""

import numpy as np
import pytest

import reference as ref
from adjust.engine.model import numerical_jacobian
from adjust.models import PencilCrossRatio, cross_ratio, image_cross_ratios
from adjust.models.cross_ratio import cross_ratio_jacobian
from helpers import fan_of_landmarks, image_coordinates

FD_RTOL = 1e-6  # as in test_photo1d: ≥ 10× the central-difference error


def test_article_cross_ratios_of_example_1():
    (r, s), _ = image_cross_ratios(ref.EXAMPLE1_U, np.eye(5))
    assert abs(r - ref.EXAMPLE1["r"][0]) <= ref.EXAMPLE1["r"][1] / 2
    assert abs(s - ref.EXAMPLE1["s"][0]) <= ref.EXAMPLE1["s"][1] / 2


def test_article_cross_ratios_of_example_2():
    (r, s), _ = image_cross_ratios(ref.EXAMPLE2_U, np.eye(5))
    assert abs(r - ref.EXAMPLE2["r"][0]) <= ref.EXAMPLE2["r"][1] / 2
    assert abs(s - ref.EXAMPLE2["s"][0]) <= ref.EXAMPLE2["s"][1] / 2


def test_propagated_covariance_equals_the_articles_formulas():
    # seed 000 §4: Var(r)/r², Var(s)/s², Cov(r,s)/(rs) for independent image coordinates
    a, b, c, d, e = ref.EXAMPLE1_U
    ab, ac, ad, ae, bc, bd, be, cd, ce = b - a, c - a, d - a, e - a, c - b, d - b, e - b, d - c, e - c
    vf = ref.EXAMPLE1_SIGMA_U ** 2
    vrr = ((cd / (ac * ad)) ** 2 + (cd / (bc * bd)) ** 2 + (ab / (ac * bc)) ** 2 + (ab / (ad * bd)) ** 2) * vf
    vss = ((ce / (ac * ae)) ** 2 + (ce / (bc * be)) ** 2 + (ab / (ac * bc)) ** 2 + (ab / (ae * be)) ** 2) * vf
    crs = (cd * ce / (ac ** 2 * ad * ae) + cd * ce / (bc ** 2 * bd * be) + ab ** 2 / (ac * bc) ** 2) * vf
    (r, s), cov = image_cross_ratios(ref.EXAMPLE1_U, vf * np.eye(5))
    assert np.allclose(cov, [[vrr * r * r, crs * r * s], [crs * r * s, vss * s * s]], rtol=1e-12)


def test_cross_ratio_jacobian_matches_finite_differences():
    u = np.array([12.0, 250.0, 431.0, 700.0, 1011.0, 1300.0])
    values, gradient = cross_ratio_jacobian(u)
    h = 1e-4
    numeric = np.column_stack([(cross_ratio_jacobian(u + h * e)[0] - cross_ratio_jacobian(u - h * e)[0]) / (2 * h)
                               for e in np.eye(6)])
    # central differences: truncation ~ h² times the third derivative, about 1e-8·|r|/AB³ here
    assert np.allclose(gradient, numeric, rtol=1e-7, atol=1e-12)
    assert np.all(np.sign(gradient[0, :4]) == np.sign(numeric[0, :4]))


def test_propagated_covariance_matches_finite_differences_with_correlations():
    rng = np.random.default_rng(0)
    u = np.sort(rng.uniform(0, 1000, 7))
    root = rng.normal(size=(7, 7))
    cov_u = root @ root.T + 7 * np.eye(7)
    _, cov = image_cross_ratios(u, cov_u)
    h = 1e-4
    grad = np.column_stack([(image_cross_ratios(u + h * np.eye(7)[i], cov_u)[0]
                             - image_cross_ratios(u - h * np.eye(7)[i], cov_u)[0]) / (2 * h) for i in range(7)])
    assert np.allclose(cov, grad @ cov_u @ grad.T, rtol=1e-6)


def test_pencil_cross_ratio_equals_image_cross_ratio():
    station = np.array([10.0, -20.0])
    landmarks = fan_of_landmarks(8, station=station)
    u = image_coordinates(station, landmarks, np.radians(60), 1500.0, 500.0)
    values, _ = image_cross_ratios(u, np.eye(8))
    predicted = PencilCrossRatio(8).predict(station, *landmarks)
    assert np.allclose(predicted, values, rtol=1e-11)
    assert np.allclose(values[0], cross_ratio(*u[:4]))


@pytest.mark.parametrize("seed", range(4))
def test_jacobian_matches_finite_differences(seed):
    rng = np.random.default_rng(seed)
    station = rng.normal(0, 30, 2)
    blocks = [station, *fan_of_landmarks(6, station=station, seed=seed)]
    model = PencilCrossRatio(6)
    for a, n in zip(model.jacobian(*blocks), numerical_jacobian(model, blocks)):
        assert np.allclose(a, n, rtol=0, atol=FD_RTOL * np.max(np.abs(n)))

