#!/usr/bin/env python3
"""Table 1 of the paper beside ours: the collection's success rate (with its 95% Wilson
interval) and m per task, from the distribution files `rrtbench collect` wrote.

usage: collection_table.py PAPER_TABLE1.csv OUT.csv DIST.json...
"""
from atomic_write import write_atomically
import csv
import json
import os
import sys


def main(argv):
    if len(argv) < 4:
        sys.exit(__doc__)
    paper_file, out_file, dist_files = argv[1], argv[2], argv[3:]
    with open(paper_file, newline="") as f:
        paper = {int(row["task"]): row for row in csv.DictReader(f)}
    rows = []
    for path in dist_files:
        with open(path) as f:
            d = json.load(f)
        name = d["scenario"]
        if not name.startswith("task") or not name[4:].isdigit():
            sys.exit(f"{path}: scenario {name!r} is not one of the paper's tasks")
        task = int(name[4:])
        if task not in paper:
            sys.exit(f"{path}: task {task} is not in {paper_file}")
        c, p = d["collection"], paper[task]
        lo, hi = c["success_wilson95"]
        rows.append({
            "task": task,
            "construction_queries": c["construction_queries"],
            "tests": c["tests"],
            "successes": c["successes"],
            "runs": c["runs"],
            "success_rate": f'{c["success_rate"]:.4f}',
            "success_ci95_low": f"{lo:.4f}",
            "success_ci95_high": f"{hi:.4f}",
            "paper_success_rate": p["success_rate"],
            "paper_in_ci": str(lo <= float(p["success_rate"]) <= hi).lower(),
            "m": d["m"],
            "paper_m": p["m"],
        })
    rows.sort(key=lambda r: r["task"])
    def write(f):
        w = csv.DictWriter(f, fieldnames=list(rows[0].keys()), lineterminator="\n")
        w.writeheader()
        w.writerows(rows)

    write_atomically(out_file, write, binary=False)


if __name__ == "__main__":
    main(sys.argv)
