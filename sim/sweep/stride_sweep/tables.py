"""tables.md of a sweep: per variant, engine, body and pulse, a direction × phase table of the limit each
cell survived, with J* and the ratio J / J* when the model limit is known — the form docs/balance.md
quotes; then per variant and engine the runs whose worst cycle took the most active-set changes."""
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
    lines += _most_changes_lines(summary.get("most_changes", []))
    return "\n".join(lines) + "\n"


def _most_changes_lines(groups):
    """The runs whose worst cycle took the most active-set changes, per variant and engine."""
    lines = []
    for g in groups:
        lines += [f"## Most active-set changes in one cycle: {g['variant']}, {g['engine']}", "",
                  "| changes | at [s] | unsolved cycles | body | dir | pulse [s] | push at [s] | J [N·s] | survived |",
                  "|---|---|---|---|---|---|---|---|---|"]
        for r in g["runs"]:
            at = "" if r["changes_max_time_s"] is None else f"{r['changes_max_time_s']:g}"
            unsolved = "" if r["unsolved_cycles"] is None else str(r["unsolved_cycles"])
            lines.append(f"| {r['changes_max']} | {at} | {unsolved} | {r['body']} | {r['direction_deg']:g}° | "
                         f"{r['pulse_s']:g} | {r['push_time_s']:g} | {r['magnitude_Ns']:g} | "
                         f"{'yes' if r['survived'] else 'no'} |")
        lines.append("")
    return lines


def write_tables(summary, path):
    with open(path, "w") as f:
        f.write(tables_markdown(summary))
    return path
