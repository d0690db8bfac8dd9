#!/usr/bin/python3
"""Writes RUN_DIR/REPORT.md from a `rrtbench reproduce` run directory.

    make_report.py RUN_DIR [--figures-dir DIR] [--repo-root DIR]

Reads manifest.json, table.csv, comparison.csv, claims.csv and (when present) collection.csv,
transfer_claims.csv and metrics.json (the run metrics' labels); embeds the figures found in the
figures directory (default RUN_DIR/figures). Every table cell is copied verbatim from its CSV.
With transfer_claims.csv (a run of several planners) a section says, task by task, whether the
paper's method transfers to each planner other than rrt; with sampler_claims.csv (a run of the
samplers beyond the paper) a section gives their claims' verdicts; LEARNING.md and SENSITIVITY.md,
when there, are included as sections. Standard library only; the report is written atomically. Errors
(missing or malformed input) exit 2 with a message.
"""
from atomic_write import write_atomically
import argparse
import csv
import json
import os
import sys

SAMPLER_NAMES = {"uniform": "U-PDF", "goal-bias": "GB-PDF", "custom": "C-PDF", "custom-joint": "C*-PDF",
                 "halton": "Halton", "gmm": "GMM", "kde": "KDE"}
VERDICTS = ("holds", "does not hold", "inconclusive", "not run")
VERDICT_LABELS = {"holds": "hold", "does not hold": "do not hold", "inconclusive": "inconclusive",
                  "not run": "not run"}
PHRASES = {"success_rate": ("a higher success rate", "a lower success rate"),
           "tree_density": ("a higher tree density", "a lower tree density"),
           "connectivity": ("a higher connectivity", "a lower connectivity"),
           "path_vertices": ("more path vertices", "fewer path vertices"),
           "path_m": ("a longer path (m)", "a shorter path (m)")}
CLAIM_COLUMNS = ["id", "planner", "metric", "sampler_a", "direction", "sampler_b", "paper_a", "paper_b", "paper_agrees",
                 "n_queries", "estimate", "ci_low", "ci_high", "verdict"]


class ReportError(Exception):
    pass


def time_limits(config):
    """'task1 10 s, task2/variant 5 s' for every time-limited task and variant of run_config.json's
    configuration (only those carry time_limit_s), or ''."""
    found = []
    for t in config.get("tasks", []) if isinstance(config.get("tasks"), list) else []:
        if not isinstance(t, dict):
            continue
        name = os.path.splitext(os.path.basename(str(t.get("scenario", "?"))))[0]
        if isinstance(t.get("time_limit_s"), (int, float)):
            found.append(f"{name} {t['time_limit_s']:g} s")
        for v in t.get("variants", []) if isinstance(t.get("variants"), list) else []:
            if isinstance(v, dict) and isinstance(v.get("time_limit_s"), (int, float)):
                found.append(f"{name}/{v.get('name', '?')} {v['time_limit_s']:g} s")
    return ", ".join(found)


def sampler_name(s):
    return SAMPLER_NAMES.get(s, s)


def read_csv(path, required):
    try:
        with open(path, newline="") as f:
            rows = list(csv.reader(f))
    except OSError as e:
        raise ReportError(f"cannot read {path}: {e.strerror}")
    if not rows:
        raise ReportError(f"{path}: empty file")
    header = rows[0]
    missing = [c for c in required if c not in header]
    if missing:
        raise ReportError(f"{path}: missing column(s) {', '.join(missing)}")
    for n, row in enumerate(rows[1:], start=2):
        if len(row) != len(header):
            raise ReportError(f"{path}:{n}: {len(row)} cells, the header has {len(header)}")
    return header, rows[1:]


def cell(text):
    return text.replace("\\", "\\\\").replace("|", "\\|")


def md_table(header, rows):
    lines = ["| " + " | ".join(cell(h) for h in header) + " |",
             "|" + "|".join("---" for _ in header) + "|"]
    lines += ["| " + " | ".join(cell(c) for c in row) + " |" for row in rows]
    return "\n".join(lines)


def fmt(x, signed=False):
    if abs(x) < 1e-9:
        return "0.00"
    if abs(x) < 0.005:  # would round to 0.00: two significant digits instead
        return f"{x:+.2g}" if signed else f"{x:.2g}"
    return f"{x:+.2f}" if signed else f"{x:.2f}"


def read_labels(run_dir):
    """Table name -> label of the run metrics (metrics.json), for phrasing claims on metrics
    beyond the paper's; none when the run directory predates metrics.json."""
    path = os.path.join(run_dir, "metrics.json")
    if not os.path.exists(path):
        return {}
    try:
        with open(path) as f:
            return {m["table_name"]: m["label"] for m in json.load(f) if m.get("table_name")}
    except (OSError, ValueError, KeyError, TypeError, AttributeError) as e:
        raise ReportError(f"{path}: not rrtbench's metrics.json ({e})")


LABELS = {}


def why_inconclusive(c):
    """Why a claim is undecided here (claims.csv's queries_to_decide, from the spread between queries)."""
    n = c.get("n_queries", "")
    if c["queries_to_decide"] == "":
        try:
            half = (float(c["ci_high"]) - float(c["ci_low"])) / 2
            return (f"; no difference is observed at {n} queries: if there is one, it is smaller than about "
                    f"{fmt(half)} (half the interval), a finding rather than a gap")
        except ValueError:
            return f"; fewer than 2 paired queries ({n})"
    return (f"; the observed difference would be decided at about {c['queries_to_decide']} paired queries "
            f"of {c.get('trials_per_query', '?')} trials (this run: {n})")


def decided_line(claims):
    """How many of the paper's text claims this run decides (holds or does not hold)."""
    text = [c for c in claims if not c["id"].startswith("H-") and c["verdict"] != "not run"]
    if not text:
        return "- Text claims decided: none run"
    decided = sum(c["verdict"] in ("holds", "does not hold") for c in text)
    return (f"- Text claims decided (holds or does not hold): {decided} of {len(text)} run "
            f"({100 * decided / len(text):.0f} %); each undecided one says why in its task's section")


def claim_columns(claims):
    """CLAIM_COLUMNS, and the size that would decide each claim when claims.csv has it."""
    if not (claims and "queries_to_decide" in claims[0]):
        return CLAIM_COLUMNS
    return CLAIM_COLUMNS[:-1] + ["queries_to_decide", CLAIM_COLUMNS[-1]]  # the verdict stays last


def claim_sentence(c):
    """E.g. "C-PDF has a higher success rate than U-PDF: holds (+0.35 [0.18, 0.52])"."""
    label = LABELS.get(c["metric"], c["metric"])
    phrases = PHRASES.get(c["metric"], (f"a higher {label}", f"a lower {label}"))
    relation = {">": phrases[0], "<": phrases[1]}.get(c["direction"], f"{c['metric']} {c['direction']}")
    who = "" if c.get("planner", "rrt") == "rrt" else f" with {c['planner']}"
    text = f"{sampler_name(c['sampler_a'])}{who} has {relation} than {sampler_name(c['sampler_b'])}"
    text += f" (`{c['id']}`): {c['verdict']}"
    try:
        text += f" ({fmt(float(c['estimate']), True)} [{fmt(float(c['ci_low']))}, {fmt(float(c['ci_high']))}])"
    except ValueError:
        pass
    if c["verdict"] == "inconclusive" and c.get("queries_to_decide") is not None:
        text += why_inconclusive(c)
    if c.get("paper_agrees") == "false":
        text += (f"; the paper's own values ({c['paper_a']} against {c['paper_b']}) "
                 "do not show this direction")
    return text


def verdict_summary(claims, label):
    if not claims:
        return f"{label}: none."
    parts = []
    for v in VERDICTS:
        ids = [c["id"] for c in claims if c["verdict"] == v]
        if ids:
            parts.append(f"{VERDICT_LABELS[v]}: {len(ids)} ({', '.join('`' + i + '`' for i in ids)})")
    other = [c["id"] for c in claims if c["verdict"] not in VERDICTS]
    if other:
        parts.append(f"other verdicts: {len(other)} ({', '.join('`' + i + '`' for i in other)})")
    return f"{label} ({len(claims)}): " + "; ".join(parts) + "."


def success_summary(comp):
    rows = [r for r in comp if r["metric"] == "success_rate"]
    if not rows:
        return "No success rates from the paper to compare with."
    inside, outside, missing = [], [], []
    for r in rows:
        if r["ours"] == "":
            missing.append(sampler_name(r["sampler"]))
            continue
        try:
            desc = (f"{sampler_name(r['sampler'])} (paper {r['paper']}, ours {fmt(float(r['ours']))} "
                    f"[{fmt(float(r['ci_low']))}, {fmt(float(r['ci_high']))}])")
        except ValueError:
            desc = f"{sampler_name(r['sampler'])} (paper {r['paper']}, ours {r['ours']})"
        (inside if r["paper_in_ci"] == "true" else outside).append(desc)
    text = ""
    if inside or outside:
        text = "The paper's success rate lies within our 95% interval for "
        text += (", ".join(inside) if inside else "no sampler")
        text += "; outside it for " + (", ".join(outside) if outside else "no sampler") + "."
    if missing:
        text += (" " if text else "") + "Not run here: " + ", ".join(missing) + "."
    return text


def task_key(t):
    digits = "".join(ch for ch in t if ch.isdigit())
    return (int(digits) if digits else 0, t)


def build(run_dir, figures_dir, repo_root):
    try:
        with open(os.path.join(run_dir, "manifest.json")) as f:
            manifest = json.load(f)
    except OSError as e:
        raise ReportError(f"cannot read {os.path.join(run_dir, 'manifest.json')}: {e.strerror}")
    except json.JSONDecodeError as e:
        raise ReportError(f"{os.path.join(run_dir, 'manifest.json')}: not JSON: {e}")
    if not isinstance(manifest, dict):
        raise ReportError(f"{os.path.join(run_dir, 'manifest.json')}: not a JSON object")

    t_header, t_rows = read_csv(os.path.join(run_dir, "table.csv"), ["task", "sampler"])
    c_header, c_rows = read_csv(os.path.join(run_dir, "comparison.csv"),
                                ["task", "sampler", "metric", "paper", "ours", "ci_low", "ci_high", "paper_in_ci"])
    k_header, k_rows = read_csv(os.path.join(run_dir, "claims.csv"), CLAIM_COLUMNS + ["task", "description"])
    comp = [dict(zip(c_header, r)) for r in c_rows]
    claims = [dict(zip(k_header, r)) for r in k_rows]
    t_task = t_header.index("task")
    c_task = c_header.index("task")

    tasks = sorted({r[t_task] for r in t_rows} | {r[c_task] for r in c_rows} | {c["task"] for c in claims},
                   key=task_key)

    config = manifest.get("config", {}) if isinstance(manifest.get("config"), dict) else {}
    machine = manifest.get("machine", {}) if isinstance(manifest.get("machine"), dict) else {}
    commit = str(manifest.get("git_commit", "unknown"))
    if manifest.get("git_dirty"):
        commit += " (with uncommitted changes)"
    wall = manifest.get("wall_time_s")
    wall_text = f"{wall:.1f} s" if isinstance(wall, (int, float)) else "unknown"
    machine_text = ", ".join(f"{k} {v}" for k, v in machine.items()) or "unknown"

    fidelity = os.path.relpath(os.path.join(repo_root, "docs", "FIDELITY.md"), run_dir).replace(os.sep, "/")
    out = ["# rrtbench reproduction report", "",
           "Generated by `scripts/make_report.py` from the CSV files of this run directory; "
           "every table below is copied cell by cell from its CSV.", "",
           f"- Commit: `{commit}`",
           f"- Plan: `{config.get('plan', 'unknown')}`"
           + (f" (hash `{config['plan_hash']}`)" if config.get("plan_hash") else ""),
           f"- Trials per query: {config.get('trials', 'unknown')}; base seed: {config.get('base_seed', 'unknown')}",
           f"- Runs: {manifest.get('runs', 'unknown')}; wall time: {wall_text}"
           + (f" on {manifest['jobs']} job(s)" if manifest.get("jobs") else ""),
           f"- Machine: {machine_text}",
           f"- How each choice was made: [docs/FIDELITY.md]({fidelity})",
           decided_line(claims), ""]
    limits = time_limits(config)
    if limits:
        out += [f"> **Warning: time-limited runs.** {limits}: a run also stopped when its wall time ran out, so "
                "how far each run got, and every figure below, depends on this machine's speed and load, not only "
                "on the plan and the seeds. Such results do not reproduce exactly elsewhere; a single run still "
                "replays with `--max-iterations` set to its `iterations` from runs.csv.", ""]

    for task in tasks:
        n = "".join(ch for ch in task if ch.isdigit()) or task
        out += [f"## Task {n}", ""]
        other_trees = sorted(f for f in os.listdir(figures_dir) if f.startswith(f"trees_task{n}_")) \
            if os.path.isdir(figures_dir) else []
        figures = [(f"trees_task{n}.png", "Trees")]
        figures += [(f, f"Trees of {f[len(f'trees_task{n}_'):-4]}") for f in other_trees]
        figures += [(f"growth_task{n}.png", "Tree growth"),
                   (f"metrics_task{n}.png", "Metrics against the paper"),
                   (f"distribution_task{n}.png", "Collected distribution")]
        for name, caption in figures:
            path = os.path.join(figures_dir, name)
            if os.path.isfile(path):
                rel = os.path.relpath(path, run_dir).replace(os.sep, "/")
                out += [f"![{caption}, task {n}]({rel})", ""]

        task_comp = [r for r in comp if r["task"] == task]
        task_claims = [c for c in claims if c["task"] == task]
        text_claims = [c for c in task_claims if not c["id"].startswith("H-")]
        bold_claims = [c for c in task_claims if c["id"].startswith("H-")]

        if not any(r[t_task] == task for r in t_rows):
            out += ["Not run in this run directory; the tables below hold only the paper's values.", ""]
        out += ["### Summary", "", success_summary(task_comp), "",
                verdict_summary(text_claims, "The paper's text claims for this task"), "",
                verdict_summary(bold_claims, "The table's bold cells for this task"), ""]
        if text_claims:
            out += ["Text claims:", ""] + [f"- {claim_sentence(c)}" for c in text_claims] + [""]

        out += ["### table.csv", ""]
        rows = [r for r in t_rows if r[t_task] == task]
        out += [md_table(t_header, rows) if rows else "No rows.", ""]
        out += ["### comparison.csv", ""]
        rows = [r for r in c_rows if r[c_task] == task]
        out += [md_table(c_header, rows) if rows else "No rows.", ""]
        out += ["### Text claims (claims.csv)", ""]
        if text_claims:
            columns = claim_columns(text_claims)
            out += [md_table(columns, [[c[k] for k in columns] for c in text_claims]), ""]
            descriptions = {}
            for c in text_claims:
                descriptions.setdefault(c["description"], []).append(c["id"])
            out += ["Sources:", ""]
            out += [f"- {', '.join('`' + i + '`' for i in ids)}: {d}" for d, ids in descriptions.items()] + [""]
        else:
            out += ["No text claims for this task.", ""]

    out += transfer_section(run_dir, tasks)
    out += sampler_section(run_dir, tasks)
    out += included_section(run_dir, "LEARNING.md")
    out += included_section(run_dir, "SENSITIVITY.md")

    collection = os.path.join(run_dir, "collection.csv")
    out += ["## Collection (collection.csv)", ""]
    if os.path.exists(collection):
        header, rows = read_csv(collection, ["task"])
        out += [md_table(header, rows), ""]
    else:
        out += ["No collection.csv in this run directory.", ""]
    return "\n".join(out)


def included_section(run_dir, name):
    """A study's own report (SENSITIVITY.md from scripts/sensitivity.py, LEARNING.md from
    scripts/learning_curve.py) as a section of the report, its headings one level down, when the
    run has one."""
    path = os.path.join(run_dir, name)
    if not os.path.isfile(path):
        return []
    try:
        with open(path) as f:
            lines = f.read().splitlines()
    except OSError as e:
        raise ReportError(f"cannot read {path}: {e.strerror}")
    return ["#" + line if line.startswith("#") else line for line in lines] + [""]


def verdict_counts(claims):
    """E.g. "4 claims: 2 hold, 2 inconclusive"."""
    parts = [f"{sum(c['verdict'] == v for c in claims)} {VERDICT_LABELS[v]}" for v in VERDICTS
             if any(c["verdict"] == v for c in claims)]
    return f"{len(claims)} claims: " + ", ".join(parts)


def transfer_verdict(claims):
    """One phrase for a task's claims of one planner."""
    holds = sum(c["verdict"] == "holds" for c in claims)
    fails = sum(c["verdict"] == "does not hold" for c in claims)
    if holds and not fails:
        return "transfers"
    if fails and not holds:
        return "does not transfer"
    if holds and fails:
        return "transfers in part"
    return "undecided"


def sampler_section(run_dir, tasks):
    """sampler_claims.csv: the samplers beyond the paper against the paper's, task by task."""
    path = os.path.join(run_dir, "sampler_claims.csv")
    if not os.path.exists(path):
        return []
    header, rows = read_csv(path, CLAIM_COLUMNS + ["task", "description"])
    claims = [dict(zip(header, r)) for r in rows]
    out = ["## Samplers beyond the paper (sampler_claims.csv)", "",
           "GMM and KDE are learned from the same S as C-PDF; Halton covers U-PDF's support with a scrambled "
           "low-discrepancy sequence. Each claim is the paired per-query comparison of the paper's claims, on "
           "the base variant (the scenario's own collection).", ""]
    for task in tasks:
        mine = [c for c in claims if c["task"] == task and c["verdict"] != "not run"]
        if mine:
            n = "".join(ch for ch in task if ch.isdigit()) or task
            out += [f"- **Task {n}** ({verdict_counts(mine)})"] + [f"  - {claim_sentence(c)}" for c in mine]
    columns = claim_columns(claims)
    out += ["", md_table(columns, [[c[k] for k in columns] for c in claims]), ""]
    return out


def transfer_section(run_dir, tasks):
    path = os.path.join(run_dir, "transfer_claims.csv")
    if not os.path.exists(path):
        return []
    header, rows = read_csv(path, CLAIM_COLUMNS + ["task", "description"])
    claims = [dict(zip(header, r)) for r in rows]
    planners = list(dict.fromkeys(c["planner"] for c in claims if c["planner"] != "rrt"))
    out = ["## Does the paper's method transfer to other planners? (transfer_claims.csv)", "",
           "The learned samplers (C-PDF; C*-PDF on tasks 4-5), collected once per task by Algorithm 1 "
           "with MSL's RRT, are used unchanged by every planner. Each claim is the paired per-query "
           "comparison of the paper's claims; the same claims for rrt say whether the method works "
           "for the paper's planner in this run. A task's phrase: *transfers* when at least one claim "
           "holds and none fails, *does not transfer* when at least one fails and none holds, "
           "*transfers in part* with both, *undecided* when all are inconclusive.", ""]
    for planner in planners:
        for task in tasks:
            mine = [c for c in claims if c["task"] == task and c["planner"] == planner]
            if not mine:
                continue
            rrt = [c for c in claims if c["task"] == task and c["planner"] == "rrt"]
            n = "".join(ch for ch in task if ch.isdigit()) or task
            line = f"- **Task {n}, {planner}: {transfer_verdict(mine)}** ({verdict_counts(mine)})"
            if rrt:
                line += f"; with rrt: {transfer_verdict(rrt)} ({verdict_counts(rrt)})"
            out += [line + "."]
            out += [f"  - {claim_sentence(c)}" for c in mine]
        out += [""]
    columns = claim_columns(claims)
    out += [md_table(columns, [[c[k] for k in columns] for c in claims]), ""]
    return out


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("run_dir")
    p.add_argument("--figures-dir", help="default: RUN_DIR/figures")
    p.add_argument("--repo-root", default=os.path.dirname(os.path.dirname(os.path.abspath(__file__))),
                   help="repository root, for the link to docs/FIDELITY.md (default: the script's parent directory)")
    a = p.parse_args()
    run_dir = os.path.abspath(a.run_dir)
    if not os.path.isdir(run_dir):
        print(f"make_report.py: {a.run_dir}: not a directory", file=sys.stderr)
        return 2
    figures_dir = os.path.abspath(a.figures_dir) if a.figures_dir else os.path.join(run_dir, "figures")
    try:
        LABELS.update(read_labels(run_dir))
        text = build(run_dir, figures_dir, os.path.abspath(a.repo_root))
    except ReportError as e:
        print(f"make_report.py: {e}", file=sys.stderr)
        return 2
    target = os.path.join(run_dir, "REPORT.md")
    write_atomically(target, lambda f: f.write(text), binary=False)
    print(target)
    return 0


if __name__ == "__main__":
    sys.exit(main())
