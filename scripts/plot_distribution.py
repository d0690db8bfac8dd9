#!/usr/bin/python3
"""Draws a collected sampling distribution (the paper's Figures 6, 7 and 10): the set S in the
workspace, the per-dimension histograms of its normalised samples against the uniform density
and against the smooth densities the learners fitted to the same S (each learner with a curve in
`rrtbench list`, its marginals from `rrtbench marginals`, as its sampler draws them), and
optionally the joint (C*-PDF) histogram.

    plot_distribution.py [--rrtbench EXE --scenario SCENARIO.json] [--joint] DIST.json OUT.png

DIST.json is an "rrtbench-distribution/2" file (`rrtbench collect`; format in
core/distribution.h). With --rrtbench and --scenario the workspace panel shows the world's walls
and obstacles and the goal, from `EXE describe --scenario SCENARIO.json`; the scenario must be
the one the distribution was collected for (same name and content hash), and the histograms get
the learners' curves. Without them the panel spans the x-y state bounds and there are no curves. --joint adds the joint histogram over the first three coordinates
(x, y, theta) as a 3-D scatter of its non-empty cells, marker area proportional to the count
(Fig. 10; for a state with more than three coordinates the cells are summed over the others).

Needs matplotlib and numpy (Debian: python3-matplotlib, python3-numpy; `make distributions`
runs it with /usr/bin/python3). OUT.png is written atomically. Exit status 2 for an unreadable
or malformed distribution file or a scenario that does not match it.
"""

from atomic_write import save_png
import argparse
import json
import math
import os
import subprocess
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib import patheffects  # noqa: E402
from matplotlib.lines import Line2D  # noqa: E402
from matplotlib.patches import Patch, Polygon, Rectangle  # noqa: E402
from mpl_toolkits.mplot3d.art3d import Poly3DCollection  # noqa: E402

FORMAT = "rrtbench-distribution/2"
FORMAT_V1 = "rrtbench-distribution/1"  # before the fitted densities
DPI = 150

WALL = "#4a4a4a"
OBSTACLE = "#8c8c8c"
START = "#1a9641"
GOAL = "#d7191c"
BAR = "#3a3a3a"
UNIFORM = "#d7191c"
HEADING_CMAP = "hsv"  # cyclic: -180 and +180 degrees get the same colour
COUNT_CMAP = "viridis"

FONT = 9
SMALL = 7.5
HALO = [patheffects.withStroke(linewidth=2.6, foreground="white")]


class InputError(Exception):
    pass


# ---------------------------------------------------------------------------------------------
# Reading

def load_distribution(path):
    try:
        with open(path, encoding="utf-8") as f:
            d = json.load(f)
    except OSError as e:
        raise InputError(f"{path}: cannot read: {e.strerror}")
    except json.JSONDecodeError as e:
        raise InputError(f"{path}: not JSON: {e}")
    if not isinstance(d, dict):
        raise InputError(f"{path}: expected a distribution object")
    if d.get("format") not in (FORMAT, FORMAT_V1):
        raise InputError(f"{path}: /format: expected \"{FORMAT}\", found {json.dumps(d.get('format'))}")
    for key in ("scenario", "scenario_hash", "state_names", "lower", "upper", "bins", "joint_bins", "m",
                "collection", "samples", "normalised", "histograms", "joint"):
        if key not in d:
            raise InputError(f"{path}: missing key \"{key}\"")
    names = d["state_names"]
    dim, m, bins = len(names), d["m"], d["bins"]
    if dim < 2 or len(d["lower"]) != dim or len(d["upper"]) != dim:
        raise InputError(f"{path}: state_names, lower and upper must have the same length >= 2")
    samples = np.asarray(d["samples"], dtype=float)
    normalised = np.asarray(d["normalised"], dtype=float)
    if m < 1 or samples.shape != (m, dim) or normalised.shape != (m, dim):
        raise InputError(f"{path}: /samples and /normalised must be {m} x {dim} (m x dim), found "
                         f"{samples.shape} and {normalised.shape}")
    hist = np.asarray(d["histograms"], dtype=float)
    if hist.shape != (dim, bins) or np.any(hist.sum(axis=1) != m):
        raise InputError(f"{path}: /histograms must be {dim} histograms of {bins} counts, each summing to m = {m}")
    joint = np.asarray(d["joint"], dtype=np.int64).reshape(-1, 2)
    if joint[:, 1].sum() != m:
        raise InputError(f"{path}: /joint counts sum to {joint[:, 1].sum()}, not m = {m}")
    if not isinstance(d["collection"], dict):
        raise InputError(f"{path}: /collection must be an object")
    d["samples"], d["normalised"], d["histograms"], d["joint"] = samples, normalised, hist, joint
    return d


def describe(exe, scenario):
    proc = subprocess.run([exe, "describe", "--scenario", scenario], capture_output=True, text=True)
    if proc.returncode != 0:
        sys.stderr.write(proc.stderr)
        sys.exit(proc.returncode if proc.returncode > 0 else 1)
    return json.loads(proc.stdout)


def run_json(exe, *args):
    proc = subprocess.run([exe, *args], capture_output=True, text=True)
    if proc.returncode != 0:
        raise InputError(f"{exe} {' '.join(args)}: exit {proc.returncode}: {proc.stderr.strip()}")
    return json.loads(proc.stdout)


def learner_curves(exe, scenario, dist_path):
    """The learners' marginal densities of the distribution, in drawing order: [(label, matplotlib
    style, grid, [density per coordinate])], the style from `rrtbench list`."""
    styles = {l["name"]: l["curve"] for l in run_json(exe, "list")["learners"] if l["curve"]}
    out = []
    got = run_json(exe, "marginals", "--scenario", scenario, dist_path)
    grid = np.asarray(got["grid"], dtype=float)
    for c in got["curves"]:
        st = styles[c["learner"]]
        style = {"color": st["color"], "lw": st["linewidth"], "ls": (0, tuple(st["dashes"])) if st["dashes"] else "-"}
        out.append((c["label"], style, grid, [np.asarray(m, dtype=float) for m in c["marginals"]]))
    return out


# ---------------------------------------------------------------------------------------------
# Labels

UNITS = {"m": "m", "rad": "rad", "mps": "m/s", "radps": "rad/s"}
SYMBOLS = {"x": "x", "y": "y", "theta": r"\theta", "vx": "v_x", "vy": "v_y", "r": "r", "phi": r"\phi"}
WORDS = {"x": "position x", "y": "position y", "theta": "heading θ", "vx": "longitudinal speed $v_x$",
         "vy": "lateral speed $v_y$", "r": "yaw rate r"}


def split_name(name):
    base, _, unit = name.rpartition("_")
    return (base, unit) if base else (name, "")


def symbol(name):
    base, _ = split_name(name)
    return "$" + SYMBOLS.get(base, base.replace("_", r"\_")) + "$"


def is_angle(name):
    return split_name(name)[1] == "rad"


def display_unit(name):
    """Unit the state value is shown in: angles in degrees."""
    return "°" if is_angle(name) else UNITS.get(split_name(name)[1], split_name(name)[1])


def to_display(name, v):
    return np.degrees(v) if is_angle(name) else v


def fmt(v):
    return f"{v:.4g}"


# ---------------------------------------------------------------------------------------------
# Panels

def draw_arrow(ax, x, y, th, length, color, z, size=1.0):
    halo = [patheffects.withStroke(linewidth=4.5 * size, foreground="white")]  # stands out on a dense S
    ax.annotate("", xy=(x + length * math.cos(th), y + length * math.sin(th)), xytext=(x, y),
                arrowprops=dict(arrowstyle=f"-|>,head_length={0.5 * size},head_width={0.25 * size}",
                                color=color, lw=2.0 * size,
                                shrinkA=0, shrinkB=0, path_effects=halo), zorder=z)
    ax.plot([x], [y], "o", color=color, ms=6.5 * size, mec="white", mew=1.2 * size, zorder=z + 0.1)


def construction_starts(d):
    """The distinct starts of the construction queries, from the collection's run list."""
    seen, out = set(), []
    for r in d["collection"].get("run_list", []):
        s = r.get("start")
        if isinstance(s, dict):
            key = tuple(sorted(s.items()))
            if key not in seen:
                seen.add(key)
                out.append(s)
    return out


def draw_workspace(ax, cax, d, world, goal, arrow, marker_arrow):
    names = d["state_names"]
    (x0, y0), (x1, y1) = world["min"], world["max"]
    w, h = x1 - x0, y1 - y0
    wall = 0.02 * max(w, h)
    for rx, ry, rw, rh in ((x0 - wall, y0 - wall, w + 2 * wall, wall), (x0 - wall, y1, w + 2 * wall, wall),
                           (x0 - wall, y0, wall, h), (x1, y0, wall, h)):
        ax.add_patch(Rectangle((rx, ry), rw, rh, facecolor=WALL, edgecolor="none", zorder=1))
    for o in world.get("obstacles", []):
        ax.add_patch(Polygon(np.asarray(o["polygon_m"], dtype=float), closed=True, facecolor=OBSTACLE,
                             edgecolor="#303030", lw=0.9, hatch="///", alpha=0.9, zorder=2))
    ax.set_xlim(x0 - wall, x1 + wall)
    ax.set_ylim(y0 - wall, y1 + wall)
    ax.set_aspect("equal")
    ax.grid(True, color="#e6e6e6", lw=0.6)
    ax.set_axisbelow(True)
    ax.set_xlabel("x (m)", fontsize=FONT)
    ax.set_ylabel("y (m)", fontsize=FONT)
    ax.tick_params(labelsize=SMALL)

    s = d["samples"]
    xs, ys = s[:, 0], s[:, 1]
    heading = len(names) > 2 and is_angle(names[2])
    if heading:
        th = s[:, 2]
        lo, hi = np.degrees(d["lower"][2]), np.degrees(d["upper"][2])
        norm = matplotlib.colors.Normalize(lo, hi)
        q = ax.quiver(xs, ys, np.cos(th), np.sin(th), np.degrees(th), cmap=HEADING_CMAP, norm=norm,
                      angles="xy", scale_units="xy", scale=1.0 / arrow, pivot="tail", units="inches",
                      width=0.011, headwidth=3.4, headlength=3.6, headaxislength=3.2, alpha=0.85, zorder=4)
        ax.plot(xs, ys, ".", color="black", ms=1.6, zorder=4.1)
        cb = ax.figure.colorbar(q, cax=cax)
        cb.set_label("heading θ of the sample (°)", fontsize=FONT)
        span = hi - lo
        cb.set_ticks([t for t in (-180, -90, 0, 90, 180) if lo - 1e-9 <= t <= hi + 1e-9] if span > 180
                     else np.linspace(lo, hi, 5))
        cb.ax.tick_params(labelsize=SMALL)
    else:
        ax.plot(xs, ys, ".", color="black", ms=2.5, zorder=4)
        cax.set_visible(False)

    starts = construction_starts(d)
    if heading:
        for st in starts:
            draw_arrow(ax, st[names[0]], st[names[1]], st[names[2]], marker_arrow * (0.8 if len(starts) > 1 else 1.0),
                       START, 7, 0.6 if len(starts) > 1 else 1.0)  # several: smaller
        if goal is not None:
            draw_arrow(ax, goal[names[0]], goal[names[1]], goal[names[2]], marker_arrow, GOAL, 7)
    else:
        for st in starts:
            ax.plot([st[names[0]]], [st[names[1]]], "o", color=START, ms=6, mec="white", zorder=7)
        if goal is not None:
            ax.plot([goal[names[0]]], [goal[names[1]]], "o", color=GOAL, ms=6, mec="white", zorder=7)
    return len(starts), heading


def uniform_tv(m, bins, draws=4000):
    """Mean and 95th percentile of the total variation from uniform of m samples drawn from the
    uniform density itself: what sampling noise alone gives (fixed seed, so the picture is
    reproducible)."""
    counts = np.random.default_rng(0).multinomial(m, [1.0 / bins] * bins, size=draws)
    tv = 0.5 * np.abs(counts / m - 1.0 / bins).sum(axis=1)
    return tv.mean(), np.quantile(tv, 0.95)


def draw_histogram(ax, d, i, first_column, last_row, noise):
    name = d["state_names"][i]
    counts = d["histograms"][i]
    m, bins = d["m"], d["bins"]
    p = counts / m
    edges = np.linspace(0.0, 1.0, bins + 1)
    ax.bar(edges[:-1], p, width=1.0 / bins, align="edge", color=BAR, edgecolor="white", lw=0.6, zorder=2)
    ax.axhline(1.0 / bins, color=UNIFORM, ls="--", lw=1.3, zorder=3)
    # The fitted densities on the histogram's scale: density / bins is the expected fraction per bin.
    curves = []
    for _label, style, grid, marginals in d["curves"]:
        curves.append(marginals[i] / bins)
        ax.plot(grid, curves[-1], zorder=4, **style)
    top = max([p.max(), 1.0 / bins] + [c.max() for c in curves]) * 1.22
    ax.set_ylim(0, top)
    ax.set_xlim(0, 1)
    if bins <= 20:
        for b in range(bins):
            ax.text(edges[b] + 0.5 / bins, p[b] + 0.012 * top, f"{int(counts[b])}", ha="center", va="bottom",
                    fontsize=5.5 if bins > 10 else 6.5, color="#333333", zorder=4, path_effects=HALO)
    ax.set_xticks(np.linspace(0, 1, 6))
    ax.set_xticks(edges, minor=True)
    ax.tick_params(labelsize=SMALL)
    ax.grid(True, axis="y", color="#e6e6e6", lw=0.6)
    ax.set_axisbelow(True)
    sym = symbol(name)
    ax.set_xlabel(f"normalised {sym}  (eq. 10)" if last_row else f"normalised {sym}", fontsize=SMALL + 0.5,
                  labelpad=1.5)
    if first_column:
        ax.set_ylabel("fraction of S per bin", fontsize=SMALL + 0.5)

    # The state values on the top axis, in display units (angles in degrees).
    lo, hi = d["lower"][i], d["upper"][i]
    dlo, dhi = to_display(name, lo), to_display(name, hi)
    sec = ax.secondary_xaxis("top", functions=(lambda r: dlo + r * (dhi - dlo),
                                               lambda v: (v - dlo) / (dhi - dlo)))
    if is_angle(name) and dhi - dlo > 180:
        sec.set_xticks([t for t in (-180, -90, 0, 90, 180) if dlo - 1e-9 <= t <= dhi + 1e-9])
    else:
        sec.xaxis.set_major_locator(matplotlib.ticker.MaxNLocator(6, steps=[1, 2, 2.5, 5, 10]))
    sec.tick_params(labelsize=SMALL, pad=1.5)
    tv = 0.5 * np.abs(p - 1.0 / bins).sum()
    word = WORDS.get(split_name(name)[0], sym)
    ax.set_title(f"{word} ({display_unit(name)})\ntotal variation from uniform {tv:.2f} "
                 f"({'above' if tv > noise[1] else 'within'} noise)",
                 fontsize=SMALL + 0.5, pad=14)
    return tv


def draw_joint(ax, cax, d, world):
    names = d["state_names"]
    B = d["joint_bins"]
    dim = len(names)
    cells, counts = d["joint"][:, 0], d["joint"][:, 1]
    digits = np.zeros((len(cells), dim), dtype=np.int64)
    rest = cells.copy()
    for i in range(dim - 1, -1, -1):  # first coordinate most significant
        digits[:, i] = rest % B
        rest //= B
    # Sum over the coordinates past the third (a 6-D state's velocities).
    keys, inverse = np.unique(digits[:, :3], axis=0, return_inverse=True)
    summed = np.bincount(inverse.ravel(), weights=counts).astype(np.int64)
    lo, hi = np.asarray(d["lower"][:3]), np.asarray(d["upper"][:3])
    centres = lo + (keys + 0.5) / B * (hi - lo)
    zc = to_display(names[2], centres[:, 2])
    zlo, zhi = to_display(names[2], lo[2]), to_display(names[2], hi[2])

    order = np.argsort(summed)  # big markers last, on top
    cmax = summed.max()
    area = 6 + 520 * summed / cmax
    norm = matplotlib.colors.Normalize(0, cmax)
    sc = ax.scatter(centres[order, 0], centres[order, 1], zc[order], s=area[order], c=summed[order],
                    cmap=COUNT_CMAP, norm=norm, alpha=0.8, edgecolors="black", linewidths=0.3, depthshade=False)

    # The world on the floor (the lowest heading).
    (x0, y0), (x1, y1) = world["min"], world["max"]
    ax.plot([x0, x1, x1, x0, x0], [y0, y0, y1, y1, y0], [zlo] * 5, color=WALL, lw=1.2)
    polys = [[(px, py, zlo) for px, py in o["polygon_m"]] for o in world.get("obstacles", [])]
    if polys:
        ax.add_collection3d(Poly3DCollection(polys, facecolor=OBSTACLE, edgecolor="#303030", lw=0.6, alpha=0.6))
    ax.set_xlim(x0, x1)
    ax.set_ylim(y0, y1)
    ax.set_zlim(zlo, zhi)
    ax.set_box_aspect((x1 - x0, y1 - y0, 0.8 * max(x1 - x0, y1 - y0)))
    if is_angle(names[2]) and zhi - zlo > 180:
        ax.set_zticks([t for t in (-180, -90, 0, 90, 180) if zlo - 1e-9 <= t <= zhi + 1e-9])
    ax.set_xlabel("x (m)", fontsize=FONT, labelpad=2)
    ax.set_ylabel("y (m)", fontsize=FONT, labelpad=2)
    ax.set_zlabel(f"{symbol(names[2])} ({display_unit(names[2])})", fontsize=FONT, labelpad=2)
    ax.tick_params(labelsize=SMALL, pad=0)
    ax.view_init(elev=24, azim=-58)
    cb = ax.figure.colorbar(sc, cax=cax)
    cb.set_label("samples in the cell", fontsize=FONT)
    cb.ax.tick_params(labelsize=SMALL)

    total = B ** 3
    summed_note = f", summed over {', '.join(symbol(n) for n in names[3:])}" if dim > 3 else ""
    ax.set_title(f"joint histogram (C*-PDF): {len(keys)} of {total} cells non-empty\n"
                 f"({B} bins per coordinate{summed_note}; marker area ∝ count)", fontsize=FONT, pad=0)
    # A size key: three reference counts.
    refs = sorted({max(1, int(round(cmax * f))) for f in (1.0, 0.5, 0.1)}, reverse=True)
    handles = [Line2D([], [], ls="", marker="o", ms=math.sqrt(6 + 520 * r / cmax), mfc="#bbbbbb", mec="black",
                      mew=0.3, label=f"{r}") for r in refs]
    ax.legend(handles=handles, title="count", loc="upper left", fontsize=SMALL, title_fontsize=SMALL,
              frameon=False, labelspacing=1.1, borderpad=0.2, bbox_to_anchor=(0.0, 0.95))


# ---------------------------------------------------------------------------------------------
# The figure

def title_text(d):
    c = d["collection"]
    m = d["m"]
    runs, succ = c.get("runs"), c.get("successes")
    parts = [f"{d['scenario']}: the collected set S, m = {m} samples (dim {len(d['state_names'])})"]
    line2 = []
    if runs is not None and succ is not None:
        rate = c.get("success_rate", succ / runs if runs else float("nan"))
        s = f"{succ} / {runs} U-PDF construction runs succeeded (success rate {rate:.2f}"
        ci = c.get("success_wilson95")
        if isinstance(ci, list) and len(ci) == 2:
            s += f", 95% Wilson {ci[0]:.2f}–{ci[1]:.2f}"
        line2.append(s + ")")
    if "construction_queries" in c and "tests" in c:
        q = c["construction_queries"]
        line2.append(f"{q} construction quer{'y' if q == 1 else 'ies'} × {c['tests']} tests")
    if line2:
        parts.append("  ·  ".join(line2))
    return "\n".join(parts)


def caption_text(d, dist_path, scenario_path, noise):
    c = d["collection"]
    bits = [f"{os.path.basename(dist_path)} ({d['format']})", f"scenario hash {d['scenario_hash']}"]
    if scenario_path:
        bits.append(f"world from {os.path.basename(scenario_path)}")
    if "base_seed" in c:
        bits.append(f"base seed {c['base_seed']}")
    bits.append(f"{d['bins']} bins per coordinate; dashed red: the uniform density (1/{d['bins']} per bin)")
    note = (f"total variation from uniform = ½ Σ |fraction in bin − 1/{d['bins']}|; for {d['m']} uniform samples "
            f"it is {noise[0]:.2f} on average and ≤ {noise[1]:.2f} in 95% of draws (\"within noise\")")
    return "  ·  ".join(bits) + "\n" + note


def render(d, out, desc, dist_path, scenario_path, joint):
    names = d["state_names"]
    dim = len(names)
    if desc is not None:
        world, goal = desc["world"]["bounds_m"], desc["goal"]
        world = dict(world, obstacles=desc["world"]["obstacles"])
    else:
        world = {"min": [d["lower"][0], d["lower"][1]], "max": [d["upper"][0], d["upper"][1]], "obstacles": []}
        goal = None
    (x0, y0), (x1, y1) = world["min"], world["max"]
    w, h = x1 - x0, y1 - y0
    # Arrow length: short enough for a dense S to stay legible (about the mean spacing).
    arrow = min(0.028 * max(w, h), 0.08 * min(w, h), 0.8 * math.sqrt(w * h / d["m"]))

    # Layout in inches: title; body = workspace | colourbar | (joint | colourbar) | histograms;
    # legend row; caption.
    ws_scale = min((6.0 if joint else 7.5) / (w * 1.04), 7.0 / (h * 1.04))
    ws_w, ws_h = w * 1.04 * ws_scale, h * 1.04 * ws_scale
    rows = min(dim, 3)
    cols = math.ceil(dim / rows)
    hist_w, hist_gap_x, hist_gap_y = 3.3, 0.55, 1.05
    hist_h = max(1.6, min(2.2, (ws_h - (rows - 1) * hist_gap_y) / rows))
    hists_h = rows * hist_h + (rows - 1) * hist_gap_y
    joint_w = joint_h = 6.0 if joint else 0.0
    body_h = max(ws_h, hists_h + 0.35, joint_h)

    ml, cb_gap, cb_w, cb_lab, mr = 0.7, 0.15, 0.14, 0.75, 0.25
    x = ml
    ws_x = x
    x += ws_w + cb_gap
    cb_x = x
    x += cb_w + cb_lab
    if joint:
        joint_x = x - 0.35  # a 3-D axes has its own margins
        x += joint_w - 0.35 + 0.45  # clear of the theta axis' labels
        jcb_x = x
        x += cb_w + cb_lab + 0.1
    hist_x = x + 0.8  # room for the colourbar's label and the histograms' y label
    x = hist_x + cols * hist_w + (cols - 1) * hist_gap_x
    fig_w = x + mr

    fig = plt.figure(dpi=DPI)
    renderer = fig.canvas.get_renderer()
    title = title_text(d)
    t = fig.text(0, 0, title, fontsize=11.5, weight="bold")
    tb = t.get_window_extent(renderer=renderer)
    t.remove()
    noise = uniform_tv(d["m"], d["bins"])
    caption = caption_text(d, dist_path, scenario_path, noise)
    t = fig.text(0, 0, caption, fontsize=SMALL, linespacing=1.5)
    cap_w, cap_h = (v / DPI for v in t.get_window_extent(renderer=renderer).size)
    t.remove()
    fig_w = max(fig_w, tb.width / DPI + 0.4, cap_w + 0.4)
    # The legend row under the body, in as many rows as the figure's width needs.
    n_starts = len(construction_starts(d))
    heading = dim > 2 and is_angle(names[2])
    handles = [Patch(facecolor=WALL, label=f"walls (world {fmt(w)} × {fmt(h)} m)")]
    if world.get("obstacles"):
        handles.append(Patch(facecolor=OBSTACLE, edgecolor="#303030", hatch="///", label="obstacle"))
    handles.append(Line2D([], [], color="black", marker=">" if heading else ".", ls="-" if heading else "",
                          lw=0.8, ms=3, label=f"sample of S (m = {d['m']})"))
    if n_starts:
        handles.append(Line2D([], [], color=START, marker="o", mec="white", lw=1.5,
                              label="construction-query start" + ("s" if n_starts > 1 else "")
                              + (f" ({n_starts})" if n_starts > 1 else "")))
    if goal is not None:
        handles.append(Line2D([], [], color=GOAL, marker="o", mec="white", lw=1.5, label="goal"))
    handles.append(Patch(facecolor=BAR, label="histogram of S (count on each bar)"))
    handles.append(Line2D([], [], color=UNIFORM, ls="--", lw=1.3, label="uniform density (U-PDF)"))
    for label, style, _grid, _marginals in d["curves"]:
        handles.append(Line2D([], [], label=label, **style))
    def make_legend(ncol):
        leg = fig.legend(handles=handles, loc="lower center", ncol=ncol, fontsize=FONT - 0.5, frameon=False,
                         handlelength=2.0, columnspacing=1.4, borderaxespad=0)
        return leg, leg.get_window_extent(renderer=renderer)

    for ncol in range(len(handles), 0, -1):
        legend, lb = make_legend(ncol)
        if lb.width / DPI + 0.4 <= fig_w or ncol == 1:
            break
        legend.remove()
    balanced = math.ceil(len(handles) / math.ceil(len(handles) / ncol))  # rows of equal length
    if balanced != ncol:
        legend.remove()
        legend, lb = make_legend(balanced)
    legend_h = lb.height / DPI
    legend_y = 0.15 + cap_h + 0.2  # the caption below the legend
    mt = tb.height / DPI + 0.55
    mb = legend_y + legend_h + 0.6  # the bottom axes' x labels above the legend
    fig_h = mt + body_h + mb
    fig.set_size_inches(fig_w, fig_h)
    top = fig_h - mt

    def place(left, bottom, width, height, **kw):
        return fig.add_axes([left / fig_w, bottom / fig_h, width / fig_w, height / fig_h], **kw)

    ws_y = top - (body_h + ws_h) / 2 if ws_h < body_h else top - ws_h
    ax_ws = place(ws_x, ws_y, ws_w, ws_h)
    cax = place(cb_x, ws_y + 0.1 * ws_h, cb_w, 0.8 * ws_h)
    draw_workspace(ax_ws, cax, d, world, goal, arrow, min(0.055 * max(w, h), 0.15 * min(w, h)))
    ax_ws.set_title("S in the workspace\n(x-y of each sample" + ("; arrow: its heading)" if heading else ")"),
                    fontsize=FONT)

    if joint:
        ax_j = place(joint_x, top - joint_h, joint_w, joint_h, projection="3d")
        jcax = place(jcb_x, top - joint_h + 0.2 * joint_h, cb_w, 0.6 * joint_h)
        draw_joint(ax_j, jcax, d, world)

    hist_top = top - 0.35 - (body_h - 0.35 - hists_h) / 2
    for i in range(dim):
        r, c = i % rows, i // rows
        ax = place(hist_x + c * (hist_w + hist_gap_x), hist_top - (r + 1) * hist_h - r * hist_gap_y,
                   hist_w, hist_h)
        draw_histogram(ax, d, i, c == 0, r == rows - 1, noise)

    legend.set_bbox_to_anchor((0.5, legend_y / fig_h), transform=fig.transFigure)

    fig.text(0.5, (fig_h - 0.15) / fig_h, title, fontsize=11.5, weight="bold", ha="center", va="top",
             linespacing=1.5)
    fig.text(0.5, 0.15 / fig_h, caption, fontsize=SMALL, ha="center", va="bottom", color="#444444",
             linespacing=1.5)

    try:
        save_png(fig, out, DPI)
    finally:
        plt.close(fig)


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--rrtbench", help="the rrtbench executable (with --scenario: draw the world)")
    p.add_argument("--scenario", help="the scenario file the distribution was collected for")
    p.add_argument("--joint", action="store_true", help="also draw the joint (C*-PDF) histogram")
    p.add_argument("distribution", help="distribution file (rrtbench collect --out)")
    p.add_argument("out", help="PNG to write")
    a = p.parse_args()
    if (a.rrtbench is None) != (a.scenario is None):
        p.error("--rrtbench and --scenario go together")
    try:
        d = load_distribution(a.distribution)
        desc = None
        if a.scenario:
            desc = describe(a.rrtbench, a.scenario)
            if desc["name"] != d["scenario"] or desc.get("scenario_hash") != d["scenario_hash"]:
                raise InputError(f"{a.distribution}: written for scenario {d['scenario']} (hash "
                                 f"{d['scenario_hash']}), not for {a.scenario} ({desc['name']}, hash "
                                 f"{desc.get('scenario_hash')}); collect it again")
            if desc["state_space"]["names"] != d["state_names"]:
                raise InputError(f"{a.distribution}: state names {d['state_names']} differ from the scenario's "
                                 f"{desc['state_space']['names']}")
        d["curves"] = learner_curves(a.rrtbench, a.scenario, a.distribution) if a.scenario else []
        if a.joint and len(d["state_names"]) < 3:
            raise InputError(f"{a.distribution}: --joint needs at least three coordinates")
    except InputError as e:
        print(f"plot_distribution.py: {e}", file=sys.stderr)
        sys.exit(2)
    render(d, a.out, desc, a.distribution, a.scenario, a.joint)


if __name__ == "__main__":
    main()
