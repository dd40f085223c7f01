"""summary.json of a sweep: per cell its limit (and J*, the ratio), per direction and pulse the all-phase
limit, and the definitions the numbers rest on."""
import json
import math
import os
from collections import defaultdict

from .cells import canonical

CELL_LIMIT_DEFINITION = (
    "A cell is a (variant, engine, body, direction, pulse, phase). Its limit survived_Ns is the largest "
    "magnitude that survived with every smaller magnitude tried in that cell surviving too (grid), or the "
    "lower end of the final bisection bracket (bisection: survived_Ns survived, fell_Ns fell, no wider than "
    "the resolution; it assumes survival is monotonic in the magnitude). status: bracketed, above_range (the "
    "largest magnitude survived: a lower bound), below_range (the smallest magnitude tried fell: survived_Ns "
    "null). The all-phase limit of a direction and pulse is the smallest cell limit over the phases (a "
    "below_range phase makes it null).")


def _number(text):
    return float(text) if text not in ("", None) else None


def cell_entry(search, rows, limits):
    c, limit = search.cell, search.limit()
    jstar = limits.get(c) if limits.available else None
    ratio = None
    if jstar is not None and limit.survived_Ns is not None and jstar > 0:
        ratio = round(limit.survived_Ns / jstar, 6)
    return {
        "variant": c.variant, "engine": c.engine, "body": c.body, "direction_deg": c.direction_deg,
        "pulse_s": c.pulse_s, "phase_index": c.phase_index, "push_time_s": c.push_time_s,
        "status": limit.status, "survived_Ns": limit.survived_Ns, "fell_Ns": limit.fell_Ns,
        "runs": len(rows), "jstar_Ns": jstar, "ratio_to_jstar": ratio,
        "tried": sorted(([_number(r["magnitude_Ns"]), r["survived"] == "true"] for r in rows)),
    }


def all_phase_limits(cells):
    groups = defaultdict(list)
    for e in cells:
        groups[(e["variant"], e["engine"], e["body"], e["pulse_s"], e["direction_deg"])].append(e)
    out = []
    for (variant, engine, body, pulse, direction), entries in sorted(groups.items()):
        weakest = min(entries, key=lambda e: -math.inf if e["survived_Ns"] is None else e["survived_Ns"])
        jstars = [e["jstar_Ns"] for e in entries]
        out.append({
            "variant": variant, "engine": engine, "body": body, "pulse_s": pulse, "direction_deg": direction,
            "limit_Ns": weakest["survived_Ns"], "weakest_phase_index": weakest["phase_index"],
            "weakest_push_time_s": weakest["push_time_s"],
            "lower_bound_only": all(e["status"] == "above_range" for e in entries),
            "jstar_min_Ns": min(jstars) if all(j is not None for j in jstars) else None,
        })
    return out


MOST_CHANGES_LISTED = 10


def most_changes(rows):
    """Per variant and engine, the MOST_CHANGES_LISTED runs whose worst cycle took the most active-set changes
    (the work of the solver, which unlike the runs' wall-clock times does not depend on the machine's load),
    most first; runs of a stride-sim that does not report them are left out."""
    groups = defaultdict(list)
    for r in rows:
        if r.get("changes_max", "") != "":
            groups[(r["variant"], r["engine"])].append(r)
    out = []
    for (variant, engine), runs in sorted(groups.items()):
        runs.sort(key=lambda r: (-int(r["changes_max"]), r["body"], float(r["direction_deg"]), float(r["pulse_s"]),
                                 int(r["phase_index"]), float(r["magnitude_Ns"])))
        out.append({"variant": variant, "engine": engine, "runs": [{
            "body": r["body"], "direction_deg": float(r["direction_deg"]), "pulse_s": float(r["pulse_s"]),
            "push_time_s": float(r["push_time_s"]), "magnitude_Ns": float(r["magnitude_Ns"]),
            "survived": r["survived"] == "true", "changes_max": int(r["changes_max"]),
            "changes_max_time_s": _number(r["changes_max_time_s"]),
            "unsolved_cycles": int(r["unsolved_cycles"]) if r["unsolved_cycles"] != "" else None,
            "command": r["command"]} for r in runs[:MOST_CHANGES_LISTED]]})
    return out


def survival_definition(rows):
    """stride-sim's own definition, from the first run's summary.json (every run uses the same binary)."""
    for row in rows:
        path = os.path.join(row["_out_dir"], row["run_dir"], "summary.json")
        try:
            with open(path) as f:
                return json.load(f).get("survival_definition")
        except (OSError, ValueError):
            continue
    return None


def write_summary(path, spec, searches, rows_by_cell, limits, counts, out_dir):
    cells = [cell_entry(s, rows_by_cell.get(s.cell.key(), []), limits) for s in searches]
    first_rows = [dict(r, _out_dir=out_dir) for rows in rows_by_cell.values() for r in rows[:1]]
    summary = {
        "sweep": spec.name, "sweep_file": spec.file, "scenario": spec.scenario,
        "runs": counts,
        "survival_definition": survival_definition(first_rows),
        "cell_limit_definition": CELL_LIMIT_DEFINITION,
        "axes": {
            "variants": [v.name for v in spec.variants], "engines": list(spec.engines),
            "bodies": list(spec.bodies), "directions_deg": list(spec.directions_deg),
            "pulses_s": list(spec.pulses_s),
            "phases": {"origin_s": spec.phases.origin, "cycle_s": spec.phases.cycle, "count": spec.phases.count,
                       "push_times_s": [spec.phases.time(i) for i in range(spec.phases.count)]},
            "magnitude": ({"grid_Ns": list(spec.magnitudes.values)} if not spec.magnitudes.bisect else
                          {"bisection_low_Ns": spec.magnitudes.low, "bisection_high_Ns": spec.magnitudes.high,
                           "resolution_Ns": spec.magnitudes.resolution}),
            "run_length": "push time + pulse + after_push (%s s) + settle_window (%s s)"
                          % (canonical(spec.after_push_s), canonical(spec.settle_window_s)),
        },
        "model_limit": {"available": limits.available, "reason": limits.reason, "tool": "stride-jstar",
                        "inputs": limits.inputs or None},
        "all_phase_limits": all_phase_limits(cells),
        "most_changes": most_changes([r for rows in rows_by_cell.values() for r in rows]),
        "cells": cells,
    }
    tmp = path + ".tmp"
    with open(tmp, "w") as f:
        json.dump(summary, f, indent=1)
        f.write("\n")
    os.replace(tmp, path)
    return summary
