#!/usr/bin/python3
"""A stand-in for stride-sim in the sweep's unit tests: takes its command line, writes a summary.json whose
outcome is a closed form (survived iff |J| <= 20 + 10 cos(direction) + margin N·s, margin from
`--set fake.margin=M`, else 0; the worst cycle's active-set changes `changes`; two capped cycles in a run that
falls), optionally after a delay (FAKE_SIM_SECONDS), so the sweep's machinery is tested without the
controller."""
import json
import math
import os
import sys
import time


def changes(magnitude, direction):
    """The worst cycle's active-set changes, a closed form the tests recompute: 2 per N·s, 5 more pushed along y."""
    return int(round(2 * magnitude + 5 * abs(math.sin(direction))))


def main(argv):
    args = {argv[i]: argv[i + 1] for i in range(2, len(argv) - 1) if argv[i].startswith("--")}
    t, body, jx, jy, jz, pulse = args["--push"].split(",")
    jx, jy = float(jx), float(jy)
    magnitude = math.hypot(jx, jy)
    direction = math.atan2(jy, jx)
    time.sleep(float(os.environ.get("FAKE_SIM_SECONDS", "0")))
    margin = float(args["--set"].split("=")[1]) if args.get("--set", "").startswith("fake.margin=") else 0.0
    survived = magnitude <= 20 + 10 * math.cos(direction) + margin + 1e-9
    summary = {"survived": survived, "fell": not survived, "fall_reason": None if survived else "com below 0.5 m",
               "fall_time_s": None if survived else float(t) + 0.5, "duration_s": float(args["--duration"]),
               "survival_definition": "fake: |J| <= 20 + 10 cos(direction)",
               "recovery": {"push_time_s": float(t), "settled": survived, "settle_time_s": None,
                            "steps_to_recover": 1, "max_capture_point_error_m": magnitude / 1000,
                            "peak_cycle_ms": 1.0},
               "pushes": [{"delivered_Ns": [jx, jy, 0.0]}], "solve_ms": {"max": 0.5},
               "iterations": {"mean": 1.0, "max": changes(magnitude, direction), "max_time_s": float(t) + 0.005},
               "solver_status": {"Solved": 100, "IterationLimit": 0 if survived else 2, "TimeLimit": 0,
                                 "InvalidInput": 0}}
    with open(os.path.join(args["--out"], "summary.json"), "w") as f:
        json.dump(summary, f)
    with open(os.path.join(args["--out"], "log.stlog"), "wb") as f:
        f.write(b"SLOG")  # stands for the per-cycle log: the runner keeps or removes it by name
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
