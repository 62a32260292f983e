"""The line search's acceptance and the stopping rule (adjust.engine.termination), and their one use.

The compiled stack compiles the very functions the single path and the numpy
stack call; these tests show that compiled and Python give the same decision
on random inputs drawn around every threshold (copies drift in their
decisions first), on numpy arrays as on scalars.
"""

import numpy as np
import pytest

import adjust
from adjust.engine import termination
from helpers import need, ONE_PHOTO_SCENES, one_photo_problem

compiled = need("adjust.kernels.compiled")

PREDICATES = ("step_accepted", "termination_status", "at_cost_floor", "relaxation")


def _around(rng, centre, count, decades=3.0):
    """Values within ``decades`` orders of magnitude of ``centre``, a tenth of them exactly on it."""
    values = centre * 10.0 ** rng.uniform(-decades, decades, count)
    values[rng.random(count) < 0.1] = centre
    return values


def _with_specials(rng, values):
    """A few of ``values`` replaced by NaN, ±inf and 0."""
    values = values.copy()
    where = rng.random(len(values)) < 0.08
    values[where] = rng.choice([np.nan, np.inf, -np.inf, 0.0], where.sum())
    return values


def _inputs(rng, count=3000):
    cost = _with_specials(rng, 10.0 ** rng.uniform(-20, 4, count))
    relative_change = rng.choice([-1.0, 1.0], count) * _around(rng, 1e-10, count, 6)
    relative_change[rng.random(count) < 0.1] = 0.0
    xtol = rng.choice([0.0, 1e-10, 1e-6], count)
    norms = np.where(rng.random(count) < 0.1, 0.0, 10.0 ** rng.uniform(-20, 4, count))
    return {
        "ratio": _with_specials(rng, np.where(rng.random(count) < 0.5, _around(rng, termination.FLAT_STEP, count),
                                              _around(rng, 1e-10, count))),
        "resolution": np.where(rng.random(count) < 0.3, 0.0, _around(rng, 1e-10, count)),
        "cost": cost,
        "previous": cost * (1 + relative_change),
        "trial": _with_specials(rng, cost * (1 + rng.choice([-1.0, 1.0], count) * _around(rng, 1e-12, count))),
        "predicted": _with_specials(rng, cost * _around(rng, termination.COST_RESOLUTION, count)),
        "halving": rng.integers(0, 3, count),
        "xtol": xtol,
        "ftol": rng.choice([0.0, 1e-14, termination.FTOL], count),
        "norms": norms,
        "dot": norms * np.where(rng.random(count) < 0.1, termination.TWO_CYCLE, rng.uniform(-1, 1, count)),
        "factor": 0.5 ** rng.integers(0, 6, count),
    }


def _arguments(name, v):
    return {"step_accepted": (v["trial"], v["cost"], v["predicted"], v["halving"]),
            "termination_status": (v["ratio"], v["resolution"], v["previous"], v["cost"], v["xtol"], v["ftol"]),
            "at_cost_floor": (v["ratio"],), "relaxation": (v["dot"], v["norms"], v["factor"])}[name]


@pytest.mark.parametrize("name", PREDICATES)
def test_the_compiled_predicate_is_the_engines_function_compiled(name):
    assert getattr(compiled, name).py_func is getattr(termination, name)


@pytest.mark.parametrize("seed", range(3))
@pytest.mark.parametrize("name", PREDICATES)
def test_python_and_compiled_predicates_decide_alike_on_random_inputs(name, seed):
    python, jitted = getattr(termination, name), getattr(compiled, name)
    arguments = _arguments(name, _inputs(np.random.default_rng(seed)))
    rows = list(zip(*arguments))
    with np.errstate(invalid="ignore"):              # inf − inf: NaN, as in the kernels
        on_arrays = python(*arguments)
        on_scalars = np.array([python(*(a.item() for a in row)) for row in rows])
    on_compiled = np.array([jitted(*(a.item() for a in row)) for row in rows])
    np.testing.assert_array_equal(on_scalars, on_arrays)
    np.testing.assert_array_equal(on_compiled, on_arrays)
    outcomes = {"termination_status": 3, "relaxation": 7}.get(name, 2)     # relaxation: 1, and 2⁻¹ … 2⁻⁶
    assert len(np.unique(on_arrays)) == outcomes                                # every outcome occurs


def test_the_stopping_rule_on_its_edges():
    status = termination.termination_status
    assert status(0.9e-10, 0.0, 1.0, 1.0, 1e-10, 1e-10) == termination.STEP_BELOW_XTOL
    assert status(1e-10, 0.0, 1.0, 1.0, 1e-10, 1e-10) == termination.COST_BELOW_FTOL   # xtol is strict
    assert status(1e-10, 2e-10, 1.0, 1.0, 1e-10, 1e-10) == termination.STEP_BELOW_XTOL   # the float spacing
    assert status(0.9e-8, 0.0, 1.0 + 0.9e-10, 1.0, 1e-10, 1e-10) == termination.COST_BELOW_FTOL
    assert status(0.9e-8, 0.0, 1.0 + 2e-10, 1.0, 1e-10, 1e-10) == termination.NOT_CONVERGED
    assert status(1e-8, 0.0, 1.0, 1.0, 1e-10, 1e-10) == termination.NOT_CONVERGED   # FLAT_STEP is strict
    assert status(0.9e-8, 0.0, np.nextafter(1.0, 2.0), 1.0, 1e-10, 0.0) == termination.NOT_CONVERGED  # ftol = 0
    assert status(np.nan, 0.0, 1.0, 1.0, 1e-10, 1e-10) == termination.NOT_CONVERGED
    accepted = termination.step_accepted
    assert accepted(1.0 + 1e-12, 1.0, 1.0, 0) and not accepted(1.0 + 1e-11, 1.0, 1.0, 0)
    assert accepted(2.0, 1.0, 1e-10, 0) and not accepted(2.0, 1.0, 1e-10, 1)   # untested: the full step only
    assert not accepted(np.nan, 1.0, 0.0, 0) and accepted(0.0, 0.0, 1.0, 3)


def test_every_status_has_a_message():
    codes = (termination.NOT_CONVERGED, termination.STEP_BELOW_XTOL, termination.COST_BELOW_FTOL,
             termination.COST_AT_FLOOR)
    assert sorted(termination.MESSAGES) == sorted(codes) == [0, 1, 2, 3]


@pytest.mark.parametrize("name", sorted(ONE_PHOTO_SCENES))
def test_the_three_paths_stop_at_the_same_iteration_by_the_same_rule(name):
    """The single path, the numpy stack and the compiled stack on 12 noisy problems each: equal iteration
    counts and messages (the thresholds lie far above the paths' rounding, whatever the BLAS kernel)."""
    problems = [one_photo_problem(seed=seed, **ONE_PHOTO_SCENES[name]) for seed in range(100, 112)]
    single = [adjust.solve(problem) for problem in problems]
    expected = [(solution.iterations, solution.message) for solution in single]
    for engine in ("numpy", "compiled"):
        results = adjust.solve_many(problems, engine=engine)
        assert [r.solved_by for r in results] == ["batch"] * len(problems)
        assert [(r.iterations, r.message) for r in results] == expected, engine


def test_relaxation_halves_a_reversing_step_and_doubles_back_to_one():
    r = termination.relaxation
    assert r(0.0, 0.0, 1.0) == 1.0                               # no step before
    assert r(-0.95, 1.0, 1.0) == 0.5 and r(-0.95, 1.0, 0.25) == 0.125     # reverses: halved
    assert r(-0.85, 1.0, 0.5) == 1.0 and r(0.9, 1.0, 0.25) == 0.5          # not (cos > −0.9): doubled, up to 1
    assert termination.TWO_CYCLE == -0.9
    out = r(np.array([-1.0, 1.0, 0.0]), np.array([1.0, 1.0, 0.0]), np.array([0.5, 0.5, 0.5]))
    assert np.array_equal(out, [0.25, 1.0, 1.0])                 # element-wise, as the numpy stack calls it
