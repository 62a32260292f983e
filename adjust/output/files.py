"""Output files, written atomically: a crash or a full disk never leaves half a file."""

from __future__ import annotations

import json
import os
import tempfile
from pathlib import Path

import numpy as np

__all__ = ["write_atomic", "write_json", "json_text", "file_mode", "json_list", "wrapped_degrees"]


def file_mode():
    """The permissions ``open()`` gives a new file: 0o666 less the umask (mkstemp makes 0600)."""
    umask = os.umask(0)
    os.umask(umask)
    return 0o666 & ~umask


def write_atomic(path, text):
    """Write ``text`` to ``path`` via a temporary file in the same folder and ``os.replace``."""
    path = Path(path)
    folder = path.parent if str(path.parent) else Path(".")
    fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", suffix=".tmp", dir=folder)
    os.fchmod(fd, file_mode())  # mkstemp makes 0600; give the file the permissions open() would
    try:
        with os.fdopen(fd, "w", encoding="utf-8") as handle:
            handle.write(text)
            handle.flush()
            os.fsync(handle.fileno())
        os.replace(tmp, path)
    except BaseException:
        try:
            os.unlink(tmp)
        except FileNotFoundError:
            pass
        raise


def json_text(document):
    """The text of a JSON document as written by :func:`write_json` (indented, NaN refused)."""
    return json.dumps(document, indent=2, ensure_ascii=False, allow_nan=False) + "\n"


def write_json(path, document):
    """Write a JSON document atomically (UTF-8, indented, NaN refused)."""
    write_atomic(path, json_text(document))


def json_list(a):
    """An array as nested lists of floats for JSON (None stays None)."""
    return None if a is None else np.asarray(a, dtype=float).tolist()


def wrapped_degrees(radians):
    """An angle in degrees wrapped to [−180°, 180°), as a float."""
    return float((np.degrees(radians) + 180.0) % 360.0 - 180.0)
