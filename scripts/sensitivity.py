#!/usr/bin/python3
"""What moves what: a sensitivity run's cells against its base variant and against the paper.

    sensitivity.py --run-dir DIR [--paper results/paper]

DIR is a `rrtbench reproduce` output directory of a plan with variants (e.g.
scenarios/experiments/sensitivity.json). Its run_config.json says each variant's factor and level
(docs/EXPERIMENTS.md); its runs.csv has every run, metrics.json how each metric is summarised.
Only the rrt planner is read.

The runs of one random query are not independent of each other (they share its start), so every
interval here is over queries: the estimate is table.csv's (all runs pooled, path metrics over
successful runs), and its 95% interval is the cluster-robust one of that ratio estimator, with the
query as the cluster and Student's t with (queries - 1) degrees of freedom (a proportion's is kept
in [0, 1] and is never narrower than the Wilson interval of its runs pooled). A setting *moves* a metric when the 95% interval of its difference from the base variant
excludes 0: paired by query (the mean of per-query differences) when both ran the same query
starts, else the difference of the two estimates with both standard errors and the smaller
number of queries less one as degrees of freedom. Writes, each file atomically:

  DIR/sensitivity.csv   per (task, factor, level, sampler, metric): ours with its interval, the
                        base variant's, the difference with its interval and whether it is paired,
                        "up"/"down" when it moved, and the paper's value with whether it lies in
                        ours;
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

from scipy.stats import norm, t as student_t

Z95 = float(norm.ppf(0.975))
METRICS = [("success_rate", "success rate"), ("tree_density", "tree density"), ("connectivity", "connectivity"),
           ("path_vertices", "path vertices"), ("path_m", "path length (m)")]
SAMPLER_NAMES = {"uniform": "U-PDF", "goal-bias": "GB-PDF", "custom": "C-PDF", "custom-joint": "C*-PDF",
                 "halton": "Halton", "gmm": "GMM", "kde": "KDE"}
SAMPLER_ORDER = ["uniform", "goal-bias", "halton", "custom", "custom-joint", "gmm", "kde"]
PAPER_TABLES = ["table2.csv", "table3.csv", "table4.csv"]
BASE = "base"


class InputError(Exception):
    pass


def t95(df):
    """Two-sided 95% Student-t quantile (the 0.975 quantile), exact: SciPy's, as core/stats.cpp
    takes Boost.Math's."""
    return float(student_t.ppf(0.975, df))


def wilson(successes, n):
    """95% Wilson interval, as core/stats.cpp computes it (exactly 0 and 1 at the ends)."""
    z = Z95
    p, z2 = successes / n, z * z
    centre = (p + z2 / (2 * n)) / (1 + z2 / n)
    half = z * math.sqrt(p * (1 - p) / n + z2 / (4 * n * n)) / (1 + z2 / n)
    return (0.0 if successes == 0 else max(0.0, centre - half)), (1.0 if successes == n else min(1.0, centre + half))


class Cell:
    """One (task, variant, sampler, metric): per query the sum S_q and count n_q of the values that
    enter the estimate, and the query's start."""

    def __init__(self, proportion):
        self.proportion = proportion
        self.sums, self.counts, self.starts = {}, {}, {}

    def add(self, query, start, value):
        self.starts[query] = start
        self.sums.setdefault(query, 0.0)
        self.counts.setdefault(query, 0)
        if value is not None:
            self.sums[query] += value
            self.counts[query] += 1

    def queries(self):
        return [q for q in sorted(self.counts) if self.counts[q] > 0]

    def estimate(self):
        n = sum(self.counts.values())
        return sum(self.sums.values()) / n if n else None

    def interval(self):
        """(estimate, low, high, standard error, queries); no interval with fewer than 2 queries."""
        r, qs = self.estimate(), self.queries()
        if r is None or len(qs) < 2:
            return r, None, None, None, len(qs)
        total = sum(self.counts[q] for q in qs)
        k = len(qs)
        se = math.sqrt(k / (k - 1) * sum((self.sums[q] - r * self.counts[q]) ** 2 for q in qs)) / total
        half = t95(k - 1) * se
        lo, hi = r - half, r + half
        if self.proportion:
            # Never narrower than the runs pooled as independent (Wilson): at 0 or all successes
            # the spread between queries is 0, and the interval must not shrink to a point.
            wlo, whi = wilson(sum(self.sums[q] for q in qs), total)
            lo, hi = max(0.0, min(lo, wlo)), min(1.0, max(hi, whi))
        return r, lo, hi, se, k

    def query_means(self):
        return {q: self.sums[q] / self.counts[q] for q in self.queries()}


def difference(ours, base):
    """(difference, low, high, paired) of ours - base, or all None when it cannot be told."""
    if ours is None or base is None:
        return None, None, None, ""
    same_starts = ours.starts == base.starts
    if same_starts:
        a, b = ours.query_means(), base.query_means()
        d = [a[q] - b[q] for q in sorted(a) if q in b]
        if len(d) < 2:
            return None, None, None, 1
        mean = sum(d) / len(d)
        sd = math.sqrt(sum((x - mean) ** 2 for x in d) / (len(d) - 1))
        half = t95(len(d) - 1) * sd / math.sqrt(len(d))
        return mean, mean - half, mean + half, 1
    r1, _, _, se1, k1 = ours.interval()
    r0, _, _, se0, k0 = base.interval()
    if None in (r1, r0, se1, se0) or min(k1, k0) < 2:
        return None, None, None, 0
    diff, half = r1 - r0, t95(min(k1, k0) - 1) * math.sqrt(se1 ** 2 + se0 ** 2)
    return diff, diff - half, diff + half, 0


def read_metric_kinds(run_dir):
    """table name -> (runs.csv column, summary) for the paper's metrics, from metrics.json."""
    path = os.path.join(run_dir, "metrics.json")
    try:
        with open(path) as f:
            specs = {m["table_name"]: (m["column"], m["summary"]) for m in json.load(f) if m["table_name"]}
    except OSError as e:
        raise InputError(f"{path}: {e.strerror}")
    except (ValueError, KeyError, TypeError) as e:
        raise InputError(f"{path}: not rrtbench's metrics.json ({e})")
    missing = [m for m, _ in METRICS if m not in specs]
    if missing:
        raise InputError(f"{path}: no metric {', '.join(missing)}")
    return specs


def read_cells(run_dir):
    """(task, variant, sampler, metric) -> Cell, for the rrt planner."""
    kinds = read_metric_kinds(run_dir)
    path = os.path.join(run_dir, "runs.csv")
    columns = {c for c, _ in kinds.values()} | {"task", "variant", "planner", "sampler", "query", "success"}
    cells = {}
    for r in read_csv_rows(path, sorted(columns)):
        if r["planner"] != "rrt":
            continue
        start = tuple(v for k, v in r.items() if k.startswith("start_"))
        success = r["success"] == "1"
        for m, _ in METRICS:
            column, summary = kinds[m]
            cell = cells.get((r["task"], r["variant"], r["sampler"], m))
            if cell is None:
                cell = cells[(r["task"], r["variant"], r["sampler"], m)] = Cell(summary == "proportion")
            value = number(r[column])
            cell.add(int(r["query"]), start, value if (summary != "mean_over_successes" or success) else None)
    if not cells:
        raise InputError(f"{path}: no runs of the rrt planner")
    return cells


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
    cells = read_cells(run_dir)
    tasks = sorted({k[0] for k in cells}, key=lambda t: (task_number(t), t))
    sens, fit = [], []
    for task in tasks:
        n = task_number(task)
        samplers = sorted({k[2] for k in cells if k[0] == task}, key=sampler_rank)
        ran = {(k[1], k[2]) for k in cells if k[0] == task}
        names = [BASE] + [v for v in variants.get(task, {}) if any((v, s) in ran for s in samplers)]
        for variant in names:
            factor, level, base_level = variants.get(task, {}).get(variant, ("base", "base", "base"))
            in_ci = judged_cells = 0
            distance = 0.0
            for s in samplers:
                if (variant, s) not in ran:
                    continue
                for m, _ in METRICS:
                    mine, base_cell = cells[(task, variant, s, m)], cells.get((task, BASE, s, m))
                    r, lo, hi, _, k = mine.interval()
                    b = base_cell.interval() if base_cell else (None, None, None, None, 0)
                    d, dlo, dhi, paired = difference(mine, base_cell) if variant != BASE else (None, None, None, "")
                    p = paper.get((n, s, m))
                    judged = p is not None and lo is not None
                    inside = judged and lo <= p <= hi
                    sens.append({"task": task, "factor": factor, "level": level_text(level), "base_level": level_text(base_level),
                                 "variant": variant, "sampler": s, "metric": m, "queries": k,
                                 "ours": r, "ci_low": lo, "ci_high": hi,
                                 "base": b[0], "base_ci_low": b[1], "base_ci_high": b[2],
                                 "difference": d, "difference_ci_low": dlo, "difference_ci_high": dhi, "paired": paired,
                                 "moved": "" if dlo is None else "up" if dlo > 0 else "down" if dhi < 0 else "",
                                 "paper": p, "paper_in_ci": int(inside) if judged else ""})
                    if p is not None and r is not None:
                        judged_cells += 1
                        in_ci += inside
                        scale = max(abs(r), abs(p))
                        distance += abs(r - p) / scale if scale > 0 else 0.0
            fit.append({"task": task, "variant": variant, "factor": factor, "level": level_text(level),
                        "paper_cells": judged_cells, "in_ci": in_ci,
                        "distance": distance / judged_cells if judged_cells else None,
                        "all_samplers": all((variant, s) in ran for s in samplers)})
        # Ranked only among the variants run with every sampler: a distance over fewer cells is
        # another average.
        mine = sorted((f for f in fit if f["task"] == task and f["distance"] is not None and f["all_samplers"]),
                      key=lambda f: (f["distance"], -f["in_ci"]))
        for rank, f in enumerate(mine, 1):
            f["rank"] = rank
    return tasks, sens, fit


SENS_COLUMNS = ["task", "factor", "level", "base_level", "variant", "sampler", "metric", "queries", "ours", "ci_low",
                "ci_high", "base", "base_ci_low", "base_ci_high", "difference", "difference_ci_low", "difference_ci_high",
                "paired", "moved", "paper", "paper_in_ci"]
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
    sign = "+" if (r["difference"] or 0) > 0 else ""
    return (f"{SAMPLER_NAMES.get(r['sampler'], r['sampler'])} {short(r['base'])} → {short(r['ours'])} at {r['level']} "
            f"({sign}{short(r['difference'])} [{short(r['difference_ci_low'])}, {short(r['difference_ci_high'])}]"
            f"{', paired' if str(r['paired']) == '1' else ''})")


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
        out.append({k: (number(v) if k in ("ours", "ci_low", "ci_high", "base", "base_ci_low", "base_ci_high", "difference",
                                            "difference_ci_low", "difference_ci_high", "paper") else v)
                    for k, v in r.items()})
    return out


def report(tasks, sens, fit, figures_dir):
    out = ["# What moves what: the sensitivity study", "",
           "Generated by `scripts/sensitivity.py` from `sensitivity.csv` and `fit.csv` in this directory. Intervals "
           "are over random queries (the runs of one query are not independent). A metric *moves* when the 95% "
           "interval of a setting's difference from the base variant (today's choice) excludes 0, paired by query "
           "where both ran the same queries; every other change is within the noise. With this many comparisons, "
           "about one in twenty of the moves near the edge of their interval can be chance. Distances to the "
           "paper are the mean symmetric relative difference over the paper's cells.", ""]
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
                hits = sorted((r for r in mine if r["metric"] == m and r["moved"]), key=lambda r: -abs(r["difference"] or 0))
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
