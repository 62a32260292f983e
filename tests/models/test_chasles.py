"""The article's closed form: Chasles conics, their intersection and the closed-form covariance."""

from itertools import permutations

import numpy as np
import pytest

import reference as ref
from adjust.errors import SingularConfigurationError
from adjust.models import chasles_conic, chasles_station, closed_form_covariance, dlt_resection
from adjust.models.chasles import conic_intersection as _intersect
from helpers import fan_of_landmarks, image_coordinates

EXAMPLES = [
    (ref.EXAMPLE1, ref.EXAMPLE1_LANDMARKS, ref.EXAMPLE1_U, ref.EXAMPLE1_SIGMA_U, ref.EXAMPLE1_SIGMA_MAP),
    (ref.EXAMPLE2, ref.EXAMPLE2_LANDMARKS, ref.EXAMPLE2_U, ref.EXAMPLE2_SIGMA_U, ref.EXAMPLE2_SIGMA_MAP),
]


def _article_covariance(landmarks, u, station, sigma_u, sigma_map):
    return closed_form_covariance(landmarks, u, station, sigma_u ** 2 * np.eye(5),
                                  np.array([sigma_map ** 2 * np.eye(2)] * 5))


@pytest.mark.parametrize("printed, landmarks, u, _su, _sm", EXAMPLES)
def test_station_reproduces_the_article(printed, landmarks, u, _su, _sm):
    xy, unit = printed["station"]
    station = chasles_station(landmarks, u).station
    assert np.all(np.abs(station - np.array(xy)) <= np.array(unit) / 2)


@pytest.mark.parametrize("printed, landmarks, u, _su, _sm", EXAMPLES)
def test_station_agrees_with_the_linear_dlt(printed, landmarks, u, _su, _sm):
    # two independent closed forms of the same exact five-point problem
    station = chasles_station(landmarks, u).station
    assert np.allclose(dlt_resection(landmarks, u), station, rtol=1e-10)


@pytest.mark.parametrize("printed, landmarks, u, _su, _sm", EXAMPLES)
def test_conics_reproduce_the_article(printed, landmarks, u, _su, _sm):
    solution = chasles_station(landmarks, u)
    misprints = printed.get("conic_misprints", {})
    for key, ours in (("conic_r", solution.conics[0]), ("conic_s", solution.conics[1])):
        theirs = np.array(printed[key], dtype=float)
        # a conic is defined up to a factor: compare after dividing by the constant term
        ours_n, theirs_n = ours / ours[-1], theirs / theirs[-1]
        for i in range(6):
            digits = len(f"{abs(printed[key][i]):.6g}".replace(".", "").replace("e", " ").split()[0])
            # half a unit of the last digit is ≤ 5·10^-digits relative; dividing by the (rounded) constant
            # term doubles it: 10^(1-digits) bounds the sum
            rel = 10.0 ** (1 - digits)
            if i in misprints.get(key, []):
                assert abs(ours_n[i] / theirs_n[i] - 1) > rel  # the misprint is real
            else:
                assert abs(ours_n[i] / theirs_n[i] - 1) <= rel, (key, i)


@pytest.mark.parametrize("printed, landmarks, u, _su, _sm", EXAMPLES)
def test_station_is_on_both_conics(printed, landmarks, u, _su, _sm):
    solution = chasles_station(landmarks, u)
    x, y = solution.station
    terms = np.array([x * x, y * y, x * y, x, y, 1.0])
    for conic in solution.conics:
        scale = np.abs(conic) @ np.abs(terms)
        assert abs(conic @ terms) <= 1e-12 * scale


def test_covariance_at_the_articles_rounded_station_reproduces_every_printed_digit_of_example_1():
    # The article ran its QBasic program (annex 2) with the station as printed, (−3932.11, −1852.18).
    printed = ref.EXAMPLE1
    cov = _article_covariance(ref.EXAMPLE1_LANDMARKS, ref.EXAMPLE1_U, printed["station"][0],
                              ref.EXAMPLE1_SIGMA_U, ref.EXAMPLE1_SIGMA_MAP)["covariance"]
    for key, value in (("var_x", cov[0, 0]), ("var_y", cov[1, 1]), ("cov_xy", cov[0, 1]),
                       ("trace", np.trace(cov)), ("var_max", np.linalg.eigvalsh(cov)[1]),
                       ("var_min", np.linalg.eigvalsh(cov)[0])):
        assert abs(value - printed[key][0]) <= printed[key][1] / 2, key


def test_covariance_at_the_articles_rounded_station_for_example_2():
    printed = ref.EXAMPLE2
    cov = _article_covariance(ref.EXAMPLE2_LANDMARKS, ref.EXAMPLE2_U, printed["station"][0],
                              ref.EXAMPLE2_SIGMA_U, ref.EXAMPLE2_SIGMA_MAP)["covariance"]
    for key, value in (("var_x", cov[0, 0]), ("var_y", cov[1, 1]), ("cov_xy", cov[0, 1]),
                       ("trace", np.trace(cov)), ("var_max", np.linalg.eigvalsh(cov)[1])):
        assert abs(value - printed[key][0]) <= printed[key][1] / 2, key
    # the printed minimum variance 6.769 is 6e-4 off our 6.7684: below single-precision noise of the
    # article's QBasic program (see docs/validation.md), so compared at 1e-3
    assert abs(np.linalg.eigvalsh(cov)[0] - printed["var_min"][0]) <= 1e-3


def test_closed_form_covariance_equals_linear_propagation_through_the_station_function():
    # Independent check: differentiate the closed-form station numerically with respect to all
    # 15 inputs and propagate Σ_in; the article's h, j, k, M formula must give the same matrix.
    landmarks, u = ref.EXAMPLE1_LANDMARKS, ref.EXAMPLE1_U
    inputs = np.concatenate([landmarks.ravel(), u])

    def station(z):
        return chasles_station(z[:10].reshape(5, 2), z[10:]).station

    jac = np.empty((2, 15))
    for i in range(15):
        h = 1e-4 * max(1.0, abs(inputs[i]))
        e = np.zeros(15)
        e[i] = h
        jac[:, i] = (station(inputs + e) - station(inputs - e)) / (2 * h)
    sigma_in = np.diag([9.0] * 10 + [4.0] * 5)
    x = station(inputs)
    closed = _article_covariance(landmarks, u, x, 2.0, 3.0)["covariance"]
    # central-difference error ~ h²·|∂³X| ≈ 1e-7 relative here; 1e-5 leaves room
    assert np.allclose(closed, jac @ sigma_in @ jac.T, rtol=1e-5)


def _sampling_bounds(predicted, runs, sigmas=4.0):
    """Allowed |empirical − predicted| for a sample covariance of ``runs`` normal 2-vectors.

    Var(s_ij) = (σ_ij² + σ_ii σ_jj)/(N − 1) (Wishart), so that a variance has the relative
    sd sqrt(2/(N − 1)); ``sigmas`` standard deviations are allowed.
    """
    var = (predicted ** 2 + np.outer(np.diag(predicted), np.diag(predicted))) / (runs - 1)
    return sigmas * np.sqrt(var)


def test_monte_carlo_of_the_closed_form_matches_its_covariance():
    # The closed form is a first-order propagation: it is the covariance in the small-noise limit.
    # The inputs' σ are scaled by 1/10 so that the second-order (non-linear) effects, relative to
    # the first-order spread, shrink tenfold and stay well below the sampling error of 4000 runs.
    rng = np.random.default_rng(2024)
    landmarks, u = ref.EXAMPLE2_LANDMARKS, ref.EXAMPLE2_U
    scale = 0.1
    sigma_map, sigma_u = 3.0 * scale, 4.88 * scale
    x0 = chasles_station(landmarks, u).station
    predicted = _article_covariance(landmarks, u, x0, sigma_u, sigma_map)["covariance"]
    runs = 4000
    stations = np.array([chasles_station(landmarks + rng.normal(0, sigma_map, (5, 2)),
                                         u + rng.normal(0, sigma_u, 5)).station for _ in range(runs)])
    empirical = np.cov(stations.T)
    assert np.all(np.abs(empirical - predicted) <= _sampling_bounds(predicted, runs))
    assert np.all(np.abs(stations.mean(axis=0) - x0) <= 4 * np.sqrt(np.diag(predicted) / runs))


def test_station_and_error_do_not_depend_on_which_points_play_a_to_e():
    # seed 000 §8: "l'error del punt X no depèn de l'assignació de A, B, C, D, E"
    landmarks, u = ref.EXAMPLE1_LANDMARKS, ref.EXAMPLE1_U
    x0 = chasles_station(landmarks, u).station
    cov0 = _article_covariance(landmarks, u, x0, 2.0, 3.0)["covariance"]
    for order in permutations(range(5)):
        idx = list(order)
        x = chasles_station(landmarks[idx], u[idx]).station
        assert np.allclose(x, x0, rtol=1e-11)
        cov = _article_covariance(landmarks[idx], u[idx], x, 2.0, 3.0)["covariance"]
        assert np.allclose(cov, cov0, rtol=1e-9)


def test_intersection_when_the_station_is_aligned_with_a_and_b():
    # X, A, B collinear makes both conics contain the line AB; another labelling must be used
    station = np.array([0.0, 0.0])
    landmarks = np.array([[100.0, 100.0], [300.0, 300.0], [-200.0, 900.0], [600.0, 700.0], [900.0, 150.0]])
    u = image_coordinates(station, landmarks, np.radians(50), 1200.0, 300.0)
    solution = chasles_station(landmarks, u)
    assert np.allclose(solution.station, station, atol=1e-7)
    assert solution.order != (0, 1, 2, 3, 4)


@pytest.mark.parametrize("seed", range(20))
def test_intersection_on_random_configurations(seed):
    rng = np.random.default_rng(seed)
    station = rng.normal(0, 1000, 2)
    landmarks = fan_of_landmarks(5, station=station, heading_deg=rng.uniform(-180, 180),
                                 spread_deg=rng.uniform(40, 170), seed=seed)
    u = image_coordinates(station, landmarks, np.radians(rng.uniform(-180, 180)), 1000.0, 0.0)
    order = rng.permutation(5)
    x = chasles_station(landmarks[order], u[order]).station
    assert np.allclose(x, station, rtol=0, atol=1e-6 * np.ptp(landmarks))


def test_near_tangency_station_close_to_a_landmark_direction():
    # C almost in line with X and B (the conics nearly touch at B's direction from A)
    station = np.zeros(2)
    landmarks = np.array([[-500.0, 1000.0], [0.0, 800.0], [1e-3, 1600.0], [700.0, 900.0], [400.0, 2000.0]])
    u = image_coordinates(station, landmarks, np.radians(90), 1500.0, 0.0)
    assert np.allclose(chasles_station(landmarks, u).station, station, atol=1e-4)


def test_five_collinear_landmarks_are_singular():
    landmarks = np.column_stack([np.linspace(0, 4000, 5), np.full(5, 3000.0)])
    u = image_coordinates(np.zeros(2), landmarks, np.radians(60), 1000.0, 0.0)
    with pytest.raises(SingularConfigurationError):
        chasles_station(landmarks, u)


def test_printed_cross_ratios_give_the_printed_station():
    # r and s are printed to 1e-5; the station they give may move by |∂X/∂(r, s)| · 0.5e-5
    landmarks = ref.EXAMPLE1_LANDMARKS
    r, s = ref.EXAMPLE1["r"][0], ref.EXAMPLE1["s"][0]
    x = _intersect(landmarks, r, s)
    h = 1e-7
    jac = np.column_stack([(_intersect(landmarks, r + h, s) - _intersect(landmarks, r - h, s)) / (2 * h),
                           (_intersect(landmarks, r, s + h) - _intersect(landmarks, r, s - h)) / (2 * h)])
    bound = np.abs(jac) @ np.array([0.5e-5, 0.5e-5]) + 0.005  # + the station's own rounding
    assert np.all(np.abs(x - np.array(ref.EXAMPLE1["station"][0])) <= bound)


def test_chasles_conic_passes_through_its_four_points():
    a, b, c, d = ref.EXAMPLE1_LANDMARKS[:4]
    conic = chasles_conic(a, b, c, d, 1.4)
    for x, y in (a, b, c, d):
        terms = np.array([x * x, y * y, x * y, x, y, 1.0])
        assert abs(conic @ terms) <= 1e-12 * (np.abs(conic) @ np.abs(terms))


@pytest.mark.parametrize("printed, landmarks, u, sigma_u, sigma_map", EXAMPLES)
def test_closed_form_covariance_equals_the_transcribed_qbasic_program(printed, landmarks, u, sigma_u, sigma_map):
    # an independent, line-by-line implementation of the article's annex 2
    station = chasles_station(landmarks, u).station
    cov = _article_covariance(landmarks, u, station, sigma_u, sigma_map)["covariance"]
    vxx, vyy, cvxy, z1, vxe, vye = ref.qbasic_annex2(u, landmarks, station, sigma_u, sigma_map)
    assert np.allclose([cov[0, 0], cov[1, 1], cov[0, 1]], [vxx, vyy, cvxy], rtol=1e-12)
    assert np.allclose(sorted(np.linalg.eigvalsh(cov)), sorted([vxe, vye]), rtol=1e-12)


@pytest.mark.parametrize("pair", [(0, 3), (1, 2), (3, 4), (0, 1), (2, 4)])
def test_station_with_two_landmarks_on_one_ray(pair):
    # the second landmark of the pair is moved along the first one's ray: their u are equal
    station = np.array([0.0, 0.0])
    landmarks = fan_of_landmarks(5, station=station, seed=9)
    i, j = pair
    landmarks[j] = station + 1.7 * (landmarks[i] - station)
    u = image_coordinates(station, landmarks, np.radians(60), 1500.0, 200.0)
    assert u[i] == pytest.approx(u[j], abs=1e-9)
    u[j] = u[i]
    assert np.allclose(chasles_station(landmarks, u).station, station, atol=1e-6)
