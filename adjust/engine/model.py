"""The model contract and observation groups.

A *model* is a small object that, given the values of the parameter blocks it
touches, predicts its observations and their Jacobian — the whole contract, as
in ``scipy.optimize.least_squares`` (residuals + Jacobian) or a Ceres residual
block.  The engine knows nothing else about it.

An :class:`ObservationGroup` binds a model to the names of its parameter blocks,
to the observed values ``l`` and to their covariance ``Σ_ll`` (a full, possibly
correlated block).
"""

from __future__ import annotations

from collections.abc import Hashable, Sequence
from dataclasses import dataclass
from typing import TYPE_CHECKING, TypeAlias

import numpy as np

from adjust.errors import ProblemError
from adjust.engine.covariance import as_covariance, variances

if TYPE_CHECKING:
    from numpy.typing import ArrayLike, NDArray

    Array: TypeAlias = NDArray[np.float64]
    #: per block, the rows its derivative may touch (None: all) and ∂f/∂x_b on them
    RowJacobians: TypeAlias = list[tuple[NDArray[np.intp] | None, Array]]

__all__ = ["Model", "ObservationGroup", "dense_jacobian", "Identity", "Selection", "JoinedModel", "join_groups", "numerical_jacobian"]


class Model:
    """Base class of functional models ``l + v = f(x)``.

    Subclasses implement :meth:`predict` and :meth:`jacobian`, or :meth:`evaluate`
    returning both (then the other two follow from it); all take the values of
    the blocks the model touches, in the order of the group's ``blocks``, each a
    1-D array.  Vectorised over the model's observations.

    Examples
    --------
    A distance from a point (x, y) to the origin, with its Jacobian:

    >>> import numpy as np
    >>> from adjust import Model, numerical_jacobian
    >>> class Range(Model):
    ...     def predict(self, point):
    ...         return np.array([np.hypot(*point)])
    ...     def jacobian(self, point):
    ...         return [np.array([point / np.hypot(*point)])]
    >>> Range().predict(np.array([3.0, 4.0]))
    array([5.])
    >>> np.allclose(Range().jacobian(np.array([3.0, 4.0]))[0], numerical_jacobian(Range(), [[3.0, 4.0]])[0])
    True
    """

    #: short description used in reports
    kind = "model"

    def predict(self, *blocks: Array) -> Array:
        """Predicted observations f(x), shape (m,)."""
        if type(self).evaluate is Model.evaluate:
            raise NotImplementedError(f"{type(self).__name__}: implement predict and jacobian, or evaluate")
        return self.evaluate(*blocks)[0]

    def jacobian(self, *blocks: Array) -> list[Array]:
        """List of ∂f/∂x_b, one array of shape (m, k_b) per block."""
        if type(self).evaluate is Model.evaluate:
            raise NotImplementedError(f"{type(self).__name__}: implement predict and jacobian, or evaluate")
        return self.evaluate(*blocks)[1]

    def evaluate(self, *blocks: Array) -> tuple[Array, list[Array]]:
        """Prediction and Jacobian together; implement this instead of both to share work."""
        return self.predict(*blocks), self.jacobian(*blocks)

    def evaluate_rows(self, *blocks: Array) -> tuple[Array, RowJacobians]:
        """Prediction and, per block, ``(rows, jacobian)``: the observations whose derivative with respect
        to the block may be non-zero (None: all of them) and ∂f/∂x_b on those rows, (len(rows), k_b).

        The default takes every row of :meth:`evaluate`.  A model whose blocks each touch few of its
        observations (a landmark, its one image coordinate) overrides this, so that m observations of m
        such blocks cost O(m), not the m × m zeros of :meth:`evaluate` (see :func:`dense_jacobian`).
        """
        predicted, jacobians = self.evaluate(*blocks)
        return predicted, [(None, jacobian) for jacobian in jacobians]

    def stack_key(self) -> Hashable | None:
        """What makes models evaluable together by :meth:`evaluate_stack`: models of one class with equal
        keys compute the same function of the same block sizes.  None (the default): not stacked."""
        return None

    def evaluate_stack(self, *blocks: Array) -> tuple[Array, RowJacobians]:
        """:meth:`evaluate_rows` of B groups at once, each block a stack (B, k_b) of the groups' values.

        Returns the predictions (B, m) and, per block, ``(rows, jacobians)`` with jacobians
        (B, len(rows), k_b) (rows as :meth:`evaluate_rows` gives them, the same for every group of a
        key).  The default loops over the groups; a model with a :meth:`stack_key` overrides it with one
        vectorised call, and its :meth:`residual` then takes (B, m) stacks too.
        """
        results = [self.evaluate_rows(*(block[i] for block in blocks)) for i in range(len(blocks[0]))]
        predicted = np.stack([p for p, _ in results])
        return predicted, [(rows, np.stack([r[1][b][1] for r in results]))
                           for b, (rows, _) in enumerate(results[0][1])]

    def predict_stack(self, *blocks: Array) -> Array:
        """:meth:`predict` of B groups at once (see :meth:`evaluate_stack`): predictions (B, m)."""
        return self.evaluate_stack(*blocks)[0]

    def residual(self, observed: Array, predicted: Array) -> Array:
        """Misclosure l − f(x).  Override for observations on a circle (angles)."""
        return observed - predicted

    def check(self, *blocks: Array) -> list[tuple[int | None, str]]:
        """Why these block values describe no physical state, though the equations hold for them.

        A list of ``(observation index or None, reason)``, empty when the values are valid (the
        default).  Not called during the iteration: the engine asks it to explain an iteration that
        does not converge, or a solution reached (e.g. a camera that has turned its back on a landmark).
        """
        return []


def dense_jacobian(rows, jacobian, size):
    """∂f/∂x_b on all ``size`` observations from :meth:`Model.evaluate_rows`' ``(rows, jacobian)``."""
    if rows is None:
        return jacobian
    full = np.zeros((size, jacobian.shape[1]))
    full[rows] = jacobian
    return full


def numerical_jacobian(model: Model, blocks: Sequence[ArrayLike], step: float = 1e-6) -> list[Array]:
    """Central finite-difference Jacobian of ``model.predict`` (for tests and checks).

    The step for a component of value ``x`` is ``step·max(1, |x|)``; the
    truncation error is O(step²·f''').

    Examples
    --------
    >>> import numpy as np
    >>> from adjust import Identity, numerical_jacobian
    >>> numerical_jacobian(Identity(2), [np.array([1.0, 2.0])])[0]
    array([[1., 0.],
           [0., 1.]])
    """
    blocks = [np.array(b, dtype=float) for b in blocks]
    jacobians = []
    for i, block in enumerate(blocks):
        columns = []
        for j in range(block.size):
            h = step * max(1.0, abs(block[j]))
            plus = [b.copy() for b in blocks]
            minus = [b.copy() for b in blocks]
            plus[i][j] += h
            minus[i][j] -= h
            columns.append((model.predict(*plus) - model.predict(*minus)) / (2 * h))
        jacobians.append(np.column_stack(columns) if columns else np.zeros((0, 0)))
    return jacobians


@dataclass(frozen=True)
class ObservationGroup:
    """Observations of one model with their (full) covariance.

    Parameters
    ----------
    name : str
        Key of the group, e.g. ``"photo:P1"``.
    model : Model
    blocks : tuple of str
        Names of the parameter blocks the model touches, in its argument order.
    values : array_like, shape (m,)
        Observed values l.
    covariance : array_like, shape (m, m) or (m,)
        A-priori covariance Σ_ll of the group (units²), symmetric positive
        definite; or, for uncorrelated observations, its diagonal σ_i² (see
        :mod:`adjust.engine.covariance`).
    labels : tuple of str
        One label per observation, for reports.

    Examples
    --------
    >>> import numpy as np
    >>> from adjust import Identity, ObservationGroup
    >>> sigma = np.array([0.03, 0.04])                     # a vector: the variances of uncorrelated observations
    >>> group = ObservationGroup("gnss", Identity(2), ("station",), np.array([10.0, 20.0]), sigma ** 2,
    ...                          ("gnss.x", "gnss.y"))
    >>> group.size, group.variances
    (2, array([0.0009, 0.0016]))
    """

    name: str
    model: Model
    blocks: tuple
    values: np.ndarray
    covariance: np.ndarray
    labels: tuple

    def __post_init__(self):
        values = np.array(self.values, dtype=float).reshape(-1)
        cov = as_covariance(self.covariance, values.size)       # a read-only array (a photo's Σ_u) is shared
        object.__setattr__(self, "values", values)
        object.__setattr__(self, "covariance", cov)
        object.__setattr__(self, "blocks", tuple(self.blocks))
        object.__setattr__(self, "labels", tuple(self.labels))
        if len(self.labels) != values.size:
            raise ProblemError(f"group {self.name}: {len(self.labels)} labels for {values.size} values")

    @property
    def size(self) -> int:
        """Number of observations m."""
        return self.values.size

    @property
    def variances(self) -> Array:
        """σ_i², the diagonal of Σ_ll."""
        return variances(self.covariance)


class Identity(Model):
    """f(x) = x for one or several blocks: direct observations of parameters.

    With one block this is the pseudo-observation of a stochastic block; with
    several it carries a *joint* prior (landmarks from one earlier survey,
    correlated with each other).

    Examples
    --------
    >>> import numpy as np
    >>> from adjust import Identity
    >>> model = Identity([2, 1])
    >>> model.predict(np.array([1.0, 2.0]), np.array([3.0]))
    array([1., 2., 3.])
    >>> [j.shape for j in model.jacobian(np.array([1.0, 2.0]), np.array([3.0]))]
    [(3, 2), (3, 1)]
    """

    kind = "parameter"

    def __init__(self, sizes: int | Sequence[int]) -> None:
        self.sizes = [int(k) for k in np.atleast_1d(sizes)]
        eye = np.eye(sum(self.sizes))
        bounds = np.cumsum([0] + self.sizes)
        self._jacobians = [eye[:, a:b] for a, b in zip(bounds[:-1], bounds[1:])]

    def predict(self, *blocks: Array) -> Array:
        return np.concatenate(blocks)

    def jacobian(self, *blocks: Array) -> list[Array]:
        return self._jacobians


class Selection(Model):
    """Some of another model's observations (e.g. x₂ of a photo without its y₂)."""

    def __init__(self, model, rows):
        self.model, self.rows = model, list(rows)
        self.kind = getattr(model, "kind", "model")

    def evaluate(self, *blocks):
        predicted, jacobians = self.model.evaluate(*blocks)
        return predicted[self.rows], [j[self.rows] for j in jacobians]


class JoinedModel(Model):
    """Several models evaluated as one, so that their observations can share one covariance.

    ``parts`` is a list of ``(model, indices, size)``: ``indices`` are the
    positions, in the joined model's blocks, of the blocks that part's model
    takes, and ``size`` the number of its observations.
    """

    kind = "joined"

    def __init__(self, parts, n_blocks):
        self.parts = list(parts)
        self.n_blocks = n_blocks
        self._bounds = np.cumsum([0] + [size for _, _, size in self.parts])

    def evaluate(self, *blocks):
        predictions, rows = [], []
        for model, indices, _ in self.parts:
            predicted, jacobians = model.evaluate(*(blocks[i] for i in indices))
            predictions.append(predicted)
            row = [np.zeros((predicted.size, blocks[i].size)) for i in range(self.n_blocks)]
            for i, jac in zip(indices, jacobians):
                row[i] = row[i] + jac
            rows.append(row)
        return (np.concatenate(predictions),
                [np.vstack([row[i] for row in rows]) for i in range(self.n_blocks)])

    def residual(self, observed, predicted):
        return np.concatenate([model.residual(observed[a:b], predicted[a:b])
                               for (model, _, _), a, b in zip(self.parts, self._bounds[:-1], self._bounds[1:])])


def join_groups(name: str, groups: Sequence[ObservationGroup], covariance: ArrayLike) -> ObservationGroup:
    """One group from several, with a full covariance across all their observations.

    The engine whitens each group with the Cholesky factor of its own
    covariance; observations of different groups that are correlated (two
    photos with a common scan rotation, say) are joined into one group whose
    covariance holds the cross-covariances — up to one group and a dense
    Σ_ll for the whole problem.

    Parameters
    ----------
    name : str
    groups : sequence of ObservationGroup
    covariance : array_like (m, m)
        Covariance of the concatenated observations, in the order of
        ``groups``; its diagonal blocks replace the groups' own.

    Examples
    --------
    Two GNSS fixes of one point whose errors correlate (ρ = 0.5 between the two x and the two y):

    >>> import numpy as np
    >>> from adjust import Identity, ObservationGroup, join_groups
    >>> a, b = (ObservationGroup(n, Identity(2), ("p",), np.array(v), np.array([1.0, 1.0]), (f"{n}.x", f"{n}.y"))
    ...         for n, v in (("a", [0.0, 0.0]), ("b", [1.0, 1.0])))
    >>> covariance = np.eye(4) + 0.5 * (np.eye(4, k=2) + np.eye(4, k=-2))
    >>> joined = join_groups("fixes", [a, b], covariance)
    >>> joined.size, joined.blocks, joined.labels
    (4, ('p',), ('a/a.x', 'a/a.y', 'b/b.x', 'b/b.y'))
    """
    blocks = []
    for group in groups:
        blocks += [b for b in group.blocks if b not in blocks]
    parts = [(g.model, [blocks.index(b) for b in g.blocks], g.size) for g in groups]
    return ObservationGroup(name, JoinedModel(parts, len(blocks)), tuple(blocks),
                            np.concatenate([g.values for g in groups]), np.asarray(covariance, dtype=float),
                            tuple(f"{g.name}/{label}" for g in groups for label in g.labels))
