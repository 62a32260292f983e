"""Command line: ``adjust solve FILE [--method …] [--model …] [--json OUT]``.

Thin: it parses arguments and calls the public API.  Exit status 0 on success,
2 for bad input (:class:`~adjust.errors.ProblemError`, unusable arguments or
output path), 3 when the problem cannot be solved
(:class:`~adjust.errors.SolveError`); errors are one line on stderr.
"""

from __future__ import annotations

import argparse
import sys

from . import __version__
from .errors import ProblemError, SolveError
from .io import write_json
from .location import METHODS, MODELS, solve
from .problem import load
from .robust import ESTIMATORS

__all__ = ["main"]


class _Parser(argparse.ArgumentParser):
    def error(self, message):
        self.exit(2, f"adjust: error: {message}\n")


def _parser():
    parser = _Parser(prog="adjust", description="Least-squares location of the station of a photograph.")
    parser.add_argument("--version", action="version", version=f"adjust {__version__}")
    commands = parser.add_subparsers(dest="command", required=True, parser_class=_Parser)
    p = commands.add_parser("solve", help="locate the station(s) of a problem file",
                            description="Solve a problem file (TOML or JSON) and print a report.")
    p.add_argument("file", help="problem file (.toml or .json)")
    p.add_argument("--method", choices=METHODS, default="adjustment",
                   help="Gauss-Markov adjustment (default) or the article's closed form")
    p.add_argument("--model", choices=MODELS, default="collinearity",
                   help="functional model of the adjustment (default: collinearity)")
    p.add_argument("--json", metavar="OUT", help="write the result as JSON (atomically)")
    p.add_argument("--alpha", type=float, default=0.05, help="significance level of the global test (0.05)")
    p.add_argument("--alpha0", type=float, default=0.001,
                   help="significance level of data snooping, per observation (0.001)")
    p.add_argument("--beta0", type=float, default=0.80, help="power of data snooping, for the MDB (0.80)")
    p.add_argument("--confidence", type=float, default=0.95, help="probability of the confidence ellipses (0.95)")
    p.add_argument("--vce", action="store_true",
                   help="estimate variance components (each photo's image coordinates, the map coordinates)")
    p.add_argument("--robust", choices=sorted(ESTIMATORS),
                   help="robust adjustment by reweighting: huber, or the redescending tukey")
    p.add_argument("--quiet", action="store_true", help="do not print the report")
    return parser


def main(argv=None):
    """Entry point of the ``adjust`` command; returns the exit status."""
    try:
        args = _parser().parse_args(argv)
    except SystemExit as exc:  # usage errors (status 2), --help and --version (status 0)
        return exc.code if isinstance(exc.code, int) else 2
    try:
        problem = load(args.file)
        solution = solve(problem, method=args.method, model=args.model, alpha=args.alpha, alpha0=args.alpha0,
                         beta0=args.beta0, confidence=args.confidence, vce=args.vce, robust=args.robust)
        if args.json:
            try:
                write_json(args.json, solution.to_dict())
            except OSError as exc:
                raise ProblemError(f"{args.json}: cannot write output ({exc.strerror})") from None
        for warning in solution.warnings:
            print(f"adjust: warning: {warning}", file=sys.stderr)
        if not args.quiet:
            sys.stdout.write(solution.summary())
    except ProblemError as exc:
        print(f"adjust: error: {exc}", file=sys.stderr)
        return 2
    except SolveError as exc:
        print(f"adjust: cannot solve {args.file}: {exc}", file=sys.stderr)
        return 3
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
