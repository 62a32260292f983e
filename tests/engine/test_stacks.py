"""Groups of one model linearised as a stack (adjust/engine/stacks.py): the same numbers as group by group."""

from dataclasses import replace

import numpy as np
import pytest

from helpers import city_archive
from adjust.engine.adjustment import Adjustment
from adjust.engine.model import Model
from adjust.location.solver import build_adjustment
from adjust.models.photo1d import HorizontalPhoto


class UnstackedPhoto(HorizontalPhoto):
    """The same photo model, linearised group by group (no stack key)."""

    def stack_key(self):
        return None


@pytest.fixture(scope="module")
def archive():
    return city_archive(n_photos=24, n_stations=10, n_landmarks=60, seed=3)


def _unstacked(adjustment):
    groups = [replace(g, model=UnstackedPhoto(g.model.n_landmarks)) if isinstance(g.model, HorizontalPhoto) else g
              for g in adjustment.groups]
    return Adjustment(list(adjustment.blocks.values()), groups, sigma0=adjustment.sigma0,
                      linear_solver=adjustment.linear_solver, eliminate=adjustment.eliminate,
                      joint_priors=adjustment.joint_priors)


def test_photo_stack_equals_each_photo():
    rng = np.random.default_rng(5)
    model, count, n = HorizontalPhoto(4), 6, 4
    blocks = [rng.normal(size=(count, 2)), rng.normal(size=(count, 1)), rng.uniform(1, 2, size=(count, 2))]
    blocks += [rng.normal(size=(count, 2)) * 100 + 300 for _ in range(n)]
    predicted, jacobians = model.evaluate_stack(*blocks)
    assert np.allclose(model.predict_stack(*blocks), predicted, rtol=1e-14, atol=0)   # c·(d∧a)/(a·d) or c·tan
    for i in range(count):
        one, rows = model.evaluate_rows(*(b[i] for b in blocks))
        assert np.array_equal(predicted[i], one)
        assert np.array_equal(model.predict(*(b[i] for b in blocks)), model.predict_stack(*blocks)[i])
        for (r, jac), (r1, jac1) in zip(jacobians, rows):
            assert (r is None and r1 is None) or np.array_equal(r, r1)
            assert np.array_equal(jac[i], jac1)


def test_default_stack_loops_over_evaluate_rows():
    class Square(Model):
        def evaluate(self, a, b):
            return np.array([a[0] ** 2, a[0] * b[0]]), [np.array([[2 * a[0]], [b[0]]]), np.array([[0.0], [a[0]]])]

    a, b = np.array([[1.0], [2.0], [3.0]]), np.array([[4.0], [5.0], [6.0]])
    predicted, jacobians = Square().evaluate_stack(a, b)
    assert np.array_equal(predicted, [[1, 4], [4, 10], [9, 18]])
    assert np.array_equal(jacobians[1][1][:, :, 0], [[0, 1], [0, 2], [0, 3]])


@pytest.mark.parametrize("linear_solver", ["dense", "sparse"])
def test_stacked_linearisation_equals_group_by_group(archive, linear_solver):
    stacked, _ = build_adjustment(archive, linear_solver=linear_solver)
    single = _unstacked(stacked)
    assert all(not isinstance(g.model, HorizontalPhoto) or g.model.stack_key() is None for g in single.groups)
    rng = np.random.default_rng(1)
    x = stacked.start_vector() + rng.normal(scale=1e-3, size=stacked.n_parameters)
    (e1, a1), (e2, a2) = stacked.linearize(x), single.linearize(x)
    assert np.array_equal(e1, e2)
    if linear_solver == "sparse":
        a1.sort_indices(), a2.sort_indices()
        assert np.array_equal(a1.indptr, a2.indptr) and np.array_equal(a1.indices, a2.indices)
        a1, a2 = a1.data, a2.data
    assert np.array_equal(a1, a2)
    assert stacked.cost(x) == pytest.approx(single.cost(x), rel=1e-14)
    assert stacked.cost(x) == pytest.approx(float(e1 @ e1), rel=1e-12)


def test_fixed_blocks_have_no_columns(archive):
    adjustment, _ = build_adjustment(archive, linear_solver="sparse")
    fixed = [name for name, block in adjustment.blocks.items() if not block.estimated]
    assert fixed, "the archive has fixed landmarks and calibrated cameras"
    _, design = adjustment.linearize(adjustment.start_vector())
    assert design.shape[1] == adjustment.n_parameters
