"""Output files: checked before any work, written atomically, only ever to regular files.

* :func:`check_output` — an output path is refused before anything is computed when it is empty, a
  directory, a device, a FIFO or socket, an input of the same run, or in a folder that does not exist;
  a symlink is followed, so its target is written and the link stays.
* :func:`write_atomic`, :func:`write_file` — the text (or whatever ``fill`` writes) goes to a temporary
  file in the same folder, then ``os.replace`` puts it in place: a crash or a full disk never leaves half
  a file.
* :func:`staged` — inside it, the replacements wait until the block ends without an error, so a run
  with several outputs that fails half-way leaves every existing file as it was.
"""

from __future__ import annotations

import contextlib
import contextvars
import json
import os
import stat
import tempfile
from collections.abc import Mapping
from pathlib import Path

import numpy as np

from adjust.errors import ProblemError

__all__ = ["FrozenMapping", "check_output", "check_outputs", "staged", "write_atomic", "write_file", "write_json",
           "json_text",
           "file_mode", "json_list", "wrapped_degrees", "rounded", "FIGURE_SUFFIXES", "LENGTH_DECIMALS",
           "DEGREE_DECIMALS", "ANGLE_DECIMALS"]


class FrozenMapping(Mapping):
    """A read-only mapping of a result that pickles and deep-copies (``types.MappingProxyType`` does neither, so
    a result could not come back from a multiprocessing pool)."""

    __slots__ = ("_items",)

    def __init__(self, items=()):
        self._items = dict(items)

    def __getitem__(self, key):
        return self._items[key]

    def __iter__(self):
        return iter(self._items)

    def __len__(self):
        return len(self._items)

    def __repr__(self):
        return f"FrozenMapping({self._items!r})"

    def __eq__(self, other):
        return dict(self._items) == dict(other) if isinstance(other, Mapping) else NotImplemented

    __hash__ = None  # type: ignore[assignment]  # unhashable, as a dict

    def __reduce__(self):
        return FrozenMapping, (self._items,)

#: Decimals the GIS files keep (docs/conventions.md, "Numbers in GIS files"): lengths (m, image units) to
#: 0.1 mm, longitude and latitude to 1e-9° (≈ 0.1 mm), angles and probabilities to 1e-6.
LENGTH_DECIMALS = 4
DEGREE_DECIMALS = 9
ANGLE_DECIMALS = 6

#: The formats a figure is saved in, chosen by the suffix.
FIGURE_SUFFIXES = (".png", ".svg", ".pdf")

#: The replacements of the enclosing :func:`staged` block: (temporary, target) pairs, None outside one.
_STAGE = contextvars.ContextVar("adjust_output_stage", default=None)


def file_mode():
    """The permissions ``open()`` gives a new file: 0o666 less the umask (mkstemp makes 0600)."""
    umask = os.umask(0)
    os.umask(umask)
    return 0o666 & ~umask


def _kind(mode):
    """What a non-regular file is, in words."""
    if stat.S_ISDIR(mode):
        return "a directory"
    if stat.S_ISCHR(mode) or stat.S_ISBLK(mode):
        return "a device"
    if stat.S_ISFIFO(mode):
        return "a FIFO"
    if stat.S_ISSOCK(mode):
        return "a socket"
    return "not a regular file"


def check_output(path, option="output", inputs=(), suffixes=None):
    """The file an output goes to, checked before any work: a :class:`~pathlib.Path` (symlinks followed).

    Parameters
    ----------
    path : str or path-like
        As the user gave it.
    option : str
        What the output is, for the message (e.g. ``"--json"`` or ``"json"``).
    inputs : iterable of path-like
        Files the run reads; none of them may be the output.
    suffixes : tuple of str, optional
        Allowed suffixes (lower case, with the dot), e.g. ``(".png", ".svg", ".pdf")``.

    Raises
    ------
    ProblemError
        Naming the path and why: empty, a directory, device, FIFO or socket, an input file, a missing
        folder, a folder it cannot write to, or a suffix not allowed.
    """
    text = os.fspath(path) if isinstance(path, os.PathLike) else path
    if not isinstance(text, str) or not text.strip():
        raise ProblemError(f"{option}: the output path is empty")
    if text in ("/dev/stdout", "/dev/fd/1", "/proc/self/fd/1", "/dev/stderr", "/dev/fd/2", "/proc/self/fd/2"):
        raise ProblemError(f"{text}: {option} output is a terminal or pipe, not a regular file (outputs are written "
                           f"atomically): give - for the standard output; nothing written")
    target = Path(text)
    if suffixes is not None and target.suffix.lower() not in suffixes:
        raise ProblemError(f"{text}: {option} must be {', '.join(suffixes[:-1])} or {suffixes[-1]}"
                           if len(suffixes) > 1 else f"{text}: {option} must be {suffixes[0]}")
    try:
        resolved = target.resolve(strict=False)
    except (OSError, RuntimeError) as exc:     # a symlink loop
        raise ProblemError(f"{text}: cannot use {option} output ({exc})") from None
    try:
        mode = os.stat(resolved).st_mode
    except FileNotFoundError:
        mode = None
    except OSError as exc:
        raise ProblemError(f"{text}: cannot use {option} output ({exc.strerror})") from None
    if mode is not None and not stat.S_ISREG(mode):
        raise ProblemError(f"{text}: {option} output is {_kind(mode)}, not a regular file; nothing written")
    for source in inputs:
        try:
            if mode is not None and os.path.samefile(resolved, source):
                raise ProblemError(f"{text}: {option} output is the input file {os.fspath(source)}; "
                                   f"nothing written")
        except OSError:
            continue
    folder = resolved.parent
    if not folder.is_dir():
        raise ProblemError(f"{text}: cannot write output ({option}: no folder {folder})")
    if not os.access(folder, os.W_OK | os.X_OK):
        raise ProblemError(f"{text}: cannot write output ({option}: folder {folder} is not writable)")
    return resolved


def check_outputs(outputs, inputs=()):
    """:func:`check_output` for each ``(option, path, suffixes)`` whose path is not None, and no two the same.

    Returns ``{option: resolved path}``.
    """
    checked = {}
    for option, path, suffixes in outputs:
        if path is None:
            continue
        resolved = check_output(path, option, inputs, suffixes)
        for other, there in checked.items():
            if there == resolved:
                raise ProblemError(f"{path}: {option} and {other} name the same file")
        checked[option] = resolved
    return checked


@contextlib.contextmanager
def staged():
    """Hold every atomic replacement of the block until it ends; on an error, discard them all."""
    outer = _STAGE.get()
    pending = []
    token = _STAGE.set(pending)
    try:
        yield
    except BaseException:
        _STAGE.reset(token)
        for tmp, _ in pending:
            _unlink(tmp)
        raise
    _STAGE.reset(token)
    if outer is not None:           # nested: the outer block decides
        outer.extend(pending)
        return
    try:
        for i, (tmp, target) in enumerate(pending):
            os.replace(tmp, target)
    except BaseException:
        for tmp, _ in pending[i:]:
            _unlink(tmp)
        raise


def _unlink(path):
    with contextlib.suppress(FileNotFoundError):
        os.unlink(path)


def write_file(path, fill, suffix=".tmp"):
    """Write a file atomically: ``fill(temporary_path)`` writes it, then it replaces ``path``.

    ``path`` is followed through symlinks (the link stays, its target is replaced) and must be a regular
    file or absent; inside :func:`staged` the replacement waits for the end of the block.
    """
    target = Path(path).resolve(strict=False)
    if target.exists() and not target.is_file():
        raise ProblemError(f"{path}: output is {_kind(os.stat(target).st_mode)}, not a regular file; "
                           f"nothing written")
    fd, tmp = tempfile.mkstemp(prefix=f".{target.name}.", suffix=suffix, dir=target.parent)
    os.close(fd)
    try:
        fill(tmp)
        os.chmod(tmp, file_mode())  # mkstemp makes 0600; give the file the permissions open() would
        pending = _STAGE.get()
        if pending is None:
            os.replace(tmp, target)
        else:
            pending.append((tmp, target))
    except BaseException:
        _unlink(tmp)
        raise


def write_atomic(path, text):
    """Write ``text`` (UTF-8) to ``path`` atomically (see :func:`write_file`)."""
    def fill(tmp):
        with open(tmp, "w", encoding="utf-8") as handle:
            handle.write(text)
            handle.flush()
            os.fsync(handle.fileno())
    write_file(path, fill)


def json_text(document):
    """The text of a JSON document as written by :func:`write_json` (indented, NaN and infinity refused)."""
    return json.dumps(document, indent=2, ensure_ascii=False, allow_nan=False) + "\n"


def write_json(path, document):
    """Write a JSON document atomically (UTF-8, indented, NaN and infinity refused)."""
    write_atomic(path, json_text(document))


def json_list(a):
    """An array as nested lists of floats for JSON (None stays None)."""
    return None if a is None else np.asarray(a, dtype=float).tolist()


def wrapped_degrees(radians):
    """An angle in degrees wrapped to [−180°, 180°), as a float."""
    return float((np.degrees(radians) + 180.0) % 360.0 - 180.0)


def rounded(value, decimals):
    """``value`` (a number, an array, nested lists or None) rounded to ``decimals`` as floats, −0.0 written 0.0.

    Rounding to what a number means keeps the noise of the last bits (``-1.1368683772161603e-13`` for a
    residual that is zero) out of files people read; adding 0.0 turns the −0.0 it leaves into 0.0.
    """
    if value is None:
        return None
    out = np.round(np.asarray(value, dtype=float), decimals) + 0.0
    return out.tolist()
