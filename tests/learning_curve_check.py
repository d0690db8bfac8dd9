#!/usr/bin/python3
"""scripts/learning_curve.py on a real tiny reproduce run, its numbers recomputed from runs.csv.

    learning_curve_check.py SCRIPT RRTBENCH SOURCE_DIR WORK_DIR

Runs `rrtbench reproduce` on task 2 (3 queries x 2 trials) with U-PDF, C-PDF, gmm and kde and a
learning curve of 5 and 10 collection runs beside the scenario's 20, then checks that
learning_curve.csv has one row per (sampler, level, metric) with |S| from each variant's own
distribution file, table.csv's estimates, and the paired difference from C-PDF recomputed here as
the mean of per-query differences; that LEARNING.md names a winner at every level; that the
figures are written; and that bad input exits 2 naming what is wrong.
Exit 0 on success, 1 on a failed check.
"""
import csv
import json
import os
import shutil
import subprocess
import sys

script, exe, source, work = sys.argv[1:5]
failures = []


def check(cond, what):
    if not cond:
        failures.append(what)


def rows(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def run_script(run_dir):
    return subprocess.run([sys.executable, script, "--run-dir", run_dir], capture_output=True, text=True, cwd=source)


shutil.rmtree(work, ignore_errors=True)
os.makedirs(work)
plan = os.path.join(work, "plan.json")
with open(plan, "w") as f:
    json.dump({"name": "lc", "base_seed": 1, "trials": 2, "draw": "alias", "tasks": [
        {"task": 2, "scenario": os.path.join(source, "scenarios", "task2.json"), "queries": 3,
         "samplers": ["uniform", "custom", "gmm", "kde"],
         "variants": [{"sweep": {"/collection/tests": [5, 10]}, "labels": {"/collection/tests": "runs"},
                       "factor": "collection runs", "samplers": ["custom", "gmm", "kde"]}]}]}, f)
run_dir = os.path.join(work, "run")
r = subprocess.run([exe, "reproduce", "--plan", plan, "--paper", os.path.join(source, "results", "paper"),
                    "--out", run_dir, "--jobs", "2"], capture_output=True, text=True)
check(r.returncode == 0, f"reproduce: exit {r.returncode}: {r.stderr[-500:]}")
r = run_script(run_dir)
check(r.returncode == 0, f"learning_curve.py: exit {r.returncode}: {r.stderr}")

curve = rows(os.path.join(run_dir, "learning_curve.csv"))
# base: uniform + 3 learners; each of 2 variants: 3 learners; 2 metrics each.
check(len(curve) == (4 + 2 * 3) * 2, f"expected 20 rows, found {len(curve)}")
table = {(t["variant"], t["sampler"]): t for t in rows(os.path.join(run_dir, "table.csv"))}
runs = rows(os.path.join(run_dir, "runs.csv"))
levels = {"base": 20, "runs-5": 5, "runs-10": 10}
for x in curve:
    v, s, m = x["variant"], x["sampler"], x["metric"]
    t = table[(v, s)]
    check(abs(float(x["estimate"]) - float(t[m])) < 1e-5, f"{v} {s} {m}: estimate {x['estimate']} is not table.csv's {t[m]}")
    learner = s != "uniform"
    if learner:
        check(int(x["collection_runs"]) == levels[v], f"{v} {s}: collection_runs {x['collection_runs']}")
        dist = os.path.join(run_dir, "distributions", *([] if v == "base" else [v]), "task2.json")
        with open(dist) as f:
            check(int(x["S"]) == json.load(f)["m"], f"{v} {s}: |S| {x['S']} is not {dist}'s m")
    else:
        check(x["collection_runs"] == "" and x["S"] == "" and v == "base", f"uniform learns nothing: {x}")
    if s in ("gmm", "kde") and m == "success_rate":
        # The paired difference from C-PDF: the mean over queries of the per-query success differences.
        def per_query(sampler):
            out = {}
            for run in runs:
                if run["variant"] == v and run["sampler"] == sampler:
                    out.setdefault(int(run["query"]), []).append(float(run["success"]))
            return {q: sum(vals) / len(vals) for q, vals in out.items()}
        a, b = per_query(s), per_query("custom")
        d = sum(a[q] - b[q] for q in a) / len(a)
        check(abs(float(x["vs_custom"]) - d) < 1e-5, f"{v} {s}: vs_custom {x['vs_custom']}, recomputed {d}")
        check(x["vs_custom_ci_low"] == "" or float(x["vs_custom_ci_low"]) <= d <= float(x["vs_custom_ci_high"]),
              f"{v} {s}: the difference lies outside its own interval")
    if s in ("custom", "uniform"):
        check(x["vs_custom"] == "", f"{v} {s}: no difference from itself or for a sampler that learns nothing")

def per_query(variant, sampler):
    out = {}
    for run in runs:
        if run["variant"] == variant and run["sampler"] == sampler:
            out.setdefault(int(run["query"]), []).append(float(run["success"]))
    return {q: sum(vals) / len(vals) for q, vals in out.items()}


# Every pair of learners: the mean of per-query differences with Student's t on 2 degrees of
# freedom (3 queries: 4.302653), and "ahead" exactly when that interval excludes 0.
pair_rows = rows(os.path.join(run_dir, "learning_pairs.csv"))
check(len(pair_rows) == 3 * 3, f"3 levels x 3 pairs of learners, found {len(pair_rows)}")
for p in pair_rows:
    a, b = per_query(p["variant"], p["sampler_a"]), per_query(p["variant"], p["sampler_b"])
    d = [a[q] - b[q] for q in a]
    mean = sum(d) / len(d)
    sd = (sum((x - mean) ** 2 for x in d) / (len(d) - 1)) ** 0.5
    half = 4.302652729749464 * sd / len(d) ** 0.5
    where = f"{p['variant']} {p['sampler_a']} - {p['sampler_b']}"
    check(abs(float(p["difference"]) - mean) < 1e-5, f"{where}: difference {p['difference']}, recomputed {mean}")
    check(abs(float(p["ci_low"]) - (mean - half)) < 1e-4 and abs(float(p["ci_high"]) - (mean + half)) < 1e-4,
          f"{where}: interval [{p['ci_low']}, {p['ci_high']}], recomputed [{mean - half}, {mean + half}]")
    expected = p["sampler_a"] if mean - half > 1e-9 else p["sampler_b"] if mean + half < -1e-9 else ""
    check(p["ahead"] == expected, f"{where}: ahead \"{p['ahead']}\", expected \"{expected}\"")

with open(os.path.join(run_dir, "LEARNING.md")) as f:
    md = f.read()
check("## Task 2" in md, "LEARNING.md has task 2's section")
# Each level's winner is a learner with the highest success there.
names = {"C-PDF": "custom", "C*-PDF": "custom-joint", "GMM": "gmm", "KDE": "kde"}
winners = [line for line in md.splitlines() if line.startswith("- |S| = ")]
check(len(winners) == 3, f"LEARNING.md names a winner at each of the three levels, found {len(winners)}")
for line in winners:
    runs_at = int(line.split("(")[1].split(" runs")[0])
    name = line.split("**")[1]
    success = {x["sampler"]: float(x["estimate"]) for x in curve
               if x["metric"] == "success_rate" and x["collection_runs"] == str(runs_at)}
    check(names.get(name) in success and success[names[name]] == max(success.values()),
          f"{runs_at} runs: {name} is not a learner with the highest success {success}")
for name in ("learning_curve_success.png", "learning_curve_density.png"):
    path = os.path.join(run_dir, "figures", name)
    check(os.path.isfile(path) and os.path.getsize(path) > 10000, f"{name} written")

# Bad input: a run without a learning curve, and a variant's missing distribution.
plain = os.path.join(work, "plain")
shutil.copytree(run_dir, plain)
with open(os.path.join(plain, "run_config.json")) as f:
    config = json.load(f)
for t in config["tasks"]:
    for v in t.get("variants", []):
        v["factor"] = "something else"
with open(os.path.join(plain, "run_config.json"), "w") as f:
    json.dump(config, f)
r = run_script(plain)
check(r.returncode == 2 and "no variants of factor \"collection runs\"" in r.stderr, f"no curve: {r.returncode} {r.stderr}")
missing = os.path.join(work, "missing")
shutil.copytree(run_dir, missing)
os.remove(os.path.join(missing, "distributions", "runs-5", "task2.json"))
r = run_script(missing)
check(r.returncode == 2 and os.path.join("runs-5", "task2.json") in r.stderr, f"missing distribution: {r.returncode} {r.stderr}")

for f in failures:
    print("FAIL", f)
print(f"{len(failures)} failure(s)" if failures else "learning_curve.py: all checks pass")
sys.exit(1 if failures else 0)
