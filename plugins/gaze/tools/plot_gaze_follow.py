#!/usr/bin/env python3
"""Figures of a gaze_follow run (stride-sim output directory with <outputs signals="gaze.angle_error">).

  plot_gaze_follow.py OUT_DIR SCENARIO_XML [PREFIX]

Writes OUT_DIR/<PREFIX>gaze_error.png (gaze error, base/chest/head yaw against time, target moves marked)
and OUT_DIR/<PREFIX>gaze_top_view.png (footsteps as rotated sole rectangles, CoM path, targets and the
base heading every second). Needs matplotlib (Debian's /usr/bin/python3).
"""
import csv
import json
import math
import os
import sys
import xml.etree.ElementTree as ET

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main():
    out, scenario = sys.argv[1], sys.argv[2]
    prefix = sys.argv[3] if len(sys.argv) > 3 else ""
    summary = json.load(open(os.path.join(out, "summary.json")))
    moves = sorted((float(s.get("time")), [float(x) for x in s.get("value").split()])
                   for s in ET.parse(scenario).getroot().iter("set")
                   if s.get("object") == "gaze" and s.get("parameter") == "target")
    rows = list(csv.DictReader(open(os.path.join(out, "log.csv"))))
    t = [float(r["time"]) for r in rows]
    err = [math.degrees(float(r["gaze.angle_error_0"])) for r in rows]

    def yaw(r):
        qx, qy, qz, qw = (float(r["q_base_" + c]) for c in ("qx", "qy", "qz", "qw"))
        return math.atan2(2 * (qw * qz + qx * qy), 1 - 2 * (qy * qy + qz * qz))

    base = [yaw(rows[0])]
    for r in rows[1:]:
        y = yaw(r)
        base.append(base[-1] + math.atan2(math.sin(y - base[-1]), math.cos(y - base[-1])))
    base = [math.degrees(b) for b in base]
    chest = [math.degrees(float(r["q_CHEST_JOINT0"])) for r in rows]
    head = [math.degrees(float(r["q_HEAD_JOINT0"])) for r in rows]

    fig, (a1, a2) = plt.subplots(2, 1, figsize=(9, 6.5), sharex=True)
    a1.semilogy(t, [max(e, 1e-2) for e in err], "k", lw=1)
    a1.axhline(5, color="r", ls="--", lw=0.8, label="5°")
    for T, _ in moves:
        a1.axvline(T, color="0.6", lw=0.6)
        a1.axvspan(T, T + 2, color="0.9", lw=0)
        a2.axvline(T, color="0.6", lw=0.6)
    a1.set_ylabel("gaze error θ (deg)")
    a1.set_ylim(1e-2, 300)
    a1.legend(loc="upper right")
    a1.set_title(f"gaze_follow ({summary['engine']}): target moves (grey lines), 2 s windows (shaded)")
    a2.plot(t, base, label="base yaw")
    a2.plot(t, chest, label="chest yaw (CHEST_JOINT0)")
    a2.plot(t, head, label="head yaw (HEAD_JOINT0)")
    a2.set_ylabel("deg")
    a2.set_xlabel("time (s)")
    a2.legend(loc="upper left", fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(out, prefix + "gaze_error.png"), dpi=110)

    fig, (aw, ax) = plt.subplots(1, 2, figsize=(13, 6.5))
    for i, (T, p) in enumerate(moves):
        if T <= t[-1]:
            aw.plot(p[0], p[1], "*", ms=12, color="tab:orange")
            aw.annotate(f"{T:g} s", (p[0], p[1]), textcoords="offset points", xytext=(6, 6))
    aw.plot([float(r["com_x"]) for r in rows], [float(r["com_y"]) for r in rows], "k", lw=0.6)
    aw.add_patch(plt.Rectangle((-0.4, -0.4), 0.8, 0.8, fill=False, ls=":", color="0.5"))
    aw.set_aspect("equal")
    aw.set_xlabel("x (m)")
    aw.set_ylabel("y (m)")
    aw.set_title("targets (stars, with their time); right: the dotted square")
    soles = {s["frame"]: s for s in summary["soles"]}
    for k, f in enumerate(summary["footsteps"]):
        s = soles[f["foot"]]
        c, sn = math.cos(f["yaw"]), math.sin(f["yaw"])
        xs, ys = [], []
        for (x, y) in ((s["x_min"], s["y_min"]), (s["x_max"], s["y_min"]), (s["x_max"], s["y_max"]),
                       (s["x_min"], s["y_max"]), (s["x_min"], s["y_min"])):
            xs.append(f["x"] + c * x - sn * y)
            ys.append(f["y"] + sn * x + c * y)
        ax.plot(xs, ys, color="tab:blue" if f["foot"].startswith("l") else "tab:red", lw=0.9,
                alpha=0.25 + 0.75 * k / max(1, len(summary["footsteps"]) - 1))
    ax.plot([float(r["com_x"]) for r in rows], [float(r["com_y"]) for r in rows], "k", lw=0.6, label="CoM")
    # Base heading every second (0.15 m arrows from the base origin).
    for i in range(0, len(rows), 200):
        r = rows[i]
        bx, by, b = float(r["q_base_x"]), float(r["q_base_y"]), math.radians(base[i])
        ax.annotate("", (bx + 0.15 * math.cos(b), by + 0.15 * math.sin(b)), (bx, by),
                    arrowprops=dict(arrowstyle="->", color="0.3", lw=0.8))
    ax.set_xlim(-0.4, 0.4)
    ax.set_ylim(-0.4, 0.4)
    ax.set_aspect("equal")
    ax.set_xlabel("x (m)")
    ax.set_title("landed footsteps (left blue, right red; darker = later),\nbase heading every second (arrows)")
    ax.legend(loc="lower left")
    fig.tight_layout()
    fig.savefig(os.path.join(out, prefix + "gaze_top_view.png"), dpi=110)


if __name__ == "__main__":
    main()
