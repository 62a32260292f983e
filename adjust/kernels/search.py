"""The order in which a start search walks the landmark subsets of a photo.

One rule for the single path (:func:`adjust.location.initial.initial_station`) and the compiled
stack (:func:`adjust.kernels.compiled.initial_values`), so that both try the same candidates in the
same order.
"""

from __future__ import annotations

from functools import lru_cache
from itertools import combinations
from math import comb

import numpy as np

__all__ = ["subsets", "MAX_SUBSETS"]

#: Largest number of landmark subsets tried per photo (all of them below that).
MAX_SUBSETS = 300


@lru_cache(maxsize=256)
def subsets(n, k, limit=MAX_SUBSETS, seed=0):
    """All k-subsets of range(n) if there are at most ``limit``, else a seeded sample (a tuple of sorted
    tuples, made once per arguments: the sample costs a millisecond)."""
    if comb(n, k) <= limit:
        return tuple(combinations(range(n), k))
    rng = np.random.default_rng(seed)
    chosen = {tuple(range(k))}
    while len(chosen) < limit:
        chosen.add(tuple(int(i) for i in sorted(rng.choice(n, size=k, replace=False))))
    return tuple(sorted(chosen))
