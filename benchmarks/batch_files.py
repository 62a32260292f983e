"""Benchmark: ``adjust batch`` on many problem files, Dask workers against a sequential run.

Run:  python benchmarks/batch_files.py [--count 2000] [--workers 2] [--files-per-task 100] [--folder DIR]
                                       [--kill-at 800]

Writes ``--count`` noisy copies of examples/barcelona_port.toml as JSON problem files (the generator of
tests/batch/test_distributed.py), then times, each into its own output folder:

* ``adjust batch … --workers 0`` — the sequential run, in one process;
* ``adjust batch … --workers N`` — a LocalCluster of N processes (its start included);
* a rerun of the latter over the finished folder (every file skipped).

and checks that the two output folders hold the same files byte for byte.  With ``--kill-at K``, also
a run killed (SIGKILL to it and its workers) once K results exist, and its rerun: the results finished
before the kill must keep their inode and modification time, and the folder must equal the sequential
one.  Each command is a fresh
process (``python -m adjust.cli``), so the times include Python's start and the imports.
"""

import os

for _name in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(_name, "1")

import argparse  # noqa: E402
import filecmp  # noqa: E402
import signal  # noqa: E402
import subprocess  # noqa: E402
import sys  # noqa: E402
import tempfile  # noqa: E402
import time  # noqa: E402
from pathlib import Path  # noqa: E402

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "tests"))
from helpers import write_port_copies  # noqa: E402   the generator of tests/batch/test_distributed.py


def timed(command, cwd):
    """Wall time [s] and the last stderr line of a command that must succeed, run in ``cwd`` (not the
    source tree, whose bare adjust/ folder would shadow the installed package)."""
    start = time.perf_counter()
    done = subprocess.run(command, stderr=subprocess.PIPE, text=True, cwd=cwd)
    elapsed = time.perf_counter() - start
    if done.returncode != 0:
        sys.exit(f"{' '.join(command[:4])} …: exit {done.returncode}: {done.stderr.strip()}")
    return elapsed, done.stderr.strip().splitlines()[-1]


def killed_and_rerun(command, out, reference, kill_at):
    """Kill ``command`` once ``kill_at`` results exist in ``out``, rerun it; two rows of the table."""
    start = time.perf_counter()
    run = subprocess.Popen(command, start_new_session=True, stderr=subprocess.DEVNULL, cwd=out.parent)
    while run.poll() is None and (not out.exists() or len(list(out.glob("p*.json"))) < kill_at):
        time.sleep(0.02)
    os.killpg(run.pid, signal.SIGKILL)
    run.wait()
    killed = time.perf_counter() - start
    finished = {p.name: (p.stat().st_ino, p.stat().st_mtime_ns) for p in out.glob("p*.json")}
    left = len(list(out.glob(".*.tmp")))
    seconds, summary = timed(command, out.parent)
    kept = sum((out / name).stat().st_ino == ino and (out / name).stat().st_mtime_ns == mtime
               for name, (ino, mtime) in finished.items())
    names = sorted(os.listdir(reference))
    same = filecmp.cmpfiles(reference, out, names, shallow=False)[0]
    extra = set(os.listdir(out)) - set(names)
    print(f"killed with {len(finished)} results written and {left} temporaries left; after the rerun "
          f"{kept} of them untouched (inode, mtime), {len(same)} of {len(names)} identical to the sequential "
          f"run, {len(extra)} other files")
    return [(f"killed at >= {kill_at} results", killed, f"{len(finished)} written"),
            ("rerun of the killed run", seconds, summary)]


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--count", type=int, default=2000)
    parser.add_argument("--workers", type=int, default=2)
    parser.add_argument("--files-per-task", type=int, default=100)
    parser.add_argument("--folder", help="work folder (default: a temporary one)")
    parser.add_argument("--kill-at", type=int, help="also kill a run once this many results exist, and rerun it")
    args = parser.parse_args()
    work = Path(args.folder or tempfile.mkdtemp(prefix="adjust-batch-")).resolve()
    paths = write_port_copies(work / "in", args.count, digits=5)
    base = [sys.executable, "-m", "adjust.cli", "batch", *paths, "--no-progress",
            "--files-per-task", str(args.files_per_task)]
    rows = [("sequential (--workers 0)", *timed(base + ["--out", str(work / "sequential"), "--workers", "0"], work)),
            (f"dask (--workers {args.workers})",
             *timed(base + ["--out", str(work / "dask"), "--workers", str(args.workers)], work)),
            (f"rerun, all done (--workers {args.workers})",
             *timed(base + ["--out", str(work / "dask"), "--workers", str(args.workers)], work))]
    if args.kill_at:
        rows += killed_and_rerun(base + ["--out", str(work / "killed"), "--workers", str(args.workers)],
                                 work / "killed", work / "sequential", args.kill_at)
    names = sorted(os.listdir(work / "sequential"))
    match, mismatch, errors = filecmp.cmpfiles(work / "sequential", work / "dask", names, shallow=False)
    print(f"{args.count} files in a temporary folder; {len(match)} outputs identical byte for byte, "
          f"{len(mismatch) + len(errors)} differ or are missing; {os.cpu_count()} processors")
    print(f"{'run':40} {'wall s':>8} {'ms/file':>8}  summary")
    for label, seconds, summary in rows:
        print(f"{label:40} {seconds:8.2f} {1000 * seconds / args.count:8.2f}  {summary}")
    return 0 if not mismatch and not errors and len(match) == args.count else 1


if __name__ == "__main__":
    sys.exit(main())
