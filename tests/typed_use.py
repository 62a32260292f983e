"""A typed program that uses the public API, for ``mypy --strict`` (tests/test_public_api.py); runnable too.

Every call below goes into an annotated function of adjust (``--strict`` refuses a call into an untyped one)
and every result is used as its annotation says.
"""

from __future__ import annotations

from typing import Any

import numpy as np
import numpy.typing as npt

import adjust


def locate(path: str) -> tuple[npt.NDArray[np.float64], str, dict[str, Any]]:
    """The station, the report and the JSON of a problem file."""
    problem: adjust.Problem = adjust.load(path)
    solution: adjust.Solution = adjust.solve(problem, confidence=0.95)
    (station,) = solution.stations.values()
    xy: npt.NDArray[np.float64] = station.xy
    report: str = solution.summary()
    document: dict[str, Any] = solution.to_dict()
    return xy, report, document


def batch(paths: list[str]) -> list[float]:
    """The redundancies of many problems, through solve_many."""
    results: list[adjust.BatchResult] = adjust.solve_many([adjust.load(p) for p in paths])
    return [float(r.redundancy) for r in results]


def worst_residual(result: adjust.LocatedResult) -> float:
    """The largest |v| of any result, whichever path solved it (a Solution or a BatchResult)."""
    return max(abs(o.residual) for o in result.observations)


def both_paths(path: str) -> list[float]:
    """The same problem through the single path and the batch, read by one interface."""
    problem = adjust.load(path)
    return [worst_residual(adjust.solve(problem)), *(worst_residual(r) for r in adjust.solve_many([problem]))]


def design(path: str) -> list[str]:
    """The best five landmarks of a design problem."""
    ranking: adjust.SubsetRanking = adjust.rank_subsets(adjust.load(path), 5)
    return ranking.ids(0)


def engine() -> float:
    """One unknown measured twice, through the engine's own blocks and groups."""
    block = adjust.ParameterBlock("x", np.array([0.0]), ("value",))
    groups = [adjust.ObservationGroup(name, adjust.Identity(1), ("x",), np.array([value]), np.array([[1.0]]),
                                      (f"{name}.value",)) for name, value in (("first", 1.0), ("second", 3.0))]
    result: adjust.AdjustmentResult = adjust.Adjustment([block], groups).solve()
    return float(result.value("x")[0])


if __name__ == "__main__":
    print(locate("examples/barcelona_port.toml")[0], engine())
