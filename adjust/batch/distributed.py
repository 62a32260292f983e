"""Many problem files on a Dask cluster: :func:`batch_files`, and :func:`cluster_map` for chunked work.

``adjust batch FILES… --out DIR`` cuts the files into chunks (:data:`FILES_PER_TASK`); each task loads
its files, solves them together with :func:`adjust.batch.many.solve_many` and writes one JSON per input,
atomically (:func:`adjust.output.files.write_json`: a temporary file in DIR, fsync, ``os.replace``), so a crash
leaves either the whole result or none.  A rerun skips every input whose result exists *and records it*:
the result's ``source`` is the input's path as given and its ``source_sha256`` that of the input's bytes now (a changed input, a result of another file
or of an older version is solved again). An input that lies where its own result would go is refused
before any work.

Outputs (DIR/NAME with NAME from :func:`output_names`):

* ``NAME.json`` — :meth:`adjust.batch.many.BatchResult.to_dict` (station, camera, landmarks, observations,
  redundancy, σ̂0; not the tests, warnings or report of ``adjust solve --json``);
* ``NAME.error.json`` — instead, for an input that cannot be read (``"status": 2``, a
  :class:`~adjust.errors.ProblemError`) or solved (``"status": 3``, a :class:`~adjust.errors.SolveError`):
  ``{"source", "source_sha256", "made_by", "status", "error", "message"}``.  Error records are redone by a rerun (the input may
  have been fixed) and removed when the input then solves.

Each result is a function of its file alone (the stacked solver works row by row, with an active set),
so the JSON is the same byte for byte whatever the chunking, the number of workers or the cluster.
"""

from __future__ import annotations

import hashlib
import json
import logging
import os
import sys
import time
from contextlib import contextmanager
from pathlib import Path

import adjust.about as about
from adjust.batch.many import solve_many
from adjust.about import has_extra
from adjust.errors import ProblemError, SolveError, missing_extra
from adjust.output.files import write_json
from adjust.problem.file import load
from adjust.problem.inputs import regular_file

__all__ = ["batch_files", "solve_files", "output_names", "cluster", "cluster_map", "BatchSummary",
           "FILES_PER_TASK"]

log = logging.getLogger(__name__)

#: Files per task: enough for the stacked solver to pay (its overhead is per stack), few enough that
#: two workers share the work evenly and a killed run loses little.
FILES_PER_TASK = 100


@contextmanager
def cluster(workers=None, scheduler=None):
    """A :class:`distributed.Client`: of the cluster at ``scheduler``, or of a new ``LocalCluster``.

    The local cluster has ``workers`` processes (default: the processor count) of one thread each, no
    dashboard; both are closed on exit.  Worker processes inherit ``OPENBLAS_NUM_THREADS=1`` (set here
    unless given): the solver's matrices are tiny and a second BLAS thread only waits for a busy core.
    """
    if not has_extra("batch"):
        raise missing_extra("a Dask cluster (workers, --scheduler)", "batch")
    from distributed import Client, LocalCluster

    if scheduler is not None:
        try:
            client = Client(scheduler)
        except (OSError, TimeoutError, ValueError) as exc:
            raise ProblemError(f"scheduler={scheduler!r}: cannot reach the Dask scheduler ({exc})") from None
        try:
            yield client
        finally:
            client.close()
        return
    for name in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS"):
        os.environ.setdefault(name, "1")
    count = workers or os.cpu_count() or 1
    log.info(f"starting a local Dask cluster of {count} worker process(es) (a few seconds; the first time after "
             f"installing, longer)")
    local = LocalCluster(n_workers=count, threads_per_worker=1, processes=True,
                         dashboard_address=None, silence_logs=logging.ERROR)
    try:
        with Client(local) as client:
            yield client
    finally:
        local.close()


def cluster_map(client):
    """``mapper(function, chunks)`` → the results in the chunks' order, each chunk one task on ``client``.

    The ``mapper`` argument of :func:`adjust.batch.simulate.simulate` and :func:`adjust.batch.design.rank_subsets`.
    """
    def mapper(function, chunks):
        futures = [client.submit(function, chunk, pure=False) for chunk in chunks]
        return client.gather(futures)
    return mapper


def output_names(files):
    """The output name of each input: its stem, or ``stem-<8 hex of the resolved path>`` when two inputs
    share a stem (``a/x.toml`` and ``b/x.json``)."""
    stems = [Path(f).stem for f in files]
    counts = {}
    for stem in stems:
        counts[stem] = counts.get(stem, 0) + 1
    return [stem if counts[stem] == 1 else
            f"{stem}-{hashlib.sha1(str(Path(f).resolve()).encode()).hexdigest()[:8]}"
            for f, stem in zip(files, stems)]


def _solved_before(path, result):
    """Whether ``result`` is this program's result of the input ``path`` as it is now: a JSON object whose
    ``source`` is that path (as given) and whose ``source_sha256`` is the SHA-256 of the input's bytes (False for
    anything else — a copy of the input elsewhere, an unreadable input)."""
    try:
        record = json.loads(result.read_text(encoding="utf-8"))
        return (record.get("source") == str(path) and record.get("source_sha256") is not None
                and record["source_sha256"] == hashlib.sha256(regular_file(path).read_bytes()).hexdigest())
    except (OSError, ValueError, AttributeError, TypeError, ProblemError):
        return False


def _error(out, name, source, status, exc, source_sha256=None):
    """Write NAME.error.json: the input, the exit status it would have, the error and its message, the SHA-256 of
    the input when it was read, and the program that tried (``made_by``; no solver ran)."""
    write_json(out / f"{name}.error.json", {
        "source": source, "source_sha256": source_sha256,
        "made_by": about.made_by({"backend": None, "linear_solver": None}),
        "status": status, "error": type(exc).__name__, "message": str(exc)})


def solve_files(jobs, out):
    """Solve ``jobs`` [(file, name), …] together and write ``out``/name.json (or .error.json) each.

    A task of :func:`batch_files`; returns [(name, status), …] with status 0 (solved), 2 (cannot read),
    3 (cannot solve) or 1 (an internal error of this program, recorded like the others: one bad file never
    stops the rest).
    """
    out = Path(out)
    loaded, statuses = [], {}
    for path, name in jobs:
        try:
            loaded.append((load(path), name))
        except ProblemError as exc:
            _error(out, name, str(path), 2, exc)
            statuses[name] = 2
        except Exception as exc:        # noqa: BLE001 - recorded, and the other files go on
            _error(out, name, str(path), 1, exc)
            statuses[name] = 1
    try:
        results = solve_many([p for p, _ in loaded], errors="return")
    except Exception:                   # noqa: BLE001 - one problem broke the stack: solve them one by one
        results = []
        for problem, _ in loaded:
            try:
                results.append(solve_many([problem], errors="return")[0])
            except Exception as exc:    # noqa: BLE001
                results.append(exc)
    for (problem, name), result in zip(loaded, results):
        if isinstance(result, BaseException):
            status = 3 if isinstance(result, SolveError) else 2 if isinstance(result, ProblemError) else 1
            _error(out, name, problem.source, status, result, problem.source_sha256 or None)
            statuses[name] = status
            continue
        write_json(out / f"{name}.json", result.to_dict())
        try:
            os.unlink(out / f"{name}.error.json")     # an input fixed since the last run
        except FileNotFoundError:
            pass
        statuses[name] = 0
    return [(name, statuses[name]) for _, name in jobs]


class BatchSummary:
    """Counts of a :func:`batch_files` run: ``solved``, ``skipped`` (finished before), ``unreadable``
    (status 2), ``unsolvable`` (status 3); :attr:`status` the exit status of ``adjust batch``."""

    def __init__(self, total, skipped, statuses):
        self.total, self.skipped = total, skipped
        self.solved = sum(1 for s in statuses if s == 0)
        self.unreadable = sum(1 for s in statuses if s == 2)
        self.unsolvable = sum(1 for s in statuses if s == 3)
        self.internal = sum(1 for s in statuses if s == 1)

    @property
    def status(self):
        """0 when every input has a result, 2 when some could not be read, else 3 when some not solved, else 1
        when this program failed on some (an internal error, recorded in their .error.json)."""
        return 2 if self.unreadable else 3 if self.unsolvable else 1 if self.internal else 0

    def __str__(self):
        text = (f"{self.total} files: {self.solved} solved, {self.skipped} done before, "
                f"{self.unreadable} unreadable, {self.unsolvable} not solvable")
        return text + (f", {self.internal} internal errors (please report)" if self.internal else "")


def _clean_temporaries(out):
    """Remove the temporary files a killed run left (``.NAME.json.*.tmp`` of :func:`adjust.output.files.write_atomic`)."""
    for tmp in out.glob(".*.json.*.tmp"):
        try:
            tmp.unlink()
        except FileNotFoundError:
            pass


def batch_files(files, out, *, client=None, connect=None, files_per_task=FILES_PER_TASK, progress=None):
    """Solve problem files into ``out`` (see the module docstring); the :class:`BatchSummary`.

    Parameters
    ----------
    files : sequence of path
    out : path
        The output folder (created if missing).  One run at a time per folder.
    client : distributed.Client, optional
        Where the tasks run; None: one after the other in this process.
    connect : callable, optional
        Instead of ``client``: ``connect()`` → a context manager of a client (e.g. ``lambda:
        cluster(workers=2)``), entered only when some file is still to solve.
    files_per_task : int
    progress : callable, optional
        ``progress(done, total)`` after each task, counting files.
    """
    if files_per_task < 1:
        raise ProblemError(f"files_per_task must be positive, got {files_per_task}")
    out = Path(out)
    if out.exists() and not out.is_dir():
        raise ProblemError(f"{out}: the output folder is a file (or a device), not a folder; nothing written")
    try:
        out.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise ProblemError(f"{out}: cannot create the output folder ({exc.strerror})") from None
    _clean_temporaries(out)
    files = [str(f) for f in files]
    names = output_names(files)
    if len(set(names)) != len(names):
        raise ProblemError("the same input file is given twice")
    results = {n: out / f"{n}.json" for n in names}
    for f, n in zip(files, names):
        if Path(f).resolve() in (results[n].resolve(), (out / f"{n}.error.json").resolve()):
            raise ProblemError(f"{f}: the input lies where its result would be written ({results[n]}); give "
                               f"another --out; nothing written")
    todo = [(f, n) for f, n in zip(files, names) if not _solved_before(f, results[n])]
    skipped = len(files) - len(todo)
    chunks = [todo[i:i + files_per_task] for i in range(0, len(todo), files_per_task)]
    if connect is not None and chunks:
        with connect() as connected:
            return batch_files(files, out, client=connected, files_per_task=files_per_task, progress=progress)
    statuses, done = [], skipped
    if progress:
        progress(done, len(files))
    if client is None:
        finished = (solve_files(chunk, str(out)) for chunk in chunks)
    else:
        from distributed import as_completed
        finished = (future.result() for future in
                    as_completed([client.submit(solve_files, chunk, str(out), pure=False) for chunk in chunks]))
    for part in finished:
        statuses += [s for _, s in part]
        done += len(part)
        if progress:
            progress(done, len(files))
    return BatchSummary(len(files), skipped, statuses)


class ProgressBar:
    """``[#####.....] done/total files`` on a terminal's stderr, redrawn at most 10 times a second."""

    def __init__(self, stream=sys.stderr, width=40, unit="files"):
        self.stream, self.width, self.unit, self._last = stream, width, unit, 0.0

    def __call__(self, done, total):
        now = time.monotonic()
        if done < total and now - self._last < 0.1:
            return
        self._last = now
        filled = self.width * done // max(total, 1)
        self.stream.write(f"\r[{'#' * filled}{'.' * (self.width - filled)}] {done}/{total} {self.unit}")
        if done == total:
            self.stream.write("\n")
        self.stream.flush()
