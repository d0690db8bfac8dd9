#!/usr/bin/python3
"""docs/FIDELITY.md's tables, generated from the committed CSVs of the experiments that measure them.

    fidelity.py update [--doc docs/FIDELITY.md]   rewrites every generated block from its CSV
    fidelity.py check  [--doc docs/FIDELITY.md]   exit 1 naming each block that differs from its CSV

A generated block is

    <!-- generated: KIND SOURCE [ARGUMENTS] -->
    ...
    <!-- end generated -->

with SOURCE a path relative to the repository root, and KIND one of
  calibration      a table.csv of scenarios/experiments/calibration.json (`make calibration`
                   copies it to docs/calibration/table.csv), beside the paper's U-PDF row;
  what-moves-what  docs/sensitivity/sensitivity.csv (`make sensitivity sensitivity-sample`): per
                   task and factor, how many cells move up and down off today's choice;
  best-fit         docs/sensitivity/fit.csv: per task, the variant nearest the paper and today's;
  collection       results/collection.csv (`make distributions`, the same collections as the
                   paper's plan): Table 1 beside ours;
  samplers         docs/sensitivity/sensitivity.csv: the base variant's cells per sampler;
  cells            docs/sensitivity/sensitivity.csv TASK METRIC SAMPLER[,SAMPLER] VARIANT[,VARIANT]:
                   one line per sampler with the metric at each variant and the paper's value.
Everything between the markers is the generator's; the text around them is the document's.
"""

from atomic_write import write_atomically
import argparse
import os
import re
import sys

import sensitivity

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
BLOCK = re.compile(r"(<!-- generated: (\S+) (\S+)((?: [^ >]+)*) -->\n)(.*?)(<!-- end generated -->)", re.S)
TASK_NAMES = {1: "obstacle avoidance", 2: "bay parking", 3: "line parking", 4: "narrow passages", 5: "dynamic, high speed"}


class InputError(Exception):
    pass


def rows_of(path, required):
    try:
        return sensitivity.read_csv_rows(path, required)
    except sensitivity.InputError as e:
        raise InputError(str(e))


def paper_text(v):
    """The paper's value as its table prints it, without trailing zeros."""
    if v in (None, ""):
        return "—"
    return v.rstrip("0").rstrip(".") if "." in v else v


def num(v, digits):
    x = sensitivity.number(v)
    return "—" if x is None else f"{x:.{digits}f}"


def calibration(source):
    rows = rows_of(source, ["task", "variant", "planner", "sampler", "runs"])
    paper = {}
    for name in sensitivity.PAPER_TABLES:
        for r in rows_of(os.path.join(ROOT, "results", "paper", name), ["task", "sampler"]):
            paper[(int(r["task"]), r["sampler"])] = r
    out = ["| task | runs | success (95% Wilson) | paper | tree density (95% t) | paper | connectivity | paper "
           "| path vertices* | paper | path m* | paper |",
           "|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for r in rows:
        if r["variant"] != "base" or r["planner"] != "rrt" or r["sampler"] != "uniform":
            continue
        n = sensitivity.task_number(r["task"])
        p = paper.get((n, "uniform"), {})
        out.append(f"| {n} {TASK_NAMES.get(n, '')} | {r['runs']} | **{num(r['success_rate'], 3)}** "
                   f"[{num(r['success_rate_ci_low'], 3)}, {num(r['success_rate_ci_high'], 3)}] | {paper_text(p.get('success_rate'))} "
                   f"| **{num(r['tree_density'], 0)}** [{num(r['tree_density_ci_low'], 0)}, {num(r['tree_density_ci_high'], 0)}] "
                   f"| {paper_text(p.get('tree_density'))} | {num(r['connectivity'], 3)} | {paper_text(p.get('connectivity'))} "
                   f"| {num(r['path_vertices'], 1)} | {paper_text(p.get('path_vertices'))} | {num(r['path_m'], 2)} "
                   f"| {paper_text(p.get('path_m'))} |")
    return out


def what_moves_what(source):
    sens = sensitivity.read_sensitivity_csv(source)
    tasks = sorted({r["task"] for r in sens}, key=lambda t: (sensitivity.task_number(t), t))
    out = []
    for task in tasks:
        header, table = sensitivity.moves_table(sens, task)
        if not out:
            out += ["| task | " + " | ".join(header) + " |", "|" + "---|" * (len(header) + 1)]
        out += [f"| {sensitivity.task_number(task)} | " + " | ".join(line) + " |" for line in table]
    return out


def best_fit(source):
    fit = rows_of(source, sensitivity.FIT_COLUMNS)
    out = ["| task | nearest the paper | paper cells in our 95% intervals | distance | today's choice: cells in | distance | rank |",
           "|---|---|---|---|---|---|---|"]
    for task in sorted({r["task"] for r in fit}, key=lambda t: (sensitivity.task_number(t), t)):
        mine = [r for r in fit if r["task"] == task and r["rank"]]
        base = next((r for r in mine if r["variant"] == "base"), None)
        if base is None:
            raise InputError(f"best-fit: {source} ranks no base variant of {task}")
        best = min(mine, key=lambda r: int(r["rank"]))
        out.append(f"| {sensitivity.task_number(task)} | {best['variant']} | {best['in_ci']} of {best['paper_cells']} "
                   f"| {num(best['distance'], 3)} | {base['in_ci']} of {base['paper_cells']} | {num(base['distance'], 3)} "
                   f"| {base['rank']} of {len(mine)} |")
    return out


def collection(source):
    rows = rows_of(source, ["task", "construction_queries", "tests", "successes", "runs", "success_rate",
                            "success_ci95_low", "success_ci95_high", "paper_success_rate", "m", "paper_m"])
    out = ["| task | construction queries x tests | successes | success (95% Wilson) | paper | m | paper m |",
           "|---|---|---|---|---|---|---|"]
    for r in rows:
        out.append(f"| {r['task']} | {r['construction_queries']} x {r['tests']} | {r['successes']} / {r['runs']} "
                   f"| {num(r['success_rate'], 2)} [{num(r['success_ci95_low'], 2)}, {num(r['success_ci95_high'], 2)}] "
                   f"| {paper_text(r['paper_success_rate'])} | {r['m']} | {r['paper_m']} |")
    return out


def samplers(source):
    """The base variant's cells of a sensitivity.csv beside the paper: success, density and
    connectivity with their intervals over queries."""
    sens = sensitivity.read_sensitivity_csv(source)
    out = ["| task | sampler | queries | success (95%, over queries) | paper | tree density | paper | connectivity | paper |",
           "|---|---|---|---|---|---|---|---|---|"]
    base = [r for r in sens if r["variant"] == "base"]
    keys = list(dict.fromkeys((r["task"], r["sampler"]) for r in base))
    for task, s in keys:
        c = {r["metric"]: r for r in base if r["task"] == task and r["sampler"] == s}

        def v(m, digits):
            r = c[m]
            ci = f" [{num(r['ci_low'], digits)}, {num(r['ci_high'], digits)}]" if r["ci_low"] is not None else ""
            return f"{num(r['ours'], digits)}{ci} | {paper_value(r['paper'])}"
        out.append(f"| {sensitivity.task_number(task)} | {sensitivity.SAMPLER_NAMES.get(s, s)} | {c['success_rate']['queries']} "
                   f"| {v('success_rate', 3)} | {v('tree_density', 0)} | {v('connectivity', 3)} |")
    return out


def paper_value(v):
    return "—" if v is None else f"{v:g}"


def cells(source, task, metric, samplers_arg, variants_arg):
    """One line per sampler: the metric at each variant with its interval, and the paper's value."""
    sens = sensitivity.read_sensitivity_csv(source)
    label = dict(sensitivity.METRICS).get(metric)
    if label is None:
        raise InputError(f"cells: unknown metric {metric!r} (known: {', '.join(m for m, _ in sensitivity.METRICS)})")
    out = []
    for s in samplers_arg.split(","):
        parts, paper = [], None
        for v in variants_arg.split(","):
            r = next((x for x in sens if x["task"] == task and x["variant"] == v and x["sampler"] == s and x["metric"] == metric), None)
            if r is None:
                other = next((x for x in sens if x["task"] == task and x["variant"] == v), None)
                if other is None:
                    raise InputError(f"cells: {source} has no variant {v} of {task}")
                parts.append(f"{other['factor']} {other['level']}: not run with this sampler")
                continue
            paper = r["paper"]
            name = "today's choice" if v == "base" else f"{r['factor']} {r['level']}"
            parts.append(f"{name}: {sensitivity.short(r['ours'])} [{sensitivity.short(r['ci_low'])}, "
                         f"{sensitivity.short(r['ci_high'])}]" + (f" ({r['moved']})" if r["moved"] else ""))
        tail = f"; paper {paper_value(paper)}" if paper is not None else ""
        out.append(f"- {sensitivity.SAMPLER_NAMES.get(s, s)} {label}: " + "; ".join(parts) + tail + ".")
    return out


# kind -> (generator, its arguments after the source)
GENERATORS = {"calibration": (calibration, 0), "what-moves-what": (what_moves_what, 0), "best-fit": (best_fit, 0),
              "collection": (collection, 0), "samplers": (samplers, 0), "cells": (cells, 4)}


def regenerate(text, doc):
    """(new text, [(kind, source) of each block that changed])."""
    changed = []

    def one(m):
        opening, kind, source, args, old, closing = (m.group(1), m.group(2), m.group(3), m.group(4).split(),
                                                    m.group(5), m.group(6))
        if kind not in GENERATORS:
            raise InputError(f"{doc}: unknown generated block kind {kind!r} (known: {', '.join(GENERATORS)})")
        generate, arity = GENERATORS[kind]
        if len(args) != arity:
            raise InputError(f"{doc}: a {kind} block takes {arity} arguments after its source, found {len(args)}: {opening.strip()}")
        new = "\n".join(generate(os.path.join(ROOT, source), *args)) + "\n"
        if new != old:
            changed.append((kind, source))
        return opening + new + closing

    return BLOCK.sub(one, text), changed


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("action", choices=["update", "check"])
    p.add_argument("--doc", default=os.path.join(ROOT, "docs", "FIDELITY.md"))
    a = p.parse_args()
    try:
        with open(a.doc) as f:
            text = f.read()
        if not BLOCK.search(text):
            raise InputError(f"{a.doc}: no generated blocks")
        new, changed = regenerate(text, a.doc)
    except (OSError, InputError) as e:
        sys.stderr.write(f"fidelity.py: {e}\n")
        return 2
    if a.action == "check":
        for kind, source in changed:
            sys.stderr.write(f"fidelity.py: {a.doc}: the {kind} table differs from {source}; "
                             f"run scripts/fidelity.py update (or make calibration / make sensitivity-sample)\n")
        return 1 if changed else 0
    if changed:
        write_atomically(a.doc, lambda f: f.write(new), binary=False)
    for kind, source in changed:
        print(f"updated the {kind} table from {source}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
