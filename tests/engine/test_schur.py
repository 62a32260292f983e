"""The sparse Schur-complement path against the dense normal equations, on the same problems."""

import importlib.util

import numpy as np
import pytest
import scipy.sparse as sp

import adjust
from helpers import seen_once
from adjust.stats.diagnostics import Diagnostics
from adjust.engine.adjustment import Adjustment
from adjust.errors import SingularConfigurationError
from adjust.location.solver import build_adjustment
from adjust.engine.schur import SchurNormalEquations, independent_blocks


def _archive_module(repo_root):
    path = repo_root / "examples" / "city_archive" / "make_city_archive.py"
    spec = importlib.util.spec_from_file_location("make_city_archive", path)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


@pytest.fixture(scope="module")
def archive(request):
    from pathlib import Path
    module = _archive_module(Path(__file__).resolve().parents[2])
    problem, _ = module.scene(n_photos=14, n_stations=6, n_landmarks=40, seed=7)
    return adjust.from_dict(problem, source="archive")


def _both(problem):
    dense, _ = build_adjustment(problem, linear_solver="dense")
    sparse, _ = build_adjustment(problem, linear_solver="schur")
    return dense.solve(), sparse.solve()


def test_independent_blocks_are_independent_and_maximal():
    # a path 0-1-2-3-4 and a triangle 5-6-7; block 8 is too large to eliminate
    pairs = np.array([[0, 1], [1, 2], [2, 3], [3, 4], [5, 6], [6, 7], [5, 7]])
    sizes = [2, 2, 2, 2, 2, 1, 1, 1, 7]
    chosen = independent_blocks(pairs, sizes, range(9))
    coupled = {tuple(p) for p in pairs} | {tuple(p[::-1]) for p in pairs}
    assert all((a, b) not in coupled for a in chosen for b in chosen)
    assert 8 not in chosen
    for block in set(range(8)) - set(chosen):      # maximal: every other block touches a chosen one
        assert any((block, c) in coupled for c in chosen)
    assert chosen[:2] == [0, 4] or set(chosen) >= {0, 4}   # the path's ends have the lowest degree


def test_sparse_design_equals_dense(archive):
    dense, _ = build_adjustment(archive, linear_solver="dense")
    sparse, _ = build_adjustment(archive, linear_solver="schur")
    x = dense.start_vector()
    e_dense, a_dense = dense.linearize(x)
    e_sparse, a_sparse = sparse.linearize(x)
    assert np.array_equal(e_dense, e_sparse)
    assert np.allclose(a_sparse.toarray(), a_dense, rtol=0, atol=1e-14 * np.abs(a_dense).max())


def test_landmarks_are_eliminated(archive):
    _, sparse = _both(archive)
    eliminated = sparse.normal_equations.eliminated_blocks
    landmarks = [name for name, block in sparse.adjustment.blocks.items()
                 if name.startswith("landmark:") and block.estimated]
    # with uncorrelated image coordinates no two landmarks share a row of Ã
    assert sorted(eliminated) == sorted(landmarks)


def test_schur_path_equals_dense_path(archive):
    dense, sparse = _both(archive)
    # both stop at a step below 1e-8 σ (FLAT_STEP) of a linearly convergent iteration
    sigma = np.sqrt(np.diag(dense.covariance_prior))
    assert np.max(np.abs(dense.x - sparse.x) / sigma) < 1e-6
    assert sparse.variance_factor == pytest.approx(dense.variance_factor, rel=1e-10)
    # the same linearisation point to 1e-6 σ moves Q by ~1e-6 σ/ρ relative, far below 1e-8
    assert np.allclose(sparse.normal_equations.inverse(), dense.covariance_prior,
                       rtol=1e-8, atol=1e-8 * np.abs(dense.covariance_prior).max())
    for name in dense.adjustment.columns:
        assert np.allclose(sparse.covariance(name), dense.covariance(name), rtol=1e-8, atol=1e-12)
    for group in dense.group_names:
        assert np.allclose(sparse.redundancy_numbers(group), dense.redundancy_numbers(group), atol=1e-8)
        assert np.allclose(sparse.residual_cofactor(group), dense.residual_cofactor(group), rtol=1e-7, atol=1e-9)
    assert sum(sparse.redundancy_numbers(g).sum() for g in sparse.group_names) == pytest.approx(
        sparse.redundancy, abs=1e-8)


def test_diagnostics_equal_on_both_paths(archive):
    dense, sparse = _both(archive)
    stations = [name for name in dense.adjustment.columns if name.startswith("station:")][:3]
    tests_dense = Diagnostics(dense, reliability_blocks=stations).observations
    tests_sparse = Diagnostics(sparse, reliability_blocks=stations).observations
    for a, b in zip(tests_dense, tests_sparse):
        assert (a.group, a.label) == (b.group, b.label)
        if a.w is None:
            assert b.w is None
            continue
        assert b.w == pytest.approx(a.w, abs=1e-6)
        assert b.mdb == pytest.approx(a.mdb, rel=1e-7)
        for name in stations:
            assert np.allclose(b.external_reliability[name], a.external_reliability[name], rtol=1e-6, atol=1e-9)
    flagged = Diagnostics(dense, reliability_blocks=stations).observations[0]
    rho_d = Diagnostics(dense, reliability_blocks=stations).correlations(flagged)
    rho_s = Diagnostics(sparse, reliability_blocks=stations).correlations(flagged)
    assert all(rho_s[key] == pytest.approx(value, abs=1e-7) for key, value in rho_d.items())


def _correlated(archive):
    """The archive with a full Σ_u per photo (common rotation of the scan: correlation 0.5)."""
    photos = []
    for photo in archive.photos:
        n = len(photo.landmarks)
        cov = photo.covariance[0, 0] * (0.5 * np.eye(n) + 0.5)
        photos.append(type(photo)(**{**photo.__dict__, "u_covariance": cov}))
    return type(archive)(**{**archive.__dict__, "photos": tuple(photos)})


def test_correlated_image_coordinates_couple_landmarks(archive):
    # a full Σ_u couples the landmarks of a photo in N
    dense, sparse = _both(_correlated(archive))
    eliminated = sparse.normal_equations.eliminated_blocks
    landmarks = [n for n, b in sparse.adjustment.blocks.items() if n.startswith("landmark:") and b.estimated]
    assert 0 < len(eliminated) < len(landmarks)
    sigma = np.sqrt(np.diag(dense.covariance_prior))
    assert np.max(np.abs(dense.x - sparse.x) / sigma) < 1e-6
    for name in dense.adjustment.columns:
        assert np.allclose(sparse.covariance(name), dense.covariance(name), rtol=1e-8, atol=1e-12)


@pytest.mark.parametrize("kernels", ["schur_compiled", "schur_numpy"])
@pytest.mark.parametrize("correlated, eliminate", [(True, "landmarks"), (True, "any block"), (False, "landmarks")])
def test_reduced_camera_system_equals_scipy_products(archive, correlated, eliminate, kernels):
    # correlated Σ_u: some landmarks coupled (in C), others eliminated; fixed, free and stochastic blocks;
    # with eliminate=None blocks of 1 and 2 columns (cameras, stations, landmarks) are eliminated
    adjustment, _ = build_adjustment(_correlated(archive) if correlated else archive, linear_solver="schur")
    misclosure, design = adjustment.linearize(adjustment.start_vector())
    normal = SchurNormalEquations(design, adjustment.parameter_labels, list(adjustment.columns.items()),
                                  adjustment.eliminate if eliminate == "landmarks" else None)
    matrix, e, c, coupling = normal.parts
    assert len(normal.eliminated_blocks) > 0 and c.size > 0
    kernels = importlib.import_module(f"adjust.engine.{kernels}")
    lower = kernels.reduced_camera_system(matrix[c][:, c].tocsr(), matrix[e][:, c].tocsr(), coupling)
    assert lower.flags.f_contiguous and not np.any(np.triu(lower, 1))
    # the reference: S as the module formed it with scipy sparse products before schur_compiled
    n_cc, n_ec, w = matrix[c][:, c], matrix[e][:, c], coupling
    x = n_cc.toarray() - (n_ec.T @ w).toarray()
    reference = (x + x.T) * 0.5
    # Both compute X_ij = N_CC[i, j] − Σ_r N_EC[r, i] W[r, j] from the same N and W, in different orders: a
    # sum of t + 1 terms (t ≤ the most E rows coupled to one C column) is within γ_{t+1} Σ|terms| of the exact
    # one (Higham, Accuracy and Stability of Numerical Algorithms, 2002, §3.1), so the two X differ by at most
    # 2γ_{t+1} B, B = |N_CC| + |N_EC|ᵀ|W|.  The reference then averages X_ij with X_ji (their difference is
    # X's own rounding asymmetry, ½|X − Xᵀ|) and rounds once more (ε·½(|X| + |Xᵀ|)).
    t = int(np.diff(n_ec.tocsc().indptr).max())
    eps = np.finfo(float).eps
    gamma = (t + 1) * eps / (1 - (t + 1) * eps)
    bound = abs(n_cc).toarray() + (abs(n_ec).T @ abs(w)).toarray()
    tolerance = 2 * gamma * bound + 0.5 * np.abs(x - x.T) + eps * 0.5 * (np.abs(x) + np.abs(x.T))
    below = np.tril_indices_from(lower)
    assert np.all(np.abs(lower - reference)[below] <= tolerance[below])
    assert np.max(tolerance) < 1e-12 * np.max(np.abs(reference))     # a bound at rounding level, not a loose one
    # ‖S‖₁ of the full symmetric S, against numpy's norm of it (sums in another order: a relative ε·|C|)
    full = np.tril(lower) + np.tril(lower, -1).T
    assert kernels.symmetric_one_norm(lower) == pytest.approx(np.linalg.norm(full, 1), rel=full.shape[0] * eps)


def test_step_ratio_bounds_the_largest_step_in_sigma(archive):
    adjustment, _ = build_adjustment(archive, linear_solver="schur")
    misclosure, design = adjustment.linearize(adjustment.start_vector())
    normal = adjustment.normal_equations(design)
    step = normal.solve(misclosure)
    sigma = np.sqrt(np.diag(normal.inverse()))
    assert normal.step_ratio(step) >= np.max(np.abs(step) / sigma)


def test_singular_eliminated_block_is_named(archive):
    # a landmark without prior seen in one photo: one direction cannot fix two coordinates
    problem, lonely = seen_once(archive)
    adjustment, _ = build_adjustment(problem, linear_solver="schur")
    blocks = [type(b)(b.name, b.value, b.labels) if b.name == f"landmark:{lonely}" else b
              for b in adjustment.blocks.values()]
    free = Adjustment(blocks, adjustment.groups, linear_solver="schur",
                      eliminate=adjustment.eliminate)
    with pytest.raises(SingularConfigurationError, match=f"landmark:{lonely}"):
        free.solve()


def test_zero_column_is_named():
    import scipy.sparse as sp
    design = sp.csr_matrix(np.array([[1.0, 0.0], [2.0, 0.0]]))
    with pytest.raises(SingularConfigurationError, match="b.y"):
        SchurNormalEquations(design, ["b.x", "b.y"], [("b", slice(0, 2))])


def test_weakest_direction_agrees_with_dense(archive):
    dense, sparse = _both(archive)
    assert sparse.normal_equations.weakest() == dense.normal_equations.weakest()


def test_rows_and_submatrices_read_from_the_csr_arrays_equal_scipys_indexing():
    from adjust.engine.schur import _compact_rows, _submatrix
    rng = np.random.default_rng(5)
    matrix = sp.random(40, 30, density=0.08, format="csr", random_state=6)
    matrix.sum_duplicates()
    dense = matrix.toarray()
    for rows in (np.array([3, 0, 17, 3]), np.array([], dtype=np.intp), np.flatnonzero(dense.sum(axis=1) == 0)[:2]):
        support, values = _compact_rows(matrix, rows)
        assert np.all(np.diff(support) > 0)
        expected = dense[rows]
        np.testing.assert_array_equal(values, expected[:, support])
        assert not np.any(np.delete(expected, support, axis=1))        # nothing outside the support
        cols = rng.integers(0, 30, size=7)
        np.testing.assert_array_equal(_submatrix(matrix, rows, cols), dense[np.ix_(rows, cols)])


@pytest.mark.parametrize("linear_solver", ["schur", "dense"])
def test_block_covariances_equal_each_blocks_own(archive, linear_solver):
    # many blocks at once (landmarks 2 × 2 in E, stations and cameras in C) against one block at a time
    adjustment, _ = build_adjustment(archive, linear_solver=linear_solver)
    together, alone = adjustment.solve(), adjustment.solve()
    names = [b for b in adjustment.columns]
    assert {adjustment.blocks[b].size for b in names} >= {1, 2}
    blocks = together.block_covariances(names)
    for name in names:
        expected = alone.normal_equations.selected(*(np.arange(adjustment.columns[name].start,
                                                               adjustment.columns[name].stop),) * 2)
        assert np.allclose(blocks[name], expected, rtol=1e-12, atol=1e-12 * np.max(np.abs(expected))), name
