"""Inputs that are no regular file, and images that lie about their size (adjust.problem.inputs): a clear
error and exit 2, never a hang or an internal error."""

import os
import shutil
import struct
import subprocess
import sys
import time
import zlib

import pytest

import adjust
from adjust.problem.inputs import HEAD_BYTES, image_head, regular_file

pytestmark = pytest.mark.skipif(not hasattr(os, "mkfifo"), reason="FIFOs are POSIX")


def _adjust(*args, cwd, timeout=60):
    return subprocess.run([sys.executable, "-m", "adjust.cli", *args], cwd=cwd, capture_output=True, text=True,
                          timeout=timeout)


def test_regular_file_names_what_a_path_is(tmp_path):
    os.mkfifo(tmp_path / "pipe")
    (tmp_path / "plain.toml").write_text("")
    assert regular_file(tmp_path / "plain.toml") == tmp_path / "plain.toml"
    for path, words in ((tmp_path / "pipe", "a FIFO (named pipe), not a file"), (tmp_path, "a directory, not a file"),
                        ("/dev/null", "a character device, not a file"), (tmp_path / "none", "no such file")):
        with pytest.raises(adjust.ProblemError, match=words.replace("(", r"\(").replace(")", r"\)")):
            regular_file(path)


def test_a_fifo_as_problem_photo_or_batch_input_is_refused_without_blocking(repo_root, tmp_path):
    """Each of these opened the FIFO and waited for a writer forever."""
    os.mkfifo(tmp_path / "fifo.toml")
    os.mkfifo(tmp_path / "fifo.jpg")
    run = _adjust("solve", "fifo.toml", cwd=tmp_path)
    assert run.returncode == 2 and run.stderr.strip() == "adjust: error: fifo.toml: a FIFO (named pipe), not a file"
    run = _adjust("exif", "fifo.jpg", cwd=tmp_path)
    assert run.returncode == 2 and run.stderr.strip() == "adjust: error: fifo.jpg: a FIFO (named pipe), not an image file"
    shutil.copy(repo_root / "examples/nurnberg/nurnberg.toml", tmp_path / "photo.toml")
    text = (tmp_path / "photo.toml").read_text().replace('exif = "nurnberg.jpg"', 'exif = "fifo.jpg"')
    (tmp_path / "photo.toml").write_text(text)
    run = _adjust("solve", "photo.toml", cwd=tmp_path)
    assert run.returncode == 2 and "fifo.jpg: a FIFO (named pipe)" in run.stderr
    shutil.copy(repo_root / "examples/barcelona_port.toml", tmp_path / "port.toml")
    run = _adjust("batch", "fifo.toml", "port.toml", "--out", "results", "--no-progress", cwd=tmp_path, timeout=300)
    assert (tmp_path / "results" / "port.json").is_file()
    (error,) = (tmp_path / "results").glob("fifo*.error.json")
    assert "a FIFO (named pipe), not a file" in error.read_text()


def _png_declaring(path, width, height):
    """A valid PNG signature and IHDR (right CRC) declaring width × height, and no pixels."""
    ihdr = struct.pack(">IIBBBBB", width, height, 8, 2, 0, 0, 0)
    chunk = struct.pack(">I", len(ihdr)) + b"IHDR" + ihdr + struct.pack(">I", zlib.crc32(b"IHDR" + ihdr))
    path.write_bytes(b"\x89PNG\r\n\x1a\n" + chunk + struct.pack(">I", 0) + b"IEND" + struct.pack(">I", zlib.crc32(b"IEND")))


def test_an_image_declaring_a_huge_size_is_an_input_error(tmp_path):
    _png_declaring(tmp_path / "bomb.png", 100_000, 100_000)
    for command in (["exif", "bomb.png"], ["pick", "bomb.png", "--out", "p.toml"]):
        run = _adjust(*command, cwd=tmp_path)
        assert run.returncode == 2 and "internal error" not in run.stderr
        assert run.stderr.startswith("adjust: error: bomb.png:") and "pixels" in run.stderr


def test_the_exif_of_a_huge_jpeg_like_file_is_read_from_its_head(tmp_path):
    """100 MB that start FF D8 FF: Pillow scanned all of it for a frame header (46 s); the head only now."""
    path = tmp_path / "big.jpg"
    with open(path, "wb") as handle:
        handle.write(b"\xff\xd8\xff")
        handle.truncate(100 * 1024 * 1024)
    assert len(image_head(path)) == HEAD_BYTES
    start = time.perf_counter()
    run = _adjust("exif", "big.jpg", cwd=tmp_path)
    assert run.returncode == 2 and "big.jpg: cannot read the image's EXIF" in run.stderr
    assert time.perf_counter() - start < 20
