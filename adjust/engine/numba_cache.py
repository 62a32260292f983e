"""Whether numba's on-disk cache already holds a module's compiled kernels (``njit(cache=True)``).

The first use of the compiled kernels after an installation compiles them (tens of seconds); later runs load
them from the cache.  :func:`compiled_before` lets a command say so before the silence instead of after it.
numba keeps its index files (``<module>.<function>-<line>.py<version>.nbi``) in the ``__pycache__`` folder beside
the source when it can write there, else under ``NUMBA_CACHE_DIR`` or the user's cache folder.
"""

from __future__ import annotations

import importlib.util
import logging
import os
import sys
from pathlib import Path

__all__ = ["compiled_before", "announce_compilation"]

log = logging.getLogger(__name__)


def _cache_folders(source: Path) -> list[Path]:
    folders = [source.parent / "__pycache__"]
    if os.environ.get("NUMBA_CACHE_DIR"):
        folders.append(Path(os.environ["NUMBA_CACHE_DIR"]))
    folders.append(Path(os.environ.get("XDG_CACHE_HOME", Path.home() / ".cache")) / "numba")
    return folders


def compiled_before(module: str) -> bool:
    """Whether an index file of numba's cache exists for the kernels of ``module`` (a dotted name)."""
    spec = importlib.util.find_spec(module)
    if spec is None or spec.origin is None:
        return False
    source = Path(spec.origin)
    pattern = f"{source.stem}.*.nbi"
    for folder in _cache_folders(source):
        if folder.is_dir() and (any(folder.glob(pattern)) or
                                (folder != source.parent / "__pycache__" and any(folder.rglob(pattern)))):
            return True
    return False


def announce_compilation(module: str, what: str) -> None:
    """Log (INFO, which ``adjust`` prints on a terminal) that ``what`` is compiled now, if it was never before.

    Once ``module`` is imported its kernels are this process's: the disk is not looked at again (a look costs
    more than a small solve)."""
    if module not in sys.modules and not compiled_before(module):
        log.info(f"compiling {what} (once after installing; up to a minute)")
