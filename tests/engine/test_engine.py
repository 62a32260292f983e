"""The Gauss-Markov engine on problems that are not photos, against independent dense computations."""

import numpy as np
import pytest

from adjust import Adjustment, ConvergenceError, Model, ObservationGroup, ParameterBlock
from adjust.errors import ProblemError, SingularConfigurationError


class Line(Model):
    """y_i = a + b·t_i (linear, one block (a, b))."""

    def __init__(self, t):
        self.t = np.asarray(t, float)

    def predict(self, ab):
        return ab[0] + ab[1] * self.t

    def jacobian(self, ab):
        return [np.column_stack([np.ones_like(self.t), self.t])]


class Circle(Model):
    """Distances from a centre (x, y) to points: ρ_i = ‖P_i − C‖ − R (non-linear, two blocks)."""

    def __init__(self, points):
        self.points = np.asarray(points, float)

    def predict(self, centre, radius):
        return np.linalg.norm(self.points - centre, axis=1) - radius[0]

    def jacobian(self, centre, radius):
        d = self.points - centre
        return [-d / np.linalg.norm(d, axis=1)[:, None], -np.ones((len(d), 1))]


def _gls(design, l, cov):
    """Reference generalised least squares with an explicit dense inverse."""
    weight = np.linalg.inv(cov)
    normal_inverse = np.linalg.inv(design.T @ weight @ design)
    x = normal_inverse @ design.T @ weight @ l
    v = design @ x - l
    return x, normal_inverse, v, weight


def test_linear_model_with_correlated_observations_equals_dense_gls():
    rng = np.random.default_rng(0)
    t = np.linspace(0, 10, 12)
    root = rng.normal(size=(12, 12))
    cov = root @ root.T / 12 + 0.5 * np.eye(12)
    y = 1.0 + 0.3 * t + np.linalg.cholesky(cov) @ rng.normal(size=12)
    group = ObservationGroup("line", Line(t), ("ab",), y, cov, tuple(map(str, range(12))))
    result = Adjustment([ParameterBlock("ab", [0.0, 0.0], ("a", "b"))], [group]).solve()
    design = np.column_stack([np.ones_like(t), t])
    x, q, v, p = _gls(design, y, cov)
    assert np.allclose(result.value("ab"), x, rtol=1e-10)
    assert np.allclose(result.covariance_prior, q, rtol=1e-10)
    assert np.allclose(result.residuals("line"), v, rtol=1e-9, atol=1e-12)
    assert result.redundancy == 10
    assert np.isclose(result.variance_factor, v @ p @ v / 10, rtol=1e-10)
    assert np.allclose(result.covariance_posterior, result.variance_factor * q, rtol=1e-10)
    # redundancy numbers r_i = (Q_vv P)_ii from the dense formula; they sum to r
    qvv = cov - design @ q @ design.T
    assert np.allclose(result.redundancy_numbers("line"), np.diag(qvv @ p), atol=1e-10)
    assert np.isclose(result.redundancy_numbers("line").sum(), 10)
    assert np.allclose(result.residual_cofactor("line"), qvv, atol=1e-10)


def test_a_reobserved_adjustment_moves_by_the_gain_times_the_change():
    """x̂(l + δl) − x̂(l) = (AᵀPA)⁻¹AᵀP δl exactly for a linear model (dense GLS), weights and blocks unchanged."""
    t = np.linspace(0, 10, 12)
    sigma = np.linspace(0.05, 0.2, 12)
    y = 1.0 + 0.3 * t + sigma * np.random.default_rng(5).normal(size=12)
    change = np.random.default_rng(6).normal(size=12)
    group = ObservationGroup("line", Line(t), ("ab",), y, np.diag(sigma ** 2), tuple(map(str, range(12))))
    adjustment = Adjustment([ParameterBlock("ab", [0.0, 0.0], ("a", "b"))], [group])
    first = adjustment.solve()
    again = adjustment.reobserved({"line": y + change}, start={"ab": first.value("ab")})
    assert np.array_equal(again.group_by_name["line"].values, y + change)
    assert np.array_equal(adjustment.group_by_name["line"].values, y)          # the original is untouched
    design = np.column_stack([np.ones_like(t), t])
    weights = np.diag(sigma ** -2)
    gain = np.linalg.solve(design.T @ weights @ design, design.T @ weights)
    assert np.allclose(again.solve().value("ab") - first.value("ab"), gain @ change, rtol=1e-10, atol=1e-12)
    assert np.allclose(again.solve().covariance_prior, first.covariance_prior, rtol=1e-12)
    with pytest.raises(ProblemError, match="no observation group 'other'"):
        adjustment.reobserved({"other": y})


def test_sigma0_scales_cofactors_not_covariances():
    t = np.arange(6.0)
    y = 2 + t + np.array([0.1, -0.2, 0.05, 0.3, -0.1, 0.0])
    results = []
    for sigma0 in (1.0, 0.5):
        group = ObservationGroup("line", Line(t), ("ab",), y, 0.04 * np.eye(6), tuple("abcdef"))
        results.append(Adjustment([ParameterBlock("ab", [0, 0], ("a", "b"))], [group], sigma0=sigma0).solve())
    one, half = results
    assert np.allclose(one.covariance_prior, half.covariance_prior)           # Σ_xx = (AᵀΣ⁻¹A)⁻¹
    assert np.allclose(half.cofactor, one.cofactor * 4)                       # Q_xx = Σ_xx / σ0²
    assert np.isclose(half.variance_factor, one.variance_factor * 0.25)       # σ̂0² = σ0²·vᵀΣ⁻¹v/r
    assert np.allclose(half.covariance_posterior, one.covariance_posterior)


def test_stochastic_block_equals_a_pseudo_observation_in_a_dense_computation():
    rng = np.random.default_rng(1)
    t = np.linspace(-1, 1, 5)
    y = 0.5 + 2.0 * t + rng.normal(0, 0.1, 5)
    prior, prior_cov = np.array([0.4, 2.2]), np.array([[0.01, 0.002], [0.002, 0.04]])
    group = ObservationGroup("line", Line(t), ("ab",), y, 0.01 * np.eye(5), tuple("abcde"))
    result = Adjustment([ParameterBlock("ab", prior, ("a", "b"), "stochastic", prior_cov)], [group]).solve()
    design = np.vstack([np.column_stack([np.ones(5), t]), np.eye(2)])
    cov = np.block([[0.01 * np.eye(5), np.zeros((5, 2))], [np.zeros((2, 5)), prior_cov]])
    x, q, v, p = _gls(design, np.concatenate([y, prior]), cov)
    assert np.allclose(result.value("ab"), x, rtol=1e-10)
    assert np.allclose(result.covariance_prior, q, rtol=1e-10)
    assert result.redundancy == 5
    assert np.allclose(result.residuals("prior:ab"), v[5:], atol=1e-12)
    assert np.isclose(result.variance_factor, v @ p @ v / 5, rtol=1e-10)


def test_fixed_block_is_held():
    t = np.arange(5.0)
    group = ObservationGroup("circle", Circle(np.column_stack([np.cos(t), np.sin(t)]) * 2), ("c", "R"),
                             np.zeros(5), 1e-4 * np.eye(5), tuple("abcde"))
    result = Adjustment([ParameterBlock("c", [0.1, -0.1], ("x", "y")),
                         ParameterBlock("R", [2.0], ("R",), "fixed")], [group]).solve()
    assert result.value("R")[0] == 2.0
    assert np.allclose(result.value("c"), 0, atol=1e-9)
    assert np.all(result.covariance("R") == 0)
    assert result.redundancy == 3


def test_non_linear_circle_converges_from_a_poor_start_and_matches_monte_carlo():
    rng = np.random.default_rng(7)
    angles = np.linspace(0, 2 * np.pi, 9, endpoint=False)
    truth_c, truth_r = np.array([3.0, -1.0]), 5.0
    points = truth_c + truth_r * np.column_stack([np.cos(angles), np.sin(angles)])
    sigma = 0.05

    def solve(noise):
        group = ObservationGroup("circle", Circle(points + 0), ("c", "R"), noise, sigma ** 2 * np.eye(9),
                                 tuple(map(str, range(9))))
        return Adjustment([ParameterBlock("c", [0.0, 0.0], ("x", "y")),
                           ParameterBlock("R", [1.0], ("R",))], [group]).solve()

    first = solve(rng.normal(0, sigma, 9))
    assert first.converged and first.iterations > 2
    runs = 1000
    estimates = np.array([np.concatenate([r.value("c"), r.value("R")])
                          for r in (solve(rng.normal(0, sigma, 9)) for _ in range(runs))])
    empirical = np.cov(estimates.T)
    predicted = first.covariance_prior
    # sampling sd of a variance: σ²·sqrt(2/(N−1)) ≈ 4.5 %; 4 sd (non-linearity is negligible: σ/R = 1 %)
    assert np.allclose(np.diag(empirical), np.diag(predicted), rtol=4 * np.sqrt(2 / (runs - 1)))
    assert np.allclose(estimates.mean(axis=0), [*truth_c, truth_r], atol=4 * np.sqrt(np.diag(predicted) / runs))


def test_singular_normal_matrix_names_the_undetermined_parameters():
    class Sum(Model):
        def predict(self, a, b):
            return np.full(3, a[0] + b[0])

        def jacobian(self, a, b):
            return [np.ones((3, 1)), np.ones((3, 1))]

    group = ObservationGroup("sum", Sum(), ("a", "b"), [1.0, 1.1, 0.9], np.eye(3), ("1", "2", "3"))
    adjustment = Adjustment([ParameterBlock("a", [0.0], ("value",)), ParameterBlock("b", [0.0], ("value",))],
                            [group])
    with pytest.raises(SingularConfigurationError, match=r"a\.value.*b\.value|b\.value.*a\.value"):
        adjustment.solve()


def test_parameter_nobody_observes_is_reported():
    t = np.arange(4.0)
    group = ObservationGroup("line", Line(t), ("ab",), t, np.eye(4), tuple("abcd"))
    adjustment = Adjustment([ParameterBlock("ab", [0, 0], ("a", "b")), ParameterBlock("z", [0.0], ("z",))], [group])
    with pytest.raises(SingularConfigurationError, match="do not determine z.z"):
        adjustment.solve()


def test_too_few_iterations_raise_a_convergence_error():
    angles = np.linspace(0, 2 * np.pi, 6, endpoint=False)
    group = ObservationGroup("circle", Circle(5 * np.column_stack([np.cos(angles), np.sin(angles)])),
                             ("c", "R"), np.zeros(6), 1e-4 * np.eye(6), tuple("abcdef"))
    adjustment = Adjustment([ParameterBlock("c", [1.0, 1.0], ("x", "y")), ParameterBlock("R", [1.0], ("R",))],
                            [group])
    with pytest.raises(ConvergenceError, match="no convergence in 2 iterations"):
        adjustment.solve(max_iterations=2)


def test_group_with_a_non_positive_definite_covariance_is_refused():
    group = ObservationGroup("line", Line([0, 1]), ("ab",), [0, 1], [[1, 2], [2, 1]], ("a", "b"))
    with pytest.raises(ProblemError, match="line.*not positive definite"):
        Adjustment([ParameterBlock("ab", [0, 0], ("a", "b"))], [group])


def test_caller_blocks_are_not_modified():
    block = ParameterBlock("ab", [0.0, 0.0], ("a", "b"))
    group = ObservationGroup("line", Line([0, 1, 2]), ("ab",), [1, 2, 3.1], np.eye(3), tuple("abc"))
    Adjustment([block], [group]).solve()
    assert np.all(block.value == 0)


def test_correlations_across_groups_by_joining_them_equal_dense_gls():
    from adjust import join_groups
    rng = np.random.default_rng(4)
    t1, t2 = np.linspace(0, 5, 6), np.linspace(1, 9, 5)
    root = rng.normal(size=(11, 11))
    cov = root @ root.T / 11 + 0.3 * np.eye(11)          # cross-covariances between the two groups
    y = np.concatenate([1 + 0.5 * t1, 1 + 0.5 * t2]) + np.linalg.cholesky(cov) @ rng.normal(size=11)
    g1 = ObservationGroup("first", Line(t1), ("ab",), y[:6], cov[:6, :6], tuple("abcdef"))
    g2 = ObservationGroup("second", Line(t2), ("ab",), y[6:], cov[6:, 6:], tuple("vwxyz"))
    joined = join_groups("both", [g1, g2], cov)
    result = Adjustment([ParameterBlock("ab", [0, 0], ("a", "b"))], [joined]).solve()
    design = np.column_stack([np.ones(11), np.concatenate([t1, t2])])
    x, q, v, p = _gls(design, y, cov)
    assert np.allclose(result.value("ab"), x, rtol=1e-10)
    assert np.allclose(result.covariance_prior, q, rtol=1e-10)
    assert np.allclose(result.redundancy_numbers("both"), np.diag((cov - design @ q @ design.T) @ p), atol=1e-10)
    # and it differs from treating the groups as independent
    separate = Adjustment([ParameterBlock("ab", [0, 0], ("a", "b"))], [g1, g2]).solve()
    assert not np.allclose(separate.covariance_prior, q, rtol=1e-3)


def test_joint_prior_on_several_blocks_equals_dense_gls():
    from adjust import Identity
    t = np.linspace(0, 1, 4)
    y = np.array([1.0, 1.4, 1.9, 2.6])

    class TwoLines(Model):
        def predict(self, a, b):
            return a[0] + b[0] * t

        def jacobian(self, a, b):
            return [np.ones((4, 1)), t[:, None]]

    prior = np.array([0.9, 1.5])
    prior_cov = np.array([[0.04, 0.03], [0.03, 0.09]])
    groups = [ObservationGroup("line", TwoLines(), ("a", "b"), y, 0.01 * np.eye(4), tuple("abcd")),
              ObservationGroup("prior", Identity([1, 1]), ("a", "b"), prior, prior_cov, ("a", "b"))]
    result = Adjustment([ParameterBlock("a", [0.0], ("a",)), ParameterBlock("b", [0.0], ("b",))], groups).solve()
    design = np.vstack([np.column_stack([np.ones(4), t]), np.eye(2)])
    cov = np.block([[0.01 * np.eye(4), np.zeros((4, 2))], [np.zeros((2, 4)), prior_cov]])
    x, q, _, _ = _gls(design, np.concatenate([y, prior]), cov)
    assert np.allclose(np.concatenate([result.value("a"), result.value("b")]), x, rtol=1e-10)
    assert np.allclose(result.covariance_prior, q, rtol=1e-10)


def _docs_block(repo_root, marker):
    text = (repo_root / "docs/models.md").read_text()
    start = text.index(marker)
    block = text[text.index("```python", start) + len("```python"):]
    return block[:block.index("```")]


def test_the_user_defined_model_of_the_docs_runs_as_written(repo_root, capsys):
    code = _docs_block(repo_root, "### A model of your own")
    namespace = {}
    exec(compile(code, "docs/models.md", "exec"), namespace)
    result = namespace["result"]
    assert result.redundancy == 5 and result.converged
    assert np.allclose(result.value("centre"), [3, -1], atol=0.05) and abs(result.value("radius")[0] - 5) < 0.05
    assert "[" in capsys.readouterr().out


def test_check_jacobian_names_a_wrong_derivative():
    class WrongLine(Line):
        def jacobian(self, ab):
            return [np.column_stack([np.ones_like(self.t), 2 * self.t])]   # ∂/∂b off by a factor 2

    group = ObservationGroup("line", WrongLine(np.arange(5.0)), ("ab",), np.arange(5.0), np.eye(5), tuple("abcde"))
    adjustment = Adjustment([ParameterBlock("ab", [1.0, 1.0], ("a", "b"))], [group])
    from adjust import JacobianError
    with pytest.raises(JacobianError, match=r"group line: ∂f/∂ab\[4, 1\] is 8 analytically but 4"):
        adjustment.solve(check_jacobian=True)


def test_check_jacobian_passes_for_the_built_in_photo_models(repo_root):
    import adjust
    for model in ("collinearity", "cross-ratio"):
        adjustment, _ = adjust.build_adjustment(adjust.load(repo_root / "examples/barcelona_port.toml"), model)
        adjustment.check_jacobians()


def test_a_model_needs_predict_and_jacobian_or_evaluate():
    class Nothing(Model):
        pass

    with pytest.raises(NotImplementedError, match="Nothing: implement predict and jacobian, or evaluate"):
        Nothing().predict(np.zeros(1))

    class OnlyEvaluate(Model):
        def evaluate(self, x):
            return 2 * x, [2 * np.eye(x.size)]

    assert np.allclose(OnlyEvaluate().predict(np.ones(2)), 2) and OnlyEvaluate().jacobian(np.ones(2))[0].shape == (2, 2)


def test_joint_prior_must_cover_stochastic_blocks_once():
    from adjust.engine.adjustment import Adjustment
    from adjust.errors import ProblemError
    from adjust.engine.model import Identity, ObservationGroup
    from adjust.engine.parameters import STOCHASTIC, JointPrior, ParameterBlock
    a = ParameterBlock("a", [0.0, 0.0], ("x", "y"), STOCHASTIC, np.eye(2))
    b = ParameterBlock("b", [1.0, 0.0], ("x", "y"))
    group = ObservationGroup("g", Identity([2, 2]), ("a", "b"), [0.0, 0.0, 1.0, 0.0], np.eye(4), tuple("pqrs"))
    with pytest.raises(ProblemError, match="'b' is not a stochastic block"):
        Adjustment([a, b], [group], joint_priors=[JointPrior("j", ("a", "b"), np.eye(4))])
    c = ParameterBlock("c", [1.0, 0.0], ("x", "y"), STOCHASTIC, np.eye(2))
    with pytest.raises(ProblemError, match="in two joint priors"):
        Adjustment([a, c], [], joint_priors=[JointPrior("j", ("a", "c"), np.eye(4)), JointPrior("k", ("a",), np.eye(2))])
    adjustment = Adjustment([a, c], [], joint_priors=[JointPrior("j", ("a", "c"), np.eye(4))])
    assert [g.name for g in adjustment.prior_groups] == ["prior:j"]
    assert adjustment.prior_rows["c"] == ("prior:j", slice(2, 4))


def test_a_non_finite_normal_matrix_is_a_singular_configuration_naming_its_parameters():
    from adjust.engine.linalg import NormalEquations
    from adjust.errors import SingularConfigurationError

    design = np.eye(4)[:, :3] + 0.1
    design[2, 1] = np.nan
    with pytest.raises(SingularConfigurationError, match=r"do not determine b.*not finite"):
        NormalEquations(design, ["a", "b", "c"])


def test_a_selection_predicts_and_differentiates_the_chosen_rows_of_its_model():
    """Selection (a frame photo's principal point prior: rows 1, 2 of its interior block; the stereo example's x₂
    without y₂) is its model's rows, values and Jacobians alike, checked against central differences."""
    from adjust.engine.model import Identity, Selection, numerical_jacobian
    points = np.array([[0.0, 0.0], [3.0, 4.0], [6.0, 8.0]])
    circle, block = Circle(points), [np.array([1.0, 1.0]), np.array([2.0])]
    chosen = Selection(circle, [2, 0])
    np.testing.assert_array_equal(chosen.predict(*block), circle.predict(*block)[[2, 0]])
    for analytic, numeric in zip(chosen.jacobian(*block), numerical_jacobian(chosen, block)):
        np.testing.assert_allclose(analytic, numeric, rtol=1e-7, atol=1e-9)
    prior = Selection(Identity(3), [1, 2])
    assert prior.predict(np.array([1500.0, 320.0, 240.0])).tolist() == [320.0, 240.0]
    assert prior.jacobian(np.zeros(3))[0].tolist() == [[0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]
    assert prior.kind == Identity(3).kind


def test_a_misspelt_solver_option_is_refused_by_name(repo_root):
    """Once a TypeError naming an internal function (gauss_newton() got an unexpected keyword argument)."""
    import adjust
    problem = adjust.load(repo_root / "examples/barcelona_port.toml")
    with pytest.raises(ProblemError, match="the gauss-newton backend takes max_iterations, xtol, ftol, progress; "
                                           "not max_iteratons$"):
        adjust.solve(problem, max_iteratons=3)
    adjustment, _ = adjust.build_adjustment(problem)
    with pytest.raises(ProblemError, match="not tolerance$"):
        adjustment.solve(tolerance=1e-9)
    assert adjustment.solve(max_iterations=5, xtol=1e-10).converged


def test_the_result_takes_the_backends_last_linearisation(repo_root, monkeypatch):
    """Gauss-Newton linearises at the start and after each step; the result's statistics reuse the last one
    (at the estimate) instead of linearising again: iterations + 1 linearisations in all."""
    import adjust
    from adjust.engine.adjustment import Adjustment

    adjustment, _ = adjust.build_adjustment(adjust.load(repo_root / "examples" / "barcelona_port.toml"))
    calls = []
    original = Adjustment.linearize
    monkeypatch.setattr(Adjustment, "linearize", lambda self, x: calls.append(1) or original(self, x))
    result = adjustment.solve()
    assert len(calls) == result.iterations + 1
    misclosure, design = original(adjustment, result.x)
    np.testing.assert_array_equal(result.misclosure, misclosure)
    np.testing.assert_array_equal(result.design.toarray() if hasattr(result.design, "toarray") else result.design,
                                  design.toarray() if hasattr(design, "toarray") else design)
