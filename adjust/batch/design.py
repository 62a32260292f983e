"""Pre-analysis: which K of n candidate landmarks locate the station best.

For a photo with n candidate landmarks, every K-subset is ranked by the
station's a-priori covariance predicted at an approximate station — no solve,
only the design matrix there (the covariance of a Gauss-Markov adjustment does
not depend on the observations, only on the geometry and the stated σ).  With
the camera unknowns of the photo (κ, and c, u0 if projective) estimated and the
landmarks stochastic, the landmarks are eliminated exactly as in
:mod:`adjust.kernels.gauss_newton` (A the rows of the subset S, g_i = ∂u_i/∂ℓ_i)::

    C_S = Σ_u[S, S] + diag(g_iᵀ Σ_i g_i),    N_S = A_Sᵀ C_S⁻¹ A_S,    Σ_XX = (N_S⁻¹)[station],

for all subsets at once (batched Cholesky).  Objectives (:data:`OBJECTIVES`):
``trace`` (tr Σ_XX, m²), ``max-axis`` (the largest standard semi-axis √λ_max,
m), ``area`` (π √det Σ_XX, the standard ellipse's area, m²).  A subset whose
equilibrated normal matrix has a condition number above
:data:`adjust.engine.linalg.CONDITION_LIMIT` does not determine the station: its
objective is ∞.

Next to the best subsets, the article's rule of thumb (seed 000, §4–5 and
example 2): the error is smallest when the landmarks form two alignments with
the station (A, B, X on one line and C, D, X — or C, D, E, X — on another).
:meth:`SubsetRanking.alignments` measures how close a subset comes: its
bearings from the station split into two groups of at least two, the split
that makes the wider group narrowest, with each group's angular spread (0 for
a perfect alignment) and the angle between the two groups.
"""

from __future__ import annotations

from collections.abc import Callable, Iterable, Iterator, Sequence
from functools import partial
from itertools import combinations
from math import comb
from typing import TYPE_CHECKING, Any, Literal

import numpy as np

import adjust.about as about
from adjust.errors import ProblemError
from adjust.location.initial import initial_camera

if TYPE_CHECKING:
    from numpy.typing import ArrayLike, NDArray

    from adjust.problem.file import Problem

    #: ``map``, or a mapper that sends the chunks to a cluster (:func:`adjust.batch.distributed.cluster_map`)
    Mapper = Callable[[Callable[[Any], Any], Iterable[Any]], Iterator[Any]]
from adjust.engine.linalg import spd_inverse, well_conditioned
from adjust.kernels.gauss_newton import reduced_solution
from adjust.models.photo1d import core_design, jacobian_terms

__all__ = ["rank_subsets", "SubsetRanking", "alignment_widths", "OBJECTIVES", "MAX_SUBSETS"]

#: name: (function of the station covariances (M, 2, 2), unit)
OBJECTIVES = {
    "trace": (lambda cov: cov[:, 0, 0] + cov[:, 1, 1], "m²"),
    "max-axis": (lambda cov: np.sqrt(np.linalg.eigvalsh(cov)[:, 1]), "m"),
    "area": (lambda cov: np.pi * np.sqrt(cov[:, 0, 0] * cov[:, 1, 1] - cov[:, 0, 1] ** 2), "m²"),
}
#: Largest number of subsets ranked (memory ~ 0.5 kB each while ranking).
MAX_SUBSETS = 5_000_000
_CHUNK = 50_000
#: Two groups of bearings count as alignments through the station when each spans at most this [°].
RULE_TOLERANCE_DEG = 2.0


def _all_subsets(n, k):
    """All k-subsets of range(n) as an (M, k) int array, in lexicographic order."""
    return np.fromiter((i for s in combinations(range(n), k) for i in s), dtype=np.intp,
                       count=comb(n, k) * k).reshape(-1, k)


def rank_subsets(problem: Problem, choose: int, objective: Literal["trace", "max-axis", "area"] = "trace",
                 station: ArrayLike | None = None, mapper: Mapper | None = None) -> SubsetRanking:
    """Rank all ``choose``-subsets of the photo's landmarks by the predicted station covariance.

    Parameters
    ----------
    problem : Problem
        One photo (projective or calibrated) whose landmarks are the candidates; their image coordinates
        serve only to find the approximate station and camera when ``station`` is not given.
    choose : int
        K, the size of the subsets (≥ 5 for a projective photo, ≥ 3 for a calibrated one).
    objective : str
        A key of :data:`OBJECTIVES`.
    station : array_like (2,), optional
        The approximate station; default the station's ``xy0``, else the adjustment of all candidates.
    mapper : callable, optional
        ``mapper(function, chunks)`` → the results in order, for the chunks of subsets; by default in this
        process.  :func:`adjust.batch.distributed.cluster_map` sends them to a Dask cluster.

    Returns
    -------
    SubsetRanking

    Raises
    ------
    ProblemError
        A problem or a K this cannot rank.
    SolveError
        No approximate station (the adjustment of all candidates fails).

    Examples
    --------
    From the root of a clone of the repository (its ``examples/`` folder is not installed):

    >>> import adjust
    >>> ranking = adjust.rank_subsets(adjust.load("examples/design_candidates.toml"), 5)
    >>> ranking.ids(0), ranking.unit
    (['T02', 'T07', 'T10', 'T19', 'T24'], 'm²')
    """
    if objective not in OBJECTIVES:
        raise ProblemError(f"unknown objective {objective!r}; choose one of {', '.join(OBJECTIVES)}")
    if len(problem.photos) != 1 or problem.photos[0].camera not in ("projective", "calibrated"):
        raise ProblemError(f"{problem.source}: the design takes one projective or calibrated photo "
                           f"(its landmarks are the candidates)")
    photo = problem.photos[0]
    n = len(photo.landmarks)
    smallest = 5 if photo.camera == "projective" else 3
    if not smallest <= choose <= n:
        raise ProblemError(f"choose={choose}: a {photo.camera} photo needs at least {smallest} landmarks, "
                           f"and there are {n} candidates")
    if comb(n, choose) > MAX_SUBSETS:
        raise ProblemError(f"choose={choose} of {n}: {comb(n, choose):,} subsets, more than the "
                           f"{MAX_SUBSETS:,} ranked at once")
    points = np.array([problem.landmarks[k].xy for k in photo.landmarks])
    given = problem.stations[photo.station].xy0
    if station is not None:
        xy = np.asarray(station, dtype=float)
        camera = initial_camera(photo, points, xy)
    elif given is not None:
        xy = given
        camera = initial_camera(photo, points, xy)
    else:
        from adjust.location.solver import solve
        solution = solve(problem)
        xy = solution.stations[photo.station].xy
        fitted = solution.cameras[photo.id]
        camera = (fitted.kappa, fitted.principal_distance, fitted.principal_point)
    covariance = np.array([np.zeros((2, 2)) if problem.landmarks[k].fixed else problem.landmarks[k].covariance
                           for k in photo.landmarks])
    design, spread = _rows(points, xy, camera, covariance, photo.camera == "projective")
    subsets = _all_subsets(n, choose)
    chunks = [subsets[start:start + _CHUNK] for start in range(0, len(subsets), _CHUNK)]
    covariances = (mapper or map)(partial(_station_covariance, design, spread, photo.covariance), chunks)
    station_covariance = np.concatenate(list(covariances))
    with np.errstate(invalid="ignore"):
        values = OBJECTIVES[objective][0](station_covariance)
    values = np.where(np.isfinite(values), values, np.inf)
    order = np.argsort(values, kind="stable")
    return SubsetRanking(photo.landmarks, np.asarray(xy, dtype=float), camera, points, objective,
                         subsets[order], values[order], station_covariance[order], source=problem.source,
                         source_sha256=problem.source_sha256,
                         made_by=about.made_by({"backend": "linearised at the station (no iteration)",
                                                "linear_solver": "2 × 2 reduced (one per subset)"}))


def _bearings(points, station, kappa):
    """φ_i = θ_i − κ in (−π, π]: the bearings from the station, from the optical axis."""
    d = points - station
    return np.angle(np.exp(1j * (np.arctan2(d[:, 1], d[:, 0]) - kappa)))


def alignment_widths(phi, subsets):
    """(M,) the wider group's spread [rad] of the best split of each subset into two alignments (≥ 2 each)."""
    sorted_phi = np.sort(phi[subsets], axis=1)
    k = subsets.shape[1]
    if k < 4:
        return np.full(len(subsets), np.nan)
    widths = [np.maximum(sorted_phi[:, j - 1] - sorted_phi[:, 0], sorted_phi[:, -1] - sorted_phi[:, j])
              for j in range(2, k - 1)]
    return np.min(widths, axis=0)


def _rows(points, station, camera, landmark_covariance, projective):
    """Design rows A (n, k) of the core unknowns and g_iᵀ Σ_i g_i (n,) at the approximate station."""
    kappa, c, _ = camera
    tangent, c_secant2, g = jacobian_terms(station, kappa, c, points)       # the photo model's Jacobian
    return core_design(tangent, c_secant2, g, projective), np.einsum("ni,nij,nj->n", g, landmark_covariance, g)


def _station_covariance(design, spread, u_covariance, subsets):
    """Σ_XX (M, 2, 2) of each subset (∞ where the equilibrated N has a condition above the limit)."""
    k = subsets.shape[1]
    c_matrix = u_covariance[subsets[:, :, None], subsets[:, None, :]]
    diagonal = np.arange(k)
    c_matrix[:, diagonal, diagonal] += spread[subsets]
    rows = design[subsets]                                                   # (M, K, k)
    with np.errstate(all="ignore"):
        inverse, _, condition = reduced_solution(rows, spd_inverse(c_matrix) @ rows, np.zeros(rows.shape[:2]))
        covariance = inverse[:, :2, :2].copy()
    determined = well_conditioned(1.0 / condition)
    covariance[~determined] = np.inf
    return covariance


class SubsetRanking:
    """All K-subsets of the candidates, best first, with their predicted station covariance.

    Attributes
    ----------
    landmarks : tuple of str
        The candidates' ids (the photo's order).
    station : ndarray (2,)
        The approximate station the design matrix was evaluated at.
    camera : tuple
        (κ [rad], c, u0) there.
    objective : str
    subsets : ndarray (M, K) of int
        Indices into ``landmarks``, best first.
    values : ndarray (M,)
        The objective of each (∞: the station is not determined).
    covariances : ndarray (M, 2, 2)
        Σ_XX, a priori [m²].
    source, source_sha256, made_by
        The input's path and SHA-256, and :func:`adjust.about.made_by` of the ranking.

    Examples
    --------
    From the root of a clone of the repository (its ``examples/`` folder is not installed):

    >>> import adjust
    >>> ranking = adjust.rank_subsets(adjust.load("examples/design_candidates.toml"), 5, "area")
    >>> len(ranking.values), ranking.objective
    (142506, 'area')
    >>> ranking.to_dict(top=1)["subsets"][0]["landmarks"] == ranking.ids(0)
    True
    """

    def __init__(self, landmarks: Sequence[str], station: NDArray[np.float64], camera: tuple[float, float, float],
                 points: NDArray[np.float64], objective: str, subsets: NDArray[np.intp], values: NDArray[np.float64],
                 covariances: NDArray[np.float64], *, source: str | None = None, source_sha256: str = "",
                 made_by: dict[str, Any] | None = None) -> None:
        self.landmarks, self.station, self.camera, self.points = tuple(landmarks), station, camera, points
        self.objective, self.subsets, self.values, self.covariances = objective, subsets, values, covariances
        #: the input (its path as given, the SHA-256 of its bytes) and the program that ranked it
        self.source, self.source_sha256, self.made_by = source, source_sha256, made_by

    @property
    def unit(self) -> str:
        return OBJECTIVES[self.objective][1]

    def ids(self, rank: int) -> list[str]:
        """Landmark ids of the subset at ``rank`` (0 = best)."""
        return [self.landmarks[i] for i in self.subsets[rank]]

    def alignments(self, rank: int) -> dict[str, Any] | None:
        """How close the subset at ``rank`` comes to the article's two alignments through the station.

        The bearings φ_i = θ_i − κ from the station are sorted and split into two
        runs of at least two landmarks; the split with the narrowest wider run is
        kept.  Returns None for fewer than four landmarks, else ``{"groups": [[ids…], [ids…]],
        "spread_deg": [s1, s2], "separation_deg": angle between the groups' mean bearings}``.
        """
        members = self.subsets[rank]
        if len(members) < 4:
            return None
        phi = _bearings(self.points[members], self.station, self.camera[0])
        order = np.argsort(phi)
        phi = phi[order]
        splits = range(2, len(phi) - 1)
        widths = [max(phi[j - 1] - phi[0], phi[-1] - phi[j]) for j in splits]
        j = list(splits)[int(np.argmin(widths))]
        groups = [order[:j], order[j:]]
        return {"groups": [[self.landmarks[members[i]] for i in g] for g in groups],
                "spread_deg": [float(np.degrees(phi[j - 1] - phi[0])), float(np.degrees(phi[-1] - phi[j]))],
                "separation_deg": float(np.degrees(np.mean(phi[j:]) - np.mean(phi[:j])))}

    def rule_of_thumb(self, tolerance_deg: float = RULE_TOLERANCE_DEG) -> dict[str, Any] | None:
        """The best subset forming two alignments through the station within ``tolerance_deg``, or None.

        ``{"tolerance_deg", "rank", "landmarks", "objective", "alignments"}``: how the article's rule fares
        against the ranking.
        """
        if self.subsets.shape[1] < 4:
            return None
        widths = alignment_widths(_bearings(self.points, self.station, self.camera[0]), self.subsets)
        within = np.flatnonzero((widths <= np.radians(tolerance_deg)) & np.isfinite(self.values))
        if not within.size:
            return {"tolerance_deg": tolerance_deg, "rank": None, "landmarks": None, "objective": None,
                    "alignments": None}
        rank = int(within[0])      # the subsets are sorted best first
        return {"tolerance_deg": tolerance_deg, "rank": rank + 1, "landmarks": self.ids(rank),
                "objective": float(self.values[rank]), "alignments": self.alignments(rank)}

    def summary(self, top: int = 10) -> str:
        """The best ``top`` subsets as text, with the alignments and the rule of thumb."""
        lines = [f"{len(self.values):,} subsets of {self.subsets.shape[1]} of {len(self.landmarks)} candidates, "
                 f"ranked by {self.objective} of the station's a-priori covariance [{self.unit}] at "
                 f"({self.station[0]:.1f}, {self.station[1]:.1f}); "
                 f"{int(np.sum(~np.isfinite(self.values)))} leave the station undetermined",
                 f"{'rank':>4}  {self.objective:>10}  {'landmarks':<{4 * self.subsets.shape[1]}}  alignments "
                 f"(spread of each group, angle between them)"]
        for rank in range(min(top, len(self.values))):
            lines.append(self._line(rank + 1, rank))
        rule = self.rule_of_thumb()
        if rule is not None:
            lines.append(f"rule of thumb (two alignments through the station within {rule['tolerance_deg']:g}°):")
            lines.append("  no subset comes that close" if rule["rank"] is None
                         else self._line(rule["rank"], rule["rank"] - 1))
        if self.made_by is not None:
            lines.append(f"made by {about.made_by_text(self.made_by, self.source_sha256)}")
        return "\n".join(lines) + "\n"

    def _line(self, label, rank):
        value = self.values[rank]
        text = f"{label:>4}  {value:10.4g}  {' '.join(self.ids(rank)):<{4 * self.subsets.shape[1]}}"
        a = self.alignments(rank)
        if a is not None:
            text += (f"  {'+'.join(a['groups'][0])} | {'+'.join(a['groups'][1])}: {a['spread_deg'][0]:.1f}°, "
                     f"{a['spread_deg'][1]:.1f}°; {a['separation_deg']:.1f}°")
        return text

    def to_dict(self, top: int | None = None) -> dict[str, Any]:
        """``{"subsets": [{"landmarks": [ids…], "objective": value, …}, …]}``, best first (``top`` of them)."""
        count = len(self.values) if top is None else min(top, len(self.values))
        rows = []
        for rank in range(count):
            value = self.values[rank]
            cov = self.covariances[rank]
            finite = bool(np.isfinite(value))
            rows.append({"landmarks": self.ids(rank), "objective": float(value) if finite else None,
                         "cov": cov.tolist() if finite else None,
                         "alignments": self.alignments(rank) if finite else None})
        return {"source": self.source, "source_sha256": self.source_sha256 or None, "made_by": self.made_by,
                "objective": self.objective, "unit": self.unit, "choose": int(self.subsets.shape[1]),
                "candidates": list(self.landmarks), "station": self.station.tolist(),
                "evaluated": int(len(self.values)), "undetermined": int(np.sum(~np.isfinite(self.values))),
                "rule_of_thumb": self.rule_of_thumb(), "subsets": rows}
