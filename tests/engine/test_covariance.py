"""A covariance held as its diagonal (adjust/engine/covariance.py) against the same Σ held as a matrix."""

import numpy as np
import pytest

import adjust
from adjust.engine import covariance as cv
from adjust.engine.adjustment import Adjustment
from adjust.engine.model import ObservationGroup
from adjust.engine.parameters import ParameterBlock

from helpers import fan_of_landmarks, image_coordinates

RNG = np.random.default_rng(7)
VARIANCES = RNG.uniform(0.5, 4.0, 6)
MATRIX = np.diag(VARIANCES)
NOISE = RNG.normal(0.0, 1.0, 6)


def test_every_function_equals_the_matrix_form():
    rows = [4, 1, 3]
    z = RNG.standard_normal((5, 6))
    v = RNG.standard_normal(6)
    f = RNG.uniform(0.5, 2.0, 6)
    assert cv.is_diagonal(VARIANCES) and not cv.is_diagonal(MATRIX)
    assert np.array_equal(cv.variances(VARIANCES), cv.variances(MATRIX))
    assert np.array_equal(cv.dense(VARIANCES), MATRIX)
    assert np.array_equal(cv.block(VARIANCES, rows), cv.block(MATRIX, rows))
    assert np.array_equal(cv.block(MATRIX, rows), MATRIX[np.ix_(rows, rows)])
    assert np.array_equal(cv.subset(VARIANCES, rows), VARIANCES[rows])
    assert cv.smallest_variance(VARIANCES) == cv.smallest_variance(MATRIX) == VARIANCES.min()
    assert np.allclose(cv.dense(cv.scaled(VARIANCES, f)), cv.scaled(MATRIX, f), rtol=1e-15)
    assert np.allclose(cv.dense(cv.scaled(VARIANCES, 3.0)), 3.0 * MATRIX, rtol=1e-15)
    assert cv.quadratic_form(VARIANCES, v) == pytest.approx(cv.quadratic_form(MATRIX, v), rel=1e-14)
    assert np.allclose(cv.correlated(VARIANCES, z), cv.correlated(MATRIX, z), rtol=1e-14)


def test_a_full_matrix_uses_its_off_diagonal_terms():
    a = RNG.standard_normal((6, 6))
    full = a @ a.T + 6 * np.eye(6)
    v = RNG.standard_normal(6)
    assert cv.quadratic_form(full, v) == pytest.approx(v @ np.linalg.inv(full) @ v, rel=1e-12)
    assert cv.smallest_variance(full) == pytest.approx(np.linalg.eigvalsh(full)[0], rel=1e-12)
    z = RNG.standard_normal((200_000, 6))
    assert np.allclose(np.cov(cv.correlated(full, z), rowvar=False), full, atol=0.05 * np.max(full))


def test_as_covariance_keeps_the_shape_it_was_given():
    assert cv.as_covariance([1.0, 2.0], 2).shape == (2,)
    assert cv.as_covariance([[1.0, 0.0], [0.0, 2.0]], 2).shape == (2, 2)
    shared = np.ones(3)
    shared.flags.writeable = False
    assert cv.as_covariance(shared, 3) is shared


def _line(covariance):
    """y = a + b t with observations of covariance ``covariance`` (a straight-line engine problem)."""
    from adjust.engine.model import Model

    t = np.linspace(0.0, 5.0, 6)

    class Line(Model):
        def predict(self, x):
            return x[0] + x[1] * t

        def jacobian(self, x):
            return [np.column_stack([np.ones_like(t), t])]

    y = 1.0 + 0.5 * t + NOISE * np.sqrt(VARIANCES)
    return Adjustment([ParameterBlock("line", [0.0, 0.0], ("a", "b"))],
                      [ObservationGroup("y", Line(), ("line",), y, covariance, tuple(map(str, range(6))))])


def test_an_adjustment_with_the_diagonal_equals_one_with_the_matrix():
    diagonal, matrix = _line(VARIANCES).solve(), _line(MATRIX).solve()
    assert np.allclose(diagonal.value("line"), matrix.value("line"), rtol=1e-13, atol=1e-13)
    assert np.allclose(diagonal.covariance("line"), matrix.covariance("line"), rtol=1e-13)
    assert np.allclose(diagonal.redundancy_numbers("y"), matrix.redundancy_numbers("y"), rtol=1e-12)
    assert np.allclose(diagonal.residuals("y"), matrix.residuals("y"), rtol=1e-12, atol=1e-13)


def test_a_rescaled_diagonal_stays_a_diagonal():
    rescaled = _line(VARIANCES).rescaled({"y": np.full(6, 2.0)})
    assert np.allclose(rescaled.groups[0].covariance, 2.0 * VARIANCES, rtol=1e-15)


def test_a_photo_with_sigma_holds_its_diagonal_only():
    # 20,000 landmarks: Σ_u as a matrix would be 3.2 GB; as its diagonal it is 160 kB
    n = 20_000
    points = fan_of_landmarks(n, seed=3)
    u = image_coordinates((0.0, 0.0), points, np.radians(60.0), 1500.0, 0.0)
    problem = adjust.from_dict({"landmarks": [{"id": f"L{i}", "xy": [float(x), float(y)], "fixed": True}
                                              for i, (x, y) in enumerate(points)],
                                "photos": [{"id": "P", "station": "S", "sigma": 1.0, "u": {f"L{i}": float(v) for i, v in enumerate(u)}}]})
    photo = problem.photos[0]
    assert photo.u_covariance.shape == (n,) and photo.u_covariance.nbytes == 8 * n
    assert np.array_equal(photo.covariance_block([2, 0]), np.eye(2))
