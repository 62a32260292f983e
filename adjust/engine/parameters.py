"""Parameter blocks: named groups of unknowns and their stochastic status.

A block is the unit the engine works with, like a Ceres parameter block or a
GTSAM key: a station position (x, y), a photo's orientation (κ), a photo's
interior orientation (c, u0), a landmark's map coordinates (x, y).  Each block is

``free``
    unknown, estimated from the observations only;
``fixed``
    known exactly, held at its value (a datum or a calibrated constant);
``stochastic``
    known a priori with a covariance ``prior_covariance`` — a weighted
    pseudo-observation ``x_prior = x + e``, ``e ~ N(0, Σ_prior)``.  This is how
    measured map coordinates enter the adjustment.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from adjust.errors import ProblemError

__all__ = ["ParameterBlock", "JointPrior", "FREE", "FIXED", "STOCHASTIC"]

FREE, FIXED, STOCHASTIC = "free", "fixed", "stochastic"
_STATUSES = (FREE, FIXED, STOCHASTIC)


@dataclass(frozen=True)
class ParameterBlock:
    """A named block of parameters.

    Parameters
    ----------
    name : str
        Unique key, by convention ``"<kind>:<id>"`` (``"station:X"``).
    value : array_like, shape (k,)
        Initial value (free), the value (fixed), or the a-priori value
        (stochastic).  For a stochastic block the prior is also the start.
    labels : tuple of str
        Names of the k components, e.g. ``("x", "y")``.
    status : {"free", "fixed", "stochastic"}
    prior_covariance : array_like, shape (k, k), optional
        A-priori covariance Σ of a stochastic block, in the block's units².

    Examples
    --------
    >>> import numpy as np
    >>> from adjust import ParameterBlock
    >>> station = ParameterBlock("station", np.array([100.0, 200.0]), ("x", "y"))
    >>> station.size, station.estimated
    (2, True)
    >>> landmark = ParameterBlock("landmark:A", np.array([5.0, 7.0]), ("x", "y"), "stochastic", np.eye(2) * 4.0)
    >>> landmark.status, float(landmark.prior_covariance[0, 0])
    ('stochastic', 4.0)
    """

    name: str
    value: np.ndarray
    labels: tuple
    status: str = FREE
    prior_covariance: np.ndarray | None = None
    start: np.ndarray | None = field(default=None)

    def __post_init__(self):
        value = np.array(self.value, dtype=float).reshape(-1)
        object.__setattr__(self, "value", value)
        object.__setattr__(self, "labels", tuple(self.labels))
        if len(self.labels) != value.size:
            raise ProblemError(f"block {self.name}: {len(self.labels)} labels for {value.size} values")
        if self.status not in _STATUSES:
            raise ProblemError(f"block {self.name}: status must be one of {_STATUSES}")
        if self.status == STOCHASTIC:
            if self.prior_covariance is None:
                raise ProblemError(f"block {self.name}: a stochastic block needs prior_covariance")
            cov = np.array(self.prior_covariance, dtype=float).reshape(value.size, value.size)
            object.__setattr__(self, "prior_covariance", cov)
        start = value if self.start is None else np.array(self.start, dtype=float).reshape(-1)
        object.__setattr__(self, "start", start)

    @property
    def size(self) -> int:
        """Number of components k."""
        return self.value.size

    @property
    def estimated(self) -> bool:
        """True for free and stochastic blocks (they get columns in the design matrix)."""
        return self.status != FIXED


@dataclass(frozen=True)
class JointPrior:
    """The a-priori covariance of several stochastic blocks together, cross-covariances included.

    Landmarks from one earlier adjustment are correlated with each other: their
    pseudo-observations ``x_prior = x + e`` form one group with
    ``e ~ N(0, Σ)``, Σ (k × k, k the blocks' total size) in the order of
    ``blocks``; it replaces the blocks' own ``prior_covariance``.

    Parameters
    ----------
    name : str
        Key of the prior; its pseudo-observation group is ``"prior:<name>"``.
    blocks : tuple of str
        Names of the stochastic blocks it covers.
    covariance : array_like (k, k)
    """

    name: str
    blocks: tuple
    covariance: np.ndarray

    def __post_init__(self):
        object.__setattr__(self, "blocks", tuple(self.blocks))
        object.__setattr__(self, "covariance", np.array(self.covariance, dtype=float))
