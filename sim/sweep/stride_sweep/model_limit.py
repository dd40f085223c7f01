"""The model's own limit J* per cell, from stride-jstar's batch form (one call per variant for all cells).

When the tool is absent or fails, the result says so and carries no number: a missing J* is never faked.
"""
import csv
import logging
import os
import subprocess
from dataclasses import dataclass, field

from .cells import canonical
from .xmlfile import SweepFileError, read_xml

log = logging.getLogger("stride.sweep")


@dataclass
class ModelLimits:
    available: bool
    reason: str = None                        # why not, when not available
    values: dict = field(default_factory=dict)  # (variant, direction, pulse, phase_index) -> J* [N·s]
    inputs: dict = field(default_factory=dict)  # variant -> {"hierarchy", "start_time_s"}

    def get(self, cell):
        return self.values.get((cell.variant, canonical(cell.direction_deg), canonical(cell.pulse_s),
                                cell.phase_index))


def scenario_facts(scenario_path):
    """The scenario's hierarchy file and the step schedule's start_time set at t = 0 (None if not set)."""
    root = read_xml(scenario_path)
    controller = root.only_child("controller", required=True)
    hierarchy = controller.path("hierarchy")
    start_time = None
    timeline = root.only_child("timeline")
    for s in (timeline.children if timeline is not None else []):
        if (s.tag == "set" and s.attrs.get("object") == "schedule" and s.attrs.get("parameter") == "start_time"
                and float(s.attrs.get("time", "0")) == 0.0):
            start_time = s.number("value")
    return hierarchy, start_time


def _variant_inputs(spec, variant, hierarchy, start_time):
    for target, value in variant.sets:
        if target == "schedule.start_time":
            start_time = float(value)
    if spec.jstar_start_time_s is not None:
        start_time = spec.jstar_start_time_s
    return {"hierarchy": variant.hierarchy or hierarchy, "start_time_s": start_time}


def compute_model_limits(spec, cells, binary, out_dir):
    if not binary or not os.path.isfile(binary):
        return ModelLimits(False, f"stride-jstar not found ({binary}): J* is missing from this map")
    try:
        hierarchy, start_time = scenario_facts(spec.scenario)
    except SweepFileError as e:
        return ModelLimits(False, f"cannot read the scenario for J*: {e}")
    limits = ModelLimits(True)
    for variant in spec.variants:
        inputs = _variant_inputs(spec, variant, hierarchy, start_time)
        limits.inputs[variant.name] = inputs
        if inputs["start_time_s"] is None:
            return ModelLimits(False, "the schedule's start_time is not set at t = 0 in the scenario: give "
                                      "<model_limit start_time=...> in the sweep file")
        mine = sorted({(canonical(c.direction_deg), canonical(c.pulse_s), c.phase_index, canonical(c.push_time_s))
                       for c in cells if c.variant == variant.name})
        error = _run_variant(variant.name, inputs, mine, binary, out_dir, limits.values)
        if error:
            return ModelLimits(False, error)
    return limits


def _run_variant(variant, inputs, cells, binary, out_dir, values):
    cells_in = os.path.join(out_dir, f"jstar_cells_{variant}.csv")
    cells_out = os.path.join(out_dir, f"jstar_{variant}.csv")
    with open(cells_in, "w", newline="") as f:
        w = csv.writer(f, lineterminator="\n")
        w.writerow(["time_s", "direction_deg", "pulse_s", "phase_index"])
        for direction, pulse, phase, time_s in cells:
            w.writerow([time_s, direction, pulse, phase])
    command = [binary, inputs["hierarchy"], "--start-time", canonical(inputs["start_time_s"]),
               "--cells", cells_in, "--out", cells_out]
    # At stride-jstar's own resolution (0.01 N·s), not the map's: a bisection on the point mass costs
    # milliseconds, and the ratio J / J* should carry only the map's own rounding.
    log.info("J* for variant %s: %s", variant, " ".join(command))
    proc = subprocess.run(command, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, errors="replace")
    if proc.returncode != 0:
        return f"stride-jstar failed (status {proc.returncode}): {proc.stderr.strip()[-2000:]}"
    try:
        with open(cells_out, newline="") as f:
            for row in csv.DictReader(f):
                key = (variant, canonical(row["direction_deg"]), canonical(row["pulse_s"]), int(row["phase_index"]))
                values[key] = float(row["jstar_Ns"])
    except (OSError, KeyError, ValueError) as e:
        return f"stride-jstar's output {cells_out} is unreadable: {e!r}"
    return None
