"""GNU Gama's own test suite (``tests/data/gama-local/``, see tests/data/README.md) against this program.

Each network's ``.gkf`` is read by :mod:`adjust.problem.gama`; Gama's adjustment of it (``.xml``) gives the
printed numbers.  Two comparisons per network:

* **one step from Gama's point** (:func:`one_step`): Gama stops iterating when its step is below ``tol-abs``, so
  its printed result is one Gauss-Newton step from its printed ``<approximate>`` coordinates.  The same step
  here — our reader's observations and weights, our models and their Jacobians, Gama's constrained-point datum
  as a bordered system — must give Gama's adjusted coordinates, σ̂0 and covariance to the digits it prints,
  within what the rounding of its printed start (6 decimals) can change (:func:`compare_one_step`);
* **our own adjustment** (``adjust.solve`` of the ``.gkf``, our approximate coordinates, iterated to
  convergence): how far its coordinates are from Gama's (:func:`compare_solution`), which Gama's early stop
  explains (the second-order remainder of its last step).

``python tests/gama_suite.py`` prints the table of docs/validation.md, ``python tests/gama_suite.py quirks`` the
numbers it gives for Gama's ways.
"""

from __future__ import annotations

import sys
import xml.etree.ElementTree as ElementTree
from dataclasses import dataclass, replace
from pathlib import Path

import numpy as np

import adjust
from adjust.engine.datum import plane_motions
from adjust.errors import ProblemError, SolveError
from adjust.location.survey import network_blocks
from adjust.problem.gama import AXES, y_sign

DATA = Path(__file__).parent / "data" / "gama-local"
#: Gama prints its approximate coordinates to 6 decimals: each is within this of the one it used [m]
PRINTED_START = 5e-7
EPS = np.finfo(float).eps


def half_unit(printed):
    """Half a unit of the last digit of a printed number ("4.2293878e+02" → 5e-6; "319.959736" → 5e-7)."""
    mantissa, _, exponent = printed.strip().lower().partition("e")
    decimals = len(mantissa.partition(".")[2])
    return 0.5 * 10.0 ** (int(exponent or 0) - decimals)


def networks():
    """The names (paths below DATA without ``.gkf``) of every network of the suite, sorted."""
    return sorted(str(p.relative_to(DATA).with_suffix("")) for p in DATA.rglob("*.gkf"))


@dataclass(frozen=True)
class GamaResult:
    """What Gama printed: points in its axes [m], the covariance [mm²] with its printed strings, σ0, r."""

    axes: str
    adjusted: dict          # {id: {"x": …, "y": …, "z": …}} the adjusted components as printed, in <adjusted> order
    approximate: dict       # {id: {component: printed}} likewise
    covariance: np.ndarray  # the printed band, full, over x, y, z of each adjusted point then the orientations
    covariance_text: list   # the printed strings, in the same full layout (None outside the band)
    sigma_apriori: str
    sigma_aposteriori: str
    used: str               # "aposteriori" or "apriori": the σ0 of the printed covariance
    dof: int
    heights: bool           # whether Gama adjusted any height
    angles: str = "left-handed"     # the input's handedness of angles (with the axes: Gama's internal y sign)


def _text(element, path):
    found = element.find(path)
    return None if found is None else (found.text or "").strip()


def read_result(path):
    """:class:`GamaResult` of Gama's XML output."""
    root = ElementTree.parse(path).getroot()
    for element in root.iter():
        element.tag = element.tag.rsplit("}", 1)[-1]
    general = root.find("network-general-parameters")

    def points(section):
        out = {}
        for point in root.findall(f"coordinates/{section}/point"):     # X, Y, Z: constrained coordinates
            values = {child.tag.lower(): (child.text or "").strip() for child in point}
            out[values.pop("id")] = {c: values[c] for c in ("x", "y", "z") if c in values}
        return out

    heights = any(child.tag.lower() == "z" for point in root.findall("coordinates/adjusted/point") for child in point)
    cov = root.find("coordinates/cov-mat")
    dim, band = int(_text(cov, "dim")), int(_text(cov, "band"))
    numbers = [f.text.strip() for f in cov.findall("flt")]
    matrix, text = np.zeros((dim, dim)), [[None] * dim for _ in range(dim)]
    it = iter(numbers)
    for i in range(dim):
        for j in range(i, min(dim, i + band + 1)):
            value = next(it)
            matrix[i, j] = matrix[j, i] = float(value)
            text[i][j] = text[j][i] = value
    return GamaResult(general.get("axes-xy", "ne"), points("adjusted"), points("approximate"), matrix, text,
                      _text(root, "network-processing-summary/standard-deviation/apriori"),
                      _text(root, "network-processing-summary/standard-deviation/aposteriori"),
                      _text(root, "network-processing-summary/standard-deviation/used"),
                      int(_text(root, "network-processing-summary/project-equations/degrees-of-freedom")), heights)


def load(name):
    """Our problem of a network (ProblemError when the reader refuses it)."""
    return adjust.load(DATA / f"{name}.gkf")


def to_gama(gama, xy):
    """Our east, north [m] in Gama's axes: (x, y) = Tᵀ (E, N)."""
    return np.asarray(AXES[gama.axes], dtype=float).T @ np.asarray(xy, dtype=float)


def layout(gama):
    """The adjusted coordinates in Gama's order: (point, "xy" | "z") per point, x, y before z."""
    return [(p, part) for p, values in gama.adjusted.items() for part in ("xy", "z")
            if (part == "xy" and "x" in values) or (part == "z" and "z" in values)]


def printed(gama, section="adjusted"):
    """Gama's printed adjusted (or approximate) coordinates [m] as strings, flat in :func:`layout`'s order."""
    points = getattr(gama, section)
    return [points[p][c] for p, part in layout(gama) for c in (("x", "y") if part == "xy" else ("z",))]


def block_of(adjustment, point, part):
    """Our parameter block of a point's plane position ("xy") or height ("z")."""
    names = [f"station:{point}"] if part == "xy" else [f"station:{point}:z", f"landmark:{point}:z"]
    return next(n for n in names if n in adjustment.columns)


def to_gama_values(gama, values):
    """Our ``{block: value}`` of the adjusted coordinates, flat in Gama's axes and :func:`layout`'s order [m]."""
    return np.concatenate([to_gama(gama, values[block]) if part == "xy" else np.atleast_1d(values[block])
                           for (_, part), block in zip(layout(gama), values)])


def to_gama_covariance(gama, cov, parts=None):
    """A covariance in our axes [m²] as Gama prints it [mm²]: in its axes, and where its axes and angles differ
    in handedness with the covariances of y of the opposite sign (Gama prints them in its internal axes, y =
    −y_printed: :func:`adjust.problem.gama.y_sign`).

    ``parts`` the layout of ``cov``: "xy" (east, north of a point) or "z" each; all "xy" when not given."""
    parts = parts or ["xy"] * (len(cov) // 2)
    axes = np.asarray(AXES[gama.axes], dtype=float)
    size = [2 if part == "xy" else 1 for part in parts]
    t, sign = np.zeros((sum(size), sum(size))), np.ones(sum(size))
    for k, part in enumerate(parts):
        at = sum(size[:k])
        if part == "xy":
            t[at:at + 2, at:at + 2] = axes        # (E, N) of the point = axes (x, y)
            sign[at + 1] = y_sign(gama.axes, gama.angles)
        else:
            t[at, at] = 1.0
    return t.T @ np.asarray(cov) @ t * 1e6 * np.outer(sign, sign)


@dataclass(frozen=True)
class OneStep:
    """One Gauss-Newton step from a start: coordinates in Gama's axes [m], σ̂0/σ0, the covariance as Gama prints
    it [mm²] (x, y of the adjusted points in its order), r, and κ of the system solved."""

    coordinates: np.ndarray  # flat, in :func:`layout`'s order
    ratio: float
    covariance: np.ndarray   # over the coordinates, in their order
    redundancy: int
    condition: float
    step: float              # the largest coordinate change [m]


def _with_gama_start(problem, gama):
    start = {p: from_gama(gama, (v["x"], v["y"])) for p, v in gama.approximate.items()
             if p in problem.stations and "x" in v}
    return replace(problem, stations={sid: replace(st, xy0=start.get(sid, st.xy0)) for sid, st in
                                      problem.stations.items()})


def from_gama(gama, printed):
    """Gama's printed (x, y) as our east, north [m]."""
    return np.asarray(AXES[gama.axes], dtype=float) @ np.array([float(v) for v in printed])


def gama_start(gama, adjustment, x0):
    """``x0`` with the adjusted coordinates at Gama's printed approximate ones."""
    x0 = x0.copy()
    for p, part in layout(gama):
        values = gama.approximate[p]
        x0[adjustment.columns[block_of(adjustment, p, part)]] = \
            from_gama(gama, (values["x"], values["y"])) if part == "xy" else float(values["z"])
    return x0


class Linearised:
    """A network's adjustment at Gama's printed start, and the one step from any start near it.

    The datum of a network with constrained points (``datum_points``) is Gama's: the step δ that minimises
    Σ δx² + δy² over them, i.e. the bordered system [[N, C], [Cᵀ, 0]] (C the datum motions on those points),
    whose inverse's upper-left block is the cofactor matrix in that datum.
    """

    def __init__(self, problem, gama, ours=False):
        self.problem, self.gama = (problem if ours else _with_gama_start(problem, gama)), gama
        self.adjustment, _ = adjust.build_adjustment(self.problem)
        self.x0 = self.adjustment.start_vector()
        if not ours:
            self.x0 = gama_start(gama, self.adjustment, self.x0)
        u = self.adjustment.n_parameters
        self.parts = [part for _, part in layout(gama)]
        self.blocks = [block_of(self.adjustment, p, part) for p, part in layout(gama)]
        self.cols = np.concatenate([np.arange(u)[self.adjustment.columns[b]] for b in self.blocks])

    def step(self, x0):
        adjustment, gama = self.adjustment, self.gama
        misclosure, design = adjustment.linearize(x0)
        normal, right = design.T @ design, design.T @ misclosure
        u = adjustment.n_parameters
        motions = np.zeros((u, 0))
        if self.problem.datum == "inner":
            network = network_blocks(adjustment, self.problem)
            motions, _ = plane_motions(adjustment, x0, network)
        k = motions.shape[1]
        if k:
            conditions = np.zeros_like(motions)
            for block in (*network.points, *network.heights):
                if network.constrained is None or block in network.constrained:
                    conditions[adjustment.columns[block]] = motions[adjustment.columns[block]]
            system = np.block([[normal, conditions], [conditions.T, np.zeros((k, k))]])
            inverse = np.linalg.inv(system)
            delta = (inverse @ np.concatenate([right, np.zeros(k)]))[:u]
            cofactor = inverse[:u, :u]
        else:
            system = normal
            delta = np.linalg.solve(normal, right)
            cofactor = np.linalg.inv(normal)
        residual = design @ delta - misclosure
        redundancy = adjustment.redundancy + k
        self.gain = float(np.linalg.norm(cofactor @ design.T, 2))    # ‖Q Ãᵀ‖₂: whitened misclosures → step
        ratio = float(np.sqrt(residual @ residual / redundancy)) if redundancy else np.nan
        values = adjustment.block_values(x0 + delta)
        coordinates = to_gama_values(gama, {b: values[b] for b in self.blocks})
        # Gama's printed covariance is σ̂0² Q with "aposteriori" — also when r = 0, where it prints σ̂0 = 0
        scale = (ratio ** 2 if redundancy else 0.0) if gama.used == "aposteriori" else 1.0
        cov = to_gama_covariance(gama, scale * cofactor[np.ix_(self.cols, self.cols)], self.parts)
        return OneStep(coordinates, ratio, cov, redundancy, float(np.sqrt(np.linalg.cond(system))),
                       float(np.abs(delta[self.cols]).max()))

    def sensitivity(self, h=1e-4):
        """|∂y/∂x0| summed over the start's coordinates (central differences, step h [m]) for y = the
        coordinates, σ̂0/σ0 and the covariance: what a start wrong by δ in each coordinate can change, per δ."""
        out = None
        for col in self.cols:
            plus, minus = self.x0.copy(), self.x0.copy()
            plus[col] += h
            minus[col] -= h
            a, b = self.step(plus), self.step(minus)
            parts = [np.abs(a.coordinates - b.coordinates) / (2 * h), abs(a.ratio - b.ratio) / (2 * h),
                     np.abs(a.covariance - b.covariance) / (2 * h)]
            out = parts if out is None else [o + p for o, p in zip(out, parts)]
        return out


def one_step(problem, gama):
    """:class:`OneStep` from Gama's printed start."""
    return Linearised(problem, gama).step(Linearised(problem, gama).x0)


def printed_ratio_bound(gama, adjustment, redundancy):
    """What Gama's printed σ̂0/σ0 may be off by beyond its adjustment's: half a unit of the last digit of both
    printed σ (σ̂0 and σ_apr, which Gama also rounds), and the σ̂0 that rounding alone leaves — in either
    program — on exact data, √(floor / r) each (:attr:`adjust.engine.adjustment.Adjustment.rounding_floor`)."""
    ratio = float(gama.sigma_aposteriori) / float(gama.sigma_apriori)
    return (half_unit(gama.sigma_aposteriori) / float(gama.sigma_apriori) +
            ratio * half_unit(gama.sigma_apriori) / float(gama.sigma_apriori) +
            2 * np.sqrt(adjustment.rounding_floor / redundancy))


@dataclass(frozen=True)
class Agreement:
    """The largest differences from Gama's printed numbers over their bounds (≤ 1: agrees), and r."""

    coordinates: float       # max |Δx| / bound
    ratio: float             # |Δ(σ̂0/σ0)| / bound (0 when r = 0: Gama prints no σ̂0)
    covariance: float        # max |ΔΣ_ij| / bound
    dof: tuple               # (ours, Gama's)
    largest: float           # max |Δx| [m]

    @property
    def agrees(self):
        return max(self.coordinates, self.ratio, self.covariance) <= 1 and self.dof[0] == self.dof[1]


def compare_one_step(problem, gama):
    """:class:`Agreement` of one step from Gama's printed start with Gama's printed result.

    Each bound is derived from the problem: Gama's printed start is within δ = 5e-7 m of the one it used in
    each coordinate, which moves a result y by at most Σ_j |∂y/∂x0_j| δ (:meth:`Linearised.sensitivity`);
    added: half a unit of Gama's last printed digit, and the round-off of two float64 solves,
    16 ε (κ |step| + max |x|) (norm-wise) for coordinates and 16 ε κ² relative for σ̂0 and the covariance.
    """
    linear = Linearised(problem, gama)
    ours = linear.step(linear.x0)
    d_coordinates, d_ratio, d_cov = linear.sensitivity()
    text = printed(gama)
    values = np.array([float(v) for v in text])
    bound = PRINTED_START * d_coordinates + 16 * EPS * (ours.condition * ours.step + np.abs(values).max()) + \
        np.array([half_unit(v) for v in text])
    coordinates = np.abs(ours.coordinates - values)
    roundoff = 16 * EPS * ours.condition ** 2
    ratio = 0.0
    if ours.redundancy:
        printed_ratio = float(gama.sigma_aposteriori) / float(gama.sigma_apriori)
        ratio_bound = printed_ratio_bound(gama, linear.adjustment, ours.redundancy) + PRINTED_START * d_ratio + \
            roundoff * printed_ratio
        ratio = abs(ours.ratio - printed_ratio) / ratio_bound
    n = len(ours.covariance)
    diagonal = np.sqrt(np.abs(np.diag(gama.covariance)[:n]))
    worst_cov = 0.0
    for i in range(n):
        for j in range(n):
            if gama.covariance_text[i][j] is None:
                continue
            cov_bound = half_unit(gama.covariance_text[i][j]) + PRINTED_START * d_cov[i, j] + \
                roundoff * diagonal[i] * diagonal[j]
            worst_cov = max(worst_cov, abs(ours.covariance[i, j] - gama.covariance[i, j]) / cov_bound)
    return Agreement(float((coordinates / bound).max()), ratio, worst_cov, (ours.redundancy, gama.dof),
                     float(coordinates.max()))


@dataclass(frozen=True)
class Converged:
    """Our own adjustment (``adjust.solve``) against Gama's printed one, each difference over its bound."""

    largest: float           # max |Δx| [m]
    coordinates: float       # max |Δx| / bound
    ratio: float             # |Δ(σ̂0/σ0)| / bound
    covariance: float        # max |ΔΣ_ij| / bound
    last_step: float         # Gama's own last step, max |x_adjusted − x_approximate| [m]
    source: str              # how our start of the new points was made

    @property
    def agrees(self):
        return max(self.coordinates, self.ratio, self.covariance) <= 1


def compare_solution(problem, gama, reduced=None):
    """:class:`Converged` of ``adjust.solve`` of the network with Gama's printed result.

    Gama's result is F(x_G), one Gauss-Newton step F from its start x_G; ours is x̂ = F(x̂) (to our stopping
    rule: one more step, ``step``, from it).  So |F(x_G) − x̂| ≤ Σ_j |∂F/∂x_j| Δ + ‖Q Ãᵀ‖₂ ‖h‖ + step, with
    Δ = max |x_G − x̂| over the coordinates, ∂F/∂x at x̂ (:meth:`Linearised.sensitivity`: not zero when the
    residuals are not, F' = −Q Σ p_i v_i ∇²f_i), and h the whitened second-order remainders over Δ: Δ²/s²
    for an angle, direction or azimuth, Δ²/(2s) for a distance, s the shortest line at a new point
    (tests/test_textbook.py).  σ̂0/σ0 and Gama's covariance likewise, by their sensitivities times Δ (plus
    ‖h‖/√r for σ̂0: Gama's residuals are its linearised step's; twice that, relative, for σ̂0² Q).  Each adds half a unit of Gama's printed
    digit and the round-off of two float64 solves.
    """
    solution = adjust.solve(problem)
    result = solution.adjustment
    blocks = [block_of(result.adjustment, p, part) for p, part in layout(gama)]
    parts = [part for _, part in layout(gama)]
    ours = to_gama_values(gama, {b: result.value(b) for b in blocks})
    text = printed(gama)
    values = np.array([float(v) for v in text])
    approximate = np.array([float(v) for v in printed(gama, "approximate")])
    delta = float(np.max(np.abs(ours - approximate)))
    at_ours = Linearised(reduced or problem, gama, ours=True)
    at_ours.x0 = np.concatenate([np.atleast_1d(result.value(name)) for name in at_ours.adjustment.columns])
    step = at_ours.step(at_ours.x0)
    d_coordinates, d_ratio, d_cov = at_ours.sensitivity()
    known = {**{k: to_gama(gama, lm.xy) for k, lm in problem.landmarks.items()},
             **{p: to_gama(gama, result.value(b)) for (p, part), b in zip(layout(gama), blocks) if part == "xy"}}
    new = [p for p, part in layout(gama) if part == "xy"]
    shortest = min((np.linalg.norm(known[a] - known[b]) for a in new for b in known if a != b), default=np.inf)
    reach = delta * np.sqrt(2)          # the largest point displacement
    remainders = np.array([(reach ** 2 / (2 * shortest) if s.kind == "distance" else
                            0.0 if s.kind in ("position", "coordinate difference", "height difference", "vector",
                                              "space position") else
                            reach ** 2 / shortest ** 2)
                           / np.sqrt(s.covariance[i, i]) for s in problem.survey for i in range(len(s.values))])
    roundoff = 16 * EPS * step.condition ** 2
    bound = d_coordinates * delta + at_ours.gain * np.linalg.norm(remainders) + step.step + \
        16 * EPS * (step.condition * delta + np.abs(values).max()) + np.array([half_unit(v) for v in text])
    difference = np.abs(ours - values)
    ratio, linearised = 0.0, 0.0
    if step.redundancy:
        printed_ratio = float(gama.sigma_aposteriori) / float(gama.sigma_apriori)
        linearised = np.linalg.norm(remainders) / np.sqrt(step.redundancy)
        ratio_bound = printed_ratio_bound(gama, at_ours.adjustment, step.redundancy) + d_ratio * delta + \
            linearised + roundoff * printed_ratio
        ratio = abs(solution.sigma0_post / solution.sigma0_prior - printed_ratio) / ratio_bound
        linearised = 2 * linearised / printed_ratio if gama.used == "aposteriori" and printed_ratio else 0.0  # σ̂0², rel.
    posterior = gama.used == "aposteriori"
    if reduced is not None:
        cov = step.covariance             # Gama's model (the marks' Jacobian) at our solution: Gama's quirk
    elif posterior and not step.redundancy:
        cov = np.zeros((len(values),) * 2)          # Gama prints σ̂0² Q with σ̂0 = 0
    else:
        cov = to_gama_covariance(gama, np.block([[result.covariance(a, b, posterior=posterior) for b in blocks]
                                                 for a in blocks]), parts)
    n = len(cov)
    diagonal = np.sqrt(np.abs(np.diag(gama.covariance)[:n]))
    worst_cov = 0.0
    for i in range(n):
        for j in range(n):
            if gama.covariance_text[i][j] is not None:
                cov_bound = half_unit(gama.covariance_text[i][j]) + d_cov[i, j] * delta * (1 + reach / shortest) + \
                    (linearised + roundoff) * diagonal[i] * diagonal[j]
                worst_cov = max(worst_cov, abs(cov[i, j] - gama.covariance[i, j]) / cov_bound)
    sources = sorted({info["source"] for sid, info in (solution.initial or {}).items() if sid in gama.adjusted})
    return Converged(float(difference.max()), float((difference / bound).max()), float(ratio), worst_cov,
                     float(np.max(np.abs(values - approximate))), ", ".join(sources))


#: networks whose file differs from another's only in form (no axes-xy: the default "ne", a rotation by 180°
#: of "sw" that leaves every number in Gama's axes as it was; other <parameters>; a DOCTYPE), compared with
#: that one's result
SAME_AS = {"gama-local-nop": "gama-local", "gama-local-par": "gama-local", "gama-local-deprecated": "gama-local"}


def input_axes(name):
    """The axes-xy and angles of a network file (Gama's defaults "ne", "left-handed" where it names none)."""
    root = ElementTree.parse(DATA / f"{name}.gkf").getroot()
    network = next(e for e in root if e.tag.rsplit("}", 1)[-1] == "network")
    return network.get("axes-xy", "ne"), network.get("angles", "left-handed")


#: Gama's XML output tag of each kind of observation it reduces to the marks
REDUCED = {"slope distance": "slope-distance", "zenith angle": "zenith-angle"}


def gama_reduced(problem, xml):
    """The problem as Gama adjusts it: its slope distances and zenith angles reduced to the marks (Gama's
    printed ``<obs>`` values, [m] and [gon]) and without instrument and target heights — Gama adds
    instrument and target heights to the observation (``Observation::reduction``, refined between iterations),
    not to the model, so its Jacobian is the marks' one (None when the network has no such heights)."""
    if not any(s.kind in REDUCED and np.any(s.offsets) for s in problem.survey):
        return None
    root = ElementTree.parse(xml).getroot()
    for element in root.iter():
        element.tag = element.tag.rsplit("}", 1)[-1]
    printed = {}
    for tag in REDUCED.values():
        for obs in root.findall(f"observations/{tag}"):
            key = (tag, _text(obs, "from"), _text(obs, "to"))
            printed.setdefault(key, []).append(float(_text(obs, "obs")))
    survey = []
    for s in problem.survey:
        if s.kind not in REDUCED:
            survey.append(s)
            continue
        key = (REDUCED[s.kind], *s.points[0])
        if not printed.get(key):
            survey.append(s)          # Gama adjusts no observation between held points: none printed
            continue
        value = printed[key].pop(0)
        if s.kind == "zenith angle":
            value = value * np.pi / 200
            value = 2 * np.pi - value if value > np.pi else value
        survey.append(replace(s, values=np.array([value]), mark_heights=None))
    return replace(problem, survey=tuple(survey))


#: networks whose result in the suite counts fewer observations than their .gkf holds: those it leaves out,
#: each (kind, from, to, target height or None: the only one of its kind on that line); compared without them
OTHER_INPUT = {
    # "<!-- blunder -->" precedes a height difference of 1500.025 m that Gama's result does not count (3 h-diffs,
    # 40 equations); it is the second of two on the line 1 → 2, the first 0.061 m
    "bug/tst-tetrahedron-1": [("height difference", "1", "2", "1500.025 m")],
    "bug/tst-tetrahedron-2": [("height difference", "1", "2", "1500.025 m")],
    # a test Gama moved to removed/: its result counts 57 of the 59 zenith angles (not the one between the
    # held 04-1057/1 and 04-1057, nor the one to a target 0.001 m above 04-1125, whose slope distance it keeps)
    **{name: [("zenith angle", "04-1057/1", "04-1057", None), ("zenith angle", "1003", "04-1125", 0.001)]
       for name in ("removed/2.16/zoltan-test_3d_gon", "removed/2.16/zoltan-test_3d_dms")},
}


def without(problem, observations):
    """The problem without the observations (kind, from, to, and the target height, a value "… m", or None)."""
    survey = list(problem.survey)
    for kind, a, b, which in observations:
        match = [s for s in survey if s.kind == kind and s.points == ((a, b),)]
        if isinstance(which, str):
            match = [s for s in match if np.isclose(s.values[0], float(which.split()[0]))]
        elif which is not None:
            match = [s for s in match if s.mark_heights[0][1] == which]
        assert len(match) == 1, (kind, a, b, which)
        survey.remove(match[0])
    return replace(problem, survey=tuple(survey))


def status(name):
    """("refused", message) | ("no result", "") | ("compared", (Agreement, comparison, Gama's model)) of one
    network; "Gama's model" is, where ours differs at convergence and Gama reduced heights above the marks,
    the comparison of Gama's own model (:func:`gama_reduced`) solved here to convergence, else None."""
    try:
        problem = load(name)
    except ProblemError as exc:
        return "refused", str(exc).split(": ", 1)[-1]
    xml = DATA / f"{SAME_AS.get(name, name)}.xml"
    if not xml.exists():
        return "no result", ""
    axes, angles = input_axes(name)
    gama = replace(read_result(xml), axes=axes, angles=angles)
    if name in OTHER_INPUT:
        problem = without(problem, OTHER_INPUT[name])
    reduced = gama_reduced(problem, xml)
    try:
        solved = compare_solution(problem, gama, reduced)
    except SolveError as exc:
        solved = str(exc)
    gama_model = None
    if reduced is not None and not isinstance(solved, str) and not solved.agrees:
        gama_model = compare_solution(reduced, gama, reduced)
    return "compared", (compare_one_step(reduced or problem, gama), solved, gama_model)


def table():
    """The markdown table of docs/validation.md, one row per network."""
    lines = ["| network | one step from Gama's start: max Δ coordinate [m] (/ its bound), Δ(σ̂0/σ0) / bound, "
             "max ΔΣ / bound, r (ours, Gama's) | our converged adjustment: max Δ coordinate [m] (/ its bound), "
             "Δ(σ̂0/σ0) / bound, max ΔΣ / bound; Gama's last step [m] |",
             "|---|---|---|"]
    for name in networks():
        kind, detail = status(name)
        if kind == "refused":
            lines.append(f"| `{name}` | refused: {detail} | |")
        elif kind == "no result":
            lines.append(f"| `{name}` | read and solved; Gama's suite holds no result to compare | |")
        else:
            a, solved, gama_model = detail
            ours = f"cannot solve: {solved}" if isinstance(solved, str) else \
                (f"{solved.largest:.1e} m ({solved.coordinates:.2f}), {solved.ratio:.2f}, {solved.covariance:.2f}; "
                 f"{solved.last_step:.1e} m{'' if solved.agrees else ' **differs**'}")
            if gama_model is not None:
                ours += (f" (Gama's model, its heights reduced to the marks, solved here: {gama_model.largest:.1e} m "
                         f"({gama_model.coordinates:.2f}), {gama_model.ratio:.2f}, {gama_model.covariance:.2f}"
                         f"{'' if gama_model.agrees else ' **differs**'})")
            left = ", ".join(f"the {k} {a} → {b}" for k, a, b, *_ in OTHER_INPUT.get(name, []))
            same = f" (with `{SAME_AS[name]}`'s result)" if name in SAME_AS else \
                f" (without {left}, which Gama's result does not count)" if name in OTHER_INPUT else ""
            lines.append(f"| `{name}`{same} | {a.largest:.1e} m ({a.coordinates:.2f}), {a.ratio:.2f}, "
                         f"{a.covariance:.2f}, r = {a.dof[0]}, {a.dof[1]}"
                         f"{'' if a.agrees else ' **differs**'} | {ours} |")
    return "\n".join(lines)


def quirks():
    """The numbers docs/validation.md gives for Gama's ways (``python tests/gama_suite.py quirks``)."""
    lines = []
    # covariances of vectors read in Gama's printed axes instead of its internal ones
    name = "krumm/3D/Ghilani_GNSS_Baselines"
    problem, gama = load(name), replace(read_result(DATA / f"{name}.xml"), axes=input_axes(name)[0],
                                        angles=input_axes(name)[1])
    flip = np.diag([1.0, -1.0, 1.0])
    printed_axes = replace(problem, survey=tuple(replace(o, covariance=flip @ o.covariance @ flip) for o in problem.survey))
    for label, p in (("internal axes", problem), ("printed axes", printed_axes)):
        step = Linearised(p, gama).step(Linearised(p, gama).x0)
        ratio = float(gama.sigma_aposteriori) / float(gama.sigma_apriori)
        lines.append(f"{name}, vector covariances in Gama's {label}: max |Δ coordinate| "
                     f"{np.abs(step.coordinates - np.array([float(v) for v in printed(gama)])).max():.1e} m, "
                     f"σ̂0/σ0 {step.ratio:.6f} against Gama's {ratio:.6f}")
    # the heights above the marks in the model (ours) or reduced from the observations (Gama's)
    name = "sim/from-to-dh"
    problem, gama = load(name), replace(read_result(DATA / f"{name}.xml"), axes=input_axes(name)[0],
                                        angles=input_axes(name)[1])
    ours = Linearised(problem, gama).step(Linearised(problem, gama).x0).covariance
    n = len(ours)
    difference = np.abs(ours - gama.covariance[:n, :n])
    scale = np.sqrt(np.outer(np.diag(gama.covariance)[:n], np.diag(gama.covariance)[:n]))
    lines.append(f"{name}, our model of the heights one step from Gama's start: max |ΔΣ| {difference.max():.1e} mm² "
                 f"({(difference / scale).max():.0e} of σ_i σ_j), {compare_one_step(problem, gama).covariance:.0f} "
                 f"times its bound")
    for name in ("removed/2.16/zoltan-test_3d_gon",):
        problem = without(load(name), OTHER_INPUT[name])
        gama = read_result(DATA / f"{name}.xml")
        solution = adjust.solve(problem)
        lines.append(f"{name}: σ̂0/σ0 {solution.sigma0_post / solution.sigma0_prior:.3f} here, Gama's "
                     f"{float(gama.sigma_aposteriori) / float(gama.sigma_apriori):.3f}")
    return "\n".join(lines)


if __name__ == "__main__":
    sys.stdout.write((quirks() if sys.argv[1:] == ["quirks"] else table()) + "\n")
