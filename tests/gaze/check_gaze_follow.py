#!/usr/bin/env python3
"""Checks a gaze_follow run (stride-sim output directory) against the issue's acceptance criteria.

  check_gaze_follow.py OUT_DIR SCENARIO_XML [--reachable T ...] [--behind T ...] [--settle 2] [--max-error-deg 5]
                       [--min-turn-deg 30] [--max-step-turn RAD]

For every target move at a time T listed in --reachable: the gaze error (log.csv column gaze.angle_error_0)
must stay below --max-error-deg from T + settle until the next move (or the end). For every move listed in
--behind (a target behind the robot): the base yaw must turn toward it, i.e. the angle between the base's
heading and the direction of the target (from the base) must shrink by at least --min-turn-deg by the next
move (or the end), the base turning the target's way. With --max-step-turn, consecutive landed soles
(summary.json footsteps) may differ in yaw by at most that + 0.02 rad. And the robot must not fall.
Writes OUT_DIR/gaze_metrics.json and prints a table; exit status 1 when a check fails.
"""
import argparse
import csv
import json
import math
import os
import sys
import xml.etree.ElementTree as ET


def wrap(a):
    return math.atan2(math.sin(a), math.cos(a))


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("out")
    ap.add_argument("scenario")
    ap.add_argument("--reachable", type=float, nargs="*", default=[])
    ap.add_argument("--behind", type=float, nargs="*", default=[])
    ap.add_argument("--settle", type=float, default=2.0)
    ap.add_argument("--max-error-deg", type=float, default=5.0)
    ap.add_argument("--min-turn-deg", type=float, default=30.0)
    ap.add_argument("--max-step-turn", type=float, default=None,
                    help="rad: consecutive landed soles may differ in yaw by at most this (+0.02 rad of tracking)")
    a = ap.parse_args()

    with open(os.path.join(a.out, "summary.json")) as f:
        summary = json.load(f)
    moves = []
    for s in ET.parse(a.scenario).getroot().iter("set"):
        if s.get("object") == "gaze" and s.get("parameter") == "target":
            moves.append((float(s.get("time")), [float(x) for x in s.get("value").split()]))
    moves.sort()
    t, err, yaw, base = [], [], [], []
    with open(os.path.join(a.out, "log.csv")) as f:
        r = csv.DictReader(f)
        if "gaze.angle_error_0" not in r.fieldnames:
            sys.exit("log.csv has no column gaze.angle_error_0 (<outputs signals=\"gaze.angle_error\">)")
        for row in r:
            t.append(float(row["time"]))
            err.append(float(row["gaze.angle_error_0"]))
            qx, qy, qz, qw = (float(row["q_base_" + c]) for c in ("qx", "qy", "qz", "qw"))
            yaw.append(math.atan2(2 * (qw * qz + qx * qy), 1 - 2 * (qy * qy + qz * qz)))
            base.append((float(row["q_base_x"]), float(row["q_base_y"])))
    end = t[-1]
    # Unwrapped base yaw (continuous through ±π).
    uyaw = [yaw[0]]
    for y in yaw[1:]:
        uyaw.append(uyaw[-1] + wrap(y - uyaw[-1]))

    def index(time):
        return min(range(len(t)), key=lambda i: abs(t[i] - time))

    failures, rows = [], []
    for m, (T, target) in enumerate(moves):
        if T > end:
            break
        T_next = moves[m + 1][0] if m + 1 < len(moves) else end + 1e-9
        i0, i1 = index(T), index(min(T_next, end + 1e-9) - 1e-9)
        window = [e for ti, e in zip(t, err) if T <= ti < T_next]
        settled = [e for ti, e in zip(t, err) if T + a.settle <= ti < T_next]
        first_below = next((ti - T for ti, e in zip(t, err) if T <= ti < T_next and e < math.radians(a.max_error_deg)), None)
        def bearing(i):
            return wrap(math.atan2(target[1] - base[i][1], target[0] - base[i][0]) - yaw[i])
        row = {"time_s": T, "target": target, "error_at_move_deg": math.degrees(window[0]) if window else None,
               "time_to_below_s": first_below,
               "max_error_after_settle_deg": math.degrees(max(settled)) if settled else None,
               "final_error_deg": math.degrees(window[-1]) if window else None,
               "base_yaw_at_move_deg": math.degrees(uyaw[i0]), "base_yaw_at_end_deg": math.degrees(uyaw[i1]),
               "bearing_at_move_deg": math.degrees(bearing(i0)), "bearing_at_end_deg": math.degrees(bearing(i1))}
        rows.append(row)
        if T in a.reachable:
            if not settled:
                failures.append(f"move at {T} s: no cycle between {T + a.settle} s and the next move")
            elif row["max_error_after_settle_deg"] >= a.max_error_deg:
                failures.append(f"move at {T} s: gaze error {row['max_error_after_settle_deg']:.2f} deg after "
                                f"{a.settle} s (expected < {a.max_error_deg})")
        if T in a.behind:
            b0, b1 = bearing(i0), bearing(i1)
            turned = uyaw[i1] - uyaw[i0]
            if abs(b0) - abs(b1) < math.radians(a.min_turn_deg) or turned * b0 <= 0:
                failures.append(f"move at {T} s: the base did not turn toward the target behind (bearing "
                                f"{math.degrees(b0):.1f} -> {math.degrees(b1):.1f} deg, base yaw turned "
                                f"{math.degrees(turned):.1f} deg)")
    steps = summary.get("footsteps", [])
    turns = [abs(wrap(b["yaw"] - a["yaw"])) for a, b in zip(steps, steps[1:])]
    max_turn = max(turns) if turns else 0.0
    if a.max_step_turn is not None and max_turn > a.max_step_turn + 0.02:
        failures.append(f"consecutive landed soles differ by {max_turn:.3f} rad in yaw (max_step_turn {a.max_step_turn})")
    if summary.get("fell"):
        failures.append(f"the robot fell at {summary.get('fall_time_s')} s ({summary.get('fall_reason')})")
    metrics = {"moves": rows, "fell": summary.get("fell"), "steps_taken": summary.get("steps_taken"),
               "max_yaw_between_landed_soles_rad": max_turn,
               "simulated_s": end, "failures": failures}
    with open(os.path.join(a.out, "gaze_metrics.json"), "w") as f:
        json.dump(metrics, f, indent=2)
    print(f"{'move':>6} {'err0':>7} {'t<5deg':>7} {'max@+2s':>8} {'final':>7} {'yaw0':>7} {'yaw1':>7} {'bear0':>7} {'bear1':>7}")
    for r in rows:
        f = lambda x, p=1: "-" if x is None else f"{x:.{p}f}"
        print(f"{r['time_s']:6.2f} {f(r['error_at_move_deg']):>7} {f(r['time_to_below_s'], 2):>7} "
              f"{f(r['max_error_after_settle_deg'], 2):>8} {f(r['final_error_deg'], 2):>7} {f(r['base_yaw_at_move_deg']):>7} "
              f"{f(r['base_yaw_at_end_deg']):>7} {f(r['bearing_at_move_deg']):>7} {f(r['bearing_at_end_deg']):>7}")
    print(f"fell: {summary.get('fell')}, steps: {summary.get('steps_taken')}, "
          f"largest yaw between consecutive landed soles: {max_turn:.3f} rad")
    for x in failures:
        print("FAIL:", x)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
