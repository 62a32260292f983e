"""Observation groups of one model linearised together: a stack, one vectorised call for many groups.

Groups whose models share a :meth:`~adjust.engine.model.Model.stack_key` (and a class, a size and the
sizes of their blocks), each with a diagonal Σ_g, are evaluated by one
:meth:`~adjust.engine.model.Model.evaluate_stack` call per linearisation: the 2,000 photos of a large
bundle are seven calls (one per number of landmarks), not 2,000.  Their whitened misclosures
ẽ_g = L_g⁻¹(l_g − f_g) and design entries L_g⁻¹ ∂f_g/∂x_b are the same numbers as group by group; the
block values are gathered from one vector, the estimates followed by the fixed blocks' values.
"""

from __future__ import annotations

import numpy as np

__all__ = ["GroupStack", "stack_groups"]


def stack_groups(groups, diagonal_factor):
    """[[group, …], …]: the groups that can be stacked, by class, :meth:`stack_key`, size and block sizes.

    ``diagonal_factor(name)``: the diagonal of L_g, or None for a full Σ_g (such a group is not stacked).
    """
    stacks = {}
    for group in groups:
        key = group.model.stack_key()
        if key is None or diagonal_factor(group.name) is None:
            continue
        stacks.setdefault((type(group.model), key, group.size, len(group.blocks)), []).append(group)
    return list(stacks.values())


class GroupStack:
    """B observation groups evaluated as one: their rows, observations, whitening and where their entries go.

    Parameters
    ----------
    groups : list of ObservationGroup
        Groups of one key (:func:`stack_groups`).
    rows : dict
        ``{group name: slice}``, its rows of the design matrix.
    columns : dict
        ``{block name: slice}``, the columns of the estimated blocks.
    value_index : dict
        ``{block name: indices}`` of every block (estimated or fixed) in the value vector.
    diagonal_factor : callable
        ``name → `` the diagonal of L_g.
    """

    def __init__(self, groups, rows, columns, value_index, diagonal_factor):
        self.model = groups[0].model
        self.names = [g.name for g in groups]
        slots = range(len(groups[0].blocks))
        self.index = [np.stack([value_index[g.blocks[s]] for g in groups]) for s in slots]     # (B, k) each
        self.columns = [np.stack([np.arange(columns[b].start, columns[b].stop) if b in columns
                                  else np.full(value_index[b].size, -1) for b in (g.blocks[s] for g in groups)])
                        for s in slots]                                                       # −1: fixed
        self.rows = np.stack([np.arange(rows[g.name].start, rows[g.name].stop) for g in groups])   # (B, m)
        self.observed = np.stack([g.values for g in groups])
        self.diagonal = np.stack([diagonal_factor(g.name) for g in groups])
        self._entries = None       # (keep, rows, columns, diagonal) of the design entries, from the first call

    def _misclosure(self, predicted):
        return self.model.residual(self.observed, predicted) / self.diagonal

    def misclosure(self, values):
        """ẽ (B, m) at the value vector ``values`` (no Jacobian)."""
        return self._misclosure(self.model.predict_stack(*(values[i] for i in self.index)))

    def linearize(self, values):
        """(ẽ (B, m), (rows, columns, Ã entries)): the whitened misclosures and design entries, fixed blocks left out."""
        predicted, jacobians = self.model.evaluate_stack(*(values[i] for i in self.index))
        if self._entries is None:                   # the model's structure: made once
            self._entries = self._layout(jacobians)
        keep, rows, columns, diagonal = self._entries
        data = np.concatenate([np.reshape(jac, (len(self.names), -1)) for _, jac in jacobians], axis=1)
        return self._misclosure(predicted), (rows, columns, data.ravel()[keep] / diagonal)

    def _layout(self, jacobians):
        """Where the entries of :meth:`linearize`'s raveled Jacobians go, in the order they are raveled."""
        local_rows, cols = [], []
        size = self.rows.shape[1]
        for columns, (rows, jac) in zip(self.columns, jacobians):
            k = columns.shape[1]
            rows = np.arange(size) if rows is None else np.asarray(rows, dtype=np.intp)
            local_rows.append(np.repeat(rows, k))
            cols.append(np.tile(columns, (1, rows.size)))
        local_rows, cols = np.concatenate(local_rows), np.concatenate(cols, axis=1).ravel()
        keep = np.flatnonzero(cols >= 0)
        return (keep, self.rows[:, local_rows].ravel()[keep], cols[keep],
                self.diagonal[:, local_rows].ravel()[keep])
