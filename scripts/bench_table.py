#!/usr/bin/python3
"""Runs rrtbench's iteration and whole-run benchmarks (and, where OMPL is built, the same work
under OMPL's control::RRT) and prints them as one Markdown report: `make bench`.

    bench_table.py BUILD_DIR [--repetitions R] [--min-time S] [--out-dir DIR]

Every figure is the median CPU time over R repetitions of Google Benchmark's own loop
(--benchmark_min_time S each), the repetitions of all benchmarks run in a shuffled order;
ratios compare figures measured in one process run. The raw
Google Benchmark JSON goes to DIR (default BUILD_DIR/bench). Benchmarks are described in
tests/bench/iteration_bench.cpp and tests/bench/ompl_bench.cpp.
"""

import argparse
import json
import os
import platform
import re
import subprocess
import sys


def fail(msg):
    sys.stderr.write(f"bench_table.py: {msg}\n")
    sys.exit(2)


def run(exe, bench_filter, out, repetitions, min_time):
    # Random interleaving runs the repetitions of all benchmarks in a shuffled order, so a drift
    # in the machine's speed spreads over every benchmark instead of landing on a few.
    cmd = [exe, f"--benchmark_filter={bench_filter}", f"--benchmark_repetitions={repetitions}",
           f"--benchmark_min_time={min_time}", "--benchmark_report_aggregates_only=true",
           "--benchmark_enable_random_interleaving=true",
           f"--benchmark_out={out}", "--benchmark_out_format=json"]
    proc = subprocess.run(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    if proc.returncode != 0:
        sys.stderr.write(proc.stderr)
        fail(f"{os.path.basename(exe)} exited {proc.returncode}")
    with open(out) as f:
        data = json.load(f)
    medians = {}
    for b in data["benchmarks"]:
        if b.get("error_occurred"):
            fail(f"{b['name']}: {b.get('error_message', 'error')}")
        if b.get("aggregate_name", "median" if repetitions == 1 else None) != "median":
            continue
        medians[b["run_name"]] = b
    return data["context"], medians


def ns(b):
    scale = {"ns": 1.0, "us": 1e3, "ms": 1e6, "s": 1e9}[b["time_unit"]]
    return b["cpu_time"] * scale


def args_of(name):
    return {k: int(v) for k, v in re.findall(r"(\w+):(\d+)", name)}


def machine(context):
    cpu = ""
    try:
        with open("/proc/cpuinfo") as f:
            for line in f:
                if line.startswith("model name"):
                    cpu = line.split(":", 1)[1].strip()
                    break
    except OSError:
        pass
    return (f"{cpu or platform.processor()}, {context.get('num_cpus')} CPUs at "
            f"{context.get('mhz_per_cpu')} MHz, {platform.system()} {platform.release()}")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("build")
    ap.add_argument("--repetitions", type=int, default=3)
    ap.add_argument("--min-time", type=float, default=0.2)
    ap.add_argument("--out-dir")
    a = ap.parse_args()
    if a.repetitions < 1 or a.min_time <= 0:
        fail("--repetitions must be >= 1 and --min-time > 0")
    out_dir = a.out_dir or os.path.join(a.build, "bench")
    os.makedirs(out_dir, exist_ok=True)
    exe = os.path.join(a.build, "tests", "bench", "rrtbench_bench")
    if not os.access(exe, os.X_OK):
        fail(f"{exe} was not built (configure with -DRRTBENCH_BUILD_BENCH=ON)")
    context, m = run(exe, "BM_Iter|BM_WholeRun", os.path.join(out_dir, "iteration.json"),
                     a.repetitions, a.min_time)

    print(f"Machine: {machine(context)}; {a.repetitions} repetitions, median CPU time.\n")
    print("Per iteration, on the first N vertices of a tree the planner grew (U-PDF), in ns:\n")
    print("| task | vertices | iteration | nearest | propagation | collision | rest | checks/iter "
          "| nearest by linear scan | k-d tree speed-up |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    rows = sorted((args_of(n)["task"], args_of(n)["vertices"], n) for n in m if n.startswith("BM_Iteration/"))
    for task, n, name in rows:
        suffix = name[len("BM_Iteration"):]
        it, near = ns(m[name]), ns(m["BM_IterNearest" + suffix])
        prop, coll = ns(m["BM_IterPropagate" + suffix]), ns(m["BM_IterCollision" + suffix])
        linear = ns(m["BM_IterNearestLinear" + suffix])
        print(f"| {task} | {n:,} | {it:,.0f} | {near:,.0f} | {prop:,.0f} | {coll:,.0f} | "
              f"{it - near - prop - coll:,.0f} | {m[name]['checks/iter']:.1f} | {linear:,.0f} | "
              f"{linear / near:,.1f}x |")

    ompl_exe = os.path.join(a.build, "tests", "bench", "rrtbench_ompl_bench")
    ompl = {}
    if os.access(ompl_exe, os.X_OK):
        _, ompl = run(ompl_exe, "BM_FullRun|BM_Nearest", os.path.join(out_dir, "ompl.json"),
                      a.repetitions, a.min_time)
    print("\nWhole runs (Rrt::plan over the 10,000-iteration budget, no run succeeds):\n")
    if ompl:
        print("| task | vertices | rrtbench iterations/s | rrtbench iterations/s beside OMPL "
              "| OMPL control::RRT iterations/s | rrtbench / OMPL |")
        print("|---|---|---|---|---|---|")
    else:
        print("| task | vertices | rrtbench iterations/s |")
        print("|---|---|---|")
    for name in sorted((n for n in m if n.startswith("BM_WholeRun/")), key=lambda n: args_of(n)["task"]):
        task = args_of(name)["task"]
        line = f"| {task} | {m[name]['vertices']:,.0f} | {m[name]['iter/s']:,.0f} |"
        if ompl:
            ours = ompl[f"BM_FullRun<RrtbenchPlanner>/{task}"]["iter/s"]
            theirs = ompl[f"BM_FullRun<OmplPlannerSameDraws>/{task}"]["iter/s"]
            line += f" {ours:,.0f} | {theirs:,.0f} | {ours / theirs:.1f}x |"
        print(line)
    if ompl:
        print("\nNearest vertex alone on task 1's grown trees, U-PDF queries, in ns "
              "(OMPL's GNAT with the same metric):\n")
        print("| vertices | rrtbench k-d tree | OMPL GNAT | GNAT / k-d tree |")
        print("|---|---|---|---|")
        for name in sorted((n for n in ompl if n.startswith("BM_Nearest_KdTree/")),
                           key=lambda n: args_of(n)["vertices"]):
            n = args_of(name)["vertices"]
            kd, gnat = ns(ompl[name]), ns(ompl[f"BM_Nearest_OmplGnat/vertices:{n}"])
            print(f"| {n:,} | {kd:,.0f} | {gnat:,.0f} | {gnat / kd:.1f}x |")
    else:
        print("\n(OMPL is not built: `make bench WITH_OMPL=1` adds the OMPL columns.)")
    print(f"\nGoogle Benchmark's JSON: {out_dir}/")


if __name__ == "__main__":
    main()
