"""GNU Gama's network files (``.gkf``, the XML input of gama-local) read into the problem format.

:func:`gkf_to_dict` turns the XML into the mapping of a problem file (the TOML schema of
:mod:`adjust.problem.file` and :mod:`adjust.problem.survey`), which :func:`adjust.problem.file.from_dict`
then validates like any other; so a ``.gkf`` and the TOML it converts to give the same problem.
Gama's conventions (its manual, "gama-local input data format", GNU Gama 2.x), converted here and only here:

* **axes** ``axes-xy``: ``ne`` (default; x north, y east), ``sw``, ``es``, ``wn`` (left-handed) and ``en``,
  ``nw``, ``se``, ``ws`` (right-handed) name where x and y point; coordinates become east, north
  (``AXES``) and their covariances Σ_EN = T Σ_xy Tᵀ;
* **angles** ``angles="left-handed"`` (default): directions, angles and azimuths grow clockwise, as ours;
  ``right-handed``: counter-clockwise, so each value v becomes −v (mod 400 gon); azimuths are from north;
* **units**: angles in gon with σ in cc (1e-4 gon), or a ``d-m-s`` string (degrees) with σ in
  arcseconds; distances in m with σ in mm; observed coordinates in m with covariances in mm²;
* **σ**: an observation's ``stdev``, else its ``<obs>``'s ``<cov-mat>`` (upper band by rows), else the
  default of ``<points-observations>`` (``distance-stdev = "a b c"``: σ = a + b·D^c mm, D in km);
  ``sigma-apr`` is only Gama's unit of weight (p = σ_apr²/σ²), so σ̂0 here is Gama's σ̂0 / σ_apr;
* **points**: a point to adjust without x, y gets approximate coordinates from the observations
  (:mod:`adjust.models.approximate`); ``fix`` holds coordinates (upper and lower case alike); ``adj`` estimates them, upper case
  marking Gama's *constrained* points, whose minimum norm is the datum of a free network
  (``datum = "inner"`` with ``datum_points``); a point with neither is unused, and observations that reach
  it are dropped with a note, as Gama does.

Heights: ``<height-differences>`` (σ in mm, or m0·√D from ``dist`` in km, m0 = ``sigma-apr``) become
``[[height_differences]]``; a point's z is held (``fix`` z: a station's or landmark's ``z``), adjusted
(``adj`` z: a station's ``z0``; a held position's ``z0``, levelled from the known heights where the file gives
none) or observed in ``<coordinates>`` (a ``z`` with ``sigma_z``); a point seen only in height is a station
without x, y.

Space: ``<s-distance>`` and ``<z-angle>`` (σ by ``stdev``, ``distance-stdev``, ``zenith-angle-stdev``; zenith
angles are not turned by ``angles``) become ``[[slope_distances]]`` and ``[[zenith_angles]]`` with ``from_dh``
(or the ``<obs>``'s) and ``to_dh`` as instrument and target heights; ``<vectors>`` become ``[[vectors]]``.
**Covariances in Gama's internal axes**: where the axes and the angles differ in handedness (:func:`y_sign`),
Gama negates y internally but not the covariances it reads, so a ``<cov-mat>`` of vectors or observed
coordinates is in (x, −y, z) there; it is turned with that sign here.  Point ids are trimmed (``to=" 101"``),
as Gama trims them.

Messages name an element by its XPath (``points-observations/obs[3]/direction[2]``: the second direction of
the third ``<obs>``).  A set that points at a target twice becomes a set of ``[target, value]`` pairs; a
``<cov-mat>`` that correlates observations of different entries (of an ``<obs>``, or observed coordinates of
several points) a ``[[correlations]]`` cluster (ρ turned with the sign of values that right-handed angles
turn), and observed heights correlated with each other a ``[[height_covariance]]``.  What the problem format
cannot hold yet is refused, naming the element: an observed height correlated with another point's x, y (its
own x, y: a ``[[positions]]`` entry in space, ``xyz`` with a 3 × 3 covariance).
"""

from __future__ import annotations

import math
import re
import xml.etree.ElementTree as ElementTree

import numpy as np

from adjust.errors import ProblemError
from adjust.models.approximate import approximate_heights, lines_in_space

__all__ = ["gkf_to_dict", "AXES", "y_sign"]

#: (E, N) = T (x, y) for each of Gama's axes-xy values
AXES = {
    "ne": ((0, 1), (1, 0)), "en": ((1, 0), (0, 1)),
    "sw": ((0, -1), (-1, 0)), "ws": ((-1, 0), (0, -1)),
    "es": ((1, 0), (0, -1)), "se": ((0, 1), (-1, 0)),
    "wn": ((-1, 0), (0, 1)), "nw": ((0, -1), (1, 0)),
}
_DMS = re.compile(r"^([+-]?)(\d+)-(\d+)-(\d+(?:\.\d*)?)$")
_ANGULAR = ("direction", "angle", "azimuth")
#: Gama's observation tags in a cluster (<obs>) and the problem file's section of each
_CLUSTER = {"direction": "directions", "distance": "distances", "angle": "angles", "azimuth": "azimuths",
            "s-distance": "slope_distances", "z-angle": "zenith_angles"}


def _local(tag):
    return tag.rsplit("}", 1)[-1]


class _Gkf:
    """One file's conversion: its conventions, points and the sections of the problem mapping."""

    def __init__(self, source):
        self.source = source
        self.notes = []
        self.sections = {k: [] for k in ("landmarks", "stations", "directions", "angles", "azimuths",
                                         "distances", "positions", "height_differences", "slope_distances",
                                         "zenith_angles", "vectors", "correlations", "height_covariance")}

    def fail(self, where, message):
        raise ProblemError(f"{self.source}: {where}: {message}")

    def number(self, element, name, where):
        text = element.get(name)
        try:
            value = float(text)
        except (TypeError, ValueError):
            self.fail(where, f"{name} = {text!r} is not a number")
        if not math.isfinite(value):
            self.fail(where, f"{name} = {text!r} is not a finite number")
        return value

    def angle(self, element, where):
        """(value, unit): a gon value as given, or a d-m-s string in degrees."""
        text = (element.get("val") or "").strip()
        match = _DMS.match(text)
        if match:
            sign, d, m, s = match.groups()
            value = int(d) + int(m) / 60 + float(s) / 3600
            if int(m) >= 60 or float(s) >= 60:           # Gama reads them so (gon2deg.cpp, deg2gon)
                self.notes.append(f"{where}: val = {text!r} has {'minutes' if int(m) >= 60 else 'seconds'} of 60 "
                                  f"or more; read as GNU Gama reads it, {value:.10g}°")
            return (-value if sign == "-" else value), "deg"
        return self.number(element, "val", where), "gon"

    def read(self, root):
        if _local(root.tag) != "gama-local":
            self.fail(_local(root.tag), "not a gama-local file (its root element must be <gama-local>)")
        for element in root.iter():            # Gama trims point ids: to=" 101" is point 101
            for name in ("id", "from", "to", "bs", "fs"):
                if element.get(name) is not None:
                    element.set(name, element.get(name).strip())
        networks = [e for e in root if _local(e.tag) == "network"]
        if len(networks) != 1:
            self.fail("gama-local", f"expected one <network>, found {len(networks)}")
        network = networks[0]
        axes = network.get("axes-xy", "ne")
        if axes not in AXES:
            self.fail("network", f"axes-xy = {axes!r}: expected one of {', '.join(AXES)}")
        self.transform = np.array(AXES[axes], dtype=float)
        handed = network.get("angles", "left-handed")
        if handed not in ("left-handed", "right-handed"):
            self.fail("network", f"angles = {handed!r}: expected 'left-handed' or 'right-handed'")
        self.sign = 1.0 if handed == "left-handed" else -1.0
        self.covariance_transform = self.transform @ np.diag([1.0, y_sign(axes, handed)])
        self.sigma_apriori = 10.0                          # Gama's default sigma-apr [mm]
        for parameters in (e for e in network if _local(e.tag) == "parameters"):
            if parameters.get("sigma-apr") is not None:
                self.sigma_apriori = self.number(parameters, "sigma-apr", "parameters")
        descriptions = [" ".join((e.text or "").split()) for e in network if _local(e.tag) == "description"]
        self.title = (descriptions[0][:200] if descriptions and descriptions[0] else None)
        self.points = {}
        blocks = [e for e in network if _local(e.tag) == "points-observations"]
        if not blocks:
            self.fail("network", "no <points-observations>")
        for block in blocks:
            self.defaults(block)
            for element in block:
                if _local(element.tag) == "point":
                    self.point(element)
                elif _local(element.tag) == "coordinates":     # its points may be declared (adj, fix) there
                    for item in element:
                        if _local(item.tag) == "point" and (item.get("adj") or item.get("fix")):
                            self.point(item)
        for block in blocks:
            self.defaults(block)
            for element, where in _paths(block, "points-observations"):
                tag = _local(element.tag)
                if tag == "obs":
                    self.cluster(element, where)
                elif tag == "coordinates":
                    self.coordinates(element, where)
                elif tag == "height-differences":
                    self.height_differences(element, where)
                elif tag == "vectors":
                    self.vectors(element, where)
                elif tag != "point":
                    self.fail(where, f"unknown element <{tag}>")
        return self.mapping()

    def defaults(self, block):
        self.default = {}
        for name, kind in (("direction-stdev", "direction"), ("angle-stdev", "angle"),
                           ("azimuth-stdev", "azimuth")):
            if block.get(name) is not None:
                self.default[kind] = self.number(block, name, f"points-observations.{name}")
        if block.get("distance-stdev") is not None:
            parts = block.get("distance-stdev").split()
            try:
                abc = [float(p) for p in parts] + [0.0, 1.0][len(parts) - 1:]
            except ValueError:
                abc = []
            if not 1 <= len(parts) <= 3 or len(abc) != 3 or not all(map(math.isfinite, abc)):
                self.fail("points-observations.distance-stdev",
                          f"expected 'a [b [c]]' (σ = a + b·D^c mm, D in km), got {block.get('distance-stdev')!r}")
            self.default["distance"] = tuple(abc)
        if block.get("zenith-angle-stdev") is not None:
            self.default["z-angle"] = self.number(block, "zenith-angle-stdev", "points-observations")

    def point(self, element):
        ident = element.get("id")
        where = f"point {ident!r}"
        if not ident:
            self.fail("point", "missing attribute 'id'")
        fix, adj = element.get("fix", ""), element.get("adj", "")
        for name, value in (("fix", fix), ("adj", adj)):
            if value not in ("", "xy", "XY", "z", "Z", "xyz", "XYZ", "xyZ", "XYz"):
                self.fail(where, f"{name} = {value!r}: expected xy, XY, z, Z, xyz, XYZ, xyZ or XYz")
        info = self.points.setdefault(ident, {"xy": None, "role": "unused", "z": None, "z_role": "unused"})
        if element.get("x") is not None or element.get("y") is not None:
            gx, gy = self.number(element, "x", where), self.number(element, "y", where)
            info["xy"] = [float(v) for v in self.transform @ [gx, gy]]
        if element.get("z") is not None:
            info["z"] = self.number(element, "z", where)
        for key, part in (("role", "xy"), ("z_role", "z")):       # fix takes precedence over adj (Gama's rule)
            if part in fix.lower():
                info[key] = "fixed"
            elif part in adj.lower():
                info[key] = "constrained" if part.upper() in adj else "free"
        if info["role"] == "fixed" and info["xy"] is None:
            self.fail(where, "fix = 'xy' without coordinates x, y")
        if info["z_role"] == "fixed" and info["z"] is None:
            self.fail(where, "fix = 'z' without a height z")

    def used(self, where, *points, height=False, space=False):
        """Whether the points are in the adjustment (their heights, for ``height``; position and height, for
        ``space``); a note names an observation of an unused point."""
        roles = ("role", "z_role") if space else ("z_role",) if height else ("role",)
        missing = [p for p in points if any(self.points.get(p, {}).get(r, "unused") == "unused" for r in roles)]
        if missing:
            what = "its position or height is" if space else "its height is" if height else "it is"
            self.notes.append(f"{where}: dropped (point {missing[0]!r}: {what} neither fixed nor adjusted), as "
                              f"GNU Gama drops it")
        return not missing

    def sigma(self, element, kind, where, value=None, unit="gon"):
        """σ in the unit the problem file gives it: gon, deg or m."""
        if kind == "s-distance" and element.get("stdev") is None:
            kind = "distance"                   # distance-stdev holds for slope distances too
        if element.get("stdev") is not None:
            raw = self.number(element, "stdev", where)
        elif kind == "distance" and kind in self.default:
            a, b, c = self.default[kind]
            raw = a + b * (value / 1000.0) ** c
        elif kind in self.default:
            raw = self.default[kind]
        else:
            return None
        if raw <= 0:
            self.fail(where, f"stdev {raw:g} is not positive")
        return raw * _scale(kind, unit)

    def height_differences(self, element, where):
        rows, matrix = [], None
        for obs, here in _paths(element, where):
            tag = _local(obs.tag)
            if tag == "cov-mat":
                matrix = self.band_matrix(obs, here)
            elif tag == "dh":
                rows.append((obs, here))
            else:
                self.fail(here, f"unknown element <{tag}>")
        if matrix is not None:
            if len(matrix) != len(rows):
                self.fail(where, f"<cov-mat> has dimension {len(matrix)} for {len(rows)} height differences")
            if np.any(matrix - np.diag(np.diag(matrix))):
                self.fail(where, "<cov-mat> correlates height differences (correlated clusters are not supported "
                                 "yet)")
        for i, (obs, here) in enumerate(rows):
            ends = [obs.get("from"), obs.get("to")]
            if not all(ends):
                self.fail(here, "a height difference needs from and to")
            value = self.number(obs, "val", here)
            if obs.get("stdev") is not None:
                sigma = self.number(obs, "stdev", here)
            elif matrix is not None:
                sigma = math.sqrt(matrix[i, i])
            elif obs.get("dist") is not None:           # m_dh = m0 √D, D in km (Gama's manual, "Height differences")
                dist = self.number(obs, "dist", here)
                if not dist > 0:
                    self.fail(here, f"dist = {dist:g}: a levelling line's length is positive (km)")
                sigma = self.sigma_apriori * math.sqrt(dist)
            else:
                self.fail(here, "no standard deviation (stdev, dist or a <cov-mat>)")
            if not sigma > 0:
                self.fail(here, f"standard deviation {sigma:g} is not positive")
            if self.used(here, *ends, height=True):
                self.sections["height_differences"].append({"from": ends[0], "to": ends[1], "value": value,
                                                            "sigma": sigma * 1e-3})

    def vectors(self, element, where):
        """<vectors>: coordinate differences (dx, dy, dz) [m] of GNSS baselines with their <cov-mat> [mm²] over
        dx, dy, dz of each in turn; (dE, dN) = T (dx, dy), Σ likewise."""
        rows, matrix = [], None
        for item, here in _paths(element, where):
            tag = _local(item.tag)
            if tag == "vec":
                rows.append((item, here))
            elif tag == "cov-mat":
                matrix = self.band_matrix(item, f"{where}/cov-mat")
            else:
                self.fail(here, f"unknown element <{tag}>")
        if matrix is None or len(matrix) != 3 * len(rows):
            self.fail(where, f"vectors need a <cov-mat> of dimension {3 * len(rows)} (dx, dy, dz of each)")
        turn, turn_cov = np.eye(3), np.eye(3)
        turn[:2, :2], turn_cov[:2, :2] = self.transform, self.covariance_transform
        for k, (item, here) in enumerate(rows):
            ends = [item.get("from"), item.get("to")]
            if not all(ends):
                self.fail(here, "a vector needs from and to")
            block = slice(3 * k, 3 * k + 3)
            if np.any(np.delete(matrix[block], range(3 * k, 3 * k + 3), axis=1)):
                self.fail(where, f"<cov-mat> correlates vector {k + 1} with another (correlated vectors are not "
                                 f"supported yet)")
            d = np.array([self.number(item, c, here) for c in ("dx", "dy", "dz")])
            if not self.used(here, *ends, space=True):
                continue
            cov = turn_cov @ matrix[block, block] @ turn_cov.T * 1e-6
            self.sections["vectors"].append({"from": ends[0], "to": ends[1], "dxyz": [float(v) for v in turn @ d],
                                             "cov": cov.tolist()})

    def cluster(self, element, where):
        station = element.get("from")
        self.instrument_height = self.number(element, "from_dh", where) if element.get("from_dh") is not None \
            else 0.0                        # the <obs>'s implicit instrument height (Gama's manual, "obs")
        rows, matrix = [], None
        for obs, here in _paths(element, where):
            tag = _local(obs.tag)
            if tag == "cov-mat":
                matrix = self.band_matrix(obs, here)
            elif tag in _CLUSTER:
                rows.append((tag, obs, here))
            else:
                self.fail(here, f"unknown element <{tag}>")
        variances = self.cluster_covariance(rows, matrix, where)
        directions = [(obs, here, variances[i]) for i, (tag, obs, here) in enumerate(rows) if tag == "direction"]
        emitted = {}                     # row → (entry "section[index]", position of the value in it)
        if directions:
            placed = self.direction_set(station, directions, where)
            emitted.update({next(i for i, r in enumerate(rows) if r[2] == here): (name, k)
                            for name, k, here in placed})
        for i, (tag, obs, here) in enumerate(rows):
            if tag == "direction":
                continue
            start = obs.get("from", station)
            if not start:
                self.fail(here, "no standpoint: give from in <obs> or in the observation")
            if tag == "angle":
                ends = [obs.get("bs"), obs.get("fs")]
                if not all(ends):
                    self.fail(here, "an angle needs bs and fs")
                if not self.used(here, start, *ends):
                    continue
                value, unit = self.angle(obs, here)
                entry = {"at": start, "from": ends[0], "to": ends[1], "value": _turn(self.sign * value, unit),
                         "unit": unit}
            else:
                target = obs.get("to")
                if not target:
                    self.fail(here, f"a {tag} needs to")
                if not self.used(here, start, target, space=tag in ("s-distance", "z-angle")):
                    continue
                if tag in ("distance", "s-distance"):
                    value, unit = self.number(obs, "val", here), "m"
                    entry = {"from": start, "to": target, "value": value}
                elif tag == "z-angle":       # from the zenith, whatever the handedness of the horizontal angles
                    value, unit = self.angle(obs, here)
                    entry = {"from": start, "to": target, "value": _turn(value, unit), "unit": unit}
                else:
                    value, unit = self.angle(obs, here)
                    entry = {"from": start, "to": target, "value": _turn(self.sign * value, unit), "unit": unit}
                if tag in ("s-distance", "z-angle"):      # the instrument's and the target's heights [m]
                    entry["instrument_height"] = self.number(obs, "from_dh", here) \
                        if obs.get("from_dh") is not None else self.instrument_height
                    entry["target_height"] = self.number(obs, "to_dh", here) if obs.get("to_dh") is not None else 0.0
            sigma = self.sigma(obs, tag, here, value, unit) if variances[i] is None \
                else math.sqrt(variances[i]) * _scale(tag, unit)
            if sigma is None:
                default = {"z-angle": "zenith-angle", "s-distance": "distance"}.get(tag, tag)
                self.fail(here, f"no standard deviation (stdev, a <cov-mat> or {default}-stdev)")
            entry["sigma"] = sigma
            emitted[i] = (f"{_CLUSTER[tag]}[{len(self.sections[_CLUSTER[tag]])}]", 0)
            self.sections[_CLUSTER[tag]].append(entry)
        if matrix is not None and self.correlated_across:
            self.correlation(rows, matrix, emitted, where)

    def correlation(self, rows, matrix, emitted, where):
        """A ``[[correlations]]`` entry for a cluster whose <cov-mat> correlates observations of different
        entries: ρ over the kept observations, ordered entry by entry as the entries hold their values;
        a value turned by right-handed angles (v → −v) turns its correlations with the others' sign."""
        kept = sorted(emitted, key=lambda i: (emitted[i][0].split("[")[0], int(emitted[i][0].split("[")[1][:-1]),
                                              emitted[i][1]))
        members = list(dict.fromkeys(emitted[i][0] for i in kept))
        if len(members) < 2:
            return
        sign = np.array([self.sign if rows[i][0] in _ANGULAR else 1.0 for i in kept])
        sub = matrix[np.ix_(kept, kept)]
        sigma = np.sqrt(np.diag(sub))
        rho = sub / np.outer(sigma, sigma) * np.outer(sign, sign)
        np.fill_diagonal(rho, 1.0)
        self.sections["correlations"].append({"observations": members, "correlation": rho.tolist()})

    def direction_set(self, station, directions, where):
        """The ``[[directions]]`` entry of a cluster's directions; returns (entry name, position, path) of each
        direction kept in it ([] when the set is dropped)."""
        if not station:
            self.fail(where, "directions need the standpoint in <obs from=…>")
        index = [k for k, (obs, here, var) in enumerate(directions) if self.used(here, station, obs.get("to") or "")]
        kept = [directions[k] for k in index]
        if not self.used(where, station) or not kept:
            return []
        if len(kept) == 1:
            self.notes.append(f"{where}: a set of one direction dropped (its orientation takes it whole: no "
                              f"redundancy)")
            return []
        targets = [obs.get("to") for obs, _, _ in kept]
        for (obs, here, _), target in zip(kept, targets):
            if not target:
                self.fail(here, "a direction needs to")
        repeated = len(set(targets)) < len(targets)      # a target twice: the set as [target, value] pairs
        readings, sigmas = [], []
        for obs, here, var in kept:
            value, unit = self.angle(obs, here)
            readings.append([obs.get("to"), _turn(self.sign * value * _to_gon(unit), "gon")])
            sigma = math.sqrt(var) * _scale("direction", unit) if var is not None \
                else self.sigma(obs, "direction", here, unit=unit)
            if sigma is None:
                self.fail(here, "no standard deviation (stdev, a <cov-mat> or direction-stdev)")
            sigmas.append(sigma * _to_gon(unit))
        entry = {"station": station, "set": f"{where.rsplit('/', 1)[-1]}", "unit": "gon",
                 "values": readings if repeated else dict(readings)}
        if self.set_covariance is not None:
            entry["cov"] = self.set_covariance[np.ix_(index, index)].tolist()
        elif len(set(sigmas)) == 1:
            entry["sigma"] = sigmas[0]
        else:
            entry["cov"] = np.diag(np.square(sigmas)).tolist()
        name = f"directions[{len(self.sections['directions'])}]"
        self.sections["directions"].append(entry)
        return [(name, k, here) for k, (_, here, _) in enumerate(kept)]

    def cluster_covariance(self, rows, matrix, where):
        """The variances (Gama's units) of a cluster's observations from its <cov-mat> (None each without one).

        Correlations among the directions of the set are its own (``self.set_covariance``, in gon²); any other
        makes ``self.correlated_across`` true, and a ``[[correlations]]`` entry follows (:meth:`correlation`).
        """
        self.set_covariance, self.correlated_across = None, False
        if matrix is None:
            return [None] * len(rows)
        if len(matrix) != len(rows):
            self.fail(where, f"<cov-mat> has dimension {len(matrix)} for {len(rows)} observations")
        kinds = [tag for tag, _, _ in rows]
        # correlations beyond one set of directions make a [[correlations]] entry (self.correlation)
        self.correlated_across = any(matrix[i, j] != 0 and not (kinds[i] == kinds[j] == "direction")
                                     for i in range(len(rows)) for j in range(i + 1, len(rows)))
        index = [i for i, k in enumerate(kinds) if k == "direction"]
        if index and np.any(matrix[np.ix_(index, index)] - np.diag(np.diag(matrix)[index])):
            # each direction's σ unit (cc, or arcseconds of a d-m-s value) in gon, as the set is written
            units = [self.angle(rows[i][1], rows[i][2])[1] for i in index]
            factor = np.array([_scale("direction", unit) * _to_gon(unit) for unit in units])
            self.set_covariance = matrix[np.ix_(index, index)] * np.outer(factor, factor)
        return [float(matrix[i, i]) for i in range(len(rows))]

    def band_matrix(self, element, where):
        try:
            dim, band = int(element.get("dim", "")), int(element.get("band", ""))
            values = [float(v) for v in (element.text or "").split()]
        except ValueError:
            self.fail(where, "dim and band must be integers and the entries numbers")
        if dim < 1 or not 0 <= band < dim:
            self.fail(where, f"dim = {dim}, band = {band}: expected dim ≥ 1 and 0 ≤ band < dim")
        expected = sum(min(band + 1, dim - i) for i in range(dim))
        if len(values) != expected or not all(map(math.isfinite, values)):
            self.fail(where, f"expected {expected} finite numbers for dim = {dim}, band = {band}, got {len(values)}")
        matrix = np.zeros((dim, dim))
        it = iter(values)
        for i in range(dim):
            for j in range(i, min(dim, i + band + 1)):
                matrix[i, j] = matrix[j, i] = next(it)
        return matrix

    def coordinates(self, element, where):
        """Observed coordinates: x, y as [[positions]], z as a height known to a σ; the <cov-mat> runs over the
        coordinates given, x, y, z of each point in turn."""
        points, matrix = [], None
        for item, here in _paths(element, where):
            tag = _local(item.tag)
            if tag == "point":
                ident = item.get("id")
                planar = item.get("x") is not None or item.get("y") is not None
                if not ident or (not planar and item.get("z") is None):
                    self.fail(here, "an observed point needs id and x, y or z")
                xy = [self.number(item, "x", here), self.number(item, "y", here)] if planar else None
                z = self.number(item, "z", here) if item.get("z") is not None else None
                points.append((ident, xy, z))
            elif tag == "cov-mat":
                matrix = self.band_matrix(item, f"{where}/cov-mat")
            else:
                self.fail(here, f"unknown element <{tag}>")
        sizes = [2 * (xy is not None) + (z is not None) for _, xy, z in points]
        if matrix is None or len(matrix) != sum(sizes):
            self.fail(where, f"observed coordinates need a <cov-mat> of dimension {sum(sizes)}")
        start, planar, heights = 0, [], []        # the rows of each kept point's x, y and of each height
        for (ident, xy, z), size in zip(points, sizes):
            rows = slice(start, start + size)
            block = matrix[rows, rows]
            alone = not np.any(np.delete(matrix[rows], range(start, start + size), axis=1))
            if xy is not None and z is not None and np.any(block[:2, 2]) and alone and \
                    self.used(f"{where}/point {ident!r}", ident, space=True):      # x, y and z correlated: in space
                turn = np.eye(3)
                turn[:2, :2] = self.covariance_transform
                self.sections["positions"].append({"point": ident,
                                                   "xyz": [*(float(v) for v in self.transform @ xy), z],
                                                   "cov": (turn @ block @ turn.T * 1e-6).tolist()})
                start += size
                continue
            if xy is not None and self.used(f"{where}/point {ident!r}", ident):
                planar.append((ident, xy, [start, start + 1]))
            if z is not None and self.used(f"{where}/point {ident!r}", ident, height=True):
                if not block[-1, -1] > 0:
                    self.fail(where, f"the variance of the observed height of {ident!r} is not positive")
                heights.append((ident, start + size - 1))
                self.points[ident]["observed_z"] = (z, float(block[-1, -1]))
            start += size
        rows = [r for _, r in heights]
        planar_rows = [r for _, _, pair in planar for r in pair]
        if rows and planar_rows and np.any(matrix[np.ix_(rows, planar_rows)]):
            ident = next(i for i, r in heights if np.any(matrix[r, planar_rows]))
            self.fail(where, f"<cov-mat> correlates the observed height of {ident!r} with another point's x, y (not "
                             f"supported yet)")
        heights_cov = matrix[np.ix_(rows, rows)]
        if len(rows) > 1 and np.any(heights_cov - np.diag(np.diag(heights_cov))):     # one joint prior
            for ident, _ in heights:
                self.points[ident]["observed_z_joint"] = True
            self.sections["height_covariance"].append({"ids": [i for i, _ in heights],
                                                       "cov": (heights_cov * 1e-6).tolist()})
        if not planar:
            return
        turn = np.kron(np.eye(len(planar)), self.covariance_transform)      # (E, N) of each point
        index = [r for _, _, rows in planar for r in rows]
        cov = turn @ matrix[np.ix_(index, index)] @ turn.T * 1e-6
        names = []
        for k, (ident, xy, _) in enumerate(planar):
            names.append(f"positions[{len(self.sections['positions'])}]")
            self.sections["positions"].append({"point": ident, "xy": [float(v) for v in self.transform @ xy],
                                               "cov": cov[2 * k:2 * k + 2, 2 * k:2 * k + 2].tolist()})
        if len(planar) > 1 and np.any(cov - np.kron(np.eye(len(planar)), np.ones((2, 2))) * cov):
            sigma = np.sqrt(np.diag(cov))        # observed positions correlated across points: one cluster
            rho = cov / np.outer(sigma, sigma)
            np.fill_diagonal(rho, 1.0)
            self.sections["correlations"].append({"observations": names, "correlation": rho.tolist()})

    def seen_in_height(self, ident):
        """Whether an observation sees the point's height (a height difference, a line in space)."""
        return any(ident in (e["from"], e["to"]) for section in ("height_differences", "slope_distances",
                                                                  "zenith_angles", "vectors")
                   for e in self.sections[section])

    def start_height(self, ident):
        """A start for the unknown height of a held position (a landmark's z0): levelled along the lines from
        the known heights (:func:`adjust.models.approximate.approximate_heights`), as Gama computes one."""
        if not hasattr(self, "_starts"):
            known = {p: info["z"] for p, info in self.points.items() if info["z"] is not None}
            known.update({p: info["observed_z"][0] for p, info in self.points.items() if info.get("observed_z")})
            unknown = [p for p in self.points if p not in known]
            positions = {p: info["xy"] for p, info in self.points.items() if info["xy"] is not None}
            self._starts, _ = approximate_heights(known, unknown, _lines(self.sections, positions)) if known \
                else ({}, [])
        if ident not in self._starts:
            self.fail(f"point {ident!r}", "no start for its height: no z, and no levelled line, zenith angle or "
                                          "vector joins it to a known height; give z")
        return float(self._starts[ident])

    def mapping(self):
        data = {}
        if self.title:
            data["title"] = self.title
        for ident, info in self.points.items():
            height = {}
            if info["z_role"] == "fixed":
                height = {"z": info["z"]}
            elif info["z_role"] != "unused" and info.get("observed_z") is not None:
                z, variance = info["observed_z"]
                height = {"z": z} if info.get("observed_z_joint") else \
                    {"z": z, "sigma_z": math.sqrt(variance) * 1e-3}    # an observed height: a z with a σ
            elif info["z_role"] != "unused" and info["z"] is not None:
                height = {"z0": info["z"]}
            elif info["role"] == "fixed" and info["z_role"] in ("free", "constrained") and self.seen_in_height(ident):
                height = {"z0": self.start_height(ident)}    # a held position, its height unknown (else, as in
                # Gama, a height no observation sees is no unknown)
            if info["role"] == "fixed":
                self.sections["landmarks"].append({"id": ident, "xy": info["xy"], "fixed": True, **height})
            elif info["role"] in ("free", "constrained"):
                self.sections["stations"].append({"id": ident, **({"xy0": info["xy"]} if info["xy"] else {}),
                                                  **height})
            elif info["z_role"] != "unused":
                self.sections["stations"].append({"id": ident, **height})
        constrained = [p for p, info in self.points.items() if "constrained" in (info["role"], info["z_role"])]
        if constrained:
            data["datum"] = "inner"
            data["datum_points"] = constrained
        data.update({k: v for k, v in self.sections.items() if v})
        if not self.sections["landmarks"] and not any(k in data for k in ("directions", "angles", "azimuths",
                                                                          "distances", "positions",
                                                                          "height_differences", "slope_distances",
                                                                          "zenith_angles", "vectors")) \
                and not any("sigma_z" in e for e in self.sections["stations"]) and not self.sections["height_covariance"]:
            data["landmarks"] = []       # a file of points only: from_dict names what is missing
        return data


def y_sign(axes, angles):
    """−1 where GNU Gama negates y internally: its axes and its angles of opposite handedness (Gama's
    ``LocalNetwork::consistent``).  It negates the y coordinates and y differences then, not their
    covariances, so a ``<cov-mat>`` of observed coordinates or vectors is read in (x, −y, z) — and Gama prints
    its covariances of the adjusted coordinates in the same internal axes.
    """
    right_axes = np.linalg.det(np.array(AXES[axes], dtype=float)) > 0      # en, nw, se, ws
    return -1.0 if right_axes != (angles == "right-handed") else 1.0


def _lines(sections, positions):
    """The problem mapping's lines for approximate heights: height differences and lines in space
    (``positions`` the points' known or given x, y, for zenith angles without a distance)."""
    def space(section):
        return [(e["from"], e["to"], e["value"] * (np.pi / 200 if e.get("unit") == "gon" else
                                                   np.pi / 180 if e.get("unit") == "deg" else 1.0),
                 e.get("target_height", 0.0) - e.get("instrument_height", 0.0)) for e in sections[section]]
    derived, heights = lines_in_space(space("slope_distances"), space("zenith_angles"),
                                      [(e["from"], e["to"], e["value"]) for e in sections["distances"]],
                                      [(e["from"], e["to"], e["dxyz"]) for e in sections["vectors"]], positions)
    return [(e["from"], e["to"], e["value"]) for e in sections["height_differences"]] + heights


def _scale(kind, unit):
    """The factor from Gama's σ unit to the problem file's: cc → gon, arcsecond → degree, mm → m."""
    if kind in ("distance", "s-distance"):
        return 1e-3
    return 1e-4 if unit == "gon" else 1 / 3600


def _to_gon(unit):
    """The factor from ``unit`` ("gon" or "deg") to gon, in which a set of directions is written."""
    return 1.0 if unit == "gon" else 400 / 360


def _turn(value, unit):
    """An angle reduced to [0, full turn)."""
    full = 400.0 if unit == "gon" else 360.0
    return float(np.mod(value, full))


def gkf_to_dict(text, source="<gkf>"):
    """The problem mapping of a gama-local XML file (bytes or str), and notes on what was dropped.

    Returns
    -------
    data : dict
        The mapping :func:`adjust.problem.file.from_dict` validates.
    notes : list of str
        One line per observation dropped as GNU Gama drops it (to an unused point, a set of one direction).

    Raises
    ------
    ProblemError
        Not XML, not gama-local, or something the problem format cannot hold yet, naming the element.
    """
    try:
        root = ElementTree.fromstring(text)
    except ElementTree.ParseError as exc:
        raise ProblemError(f"{source}: invalid XML: {exc}") from None
    reader = _Gkf(source)
    return reader.read(root), reader.notes


def _paths(parent, where):
    """(child, its XPath below ``where``: "obs[2]" the second <obs>, counted from 1 per tag) of each child."""
    seen = {}
    for child in parent:
        tag = _local(child.tag)
        seen[tag] = seen.get(tag, 0) + 1
        yield child, f"{where}/{tag}[{seen[tag]}]"
