"""Command line: ``adjust solve FILE [--method …] [--model …] [--backend …] [--json OUT]``,
``adjust design FILE --choose K``, ``adjust simulate FILE --runs N``, ``adjust batch FILES… --out DIR``,
``adjust pick PHOTO --out OUT``, ``adjust exif PHOTO [--json OUT]``, ``adjust serve [--port P] [--tiles URL]``.

Thin: it parses arguments and calls the public API.  Exit status 0 on success,
2 for bad input (:class:`~adjust.errors.ProblemError`, unusable arguments or
output path), 3 when the problem cannot be solved
(:class:`~adjust.errors.SolveError`); errors are one line on stderr.
"""

from __future__ import annotations

import argparse
import logging
import os
import sys
import time
import warnings
from contextlib import contextmanager

import numpy as np

from adjust import __version__
from adjust.engine.backends import BACKENDS
from adjust.engine.adjustment import LINEAR_SOLVERS, SPARSE_THRESHOLD
from adjust.batch.design import OBJECTIVES, rank_subsets
import adjust.about as about
from adjust.errors import ProblemError, SolveError, exit_status, one_line
from adjust.output.files import FIGURE_SUFFIXES, check_output, check_outputs, json_text, staged, write_json
from adjust.problem.text import visible
from adjust.location.solver import METHODS, MODELS, solve
from adjust.location.stack import kernel_engine
from adjust.problem.dem import DEM_SIGMA_M
from adjust.problem.file import load
from adjust.stats.robust import ESTIMATORS
from adjust.models.stereo import STRATEGIES, precision_table

__all__ = ["main"]

log = logging.getLogger(__name__)


class _Parser(argparse.ArgumentParser):
    def error(self, message):
        self.exit(2, f"adjust: error: {message}\n")


class _Formatter(argparse.HelpFormatter):
    """argparse's help, with a text of several lines (the exit statuses) kept as written."""

    def _fill_text(self, text, width, indent):
        if "\n" in text:
            return "".join(indent + line for line in text.splitlines(keepends=True))
        return super()._fill_text(text, width, indent)


class _Subparser(_Parser):
    """A command's parser: its ``--help`` ends with the exit statuses too."""

    def __init__(self, *args, **kwargs):
        kwargs.setdefault("epilog", EXIT_STATUSES)
        kwargs.setdefault("formatter_class", _Formatter)
        super().__init__(*args, **kwargs)


#: the exit statuses of every command, as ``adjust --help`` lists them (docs/usage.md)
EXIT_STATUSES = """exit status:
  0    done (solved, written)
  1    an internal error of this program (please report it with the input)
  2    bad input: a file, a field, an argument, an output path; an input that is no regular file
  3    well-formed but not solvable (degenerate geometry, singular normal matrix, no convergence)
  130  interrupted (Ctrl-C)
  141  the reader of the standard output went away (| head)
errors are one line on stderr; "python -m adjust" is the same command"""


def _quiet(parser, what):
    parser.add_argument("-q", "--quiet", action="store_true", help=f"do not print {what}")


def _verbose(parser):
    parser.add_argument("-v", "--verbose", action="store_true",
                        help="say on stderr what runs and how long it takes (which solver, files read and written)")


def _log_level(args):
    """What of the ``adjust`` loggers reaches stderr: nothing with --quiet; with --verbose every detail (DEBUG);
    else the notes (INFO: compiling the kernels, starting a cluster) when stderr is a terminal."""
    if getattr(args, "quiet", False):
        return None
    if getattr(args, "verbose", False) and args.command != "serve":     # serve's --verbose logs its requests
        return logging.DEBUG
    return logging.INFO if sys.stderr.isatty() else None


@contextmanager
def _logging_to_stderr(level):
    """The ``adjust`` loggers' records at ``level`` and above as ``adjust: …`` lines on stderr, for one command."""
    if level is None:
        yield
        return
    logger = logging.getLogger("adjust")
    handler = logging.StreamHandler(sys.stderr)
    handler.setFormatter(logging.Formatter("adjust: %(message)s"))
    handler.setLevel(level)
    old_level, old_propagate = logger.level, logger.propagate
    logger.addHandler(handler)
    logger.setLevel(level)
    logger.propagate = False
    try:
        yield
    finally:
        logger.removeHandler(handler)
        logger.setLevel(old_level)
        logger.propagate = old_propagate


def _parser():
    parser = _Parser(prog="adjust", description="Least-squares location of the station of a photograph.",
                     epilog=EXIT_STATUSES, formatter_class=_Formatter)
    parser.add_argument("--version", action="version", version=f"adjust {__version__}")
    commands = parser.add_subparsers(dest="command", required=True, parser_class=_Subparser)
    p = commands.add_parser("solve", help="locate the station(s) of a problem file",
                            description="Solve a problem file (TOML, JSON or GNU Gama's .gkf) and print a report.")
    p.add_argument("file", help="problem file (.toml, .json or .gkf; - reads TOML or JSON from the standard input)")
    p.add_argument("--method", choices=METHODS, default="adjustment",
                   help="Gauss-Markov adjustment (default) or the article's closed form")
    p.add_argument("--model", choices=MODELS, default="collinearity",
                   help="functional model of the adjustment (default: collinearity)")
    p.add_argument("--json", metavar="OUT", help="write the result as JSON (atomically; - the standard output, "
                                                 "instead of the report)")
    p.add_argument("--alpha", type=float, default=0.05, help="significance level of the global test (0.05)")
    p.add_argument("--alpha0", type=float, default=0.001,
                   help="significance level of data snooping, per observation (0.001)")
    p.add_argument("--beta0", type=float, default=0.80, help="power of data snooping, for the MDB (0.80)")
    p.add_argument("--confidence", type=float, default=0.95, help="probability of the confidence ellipses (0.95)")
    p.add_argument("--vce", action="store_true",
                   help="estimate variance components (each photo's image coordinates, the map coordinates)")
    p.add_argument("--robust", choices=sorted(ESTIMATORS),
                   help="robust adjustment by reweighting: huber, or the redescending tukey")
    p.add_argument("--backend", choices=sorted(BACKENDS), default="gauss-newton",
                   help="solver: gauss-newton (default) or ceres (Ceres Solver via pyceres, for cross-checking)")
    p.add_argument("--linear-solver", choices=LINEAR_SOLVERS, default="auto",
                   help="normal equations: dense, schur (sparse, landmarks eliminated), or sparse (a sparse "
                        "Cholesky of the whole matrix, with the optional chompack); auto (default) takes a sparse "
                        f"path above {SPARSE_THRESHOLD} unknowns")
    p.add_argument("--max-sight", type=float, default=100.0, metavar="KM",
                   help="warn when a station lies farther than this from its nearest landmark (100 km)")
    p.add_argument("-q", "--quiet", action="store_true", help="do not print the report (nor the progress line)")
    _verbose(p)
    p.add_argument("--format", choices=("text", "markdown", "html", "json"), default="text",
                   help="what is printed: the text report (default), the report as Markdown, as a self-contained "
                        "HTML page with the map, or the JSON document")
    p.add_argument("--plot", metavar="OUT", help="draw the map: landmarks, rays, ellipses, glòbul, Chasles conics "
                                                 "(.png, .svg, .pdf)")
    p.add_argument("--plot-residuals", metavar="OUT", help="draw the image residuals of each photo (.png, .svg, .pdf)")
    p.add_argument("--geojson", metavar="OUT", help="write stations, ellipses, views, rays and landmarks as GeoJSON "
                                                    "(RFC 7946, flat properties; needs crs or lonlat in the problem)")
    p.add_argument("--kml", metavar="OUT", help="write the same as KML for Google Earth (a folder for each)")
    p.add_argument("--kmz", metavar="OUT", help="write the KML with each photo that names its image (exif = …) "
                                                "hung in Google Earth at its solved camera (a PhotoOverlay), "
                                                "the images inside")
    q = commands.add_parser("stereo-precision", help="expected precision of a normal-case stereo model",
                            description="σx, σy, σz of a normal-case stereo pair for each photo scale "
                                        "(Casella 2013, Esempi 1–3).")
    q.add_argument("--focal-mm", type=float, required=True, help="principal distance c [mm]")
    q.add_argument("--overlap", type=float, default=0.6, help="forward overlap R_f (0.6)")
    q.add_argument("--frame-mm", type=float, default=230.0, help="frame side l [mm] (230)")
    q.add_argument("--sigma-mm", type=float, default=0.01, help="σ of the image coordinates [mm] (0.01)")
    q.add_argument("--photo-scales", required=True, help="comma-separated scale numbers, e.g. 5000,8000,13000")
    q.add_argument("--map-scales", help="comma-separated map scale numbers, printed alongside")
    q.add_argument("--strategy", choices=STRATEGIES, default="printed",
                   help="how x1, y1 are placed (default: printed, which reproduces the source's tables)")
    q.add_argument("--json", metavar="OUT", help="write the table as JSON (atomically)")
    q.add_argument("--plot", metavar="OUT", help="draw σx, σy, σz over the model area (.png, .svg, .pdf)")
    q.add_argument("--plot-scale", type=float, help="photo scale of the map (default: the first of --photo-scales)")
    d = commands.add_parser("design", help="rank the K-subsets of candidate landmarks by the predicted precision",
                            description="Pre-analysis: rank every K-subset of a photo's candidate landmarks by the "
                                        "station's a-priori covariance at the approximate station (no solve).")
    d.add_argument("file", help="problem file with one photo whose landmarks are the candidates")
    d.add_argument("--choose", type=int, required=True, metavar="K", help="landmarks per subset")
    d.add_argument("--objective", choices=tuple(OBJECTIVES), default="trace",
                   help="trace [m²], max-axis (largest semi-axis) [m] or area (of the standard ellipse) [m²]")
    d.add_argument("--top", type=int, default=10, help="subsets printed and written (10; 0 = all)")
    d.add_argument("--json", metavar="OUT", help="write the ranking as JSON (atomically)")
    d.add_argument("--scheduler", metavar="ADDRESS", help="rank the chunks of subsets on this Dask cluster")
    _quiet(d, "the ranking")
    _verbose(d)
    m = commands.add_parser("simulate", help="Monte Carlo check of the predicted covariance and σ̂0²",
                            description="Perturb the adjusted observations by their stated covariances, solve "
                                        "every run, and test the empirical station covariance and σ̂0² against "
                                        "the predictions (bands derived from the number of runs).")
    m.add_argument("file", help="problem file (photos of projective or calibrated cameras)")
    m.add_argument("--runs", type=int, required=True, metavar="N", help="number of simulated observation sets")
    m.add_argument("--seed", type=_seed, default=0, metavar="S", help="seed of the draws (0; a whole number ≥ 0)")
    m.add_argument("--alpha", type=float, default=0.01, help="family-wise significance level of the tests (0.01)")
    m.add_argument("--json", metavar="OUT", help="write the comparison as JSON (atomically)")
    m.add_argument("--scheduler", metavar="ADDRESS", help="solve the chunks of runs on this Dask cluster")
    _quiet(m, "the comparison (nor the progress bar)")
    _verbose(m)
    b = commands.add_parser("batch", help="solve many problem files on a Dask cluster",
                            description="Solve problem files in chunks on Dask, one JSON result per input in "
                                        "OUT (written atomically; a rerun skips the finished ones).  Exit 0 when "
                                        "all are solved, 2 when some could not be read, else 3 when some could "
                                        "not be solved (see OUT/*.error.json).")
    b.add_argument("files", nargs="+", help="problem files (.toml, .json or .gkf)")
    b.add_argument("--out", required=True, metavar="DIR", help="output folder")
    where = b.add_mutually_exclusive_group()
    where.add_argument("--workers", type=int, metavar="N",
                       help="processes of the local cluster (default: the processor count; 0: in this process)")
    where.add_argument("--scheduler", metavar="ADDRESS", help="an existing Dask cluster (tcp://host:port)")
    b.add_argument("--files-per-task", type=int, default=100, help="files solved together in one task (100)")
    b.add_argument("--no-progress", action="store_true", help="no progress bar on stderr")
    _quiet(b, "the progress bar, the notes nor the summary line")
    _verbose(b)
    k = commands.add_parser("pick", help="click the landmarks' verticals on a photo and write its u table",
                            description="Open the photo in a window: click two points of the horizon (it is "
                                        "levelled), then each landmark's vertical; u undoes, Enter or q "
                                        "finishes, Esc cancels.  Writes u = { … } in pixels from the left edge "
                                        "of the levelled image.")
    k.add_argument("photo", help="image file (.png, .jpg, … read by matplotlib/Pillow)")
    k.add_argument("--out", required=True, metavar="OUT", help="the u table (TOML), written atomically")
    k.add_argument("--ids", help="comma-separated landmark ids in the order they are clicked (default A, B, C, …)")
    k.add_argument("--names", help="comma-separated landmark names, in the order of --ids (for --landmarks)")
    k.add_argument("--no-level", action="store_true",
                   help="no horizon to click: u is the pixel column of the image as displayed")
    k.add_argument("--landmarks", metavar="OUT",
                   help="also write a [[landmarks]] template with the ids and names, to complete from a map")
    w = commands.add_parser("serve", help="a local web page: pair the photo's landmarks with a map, solve, export",
                            description="Serve the pairing page on 127.0.0.1 and print its URL with a random "
                                        "token (every request without it is refused).  The photo stays in the "
                                        "browser; the page solves through the same reader and solver as "
                                        "adjust solve.  Ctrl-C stops it.")
    w.add_argument("--port", type=int, default=8765, help="port on 127.0.0.1 (8765; 0: any free port)")
    w.add_argument("--tiles", action="append", metavar="URL",
                   help="map tile URL template ({z}/{x}/{y}; default OpenStreetMap's), or none for no tiles "
                        "(offline: vector layers and a scanned map with a world file); given again, each one more "
                        "basemap of the page's switcher (a satellite or historical map), the first the default")
    w.add_argument("--open", action="store_true", help="open the page in the default web browser")
    w.add_argument("--verbose", action="store_true", help="log each request on stderr (the token hidden)")
    x = commands.add_parser("exif", help="what a photo's EXIF says: orientation, focal length, GPS, direction",
                            description="Read a photo's EXIF (Pillow): its orientation, the principal distance in "
                                        "pixels from its focal length (with a stated σ), its GPS position and "
                                        "GPSImgDirection.  A problem file uses them with exif = \"PHOTO\".")
    x.add_argument("photo", help="image file (.jpg, .tif, .png, … read by Pillow)")
    x.add_argument("--json", metavar="OUT", help="write the tags as JSON (atomically)")
    o = commands.add_parser("monoplot", help="place features drawn on a frame photo on the terrain, with ellipses",
                            description="Solve the problem, then intersect the rays of the features drawn on its "
                                        "frame photo (GeoJSON in image coordinates: points, lines, polygons) with "
                                        "the DEM: each vertex on the map with its error ellipse from the pose's "
                                        "covariance, the vertex's σ and the DEM's σ; lengths and areas with their "
                                        "σ; the photo's footprint.  Prints a report; writes GeoJSON, KML, JSON.")
    o.add_argument("file", help="problem file (.toml, .json) with a frame photo (camera = \"frame\", u and v)")
    o.add_argument("features", help="GeoJSON of the features drawn on the photo, positions [u, v] as the photo's "
                                    "(or \"image_axes\": \"column-row\" with \"image_size\")")
    o.add_argument("--photo", metavar="ID", help="the frame photo they were drawn on (when the problem has several)")
    o.add_argument("--dem", metavar="FILE", help="the DEM (GeoTIFF, .hgt, a zipped one; default: the problem's dem)")
    o.add_argument("--sigma-px", type=float, metavar="PX",
                   help="σ of a drawn vertex's u and v [px] (default: the photo's image σ; a feature's sigma_px "
                        "property first)")
    o.add_argument("--sigma-dem", type=float, metavar="M",
                   help=f"σ of the DEM's heights [m] (default {DEM_SIGMA_M:.1f}: SRTM's 16 m LE90)")
    o.add_argument("--confidence", type=float, default=0.95, help="probability of the ellipses (0.95)")
    o.add_argument("--no-footprint", action="store_true", help="do not trace the ground the photo shows")
    o.add_argument("--geojson", metavar="OUT", help="write features, vertices, ellipses, footprint as GeoJSON")
    o.add_argument("--kml", metavar="OUT", help="write the same as KML for Google Earth (a folder for each)")
    o.add_argument("--json", metavar="OUT", help="write the monoplot as JSON (every vertex's covariance)")
    o.add_argument("--plot", metavar="OUT", help="draw the map: footprint, features, ellipses, terrain contours "
                                                 "(.png, .svg, .pdf)")
    o.add_argument("-q", "--quiet", action="store_true", help="do not print the report")
    _verbose(o)
    return parser


def _monoplot(args):
    """adjust monoplot: every input read and every output checked before the solve; the outputs staged."""
    from adjust.location.monoplot import frame_photo_id, image_size, monoplot
    from adjust.problem.dem import PlaneSurface
    from adjust.output.geojson import require_georeference
    from adjust.output.monoplot import write_monoplot
    from adjust.problem.features import check_frame, read_image_features
    inputs = [args.file, args.features] + ([args.dem] if args.dem else [])
    outputs = (("--geojson", args.geojson, "geojson"), ("--kml", args.kml, "kml"), ("--json", args.json, "json"))
    check_outputs([(o, p, None) for o, p, _ in outputs] + [("--plot", args.plot, FIGURE_SUFFIXES)], inputs=inputs)
    for option, value, low in (("--sigma-px", args.sigma_px, False), ("--sigma-dem", args.sigma_dem, True)):
        if value is not None and not (np.isfinite(value) and (value >= 0 if low else value > 0)):
            raise ProblemError(f"{option}: expected a finite {'non-negative' if low else 'positive'} number, got "
                               f"{value:g}")
    if not 0 < args.confidence < 1:
        raise ProblemError(f"--confidence: expected a probability between 0 and 1, got {args.confidence:g}")
    started = time.perf_counter()
    problem = load(args.file)
    _log_read(problem, started)
    photo = frame_photo_id(problem, args.photo)
    features = read_image_features(args.features)
    check_frame(features, image_size(problem, photo, features))     # before the solve: lon/lat by mistake
    require_georeference(problem, "monoplotting (the DEM is on the Earth)")
    terrain = None
    if args.dem:
        from adjust.problem.dem import read_dem
        terrain = read_dem(args.dem)
    elif problem.terrain is None:
        raise ProblemError(f"{problem.source}: monoplotting needs a DEM: give --dem FILE, or dem = \"terrain.tif\" "
                           f"in the problem file")
    solution = solve(problem)
    _log_made(f"solved in {solution.iterations} iteration(s) ({solution.message})", solution.made_by, started)
    if not solution.converged:
        raise SolveError(f"{problem.source}: the adjustment did not converge ({solution.message}): no pose to "
                         f"monoplot from")
    result = monoplot(solution, features, photo=args.photo, terrain=terrain, sigma_px=args.sigma_px,
                      sigma_dem_m=args.sigma_dem, confidence=args.confidence, footprint=not args.no_footprint)
    with staged():
        for option, path, kind in outputs:
            if path:
                try:
                    write_monoplot(path, result, kind)
                except OSError as exc:
                    raise ProblemError(f"{path}: cannot write {option} output ({exc.strerror})") from None
        if args.plot:
            from adjust.output.plot import save_figure
            surface = problem.surface if terrain is None else PlaneSurface(terrain, problem.georeference)
            save_figure(result.plot(surface=surface).figure, args.plot, close=True,
                        made_by=about.made_by_text(result.made_by, result.source_sha256))
    _log_wrote([p for _, p, _ in outputs] + [args.plot], started)
    if not args.quiet:
        sys.stdout.write(result.summary())


def _exif(args):
    from adjust.problem.exif import read_exif
    check_outputs([("--json", args.json, None)], inputs=[args.photo])
    info = read_exif(args.photo)
    _json_output(args.json, info.to_dict())
    sys.stdout.write(info.summary())


def _json_output(path, document):
    """Write ``--json`` (when given) atomically; an unwritable path is an input error (exit 2)."""
    if not path:
        return
    try:
        write_json(path, document)
    except OSError as exc:
        raise ProblemError(f"{path}: cannot write output ({exc.strerror})") from None


@contextmanager
def _mapper(scheduler):
    """The ``mapper`` of the cluster at ``scheduler`` (None: in this process)."""
    if scheduler is None:
        yield None
        return
    from adjust.batch.distributed import cluster, cluster_map
    with cluster(scheduler=scheduler) as client:
        yield cluster_map(client)


def _log_read(problem, started):
    """-v: what was read, its SHA-256 and the time it took."""
    log.debug(f"read {problem.source}: {len(problem.photos)} photo(s), {len(problem.landmarks)} landmark(s), "
              f"{sum(len(o.values) for o in problem.survey)} survey observation(s) "
              f"({time.perf_counter() - started:.3f} s); SHA-256 {problem.source_sha256}")


def _log_made(what, made, started):
    """-v: which backend and linear solver made a result (its ``made_by``), and the time since the start."""
    log.debug(f"{what} by {about.solver_text(made)} ({time.perf_counter() - started:.3f} s since start)")


def _log_wrote(paths, started):
    """-v: the files written, and the time since the start."""
    written = [str(p) for p in paths if p]
    if written:
        log.debug(f"wrote {', '.join(written)} ({time.perf_counter() - started:.3f} s since start)")


def _simulate(args):
    from adjust.batch.simulate import simulate
    check_outputs([("--json", args.json, None)], inputs=[args.file])
    started = time.perf_counter()
    problem = load(args.file)
    _log_read(problem, started)
    kernel_engine()          # its notes (numba compiling, or missing) before the progress bar starts
    progress = None
    if sys.stderr.isatty() and not args.quiet:
        from adjust.batch.distributed import ProgressBar
        progress = ProgressBar(unit="runs")
    with _mapper(args.scheduler) as mapper:
        result = simulate(problem, args.runs, seed=args.seed, alpha=args.alpha, mapper=mapper, progress=progress)
    _log_made(f"{args.runs} runs, {int(result.solved.sum())} solved,", result.made_by, started)
    _json_output(args.json, result.to_dict())
    _log_wrote([args.json], started)
    if not args.quiet:
        sys.stdout.write(result.summary())


def _batch(args):
    from adjust.batch.distributed import ProgressBar, batch_files, cluster
    if args.workers is not None and args.workers < 0:
        raise ProblemError(f"--workers: must be 0 (this process) or positive, got {args.workers}")
    started = time.perf_counter()
    kernel_engine()          # its notes (numba compiling, or missing) before the progress bar starts
    progress = None if args.no_progress or args.quiet or not sys.stderr.isatty() else ProgressBar()
    workers = args.workers
    if workers is None and args.scheduler is None and not about.has_extra("batch"):
        workers = 0     # no Dask (the batch extra): the whole batch in this process, said once
        if not args.quiet:
            print(f"adjust: batch: solving in this process; for a cluster of workers: {about.install_hint('batch')}",
                  file=sys.stderr)
    connect = None if workers == 0 else lambda: cluster(workers=workers, scheduler=args.scheduler)
    summary = batch_files(args.files, args.out, connect=connect, files_per_task=args.files_per_task,
                          progress=progress)
    log.debug(f"batch of {len(args.files)} file(s) in {args.out}, by "
              + ("this process" if workers == 0 else f"the Dask cluster at {args.scheduler}" if args.scheduler
                 else "a local Dask cluster") + f" ({time.perf_counter() - started:.3f} s since start)"
              + ("; the inputs not solved have a NAME.error.json" if summary.status else ""))
    if not args.quiet:
        print(f"adjust: batch: {summary}", file=sys.stderr)
    return summary.status


def _pick(args):
    from adjust.output import pick
    from adjust.output.files import write_atomic
    from adjust.problem.exif import read_exif
    check_outputs([("--out", args.out, None), ("--landmarks", args.landmarks, None)], inputs=[args.photo])
    ids = None if args.ids is None else [i.strip() for i in args.ids.split(",") if i.strip()]
    if ids is not None and (not ids or len(set(ids)) != len(ids)):
        raise ProblemError(f"--ids: expected distinct comma-separated ids, got {args.ids!r}")
    names = None if args.names is None else [n.strip() for n in args.names.split(",")]
    if names is not None and (ids is None or len(names) != len(ids)):
        raise ProblemError("--names: give one name per id of --ids")
    exif = read_exif(args.photo)
    result = pick.pick(args.photo, ids, level=not args.no_level)
    if result is None:
        raise ProblemError(f"{args.photo}: picking cancelled or no landmark picked; nothing written")
    with staged():
        try:
            pick.write_u_table(args.out, result, exif, levelled=not args.no_level)
            if args.landmarks:
                write_atomic(args.landmarks, pick.landmarks_template(list(result.u), names))
        except OSError as exc:
            raise ProblemError(f"{exc.filename or args.out}: cannot write output ({exc.strerror})") from None
    print(f"adjust: pick: {len(result.u)} landmark(s), horizon tilt {result.tilt_deg:+.3f}°, "
          f"written to {args.out}", file=sys.stderr)


def _design(args):
    if args.top < 0:
        raise ProblemError(f"--top: must be 0 (all) or positive, got {args.top}")
    check_outputs([("--json", args.json, None)], inputs=[args.file])
    started = time.perf_counter()
    problem = load(args.file)
    _log_read(problem, started)
    with _mapper(args.scheduler) as mapper:
        ranking = rank_subsets(problem, args.choose, args.objective, mapper=mapper)
    _log_made(f"{len(ranking.values):,} subsets ranked", ranking.made_by, started)
    top = None if args.top == 0 else args.top
    _json_output(args.json, ranking.to_dict(top))
    _log_wrote([args.json], started)
    if not args.quiet:
        sys.stdout.write(ranking.summary(len(ranking.values) if top is None else top))


def _numbers(text, option):
    try:
        values = [float(v) for v in text.split(",") if v.strip()]
    except ValueError:
        raise ProblemError(f"{option}: expected comma-separated numbers, got {text!r}") from None
    if not values or not all(np.isfinite(v) and v > 0 for v in values):
        raise ProblemError(f"{option}: expected finite positive numbers, got {text!r}")
    return values


def _stereo_precision(args):
    scales = _numbers(args.photo_scales, "--photo-scales")
    maps = _numbers(args.map_scales, "--map-scales") if args.map_scales else None
    if maps is not None and len(maps) != len(scales):
        raise ProblemError("--map-scales: give one map scale per photo scale")
    for name, value in (("--focal-mm", args.focal_mm), ("--frame-mm", args.frame_mm), ("--sigma-mm", args.sigma_mm),
                        ("--plot-scale", args.plot_scale)):
        if value is not None and not (np.isfinite(value) and value > 0):
            raise ProblemError(f"{name}: must be a finite positive number, got {value:g}")
    if not 0.5 < args.overlap < 1:
        raise ProblemError(f"--overlap: must be in (0.5, 1) for a stereo model, got {args.overlap:g}")
    check_outputs([("--json", args.json, None), ("--plot", args.plot, FIGURE_SUFFIXES)])
    try:
        with np.errstate(all="ignore"):
            rows = precision_table(args.focal_mm, args.overlap, args.frame_mm, args.sigma_mm, scales, args.strategy)
    except ArithmeticError:
        rows = [{"overflow": float("inf")}]
    if not all(np.isfinite(v) for row in rows for v in row.values() if isinstance(v, float)):
        raise ProblemError("--focal-mm, --frame-mm, --sigma-mm, --photo-scales: the precisions overflow "
                           "(a σ or height beyond the floating-point range); give values of a real camera")
    if maps is not None:
        for row, m in zip(rows, maps):
            row["map_scale"] = m
    header = (f"normal case: c = {args.focal_mm:g} mm, R_f = {args.overlap:g}, l = {args.frame_mm:g} mm, "
              f"B/H = {(1 - args.overlap) * args.frame_mm / args.focal_mm:.2f}, σ = {args.sigma_mm:g} mm; "
              f"strategy {args.strategy}")
    lines = [header, f"{'map scale':>10} {'photo scale':>12} {'height [m]':>11} {'σx [m]':>8} {'σy [m]':>8} "
                     f"{'σz [m]':>8}"]
    for row in rows:
        lines.append(f"{row.get('map_scale', float('nan')):10.0f} {row['photo_scale']:12.0f} "
                     f"{row['flying_height_m']:11.0f} {row['sigma_x_m']:8.2f} {row['sigma_y_m']:8.2f} "
                     f"{row['sigma_z_m']:8.2f}".replace("       nan", "         —"))
    made_by = about.made_by({"backend": f"the normal case's formulas (strategy {args.strategy})",
                             "linear_solver": None})
    lines.append(f"made by {about.made_by_text(made_by)}")
    try:
        with staged():
            if args.json:
                write_json(args.json, {"made_by": made_by, "focal_mm": args.focal_mm, "overlap": args.overlap,
                                       "frame_mm": args.frame_mm, "sigma_mm": args.sigma_mm,
                                       "strategy": args.strategy, "rows": rows})
            if args.plot:
                _stereo_plot(args, scales, about.made_by_text(made_by))
    except OSError as exc:
        raise ProblemError(f"{exc.filename or args.json or args.plot}: cannot write output ({exc.strerror})") from None
    sys.stdout.write("\n".join(lines) + "\n")


def _stereo_plot(args, scales, made_by):
    from adjust.output.plot import save_figure
    from adjust.output.stereo_plot import precision_map
    method = "adjustment" if args.strategy == "adjustment" else "rigorous"
    scale = scales[0] if args.plot_scale is None else args.plot_scale
    try:
        with np.errstate(all="ignore"):
            fig = precision_map(args.focal_mm, args.overlap, args.frame_mm, args.sigma_mm, scale, method=method)
    except (ArithmeticError, ValueError):     # levels of a map whose σ overflow
        raise ProblemError(f"--plot-scale {scale:g}: the precisions of the map overflow (a σ or height beyond "
                           f"the floating-point range); give the scale of a real photo") from None
    save_figure(fig, args.plot, dpi=120, close=True, made_by=made_by)


def _max_sight(args):
    if not (np.isfinite(args.max_sight) and args.max_sight > 0):
        raise ProblemError(f"--max-sight: must be a finite positive distance in km, got {args.max_sight:g}")
    return args.max_sight * 1e3


def _solution_outputs(args, solution):
    """--plot, --plot-residuals, --geojson, --kml: each written atomically (its writer imported only when asked)."""
    def geojson(out, s):
        from adjust.output.geojson import write_geojson
        write_geojson(out, s)

    def kml(out, s):
        from adjust.output.kml import write_kml
        write_kml(out, s)

    def kmz(out, s):
        from adjust.output.kmz import camera_views, write_kmz
        write_kmz(out, s)
        if not any(v["image"] and v["fov"] for v in camera_views(s)):
            print(f"adjust: warning: {out}: no photo names its image (exif = \"photo.jpg\"): the KMZ opens on the "
                  f"camera, with no photo hung in it", file=sys.stderr)

    def plot(out, s):
        from adjust.output.plot import save_figure
        save_figure(s.plot().figure, out, close=True, made_by=about.made_by_text(s.made_by, s.problem.source_sha256))

    def residuals(out, s):
        from adjust.output.plot import plot_residuals, save_figure
        save_figure(plot_residuals(s), out, close=True, made_by=about.made_by_text(s.made_by, s.problem.source_sha256))

    for option, path, write in (("--geojson", args.geojson, geojson), ("--kml", args.kml, kml), ("--kmz", args.kmz, kmz),
                                ("--plot", args.plot, plot), ("--plot-residuals", args.plot_residuals, residuals)):
        if path is None or path == "-":
            continue
        try:
            write(path, solution)
        except OSError as exc:
            raise ProblemError(f"{path}: cannot write {option} output ({exc.strerror})") from None


class IterationLine:
    """The line a long solve draws on a terminal's stderr: after ``after`` seconds, each Gauss-Newton iteration's
    cost and step, redrawn in place (nothing for a solve that ends sooner; never when stderr is no terminal)."""

    def __init__(self, stream, after=2.0, clock=time.monotonic):
        self.stream, self.after, self.clock = stream, after, clock
        self.start, self.shown = clock(), False

    def __call__(self, iteration, cost, step):
        if self.clock() - self.start < self.after:
            return
        self.stream.write(f"\radjust: iteration {iteration}: cost {cost:.6g}, step {step:.3g} σ   ")
        self.stream.flush()
        self.shown = True

    def close(self):
        """End the line (a newline, if it was drawn)."""
        if self.shown:
            self.stream.write("\n")
            self.stream.flush()


def _stdout_output(args):
    """The option of ``adjust solve`` whose output is ``-`` (the standard output, instead of the report), or
    None; at most one, and a text one (--json, --geojson, --kml)."""
    dashes = [o for o, p in (("--json", args.json), ("--geojson", args.geojson), ("--kml", args.kml),
                             ("--kmz", args.kmz), ("--plot", args.plot), ("--plot-residuals", args.plot_residuals))
              if p == "-"]
    if len(dashes) > 1:
        raise ProblemError(f"{' and '.join(dashes)}: only one output may be - (the standard output)")
    if dashes and dashes[0].startswith("--plot"):
        raise ProblemError(f"{dashes[0]}: a figure is no text for the standard output; give a file name")
    if dashes == ["--kmz"]:
        raise ProblemError("--kmz: a KMZ is a zip archive, no text for the standard output; give a file name")
    if dashes and args.format != "text":
        raise ProblemError(f"--format {args.format}: the standard output holds the {dashes[0]} output (-), not the "
                           f"report; give {dashes[0]} a file name, or leave --format out")
    return dashes[0] if dashes else None


def _output_text(option, solution):
    """The text ``option`` (--json, --geojson, --kml) writes, for the standard output."""
    if option == "--json":
        return json_text(solution.to_dict())
    if option == "--geojson":
        from adjust.output.geojson import geojson_text
        return geojson_text(solution)
    from adjust.output.kml import to_kml
    return to_kml(solution)


def _read_stdin():
    """The problem ``adjust solve -`` reads from the standard input: JSON if it starts with "{", else TOML;
    files it names (exif, dem) relative to the working folder."""
    from pathlib import Path

    from adjust.problem.file import loads
    text = sys.stdin.buffer.read()
    kind = "json" if text.lstrip(b"\xef\xbb\xbf \t\r\n")[:1] == b"{" else "toml"
    return loads(text, "<stdin>", kind, base=Path.cwd())


def _seed(text):
    """A seed of numpy's generator: a whole number ≥ 0 (argparse's type: its error is exit 2)."""
    try:
        value = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a whole number ≥ 0, got {text!r}") from None
    if value < 0:
        raise argparse.ArgumentTypeError(f"expected a whole number ≥ 0, got {value}")
    return value


def main(argv=None):
    """Entry point of the ``adjust`` command; returns the exit status.

    Library warnings (numpy's RuntimeWarnings on extreme inputs, matplotlib's) never reach the terminal:
    what a user needs to know is in the report's warnings or the one-line error.
    """
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        stderr = sys.stderr
        sys.stderr = _Visible(stderr)     # a file name or a field may hold an ESC, a BEL, a U+202E: shown escaped
        try:
            return _main(argv)
        finally:
            sys.stderr = stderr


class _Visible:
    """A text stream that writes what it is given with the characters no text may hold made visible
    (:func:`adjust.problem.text.visible`; newlines, tabs and the progress line's carriage returns kept)."""

    def __init__(self, stream):
        self.stream = stream

    def write(self, text):
        return self.stream.write(visible(text, keep="\n\t\r"))

    def __getattr__(self, name):
        return getattr(self.stream, name)


def _main(argv):
    try:
        args = _parser().parse_args(argv)
    except SystemExit as exc:  # usage errors (status 2), --help and --version (status 0)
        return exc.code if isinstance(exc.code, int) else 2
    if sys.stdout is None and not getattr(args, "quiet", False):      # started with stdout closed (>&-)
        print("adjust: error: standard output is closed: nowhere to print the report (give --quiet, or redirect "
              "it)", file=sys.stderr)
        return 2
    with _logging_to_stderr(_log_level(args)):
        return _command(args)


def _command(args):
    try:
        if args.command == "stereo-precision":
            _stereo_precision(args)
            return 0
        if args.command == "design":
            _design(args)
            return 0
        if args.command == "simulate":
            _simulate(args)
            return 0
        if args.command == "batch":
            return _batch(args)
        if args.command == "pick":
            _pick(args)
            return 0
        if args.command == "serve":
            from adjust.serve import serve
            from adjust.serve.server import OSM_TILES
            if not 0 <= args.port <= 65535:
                raise ProblemError(f"--port: expected 0 to 65535, got {args.port}")
            serve(args.port, args.tiles or OSM_TILES, open_browser=args.open, verbose=args.verbose)
            return 0
        if args.command == "exif":
            _exif(args)
            return 0
        if args.command == "monoplot":
            _monoplot(args)
            return 0
        to_stdout = _stdout_output(args)
        check_outputs([(o, None if o == to_stdout else p, s) for o, p, s in
                       (("--json", args.json, None), ("--plot", args.plot, FIGURE_SUFFIXES),
                        ("--plot-residuals", args.plot_residuals, FIGURE_SUFFIXES), ("--geojson", args.geojson, None),
                        ("--kml", args.kml, None), ("--kmz", args.kmz, None))], inputs=[] if args.file == "-" else [args.file])
        started = time.perf_counter()
        problem = _read_stdin() if args.file == "-" else load(args.file)
        _log_read(problem, started)
        for option in ("geojson", "kml", "kmz"):
            if getattr(args, option):   # before solving: no output is written for a problem that cannot be exported
                from adjust.output.geojson import require_georeference
                require_georeference(problem, f"--{option}")
        if args.plot:
            from adjust.location.survey import require_plane
            require_plane(problem, "--plot")
        line = (IterationLine(sys.stderr) if not args.quiet and args.method == "adjustment"
                and args.backend == "gauss-newton" and sys.stderr.isatty() else None)
        try:
            solution = solve(problem, method=args.method, model=args.model, alpha=args.alpha, alpha0=args.alpha0,
                             beta0=args.beta0, confidence=args.confidence, vce=args.vce, robust=args.robust,
                             backend=args.backend, linear_solver=args.linear_solver, max_sight=_max_sight(args),
                             **({} if line is None else {"progress": line}))
        finally:
            if line is not None:
                line.close()
        _log_made(f"solved in {solution.iterations} iteration(s) ({solution.message})", solution.made_by, started)
        with staged():                 # every output or none: a failure half-way replaces nothing
            if args.json and to_stdout != "--json":
                try:
                    write_json(args.json, solution.to_dict())
                except OSError as exc:
                    raise ProblemError(f"{args.json}: cannot write output ({exc.strerror})") from None
            _solution_outputs(args, solution)
        _log_wrote([p for o, p in (("--json", args.json), ("--plot", args.plot), ("--plot-residuals",
                    args.plot_residuals), ("--geojson", args.geojson), ("--kml", args.kml), ("--kmz", args.kmz))
                    if o != to_stdout],
                   started)
        for warning in solution.warnings:
            print(f"adjust: warning: {warning}", file=sys.stderr)
        if to_stdout is not None:      # the one output given as -, instead of the report
            sys.stdout.write(_output_text(to_stdout, solution))
        elif not args.quiet:
            if args.format == "json":
                sys.stdout.write(json_text(solution.to_dict()))
            else:
                sys.stdout.write(solution.summary(args.format))
    except (ProblemError, SolveError) as exc:
        print(one_line(exc, getattr(args, "file", "the batch")), file=sys.stderr)
        return exit_status(exc)
    except BrokenPipeError:    # the reader of stdout went away (| head): stop quietly, as a filter does
        try:
            devnull = os.open(os.devnull, os.O_WRONLY)
            os.dup2(devnull, sys.stdout.fileno())     # Python's flush at exit would complain again
        except (OSError, ValueError, AttributeError):
            pass
        return 141
    except OSError as exc:     # an output that could not be put in place (disk full, permissions)
        print(f"adjust: error: {exc.filename or 'output'}: {exc.strerror or exc}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print("adjust: interrupted", file=sys.stderr)
        return 130
    except Exception as exc:  # never a traceback for a user; say what broke
        print(f"adjust: internal error: {type(exc).__name__}: {exc} (please report with the input file)",
              file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
