#!/usr/bin/python3
"""scripts/sensitivity.py against hand-made inputs whose answers are known, then on a real tiny
reproduce run with variants.

    sensitivity_check.py SCRIPT RRTBENCH SOURCE_DIR WORK_DIR

Part 1 writes a run directory by hand: a scenario, run_config.json with three variants (a sweep
value, a named tolerance, a categorical layout) and table.csv with chosen intervals, so that
which cells move, which paper values lie inside, the distances and the ranks are known in closed
form. Part 2 runs `rrtbench reproduce` on task 2 with two variants and checks that every output
is written and consistent with table.csv. Exit 0 on success, 1 on a failed check.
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


shutil.rmtree(work, ignore_errors=True)
os.makedirs(work)

# ---- Part 1: closed form ------------------------------------------------------------------
d = os.path.join(work, "hand")
paper = os.path.join(work, "paper")
os.makedirs(d)
os.makedirs(paper)
scenario = os.path.join(work, "s.json")
with open(scenario, "w") as f:
    json.dump({"name": "task1", "planner": {"step_s": 0.4, "goal_tolerance": {"x_m": 0.03, "y_m": 0.03}}}, f)
with open(os.path.join(d, "run_config.json"), "w") as f:
    json.dump({"tasks": [{"task": 1, "scenario": scenario, "variants": [
        {"name": "dt-0.3", "factor": "dt", "level": 0.3, "overrides": {"/planner/step_s": 0.3}},
        {"name": "tol-0.05", "factor": "goal tolerance", "level": 0.05,
         "overrides": {"/planner/goal_tolerance/x_m": 0.05, "/planner/goal_tolerance/y_m": 0.05}},
        {"name": "room-b", "factor": "layout", "level": "room-b", "overrides": {}}]}]}, f)
metrics = ["success_rate", "tree_density", "connectivity", "path_vertices", "path_m"]
header = ["task", "variant", "planner", "sampler", "runs", "successes"] + \
    [m + s for m in metrics for s in ("", "_ci_low", "_ci_high")]
# (variant, success, lo, hi, density, lo, hi); the other metrics empty.
cells = [("base", 0.30, 0.25, 0.35, 7000, 6800, 7200),
         ("dt-0.3", 0.15, 0.10, 0.20, 7100, 6900, 7300),   # success down (0.20 < 0.25); density not moved
         ("tol-0.05", 0.40, 0.33, 0.47, 9000, 8000, 9000),  # success overlaps (0.33 < 0.35); density up (8000 > 7200)
         ("room-b", 0.30, 0.30, 0.30, 5000, 5000, 5000)]   # zero-width: one value, never judged
with open(os.path.join(d, "table.csv"), "w", newline="") as f:
    w = csv.writer(f)
    w.writerow(header)
    for v, s, slo, shi, t, tlo, thi in cells:
        w.writerow(["task1", v, "rrt", "uniform", 200, int(s * 200), s, slo, shi, t, tlo, thi] + [""] * 9)
    w.writerow(["task1", "base", "sst", "uniform", 200, 0, 0.9, 0.8, 1.0, 1, 1, 2] + [""] * 9)  # other planners ignored
for name in ("table2.csv", "table3.csv", "table4.csv"):
    with open(os.path.join(paper, name), "w") as f:
        f.write("task,sampler,tree_density,connectivity,path_vertices,path_m,success_rate\n")
        if name == "table2.csv":
            f.write("1,uniform,7041.6,,,,0.26\n")
r = subprocess.run([sys.executable, script, "--run-dir", d, "--paper", paper], capture_output=True, text=True)
check(r.returncode == 0, f"hand: exit {r.returncode}: {r.stderr}")
sens = {(x["variant"], x["metric"]): x for x in rows(os.path.join(d, "sensitivity.csv"))}
check(sens[("dt-0.3", "success_rate")]["moved"] == "down", "dt-0.3 success should move down")
check(sens[("dt-0.3", "tree_density")]["moved"] == "", "dt-0.3 density should not move")
check(sens[("tol-0.05", "success_rate")]["moved"] == "", "tol-0.05 success overlaps the base")
check(sens[("tol-0.05", "tree_density")]["moved"] == "up", "tol-0.05 density should move up")
check(sens[("room-b", "success_rate")]["moved"] == "", "a zero-width interval is never judged")
check(sens[("room-b", "success_rate")]["paper_in_ci"] == "", "a zero-width interval holds no paper value")
check(sens[("dt-0.3", "success_rate")]["base_level"] == "0.4", "dt's base level is the scenario's step_s")
check(sens[("tol-0.05", "success_rate")]["base_level"] == "0.03", "the tolerance's base level is x_m's")
check(sens[("room-b", "success_rate")]["base_level"] == "base", "a categorical level's base is 'base'")
fit = {x["variant"]: x for x in rows(os.path.join(d, "fit.csv"))}
# Paper cells of task 1 uniform: success 0.26 and density 7041.6.
#   base: 0.26 in [0.25, 0.35], 7041.6 in [6800, 7200]   -> 2 in; distance ((0.30-0.26)/0.30 + (7041.6-7000)/7041.6)/2
#   dt-0.3: density in [6900, 7300] only; ((0.26-0.15)/0.26 + (7100-7041.6)/7100)/2
expect = {"base": (2, (0.04 / 0.30 + 41.6 / 7041.6) / 2), "dt-0.3": (1, (0.11 / 0.26 + 58.4 / 7100) / 2),
          "tol-0.05": (0, (0.14 / 0.40 + 1958.4 / 9000) / 2), "room-b": (0, (0.04 / 0.30 + 2041.6 / 7041.6) / 2)}
for v, (inside, dist) in expect.items():
    check(int(fit[v]["in_ci"]) == inside, f"fit {v}: in_ci {fit[v]['in_ci']}, expected {inside}")
    check(abs(float(fit[v]["distance"]) - dist) < 1e-5, f"fit {v}: distance {fit[v]['distance']}, expected {dist:.6g}")
ranks = sorted(expect, key=lambda v: expect[v][1])
check([fit[v]["rank"] for v in ranks] == ["1", "2", "3", "4"], f"ranks by distance: {[(v, fit[v]['rank']) for v in ranks]}")
report = open(os.path.join(d, "SENSITIVITY.md")).read()
check("Best fit to the paper: **base**" in report, "the report names the best fit")
check("- **dt** moves success rate (U-PDF 0.3 → 0.15 [0.1, 0.2] at 0.3)." in report, "the dt sentence")
check("- **layout** moves no metric beyond its interval" in report, "the layout sentence")
check(sens[("base", "success_rate")]["paper_in_ci"] == "1", "0.26 lies in the base's [0.25, 0.35]")
# Bad input: exit 2 with the file named.
bad = subprocess.run([sys.executable, script, "--run-dir", os.path.join(work, "nothing"), "--paper", paper],
                     capture_output=True, text=True)
check(bad.returncode == 2 and "run_config.json" in bad.stderr, f"missing dir: exit {bad.returncode}: {bad.stderr}")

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
for x in sens:
    t = table[(x["variant"], x["sampler"])]
    check(x["ours"] == t[x["metric"]] and x["ci_low"] == t[x["metric"] + "_ci_low"], f"sensitivity.csv copies table.csv: {x}")
    b = table[("base", x["sampler"])]
    check(x["base"] == b[x["metric"]], f"the base column is the base variant's: {x}")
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

for f in failures:
    print("FAILED:", f)
sys.exit(1 if failures else 0)
