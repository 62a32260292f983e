"""Report of a :class:`~adjust.location.solution.Solution`, laid out like survey-adjustment listings.

One layout, three renderings: :func:`render_text` (``adjust solve``, fixed-width
columns), :func:`render_markdown` (GitHub tables, ``--format markdown``) and
:func:`render_html` (the notebook summary, ``Solution._repr_html_``, and the full report in
:func:`render_document`, the self-contained page of ``--format html``).  The
layout is a list of sections: the answer (:mod:`adjust.output.answer`: where, how sure, which
way the camera looked, a map link), a header of key/value lines (the problem, the
model, the size, convergence, σ0, the global test and data snooping), then the
parameters (stations with σ and ellipse, cameras, instruments), the
observations (residual, redundancy number, w, flag), the landmarks and the
warnings.  Empty sections are left out.

Angles of survey observations are listed in their declared unit, but their σ,
residual v and MDB in the unit's small unit: cc (10⁻⁴ gon), arc-seconds
(1/3600°) or µrad, 0.1 of it printed — the 4 decimals of the declared unit
would show a 0.0025 gon σ as two digits.  The JSON keeps the declared unit.
"""

from __future__ import annotations

import html
import re
from dataclasses import dataclass, field

import numpy as np

from adjust.about import made_by_text
from adjust.output.answer import answer_pairs
from adjust.problem.text import visible

__all__ = ["render_text", "render_markdown", "render_html", "render_document", "map_figure_svg", "sections",
           "CSS"]

#: small unit of each angle unit, and its size in that small unit
SMALL_UNITS = {"gon": ("cc", 1e4), "deg": ("″", 3600.0), "rad": ("µrad", 1e6)}
KEY_WIDTH = 14


@dataclass
class Table:
    """Columns (name, right-aligned?) and rows of already-formatted cells."""

    columns: list
    rows: list = field(default_factory=list)


@dataclass
class Section:
    """A titled part of the report: a caption, optionally key/value pairs or a table, then notes."""

    title: str
    caption: str = ""
    pairs: list = field(default_factory=list)
    table: Table | None = None
    notes: list = field(default_factory=list)


def _fmt(value, spec):
    """Format a number; None as a dash, and no "-0.0000" for a value that rounds to zero."""
    if value is None:
        return "—"
    text = format(value, spec)
    return format(0.0, spec) if float(text) == 0 else text


def _where(test):
    """'photo p L4' for an observation, 'landmark:L4.x' for a map coordinate (its label says it all)."""
    if test.group.startswith("prior:"):
        return test.label
    return f"{test.group.split(':', 1)[-1]} {test.label}"


def _plural(n, word):
    return f"{n} {word}{'' if n == 1 else 's'}"


def model_description(solution):
    """What model the observations use: 'photos: collinearity; survey: direction, distance'."""
    if solution.method == "closed-form":
        return "Chasles conics (closed form, one projective photo)"
    parts = []
    if solution.problem.photos:
        parts.append(f"photos: {solution.model}")
    kinds = list(dict.fromkeys(obs.kind for obs in solution.problem.survey))
    if kinds:
        parts.append(f"survey observations: {', '.join(kinds)} (models.survey)")
    return "; ".join(parts) or solution.model


# ------------------------------------------------------------------ sections
def _header(solution):
    problem = solution.problem
    stochastic = sum(1 for lm in problem.landmarks.values() if not lm.fixed)
    contents = [_plural(len(problem.photos), "photo")] if problem.photos else []
    defaults = sum(1 for lm in problem.landmarks.values() if lm.sigma_default)
    contents.append(f"{_plural(len(problem.landmarks), 'landmark')} ({stochastic} with a σ"
                    + (f", {defaults} of them the default)" if defaults else ")"))
    if problem.survey:
        contents.append(_plural(sum(len(o.values) for o in problem.survey), "survey observation"))
    pairs = [("problem", f"{problem.source}: {', '.join(contents)}"),
             ("method", "Gauss-Markov adjustment" if solution.method == "adjustment"
              else "closed form (intersection of two Chasles conics)"),
             ("model", model_description(solution))]
    pairs.append(("made by", made_by_text(solution.made_by, problem.source_sha256)))
    if solution.adjustment is not None:
        engine = solution.adjustment.adjustment
        priors = "map coordinates with a σ included" if problem.photos else "coordinates with a σ included"
        pairs.append(("size", f"n = {engine.n_observations} observations ({priors}), "
                              f"u = {engine.n_parameters} unknowns"))
    pairs.append(("converged", f"{'yes' if solution.converged else 'NO'} after {solution.iterations} "
                               f"iteration(s): {solution.message}"))
    pairs.append(("redundancy", f"r = {solution.redundancy}"))
    pairs.append(("sigma0", f"a priori {solution.sigma0_prior:g}, a posteriori "
                            f"{_fmt(solution.sigma0_post, '.4f') if solution.sigma0_post is not None else '— (r = 0)'}"))
    if solution.adjustment is not None:
        omega = solution.adjustment.weighted_sum_of_squares
        pairs.append(("vᵀPv", f"{omega:.6g}" if solution.redundancy > 0 else f"0 (r = 0; {omega:.1g} from rounding)"))
    test = solution.global_test
    if test is not None:
        verdict = "passed" if test.passed else "REJECTED"
        pairs.append(("global test", f"σ̂0²/σ0² = {test.statistic:.4f} in [{test.lower:.4f}, {test.upper:.4f}] "
                                     f"(χ², r = {test.dof}, α = {test.alpha:g}): {verdict}"))
    elif solution.method == "adjustment":
        pairs.append(("global test", "— (r = 0: nothing to test)"))
    if solution.diagnostics is not None:
        d = solution.diagnostics
        flagged = d.flagged
        pairs.append(("data snooping", f"α0 = {d.alpha0:g}, β0 = {d.beta0:g}: critical |w| {d.critical_value:.2f}, "
                                       f"δ0 = {d.noncentrality:.2f}; " + (
                                           f"FLAGGED {_where(flagged)} (w = {flagged.w:.2f}, "
                                           f"estimated error {flagged.estimated_error:.3g})" if flagged
                                           else "nothing flagged")))
        others = d.alternatives(flagged) if flagged else []
        if others:
            pairs.append(("", "the data cannot tell it from: " + ", ".join(_where(t) for t in others)))
    if solution.robust is not None:
        r = solution.robust
        pairs.append(("robust", f"{r['estimator']} reweighting, {r['iterations']} iteration(s), robust scale "
                                f"{r['scale']:.3f}, {r['rejected']} observation(s) rejected; weights in the "
                                f"observation table"))
    return Section("", pairs=pairs)


def _variance_components(solution):
    table = Table([("group", False), ("factor", True), ("σ", True), ("r_k", True), ("", False)])
    for name, c in (solution.variance_components or {}).items():
        if c.estimated:
            table.rows.append([name, f"{c.factor:.4f}", f"{c.sigma:.4f}", f"{c.redundancy:.2f}", ""])
        else:
            table.rows.append([name, "1 (held)", "—", f"{c.redundancy:.2f}", "not estimable"])
    return Section("Variance components", "Förstner: factor of the a-priori Σ of each group", table=table)


def _cov_text(cov):
    """Var(x), Var(y), Cov(x,y), trace; exponent notation when every entry is below 0.01 m²."""
    spec = ".3e" if np.max(np.abs(cov)) < 0.01 else ".3f"
    return (f"Var(x) {_fmt(cov[0, 0], spec)}  Var(y) {_fmt(cov[1, 1], spec)}  Cov(x,y) {_fmt(cov[0, 1], spec)}  "
            f"trace {_fmt(np.trace(cov), spec)}")


def _stations(solution):
    table = Table([("id", False), ("x", True), ("y", True), ("σx", True), ("σy", True), ("a", True), ("b", True),
                   ("angle°", True)])
    notes = []
    for sid, st in solution.stations.items():
        e = st.ellipse
        sx, sy = st.sigma
        table.rows.append([sid, f"{st.xy[0]:.3f}", f"{st.xy[1]:.3f}", f"{sx:.3f}", f"{sy:.3f}",
                           f"{e['semi_major']:.3f}", f"{e['semi_minor']:.3f}", f"{e['angle_deg']:.2f}"])
        name = getattr(solution.problem.stations.get(sid), "name", "")
        if name:
            notes.append(f"{sid:<10} {name}")
        notes.append(f"{sid:<10} {_cov_text(st.covariance)}")
        if st.z is not None:
            notes.append(f"{'':<10} height z {st.z:.3f} ± {st.sigma_z:.3f}" + (" (fixed)" if st.sigma_z == 0 else ""))
        ec = st.ellipse_confidence
        notes.append(f"{'':<10} {st.confidence:.0%} ellipse (χ²₂): a {ec['semi_major']:.3f}  b {ec['semi_minor']:.3f}")
        if st.covariance_posterior is not None:
            ep, ecp = st.ellipse_posterior, st.ellipse_confidence_posterior
            notes.append(f"{'':<10} a posteriori (σ̂0²·Q): σx {np.sqrt(st.covariance_posterior[0, 0]):.3f}  "
                         f"σy {np.sqrt(st.covariance_posterior[1, 1]):.3f}  a {ep['semi_major']:.3f}  "
                         f"b {ep['semi_minor']:.3f};  {st.confidence:.0%} (F₂,{st.dof}): "
                         f"a {ecp['semi_major']:.3f}  b {ecp['semi_minor']:.3f}")
    return Section("Stations [m]", "σ, ellipse: 1σ, a priori σ0²·Q; major-axis angle ccw from +x",
                   table=table, notes=notes)


def _heights(solution):
    """The points seen only in height (levelling): z, σ a priori and a posteriori, status."""
    table = Table([("id", False), ("z", True), ("σz", True), ("σz post", True), ("status", False)])
    for pid, h in solution.heights.items():
        table.rows.append([pid, f"{h.z:.4f}", f"{h.sigma:.4f}", "—" if h.sigma_post is None else f"{h.sigma_post:.4f}",
                           h.status])
    return Section("Heights [m]", "points seen only in height; σ a priori σ0²·Q, a posteriori σ̂0²·Q", table=table)


def _georeference(solution):
    """Where the plane is on the Earth, and each station in the input CRS (adjust.problem.crs)."""
    if solution.problem.georeference is None:
        return Section("Georeference")
    g = solution.georeference
    notes = [f"{g['projection']} ({g['ellipsoid']})",
             f"scale error |k − 1| ≤ {g['scale_error']:.2g} at the landmarks; σ are metres on the ground"]
    geographic = g["crs"] == "EPSG:4326"
    for sid, st in g["stations"].items():
        x, y = st["xy_crs"]
        where = f"lon {x:.8f}° lat {y:.8f}°" if geographic else f"{x:.3f} {y:.3f}"
        bound = st["projection_shift_bound_m"]
        notes.append(f"{sid:<10} {where} (in {g['crs']}); lon/lat WGS 84 {st['lonlat'][0]:.8f}, "
                     f"{st['lonlat'][1]:.8f}")
        notes.append(f"{'':<10} k = {st['scale_factor']:.9f}, convergence {st['convergence_deg']:+.5f}°; "
                     f"rays bent by ≤ {st['ray_distortion_rad']:.2g} rad (arc-to-chord), station moved by the "
                     f"plane ≤ {'—' if bound is None else format(bound, '.2g')} m")
    return Section("Georeference", f"input CRS {g['crs']}; solved in the local conformal plane", notes=notes)


def _photos(solution):
    table = Table([("photo", False), ("station", False), ("camera", False), ("parameter", False), ("value", True),
                   ("σ", True), ("status", False)])
    notes = [f"{photo.id}: {photo.name}" for photo in solution.problem.photos if photo.name]
    for pid, photo in solution.photos.items():
        for name, p in photo["parameters"].items():
            status = {"fixed": "fixed", "derived": "derived from the station; not adjusted",
                      "stochastic": "prior"}.get(p["status"], "")
            table.rows.append([pid, photo["station"], photo["camera"], name, f"{p['value']:.4f}",
                               _fmt(p["sigma"], ".4f"), status])
    return Section("Photos", "cameras; σ a priori", table=table, notes=notes)


def _exif(solution, found):
    """What each photo's EXIF said (:mod:`adjust.problem.exif`), beside what the solution found."""
    notes = []
    for photo in solution.problem.photos:
        use = photo.exif
        if use is None:
            continue
        info = use.info
        notes.append(f"{photo.id}: {info.path} ({info.width} × {info.height} px, orientation {info.orientation})")
        if info.principal_distance is not None:
            point = "u0 = W/2, v0 = H/2" if photo.camera == "frame" else "u0 = W/2"
            how = (f"used as priors: c ± its σ, {point} ± {use.principal_point_sigma:g} px, all estimated"
                   if use.calibrated else "offered: camera = \"calibrated\" would use them")
            notes.append(f"  {info.principal_distance_source} → c = {info.principal_distance:.1f} ± "
                         f"{info.principal_distance_sigma:.1f} px, u0 = {info.principal_point:g} px; {how}")
        if info.image_direction_deg is not None:
            directions = [d for st in found.stations for d in st.directions if d.photo == photo.id]
            versus = f"; the solution's optical axis {directions[0].bearing_deg:.1f}°" if directions else ""
            notes.append(f"  GPSImgDirection {info.image_direction_deg:.1f}° "
                         f"({ {'T': 'true', 'M': 'magnetic'}.get(info.image_direction_ref, 'unstated')} north){versus}")
        if info.has_gps:
            notes.append(f"  GPS lat {info.lat:.6f}°, lon {info.lon:.6f}°, σ {use.gps_sigma_m:g} m "
                         f"({use.gps_sigma_source}): " + ("a prior of the station (a [[positions]] fix)" if use.prior
                                                          else "a check beside the answer"))
    return Section("EXIF", "the photos' own tags", notes=notes)


def _instruments(solution):
    table = Table([("instrument", False), ("parameter", False), ("value", True), ("σ", True), ("status", False)])
    for iid, parameters in solution.instruments.items():
        for name, p in parameters.items():
            table.rows.append([iid, name, f"{p['value']:.8g}", _fmt(p["sigma"], ".3g"),
                               "fixed" if p["status"] == "fixed" else ""])
    return Section("Distance instruments", "d = scale·|B − A| + constant; σ a priori", table=table)


def _observation_cells(obs):
    """(source, which, observed, unit, σ, v, MDB) of one observation, each in its unit."""
    mdb = obs.mdb
    if obs.points is not None:      # survey observations: kind, the points, the declared unit
        which = "→".join(obs.points) + (f" {obs.axis}" if obs.axis is not None else "")
        unit = obs.unit
        if unit in SMALL_UNITS:
            small, scale = SMALL_UNITS[unit]
            return (obs.kind, which, f"{obs.value:.{7 if unit == 'rad' else 5}f}", f"{unit} ({small})",
                    f"{obs.sigma * scale:.1f}", _fmt(obs.residual * scale, ".1f"),
                    _fmt(None if mdb is None else mdb * scale, ".1f"))
        return (obs.kind, which, f"{obs.value:.4f}", unit, f"{obs.sigma:.4g}", _fmt(obs.residual, ".4f"),
                _fmt(mdb, ".4g"))
    which = ",".join(obs.landmarks) if obs.landmarks is not None else obs.landmark
    if obs.kind == "cross_ratio":    # dimensionless, near 1: more digits
        return (obs.photo, which, f"{obs.value:.7f}", "1", f"{obs.sigma:.4g}",
                _fmt(obs.residual, ".3e"), _fmt(mdb, ".4g"))
    return (obs.photo, which + (" (v)" if obs.axis == "v" else ""), f"{obs.value:.4f}", "image",
            f"{obs.sigma:.4g}", _fmt(obs.residual, ".4f"), _fmt(mdb, ".4g"))


def _flag(obs):
    if obs.flagged:
        return "FLAGGED"
    if obs.uncontrolled:
        return "uncontrolled"
    if obs.weight == 0:
        return "rejected"
    return ""


def _observations(solution):
    weights = solution.robust is not None
    table = Table([("from", False), ("observation", False), ("observed", True), ("unit", False), ("σ", True),
                   ("v", True), ("r_i", True), ("w", True), ("MDB", True)]
                  + ([("weight", True)] if weights else []) + [("flag", False)])
    for obs in solution.observations:
        source, which, observed, unit, sigma, v, mdb = _observation_cells(obs)
        w = "—" if obs.w is None or obs.uncontrolled else f"{obs.w:.2f}"
        table.rows.append([source, which, observed, unit, sigma, v, _fmt(obs.redundancy_number, ".3f"), w, mdb]
                          + ([f"{obs.weight:.3f}"] if weights else []) + [_flag(obs)])
    notes = ["v = adjusted − observed; r_i redundancy number; w normalised residual; MDB minimal detectable bias",
             "flag: FLAGGED by data snooping; uncontrolled (r_i ≈ 0: no test); rejected (robust weight 0)"]
    if any(obs.unit in SMALL_UNITS for obs in solution.observations):
        notes.append("angles: the observed value in the declared unit, σ, v and MDB in its small unit (in "
                     "brackets): cc = 1e-4 gon, ″ = 1/3600°, µrad = 1e-6 rad")
    return Section("Observations", table=table, notes=notes)


def _landmarks(solution):
    heights = any(lm.z is not None for lm in solution.landmark_estimates.values())
    names = {lid: getattr(solution.problem.landmarks.get(lid), "name", "") for lid in solution.landmark_estimates}
    named = any(names.values())
    table = Table([("id", False), ("x", True), ("y", True), ("vx", True), ("vy", True)]
                  + ([("z", True), ("vz", True)] if heights else []) + [("status", False)]
                  + ([("name", False)] if named else []))
    for lid, lm in solution.landmark_estimates.items():
        v = (None, None) if lm.residual is None else [float(r) for r in lm.residual]
        row = [lid, f"{lm.xy[0]:.3f}", f"{lm.xy[1]:.3f}", _fmt(v[0], ".3f"), _fmt(v[1], ".3f")]
        if heights:
            row += ([f"{lm.z:.3f}", _fmt(lm.z - lm.given_z, ".3f")] if lm.z is not None else ["—", "—"])
        table.rows.append(row + [lm.status] + ([names[lid]] if named else []))
    return Section("Landmarks [m]", "adjusted; v = adjusted − given", table=table)


def _closed_form(solution):
    cf = solution.closed_form
    if cf is None:
        return Section("Closed form")
    labels = ", ".join(f"{k}={v}" for k, v in cf["labels"].items())
    return Section("Closed form", notes=[f"{labels};  r = {cf['r']:.6f}, s = {cf['s']:.6f};  h = {cf['h']:.6g}, "
                                         f"j = {cf['j']:.6g}, k = {cf['k']:.6g}, det M = {cf['det_M']:.6g}"])


def _answer(found):
    """The answer first (:mod:`adjust.output.answer`): where, how sure, which way, a link."""
    return Section("Answer", "bearings clockwise from north; the photo's is its optical axis",
                   pairs=answer_pairs(found))


def sections(solution, found):
    """The report's non-empty sections, in order: the answer (``found``, the solution's
    :class:`~adjust.output.answer.Answer`), header, parameters, observations, landmarks, warnings."""
    parts = [_answer(found), _header(solution), _variance_components(solution), _stations(solution),
             _heights(solution), _georeference(solution), _photos(solution), _exif(solution, found), _instruments(solution),
             _observations(solution), _landmarks(solution), _closed_form(solution),
             Section("Warnings", notes=[f"WARNING: {w}" for w in solution.warnings])]
    return [s for s in parts if s.pairs or s.notes or (s.table is not None and s.table.rows)]


def _title(solution):
    return f"adjust — {solution.title or solution.problem.source}"


# ---------------------------------------------------------------- renderings
def _text_table(table):
    cells = [[name for name, _ in table.columns]] + table.rows
    widths = [max(len(row[j]) for row in cells) for j in range(len(table.columns))]
    lines = []
    for row in cells:
        text = "  ".join(cell.rjust(w) if right else cell.ljust(w)
                        for cell, w, (_, right) in zip(row, widths, table.columns))
        lines.append("  " + text.rstrip())
    return lines


def render_text(solution, found):
    """The report printed by ``adjust solve`` (fixed-width columns)."""
    title = _title(solution)
    lines = [title, "=" * min(78, len(title))]
    for section in sections(solution, found):
        lines.append("")
        if section.title:
            lines.append(section.title + (f"   ({section.caption})" if section.caption else ""))
        lines += [f"{key:<{KEY_WIDTH}}{value}" for key, value in section.pairs]
        if section.table is not None:
            lines += _text_table(section.table)
        indent = "" if section.title == "Warnings" else "  "
        lines += [indent + note for note in section.notes]
    return visible("\n".join(lines) + "\n", keep="\n")     # a file name may hold what no problem text may


#: what Markdown would read as markup in a text: backslash-escaped (emphasis, code spans, table cells, the
#: "](" and "][" of links); < > & as entities (no raw HTML, no autolink)
_MARKDOWN = re.compile(r"[\\`*_|<>&]|\](?=[(\[])")
_ENTITIES = {"<": "&lt;", ">": "&gt;", "&": "&amp;"}


def _md_cell(text):
    """A text as Markdown shows it literally: no emphasis, link, image, code span, table break or raw HTML."""
    return _MARKDOWN.sub(lambda m: _ENTITIES.get(m.group(), "\\" + m.group()), visible(text))


def _md_table(columns, rows, bold_first=False):
    """A GitHub table of text cells (escaped); ``bold_first``: the first column's non-empty cells in bold."""
    def cell(text, j):
        return f"**{_md_cell(text)}**" if bold_first and j == 0 and text else _md_cell(text)

    lines = ["| " + " | ".join(_md_cell(name) for name, _ in columns) + " |",
             "|" + "|".join("---:" if right else ":---" for _, right in columns) + "|"]
    lines += ["| " + " | ".join(cell(c, j) for j, c in enumerate(row)) + " |" for row in rows]
    return lines


def render_markdown(solution, found):
    """The report as Markdown: headings and GitHub tables (``adjust solve --format markdown``)."""
    lines = [f"# {_md_cell(_title(solution))}"]
    for section in sections(solution, found):
        lines.append("")
        if section.title:
            lines += [f"## {_md_cell(section.title)}", ""]
        if section.caption:
            lines += [_md_cell(section.caption), ""]
        if section.pairs:
            lines += _md_table([("", False), ("", False)], [[k, v] for k, v in section.pairs], bold_first=True)
        if section.table is not None:
            lines += _md_table(section.table.columns, section.table.rows)
        if section.notes:
            if section.pairs or section.table is not None:
                lines.append("")
            # a note that starts with a blank continues the one before (a station's further lines)
            lines += [f"{'  ' if note.startswith(' ') else ''}- {_md_cell(note.strip())}" for note in section.notes]
    return "\n".join(lines) + "\n"


#: the style of the HTML report and of the notebook summary (scoped to .adjust-report); @media print for paper
CSS = """\
.adjust-report { font-family: system-ui, -apple-system, "Segoe UI", Roboto, sans-serif; font-size: 14px;
  line-height: 1.4; color: #1b1f24; max-width: 72rem; }
.adjust-report h1 { font-size: 1.4em; margin: 0.2em 0 0.6em; }
.adjust-report h2 { font-size: 1.1em; margin: 1.4em 0 0.3em; border-bottom: 1px solid #d0d7de; }
.adjust-report .caption { color: #57606a; margin: 0 0 0.4em; }
.adjust-report table { border-collapse: collapse; margin: 0.3em 0; font-variant-numeric: tabular-nums; }
.adjust-report th, .adjust-report td { padding: 0.15em 0.7em; border-bottom: 1px solid #eaeef2; vertical-align: top; }
.adjust-report th { background: #f6f8fa; font-weight: 600; }
.adjust-report table.pairs td:first-child { font-weight: 600; white-space: nowrap; }
.adjust-report ul.notes { margin: 0.3em 0; padding-left: 1.2em; font-family: ui-monospace, Menlo, Consolas, monospace;
  font-size: 0.9em; white-space: pre-wrap; }
.adjust-report .warnings li { color: #9a3412; }
.adjust-report figure { margin: 1em 0; }
.adjust-report figure img { max-width: 100%; height: auto; border: 1px solid #d0d7de; }
.adjust-report figcaption { color: #57606a; font-size: 0.9em; }
@media print {
  .adjust-report { font-size: 9pt; max-width: none; }
  .adjust-report h2 { break-after: avoid; }
  .adjust-report tr, .adjust-report figure { break-inside: avoid; }
  .adjust-report figure img { max-height: 24cm; border: none; }
}
"""


def _html(text):
    """A text escaped for HTML, the characters no text may hold made visible (:func:`visible`)."""
    return html.escape(visible(text))


def _html_table(columns, rows, css_class=None):
    head = "".join(f"<th style='text-align:{'right' if right else 'left'}'>{_html(name)}</th>"
                   for name, right in columns)
    body = "".join("<tr>" + "".join(f"<td style='text-align:{'right' if right else 'left'}'>{_html(cell)}</td>"
                                    for cell, (_, right) in zip(row, columns)) + "</tr>" for row in rows)
    head = f"<thead><tr>{head}</tr></thead>" if any(name for name, _ in columns) else ""
    attribute = f" class='{css_class}'" if css_class else ""
    return f"<table{attribute}>{head}<tbody>{body}</tbody></table>"


def _html_section(section):
    parts = []
    if section.title:
        parts.append(f"<h2>{_html(section.title)}</h2>")
    if section.caption:
        parts.append(f"<p class='caption'>{_html(section.caption)}</p>")
    if section.pairs:
        parts.append(_html_table([("", False), ("", False)], section.pairs, "pairs"))
    if section.table is not None:
        parts.append(_html_table(section.table.columns, section.table.rows))
    if section.notes:
        kind = "warnings" if section.title == "Warnings" else "notes"
        parts.append(f"<ul class='{kind}'>" + "".join(f"<li>{_html(n.strip())}</li>" for n in section.notes)
                     + "</ul>")
    return "".join(parts)


def render_html(solution, found, full=False):
    """The report as an HTML fragment in a ``div.adjust-report`` with its style (text escaped).

    ``full=False`` (the notebook summary, ``Solution._repr_html_``): the header, the stations and the
    warnings; ``full=True``: every section, as the text report.
    """
    parts = [f"<div class='adjust-report'><style>{CSS}</style><h1>{_html(_title(solution))}</h1>"]
    for section in sections(solution, found):
        if full or section.pairs or section.title in ("Stations [m]", "Warnings"):
            parts.append(_html_section(section))
    if not full:
        parts.append(f"<p>{len(solution.observations)} observations: <code>solution.summary()</code> for the full "
                     f"report</p>")
    parts.append("</div>")
    return "".join(parts)


def map_figure_svg(solution):
    """The map of :meth:`Solution.plot` as SVG text (the figure is closed after)."""
    import io

    import matplotlib.pyplot as plt
    figure = solution.plot().figure
    try:
        buffer = io.BytesIO()
        figure.savefig(buffer, format="svg", bbox_inches="tight")
    finally:
        plt.close(figure)
    return buffer.getvalue().decode("utf-8")


def render_document(solution, found, figure=True):
    """A self-contained HTML page of the full report (``adjust solve --format html``).

    Inline CSS (:data:`CSS`, with a print layout) and, with ``figure``, the map embedded as an SVG
    ``data:`` URI: the file opens and prints anywhere, with nothing fetched.
    """
    import base64
    body = render_html(solution, found, full=True)
    if figure and solution.in_plane:
        svg = base64.b64encode(map_figure_svg(solution).encode("utf-8")).decode("ascii")
        body = body.removesuffix("</div>") + (
            "<h2>Map</h2><figure><img alt='map: landmarks, rays, station and its ellipses' "
            f"src='data:image/svg+xml;base64,{svg}'><figcaption>landmarks, rays, the station with its "
            "1σ and confidence ellipses (a priori)</figcaption></figure></div>")
    return ("<!DOCTYPE html>\n<html lang='en'><head><meta charset='utf-8'>"
            "<meta name='viewport' content='width=device-width, initial-scale=1'>"
            f"<title>{_html(_title(solution))}</title>"
            "<style>body { margin: 1.5rem; background: #fff; } @page { margin: 1.5cm; }</style></head>"
            f"<body>{body}</body></html>\n")
