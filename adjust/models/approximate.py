"""Approximate coordinates of new survey points from the observations: the closed forms of the survey models.

The classic constructions, repeated while they find new points (as GNU Gama's ``acord`` does; Ghilani
2010, ch. 11 and 15): a set of directions whose station and one target are known gets its orientation
(the circular mean of t − r over the known targets), so its other directions become rays — and so does a
new point's own set once a ray reaches the point from one of its targets (the back-sight); then a new
point is

1. a **polar point**: a ray and a distance from the same known station;
2. a **forward intersection** of two rays from different known stations;
3. a **resection**: the station of a set of directions to three or more known points
   (:func:`adjust.models.resection.three_ray_resection`, the triple that best fits the others);
4. an **arc intersection** of two distances from known points, the ambiguity resolved by a third
   observation (a distance, a ray, or the sense of a direction set at the point).

Heights follow levelled height differences from the known heights (:func:`approximate_heights`); lines in
space give both horizontal distances and height differences for these (:func:`lines_in_space`).

Points these constructions cannot reach from the known ones (a chain of triangles hanging from a base of
new points) are built in a local frame from two of them and moved onto the known points it reaches by a
similarity transformation.

Angles (clockwise from A to B at S) join a station's directions into sets (``{A: 0, B: α}``);
azimuths are rays. Directions and bearings are clockwise from north (+y), in radians, as in
:mod:`adjust.models.survey`. A traverse is found point by point (polar points from oriented sets).
"""

from __future__ import annotations

from itertools import combinations

import numpy as np

from adjust.models.resection import three_ray_resection
from adjust.models.survey import bearing, wrap

__all__ = ["approximate_points", "approximate_heights", "lines_in_space", "MIN_INTERSECTION", "MAX_RESECTION_TRIPLES",
           "MAX_LOCAL_FRAMES"]

#: rays meeting at less than this angle [rad] (5 gon) do not make an intersection
MIN_INTERSECTION = np.pi / 40
#: the resection tries at most this many triples of known targets
MAX_RESECTION_TRIPLES = 20
#: at most this many pairs of points are tried as the base of a local frame
MAX_LOCAL_FRAMES = 10


def _bearing(a, b):
    """The bearing of A → B (:func:`adjust.models.survey.bearing`, one line)."""
    return float(bearing(np.asarray(b, dtype=float) - np.asarray(a, dtype=float))[0][0])


def _unit(angle):
    return np.array([np.sin(angle), np.cos(angle)])


def _intersect(s1, b1, s2, b2):
    """The point s1 + t1 u1 = s2 + t2 u2 ahead on both rays, or None for near-parallel rays."""
    u1, u2 = _unit(b1), _unit(b2)
    if abs(np.sin(b2 - b1)) < np.sin(MIN_INTERSECTION):
        return None
    t = np.linalg.solve(np.column_stack([u1, -u2]), np.asarray(s2) - np.asarray(s1))
    return None if t.min() <= 0 else np.asarray(s1) + t[0] * u1


def _arcs(a, ra, b, rb):
    """The two points at distances ra from a and rb from b (None if the circles do not meet)."""
    a, b = np.asarray(a, dtype=float), np.asarray(b, dtype=float)
    d = np.linalg.norm(b - a)
    if d == 0 or d > ra + rb or d < abs(ra - rb):
        return None
    along = (ra ** 2 - rb ** 2 + d ** 2) / (2 * d)
    across = np.sqrt(max(ra ** 2 - along ** 2, 0.0))
    e = (b - a) / d
    n = np.array([-e[1], e[0]])
    return a + along * e + across * n, a + along * e - across * n


def _angle_sets(angles):
    """Angles (at, from, to, α) joined into direction sets {station: [{target: relative direction}]}."""
    sets = {}
    for at in dict.fromkeys(a[0] for a in angles):
        edges = [(f, t, v) for s, f, t, v in angles if s == at]
        placed = []
        for f, t, v in edges:
            group = next((g for g in placed if f in g or t in g), None)
            if group is None:
                placed.append({f: 0.0, t: v})
            elif f in group and t not in group:
                group[t] = group[f] + v
            elif t in group and f not in group:
                group[f] = group[t] - v
        sets[at] = placed
    return sets


def approximate_points(known, unknown, direction_sets=(), angles=(), azimuths=(), distances=(), differences=()):
    """Coordinates of the ``unknown`` points from the ``known`` ones and the observations.

    Parameters
    ----------
    known : dict
        ``{id: (x, y)}`` [m].
    unknown : iterable of str
        The points to find.
    direction_sets : sequence of (station, {target: r})
        Directions [rad], each set with its own orientation.
    angles : sequence of (at, from, to, α)
        Clockwise from ``from`` to ``to`` [rad].
    azimuths : sequence of (from, to, t)
        Bearings [rad].
    distances : sequence of (a, b, d)
        Horizontal distances [m].
    differences : sequence of (a, b, (Δx, Δy))
        Coordinate differences B − A [m] (the plane part of GNSS vectors): B = A + Δ, first of all.

    Returns
    -------
    found : dict
        ``{id: (ndarray (2,), how)}``, how one of "coordinate difference", "polar point", "intersection",
        "resection", "arcs", "local frame and similarity transformation".
    missing : list of str
        The unknown points no construction reached.
    """
    sets = [(s, dict(values)) for s, values in direction_sets]
    for station, groups in _angle_sets(list(angles)).items():
        sets += [(station, g) for g in groups]
    observations = (sets, list(azimuths), list(distances))
    differences = [(a, b, np.asarray(d, dtype=float)) for a, b, d in differences]
    found, todo = _grow(known, unknown, *observations, differences)
    if todo:
        for xy_how in _local_frames(known, todo, *observations):
            found.update(xy_how)
            todo = [p for p in todo if p not in found]
            if not todo:
                break
            more, todo = _grow({**known, **{p: xy for p, (xy, _) in found.items()}}, todo, *observations,
                               differences)
            found.update(more)
            if not todo:
                break
    return found, todo


def _local_frames(known, todo, sets, azimuths, distances):
    """Points found in a local frame and moved onto the known ones (Gama's similarity transformation).

    A pair of points joined by an observation, at least one of them new, is put at (0, 0) and (0, d) (d their
    observed distance, else 1); the constructions grow the frame; when it holds two or more known points, the
    similarity (Helmert) transformation that fits them takes its new points to the map.  Yields
    ``{id: (xy, how)}`` per frame that worked.
    """
    length = {frozenset((a, b)): d for a, b, d in distances}
    pairs = list(dict.fromkeys([frozenset((a, b)) for a, b, _ in distances] +
                               [frozenset((s, t)) for s, values in sets for t in values]))
    pairs = [p for p in pairs if len(p) == 2 and p & set(todo)]
    everyone = set(todo) | set(known) | {p for pair in pairs for p in pair}
    for pair in pairs[:MAX_LOCAL_FRAMES]:
        a, b = sorted(pair)
        local, _ = _grow({a: (0.0, 0.0), b: (0.0, length.get(pair, 1.0))}, sorted(everyone - {a, b}),
                         sets, [], distances)
        local = {**{a: np.zeros(2), b: np.array([0.0, length.get(pair, 1.0)])},
                 **{p: xy for p, (xy, _) in local.items()}}
        common = [p for p in local if p in known]
        new = [p for p in local if p in todo]
        if len(common) < 2 or not new:
            continue
        source = np.array([local[p] for p in common])
        target = np.array([known[p] for p in common], dtype=float)
        transform = _similarity(source, target)
        yield {p: (transform(local[p]), "local frame and similarity transformation") for p in new}
        return


def _similarity(source, target):
    """x ↦ c_t + s R (x − c_s): the least-squares similarity (no reflection) of source onto target points."""
    cs, ct = source.mean(axis=0), target.mean(axis=0)
    a, b = source - cs, target - ct
    z = (a[:, 0] + 1j * a[:, 1]) @ np.conj(b[:, 0] + 1j * b[:, 1])    # Σ a_i conj(b_i)
    factor = np.conj(z) / max(np.sum(np.abs(a[:, 0] + 1j * a[:, 1]) ** 2), 1e-300)

    def apply(x):
        w = factor * complex(*(np.asarray(x) - cs))
        return ct + np.array([w.real, w.imag])
    return apply


def _grow(known, unknown, sets, azimuths, distances, differences=()):
    """The constructions repeated from ``known`` until no new point is found: (found, missing)."""
    points = {k: np.asarray(v, dtype=float) for k, v in known.items()}
    todo = [p for p in unknown if p not in points]
    found = {}
    while todo:
        rays = {p: [] for p in todo}
        for station, values in sets:
            if station not in points:
                continue
            seen = [t for t in values if t in points]
            if not seen:
                continue
            o = float(np.angle(np.mean([np.exp(1j * (_bearing(points[station], points[t]) - values[t]))
                                        for t in seen])))
            for t, r in values.items():
                if t in rays:
                    rays[t].append((station, wrap(r + o)))
        for a, b, t in azimuths:
            if a in points and b in rays:
                rays[b].append((a, wrap(t)))
            elif b in points and a in rays:
                rays[a].append((b, wrap(t + np.pi)))
        for station, values in sets:      # a new point's own set, oriented by a ray to it from one of its targets
            if station not in rays:
                continue
            back = [(s, b) for s, b in rays[station] if s in values]
            if back:
                s, b = back[0]
                o = b + np.pi - values[s]
                rays[station] += [(t, wrap(r + o + np.pi)) for t, r in values.items() if t in points and t != s]
        new = {}
        for p in todo:
            shifted = [points[a] + d for a, b, d in differences if b == p and a in points] + \
                [points[b] - d for a, b, d in differences if a == p and b in points]
            if shifted:
                new[p] = (shifted[0], "coordinate difference")
                continue
            reach = [(a if b == p else b, d) for a, b, d in distances if p in (a, b) and (a if b == p else b) in points]
            xy = _polar(points, rays[p], reach) if rays[p] else None
            how = "polar point"
            if xy is None:
                xy, how = _forward(points, rays[p]), "intersection"
            if xy is None:
                xy, how = _resection(points, [v for s, v in sets if s == p]), "resection"
            if xy is None:
                xy, how = _by_arcs(points, p, reach, rays[p], sets), "arcs"
            if xy is not None:
                new[p] = (xy, how)
        if not new:
            break
        for p, (xy, how) in new.items():
            points[p] = xy
            found[p] = (xy, how)
        todo = [p for p in todo if p not in new]
    return found, todo


def _polar(points, rays, reach):
    lengths = dict(reach)
    for station, b in rays:
        if station in lengths:
            return points[station] + lengths[station] * _unit(b)
    return None


def _forward(points, rays):
    best, best_sin = None, np.sin(MIN_INTERSECTION)
    for (s1, b1), (s2, b2) in combinations(rays, 2):
        if s1 == s2 or abs(np.sin(b2 - b1)) < best_sin:
            continue
        xy = _intersect(points[s1], b1, points[s2], b2)
        if xy is not None:
            best, best_sin = xy, abs(np.sin(b2 - b1))
    return best


def _resection(points, own_sets):
    for values in own_sets:
        seen = [t for t in values if t in points]
        if len(seen) < 3:
            continue
        best, best_misfit = None, np.inf
        for k, triple in enumerate(combinations(seen, 3)):
            if k >= MAX_RESECTION_TRIPLES:
                break
            xy = three_ray_resection([points[t] for t in triple], [-values[t] for t in triple])
            if xy is None:
                continue
            misfit = _set_misfit(points, xy, values, seen)
            if misfit < best_misfit:
                best, best_misfit = xy, misfit
        if best is not None:
            return best
    return None


def _set_misfit(points, xy, values, seen):
    """RMS of a direction set's residuals [rad] at a trial station, its orientation fitted."""
    t = np.array([_bearing(xy, points[s]) - values[s] for s in seen])
    o = np.angle(np.mean(np.exp(1j * t)))
    return float(np.sqrt(np.mean(wrap(t - o) ** 2)))


def _by_arcs(points, p, reach, rays, sets):
    for (a, ra), (b, rb) in combinations(reach, 2):
        pair = _arcs(points[a], ra, points[b], rb)
        if pair is None:
            continue
        scores = [_arc_score(points, xy, p, reach, rays, sets, (a, b)) for xy in pair]
        if None in scores or abs(scores[0] - scores[1]) < 1e-9 * (1 + min(scores)):
            continue
        return pair[int(np.argmin(scores))]
    return None


def _arc_score(points, xy, p, reach, rays, sets, used):
    """How badly a candidate fits the observations not used to make it (None: nothing to tell them apart)."""
    terms = [abs(np.linalg.norm(xy - points[c]) - rc) / max(rc, 1.0) for c, rc in reach if c not in used]
    terms += [abs(wrap(_bearing(points[s], xy) - b)) for s, b in rays]
    for station, values in sets:
        if station == p:
            seen = [t for t in values if t in points]
            if len(seen) >= 2:
                terms.append(_set_misfit(points, xy, values, seen))
        elif station in points and p in values:
            seen = [t for t in values if t in points and t != p]
            if seen:
                terms.append(_set_misfit({**points, p: xy}, points[station], values, seen + [p]))
    return max(terms) if terms else None


def approximate_heights(known, unknown, height_differences):
    """Heights of the ``unknown`` points from the ``known`` ones along levelled height differences.

    Parameters
    ----------
    known : dict
        ``{id: z}`` [m].
    unknown : iterable of str
    height_differences : sequence of (a, b, Δh)
        z_b − z_a [m].

    Returns
    -------
    found : dict
        ``{id: z}``, each the first line that reaches it (breadth first from the known points).  With no known
        height at all (a free levelling network), the first unknown point starts at z = 0 and the others
        follow from it.
    missing : list of str
        The points no chain of height differences joins to a known height.
    """
    heights = {k: float(v) for k, v in known.items()}
    todo = [p for p in unknown if p not in heights]
    found = {}
    if not heights and todo:
        heights[todo[0]] = found[todo[0]] = 0.0
        todo = todo[1:]
    while todo:
        new = {}
        for a, b, dh in height_differences:
            if a in heights and b in todo and b not in new:
                new[b] = heights[a] + dh
            elif b in heights and a in todo and a not in new:
                new[a] = heights[b] - dh
        if not new:
            break
        heights.update(new)
        found.update(new)
        todo = [p for p in todo if p not in new]
    return found, todo


def lines_in_space(slope_distances=(), zenith_angles=(), distances=(), vectors=(), positions=None):
    """Horizontal distances and height differences for the starts, from the lines observed in space.

    Parameters
    ----------
    slope_distances, zenith_angles : sequence of (a, b, value, offset)
        s [m] and ζ [rad] of the line A → B, offset h_t − h_i [m] (target over instrument height).
    distances : sequence of (a, b, d)
        Horizontal distances [m].
    vectors : sequence of (a, b, (Δx, Δy, Δz))
    positions : dict, optional
        ``{id: (x, y)}`` [m] of points already placed: the horizontal distance of a zenith angle with no
        distance observed on its line.

    Returns
    -------
    distances : list of (a, b, d)
        d = s sin ζ of each line with a slope distance and a zenith angle (either direction).
    height_differences : list of (a, b, Δh)
        z_B − z_A = s cos ζ − offset, or d cot ζ − offset (d observed, from s, or between the ``positions``),
        and the Δz of the vectors.
    """
    slopes = {}
    for a, b, s, _ in slope_distances:
        slopes.setdefault(frozenset((a, b)), s)
    horizontal = {frozenset((a, b)): d for a, b, d in distances}
    derived, heights = [], []
    for a, b, zenith, offset in zenith_angles:
        line = frozenset((a, b))
        if line in slopes:
            d = slopes[line] * np.sin(zenith)
            if line not in horizontal:
                horizontal[line] = d
                derived.append((a, b, float(d)))
            heights.append((a, b, float(slopes[line] * np.cos(zenith) - offset)))
        elif line in horizontal and np.sin(zenith) > 0:
            heights.append((a, b, float(horizontal[line] / np.tan(zenith) - offset)))
        elif positions and a in positions and b in positions and np.sin(zenith) > 0:
            d = float(np.linalg.norm(np.asarray(positions[b], dtype=float) - np.asarray(positions[a], dtype=float)))
            heights.append((a, b, d / np.tan(zenith) - offset))
    heights += [(a, b, float(d[2])) for a, b, d in vectors]
    return derived, heights
