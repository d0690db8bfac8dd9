#!/usr/bin/python3
"""OMPL benchmark logs (rrtbench export-ompl, and reproduce's DIR/ompl/) read by OMPL's own
consumer, ompl_benchmark_statistics (Debian's ompl-demos), into SQLite.

    ompl_export_check.py RRTBENCH SOURCE_DIR WORK_DIR [RRTBENCH_OMPL]

Runs a tiny reproduce (task 2: 3 queries x 2 trials, U-PDF and C-PDF, and one variant), builds
the database from the logs reproduce wrote, and checks, for every (task, variant) experiment and
planner configuration, that the run count, the success rate (mean of `solved`; table.csv's
successes / runs), the mean
`graph_states` and the mean `path_length` over solved runs equal table.csv's runs, success_rate,
tree_density and path_m; that `export-ompl` writes the same logs again; and that a directory
without runs.csv is a usage error. With RRTBENCH_OMPL, `rrtbench-ompl compare`'s logs go into the
same database beside them, each of its contenders' success rates equal to its runs.csv's. Exit 0 on success, 1 on a failed check, 77 (skipped, loudly)
without ompl_benchmark_statistics.
"""
import csv
import filecmp
import glob
import json
import os
import shutil
import sqlite3
import subprocess
import sys

STATS = "/usr/bin/ompl_benchmark_statistics"
if not os.path.exists(STATS):
    print(f"SKIPPED: {STATS} is not installed (Debian's ompl-demos; scripts/install-deps.sh --with-ompl "
          "installs it)", file=sys.stderr)
    sys.exit(77)

exe, source, work = sys.argv[1:4]
ompl_exe = sys.argv[4] if len(sys.argv) > 4 else None
failures = []


def check(cond, what):
    if not cond:
        failures.append(what)


shutil.rmtree(work, ignore_errors=True)
os.makedirs(work)
plan = os.path.join(work, "plan.json")
with open(plan, "w") as f:
    json.dump({"name": "ompl-export", "base_seed": 1, "trials": 2, "draw": "alias", "tasks": [
        {"task": 2, "scenario": os.path.join(source, "scenarios", "task2.json"), "queries": 3,
         "samplers": ["uniform", "custom"],
         "variants": [{"name": "p-0.3", "overrides": {"/planner/goal_bias": 0.3}, "samplers": ["uniform"]}]}]}, f)
run = os.path.join(work, "run")
r = subprocess.run([exe, "reproduce", "--plan", plan, "--paper", os.path.join(source, "results", "paper"), "--out", run],
                   capture_output=True, text=True)
check(r.returncode == 0, f"reproduce: exit {r.returncode}: {r.stderr[-400:]}")
logs = sorted(glob.glob(os.path.join(run, "ompl", "*.log")))
check([os.path.basename(p) for p in logs] == ["task2.log", "task2.p-0.3.log"], f"logs written: {logs}")

db = os.path.join(work, "results.db")
r = subprocess.run([sys.executable, STATS, *logs, "-d", db], capture_output=True, text=True)
check(r.returncode == 0, f"ompl_benchmark_statistics: exit {r.returncode}: {r.stderr[-600:]}")



def check_against_table(con, run_dir, label):
    """Every planner configuration of the database agrees with run_dir/table.csv."""
    table = {}
    with open(os.path.join(run_dir, "table.csv"), newline="") as f:
        for row in csv.DictReader(f):
            table[(row["variant"], f"control_{row['planner']}_{row['sampler']}")] = row
    got = con.execute("""SELECT e.variant, p.name, COUNT(*), AVG(r.solved), AVG(r.graph_states),
                                AVG(CASE WHEN r.solved = 1 THEN r.path_length END), e.runcount, e.version
                         FROM runs r JOIN plannerConfigs p ON r.plannerid = p.id JOIN experiments e ON r.experimentid = e.id
                         GROUP BY e.id, p.id""").fetchall()
    check(len(got) == 3, f"{label}: 3 planner configurations (base: uniform, custom; p-0.3: uniform), found {len(got)}")
    for variant, name, runs, solved, states, length, runcount, version in got:
        t = table.get((variant, name))
        if t is None:
            check(False, f"{label}: {variant} {name}: not in table.csv")
            continue
        where = f"{label}: {variant} {name}"
        check(runs == int(t["runs"]) == runcount, f"{where}: {runs} runs, table.csv {t['runs']}, runcount {runcount}")
        # (table.csv's rates have six digits: its successes / runs are exact)
        check(abs(solved - int(t["successes"]) / int(t["runs"])) < 1e-12, f"{where}: success {solved} vs table.csv "
              f"{t['successes']} / {t['runs']}")
        check(abs(states - float(t["tree_density"])) < 1e-4 * float(t["tree_density"]),
              f"{where}: mean graph states {states} vs table.csv tree_density {t['tree_density']}")
        if t["path_m"]:
            check(abs(length - float(t["path_m"])) < 1e-5 * float(t["path_m"]), f"{where}: path length {length} vs {t['path_m']}")
        check(version.startswith("rrtbench "), f"{where}: version {version}")


con = sqlite3.connect(db)
check_against_table(con, run, "reproduce")
# Each experiment's scenario hash is its own variant's (run_config.json).
with open(os.path.join(run, "run_config.json")) as f:
    config = json.load(f)
hashes = {"base": config["tasks"][0]["scenario_hash"]}
hashes.update({v["name"]: v["scenario_hash"] for v in config["tasks"][0].get("variants", [])})
for variant, scenario_hash in con.execute("SELECT variant, scenario_hash FROM experiments"):
    check(scenario_hash == hashes.get(variant), f"{variant}: scenario_hash {scenario_hash}, run_config {hashes.get(variant)}")
# Failed runs are Timeout with no path values (the empty-field path of the format).
failed = con.execute("SELECT COUNT(*), COUNT(path_length) FROM runs WHERE solved = 0").fetchone()
check(failed[0] > 0 and failed[1] == 0, f"failed runs {failed[0]} (want some), with a path length: {failed[1]} (want 0)")
statuses = dict(con.execute("SELECT value, description FROM enums WHERE name = 'status'").fetchall())
check(statuses.get(6) == "Exact solution" and statuses.get(4) == "Timeout", f"status enum: {statuses}")
mismatch = con.execute("SELECT COUNT(*) FROM runs WHERE (solved = 1) != (status = 6)").fetchone()[0]
check(mismatch == 0, f"{mismatch} runs whose status disagrees with solved")

# export-ompl --out into a folder of other experiments' logs: the same logs, and the others kept.
again = os.path.join(work, "again")
os.makedirs(again)
with open(os.path.join(again, "another_experiment.log"), "w") as f:
    f.write("not ours\n")
r = subprocess.run([exe, "export-ompl", run, "--out", again], capture_output=True, text=True)
check(r.returncode == 0, f"export-ompl: exit {r.returncode}: {r.stderr}")
for p in logs:
    check(filecmp.cmp(p, os.path.join(again, os.path.basename(p)), shallow=False), f"export-ompl rewrote {p} differently")
check(sorted(os.listdir(again)) == sorted(["another_experiment.log"] + [os.path.basename(p) for p in logs]),
      f"export-ompl --out left {sorted(os.listdir(again))}")
r = subprocess.run([exe, "export-ompl", work], capture_output=True, text=True)
check(r.returncode == 2 and "runs.csv: no such file" in r.stderr, f"no runs.csv: exit {r.returncode}: {r.stderr}")

# The directory's own ompl/ is replaced as a set: a stale log goes, a file that is no log stays,
# nothing is left beside it.
with open(os.path.join(run, "ompl", "stale.log"), "w") as f:
    f.write("an earlier configuration's\n")
with open(os.path.join(run, "ompl", "notes.txt"), "w") as f:
    f.write("the user's\n")
before = {p: open(p).read() for p in logs}
r = subprocess.run([exe, "export-ompl", run], capture_output=True, text=True)
check(r.returncode == 0, f"export-ompl DIR: exit {r.returncode}: {r.stderr}")
check(sorted(os.listdir(os.path.join(run, "ompl"))) == sorted(["notes.txt"] + [os.path.basename(p) for p in logs]),
      f"export-ompl DIR left in ompl/: {sorted(os.listdir(os.path.join(run, 'ompl')))}")
check(all(open(p).read() == text for p, text in before.items()), "export-ompl DIR rewrote the logs differently")
check(not [n for n in os.listdir(run) if n.startswith(".ompl")], f"left beside ompl/: {sorted(os.listdir(run))}")


def check_whole_set(label):
    names = sorted(os.listdir(os.path.join(run, "ompl")))
    check(names == sorted(["notes.txt"] + [os.path.basename(p) for p in logs]), f"{label}: ompl/ holds {names}")
    check(all(open(p).read() == text for p, text in before.items()), f"{label}: the logs differ")
    check(open(os.path.join(run, "ompl", "notes.txt")).read() == "the user's\n", f"{label}: notes.txt changed")
    check(not [n for n in os.listdir(run) if n.startswith(".ompl")], f"{label}: left beside ompl/: {sorted(os.listdir(run))}")


# A filesystem without renameat2's exchange (strace makes every renameat2 fail with EINVAL): the
# two-rename fallback gives the same set.
# (LeakSanitizer cannot stop the world under strace's ptrace: off for this one run of a sanitized build)
r = subprocess.run(["strace", "-f", "-o", os.devnull, "-e", "trace=renameat2", "-e", "inject=renameat2:error=EINVAL",
                    exe, "export-ompl", run], capture_output=True, text=True,
                   env=dict(os.environ, ASAN_OPTIONS=os.environ.get("ASAN_OPTIONS", "") + ":detect_leaks=0"))
check(r.returncode == 0, f"export-ompl without the exchange: exit {r.returncode}: {r.stderr}")
check_whole_set("without the exchange")
# Killed between the fallback's two renames: no ompl/, the old set in .ompl.old, a new one in
# .ompl.new. The next write puts the old set back (the user's file with it) and writes anew.
os.rename(os.path.join(run, "ompl"), os.path.join(run, ".ompl.old"))
os.makedirs(os.path.join(run, ".ompl.new"))
with open(os.path.join(run, ".ompl.new", "task2.log"), "w") as f:
    f.write("half a set\n")
r = subprocess.run([exe, "export-ompl", run], capture_output=True, text=True)
check(r.returncode == 0, f"export-ompl after a kill between the renames: exit {r.returncode}: {r.stderr}")
check_whole_set("after a kill between the renames")

# Two shards merged by `rrtbench table`: the merge's logs hold every run, and agree with its table.csv
# (which equals the one-machine run's).
shards = []
for k in (1, 2):
    shard = os.path.join(work, f"shard{k}")
    r = subprocess.run([exe, "reproduce", "--plan", plan, "--paper", os.path.join(source, "results", "paper"),
                        "--shard", f"{k}/2", "--out", shard], capture_output=True, text=True)
    check(r.returncode == 0, f"reproduce --shard {k}/2: exit {r.returncode}: {r.stderr[-400:]}")
    shards.append(shard)
merged = os.path.join(work, "merged")
r = subprocess.run([exe, "table", *shards, "--paper", os.path.join(source, "results", "paper"), "--out", merged],
                   capture_output=True, text=True)
check(r.returncode == 0, f"table: exit {r.returncode}: {r.stderr[-400:]}")
with open(os.path.join(merged, "manifest.json")) as f:
    manifest = json.load(f)
check(manifest.get("rrtbench") == "table" and manifest["config"].get("shards") == 2 and "shard" not in manifest["config"]
      and len(manifest.get("inputs", [])) == 2, f"merge manifest: {json.dumps(manifest)[:300]}")
check(filecmp.cmp(os.path.join(run, "table.csv"), os.path.join(merged, "table.csv"), shallow=False),
      "the merge's table.csv differs from the one-machine run's")
merged_logs = sorted(glob.glob(os.path.join(merged, "ompl", "*.log")))
check([os.path.basename(p) for p in merged_logs] == ["task2.log", "task2.p-0.3.log"], f"merge's logs: {merged_logs}")
merged_db = os.path.join(work, "merged.db")
r = subprocess.run([sys.executable, STATS, *merged_logs, "-d", merged_db], capture_output=True, text=True)
check(r.returncode == 0, f"ompl_benchmark_statistics on the merge's logs: exit {r.returncode}: {r.stderr[-600:]}")
if r.returncode == 0:
    check_against_table(sqlite3.connect(merged_db), merged, "merge")
r = subprocess.run([exe, "export-ompl", merged, "--out", os.path.join(work, "merged_again")], capture_output=True, text=True)
check(r.returncode == 0, f"export-ompl of the merge: exit {r.returncode}: {r.stderr}")

if ompl_exe:
    cmp = os.path.join(work, "compare")
    r = subprocess.run([ompl_exe, "compare", os.path.join(source, "scenarios", "task2.json"), "--out", cmp, "--trials", "3"],
                       capture_output=True, text=True)
    check(r.returncode == 0, f"rrtbench-ompl compare: exit {r.returncode}: {r.stderr[-400:]}")
    r = subprocess.run([sys.executable, STATS, "-a", *glob.glob(os.path.join(cmp, "ompl", "*.log")), "-d", db],
                       capture_output=True, text=True)
    check(r.returncode == 0, f"ompl_benchmark_statistics on compare's logs: exit {r.returncode}: {r.stderr[-600:]}")
    expected = {}
    with open(os.path.join(cmp, "runs.csv"), newline="") as f:
        for row in csv.DictReader(f):
            expected.setdefault(f"control_{row['planner']}_{row['sampler']}", []).append(int(row["success"]))
    got = dict((name, (n, s)) for name, n, s in con.execute(
        """SELECT p.name, COUNT(*), AVG(r.solved) FROM runs r JOIN plannerConfigs p ON r.plannerid = p.id
           JOIN experiments e ON r.experimentid = e.id WHERE e.name = 'compare_task2' GROUP BY p.id"""))
    check(set(got) == set(expected) and len(got) >= 2, f"compare's configurations {sorted(got)} vs runs.csv {sorted(expected)}")
    for name, values in expected.items():
        if name in got:
            check(got[name] == (len(values), sum(values) / len(values)), f"compare {name}: {got[name]} vs runs.csv")
    check(con.execute("SELECT COUNT(DISTINCT experimentid) FROM runs").fetchone()[0] == 3,
          "one database holds the two reproduce experiments and compare's")

for f in failures:
    print("FAIL", f)
print(f"{len(failures)} failure(s)" if failures else "ompl_benchmark_statistics reads the logs; every configuration agrees with table.csv")
sys.exit(1 if failures else 0)
