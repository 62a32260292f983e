"""The EXIF reader against corrupted photos: the Nürnberg phone photo's head (its EXIF, GPS and thumbnail) with
bytes flipped, cut or inserted at random — every result is an :class:`~adjust.problem.exif.ExifInfo` or the
program's own one-line :class:`~adjust.errors.ProblemError`, never another exception, and never a hang.

Hypothesis runs a CI budget; ``python tests/problem/test_exif_fuzz.py 10000`` runs 10,000 seeds (the long run).
"""

from __future__ import annotations

import math
import random
import sys
import tempfile
import time
from pathlib import Path

from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from adjust.errors import ProblemError
from adjust.problem.exif import ExifInfo, read_exif

PHOTO = Path(__file__).resolve().parents[2] / "examples" / "nurnberg" / "nurnberg.jpg"
#: the photo's head: the APP1 segment (EXIF, GPS, the thumbnail) and the start of the image data
HEAD = PHOTO.read_bytes()[:65536]


def corrupted(seed):
    """The head with 1–8 random edits in its first 16 KiB (where the tags are): a byte changed, a run cut, a run
    inserted, or the whole cut short."""
    rnd = random.Random(seed)
    data = bytearray(HEAD)
    for _ in range(rnd.randint(1, 8)):
        if len(data) < 4:
            break
        where = rnd.randrange(2, min(16384, len(data)))
        kind = rnd.random()
        if kind < 0.6:
            data[where] = rnd.randrange(256)
        elif kind < 0.75:
            del data[where:where + rnd.randint(1, 64)]
        elif kind < 0.9:
            data[where:where] = bytes(rnd.randrange(256) for _ in range(rnd.randint(1, 64)))
        else:
            del data[where:]
    return bytes(data)


def read_one(seed, folder):
    """read_exif of one corrupted head: its ExifInfo or None (a ProblemError); any other exception escapes."""
    path = Path(folder) / f"photo-{seed}.jpg"
    path.write_bytes(corrupted(seed))
    try:
        info = read_exif(path)
    except ProblemError as error:
        assert "\n" not in str(error) and str(path) in str(error)
        return None
    finally:
        path.unlink()
    assert isinstance(info, ExifInfo) and info.width > 0 and info.height > 0
    for value in (info.principal_distance, info.principal_distance_sigma, info.lat, info.lon,
                  info.image_direction_deg):
        assert value is None or math.isfinite(value), info
    return info


def test_the_uncorrupted_head_reads_as_the_photo():
    with tempfile.TemporaryDirectory() as folder:
        path = Path(folder) / "head.jpg"
        path.write_bytes(HEAD)
        head, whole = read_exif(path), read_exif(PHOTO)
    assert head.principal_distance == whole.principal_distance and (head.lat, head.lon) == (whole.lat, whole.lon)


@settings(max_examples=300, deadline=None, suppress_health_check=list(HealthCheck), derandomize=True,
          database=None)
@given(seed=st.integers(0, 2 ** 32 - 1))
def test_a_corrupted_photo_gives_its_exif_or_one_line_error(tmp_path_factory, seed):
    read_one(seed, tmp_path_factory.getbasetemp())


if __name__ == "__main__":        # the long run: python tests/problem/test_exif_fuzz.py [count]
    import warnings
    warnings.simplefilter("ignore")       # Pillow's UserWarnings on corrupt EXIF (the command line hides them too)
    count = int(sys.argv[1]) if len(sys.argv) > 1 else 10_000
    start, read, refused = time.perf_counter(), 0, 0
    with tempfile.TemporaryDirectory() as folder:
        for seed in range(count):
            if read_one(seed, folder) is None:
                refused += 1
            else:
                read += 1
    print(f"{count} corrupted photos: {read} read, {refused} refused with the program's one-line error, "
          f"nothing else ({time.perf_counter() - start:.0f} s)")
