"""What this program is: its distribution name, version and extras, and the record of it every output carries.

The lowest layer with :mod:`adjust.errors`: it imports nothing of the package, and nothing heavy.
"""

from __future__ import annotations

import importlib
import os
from datetime import datetime, timezone

__all__ = ["DISTRIBUTION", "VERSION", "EXTRAS", "install_hint", "has_extra", "run_date", "made_by", "solver_text",
           "made_by_text"]

#: The name this program is installed by (``pip install adjust-engine``; "adjust" on the index is another
#: project's, checked on pypi.org on 2026-12-23); the import name and the command stay ``adjust``.
DISTRIBUTION = "adjust-engine"

#: The program's version (pyproject.toml's ``version``; tests/test_repository.py checks they agree).
VERSION = "0.1.0"

#: The optional parts of the install (pyproject.toml's extras) → the module whose import says it is there.
#: The core (numpy, scipy, matplotlib, pyproj, Pillow) locates a photo without any of them.
EXTRAS = {"ceres": "pyceres", "fast": "numba", "batch": "distributed", "dem": "rasterio", "sparse": "chompack"}


def install_hint(extra):
    """``pip install 'adjust-engine[dem]' (from a clone: pip install '.[dem]')``: the commands that install an
    optional part (an extra), from the package index or from a clone of the repository."""
    return f"pip install '{DISTRIBUTION}[{extra}]' (from a clone: pip install '.[{extra}]')"


def has_extra(extra):
    """Whether the extra ``extra`` (a key of :data:`EXTRAS`) is installed: its module imports.

    An import, not a look-up of the module's spec: an installed but broken numba (a mismatched llvmlite)
    counts as missing.
    """
    try:
        importlib.import_module(EXTRAS[extra])
    except ImportError:
        return False
    return True


def run_date():
    """The date and time of this run, UTC, to the second (ISO 8601, ``2026-12-23T21:40:05Z``).

    ``SOURCE_DATE_EPOCH`` (seconds since 1970, the reproducible-builds convention) fixes it, so that two
    runs of the same input write the same bytes; a value that is no such date (not digits, beyond the year
    9999) is ignored, as build tools ignore it.
    """
    epoch = os.environ.get("SOURCE_DATE_EPOCH", "").strip()
    moment = datetime.now(timezone.utc)
    if epoch.isdigit() and len(epoch) <= 12:
        try:
            moment = datetime.fromtimestamp(int(epoch), tz=timezone.utc)
        except (ValueError, OverflowError, OSError):
            pass
    return moment.strftime("%Y-%m-%dT%H:%M:%SZ")


def made_by(solver, date=None):
    """The ``made_by`` record of an output: program and version, the date of the run, the solver that ran.

    Parameters
    ----------
    solver : dict
        ``{"backend": …, "linear_solver": …}``: the backend and the normal-equation solver that ran (not the
        one asked for: ``auto`` is resolved), whose licence applies to the run.
    date : str, optional
        The date of the run (default: :func:`run_date`, now).
    """
    return {"program": f"{DISTRIBUTION} {VERSION}", "date": date or run_date(), **solver}


def solver_text(record):
    """What solved, in words: ``gauss-newton; statistics from the dense normal equations``.

    The backend found the estimate (Ceres names its own linear solver in it); the linear solver is that of the
    normal equations the covariances and tests came from, whichever backend ran.
    """
    backend = record.get("backend") or "no solver"
    linear = record.get("linear_solver")
    return backend + (f"; statistics from the {linear} normal equations" if linear else "")


def made_by_text(record, source_sha256=""):
    """One line of a ``made_by`` record (and the input's SHA-256) for a report, a KML or a figure's metadata."""
    return (f"{record['program']}, {record['date']} ({solver_text(record)})"
            + (f"; input SHA-256 {source_sha256}" if source_sha256 else ""))
