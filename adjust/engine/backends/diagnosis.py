"""Why an iteration did not converge: the blocks, the pattern of the steps, the models' domains.

:func:`non_convergence` is the :class:`~adjust.errors.ConvergenceError` of a Gauss-Newton run out of
iterations; :func:`domain_notes` words the groups whose model rejects the values reached
(:meth:`Model.check <adjust.engine.model.Model.check>`), for both backends.
"""

from __future__ import annotations

import numpy as np

from adjust.errors import ConvergenceError
from adjust.engine.termination import COST_RESOLUTION, TWO_CYCLE

__all__ = ["non_convergence", "domain_notes", "NAMED_BLOCKS"]

#: Number of parameter blocks named as carrying the last step.
NAMED_BLOCKS = 4
#: A cost within this (relative) of the last one counts as flat.
FLAT_COST = 1e3 * COST_RESOLUTION


def domain_notes(problems, what="has left the domain of its model"):
    """One note per group of ``problems`` ((group, reason) pairs of
    :meth:`~adjust.engine.adjustment.Adjustment.domain_problems`), its reasons joined."""
    reasons = {}
    for group, reason in problems:
        reasons.setdefault(group, []).append(reason)
    return [f"{group} {what} ({'; '.join(r)}): a spurious solution, from a wrong start of its blocks"
            for group, r in reasons.items()]


def _step_in_sigma(adjustment, normal, step):
    """{block: max_i |δ_i|/σ_i} of the blocks that may carry the step (σ_i from the last normal equations).

    Candidates by the cheap bound |δ_i|·‖Ã_i‖ ≥ |δ_i|/σ_i, then their σ_i exactly: a few solves with
    unit vectors, not the inverse.
    """
    bound = np.abs(step) * normal.scale
    names = list(adjustment.columns)
    per_block = np.array([bound[adjustment.columns[n]].max() for n in names])
    candidates = [names[i] for i in np.argsort(-per_block)[:2 * NAMED_BLOCKS] if per_block[i] > 0]
    columns = [np.arange(adjustment.columns[n].start, adjustment.columns[n].stop) for n in candidates]
    flat = np.concatenate(columns)
    units = np.zeros((adjustment.n_parameters, flat.size))
    units[flat, np.arange(flat.size)] = 1.0
    sigma = dict(zip(flat, np.sqrt(np.abs(np.diag(normal.apply_inverse(units)[flat])))))
    return {n: max(abs(step[i]) / sigma[i] for i in cols) for n, cols in zip(candidates, columns)}


def non_convergence(adjustment, normal, x, taken, ratios, history, headline):
    """The :class:`ConvergenceError` of an iteration that ran out of iterations, saying why.

    Names the blocks that carry the last step (|δ_i|/σ_i); says whether the step reverses its
    direction every iteration (a two-cycle: the Gauss-Newton map is unstable there, typically at a
    spurious stationary point) or is still shrinking (too few iterations), for how many iterations
    the cost has been flat, and which groups' models reject the values reached.  ``taken``: the last
    (up to) two steps taken; ``ratios``: every step's max |δ_i|/σ_i; ``history``: the costs.  The error
    carries ``blocks`` (the names) and ``problems`` ((group, reason) pairs).
    """
    notes, blocks = [], []
    step = taken[-1] if taken else np.zeros(adjustment.n_parameters)
    if np.any(step):
        in_sigma = _step_in_sigma(adjustment, normal, step)
        largest = max(in_sigma.values())
        blocks = sorted((n for n in in_sigma if in_sigma[n] >= 0.1 * largest), key=lambda n: -in_sigma[n])
        blocks = blocks[:NAMED_BLOCKS]
        shown = ", ".join(f"{n} ({in_sigma[n]:.2g} σ)" for n in blocks)
        cosine = (float(taken[0] @ taken[1] / (np.linalg.norm(taken[0]) * np.linalg.norm(taken[1])))
                  if len(taken) == 2 and np.any(taken[0]) else 0.0)
        if cosine < TWO_CYCLE:
            notes.append(f"the step taken reverses its direction every iteration (a two-cycle, cos {cosine:.3f}) in "
                         f"{shown}")
        elif len(ratios) >= 4 and all(b < 0.9 * a for a, b in zip(ratios[-4:-1], ratios[-3:])):
            rate = (ratios[-1] / ratios[-4]) ** (1 / 3)
            notes.append(f"the step taken, in {shown}, is still shrinking (×{rate:.2g} per iteration): more "
                         f"iterations (max_iterations) may converge")
        else:
            notes.append(f"the step taken is carried by {shown}")
    flat = 0
    for value in reversed(history[:-1]):
        if abs(value - history[-1]) > FLAT_COST * abs(history[-1]):
            break
        flat += 1
    if flat >= 2:
        notes.append(f"the cost has stayed within {FLAT_COST:.0e} of itself for the last {flat} iterations")
    problems = adjustment.domain_problems(x)
    notes += domain_notes(problems)
    error = ConvergenceError(headline + (": " + "; ".join(notes) if notes else ""))
    error.blocks, error.problems = tuple(blocks), tuple(problems)
    return error
