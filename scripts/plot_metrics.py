#!/usr/bin/python3
"""Plots a run's per-cell metrics against the paper: one PNG per task, one panel per tabulated run
metric (their names and labels from metrics.json beside table.csv, which rrtbench writes from its
metric registry), each (variant, planner, sampler) cell a point with its 95% interval, the paper's
value a red x beside it where the paper has one. A task with more than three variants (a
sensitivity study, drawn by scripts/sensitivity.py) has only its base variant's cells drawn.

    plot_metrics.py --table DIR/table.csv --paper results/paper --out-dir DIR/figures

Writes OUT-DIR/metrics_taskN.png for every task in table.csv (atomically). The paper's values
come from results/paper/table2.csv (tasks 1-3), table3.csv (task 4) and table4.csv (task 5), for
the rrt planner on the base variant only; empty values (e.g. task 5 path metres) are skipped.
Needs matplotlib (Debian python3-matplotlib).
"""

from atomic_write import save_png
import argparse
import csv
import glob
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.lines import Line2D  # noqa: E402

DPI = 150
MAX_VARIANTS = 3  # more variants of a task: only its base variant is drawn
RUN = "#2c7bb6"
PAPER = "#d7191c"


def fail(msg):
    sys.stderr.write(f"plot_metrics.py: {msg}\n")
    sys.exit(2)


def number(s):
    try:
        return float(s) if s not in (None, "") else None
    except ValueError:
        return None


def read_metrics(table_path):
    """The tabulated metrics (table name, label, summary) of metrics.json beside table.csv."""
    path = os.path.join(os.path.dirname(table_path) or ".", "metrics.json")
    try:
        with open(path) as f:
            metrics = json.load(f)
        return [(m["table_name"], m["label"], m["summary"]) for m in metrics if m["table_name"]]
    except (OSError, ValueError, KeyError, TypeError) as e:
        fail(f"{path}: not rrtbench's metrics.json ({e})")


def read_table(path, metrics):
    if not os.path.isfile(path):
        fail(f"{path}: no such file")
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    need = {"task", "variant", "planner", "sampler"} | {m + s for m, _, _ in metrics for s in ("", "_ci_low", "_ci_high")}
    if not rows or not need <= set(rows[0]):
        fail(f"{path}: not a rrtbench table.csv (needs columns {', '.join(sorted(need))})")
    return rows


def read_paper(paper_dir):
    if not os.path.isdir(paper_dir):
        fail(f"{paper_dir}: no such directory")
    values = {}
    for path in sorted(glob.glob(os.path.join(paper_dir, "table*.csv"))):
        with open(path, newline="") as f:
            for r in csv.DictReader(f):
                if "task" in r and "sampler" in r:
                    values[(str(r["task"]).removeprefix("task"), r["sampler"])] = r
    if not values:
        fail(f"{paper_dir}: no paper tables (table*.csv with task,sampler columns)")
    return values


def value_and_ci(row, key):
    return tuple(number(row.get(k)) for k in (key, key + "_ci_low", key + "_ci_high"))


def cell_label(row, planners, variants):
    parts = [row["variant"]] if len(variants) > 1 else []
    parts += [row["planner"]] if len(planners) > 1 else []
    return " ".join(parts + [row["sampler"]])


def save(fig, out):
    save_png(fig, out, DPI)


def plot_task(task, rows, paper, metrics, out):
    planners = {r["planner"] for r in rows}
    variants = {r["variant"] for r in rows}
    samplers = [cell_label(r, planners, variants) for r in rows]
    fig, axes = plt.subplots(1, len(metrics), figsize=(3.0 * len(metrics), 3.4 + 0.25 * (len(planners) > 1)),
                             dpi=DPI, squeeze=False)
    for ax, (key, label, summary) in zip(axes[0], metrics):
        xs = range(len(samplers))
        any_paper = False
        for i, r in enumerate(rows):
            v, lo, hi = value_and_ci(r, key)
            if v is not None:
                err = [[v - lo], [hi - v]] if lo is not None and hi is not None else None
                ax.errorbar([i - 0.1], [v], yerr=err, fmt="o", color=RUN, ms=5, capsize=3, lw=1.2)
            papers = r["planner"] == "rrt" and r["variant"] == "base"
            pv = number(paper.get((task, r["sampler"]), {}).get(key)) if papers else None
            if pv is not None:
                any_paper = True
                ax.plot([i + 0.12], [pv], "x", color=PAPER, ms=7, mew=2)
        ax.set_xticks(list(xs))
        ax.set_xticklabels(samplers, rotation=30, ha="right", fontsize=8)
        ax.set_xlim(-0.6, len(samplers) - 0.4)
        ax.set_title(label, fontsize=9)
        ax.tick_params(axis="y", labelsize=7)
        ax.grid(axis="y", color="#dddddd", lw=0.6)
        ax.set_axisbelow(True)
        if summary == "proportion":
            ax.set_ylim(0.0, 1.02)
        if not any_paper:
            ax.text(0.5, 0.97, "no paper value", transform=ax.transAxes, ha="center", va="top",
                    fontsize=7, color=PAPER)
    runs = rows[0].get("runs", "?")
    fig.suptitle(f"Task {task}: this run ({runs} runs per cell, 95% intervals) vs. the paper", fontsize=11)
    fig.legend(handles=[Line2D([], [], marker="o", color=RUN, label="this run (95% interval)"),
                        Line2D([], [], marker="x", color=PAPER, ls="none", mew=2, label="paper")],
               loc="upper right", fontsize=8, frameon=False)
    fig.tight_layout(rect=(0, 0, 1, 0.92))
    save(fig, out)
    plt.close(fig)


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--table", required=True, help="table.csv of a `rrtbench reproduce` run")
    p.add_argument("--paper", required=True, help="directory of the paper's tables (results/paper)")
    p.add_argument("--out-dir", required=True, help="directory for metrics_taskN.png (created)")
    a = p.parse_args()
    metrics = read_metrics(a.table)
    rows = read_table(a.table, metrics)
    paper = read_paper(a.paper)
    os.makedirs(a.out_dir, exist_ok=True)
    tasks = list(dict.fromkeys(r["task"] for r in rows))
    for t in tasks:
        n = t.removeprefix("task")
        out = os.path.join(a.out_dir, f"metrics_task{n}.png")
        mine = [r for r in rows if r["task"] == t]
        # Beyond a few variants the cells are a study's, which scripts/sensitivity.py draws per
        # factor; here, the base variant's against the paper.
        if len({r["variant"] for r in mine}) > MAX_VARIANTS:
            mine = [r for r in mine if r["variant"] == "base"]
        plot_task(n, mine, paper, metrics, out)
        print(f"wrote {out}")


if __name__ == "__main__":
    main()
