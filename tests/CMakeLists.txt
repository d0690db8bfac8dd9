include(GoogleTest)

# One executable per test file: tests/NAME.cpp -> NAME, linked with the core and the CLI library.
function(rrtbench_test name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE rrtbench_cli GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    RRTBENCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    RRTBENCH_EXE="$<TARGET_FILE:rrtbench>")
  gtest_discover_tests(${name} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} DISCOVERY_TIMEOUT 60)
endfunction()

rrtbench_test(kinematic_car_test)
rrtbench_test(edge_path_test)
rrtbench_test(metric_test)
rrtbench_test(estimated_sincos_test)
rrtbench_test(world_test)
rrtbench_test(nearest_test)
rrtbench_test(rrt_test)
rrtbench_test(planner_test)
rrtbench_test(run_metrics_test)
rrtbench_test(sst_test)
rrtbench_test(scenario_validation_test)
rrtbench_test(cli_test)
rrtbench_test(random_queries_test)
rrtbench_test(describe_test)
rrtbench_test(hostile_input_test)
rrtbench_test(fuzz_regression_test)
rrtbench_test(experiment_plan_test)
rrtbench_test(engine_test)

# scripts/render_scenario.py draws task 1 to a non-trivial PNG (> 10 kB, many colours, no
# temporary left behind) and fails cleanly on a bad scenario. Skipped (exit 77) when Debian's
# /usr/bin/python3 cannot import matplotlib and numpy.
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/render_scenario_check.py [=[
import os, subprocess, sys
try:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.image
    import numpy
except ImportError as e:
    print("skipped: /usr/bin/python3 cannot import", e.name)
    sys.exit(77)
script, exe, scenario, bad, out_dir = sys.argv[1:6]
os.makedirs(out_dir, exist_ok=True)
for f in os.listdir(out_dir):
    os.remove(os.path.join(out_dir, f))
out = os.path.join(out_dir, "task1.png")
r = subprocess.run([sys.executable, script, "--rrtbench", exe, scenario, out])
assert r.returncode == 0, f"render_scenario.py exited {r.returncode}"
size = os.path.getsize(out)
assert size > 10_000, f"{out}: only {size} bytes"
img = matplotlib.image.imread(out)
assert img.ndim == 3 and min(img.shape[:2]) >= 400, f"{out}: shape {img.shape}"
rgb = (img[..., :3].reshape(-1, 3) * 255).round().astype(numpy.uint8)
spread = rgb.astype(float).std(axis=0).max()
colours = len(numpy.unique(rgb, axis=0))
assert spread > 10 and colours > 50, f"{out}: nearly one colour (std {spread}, {colours} colours)"
assert os.listdir(out_dir) == ["task1.png"], f"left behind: {os.listdir(out_dir)}"
bad_out = os.path.join(out_dir, "bad.png")
r = subprocess.run([sys.executable, script, "--rrtbench", exe, bad, bad_out], capture_output=True, text=True)
assert r.returncode == 2 and "/query/goal" in r.stderr, f"bad scenario: exit {r.returncode}: {r.stderr}"
assert os.listdir(out_dir) == ["task1.png"], f"bad scenario wrote: {os.listdir(out_dir)}"
print(f"ok: {out}: {size} bytes, {img.shape[1]} x {img.shape[0]} px, {colours} colours")
]=])
if(EXISTS /usr/bin/python3)
  add_test(NAME render_scenario_task1
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_BINARY_DIR}/render_scenario_check.py
                   ${PROJECT_SOURCE_DIR}/scripts/render_scenario.py $<TARGET_FILE:rrtbench>
                   ${PROJECT_SOURCE_DIR}/scenarios/task1.json
                   ${PROJECT_SOURCE_DIR}/tests/data/bad/goal_in_collision.json
                   ${CMAKE_CURRENT_BINARY_DIR}/render_scenario_out)
else()
  add_test(NAME render_scenario_task1 COMMAND sh -c "echo 'skipped: no /usr/bin/python3'; exit 77")
endif()
set_tests_properties(render_scenario_task1 PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 120)

# scripts/plot_distribution.py draws a distribution collected here with `rrtbench collect` on
# task 2 (about 2 s) to a non-trivial PNG (> 10 kB, many colours, no temporary left behind),
# also with the joint histogram, and fails cleanly (exit 2, nothing written) on a file that is
# not a distribution and on a scenario the distribution was not collected for. Skipped (exit 77)
# when Debian's /usr/bin/python3 cannot import matplotlib and numpy.
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/plot_distribution_check.py [=[
import os, subprocess, sys
try:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.image
    import mpl_toolkits.mplot3d  # noqa: F401
    import numpy
except ImportError as e:
    print("skipped: /usr/bin/python3 cannot import", e.name)
    sys.exit(77)
script, exe, scenario, other, out_dir = sys.argv[1:6]
os.makedirs(out_dir, exist_ok=True)
for f in os.listdir(out_dir):
    os.remove(os.path.join(out_dir, f))
dist = os.path.join(out_dir, "task2.json")

def written():  # what is in out_dir but collect's lock file, which it keeps there (runner/dir_lock.h)
    return sorted(f for f in os.listdir(out_dir) if f != ".rrtbench.lock")

r = subprocess.run([exe, "collect", "--scenario", scenario, "--out", dist], capture_output=True, text=True)
assert r.returncode == 0, f"collect exited {r.returncode}: {r.stderr}"
print("collect:", r.stdout.strip())

def check(out):
    size = os.path.getsize(out)
    assert size > 10_000, f"{out}: only {size} bytes"
    img = matplotlib.image.imread(out)
    assert img.ndim == 3 and min(img.shape[:2]) >= 600, f"{out}: shape {img.shape}"
    rgb = (img[..., :3].reshape(-1, 3) * 255).round().astype(numpy.uint8)
    spread = rgb.astype(float).std(axis=0).max()
    colours = len(numpy.unique(rgb, axis=0))
    assert spread > 10 and colours > 200, f"{out}: nearly one colour (std {spread}, {colours} colours)"
    print(f"ok: {out}: {size} bytes, {img.shape[1]} x {img.shape[0]} px, {colours} colours")

expected = ["task2.json"]
for name, extra in (("task2.png", []), ("task2_joint.png", ["--joint"])):
    out = os.path.join(out_dir, name)
    r = subprocess.run([sys.executable, script, "--rrtbench", exe, "--scenario", scenario, *extra, dist, out])
    assert r.returncode == 0, f"plot_distribution.py {' '.join(extra)} exited {r.returncode}"
    check(out)
    expected.append(name)
    assert written() == sorted(expected), f"left behind: {written()}"
bad_out = os.path.join(out_dir, "bad.png")
for args, message in (([scenario, bad_out], "/format"),
                      (["--rrtbench", exe, "--scenario", other, dist, bad_out], "not for")):
    r = subprocess.run([sys.executable, script, *args], capture_output=True, text=True)
    assert r.returncode == 2 and message in r.stderr, f"{args}: exit {r.returncode}: {r.stderr}"
    assert written() == sorted(expected), f"bad input wrote: {written()}"
]=])
if(EXISTS /usr/bin/python3)
  add_test(NAME plot_distribution_task2
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_BINARY_DIR}/plot_distribution_check.py
                   ${PROJECT_SOURCE_DIR}/scripts/plot_distribution.py $<TARGET_FILE:rrtbench>
                   ${PROJECT_SOURCE_DIR}/scenarios/task2.json ${PROJECT_SOURCE_DIR}/scenarios/task1.json
                   ${CMAKE_CURRENT_BINARY_DIR}/plot_distribution_out)
else()
  add_test(NAME plot_distribution_task2 COMMAND sh -c "echo 'skipped: no /usr/bin/python3'; exit 77")
endif()
set_tests_properties(plot_distribution_task2 PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 180)
rrtbench_test(scenario_statistics_test)
rrtbench_test(stats_test)
rrtbench_test(dynamic_bicycle_test)
rrtbench_test(collect_test)
rrtbench_test(distribution_test)
rrtbench_test(density_test)
rrtbench_test(learner_test)
# The C++ density fits against scikit-learn (python3-sklearn, installed by scripts/install-deps.sh).
add_executable(density_oracle_tool density_oracle_tool.cpp)
target_link_libraries(density_oracle_tool PRIVATE rrtbench_core)
if(EXISTS /usr/bin/python3)
  add_test(NAME density_oracle
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/density_oracle.py $<TARGET_FILE:density_oracle_tool>
                   ${CMAKE_CURRENT_BINARY_DIR}/density_oracle_out ${PROJECT_SOURCE_DIR})
else()
  add_test(NAME density_oracle COMMAND sh -c "echo 'skipped: no /usr/bin/python3'; exit 77")
endif()
set_tests_properties(density_oracle PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300)
# The learners' marginal curves (rrtbench marginals) against the plot script's former formulas.
if(EXISTS /usr/bin/python3)
  add_test(NAME marginals_oracle
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/marginals_oracle.py $<TARGET_FILE:rrtbench>
                   ${PROJECT_SOURCE_DIR} 1 2 5)
else()
  add_test(NAME marginals_oracle COMMAND sh -c "echo 'skipped: no /usr/bin/python3'; exit 77")
endif()
set_tests_properties(marginals_oracle PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 120)
rrtbench_test(tables_test)
rrtbench_test(reproduce_test)
rrtbench_test(results_directory_test)
rrtbench_test(atomic_file_test)

# CI's regression of success rates: the quick plan (every task and sampler, 4 trials a query)
# against results/baseline/ (`make baseline` regenerates it on purpose). Fails when a success
# rate's Wilson interval no longer overlaps the baseline's, or when runs.csv without its time
# column no longer hashes to the committed value.
add_test(NAME quick_regression
         COMMAND sh -c "rm -rf '${CMAKE_CURRENT_BINARY_DIR}/quick' && \
'$<TARGET_FILE:rrtbench>' reproduce --plan '${PROJECT_SOURCE_DIR}/scenarios/experiments/quick.json' \
--paper '${PROJECT_SOURCE_DIR}/results/paper' --out '${CMAKE_CURRENT_BINARY_DIR}/quick' && \
/usr/bin/python3 '${PROJECT_SOURCE_DIR}/scripts/check_baseline.py' check '${PROJECT_SOURCE_DIR}/results/baseline' \
'${CMAKE_CURRENT_BINARY_DIR}/quick'")
set_tests_properties(quick_regression PROPERTIES TIMEOUT 600 LABELS regression)

# scripts/plot_trees.py and scripts/plot_metrics.py on a tiny reproduce run built on the fly
# (task 2, one trial a query): every PNG must be substantial and many-coloured, the trees drawn with
# --jobs 2 and --jobs 1 byte-identical, bad input exit 2.
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/figure_scripts_check.py [=[
import os, shutil, subprocess, sys
try:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.image
    import numpy
except ImportError as e:
    print(f"skipped: {e}")
    sys.exit(77)
exe, source, out_dir = sys.argv[1:4]
shutil.rmtree(out_dir, ignore_errors=True)
run_dir = os.path.join(out_dir, "run")
r = subprocess.run([exe, "reproduce", "--plan", os.path.join(source, "scenarios/experiments/paper.json"),
                    "--paper", os.path.join(source, "results/paper"), "--tasks", "2", "--trials", "1",
                    "--out", run_dir], capture_output=True, text=True)
assert r.returncode == 0, f"reproduce exited {r.returncode}: {r.stderr}"

def check(out):
    size = os.path.getsize(out)
    assert size > 10_000, f"{out}: only {size} bytes"
    img = matplotlib.image.imread(out)
    rgb = (img[..., :3].reshape(-1, 3) * 255).round().astype(numpy.uint8)
    colours = len(numpy.unique(rgb, axis=0))
    assert colours > 200, f"{out}: only {colours} colours"
    print(f"ok: {out}: {size} bytes, {img.shape[1]} x {img.shape[0]} px, {colours} colours")

trees, metrics = (os.path.join(source, "scripts", s) for s in ("plot_trees.py", "plot_metrics.py"))
for name, extra in (("trees_task2.png", ["--jobs", "2"]), ("trees_task2_jobs1.png", ["--jobs", "1"]),
                    ("growth_task2.png", ["--growth"]), ("trees_task2_q1.png", ["--query", "1"])):
    out = os.path.join(out_dir, name)
    r = subprocess.run([sys.executable, trees, "--rrtbench", exe, "--run-dir", run_dir, "--task", "2",
                        "--out", out, *extra])
    assert r.returncode == 0, f"plot_trees.py {extra} exited {r.returncode}"
    check(out)
# Replays run at once draw the same picture as replays one after the other, byte for byte.
with open(os.path.join(out_dir, "trees_task2.png"), "rb") as a, open(os.path.join(out_dir, "trees_task2_jobs1.png"), "rb") as b:
    assert a.read() == b.read(), "plot_trees.py --jobs 2 and --jobs 1 drew different PNGs"
fig_dir = os.path.join(run_dir, "figures")
r = subprocess.run([sys.executable, metrics, "--table", os.path.join(run_dir, "table.csv"),
                    "--paper", os.path.join(source, "results/paper"), "--out-dir", fig_dir])
assert r.returncode == 0, f"plot_metrics.py exited {r.returncode}"
assert os.listdir(fig_dir) == ["metrics_task2.png"], f"figures: {os.listdir(fig_dir)}"
check(os.path.join(fig_dir, "metrics_task2.png"))
for args in ([trees, "--rrtbench", exe, "--run-dir", run_dir, "--task", "9", "--out", os.path.join(out_dir, "bad.png")],
             [trees, "--rrtbench", exe, "--run-dir", run_dir, "--task", "2", "--query", "99",
              "--out", os.path.join(out_dir, "bad.png")],
             [trees, "--rrtbench", exe, "--run-dir", run_dir, "--task", "2", "--jobs", "0",
              "--out", os.path.join(out_dir, "bad.png")],
             [metrics, "--table", os.path.join(out_dir, "none.csv"), "--paper", os.path.join(source, "results/paper"),
              "--out-dir", fig_dir]):
    r = subprocess.run([sys.executable, *args], capture_output=True, text=True)
    assert r.returncode == 2 and "plot_" in r.stderr, f"{args}: exit {r.returncode}: {r.stderr}"
assert not os.path.exists(os.path.join(out_dir, "bad.png")), "bad input wrote a PNG"
]=])
if(EXISTS /usr/bin/python3)
  add_test(NAME figure_scripts
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_BINARY_DIR}/figure_scripts_check.py
                   $<TARGET_FILE:rrtbench> ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/figure_scripts_out)
else()
  add_test(NAME figure_scripts COMMAND sh -c "echo 'skipped: no /usr/bin/python3'; exit 77")
endif()
# (under 30 s here; the replays with their edges take longer than a minute under ASan)
if(RRTBENCH_SANITIZE)
  set_tests_properties(figure_scripts PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 600)
else()
  set_tests_properties(figure_scripts PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 60)
endif()

# scripts/make_report.py on a small run made on the fly (task 2, one trial a query): every row of
# table.csv and comparison.csv appears cell by cell in a table of REPORT.md, and every claim id of
# the task appears with its verdict.
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/report_tables_check.py [=[
import csv, os, re, subprocess, sys
script, run_dir = sys.argv[1], sys.argv[2]
r = subprocess.run([sys.executable, script, run_dir], capture_output=True, text=True)
assert r.returncode == 0, f"make_report.py exited {r.returncode}: {r.stderr}"
report = open(os.path.join(run_dir, "REPORT.md")).read()

def cells(line):
    body = line.strip()[1:-1]
    parts = re.split(r"(?<!\\)\|", body)
    return [p.strip().replace("\\|", "|").replace("\\\\", "\\") for p in parts]

md_rows = [cells(l) for l in report.splitlines() if l.startswith("|") and l.rstrip().endswith("|")]
for name in ("table.csv", "comparison.csv", "collection.csv"):
    with open(os.path.join(run_dir, name), newline="") as f:
        rows = list(csv.reader(f))
    assert rows[0] in md_rows, f"{name}: header not in REPORT.md"
    for row in rows[1:]:
        assert row in md_rows, f"{name}: row not in REPORT.md: {row}"
    print(f"ok: {name}: {len(rows) - 1} rows")
with open(os.path.join(run_dir, "claims.csv"), newline="") as f:
    claims = list(csv.DictReader(f))
text = [c for c in claims if c["task"] == "task2" and not c["id"].startswith("H-")]
assert text, "no text claims for task 2"
for c in text:
    row = next((m for m in md_rows if m and m[0] == c["id"]), None)
    assert row is not None, f"claim {c['id']} not in a table of REPORT.md"
    assert row[-1] == c["verdict"], f"claim {c['id']}: verdict {row[-1]!r}, claims.csv {c['verdict']!r}"
    assert f"(`{c['id']}`): {c['verdict']}" in report, f"claim {c['id']}: no sentence with its verdict"
for c in claims:
    if c["task"] == "task2":
        assert f"`{c['id']}`" in report, f"claim {c['id']} not in REPORT.md"
print(f"ok: {len(text)} text claims with their verdicts")
# A time-limited configuration (run_config.json's, copied into manifest.json) gets the warning.
import json, shutil
assert "time-limited" not in report, "a run without a time limit warned of one"
limited = os.path.join(run_dir, "limited")
shutil.rmtree(limited, ignore_errors=True)
shutil.copytree(run_dir, limited, ignore=shutil.ignore_patterns("limited"))
with open(os.path.join(limited, "manifest.json")) as f:
    manifest = json.load(f)
manifest["config"]["tasks"][0]["time_limit_s"] = 2.5
with open(os.path.join(limited, "manifest.json"), "w") as f:
    json.dump(manifest, f)
r = subprocess.run([sys.executable, script, limited], capture_output=True, text=True)
assert r.returncode == 0, f"make_report.py exited {r.returncode}: {r.stderr}"
assert "**Warning: time-limited runs.** task2 2.5 s" in open(os.path.join(limited, "REPORT.md")).read(), "no warning"
print("ok: the time limit's warning")
r = subprocess.run([sys.executable, script, os.path.join(run_dir, "missing")], capture_output=True, text=True)
assert r.returncode == 2 and "not a directory" in r.stderr, f"missing dir: exit {r.returncode}: {r.stderr}"
]=])
if(EXISTS /usr/bin/python3)
  add_test(NAME report_tables
           COMMAND sh -c "rm -rf '${CMAKE_CURRENT_BINARY_DIR}/report_fixture' && \
'$<TARGET_FILE:rrtbench>' reproduce --plan '${PROJECT_SOURCE_DIR}/scenarios/experiments/paper.json' \
--paper '${PROJECT_SOURCE_DIR}/results/paper' --tasks 2 --trials 1 --out '${CMAKE_CURRENT_BINARY_DIR}/report_fixture' >/dev/null && \
/usr/bin/python3 '${CMAKE_CURRENT_BINARY_DIR}/report_tables_check.py' '${PROJECT_SOURCE_DIR}/scripts/make_report.py' \
'${CMAKE_CURRENT_BINARY_DIR}/report_fixture'")
else()
  add_test(NAME report_tables COMMAND sh -c "echo 'skipped: no /usr/bin/python3'; exit 77")
endif()
set_tests_properties(report_tables PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 180)

# rrtbench-ompl against the core, when OMPL was found (the top level says when it was not).
if(TARGET rrtbench_ompl)
  rrtbench_test(ompl_bridge_test)
  target_link_libraries(ompl_bridge_test PRIVATE rrtbench_ompl)
  target_compile_definitions(ompl_bridge_test PRIVATE RRTBENCH_OMPL_EXE="$<TARGET_FILE:rrtbench-ompl>")
  add_dependencies(ompl_bridge_test rrtbench-ompl)
  rrtbench_test(ompl_sst_test)
  target_link_libraries(ompl_sst_test PRIVATE rrtbench_ompl)
  target_compile_definitions(ompl_sst_test PRIVATE RRTBENCH_OMPL_EXE="$<TARGET_FILE:rrtbench-ompl>")
  add_dependencies(ompl_sst_test rrtbench-ompl)
endif()

# scripts/sensitivity.py: moved cells, the paper in our intervals, distances and ranks on a
# hand-made run directory whose answers are known, then sensitivity.csv, fit.csv, SENSITIVITY.md
# and the figure of a real tiny reproduce run with variants.
if(EXISTS /usr/bin/python3)
  add_test(NAME sensitivity_script
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/sensitivity_check.py
                   ${PROJECT_SOURCE_DIR}/scripts/sensitivity.py $<TARGET_FILE:rrtbench> ${PROJECT_SOURCE_DIR}
                   ${CMAKE_CURRENT_BINARY_DIR}/sensitivity_check_out)
else()
  add_test(NAME sensitivity_script COMMAND sh -c "echo 'skipped: no /usr/bin/python3'; exit 77")
endif()
set_tests_properties(sensitivity_script PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 120)

# OMPL benchmark logs read by OMPL's ompl_benchmark_statistics (ompl-demos), checked against table.csv;
# rrtbench-ompl compare's beside them when it is built.
set(OMPL_COMPARE_EXE "")
if(TARGET rrtbench-ompl)
  set(OMPL_COMPARE_EXE $<TARGET_FILE:rrtbench-ompl>)
endif()
if(EXISTS /usr/bin/python3)
  add_test(NAME ompl_export
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/ompl_export_check.py $<TARGET_FILE:rrtbench>
                   ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/ompl_export_out
                   ${OMPL_COMPARE_EXE})
else()
  add_test(NAME ompl_export COMMAND sh -c "echo 'skipped: no /usr/bin/python3'; exit 77")
endif()
# (about 8 s here; ten times that and more under ASan, which runs its three reproduces and a merge)
if(RRTBENCH_SANITIZE)
  set_tests_properties(ompl_export PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 900)
else()
  set_tests_properties(ompl_export PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 120)
endif()

# scripts/learning_curve.py on a real tiny samplers run, its numbers recomputed from runs.csv.
if(EXISTS /usr/bin/python3)
  add_test(NAME learning_curve_script
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/learning_curve_check.py
                   ${PROJECT_SOURCE_DIR}/scripts/learning_curve.py $<TARGET_FILE:rrtbench> ${PROJECT_SOURCE_DIR}
                   ${CMAKE_CURRENT_BINARY_DIR}/learning_curve_check_out)
else()
  add_test(NAME learning_curve_script COMMAND sh -c "echo 'skipped: no /usr/bin/python3'; exit 77")
endif()
if(RRTBENCH_SANITIZE)  # (its collections and EM fits take minutes under ASan)
  set_tests_properties(learning_curve_script PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 900)
else()
  set_tests_properties(learning_curve_script PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 120)
endif()

# docs/FIDELITY.md cites what committed plans regenerate: its calibration table is the one
# scenarios/experiments/calibration.json produces now (docs/calibration/table.csv, byte for byte),
# and every generated table of it equals what scripts/fidelity.py makes from the committed CSVs.
add_test(NAME calibration_plan
         COMMAND sh -c "rm -rf '${CMAKE_CURRENT_BINARY_DIR}/calibration' && \
'$<TARGET_FILE:rrtbench>' reproduce --plan '${PROJECT_SOURCE_DIR}/scenarios/experiments/calibration.json' \
--paper '${PROJECT_SOURCE_DIR}/results/paper' --out '${CMAKE_CURRENT_BINARY_DIR}/calibration' 2>/dev/null && \
cmp '${CMAKE_CURRENT_BINARY_DIR}/calibration/table.csv' '${PROJECT_SOURCE_DIR}/docs/calibration/table.csv' || \
{ echo 'the calibration plan no longer gives docs/calibration/table.csv: make calibration regenerates it (and FIDELITY.md)'; exit 1; }")
set_tests_properties(calibration_plan PROPERTIES TIMEOUT 300 LABELS regression)
if(EXISTS /usr/bin/python3)
  add_test(NAME fidelity_tables COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/scripts/fidelity.py check)
else()
  add_test(NAME fidelity_tables COMMAND sh -c "echo 'skipped: no /usr/bin/python3'; exit 77")
endif()
set_tests_properties(fidelity_tables PROPERTIES SKIP_RETURN_CODE 77)

# FIDELITY.md's Table 1 comes from results/collection.csv: `make distributions`' collections
# (the same as the paper's plan's) must still give it, line for line.
add_test(NAME collection_table
         COMMAND sh -c "d='${CMAKE_CURRENT_BINARY_DIR}/collection_table' && rm -rf \"$d\" && mkdir -p \"$d\" && \
for t in 1 2 3 4 5; do '$<TARGET_FILE:rrtbench>' collect --scenario '${PROJECT_SOURCE_DIR}'/scenarios/task$t.json \
--out \"$d\"/task$t.json >/dev/null || exit 1; done && \
/usr/bin/python3 '${PROJECT_SOURCE_DIR}/scripts/collection_table.py' '${PROJECT_SOURCE_DIR}/results/paper/table1.csv' \
\"$d\"/collection.csv \"$d\"/task1.json \"$d\"/task2.json \"$d\"/task3.json \"$d\"/task4.json \"$d\"/task5.json >/dev/null && \
tr -d '\\r' < \"$d\"/collection.csv > \"$d\"/lf.csv && cmp \"$d\"/lf.csv '${PROJECT_SOURCE_DIR}/results/collection.csv' || \
{ echo 'the collections no longer give results/collection.csv: make distributions regenerates it'; exit 1; }")
set_tests_properties(collection_table PROPERTIES TIMEOUT 300 LABELS regression)
