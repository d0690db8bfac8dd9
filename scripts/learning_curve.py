#!/usr/bin/python3
"""How many collection runs each learned sampler needs: a samplers run's learning curve.

    learning_curve.py --run-dir DIR

DIR is a `rrtbench reproduce` output directory of scenarios/experiments/samplers.json (or any plan
whose variants have the factor "collection runs", each level a number of collection runs per
construction query). Each variant has its own S (DIR/distributions/VARIANT/TASK.json; the base
variant's is DIR/distributions/TASK.json), and |S| is read from there. Only the rrt planner is read.

Estimates and intervals are scripts/sensitivity.py's: table.csv's estimate with the cluster-robust
95% interval over random queries (a proportion's never narrower than its Wilson interval), and a
difference between two samplers paired by query (every sampler and variant of a task runs the same
query starts). The intervals are over queries and trials for the one S each level collected: how a
second collection of the same size would differ is not in them.

Writes, each file atomically:
  DIR/learning_curve.csv   per (task, sampler, level, metric) for success rate and tree density:
                           |S|, the estimate with its interval, and the paired difference from
                           C-PDF at the same level with its interval (U-PDF, GB-PDF and Halton,
                           which learn nothing, at the base level only);
  DIR/learning_pairs.csv   per (task, level) and every pair of learners: the paired difference in
                           success rate with its interval, and which is ahead when it excludes 0;
  DIR/LEARNING.md          per task, each learner's success and density at each |S|, and which
                           learner wins at which |S| (the highest estimate; "ahead" only when its
                           paired difference from every other learner excludes 0);
  DIR/figures/learning_curve_success.png, learning_curve_density.png   one panel per task: the
                           metric against |S| per learner, the non-learning samplers as bands.
"""

from atomic_write import save_png, write_atomically
from sensitivity import (BASE, SAMPLER_NAMES, Cell, InputError, csv_text, difference, fmt, read_cells,
                         read_variants, sampler_rank, task_number)
import argparse
import json
import os
import sys

FACTOR = "collection runs"
LEARNERS = ["custom", "custom-joint", "gmm", "kde"]
CURVE_METRICS = [("success_rate", "success rate"), ("tree_density", "tree density (vertices)")]
REFERENCE = "custom"
COLUMNS = ["task", "sampler", "collection_runs", "variant", "S", "metric", "queries", "estimate", "ci_low", "ci_high",
           "vs_custom", "vs_custom_ci_low", "vs_custom_ci_high"]
PAIR_COLUMNS = ["task", "collection_runs", "variant", "S", "sampler_a", "sampler_b", "difference", "ci_low", "ci_high",
                "ahead"]


def clean(v):
    """A difference of means as the CSV shows it: rounding noise (e.g. -1.1e-17 for 0) dropped."""
    return None if v is None else round(v, 12) + 0.0


def sample_count(run_dir, task, variant):
    path = os.path.join(run_dir, "distributions", *([] if variant == BASE else [variant]), task + ".json")
    try:
        with open(path) as f:
            return int(json.load(f)["m"])
    except OSError as e:
        raise InputError(f"{path}: {e.strerror}")
    except (ValueError, KeyError, TypeError) as e:
        raise InputError(f"{path}: not an rrtbench distribution ({e})")


def build(run_dir):
    variants = read_variants(run_dir)
    cells = read_cells(run_dir)
    tasks = sorted({k[0] for k in cells}, key=lambda t: (task_number(t), t))
    rows = []
    for task in tasks:
        curve = {v: lv for v, (factor, lv, _) in variants.get(task, {}).items() if factor == FACTOR}
        base_levels = {bl for v, (factor, _, bl) in variants.get(task, {}).items() if factor == FACTOR}
        if not curve:
            continue
        if len(base_levels) != 1 or not isinstance(next(iter(base_levels)), (int, float)):
            raise InputError(f"{task}: the base variant's collection runs are not known (a '{FACTOR}' level must "
                             "be the value of an override, as a sweep's are)")
        levels = [(BASE, next(iter(base_levels)))] + sorted(curve.items(), key=lambda kv: kv[1])
        samplers = sorted({k[2] for k in cells if k[0] == task}, key=sampler_rank)
        for variant, level in levels:
            m = sample_count(run_dir, task, variant) if any((task, variant, s, "success_rate") in cells
                                                             for s in LEARNERS) else None
            for s in samplers:
                if s not in LEARNERS and variant != BASE:
                    continue
                for metric, _ in CURVE_METRICS:
                    cell = cells.get((task, variant, s, metric))
                    if cell is None:
                        continue
                    r, lo, hi, _, k = cell.interval()
                    ref = cells.get((task, variant, REFERENCE, metric))
                    d = difference(cell, ref) if s in LEARNERS and s != REFERENCE and ref else (None, None, None, "")
                    rows.append({"task": task, "sampler": s, "collection_runs": level if s in LEARNERS else "",
                                 "variant": variant, "S": m if s in LEARNERS else "", "metric": metric, "queries": k,
                                 "estimate": r, "ci_low": lo, "ci_high": hi,
                                 "vs_custom": clean(d[0]), "vs_custom_ci_low": clean(d[1]),
                                 "vs_custom_ci_high": clean(d[2]), "_cell": cell})
    return tasks, rows


def pairs(rows):
    """Every pair of learners at every level of every task, on success rate."""
    out = []
    for task in dict.fromkeys(r["task"] for r in rows):
        mine = [r for r in rows if r["task"] == task and r["metric"] == "success_rate" and r["sampler"] in LEARNERS]
        for variant in dict.fromkeys(r["variant"] for r in mine):
            at = sorted((r for r in mine if r["variant"] == variant), key=lambda r: LEARNERS.index(r["sampler"]))
            for i, a in enumerate(at):
                for b in at[i + 1:]:
                    d, lo, hi, _ = difference(a["_cell"], b["_cell"])
                    ahead = "" if lo is None else a["sampler"] if lo > 0 else b["sampler"] if hi < 0 else ""
                    out.append({"task": task, "collection_runs": a["collection_runs"], "variant": variant, "S": a["S"],
                                "sampler_a": a["sampler"], "sampler_b": b["sampler"], "difference": clean(d),
                                "ci_low": clean(lo), "ci_high": clean(hi), "ahead": ahead})
    return out


def interval_text(r):
    if r["estimate"] is None:
        return "–"
    if r["ci_low"] is None:
        return fmt(r["estimate"])
    digits = 2 if r["metric"] == "success_rate" else 0
    return f"{r['estimate']:.{digits}f} [{r['ci_low']:.{digits}f}, {r['ci_high']:.{digits}f}]"


def winner_sentence(task_rows, variant, level, m):
    """Which learner has the highest success at this level, and whether it is ahead of every other."""
    mine = [r for r in task_rows if r["variant"] == variant and r["metric"] == "success_rate" and r["sampler"] in LEARNERS
            and r["estimate"] is not None]
    if not mine:
        return None
    mine.sort(key=lambda r: -r["estimate"])
    best = mine[0]
    behind, tied = [], []
    for other in mine[1:]:
        d, lo, hi, _ = difference(best["_cell"], other["_cell"])
        (behind if lo is not None and lo > 0 else tied).append((other, d, lo, hi))
    name = SAMPLER_NAMES.get(best["sampler"], best["sampler"])
    text = f"|S| = {m} ({level} runs): **{name}** {interval_text(best)}"
    if not tied:
        text += ", ahead of every other learner (paired differences exclude 0)"
    else:
        text += ("; not told apart from " + ", ".join(
            f"{SAMPLER_NAMES.get(o['sampler'], o['sampler'])} ({d:+.2f} [{lo:+.2f}, {hi:+.2f}])" if lo is not None
            else SAMPLER_NAMES.get(o['sampler'], o['sampler']) for o, d, lo, hi in tied))
        if behind:
            text += "; ahead of " + ", ".join(SAMPLER_NAMES.get(o["sampler"], o["sampler"]) for o, *_ in behind)
    return text


def report(tasks, rows, figures_dir, run_dir):
    out = ["# Learned samplers and their learning curves (learning_curve.csv)", "",
           "Each learned sampler (C-PDF and C*-PDF, the paper's histograms; GMM, a Gaussian mixture by EM with "
           "components by BIC; KDE, a Gaussian kernel density with Scott's bandwidth) is fitted from S collected "
           "with 5, 10, 20 and 40 collection runs per construction query, and planned on the same random queries. "
           "Intervals are 95 % over queries (scripts/sensitivity.py's); each level has one collection, so how a "
           "second S of the same size would differ is not in them. A learner *wins* a level with the highest "
           "success; it is *ahead* only when its paired difference from every other learner excludes 0.", ""]
    for name in ("learning_curve_success.png", "learning_curve_density.png"):
        path = os.path.join(figures_dir, name)
        if os.path.isfile(path):
            out += [f"![{name[:-4].replace('_', ' ')}]({os.path.relpath(path, run_dir).replace(os.sep, '/')})", ""]
    for task in tasks:
        task_rows = [r for r in rows if r["task"] == task]
        if not task_rows:
            continue
        levels = list(dict.fromkeys((r["variant"], r["collection_runs"], r["S"]) for r in task_rows
                                    if r["sampler"] in LEARNERS))
        levels.sort(key=lambda v: v[1])
        out += [f"## Task {task_number(task)}", ""]
        for metric, label in CURVE_METRICS:
            header = ["sampler"] + [f"{lv} runs, \\|S\\| = {m}" for _, lv, m in levels]
            table = []
            for s in sorted({r["sampler"] for r in task_rows}, key=sampler_rank):
                if s in LEARNERS:
                    cols = []
                    for variant, _, _ in levels:
                        hit = [r for r in task_rows if r["sampler"] == s and r["variant"] == variant and r["metric"] == metric]
                        cols.append(interval_text(hit[0]) if hit else "–")
                else:
                    hit = [r for r in task_rows if r["sampler"] == s and r["metric"] == metric]
                    cols = [interval_text(hit[0]) + " (learns nothing)" if hit else "–"] + [""] * (len(levels) - 1)
                table.append([SAMPLER_NAMES.get(s, s)] + cols)
            out += [f"{label.capitalize()}:", "", "| " + " | ".join(header) + " |",
                    "|" + "---|" * len(header)] + ["| " + " | ".join(r) + " |" for r in table] + [""]
        header = ["pair (a − b)"] + [f"{lv} runs" for _, lv, _ in levels]
        table = []
        task_pairs = [p for p in pairs(task_rows)]
        for a_name, b_name in dict.fromkeys((p["sampler_a"], p["sampler_b"]) for p in task_pairs):
            cols = []
            for variant, _, _ in levels:
                hit = [p for p in task_pairs if p["variant"] == variant and p["sampler_a"] == a_name and p["sampler_b"] == b_name]
                p = hit[0] if hit else None
                if not p or p["difference"] is None:
                    cols.append("–")
                elif p["ci_low"] is None:
                    cols.append(f"{p['difference']:+.2f}")
                else:
                    mark = " **" + SAMPLER_NAMES.get(p["ahead"], p["ahead"]) + "**" if p["ahead"] else ""
                    cols.append(f"{p['difference']:+.2f} [{p['ci_low']:+.2f}, {p['ci_high']:+.2f}]{mark}")
            table.append([f"{SAMPLER_NAMES.get(a_name, a_name)} − {SAMPLER_NAMES.get(b_name, b_name)}"] + cols)
        out += ["Success differences between learners, paired by query (bold: the one ahead, when the interval "
                "excludes 0; learning_pairs.csv):", "", "| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
        out += ["| " + " | ".join(r) + " |" for r in table] + [""]
        out += ["Which learner wins:", ""]
        for variant, lv, m in levels:
            s = winner_sentence(task_rows, variant, lv, m)
            if s:
                out += [f"- {s}"]
        out += [""]
    return "\n".join(out)


def plot(tasks, rows, figures_dir):
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        sys.stderr.write("learning_curve.py: no matplotlib: figures skipped\n")
        return []
    colours = {"uniform": "#2c7bb6", "goal-bias": "#fdae61", "halton": "#7b3294", "custom": "#1a9641",
               "custom-joint": "#d7191c", "gmm": "#008080", "kde": "#a6611a"}
    shown = [t for t in tasks if any(r["task"] == t for r in rows)]
    written = []
    os.makedirs(figures_dir, exist_ok=True)
    for metric, label in CURVE_METRICS:
        fig, axes = plt.subplots(1, len(shown), figsize=(3.3 * len(shown), 3.2), squeeze=False)
        for j, task in enumerate(shown):
            ax = axes[0][j]
            mine = [r for r in rows if r["task"] == task and r["metric"] == metric and r["estimate"] is not None]
            sizes = sorted({r["S"] for r in mine if r["S"] != ""})
            for s in sorted({r["sampler"] for r in mine}, key=sampler_rank):
                pts = sorted((r for r in mine if r["sampler"] == s), key=lambda r: r["S"] if r["S"] != "" else 0)
                c = colours.get(s, "grey")
                if s not in LEARNERS:
                    r = pts[0]
                    ax.axhline(r["estimate"], color=c, ls="--", lw=0.8, label=SAMPLER_NAMES.get(s, s))
                    if r["ci_low"] is not None and sizes:
                        ax.fill_between([sizes[0], sizes[-1]], r["ci_low"], r["ci_high"], color=c, alpha=0.08, lw=0)
                    continue
                x = [r["S"] for r in pts]
                y = [r["estimate"] for r in pts]
                lo = [max(0.0, r["estimate"] - r["ci_low"]) if r["ci_low"] is not None else 0 for r in pts]
                hi = [max(0.0, r["ci_high"] - r["estimate"]) if r["ci_high"] is not None else 0 for r in pts]
                ax.errorbar(x, y, yerr=[lo, hi], color=c, marker="o", ms=3, lw=1.2, capsize=2,
                            label=SAMPLER_NAMES.get(s, s))
            if sizes:
                ax.set_xscale("log")
                ax.set_xticks(sizes)
                ax.set_xticklabels([str(v) for v in sizes], fontsize=6, rotation=45)
                ax.minorticks_off()
            ax.set_title(f"Task {task_number(task)}", fontsize=9)
            ax.set_xlabel("|S| (samples collected)", fontsize=7)
            ax.tick_params(labelsize=6)
            if j == 0:
                ax.set_ylabel(label, fontsize=8)
        handles, names = axes[0][0].get_legend_handles_labels()
        fig.suptitle(f"{label.capitalize()} against the size of S (95 % intervals over queries; dashed, with their "
                     "intervals shaded: the samplers that learn nothing)", fontsize=9, y=0.995)
        fig.legend(handles, names, loc="upper center", ncol=len(names), fontsize=7, bbox_to_anchor=(0.5, 0.94),
                   frameon=False)
        fig.tight_layout(rect=(0, 0, 1, 0.86))
        path = os.path.join(figures_dir, f"learning_curve_{metric.split('_')[0] if metric != 'tree_density' else 'density'}.png")
        save_png(fig, path, 120)
        plt.close(fig)
        written.append(path)
    return written


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--run-dir", required=True)
    a = p.parse_args()
    try:
        tasks, rows = build(a.run_dir)
    except InputError as e:
        sys.stderr.write(f"learning_curve.py: {e}\n")
        return 2
    if not rows:
        sys.stderr.write(f"learning_curve.py: {a.run_dir}: no variants of factor \"{FACTOR}\": not a samplers run\n")
        return 2
    figures_dir = os.path.join(a.run_dir, "figures")
    write_atomically(os.path.join(a.run_dir, "learning_curve.csv"),
                     lambda f: f.write(csv_text(COLUMNS, [{k: v for k, v in r.items() if k != "_cell"} for r in rows])),
                     binary=False)
    write_atomically(os.path.join(a.run_dir, "learning_pairs.csv"), lambda f: f.write(csv_text(PAIR_COLUMNS, pairs(rows))),
                     binary=False)
    for path in plot(tasks, rows, figures_dir):
        print(path)
    write_atomically(os.path.join(a.run_dir, "LEARNING.md"), lambda f: f.write(report(tasks, rows, figures_dir, a.run_dir)),
                     binary=False)
    return 0


if __name__ == "__main__":
    sys.exit(main())
