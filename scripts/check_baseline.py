#!/usr/bin/env python3
"""CI's regression check of success rates, and the maker of its baseline.

check:  check_baseline.py check BASELINE_DIR RUN_DIR
        Fails (exit 1) when a (task, variant, planner, sampler) success rate moved out of band --
        its Wilson 95% interval no longer overlaps the baseline's -- or when runs.csv without its
        timing columns (metrics.json says which) no longer hashes to the committed value
        (behaviour changed even if rates stayed in band). Prints a table of every cell, marking
        what moved.
make:   check_baseline.py make BASELINE_DIR RUN_DIR
        Writes BASELINE_DIR/quick.csv and BASELINE_DIR/quick.sha256 from a run (`make baseline`).
"""
from atomic_write import write_atomically
import csv
import hashlib
import json
import os
import sys


def timing_columns(run_dir):
    with open(os.path.join(run_dir, "metrics.json")) as f:
        return {m["column"] for m in json.load(f) if m["timing"]}


def runs_hash(run_dir):
    """sha256 of runs.csv without its timing columns, header included, lines as written."""
    timing = timing_columns(run_dir)
    h = hashlib.sha256()
    with open(os.path.join(run_dir, "runs.csv"), newline="") as f:
        rows = csv.reader(f)
        header = next(rows)
        keep = [i for i, c in enumerate(header) if c not in timing]
        h.update((",".join(header[i] for i in keep) + "\n").encode())
        for row in rows:
            h.update((",".join(row[i] for i in keep) + "\n").encode())
    return h.hexdigest()


def read_table(run_dir):
    with open(os.path.join(run_dir, "table.csv"), newline="") as f:
        rows = list(csv.DictReader(f))
    out = {}
    for r in rows:
        out[(r["task"], r["variant"], r["planner"], r["sampler"])] = {
            "runs": int(r["runs"]),
            "successes": int(r["successes"]),
            "rate": float(r["success_rate"]),
            "low": float(r["success_rate_ci_low"]),
            "high": float(r["success_rate_ci_high"]),
        }
    return out


def write_text(path, text):
    write_atomically(path, lambda f: f.write(text), binary=False)


def make(baseline_dir, run_dir):
    table = read_table(run_dir)
    lines = ["task,variant,planner,sampler,runs,successes,success_rate,success_ci_low,success_ci_high"]
    for (task, variant, planner, sampler), c in table.items():
        lines.append(f"{task},{variant},{planner},{sampler},{c['runs']},{c['successes']},{c['rate']:.6g},"
                     f"{c['low']:.6g},{c['high']:.6g}")
    os.makedirs(baseline_dir, exist_ok=True)
    write_text(os.path.join(baseline_dir, "quick.csv"), "\n".join(lines) + "\n")
    write_text(os.path.join(baseline_dir, "quick.sha256"), runs_hash(run_dir) + "\n")
    print(f"baseline written to {baseline_dir}: {len(table)} cells")


def check(baseline_dir, run_dir):
    with open(os.path.join(baseline_dir, "quick.csv"), newline="") as f:
        base = {(r["task"], r["variant"], r["planner"], r["sampler"]): r for r in csv.DictReader(f)}
    now = read_table(run_dir)
    moved = []
    print(f"{'cell':32} {'baseline':>22} {'now':>22}  status")
    for key in sorted(set(base) | set(now)):
        b, n = base.get(key), now.get(key)
        if b is None or n is None:
            moved.append(key)
            print(f"{' '.join(key):32} {'-' if b is None else b['success_rate']:>22} {'-' if n is None else n['rate']:>22}  MISSING")
            continue
        lo, hi = float(b["success_ci_low"]), float(b["success_ci_high"])
        overlap = n["low"] <= hi and lo <= n["high"]
        status = "ok" if overlap else "MOVED"
        if not overlap:
            moved.append(key)
        print(f"{' '.join(key):32} {float(b['success_rate']):6.3f} [{lo:.3f},{hi:.3f}]"
              f"  {n['rate']:6.3f} [{n['low']:.3f},{n['high']:.3f}]  {status}")
    with open(os.path.join(baseline_dir, "quick.sha256")) as f:
        expected = f.read().strip()
    actual = runs_hash(run_dir)
    hash_ok = actual == expected
    print(f"runs.csv without timing columns: sha256 {actual} ({'matches' if hash_ok else 'differs from ' + expected})")
    if moved:
        print(f"FAIL: {len(moved)} success rate(s) moved out of the baseline's band; if intended, run `make baseline`")
    if not hash_ok:
        print("FAIL: the quick plan's runs changed; if intended, run `make baseline`")
    return 0 if not moved and hash_ok else 1


if __name__ == "__main__":
    if len(sys.argv) != 4 or sys.argv[1] not in ("check", "make"):
        sys.exit(__doc__)
    if sys.argv[1] == "make":
        make(sys.argv[2], sys.argv[3])
    else:
        sys.exit(check(sys.argv[2], sys.argv[3]))
