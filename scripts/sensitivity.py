#!/usr/bin/python3
"""What moves what: a sensitivity run's cells against its base variant and against the paper.

    sensitivity.py --run-dir DIR [--paper results/paper]

DIR is a `rrtbench reproduce` output directory of a plan with variants (e.g.
scenarios/experiments/sensitivity.json). Its run_config.json says each variant's factor and level
(docs/EXPERIMENTS.md), its table.csv has our estimate and 95% interval per (task, variant, planner,
sampler). Only the rrt planner is read. Writes, each file atomically:

  DIR/sensitivity.csv   per (task, factor, level, sampler, metric): ours with its interval, the
                        base variant's, whether the interval moved off the base's (no overlap:
                        "up"/"down"), and the paper's value with whether it lies in ours;
  DIR/fit.csv           per (task, variant): the paper's cells in our intervals (a mean of one
                        value has none: neither in nor moved), and the normalised distance to
                        the paper (below), ranked within the task among the variants run with
                        every sampler of the task (the others have no rank);
  DIR/SENSITIVITY.md    the best-fitting variant per task, a "what moves what" table, and one
                        sentence per (task, factor) generated from sensitivity.csv;
  DIR/figures/sensitivity_taskN.png  per task, each metric against each factor, the paper's value
                        a dashed line per sampler (needs matplotlib).

Normalised distance of a variant to the paper: the mean, over the paper's cells of the task with a
value on both sides, of |ours - paper| / max(|ours|, |paper|), the symmetric relative difference (0
when equal, 1 at most; every metric weighs alike whatever its unit). The paper's cells are
Tables 2-4 (success, tree density, connectivity, path vertices, path metres per sampler).
"""

from atomic_write import save_png, write_atomically
import argparse
import csv
import io
import json
import math
import os
import sys

METRICS = [("success_rate", "success rate"), ("tree_density", "tree density"), ("connectivity", "connectivity"),
           ("path_vertices", "path vertices"), ("path_m", "path length (m)")]
SAMPLER_NAMES = {"uniform": "U-PDF", "goal-bias": "GB-PDF", "custom": "C-PDF", "custom-joint": "C*-PDF"}
SAMPLER_ORDER = ["uniform", "goal-bias", "custom", "custom-joint"]
PAPER_TABLES = ["table2.csv", "table3.csv", "table4.csv"]
BASE = "base"


class InputError(Exception):
    pass


def number(s):
    try:
        v = float(s)
    except (TypeError, ValueError):
        return None
    return v if math.isfinite(v) else None


def read_csv_rows(path, required):
    try:
        with open(path, newline="") as f:
            rows = list(csv.DictReader(f))
    except OSError as e:
        raise InputError(f"{path}: {e.strerror}")
    if rows and not set(required) <= set(rows[0]):
        raise InputError(f"{path}: missing columns {sorted(set(required) - set(rows[0]))}")
    return rows


def task_number(task):
    digits = "".join(ch for ch in task if ch.isdigit())
    return int(digits) if digits else 0


def sampler_rank(s):
    return (SAMPLER_ORDER.index(s) if s in SAMPLER_ORDER else len(SAMPLER_ORDER), s)


def read_paper(paper_dir):
    """(task number, sampler, metric) -> the paper's value."""
    paper = {}
    for name in PAPER_TABLES:
        for r in read_csv_rows(os.path.join(paper_dir, name), ["task", "sampler"]):
            for m, _ in METRICS:
                v = number(r.get(m))
                if v is not None:
                    paper[(int(r["task"]), r["sampler"], m)] = v
    return paper


def pointer_value(doc, pointer):
    """The value at an RFC 6901 pointer, or None."""
    node = doc
    for token in pointer.split("/")[1:]:
        token = token.replace("~1", "/").replace("~0", "~")
        if isinstance(node, dict) and token in node:
            node = node[token]
        elif isinstance(node, list) and token.isdigit() and int(token) < len(node):
            node = node[int(token)]
        else:
            return None
    return node


def read_variants(run_dir):
    """task name -> {variant: (factor, level, base level)}; the base level is the base scenario's
    value where the variant sets its level (a numeric level equal to one of its overrides), else
    "base"."""
    path = os.path.join(run_dir, "run_config.json")
    try:
        with open(path) as f:
            config = json.load(f)
        tasks = config["tasks"]
    except OSError as e:
        raise InputError(f"{path}: {e.strerror}")
    except (ValueError, KeyError, TypeError) as e:
        raise InputError(f"{path}: not a run configuration ({e})")
    out = {}
    for t in tasks:
        # The path as reproduce resolved it: from where it ran, which make runs from the repository root.
        file = t.get("scenario", "")
        if not os.path.isabs(file) and not os.path.exists(file):
            file = os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))), file)
        try:
            with open(file) as f:
                scenario = json.load(f)
        except (OSError, ValueError, KeyError, TypeError) as e:
            raise InputError(f"{path}: task {t.get('task')}: cannot read its scenario ({e})")
        name = scenario.get("name", f"task{t['task']}")
        variants = {}
        for v in t.get("variants", []):
            level = v.get("level", v["name"])
            base_level = "base"
            if isinstance(level, (int, float)) and not isinstance(level, bool):
                for pointer, value in v.get("overrides", {}).items():
                    if value == level and isinstance(pointer_value(scenario, pointer), (int, float)):
                        base_level = pointer_value(scenario, pointer)
                        break
            variants[v["name"]] = (v.get("factor", v["name"]), level, base_level)
        out[name] = variants
    return out


def cell(row, metric):
    return number(row.get(metric)), number(row.get(metric + "_ci_low")), number(row.get(metric + "_ci_high"))


def has_interval(c):
    """table.csv gives a mean of one value a zero-width interval at it: that is no interval."""
    v, lo, hi = c
    return None not in (v, lo, hi) and hi > lo


def moved(ours, base):
    """"up"/"down" when the intervals do not overlap, else ""."""
    (v, lo, hi), (bv, blo, bhi) = ours, base
    if not (has_interval(ours) and has_interval(base)):
        return ""
    if lo > bhi:
        return "up"
    if hi < blo:
        return "down"
    return ""


def fmt(v):
    if v is None:
        return ""
    if isinstance(v, str):
        return v
    return f"{v:.6g}"


def level_text(level):
    return level if isinstance(level, str) else f"{level:g}" if isinstance(level, (int, float)) else str(level)


def build(run_dir, paper_dir):
    paper = read_paper(paper_dir)
    variants = read_variants(run_dir)
    table = [r for r in read_csv_rows(os.path.join(run_dir, "table.csv"), ["task", "variant", "planner", "sampler", "runs"])
             if r["planner"] == "rrt"]
    by_cell = {(r["task"], r["variant"], r["sampler"]): r for r in table}
    tasks = sorted({r["task"] for r in table}, key=lambda t: (task_number(t), t))
    sens, fit = [], []
    for task in tasks:
        n = task_number(task)
        samplers = sorted({r["sampler"] for r in table if r["task"] == task}, key=sampler_rank)
        names = [BASE] + [v for v in variants.get(task, {}) if any((task, v, s) in by_cell for s in samplers)]
        for variant in names:
            factor, level, base_level = variants.get(task, {}).get(variant, ("base", "base", "base"))
            in_ci = cells = 0
            distance = 0.0
            for s in samplers:
                row = by_cell.get((task, variant, s))
                base_row = by_cell.get((task, BASE, s))
                if row is None:
                    continue
                for m, _ in METRICS:
                    ours = cell(row, m)
                    base = cell(base_row, m) if base_row else (None, None, None)
                    p = paper.get((n, s, m))
                    judged = p is not None and has_interval(ours)
                    inside = judged and ours[1] <= p <= ours[2]
                    sens.append({"task": task, "factor": factor, "level": level_text(level), "base_level": level_text(base_level),
                                 "variant": variant, "sampler": s, "metric": m, "runs": row["runs"],
                                 "ours": ours[0], "ci_low": ours[1], "ci_high": ours[2],
                                 "base": base[0], "base_ci_low": base[1], "base_ci_high": base[2],
                                 "moved": "" if variant == BASE else moved(ours, base),
                                 "paper": p, "paper_in_ci": int(inside) if judged else ""})
                    if p is not None and ours[0] is not None:
                        cells += 1
                        in_ci += inside
                        scale = max(abs(ours[0]), abs(p))
                        distance += abs(ours[0] - p) / scale if scale > 0 else 0.0
            fit.append({"task": task, "variant": variant, "factor": factor, "level": level_text(level),
                        "paper_cells": cells, "in_ci": in_ci,
                        "distance": distance / cells if cells else None,
                        "all_samplers": all((task, variant, s) in by_cell for s in samplers)})
        # Ranked only among the variants run with every sampler: a distance over fewer cells is
        # another average.
        mine = sorted((f for f in fit if f["task"] == task and f["distance"] is not None and f["all_samplers"]),
                      key=lambda f: (f["distance"], -f["in_ci"]))
        for rank, f in enumerate(mine, 1):
            f["rank"] = rank
    return tasks, sens, fit


SENS_COLUMNS = ["task", "factor", "level", "base_level", "variant", "sampler", "metric", "runs", "ours", "ci_low", "ci_high",
                "base", "base_ci_low", "base_ci_high", "moved", "paper", "paper_in_ci"]
FIT_COLUMNS = ["task", "variant", "factor", "level", "paper_cells", "in_ci", "distance", "rank"]


def csv_text(columns, rows):
    out = io.StringIO()
    w = csv.writer(out, lineterminator="\n")
    w.writerow(columns)
    for r in rows:
        w.writerow([fmt(r.get(c)) for c in columns])
    return out.getvalue()


def short(v):
    """Three significant digits, whole numbers from 1000 up: for sentences (the CSV keeps six)."""
    if v is None:
        return ""
    return f"{v:.0f}" if abs(v) >= 1000 else f"{v:.3g}"


def change_text(r):
    return (f"{SAMPLER_NAMES.get(r['sampler'], r['sampler'])} {short(r['base'])} → {short(r['ours'])} "
            f"[{short(r['ci_low'])}, {short(r['ci_high'])}] at {r['level']}")


def sorted_levels(levels):
    """Numeric levels in increasing order; others as the plan gives them."""
    levels = list(dict.fromkeys(levels))
    return sorted(levels, key=float) if all(number(lv) is not None for lv in levels) else levels


def moves_table(sens, task):
    """(header, rows) of the "what moves what" table of one task: per factor, its levels and, per
    metric, how many (level, sampler) cells move up and down off the base."""
    labels = dict(METRICS)
    rows = [r for r in sens if r["task"] == task and r["variant"] != BASE]
    header = ["factor", "levels"] + [labels[m] for m, _ in METRICS]
    table = []
    for fac in dict.fromkeys(r["factor"] for r in rows):
        mine = [r for r in rows if r["factor"] == fac]
        line = [fac, ", ".join(sorted_levels(r["level"] for r in mine)) + f" (base {mine[0]['base_level']})"]
        for m, _ in METRICS:
            hits = [r for r in mine if r["metric"] == m and r["moved"]]
            up = sum(r["moved"] == "up" for r in hits)
            down = len(hits) - up
            line.append(" ".join(x for x in (f"↑{up}" if up else "", f"↓{down}" if down else "") if x) or "–")
        table.append(line)
    return header, table


def read_sensitivity_csv(path):
    """sensitivity.csv back as build() made it (numbers as floats, empty as None)."""
    out = []
    for r in read_csv_rows(path, SENS_COLUMNS):
        out.append({k: (number(v) if k in ("ours", "ci_low", "ci_high", "base", "base_ci_low", "base_ci_high", "paper")
                        else v) for k, v in r.items()})
    return out


def report(tasks, sens, fit, figures_dir):
    out = ["# What moves what: the sensitivity study", "",
           "Generated by `scripts/sensitivity.py` from `sensitivity.csv` and `fit.csv` in this directory. A metric "
           "*moves* when a setting's 95% interval and the base variant's (today's choice) do not overlap; every "
           "other change is within the noise of the runs. Distances to the paper are defined in `fit.csv`'s script "
           "(the mean symmetric relative difference over the paper's cells).", ""]
    for task in tasks:
        n = task_number(task)
        out += [f"## Task {n}", ""]
        if os.path.isfile(os.path.join(figures_dir, f"sensitivity_task{n}.png")):
            out += [f"![Task {n}: each metric against each open value](figures/sensitivity_task{n}.png)", ""]
        ranked = sorted((f for f in fit if f["task"] == task and f.get("rank")), key=lambda f: f["rank"])
        base_fit = next((f for f in fit if f["task"] == task and f["variant"] == BASE), None)
        if ranked:
            best = ranked[0]
            line = (f"Best fit to the paper: **{best['variant']}** ({best['in_ci']} of {best['paper_cells']} paper cells "
                    f"in our intervals, distance {fmt(best['distance'])})")
            if base_fit and base_fit is not best and base_fit["distance"] is not None:
                line += (f"; today's choice (base): {base_fit['in_ci']} of {base_fit['paper_cells']}, distance "
                         f"{fmt(base_fit['distance'])}, rank {base_fit['rank']} of {len(ranked)}.")
            elif base_fit is best:
                line += "; that is today's choice."
            out += [line, ""]
        rows = [r for r in sens if r["task"] == task and r["variant"] != BASE]
        factors = list(dict.fromkeys(r["factor"] for r in rows))
        header, table = moves_table(sens, task)
        if table:
            out += ["Cells that move off the base (↑ up, ↓ down, counted over levels × samplers; – none):", ""]
            out += ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
            out += ["| " + " | ".join(line) + " |" for line in table]
            out += [""]
        for fac in factors:
            mine = [r for r in rows if r["factor"] == fac]
            parts = []
            for m, label in METRICS:
                hits = sorted((r for r in mine if r["metric"] == m and r["moved"]), key=lambda r: -abs((r["ours"] or 0) - (r["base"] or 0)))
                if hits:
                    parts.append(f"{label} ({'; '.join(change_text(r) for r in hits[:3])}"
                                 f"{f'; {len(hits) - 3} more' if len(hits) > 3 else ''})")
            sentence = (f"- **{fac}** moves " + ", ".join(parts) + "." if parts else
                        f"- **{fac}** moves no metric beyond its interval at the levels tried "
                        f"({', '.join(sorted_levels(r['level'] for r in mine))}).")
            out.append(sentence)
        out += [""]
    return "\n".join(out) + "\n"


def plot(tasks, sens, figures_dir):
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        sys.stderr.write("sensitivity.py: no matplotlib: figures skipped\n")
        return []
    colours = {"uniform": "#2c7bb6", "goal-bias": "#fdae61", "custom": "#1a9641", "custom-joint": "#d7191c"}
    written = []
    os.makedirs(figures_dir, exist_ok=True)
    for task in tasks:
        rows = [r for r in sens if r["task"] == task]
        factors = list(dict.fromkeys(r["factor"] for r in rows if r["variant"] != BASE))
        if not factors:
            continue
        samplers = sorted({r["sampler"] for r in rows}, key=sampler_rank)
        fig, axes = plt.subplots(len(factors), len(METRICS), figsize=(3.2 * len(METRICS), 2.4 * len(factors)), squeeze=False)
        for i, fac in enumerate(factors):
            mine = [r for r in rows if r["factor"] == fac]
            base_level = mine[0]["base_level"]
            levels = list(dict.fromkeys([base_level] + [r["level"] for r in mine]))
            numeric = all(number(lv) is not None for lv in levels)
            if numeric:
                levels.sort(key=float)
            xs = {lv: (float(lv) if numeric else k) for k, lv in enumerate(levels)}
            for j, (m, label) in enumerate(METRICS):
                ax = axes[i][j]
                for k, s in enumerate(samplers):
                    pts = [(lv, r) for lv in levels
                           for r in ([x for x in mine if x["level"] == lv and x["sampler"] == s and x["metric"] == m] if lv != base_level
                                     else [x for x in rows if x["variant"] == BASE and x["sampler"] == s and x["metric"] == m])[:1]]
                    pts = [(lv, r) for lv, r in pts if r["ours"] is not None]
                    if not pts:
                        continue
                    dx = (k - (len(samplers) - 1) / 2) * (0.004 * (max(xs.values()) - min(xs.values()) or 1) if numeric else 0.08)
                    x = [xs[lv] + dx for lv, _ in pts]
                    y = [r["ours"] for _, r in pts]
                    # (max: the CSV's six digits must not turn a zero-width bar negative)
                    lo = [max(0.0, r["ours"] - r["ci_low"]) if r["ci_low"] is not None else 0 for _, r in pts]
                    hi = [max(0.0, r["ci_high"] - r["ours"]) if r["ci_high"] is not None else 0 for _, r in pts]
                    ax.errorbar(x, y, yerr=[lo, hi], color=colours.get(s, "grey"), marker="o", ms=3, lw=1, capsize=2,
                                label=SAMPLER_NAMES.get(s, s))
                    p = pts[0][1]["paper"]
                    if p is not None:
                        ax.axhline(p, color=colours.get(s, "grey"), ls="--", lw=0.8)
                ax.axvline(xs[base_level], color="black", lw=0.5, alpha=0.4)
                if not numeric:
                    ax.set_xticks(list(xs.values()))
                    ax.set_xticklabels([lv if len(lv) < 12 else lv[:11] + "…" for lv in levels], fontsize=6)
                ax.tick_params(labelsize=6)
                if i == 0:
                    ax.set_title(label, fontsize=8)
                if j == 0:
                    ax.set_ylabel(fac, fontsize=8)
        handles, names = axes[0][0].get_legend_handles_labels()
        fig.suptitle(f"Task {task_number(task)}: each metric against each open value (dashed: the paper; "
                     f"vertical line: today's choice)", fontsize=9, y=0.998)
        fig.legend(handles, names, loc="upper center", bbox_to_anchor=(0.5, 0.985), ncol=len(samplers), fontsize=8)
        fig.tight_layout(rect=(0, 0, 1, 1 - 0.6 / (2.4 * len(factors))))
        path = os.path.join(figures_dir, f"sensitivity_task{task_number(task)}.png")
        save_png(fig, path, 120)
        plt.close(fig)
        written.append(path)
    return written


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--run-dir", required=True)
    p.add_argument("--paper", default="results/paper")
    a = p.parse_args()
    try:
        tasks, sens, fit = build(a.run_dir, a.paper)
    except InputError as e:
        sys.stderr.write(f"sensitivity.py: {e}\n")
        return 2
    if not any(r["variant"] != BASE for r in sens):
        sys.stderr.write(f"sensitivity.py: {a.run_dir}: no variants in table.csv: not a sensitivity run\n")
        return 2
    write_atomically(os.path.join(a.run_dir, "sensitivity.csv"), lambda f: f.write(csv_text(SENS_COLUMNS, sens)), binary=False)
    write_atomically(os.path.join(a.run_dir, "fit.csv"), lambda f: f.write(csv_text(FIT_COLUMNS, fit)), binary=False)
    figures_dir = os.path.join(a.run_dir, "figures")
    for path in plot(tasks, sens, figures_dir):
        print(path)
    write_atomically(os.path.join(a.run_dir, "SENSITIVITY.md"), lambda f: f.write(report(tasks, sens, fit, figures_dir)),
                     binary=False)
    return 0


if __name__ == "__main__":
    sys.exit(main())
