#!/usr/bin/python3
"""Draws the RRT trees of one query of a task, one panel per sampler (the paper's Figs. 1 and 8),
or with --growth one row per sampler after 100, 1,000 and all vertices (Fig. 11).

    plot_trees.py --rrtbench EXE --run-dir DIR --task N --out OUT.png [--query Q] [--growth]
                  [--planner NAME] [--jobs J]

DIR is a `rrtbench reproduce` output directory (runs.csv, run_config.json, distributions/).
Query Q defaults to the first query for which every sampler of the task has a successful trial
(else query 0). Only the runs of --planner (default rrt) on the base variant are drawn. For each
sampler the first successful trial of that query (else its first
trial) is replayed with `EXE plan --tree-out --edges-out` into a temporary directory, up to J
replays at once (default: the number of cores; the picture does not depend on J); the scenario
comes from `EXE describe`. Each tree edge is drawn as the motion the model integrates from the
parent to the vertex (the states inside it from --edges-out: a car's edges are arcs), vertices
are coloured by their distance from the start along the tree (x-y metres along the edges), the
solution path is bold. Needs matplotlib and numpy (Debian python3-matplotlib, python3-numpy).
OUT.png is written atomically.
"""

from atomic_write import save_png
import argparse
import concurrent.futures
import csv
import json
import os
import subprocess
import sys
import tempfile

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.collections import LineCollection  # noqa: E402
from matplotlib.lines import Line2D  # noqa: E402
from matplotlib.patches import Polygon, Rectangle  # noqa: E402

DPI = 150
WALL = "#4a4a4a"
OBSTACLE = "#8c8c8c"
START = "#1a9641"
GOAL = "#d7191c"
EDGE = "#9a9a9a"
PATH = "#e6550d"
CMAP = "viridis"
GROWTH_STEPS = (100, 1000, None)  # None: all vertices


def fail(msg):
    sys.stderr.write(f"plot_trees.py: {msg}\n")
    sys.exit(2)


def run(cmd):
    proc = subprocess.run(cmd, capture_output=True, text=True)
    if proc.returncode != 0:
        sys.stderr.write(proc.stderr)
        fail(f"{' '.join(cmd[:2])} exited {proc.returncode}")
    return proc.stdout


def read_runs(run_dir, task, planner):
    path = os.path.join(run_dir, "runs.csv")
    if not os.path.isfile(path):
        fail(f"{path}: no such file (is --run-dir a `rrtbench reproduce` output directory?)")
    with open(path, newline="") as f:
        rows = [r for r in csv.DictReader(f)
                if r.get("task") == f"task{task}" and r.get("planner") == planner and r.get("variant") == "base"]
    if not rows:
        fail(f"{path}: no runs of task{task} with planner {planner}")
    return rows


def learned_samplers(exe):
    """The samplers that need a distribution, as rrtbench's registry declares them, each with the
    names of its parameters (the plan's draw method goes to those that declare "draw", as in
    reproduce)."""
    listing = json.loads(run([exe, "list"]))
    return {s["name"]: {p["name"] for p in s["params"]} for s in listing["samplers"] if s["needs_distribution"]}


def pick_query(rows, samplers, query):
    queries = sorted({int(r["query"]) for r in rows})
    if query is not None:
        if query not in queries:
            fail(f"query {query} not in runs.csv for this task (queries: {queries[0]}..{queries[-1]})")
        return query
    for q in queries:
        if all(any(r["sampler"] == s and int(r["query"]) == q and r["success"] == "1" for r in rows)
               for s in samplers):
            return q
    return 0 if 0 in queries else queries[0]


def pick_trial(rows, sampler, q):
    mine = sorted((r for r in rows if r["sampler"] == sampler and int(r["query"]) == q),
                  key=lambda r: int(r["trial"]))
    if not mine:
        fail(f"no trial of sampler {sampler}, query {q}")
    return next((r for r in mine if r["success"] == "1"), mine[0])


def replay(exe, scenario, row, names, run_dir, task, draw, learned, tmp):
    start = ",".join(row["start_" + n] for n in names)
    out = os.path.join(tmp, f"{row['sampler']}.csv")
    edges_out = os.path.join(tmp, f"{row['sampler']}.edges.csv")
    cmd = [exe, "plan", "--scenario", scenario, "--planner", row["planner"], "--sampler", row["sampler"],
           "--seed", row["seed"], "--start", start, "--tree-out", out, "--edges-out", edges_out]
    if row["sampler"] in learned:
        if draw and "draw" in learned[row["sampler"]]:
            cmd += ["--draw", draw]
        dist = os.path.join(run_dir, "distributions", f"task{task}.json")
        if not os.path.isfile(dist):
            fail(f"{dist}: no such file (sampler {row['sampler']} needs it)")
        cmd += ["--distribution", dist]
    summary = json.loads(run(cmd))
    with open(out, newline="") as f:
        reader = csv.DictReader(f)
        tr = list(reader)
    xn, yn = names[0], names[1]
    with open(edges_out, newline="") as f:
        inside = {}
        for r in csv.DictReader(f):
            inside.setdefault(int(r["vertex"]), []).append((int(r["k"]), float(r[xn]), float(r[yn])))
    tree = {
        "parent": np.array([int(r["parent"]) for r in tr]),
        "on_path": np.array([r["on_path"] == "1" for r in tr]),
        "live": np.array([r["removed"] == "0" for r in tr]),
        "xy": np.array([[float(r[xn]), float(r[yn])] for r in tr]),
        "theta": np.array([float(r[names[2]]) for r in tr]),
        "success": bool(summary.get("success")),
    }
    live = sum(r["removed"] == "0" for r in tr)
    if str(live) != row["tree_vertices"]:
        sys.stderr.write(f"plot_trees.py: warning: {row['sampler']} replay has {live} vertices, "
                         f"runs.csv says {row['tree_vertices']}\n")
    # Each edge as a polyline: the parent, the states inside the edge in order, the vertex (the
    # root's "edge" is the root repeated). Every edge has the same number of points.
    counts = {len(v) for v in inside.values()}
    if len(tr) > 1 and (len(inside) != len(tr) - 1 or len(counts) != 1):
        fail(f"{edges_out}: not one edge of equal length per vertex but the root")
    n_inside = counts.pop() if counts else 0
    lines = np.repeat(tree["xy"][:, None, :], n_inside + 2, axis=1)
    for v, pts in inside.items():
        pts.sort()
        lines[v, 0] = tree["xy"][tree["parent"][v]]
        lines[v, 1:-1] = [(x, y) for _, x, y in pts]
    tree["edges"] = lines
    # Distance from the start along the tree; parents come before children (insertion order).
    steps = np.linalg.norm(np.diff(lines, axis=1), axis=2).sum(axis=1)
    dist = np.zeros(len(tr))
    for i in range(1, len(tr)):
        dist[i] = dist[tree["parent"][i]] + steps[i]
    tree["dist"] = dist
    return tree


def world_extent(d):
    (x0, y0), (x1, y1) = d["world"]["bounds_m"]["min"], d["world"]["bounds_m"]["max"]
    wall = min(0.025 * max(x1 - x0, y1 - y0), 0.04 * min(x1 - x0, y1 - y0))  # thin on a tall world
    return x0, y0, x1, y1, wall


def plot_limits(d):
    """The world with its walls, widened so a goal tolerance reaching past the walls stays visible."""
    x0, y0, x1, y1, wall = world_extent(d)
    names = d["state_space"]["names"]
    g, tol = d["goal"], d["planner"]["goal_tolerance"]
    gx, gy, tx, ty = g[names[0]], g[names[1]], tol[names[0]], tol[names[1]]
    m = 0.5 * wall
    return (min(x0 - wall, gx - tx) - m, max(x1 + wall, gx + tx) + m,
            min(y0 - wall, gy - ty) - m, max(y1 + wall, gy + ty) + m)


def draw_scenario(ax, d, start_footprint):
    x0, y0, x1, y1, wall = world_extent(d)
    w, h = x1 - x0, y1 - y0
    for rx, ry, rw, rh in ((x0 - wall, y0 - wall, w + 2 * wall, wall), (x0 - wall, y1, w + 2 * wall, wall),
                           (x0 - wall, y0, wall, h), (x1, y0, wall, h)):
        ax.add_patch(Rectangle((rx, ry), rw, rh, facecolor=WALL, edgecolor="none", zorder=1))
    for ob in d["world"]["obstacles"]:
        ax.add_patch(Polygon(ob["polygon_m"], closed=True, facecolor=OBSTACLE, edgecolor=WALL, lw=0.6, zorder=1))
    names = d["state_space"]["names"]
    g = d["goal"]
    tol = d["planner"]["goal_tolerance"]
    tx, ty = tol[names[0]], tol[names[1]]
    gx, gy = g[names[0]], g[names[1]]
    ax.add_patch(Polygon(d["goal_footprint_m"], closed=True, facecolor="none", edgecolor=GOAL, lw=1.0,
                         ls="--", zorder=5))
    ax.add_patch(Rectangle((gx - tx, gy - ty), 2 * tx, 2 * ty, facecolor=(0.84, 0.1, 0.11, 0.12),
                           edgecolor=GOAL, lw=0.8, zorder=5))
    if start_footprint is not None:
        ax.add_patch(Polygon(start_footprint, closed=True, facecolor="none", edgecolor=START, lw=1.0,
                             ls="--", zorder=5))
    ax.plot([gx], [gy], marker="*", color=GOAL, ms=11, mec="white", mew=0.8, zorder=7, ls="none")
    lo_x, hi_x, lo_y, hi_y = plot_limits(d)
    ax.set_xlim(lo_x, hi_x)
    ax.set_ylim(lo_y, hi_y)
    ax.set_aspect("equal")
    ax.tick_params(labelsize=7)


def draw_tree(ax, tree, n, norm, with_path, scale):
    # Dots shrink as the tree fills the panel: a 100-vertex tree stays visible, 8,000 stay a tree.
    vsize = float(np.clip(1500.0 / max(n, 1), 1.5, 10.0)) * min(1.0, scale / 2.5)
    xy, parent = tree["xy"][:n], tree["parent"][:n]
    # A pruning planner's removed vertices are no longer in the tree (the path may still use them).
    shown = tree["live"][:n] | tree["on_path"][:n]
    kids = np.nonzero((parent >= 0) & shown)[0]
    ax.add_collection(LineCollection(tree["edges"][kids], colors=EDGE, linewidths=0.35, zorder=2))
    sc = ax.scatter(xy[shown, 0], xy[shown, 1], c=tree["dist"][:n][shown], cmap=CMAP, norm=norm, s=vsize,
                    linewidths=0, zorder=3)
    if with_path and tree["on_path"][:n].any():
        onp = np.nonzero(tree["on_path"][:n] & (parent >= 0))[0]
        psegs = tree["edges"][onp]
        ax.add_collection(LineCollection(psegs, colors="white", linewidths=4.0, zorder=4))
        ax.add_collection(LineCollection(psegs, colors=PATH, linewidths=2.2, zorder=4.1))
    x, y, th = tree["xy"][0, 0], tree["xy"][0, 1], tree["theta"][0]
    ax.plot([x], [y], "o", color=START, ms=7, mec="white", mew=1.0, zorder=7)
    return sc


def start_footprint(d, row, names):
    for s in d.get("random_queries", {}).get("starts", []):
        if all(abs(s["state"][n] - float(row["start_" + n])) < 1e-9 for n in names[:3]):
            return s.get("footprint_m")
    return None


def save(fig, out):
    out_dir = os.path.dirname(os.path.abspath(out))
    if not os.path.isdir(out_dir):
        fail(f"{out_dir}: no such directory")
    save_png(fig, out, DPI)


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--rrtbench", required=True, help="the rrtbench executable")
    p.add_argument("--run-dir", required=True, help="a `rrtbench reproduce` output directory")
    p.add_argument("--task", required=True, type=int, help="task number (1-5)")
    p.add_argument("--out", required=True, help="PNG to write")
    p.add_argument("--query", type=int, help="query index (default: first query every sampler solved)")
    p.add_argument("--growth", action="store_true", help="rows per sampler after 100, 1,000, all vertices")
    p.add_argument("--planner", default="rrt", help="the planner whose runs are drawn (default rrt)")
    p.add_argument("--jobs", type=int, default=os.cpu_count() or 1,
                   help="replays run at once (default: the number of cores)")
    a = p.parse_args()
    if a.jobs < 1:
        fail(f"--jobs {a.jobs}: must be at least 1")
    if not (os.path.isfile(a.rrtbench) and os.access(a.rrtbench, os.X_OK)):
        fail(f"{a.rrtbench}: not an executable")

    rows = read_runs(a.run_dir, a.task, a.planner)
    learned = learned_samplers(a.rrtbench)
    cfg_path = os.path.join(a.run_dir, "run_config.json")
    cfg = {}
    if os.path.isfile(cfg_path):
        with open(cfg_path) as f:
            cfg = json.load(f)
    task_cfg = next((t for t in cfg.get("tasks", []) if t.get("task") == a.task), {})
    samplers = task_cfg.get("samplers") or list(dict.fromkeys(r["sampler"] for r in rows))
    scenario = task_cfg.get("scenario", f"scenarios/task{a.task}.json")
    if not os.path.isabs(scenario) and not os.path.isfile(scenario):
        # run_config paths are relative to the repository root (this script's parent directory).
        scenario = os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))), scenario)
    if not os.path.isfile(scenario):
        fail(f"{scenario}: scenario not found")
    d = json.loads(run([a.rrtbench, "describe", "--scenario", scenario]))
    names = d["state_space"]["names"]
    q = pick_query(rows, samplers, a.query)

    picked = [(s, pick_trial(rows, s, q)) for s in samplers]
    with tempfile.TemporaryDirectory(prefix="plot_trees.") as tmp, \
            concurrent.futures.ThreadPoolExecutor(max_workers=a.jobs) as pool:
        # Each replay is its own process writing its own CSV; the trees stay in sampler order.
        replays = [pool.submit(replay, a.rrtbench, scenario, row, names, a.run_dir, a.task, cfg.get("draw"),
                               learned, tmp) for _, row in picked]
        trees = [(s, row, r.result()) for (s, row), r in zip(picked, replays)]

    lo_x, hi_x, lo_y, hi_y = plot_limits(d)
    ext_w, ext_h = hi_x - lo_x, hi_y - lo_y
    cols = len(GROWTH_STEPS) if a.growth else len(trees)
    rows_n = len(trees) if a.growth else 1
    # Panel size in inches: at most 4.6 wide and 4.6 high (9 high for a tall world such as task 5).
    scale = min(4.6 / ext_w, (9.0 if ext_h > 2 * ext_w else 4.6) / ext_h)
    pw, ph = ext_w * scale, ext_h * scale
    title_h, head_h, cbar_w = 0.45, 0.55, 0.9
    fig_w = cols * (pw + 0.45) + cbar_w + 0.3
    fig_h = rows_n * (ph + title_h) + head_h + 0.3
    fig = plt.figure(figsize=(fig_w, fig_h), dpi=DPI)
    dmax = max(t["dist"].max() for _, _, t in trees) or 1.0
    norm = matplotlib.colors.Normalize(0.0, dmax)
    sc = None
    for r_i in range(rows_n):
        for c_i in range(cols):
            s, row, tree = trees[r_i] if a.growth else trees[c_i]
            total = len(tree["xy"])
            live = int(tree["live"].sum())
            step = GROWTH_STEPS[c_i] if a.growth else None
            n = total if step is None else min(step, total)
            left = (0.4 + c_i * (pw + 0.45)) / fig_w
            bottom = (fig_h - head_h - (r_i + 1) * (ph + title_h)) / fig_h
            ax = fig.add_axes([left, bottom, pw / fig_w, ph / fig_h])
            draw_scenario(ax, d, start_footprint(d, row, names))
            sc = draw_tree(ax, tree, n, norm, n == total, scale)
            status = "success" if tree["success"] else "no success"
            if a.growth:
                label = f"{s}: after {n:,} vertices" if step is not None else f"{s}: all {n:,} vertices, {status}"
            else:
                label = f"{s}\n{live:,} vertices, {status} (trial {row['trial']})"
            ax.set_title(label, fontsize=9)
    cax = fig.add_axes([(fig_w - cbar_w + 0.05) / fig_w, 0.2, 0.12 / fig_w, 0.6])
    cb = fig.colorbar(sc, cax=cax)
    cb.set_label("distance from start along the tree (m)", fontsize=8)
    cb.ax.tick_params(labelsize=7)
    kind = "tree growth" if a.growth else "trees"
    who = "" if a.planner == "rrt" else f" ({a.planner})"
    fig.text(0.5, 1 - 0.12 / fig_h, f"Task {a.task}, query {q}{who}: {kind} of each sampler's first successful trial",
             ha="center", va="top", fontsize=11)
    handles = [Line2D([], [], color=EDGE, lw=0.8, label="tree edge"),
               Line2D([], [], color=PATH, lw=2.2, label="solution path"),
               Line2D([], [], marker="o", color=START, ls="none", mec="white", label="start"),
               Line2D([], [], marker="*", color=GOAL, ls="none", ms=10, mec="white", label="goal"),
               Rectangle((0, 0), 1, 1, facecolor=(0.84, 0.1, 0.11, 0.12), edgecolor=GOAL, lw=0.8,
                         label="goal tolerance (x, y)"),
               Line2D([], [], color=WALL, ls="--", lw=1.0, label="start / goal footprint")]
    fig.legend(handles=handles, loc="upper center", bbox_to_anchor=(0.5, 1 - 0.32 / fig_h),
               ncol=6 if fig_w > 9 else 3,
               fontsize=8, frameon=False)
    save(fig, a.out)
    plt.close(fig)
    print(f"wrote {a.out}: task {a.task}, query {q}, samplers {', '.join(samplers)}")


if __name__ == "__main__":
    main()
