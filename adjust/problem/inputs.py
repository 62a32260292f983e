"""Input files: a regular file, checked before it is opened, and the head of an image for its EXIF.

Opening a FIFO blocks until a writer comes (``adjust solve fifo`` hung forever, and one FIFO stopped a
whole batch); a device or a socket is no input either. :func:`regular_file` asks the file system what the
path is (``os.stat``, following links) and refuses anything but a regular file before any ``open``.
"""

from __future__ import annotations

import os
import stat
from pathlib import Path

from adjust.errors import ProblemError

__all__ = ["regular_file", "image_head", "HEAD_BYTES"]

#: Bytes of a JPEG read for its EXIF and size: its APP segments and the frame header come first (APP1 holds
#: at most 64 KiB; thumbnails, ICC profiles and maker notes stay well within this), the pixels are not needed.
HEAD_BYTES = 1024 * 1024

_KINDS = ((stat.S_ISDIR, "a directory"), (stat.S_ISFIFO, "a FIFO (named pipe)"), (stat.S_ISSOCK, "a socket"),
          (stat.S_ISCHR, "a character device"), (stat.S_ISBLK, "a block device"))


def regular_file(path, what="file"):
    """``path`` as a Path if it names a regular file (through links); ProblemError naming it otherwise.

    ``what`` says what was expected in the message ("no such image file").
    """
    path = Path(path)
    try:
        mode = os.stat(path).st_mode
    except FileNotFoundError:
        raise ProblemError(f"{path}: no such {what}") from None
    except OSError as exc:
        raise ProblemError(f"{path}: cannot read ({exc.strerror})") from None
    if not stat.S_ISREG(mode):
        kind = next((name for test, name in _KINDS if test(mode)), "not a regular file")
        raise ProblemError(f"{path}: {kind}, not {'an' if what[0] in 'aeiou' else 'a'} {what}")
    return path


def image_head(path):
    """The bytes of an image file a reader of its EXIF and size needs: a JPEG's first :data:`HEAD_BYTES`
    (its markers come first), any other image whole; the path checked by :func:`regular_file` first."""
    path = regular_file(path, "image file")
    with open(path, "rb") as handle:
        head = handle.read(HEAD_BYTES)
        if head[:2] != b"\xff\xd8":
            head += handle.read()
    return head
