#!/usr/bin/python3
"""Draws a scenario to scale: walls, obstacles, the footprint at start and goal, the
random-query start distribution and the goal tolerance.

    render_scenario.py --rrtbench EXE SCENARIO.json OUT.png

Everything drawn comes from `EXE describe --scenario SCENARIO.json`, which the C++ core
resolves (footprint corners, random-query starts), so this script interprets no scenario
semantics of its own. Needs matplotlib and numpy (Debian: python3-matplotlib, python3-numpy;
`make pictures` runs it with /usr/bin/python3). OUT.png is written atomically.
"""

from atomic_write import save_png
import argparse
import json
import math
import os
import re
import subprocess
import sys
import textwrap

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.lines import Line2D  # noqa: E402
from matplotlib import patheffects  # noqa: E402
from matplotlib.path import Path as MplPath  # noqa: E402
from matplotlib.patches import Ellipse, Patch, Polygon, Rectangle  # noqa: E402

DPI = 150
MAX_OUTLINES = 100  # random-start footprints drawn as outlines; the rest as dots only

WALL = "#4a4a4a"
OBSTACLE = "#8c8c8c"
START = "#1a9641"
GOAL = "#d7191c"
RANDOM = "#2c7bb6"
SPREAD = "#2c7bb6"

FONT = 9  # legend, caption
PANEL_FONT = 8  # description under the legend


def describe(exe, scenario):
    proc = subprocess.run([exe, "describe", "--scenario", scenario], capture_output=True, text=True)
    if proc.returncode != 0:
        sys.stderr.write(proc.stderr)
        sys.exit(proc.returncode if proc.returncode > 0 else 1)
    return json.loads(proc.stdout)


UNITS = {"mps": "m/s", "radps": "rad/s", "mps2": "m/s²", "radps2": "rad/s²", "deg": "°"}


def coordinate_label(name):
    """'x_m' -> ('x', 'm'), 'theta_rad' -> ('θ', 'rad'), 'vx_mps' -> ('vx', 'm/s')."""
    base, _, unit = name.rpartition("_")
    if not base:
        base, unit = name, ""
    return {"theta": "θ", "phi": "φ", "psi": "ψ"}.get(base, base), UNITS.get(unit, unit)


def fmt(v):
    return f"{v:.4g}"


def plus_minus(names, values, sign="±"):
    parts = []
    for n in names:
        label, unit = coordinate_label(n)
        v = values[n]
        s = f"{label} {sign}{fmt(v)} {unit}".rstrip()
        if unit == "rad":
            s += f" ({math.degrees(v):.3g}°)"
        parts.append(s)
    return ", ".join(parts)


def pose_text(names, state):
    """The drawn pose, and on a second line any further coordinates (speeds, ...)."""
    x, y, th = (state[n] for n in names[:3])
    text = f"({fmt(x)}, {fmt(y)}) m, {fmt(math.degrees(th))}°"
    if len(names) > 3:
        rest = []
        for n in names[3:]:
            label, unit = coordinate_label(n)
            rest.append(f"{label} {fmt(state[n])} {unit}".rstrip())
        text += "\n" + ", ".join(rest)
    return text


def text_size_in(fig, renderer, text, fontsize, **kw):
    t = fig.text(0, 0, text, fontsize=fontsize, **kw)
    bb = t.get_window_extent(renderer=renderer)
    t.remove()
    return bb.width / fig.dpi, bb.height / fig.dpi


def draw_footprint(ax, corners, color, fill_alpha, lw, z):
    face = matplotlib.colors.to_rgba(color, fill_alpha) if fill_alpha > 0 else "none"
    ax.add_patch(Polygon(corners, closed=True, facecolor=face, edgecolor=color, lw=lw, zorder=z))


def draw_heading(ax, x, y, th, length, color, z):
    ax.annotate("", xy=(x + length * math.cos(th), y + length * math.sin(th)), xytext=(x, y),
                arrowprops=dict(arrowstyle="-|>,head_length=0.5,head_width=0.25", color=color, lw=1.6,
                                shrinkA=0, shrinkB=0),
                zorder=z)
    ax.plot([x], [y], "o", color=color, ms=4, mec="white", mew=0.8, zorder=z + 0.1)


HALO = [patheffects.withStroke(linewidth=3.2, foreground="white")]  # dashed lines stay visible on walls


def render(d, out):
    names = d["state_space"]["names"]
    xn, yn = names[0], names[1]
    (x0, y0), (x1, y1) = d["world"]["bounds_m"]["min"], d["world"]["bounds_m"]["max"]
    w, h = x1 - x0, y1 - y0
    robot = d["robot"]
    rq = d["random_queries"]
    planner = d["planner"]
    start, goal = d["start"], d["goal"]

    wall = 0.025 * max(w, h)  # drawn outside the bounds, so the free space is exact
    margin = 0.01 * max(w, h)
    sx, sy = start[xn], start[yn]
    gx, gy = goal[xn], goal[yn]
    spx, spy = rq["spread"][xn], rq["spread"][yn]
    if rq["distribution"] == "gaussian":  # drawn as the 2-sigma ellipse
        spx, spy = 2 * spx, 2 * spy
    tx, ty = planner["goal_tolerance"][xn], planner["goal_tolerance"][yn]
    # Everything drawn stays on the plot, also a tolerance or spread that reaches past the walls.
    lo_x = min(x0 - wall, sx - spx, gx - tx) - margin
    hi_x = max(x1 + wall, sx + spx, gx + tx) + margin
    lo_y = min(y0 - wall, sy - spy, gy - ty) - margin
    hi_y = max(y1 + wall, sy + spy, gy + ty) + margin
    ext_w, ext_h = hi_x - lo_x, hi_y - lo_y

    # Inches per metre: the plot fits in 8.5 x 9 in, whatever the aspect ratio (a tall world
    # gets a tall figure rather than a thin strip).
    scale = min(8.5 / ext_w, 9.0 / ext_h)
    aw, ah = ext_w * scale, ext_h * scale

    fig = plt.figure(dpi=DPI)
    renderer = fig.canvas.get_renderer()
    ax = fig.add_axes([0, 0, 1, 1], facecolor="white")

    # Walls: a band of four strips around the bounds rectangle.
    for rx, ry, rw, rh in ((x0 - wall, y0 - wall, w + 2 * wall, wall), (x0 - wall, y1, w + 2 * wall, wall),
                           (x0 - wall, y0, wall, h), (x1, y0, wall, h)):
        ax.add_patch(Rectangle((rx, ry), rw, rh, facecolor=WALL, edgecolor="none", zorder=1))
    ax.add_patch(Rectangle((x0, y0), w, h, facecolor="none", edgecolor="black", lw=0.8, zorder=1.1))
    ax.set_xlim(lo_x, hi_x)
    ax.set_ylim(lo_y, hi_y)
    ax.set_aspect("equal")
    ax.grid(True, color="#e6e6e6", lw=0.6)
    ax.set_axisbelow(True)  # the grid under the walls and everything else
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")

    # Obstacles, labelled inside when the name fits, else by number (names in the side panel).
    numbered = []
    for k, o in enumerate(d["world"]["obstacles"]):
        poly = np.array(o["polygon_m"], dtype=float)
        ax.add_patch(Polygon(poly, closed=True, facecolor=OBSTACLE, edgecolor="#303030", lw=1.0,
                             hatch="///", zorder=2))
        name = o.get("name") or ""
        cx, cy = poly.mean(axis=0)
        outline = MplPath(poly)

        def fits(text, rotation):
            tw, th = text_size_in(fig, renderer, text, 7)
            hw, hh = (tw / 2 + 0.04) / scale, (th / 2 + 0.03) / scale  # metres, with the label's pad
            if rotation:
                hw, hh = hh, hw
            box = [(cx - hw, cy - hh), (cx + hw, cy - hh), (cx + hw, cy + hh), (cx - hw, cy + hh)]
            return bool(outline.contains_points(box).all())

        label, rotation = str(k), 0
        if name and fits(name, 0):
            label = name
        elif name and fits(name, 90):
            label, rotation = name, 90
        elif name:
            numbered.append(f"{k}: {name}")
        ax.text(cx, cy, label, fontsize=7, ha="center", va="center", rotation=rotation, zorder=2.5,
                bbox=dict(boxstyle="round,pad=0.2", facecolor="white", edgecolor="none", alpha=0.85))

    # Random-query start distribution in x-y.
    if rq["distribution"] == "gaussian":
        spread = lambda **kw: Ellipse((sx, sy), 2 * spx, 2 * spy, **kw)  # noqa: E731
        spread_label = f"start spread: 2σ ellipse (σ {fmt(spx / 2)}, {fmt(spy / 2)} m)"
    else:
        spread = lambda **kw: Rectangle((sx - spx, sy - spy), 2 * spx, 2 * spy, **kw)  # noqa: E731
        spread_label = f"start spread: uniform box (±{fmt(spx)}, ±{fmt(spy)} m)"

    ax.add_patch(spread(facecolor=matplotlib.colors.to_rgba(SPREAD, 0.08), edgecolor="none", zorder=3))
    ax.add_patch(spread(facecolor="none", edgecolor=SPREAD, lw=1.3, ls="--", zorder=6.5, path_effects=HALO))

    starts = rq["starts"]
    for q in starts[:MAX_OUTLINES]:
        draw_footprint(ax, q["footprint_m"], RANDOM, 0, 0.6, 4)
    if starts:
        ax.plot([q["state"][xn] for q in starts], [q["state"][yn] for q in starts], ".", color=RANDOM, ms=3,
                zorder=4.1)
    random_label = f"random-query starts ({len(starts)}, footprints)"
    if len(starts) > MAX_OUTLINES:
        random_label = f"random-query starts ({len(starts)}; first {MAX_OUTLINES} outlined)"

    # Start and goal footprints with heading arrows at the reference point.
    arrow = robot["length_m"] - robot["rear_overhang_m"] - 0.03 * robot["length_m"]  # tip inside the body
    th_name = names[2]
    draw_footprint(ax, d["start_footprint_m"], START, 0.35, 1.6, 6)
    draw_footprint(ax, d["goal_footprint_m"], GOAL, 0.35, 1.6, 6)
    draw_heading(ax, sx, sy, start[th_name], arrow, START, 7)
    draw_heading(ax, gx, gy, goal[th_name], arrow, GOAL, 7)

    # Goal tolerance in x-y: the box the reference point must reach.
    ax.add_patch(Rectangle((gx - tx, gy - ty), 2 * tx, 2 * ty, facecolor="none", edgecolor="black", lw=1.1,
                           ls=(0, (2, 1.5)), zorder=8, path_effects=HALO))

    handles = [
        Patch(facecolor=WALL, label=f"walls (world {fmt(w)} × {fmt(h)} m)"),
        Patch(facecolor=OBSTACLE, edgecolor="#303030", hatch="///", label="obstacle"),
        Patch(facecolor=matplotlib.colors.to_rgba(START, 0.35), edgecolor=START, lw=1.6,
              label=f"start {pose_text(names, start)}"),
        Patch(facecolor=matplotlib.colors.to_rgba(GOAL, 0.35), edgecolor=GOAL, lw=1.6,
              label=f"goal {pose_text(names, goal)}"),
        Line2D([], [], color="#444444", marker="o", ms=4, mec="white", lw=1.6,
               label="reference point + heading"),
        Patch(facecolor="none", edgecolor="black", ls=(0, (2, 1.5)), lw=1.1,
              label=f"goal tolerance (±{fmt(tx)}, ±{fmt(ty)} m)"),
        Patch(facecolor=matplotlib.colors.to_rgba(SPREAD, 0.08), edgecolor=SPREAD, ls="--", lw=1.2,
              label=spread_label),
        Line2D([], [], color=RANDOM, lw=0.6, marker=".", ms=5, label=random_label),
    ]
    if not d["world"]["obstacles"]:
        handles.pop(1)

    spread_kind = "uniform, half-width" if rq["distribution"] == "uniform" else "gaussian, σ"
    spread_sign = "±" if rq["distribution"] == "uniform" else ""

    def make_caption(coords):
        more = "  ·  other coordinates at the right" if len(coords) < len(names) else ""
        return (f"step_s {fmt(planner['step_s'])} s  ·  "
                f"goal tolerance {plus_minus(coords, planner['goal_tolerance'])}  ·  "
                f"start spread ({spread_kind}) {plus_minus(coords, rq['spread'], spread_sign)}{more}")

    # Layout in inches: title on top, plot, legend + notes on the right, caption at the bottom.
    legend = fig.legend(handles=handles, loc="upper left", fontsize=FONT, frameon=False,
                        handlelength=2.2, borderaxespad=0)
    lb = legend.get_window_extent(renderer=renderer)
    leg_w, leg_h = lb.width / DPI, lb.height / DPI
    title = d["name"]
    title_w, title_h = text_size_in(fig, renderer, title, 13, weight="bold")
    ml, gap, mr = 0.75, 0.3, 0.2
    natural_w = ml + aw + gap + max(leg_w, 2.6) + mr
    caption = make_caption(names)
    cap_w, cap_h = text_size_in(fig, renderer, caption, FONT)
    drawn_only = len(names) > 3 and cap_w + 0.4 > natural_w
    if drawn_only:
        caption = make_caption(names[:3])
        cap_w, cap_h = text_size_in(fig, renderer, caption, FONT)

    mt = title_h + 0.3
    mb = 0.55 + cap_h + 0.2
    fig_w = max(natural_w, cap_w + 0.4, title_w + 0.4)
    panel_w = fig_w - (ml + aw + gap + mr)

    notes = []
    if d.get("description"):  # a number keeps its unit on the same line
        notes.append(re.sub(r"(\d) (m|s|mm|cm|m/s|rad|deg)\b", "\\1\u00a0\\2", d["description"]))
    if numbered:
        notes.append("obstacles: " + "; ".join(numbered))
    if drawn_only:
        notes.append(f"goal tolerance: {plus_minus(names, planner['goal_tolerance'])}")
        notes.append(f"start spread ({spread_kind}): {plus_minus(names, rq['spread'], spread_sign)}")
    substeps = planner["substeps"]
    notes.append(f"{d['model']['type']}, {d['model']['input_count']} inputs, {substeps} "
                 f"{planner['integrator']} step{'s' if substeps != 1 else ''} per planner step; robot "
                 f"{fmt(robot['length_m'])} × {fmt(robot['width_m'])} m")
    chars = max(20, int(panel_w * 72 / (0.52 * PANEL_FONT)))
    note_text = "\n\n".join(textwrap.fill(n, chars) for n in notes)
    note_w, note_h = text_size_in(fig, renderer, note_text, PANEL_FONT, color="#333333")
    while note_w > panel_w and chars > 20:  # the estimate was too generous
        chars -= 4
        note_text = "\n\n".join(textwrap.fill(n, chars) for n in notes)
        note_w, note_h = text_size_in(fig, renderer, note_text, PANEL_FONT, color="#333333")

    body_h = max(ah, leg_h + 0.25 + note_h)
    fig_h = mt + body_h + mb
    fig.set_size_inches(fig_w, fig_h)

    top = fig_h - mt
    ax.set_position([ml / fig_w, (top - ah) / fig_h, aw / fig_w, ah / fig_h])
    px = (ml + aw + gap) / fig_w
    legend.set_bbox_to_anchor((px, top / fig_h), transform=fig.transFigure)
    fig.text(px, (top - leg_h - 0.25) / fig_h, note_text, fontsize=PANEL_FONT, color="#333333", va="top",
             ha="left")
    fig.text(0.5, (fig_h - 0.15) / fig_h, title, fontsize=13, weight="bold", ha="center", va="top")
    fig.text(0.5, 0.15 / fig_h, caption, fontsize=FONT, ha="center", va="bottom")

    try:
        save_png(fig, out, DPI)
    finally:
        plt.close(fig)


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--rrtbench", required=True, help="the rrtbench executable")
    p.add_argument("scenario", help="scenario JSON file")
    p.add_argument("out", help="PNG to write")
    a = p.parse_args()
    render(describe(a.rrtbench, a.scenario), a.out)


if __name__ == "__main__":
    main()
