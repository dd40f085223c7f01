"""One row of runs.csv per finished run: every axis value, the outcome read from stride-sim's summary.json,
and the command that reproduces it."""
import math

from .cells import canonical

AXIS_COLUMNS = ["variant", "engine", "body", "direction_deg", "pulse_s", "phase_index", "magnitude_Ns"]
COLUMNS = AXIS_COLUMNS + [
    "push_time_s", "impulse_x_Ns", "impulse_y_Ns", "delivered_Ns", "duration_s",
    "survived", "fell", "fall_reason", "fall_time_s", "settled", "settle_time_s", "steps_to_recover",
    "max_capture_point_error_m", "peak_cycle_ms", "solve_ms_max", "changes_max", "changes_max_time_s",
    "unsolved_cycles", "wall_s", "run_dir", "command",
]


class SummaryError(Exception):
    """stride-sim's summary.json lacks what the sweep needs (an older stride-sim)."""


def _text(value):
    if value is None:
        return ""
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, float):
        return canonical(value)
    return str(value)


def _norm(vector):
    """The delivered impulse's magnitude (stride-sim reports the vector)."""
    if vector is None:
        return None
    return round(math.sqrt(sum(float(x) ** 2 for x in vector)), 9)


def _unsolved(summary):
    """Cycles the solver did not finish (its cap, its time budget, a bad problem)."""
    counts = summary.get("solver_status")
    if counts is None:
        return None
    return sum(n for status, n in counts.items() if status != "Solved")


def row_key(row):
    return tuple(row[c] for c in AXIS_COLUMNS)


def make_row(run, summary, wall_s, run_dir, command):
    if "survived" not in summary or "recovery" not in summary:
        raise SummaryError("stride-sim's summary.json has no 'survived'/'recovery' (a stride-sim without the "
                           "sweep options: rebuild it)")
    c = run.cell
    recovery = summary.get("recovery") or {}
    pushes = summary.get("pushes") or []
    iterations = summary.get("iterations") or {}
    jx, jy, _ = c.impulse(run.magnitude_Ns)
    values = {
        "variant": c.variant, "engine": c.engine, "body": c.body,
        "direction_deg": canonical(c.direction_deg), "pulse_s": canonical(c.pulse_s),
        "phase_index": str(c.phase_index), "magnitude_Ns": canonical(run.magnitude_Ns),
        "push_time_s": c.push_time_s, "impulse_x_Ns": jx, "impulse_y_Ns": jy,
        "delivered_Ns": _norm(pushes[-1].get("delivered_Ns")) if pushes else None,
        "duration_s": summary.get("duration_s"),
        "survived": bool(summary["survived"]), "fell": summary.get("fell"),
        "fall_reason": summary.get("fall_reason"), "fall_time_s": summary.get("fall_time_s"),
        "settled": recovery.get("settled"), "settle_time_s": recovery.get("settle_time_s"),
        "steps_to_recover": recovery.get("steps_to_recover"),
        "max_capture_point_error_m": recovery.get("max_capture_point_error_m"),
        "peak_cycle_ms": recovery.get("peak_cycle_ms"),
        "solve_ms_max": (summary.get("solve_ms") or {}).get("max"),
        "changes_max": iterations.get("max"), "changes_max_time_s": iterations.get("max_time_s"),
        "unsolved_cycles": _unsolved(summary),
        "wall_s": round(wall_s, 3), "run_dir": run_dir, "command": command,
    }
    return {k: _text(values[k]) for k in COLUMNS}


def survived(row):
    return row["survived"] == "true"
