#!/usr/bin/env python3
"""Figures of one stride-sim run: plot_run.py OUT_DIR (reads OUT_DIR/log.stlog with the Python package's
stride.log, and OUT_DIR/summary.json).

Writes, in OUT_DIR:
  top_view.png   footstep rectangles, CoM, hand and target paths seen from above (the paper's Fig. 3)
  x_time.png     x of target, hand, current support and CoM velocity against time, pushes marked (Fig. 4)
  y_time.png     the same for y (Fig. 5)
  solver.png     solver time and active-set iterations per cycle (Fig. 2), their histograms beside
"""
import json
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.patches import Circle, Polygon  # noqa: E402

import stride.log  # noqa: E402


def read_log(out):
    """OUT/log.stlog as a DataFrame (stride.log), and num(name): that column as floats ([] when the run did
    not log it)."""
    frame = stride.log.load(os.path.join(out, "log.stlog"))

    def num(name):
        return frame[name].to_numpy(dtype=float) if name in frame else []

    return frame, num


def sole_polygon(x, y, yaw, sole):
    c, s = math.cos(yaw), math.sin(yaw)
    pts = []
    for px, py in ((sole["x_min"], sole["y_min"]), (sole["x_max"], sole["y_min"]),
                   (sole["x_max"], sole["y_max"]), (sole["x_min"], sole["y_max"])):
        pts.append((x + c * px - s * py, y + s * px + c * py))
    return pts


def mark_pushes(ax, summary):
    for i, p in enumerate(summary.get("pushes", [])):
        ax.axvline(p["time_s"], color="tab:red", linestyle=":", linewidth=1.2,
                   label="push" if i == 0 else None)


def draw_obstacles(ax, summary):
    """Footprints of the scenario's obstacles on the ground (capsules and spheres as their projected
    outline, boxes as their rectangle)."""
    for k, o in enumerate(summary.get("obstacles", [])):
        label = "obstacle" if k == 0 else None
        style = dict(facecolor="tab:red", alpha=0.25, edgecolor="tab:red")
        if o["kind"] == "sphere":
            ax.add_patch(Circle(o["center"][:2], o["radius"], label=label, **style))
        elif o["kind"] == "capsule":
            for end in ("a", "b"):
                ax.add_patch(Circle(o[end][:2], o["radius"], label=label if end == "a" else None, **style))
        elif o["kind"] == "box":
            c, s, yaw = o["center"], o["size"], o["yaw"]
            pts = []
            for dx, dy in ((1, 1), (-1, 1), (-1, -1), (1, -1)):
                x, y = 0.5 * dx * s[0], 0.5 * dy * s[1]
                pts.append((c[0] + math.cos(yaw) * x - math.sin(yaw) * y, c[1] + math.sin(yaw) * x + math.cos(yaw) * y))
            ax.add_patch(Polygon(pts, closed=True, label=label, **style))


def main(out):
    frame, num = read_log(out)
    with open(os.path.join(out, "summary.json")) as f:
        summary = json.load(f)
    t = num("time")
    title = "%s (%s engine, %.0f ms period)" % (summary["scenario"], summary["engine"],
                                                summary["control_period_s"] * 1e3)
    soles = {s["frame"]: s for s in summary.get("soles", [])}
    feet = list(soles.keys())

    # Top view.
    fig, ax = plt.subplots(figsize=(8, 6))
    for foot, colour in zip(feet, ("tab:blue", "tab:green", "tab:purple", "tab:brown")):
        sole = soles[foot]
        if sole["x_max"] is None:
            continue
        x0, y0, yaw0 = num(foot + "_x")[0], num(foot + "_y")[0], num(foot + "_yaw")[0]
        ax.add_patch(Polygon(sole_polygon(x0, y0, yaw0, sole), closed=True, fill=False,
                             edgecolor=colour, linewidth=1.5, label="%s (start)" % foot))
        for st in summary.get("footsteps", []):
            if st["foot"] == foot:
                ax.add_patch(Polygon(sole_polygon(st["x"], st["y"], st["yaw"], sole), closed=True,
                                     fill=False, edgecolor=colour, linewidth=0.8, linestyle="--"))
    ax.plot(num("com_x"), num("com_y"), color="black", linewidth=1.2, label="CoM")
    ax.plot(num("hand_x"), num("hand_y"), color="tab:orange", linewidth=1.2, label="hand")
    tx, ty = num("target_x"), num("target_y")
    if any(not math.isnan(v) for v in tx):
        ax.plot(tx, ty, color="tab:red", marker="x", markersize=4, linestyle="-", linewidth=0.8, label="target")
    if any(not math.isnan(v) for v in num("cop_x")):
        ax.plot(num("cop_x"), num("cop_y"), color="tab:gray", linewidth=0.5, alpha=0.6, label="CoP (measured)")
    draw_obstacles(ax, summary)
    ax.set_aspect("equal", adjustable="datalim")
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.set_title("Top view: %s; %d steps" % (title, summary.get("steps_taken", 0)))
    ax.grid(True, linewidth=0.3)
    ax.legend(loc="best", fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "top_view.png"), dpi=110)
    plt.close(fig)

    # x and y against time.
    for axis in ("x", "y"):
        fig, (a1, a2) = plt.subplots(2, 1, figsize=(9, 6), sharex=True)
        a1.plot(t, num("target_" + axis), color="tab:red", label="target")
        a1.plot(t, num("hand_" + axis), color="tab:orange", label="hand")
        a1.plot(t, num("support_" + axis), color="tab:blue", label="current support (centre)")
        a1.plot(t, num("com_" + axis), color="black", linewidth=0.8, label="CoM")
        a1.set_ylabel(axis + " [m]")
        a1.grid(True, linewidth=0.3)
        mark_pushes(a1, summary)
        a1.legend(loc="best", fontsize=8)
        a1.set_title("%s against time: %s" % (axis, title))
        a2.plot(t, num("comv_" + axis), color="black", label="CoM velocity")
        a2.set_ylabel("CoM velocity %s [m/s]" % axis)
        a2.set_xlabel("time [s]")
        a2.grid(True, linewidth=0.3)
        mark_pushes(a2, summary)
        a2.legend(loc="best", fontsize=8)
        fig.tight_layout()
        fig.savefig(os.path.join(out, "%s_time.png" % axis), dpi=110)
        plt.close(fig)

    # Solver time and iterations.
    # Per cycle on the left (the paper's Fig. 2), the distribution over the run on the right (log counts:
    # the rare slow cycles are what a real-time loop must bound).
    fig, axes = plt.subplots(2, 2, figsize=(11, 5.5), gridspec_kw={"width_ratios": [4, 1]})
    (a1, h1), (a2, h2) = axes
    a2.sharex(a1)
    h1.sharey(a1)
    h2.sharey(a2)
    a1.plot(t, num("ms_solve"), color="tab:blue", linewidth=0.7, label="solve")
    a1.plot(t, num("ms_total"), color="tab:gray", linewidth=0.5, alpha=0.7, label="whole cycle")
    a1.set_ylabel("time [ms]")
    a1.set_title("Solver per cycle: %s; solve mean %.3f ms, p99 %.3f ms (%s)" % (
        title, summary["solve_ms"]["mean"], summary["solve_ms"]["p99"], summary.get("cpu", "")))
    a1.grid(True, linewidth=0.3)
    mark_pushes(a1, summary)
    a1.legend(loc="best", fontsize=8)
    a2.step(t, num("iterations"), where="post", color="tab:green", linewidth=0.7)
    a2.set_ylabel("active-set iterations")
    a2.set_xlabel("time [s]")
    a2.grid(True, linewidth=0.3)
    mark_pushes(a2, summary)
    solve = [v for v in num("ms_solve") if math.isfinite(v)]
    iterations = [v for v in num("iterations") if math.isfinite(v)]
    if solve:
        h1.hist(solve, bins=50, orientation="horizontal", color="tab:blue", log=True)
    if iterations:
        h2.hist(iterations, bins=range(0, int(max(iterations)) + 2), orientation="horizontal", color="tab:green",
                log=True)
    h1.set_title("cycles", fontsize=9)
    h2.set_xlabel("cycles (log)")
    for h in (h1, h2):
        h.grid(True, linewidth=0.3)
        h.tick_params(labelleft=False)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "solver.png"), dpi=110)
    plt.close(fig)
    # Robot-obstacle distance (scenarios with <obstacles>), measured on the simulated geometry.
    if "obstacle_distance" in frame:
        fig, ax = plt.subplots(figsize=(9, 3.5))
        ax.plot(t, num("obstacle_distance"), color="tab:blue", linewidth=0.9, label="robot-obstacle distance")
        ax.axhline(0.0, color="black", linewidth=0.6)
        ax.set_ylabel("distance [m]")
        ax.set_xlabel("time [s]")
        ax.set_title("Robot-obstacle distance: %s\nmin %.4f m at %.2f s (%s)" % (
            title, summary.get("min_obstacle_distance_m") or float("nan"),
            summary.get("min_obstacle_distance_time_s") or float("nan"), summary.get("min_obstacle_distance_link", "")),
            fontsize=10)
        ax.grid(True, linewidth=0.3)
        ax.legend(loc="best", fontsize=8)
        fig.tight_layout()
        fig.savefig(os.path.join(out, "obstacle_distance.png"), dpi=110)
        plt.close(fig)
    print("figures written to %s" % out)


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit("usage: plot_run.py OUT_DIR")
    main(sys.argv[1])
