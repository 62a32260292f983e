"""Every example's numbers, as they were when tests/golden/examples.json was written: a change that should keep
them (a refactoring, a faster path) must keep them.

Compared: the iteration count and the stopping message exactly, the redundancy, each station to 1e-10 of its
smaller σ (plus the rounding of the coordinate itself, 64 ε·|x|: a UTM coordinate of 10⁶ m carries 1.4e-10 m),
each station covariance entry and σ̂0 to 1e-9 relative. ``python tests/test_golden.py --write`` writes the file
anew from the installed program — only for a change that is meant to move the numbers, said in its commit.
"""

from __future__ import annotations

import json
import sys
from pathlib import Path

import numpy as np
import pytest

import adjust

ROOT = Path(__file__).resolve().parents[1]
GOLDEN = ROOT / "tests" / "golden" / "examples.json"
EPS = np.finfo(float).eps


def examples():
    """The example problem files (examples/*.toml and one folder down), by path relative to the repository."""
    paths = sorted(ROOT.glob("examples/*.toml")) + sorted(ROOT.glob("examples/*/*.toml"))
    return [str(p.relative_to(ROOT)) for p in paths]


def numbers(solution):
    """The golden numbers of a solution."""
    return {"iterations": solution.iterations, "message": solution.message, "converged": solution.converged,
            "redundancy": solution.redundancy, "sigma0_post": solution.sigma0_post,
            "stations": {sid: {"xy": s.xy.tolist(), "cov": s.covariance.tolist()}
                         for sid, s in solution.stations.items()},
            "heights": {pid: {"z": h.z, "sigma": h.sigma} for pid, h in solution.heights.items()}}


def solved(example):
    return numbers(adjust.solve(adjust.load(ROOT / example)))


@pytest.fixture(scope="module")
def golden():
    return json.loads(GOLDEN.read_text(encoding="utf-8"))


def test_the_golden_file_covers_every_example(golden):
    assert sorted(golden["examples"]) == sorted(examples())


@pytest.mark.parametrize("example", examples())
def test_an_example_keeps_its_numbers(golden, example):
    then, now = golden["examples"][example], solved(example)
    assert (now["iterations"], now["message"], now["converged"], now["redundancy"]) == \
        (then["iterations"], then["message"], then["converged"], then["redundancy"])
    assert sorted(now["stations"]) == sorted(then["stations"])
    for sid, station in then["stations"].items():
        xy, cov = np.array(station["xy"]), np.array(station["cov"])
        sigma = np.sqrt(np.linalg.eigvalsh(cov)[0])
        moved = np.abs(np.array(now["stations"][sid]["xy"]) - xy)
        assert np.all(moved <= 1e-10 * sigma + 64 * EPS * np.abs(xy)), (sid, moved / sigma)
        np.testing.assert_allclose(now["stations"][sid]["cov"], cov, rtol=1e-9, atol=1e-9 * np.abs(cov).max())
    assert sorted(now["heights"]) == sorted(then.get("heights", {}))     # a levelling network's points
    for pid, height in then.get("heights", {}).items():
        sigma = height["sigma"] or 1.0                      # a held height: σ 0, and it does not move
        assert abs(now["heights"][pid]["z"] - height["z"]) <= 1e-10 * sigma + 64 * EPS * abs(height["z"]), pid
        assert now["heights"][pid]["sigma"] == pytest.approx(height["sigma"], rel=1e-9, abs=1e-15)
    if then["sigma0_post"] is None:
        assert now["sigma0_post"] is None
    else:
        assert now["sigma0_post"] == pytest.approx(then["sigma0_post"], rel=1e-9)


def stacked_examples():
    """The examples a stack of solve_many takes (one horizontal or calibrated frame photo of the common shape)."""
    from adjust.location.stack import frame_shape, stack_shape

    return [e for e in examples() if stack_shape(adjust.load(ROOT / e)) is not None
            or frame_shape(adjust.load(ROOT / e)) is not None]


@pytest.mark.parametrize("engine", ["compiled", "numpy"])
@pytest.mark.parametrize("example", stacked_examples())
def test_the_stacks_keep_an_examples_numbers(golden, example, engine):
    """The single, stacked and compiled paths stop at the same iteration: solve_many of the example, by each
    engine, gives the golden iterations and the station to 1e-9 of its σ."""
    from adjust.kernels.gauss_newton import BATCH_CONDITION_LIMIT

    then = golden["examples"][example]
    (result,) = adjust.solve_many([adjust.load(ROOT / example)], engine=engine)
    if result.solved_by == "single":       # left to the single path by the stacks' margin of condition, only
        assert result.solution.adjustment.normal_equations.condition_number >= BATCH_CONDITION_LIMIT
    assert result.solved_by == "batch" or example == "examples/aneto_aligned.toml"
    assert (result.iterations, result.message, result.redundancy) == \
        (then["iterations"], then["message"], then["redundancy"])
    station = then["stations"][result.station_id]
    sigma = np.sqrt(np.linalg.eigvalsh(np.array(station["cov"]))[0])
    assert np.all(np.abs(result.xy - station["xy"]) <= 1e-9 * sigma + 64 * EPS * np.abs(station["xy"]))


def test_the_stacks_take_examples_of_both_kinds():
    from adjust.location.stack import frame_shape

    stacked = stacked_examples()
    assert any(frame_shape(adjust.load(ROOT / e)) is not None for e in stacked)
    assert len(stacked) >= 4


if __name__ == "__main__" and sys.argv[1:] == ["--write"]:
    import subprocess
    commit = subprocess.run(["git", "rev-parse", "--short", "HEAD"], cwd=ROOT, capture_output=True,
                            text=True).stdout.strip()
    GOLDEN.parent.mkdir(exist_ok=True)
    document = {"written_by": "python tests/test_golden.py --write", "commit": commit,
                "examples": {example: solved(example) for example in examples()}}
    GOLDEN.write_text(json.dumps(document, indent=1, ensure_ascii=False) + "\n", encoding="utf-8")
    print(f"{GOLDEN.relative_to(ROOT)}: {len(document['examples'])} examples at {commit}")
