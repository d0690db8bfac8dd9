#!/usr/bin/python3
"""scripts/sensitivity.py against hand-made inputs whose answers are known, then on a real tiny
reproduce run with variants.

    sensitivity_check.py SCRIPT RRTBENCH SOURCE_DIR WORK_DIR

Part 2 (run first) runs `rrtbench reproduce` on task 2 with two variants and checks that every
output is written and consistent with table.csv. Part 1 then writes a run directory by hand,
with that run's runs.csv header and metrics.json: run_config.json with three variants (paired,
unpaired, one query) and runs.csv with chosen outcomes, so that the intervals over queries, which
cells move, which paper values lie inside, the distances and the ranks are known in closed form.
Exit 0 on success, 1 on a failed check.
"""
import csv
import json
import os
import shutil
import subprocess
import sys

script, exe, source, work = sys.argv[1:5]
T3 = 3.182446305284263  # Student's t, 3 degrees of freedom, 0.975 quantile (published: 3.18244631)
failures = []


def check(cond, what):
    if not cond:
        failures.append(what)


def rows(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


shutil.rmtree(work, ignore_errors=True)
os.makedirs(work)

# ---- Part 2: a real run ---------------------------------------------------------------------
plan = os.path.join(work, "plan.json")
with open(plan, "w") as f:
    json.dump({"name": "s", "base_seed": 1, "trials": 2, "draw": "alias", "tasks": [
        {"task": 2, "scenario": os.path.join(source, "scenarios", "task2.json"), "queries": 3,
         "samplers": ["uniform", "goal-bias"], "variants": [
             {"sweep": {"/planner/goal_bias": [0.3]}, "labels": {"/planner/goal_bias": "p"}, "factor": "goal bias"},
             {"name": "tol-0.07", "factor": "goal tolerance", "level": 0.07,
              "overrides": {"/planner/goal_tolerance/x_m": 0.07, "/planner/goal_tolerance/y_m": 0.07}}]}]}, f)
run_dir = os.path.join(work, "run")
r = subprocess.run([exe, "reproduce", "--plan", plan, "--paper", os.path.join(source, "results", "paper"),
                    "--out", run_dir, "--jobs", "2"], capture_output=True, text=True)
check(r.returncode == 0, f"reproduce: exit {r.returncode}: {r.stderr[-500:]}")
r = subprocess.run([sys.executable, script, "--run-dir", run_dir, "--paper", os.path.join(source, "results", "paper")],
                   capture_output=True, text=True, cwd=source)
check(r.returncode == 0, f"real run: exit {r.returncode}: {r.stderr}")
table = {(x["variant"], x["sampler"]): x for x in rows(os.path.join(run_dir, "table.csv"))}
sens = rows(os.path.join(run_dir, "sensitivity.csv"))
check(len(sens) == 3 * 2 * 5, f"3 variants x 2 samplers x 5 metrics, found {len(sens)} rows")
for x in sens:  # the estimates are table.csv's (the intervals are over queries, table.csv's over runs)
    t = table[(x["variant"], x["sampler"])]
    if t[x["metric"]] == "":
        continue
    check(abs(float(x["ours"]) - float(t[x["metric"]])) <= 1e-5 * max(1, abs(float(t[x["metric"]]))),
          f"sensitivity.csv's estimate is table.csv's: {x}")
    check(x["base"] == next(y for y in sens if y["variant"] == "base" and y["sampler"] == x["sampler"] and
                            y["metric"] == x["metric"])["ours"], f"the base column is the base variant's: {x}")
check({x["factor"] for x in sens} == {"base", "goal bias", "goal tolerance"}, "factors")
check({x["base_level"] for x in sens if x["factor"] == "goal bias"} == {"0.05"}, "goal bias's base level is 0.05")
check(len(rows(os.path.join(run_dir, "fit.csv"))) == 3, "fit.csv: one row per variant")
report = open(os.path.join(run_dir, "SENSITIVITY.md")).read()
check("## Task 2" in report and "**goal bias**" in report and "**goal tolerance**" in report, "report sections")
try:
    import matplotlib  # noqa: F401
    png = os.path.join(run_dir, "figures", "sensitivity_task2.png")
    check(os.path.isfile(png) and os.path.getsize(png) > 20_000, f"{png}: missing or tiny")
except ImportError:
    print("matplotlib missing: the figure is not checked")

# ---- Part 1: closed form ------------------------------------------------------------------
# runs.csv by hand, with the real run's header and metrics.json: task 1, U-PDF, 4 queries x 2
# trials; success and tree_vertices chosen so every interval is known in closed form.
d = os.path.join(work, "hand")
paper = os.path.join(work, "paper")
os.makedirs(d)
os.makedirs(paper)
shutil.copy(os.path.join(run_dir, "metrics.json"), d)
with open(os.path.join(run_dir, "runs.csv")) as f:
    header = f.readline().strip().split(",")
scenario = os.path.join(work, "s.json")
with open(scenario, "w") as f:
    json.dump({"name": "task1", "planner": {"step_s": 0.4}, "random_queries": {"spread": {"x_m": 0.1}}}, f)
with open(os.path.join(d, "run_config.json"), "w") as f:
    json.dump({"tasks": [{"task": 1, "scenario": scenario, "variants": [
        {"name": "dt-0.3", "factor": "dt", "level": 0.3, "overrides": {"/planner/step_s": 0.3}},
        {"name": "box-0.2", "factor": "query box", "level": 0.2, "overrides": {"/random_queries/spread/x_m": 0.2}},
        {"name": "one-q", "factor": "layout", "level": "one-q", "overrides": {}}]}]}, f)
base_success = {0: (1, 1), 1: (1, 1), 2: (1, 1), 3: (1, 0)}
base_vertices = {0: 100, 1: 200, 2: 300, 3: 400}
runs = []
for variant, starts, success, extra, queries in [
        ("base", "s", base_success, 0, range(4)),
        ("dt-0.3", "s", {q: (0, 0) for q in range(4)}, 10, range(4)),  # same starts: paired
        ("box-0.2", "b", base_success, 0, range(4)),                  # other starts: unpaired
        ("one-q", "s", base_success, 0, [0])]:                          # one query: no interval
    for q in queries:
        for t in range(2):
            row = {c: "" for c in header}
            row.update(task="task1", variant=variant, planner="rrt", sampler="uniform", query=q, trial=t, seed=1,
                       start_x_m=f"{starts}{q}", success=success[q][t], tree_vertices=base_vertices[q] + extra,
                       connectivity=0.5, iterations=10)
            runs.append(row)
with open(os.path.join(d, "runs.csv"), "w", newline="") as f:
    w = csv.DictWriter(f, fieldnames=header)
    w.writeheader()
    w.writerows(runs)
for name in ("table2.csv", "table3.csv", "table4.csv"):
    with open(os.path.join(paper, name), "w") as f:
        f.write("task,sampler,tree_density,connectivity,path_vertices,path_m,success_rate\n")
        if name == "table2.csv":
            f.write("1,uniform,7041.6,,,,0.26\n")
r = subprocess.run([sys.executable, script, "--run-dir", d, "--paper", paper], capture_output=True, text=True)
check(r.returncode == 0, f"hand: exit {r.returncode}: {r.stderr}")
sens = {(x["variant"], x["metric"]): x for x in rows(os.path.join(d, "sensitivity.csv"))}


def near(text, value, what):
    check(text != "" and abs(float(text) - value) < 1e-4, f"{what}: {text!r}, expected {value:.6g}")


# Base success: S = (2, 2, 2, 1), n = 2 each, r = 7/8; residuals (.25, .25, .25, -.75), sum of
# squares .75; se = sqrt(4/3 * .75) / 8 = .125; t95(3) = 3.182446: [0.477, 1] (kept in [0, 1]).
near(sens[("base", "success_rate")]["ours"], 0.875, "base success")
near(sens[("base", "success_rate")]["ci_low"], 0.875 - T3 * 0.125, "base success low")
near(sens[("base", "success_rate")]["ci_high"], 1.0, "base success high")
# Base density: r = 250, residuals (-300, -100, 100, 300): se = sqrt(4/3 * 200000) / 8.
se = (4 / 3 * 200000) ** 0.5 / 8
near(sens[("base", "tree_density")]["ci_low"], 250 - T3 * se, "base density low")
# dt-0.3, paired: per-query differences (-1, -1, -1, -.5), mean -.875, sd .25: [-1.273, -.477], down.
x = sens[("dt-0.3", "success_rate")]
check(x["paired"] == "1" and x["moved"] == "down", f"dt-0.3 success: paired and down: {x}")
near(x["difference_ci_high"], -0.875 + T3 * 0.25 / 2, "dt-0.3 difference high")
# dt-0.3 density: every query +10 exactly: a paired shift without spread is decided.
check(sens[("dt-0.3", "tree_density")]["moved"] == "up", "dt-0.3 density: up")
# box-0.2, unpaired (other starts), the same outcomes: difference 0 within +-T3 * sqrt(2) * .125.
x = sens[("box-0.2", "success_rate")]
check(x["paired"] == "0" and x["moved"] == "", f"box-0.2: unpaired, not moved: {x}")
near(x["difference_ci_high"], T3 * (2 ** 0.5) * 0.125, "box-0.2 difference high")
# One query: no interval, so neither moved nor judged against the paper.
x = sens[("one-q", "success_rate")]
check(x["ci_low"] == "" and x["moved"] == "" and x["paper_in_ci"] == "", f"one query: no interval: {x}")
check(sens[("base", "success_rate")]["paper_in_ci"] == "0", "0.26 lies outside the base's [0.477, 1]")
check(sens[("dt-0.3", "success_rate")]["base_level"] == "0.4", "dt's base level is the scenario's step_s")
check(sens[("box-0.2", "success_rate")]["base_level"] == "0.1", "the box's base level is the scenario's spread")
check(sens[("one-q", "success_rate")]["base_level"] == "base", "a categorical level's base is 'base'")
fit = {x["variant"]: x for x in rows(os.path.join(d, "fit.csv"))}
# Distances over success (paper 0.26) and density (paper 7041.6).
expect = {"base": (0.615 / 0.875 + 6791.6 / 7041.6) / 2, "dt-0.3": (1 + 6781.6 / 7041.6) / 2,
          "box-0.2": (0.615 / 0.875 + 6791.6 / 7041.6) / 2}
for v, dist in expect.items():
    near(fit[v]["distance"], dist, f"fit {v} distance")
# one-q: success 1 over query 0 alone, density 100: ((1 - .26) / 1 + 6941.6 / 7041.6) / 2.
near(fit["one-q"]["distance"], (0.74 + 6941.6 / 7041.6) / 2, "fit one-q distance")
check([fit[v]["rank"] for v in ("base", "box-0.2", "one-q", "dt-0.3")] == ["1", "2", "3", "4"], f"ranks: {fit}")
report = open(os.path.join(d, "SENSITIVITY.md")).read()
check("- **dt** moves success rate (U-PDF 0.875 → 0 at 0.3 (-0.875 [-1.27, -0.477], paired))" in report,
      "the dt sentence")
check("- **query box** moves no metric beyond its interval" in report, "the query box sentence")
# Bad input: exit 2 with the file named.
bad = subprocess.run([sys.executable, script, "--run-dir", os.path.join(work, "nothing"), "--paper", paper],
                     capture_output=True, text=True)
check(bad.returncode == 2 and "run_config.json" in bad.stderr, f"missing dir: exit {bad.returncode}: {bad.stderr}")

for f in failures:
    print("FAILED:", f)
sys.exit(1 if failures else 0)
