"""The supernodal Cholesky of the whole normal matrix (adjust/engine/sparse.py) against the dense and Schur paths."""

import re

import numpy as np
import pytest

from helpers import need, city_archive, seen_once
from adjust.engine import adjustment as adjustment_module
from adjust.engine import sparse
from adjust.engine.adjustment import Adjustment
from adjust.engine.schur import SchurNormalEquations
from adjust.errors import ProblemError, SingularConfigurationError
from adjust.location.solver import build_adjustment

need("chompack")
SparseNormalEquations = sparse.SparseNormalEquations


@pytest.fixture(scope="module")
def archive():
    return city_archive(n_photos=14, n_stations=6, n_landmarks=40, seed=7)


@pytest.fixture(scope="module")
def solved(archive):
    dense, _ = build_adjustment(archive, linear_solver="dense")
    whole, _ = build_adjustment(archive, linear_solver="sparse")
    return dense.solve(), whole.solve()


def _normal(archive, covariances=False):
    adjustment, _ = build_adjustment(archive, linear_solver="sparse")
    misclosure, design = adjustment.linearize(adjustment.start_vector())
    return adjustment, misclosure, design, adjustment.normal_equations(design, covariances=covariances)


def _roundoff(matrix):
    """ε·κ(N): the relative accuracy of anything solved with the equilibrated N (both paths carry it)."""
    scale = np.sqrt(np.diag(matrix))
    return np.finfo(float).eps * np.linalg.cond(matrix / np.outer(scale, scale))


def test_the_sparse_path_is_taken(solved):
    assert isinstance(solved[1].normal_equations, SparseNormalEquations)


def test_sparse_path_equals_dense_path(solved):
    dense, whole = solved
    # both stop at a step below 1e-8 σ (FLAT_STEP) of a linearly convergent iteration
    sigma = np.sqrt(np.diag(dense.covariance_prior))
    assert np.max(np.abs(dense.x - whole.x) / sigma) < 1e-6
    assert whole.variance_factor == pytest.approx(dense.variance_factor, rel=1e-10)
    # the same linearisation point to 1e-6 σ moves Q by ~1e-6 σ/ρ relative, far below 1e-8
    for name in dense.adjustment.columns:
        assert np.allclose(whole.covariance(name), dense.covariance(name), rtol=1e-8, atol=1e-12), name
    for group in dense.group_names:      # the hat diagonal, group by group
        assert np.allclose(whole.redundancy_numbers(group), dense.redundancy_numbers(group), atol=1e-8), group
        assert np.allclose(whole.residual_cofactor(group), dense.residual_cofactor(group), rtol=1e-7, atol=1e-9)


@pytest.mark.parametrize("covariances", [False, True], ids=["CHOLMOD", "chompack"])
def test_every_entry_equals_the_dense_inverse_at_one_point(archive, covariances):
    # one linearisation, three factorisations: they differ by round-off ε·κ(N_s) only (with covariances=True
    # the projected inverse is made in place on the factor the condition number came from)
    adjustment, misclosure, design, whole = _normal(archive, covariances)
    schur = SchurNormalEquations(design, adjustment.parameter_labels, list(adjustment.columns.items()))
    full = design.toarray()
    dense = np.linalg.inv(full.T @ full)
    tolerance = 10 * _roundoff(full.T @ full)
    scale = np.sqrt(np.diag(dense))
    relative = np.outer(scale, scale)
    assert np.max(np.abs(whole.inverse() - dense) / relative) < tolerance
    assert np.max(np.abs(whole.solve(misclosure) - schur.solve(misclosure)) / scale) < tolerance * np.linalg.norm(
        misclosure)
    blocks = [np.arange(c.start, c.stop) for c in adjustment.columns.values()]
    for block, mine, theirs in zip(blocks, whole.selected_blocks(blocks), schur.selected_blocks(blocks)):
        assert np.max(np.abs(mine - theirs) / relative[np.ix_(block, block)]) < tolerance
    # the hat diagonal of every row, read from the projected inverse, against the dense hat matrix
    hat = np.einsum("ij,jk,ik->i", full, dense, full)
    assert np.max(np.abs(whole.hat_diagonal() - hat)) < tolerance
    # rows of Σ_xx (solves) and a block of two parameters no observation links (off the pattern: solves)
    rows = np.array([0, design.shape[1] - 1, 3])
    assert np.max(np.abs(whole.selected_rows(rows) - dense[rows]) / relative[rows]) < tolerance
    i, j = np.nonzero(full.T @ full == 0)
    off = ~whole.symbolic.find(i, j)[1]           # pairs off the pattern of L, fill included
    assert off.any()
    i, j = i[off][:5], j[off][:5]
    assert np.max(np.abs(whole.selected(i, j) - dense[np.ix_(i, j)]) / relative[np.ix_(i, j)]) < tolerance


@pytest.mark.parametrize("covariances", [False, True], ids=["CHOLMOD", "chompack"])
def test_condition_number_is_the_one_norm_estimate(archive, covariances):
    # Higham's estimator (onenormest) gives a lower bound of ‖N⁻¹‖₁ that is exact or within a factor 3
    # in practice (Higham & Tisseur 2000, Table 6.1); dpocon's is the same kind of estimate
    adjustment, _, design, whole = _normal(archive, covariances)
    scale = whole.scale
    normal = (design.T @ design).toarray() / np.outer(scale, scale)    # N_s, unit diagonal
    exact = np.linalg.norm(normal, 1) * np.linalg.norm(np.linalg.inv(normal), 1)
    assert exact / 3 <= whole.condition_number <= exact * (1 + 1e-6)


def test_weakest_direction_agrees_with_dense(solved):
    dense, whole = solved
    assert whole.normal_equations.weakest() == dense.normal_equations.weakest()


def test_singular_block_is_named(archive):
    # a landmark without prior seen in one photo: one direction cannot fix two coordinates
    problem, lonely = seen_once(archive)
    adjustment, _ = build_adjustment(problem, linear_solver="sparse")
    blocks = [type(b)(b.name, b.value, b.labels) if b.name == f"landmark:{lonely}" else b
              for b in adjustment.blocks.values()]
    free = Adjustment(blocks, adjustment.groups, linear_solver="sparse", eliminate=adjustment.eliminate)
    with pytest.raises(SingularConfigurationError, match=f"landmark:{lonely}"):
        free.solve()
    _, design = free.linearize(free.start_vector())
    with pytest.raises(SingularConfigurationError, match=f"landmark:{lonely}"):     # chompack's factor
        free.normal_equations(design, covariances=True)


def test_auto_chooses_by_the_size_of_the_reduced_system(archive, monkeypatch):
    monkeypatch.setattr(adjustment_module, "SPARSE_THRESHOLD", 10)      # the archive has ~200 unknowns
    adjustment, _ = build_adjustment(archive, linear_solver="auto")
    _, design = adjustment.linearize(adjustment.start_vector())
    assert adjustment.sparse
    assert isinstance(adjustment.normal_equations(design), SchurNormalEquations)      # |C| ≈ 60 < 1,000
    monkeypatch.setattr(adjustment_module, "SPARSE_CHOLESKY_SIZE", 10)
    assert isinstance(adjustment.normal_equations(design), SparseNormalEquations)
    monkeypatch.setattr(sparse, "available", lambda: False)                          # without chompack
    assert isinstance(adjustment.normal_equations(design), SchurNormalEquations)
    # asked for by name, it is never replaced by the Schur path without a word: the error names the extra
    with pytest.raises(ProblemError, match=re.escape("pip install 'adjust-engine[sparse]'")):
        build_adjustment(archive, linear_solver="sparse")
