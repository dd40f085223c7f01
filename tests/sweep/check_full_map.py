"""A full push-recovery map (label sweep_full): runs `./stride sweep`'s runner on a shipped map and checks
that every cell is decided, J* is drawn for every cell, and no direction's all-phase limit falls below the
floor given (N·s) — the maps of docs/balance.md as a regression guard for the balance work.

    check_full_map.py SWEEP.xml ENGINE OUT_DIR FLOOR_NS"""
import json
import os
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.dirname(os.path.dirname(HERE))


def main(sweep, engine, out, floor):
    command = [sys.executable, os.path.join(REPO, "sim", "sweep", "run_sweep.py"), "--sim", os.environ["STRIDE_SIM"],
               "--jstar", os.environ["STRIDE_JSTAR"], sweep, "--engine", engine, "--out", out, "--no-progress"]
    subprocess.run(command, check=True)
    with open(os.path.join(out, "summary.json")) as f:
        s = json.load(f)
    failures = []
    if not s["model_limit"]["available"]:
        failures.append(f"J* missing: {s['model_limit']['reason']}")
    for c in s["cells"]:
        if c["status"] not in ("bracketed", "above_range"):
            failures.append(f"cell {c['direction_deg']}° {c['pulse_s']} s phase {c['phase_index']}: {c['status']}")
        if c["jstar_Ns"] is None:
            failures.append(f"cell {c['direction_deg']}° {c['pulse_s']} s phase {c['phase_index']}: no J*")
    for a in s["all_phase_limits"]:
        if a["limit_Ns"] is None or a["limit_Ns"] < floor:
            failures.append(f"{a['engine']} {a['direction_deg']}° pulse {a['pulse_s']} s: all-phase limit "
                            f"{a['limit_Ns']} N·s below the floor {floor}")
    for line in failures:
        print("FAIL:", line)
    print(f"{len(s['cells'])} cells, {len(failures)} failure(s)")
    return 1 if failures else 0


if __name__ == "__main__":
    if len(sys.argv) != 5:
        sys.exit(__doc__)
    sys.exit(main(sys.argv[1], sys.argv[2], sys.argv[3], float(sys.argv[4])))
