"""tables.md of a sweep: per variant, engine, body and pulse, a direction × phase table of the limit each
cell survived, with J* and the ratio J / J* when the model limit is known — the form docs/balance.md
quotes."""
from collections import defaultdict


def _cell_text(e):
    if e["survived_Ns"] is None:
        limit = f"<{e['fell_Ns']:g}"
    else:
        limit = f"{e['survived_Ns']:g}" + ("+" if e["status"] == "above_range" else "")
    if e["jstar_Ns"] is None:
        return limit
    ratio = "" if e["ratio_to_jstar"] is None else f" ({e['ratio_to_jstar']:.2f})"
    return f"{limit} / {e['jstar_Ns']:.1f}{ratio}"


def tables_markdown(summary):
    groups = defaultdict(list)
    for e in summary["cells"]:
        groups[(e["variant"], e["engine"], e["body"], e["pulse_s"])].append(e)
    times = summary["axes"]["phases"]["push_times_s"]
    have_jstar = summary["model_limit"]["available"]
    lines = [f"# {summary['sweep']}: the largest impulse survived per cell [N·s]", "",
             "Each entry: the cell's limit (`+`: survived the top of the range; `<x`: fell at the smallest "
             "magnitude tried, x)" + (" / J* (J / J*)." if have_jstar else "; J* not available: "
                                      + str(summary["model_limit"]["reason"])),
             "Columns: push time [s] (scenario time); rows: push direction (degrees from +x towards +y).", ""]
    for (variant, engine, body, pulse), entries in sorted(groups.items()):
        by = {(e["direction_deg"], e["phase_index"]): e for e in entries}
        directions = sorted({e["direction_deg"] for e in entries})
        phases = sorted({e["phase_index"] for e in entries})
        lines += [f"## {variant}, {engine}, {body}, pulse {pulse:g} s", "",
                  "| dir | " + " | ".join(f"{times[i]:g}" for i in phases) + " | all phases |",
                  "|---" * (len(phases) + 2) + "|"]
        for d in directions:
            row = [by[(d, i)] for i in phases if (d, i) in by]
            limits = [e["survived_Ns"] for e in row]
            weakest = "<" if any(x is None for x in limits) else f"{min(limits):g}"
            lines.append(f"| {d:g}° | " + " | ".join(_cell_text(e) for e in row) + f" | {weakest} |")
        lines.append("")
    return "\n".join(lines) + "\n"


def write_tables(summary, path):
    with open(path, "w") as f:
        f.write(tables_markdown(summary))
    return path
