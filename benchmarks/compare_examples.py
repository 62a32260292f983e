"""How far every example's answer moves between two installs of adjust (a change that should keep numbers).

Run:  python benchmarks/compare_examples.py --before OTHER_CHECKOUT/.venv/bin/adjust [--after adjust]

Each example (``examples/*.toml``, ``examples/*/*.toml``, the 48-photo city archive left out) is
solved by both commands (``adjust solve FILE --json OUT --quiet``, run in the folder of the
command's checkout) and the JSON compared: the largest station move in units of its smaller σ, the
largest relative change of a station covariance entry, how many iteration counts differ, and the
largest absolute change of a redundancy number (quantities that are zero for r = 0 show as noise).
"""

from __future__ import annotations

import argparse
import json
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]


def solve_all(command, folder):
    """{example name: its JSON, or the exit status} for one ``adjust`` command."""
    out = {}
    checkout = Path(command).resolve().parents[2] if Path(command).is_absolute() else ROOT
    examples = sorted(ROOT.glob("examples/*.toml")) + sorted(ROOT.glob("examples/*/*.toml"))
    for example in (e for e in examples if "city_archive" not in e.name):
        name = str(example.relative_to(ROOT))
        target = Path(folder) / (example.stem + ".json")
        done = subprocess.run([command, "solve", str(example), "--json", str(target), "--quiet"], cwd=checkout,
                              capture_output=True, text=True)
        out[name] = json.loads(target.read_text()) if done.returncode == 0 else done.returncode
    return out


def redundancy_numbers(document):
    found = [o["redundancy_number"] for o in document.get("observations", []) if o.get("redundancy_number") is not None]
    for landmark in document.get("landmarks", {}).values():
        found += [r for r in landmark.get("redundancy_numbers") or [] if r is not None]
    return np.array(found, dtype=float)


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--before", required=True, help="the adjust command of the other install")
    parser.add_argument("--after", default=shutil.which("adjust") or str(Path(sys.executable).with_name("adjust")))
    args = parser.parse_args(argv)
    with tempfile.TemporaryDirectory() as a, tempfile.TemporaryDirectory() as b:
        before, after = solve_all(args.before, a), solve_all(args.after, b)
    print(f"{'example':48s} {'max |Δxy|/σ':>12s} {'max rel Δcov':>13s} {'Δiterations':>12s} {'max |Δr_i|':>11s}")
    for name, old in before.items():
        new = after[name]
        if not isinstance(old, dict) or not isinstance(new, dict):
            print(f"{name:48s} exit status {old if not isinstance(old, dict) else 0} → "
                  f"{new if not isinstance(new, dict) else 0}")
            continue
        move = cov = 0.0
        for station, s in old["stations"].items():
            t = new["stations"][station]
            move = max(move, float(np.max(np.abs(np.subtract(s["xy"], t["xy"]))) / min(s["sigma"])))
            cov = max(cov, float(np.max(np.abs(np.subtract(s["cov"], t["cov"]))) / np.max(np.abs(s["cov"]))))
        r_old, r_new = redundancy_numbers(old), redundancy_numbers(new)
        dr = float(np.max(np.abs(r_old - r_new))) if r_old.size == r_new.size and r_old.size else 0.0
        print(f"{name:48s} {move:12.1e} {cov:13.1e} {new['iterations'] - old['iterations']:12d} {dr:11.1e}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
