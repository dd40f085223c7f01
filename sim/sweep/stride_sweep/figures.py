"""Figures of a sweep, drawn from its summary.json alone:

  polar_<variant>_<engine>_<body>.png   all-phase limit per direction, one line per pulse (J* dashed)
  map_<variant>_<engine>_<body>_d<deg>.png   per direction: phase × magnitude, one panel per pulse; every
                                        run (survived ●, fell ×), the cell limit, and J* per phase
  variants_<engine>_<body>.png          with two variants or more: their all-phase limits side by side,
                                        one polar panel per pulse (before / after an extension)
"""
import math
import os
from collections import defaultdict

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.ticker import MaxNLocator  # noqa: E402

JSTAR_MISSING = "J* missing"


def _jstar_note(summary):
    m = summary["model_limit"]
    return None if m["available"] else f"{JSTAR_MISSING}: {m['reason']}"


def _groups(summary):
    groups = defaultdict(list)
    for cell in summary["cells"]:
        groups[(cell["variant"], cell["engine"], cell["body"])].append(cell)
    return groups


def _polar_limits(ax, rows, color, label, jstar_label, jstar_width=None):
    """One closed line of all-phase limits over the directions of `rows`, and J* dashed when known."""
    rows = sorted(rows, key=lambda a: a["direction_deg"])
    theta = [math.radians(a["direction_deg"]) for a in rows]
    radius = [a["limit_Ns"] if a["limit_Ns"] is not None else 0.0 for a in rows]
    ax.plot(theta + theta[:1], radius + radius[:1], "o-", color=color, label=label)
    if all(a["jstar_min_Ns"] is not None for a in rows):
        js = [a["jstar_min_Ns"] for a in rows]
        ax.plot(theta + theta[:1], js + js[:1], "--", color=color, label=jstar_label,
                **({"lw": jstar_width} if jstar_width else {}))


def _polar_axes(ax):
    ax.yaxis.set_major_locator(MaxNLocator(5))  # a few radial labels, away from the 0° spoke
    ax.set_rlabel_position(67.5)
    ax.set_ylim(bottom=0.0)  # radius 0 at the centre: the directions compare as lengths


def _save(fig, summary, path):
    note = _jstar_note(summary)
    if note:
        fig.text(0.5, 0.01, note, ha="center", fontsize=7, color="tab:red", wrap=True)
    fig.savefig(path, dpi=110, bbox_inches="tight")
    plt.close(fig)


def polar_figure(summary, variant, engine, body, path):
    limits = [a for a in summary["all_phase_limits"]
              if (a["variant"], a["engine"], a["body"]) == (variant, engine, body)]
    fig = plt.figure(figsize=(6.4, 6.4))
    ax = fig.add_subplot(projection="polar")
    for k, pulse in enumerate(sorted({a["pulse_s"] for a in limits})):
        _polar_limits(ax, [a for a in limits if a["pulse_s"] == pulse], f"C{k}", f"pulse {pulse:g} s",
                      f"J* (pulse {pulse:g} s)")
    _polar_axes(ax)
    ax.set_title(f"{summary['sweep']}: impulse survived at every phase [N·s]\n{variant}, {engine}, push on {body}",
                 fontsize=10)
    ax.legend(loc="lower left", bbox_to_anchor=(-0.12, -0.14), fontsize=8)
    _save(fig, summary, path)


def variants_figure(summary, engine, body, path):
    limits = [a for a in summary["all_phase_limits"] if (a["engine"], a["body"]) == (engine, body)]
    present = {a["variant"] for a in limits}
    variants = [v for v in summary["axes"]["variants"] if v in present]  # the sweep file's order
    pulses = sorted({a["pulse_s"] for a in limits})
    fig = plt.figure(figsize=(5.6 * len(pulses), 5.8))
    for k, pulse in enumerate(pulses):
        ax = fig.add_subplot(1, len(pulses), k + 1, projection="polar")
        for j, variant in enumerate(variants):
            _polar_limits(ax, [a for a in limits if a["pulse_s"] == pulse and a["variant"] == variant], f"C{j}",
                          variant, f"J* ({variant})", jstar_width=1)
        _polar_axes(ax)
        ax.set_title(f"pulse {pulse:g} s", fontsize=10)
    # One legend for the panels, below them: with several variants a legend inside a panel hides its lines.
    handles, labels = ax.get_legend_handles_labels()
    fig.legend(handles, labels, loc="upper center", bbox_to_anchor=(0.5, 0.02), ncol=min(len(handles), 4),
               fontsize=8)
    fig.suptitle(f"{summary['sweep']}: impulse survived at every phase [N·s], {engine}, push on {body}", fontsize=11)
    _save(fig, summary, path)


def _map_panel(ax, cells, summary, pulse):
    cells = sorted(cells, key=lambda c: c["phase_index"])
    for c in cells:
        for magnitude, survived in c["tried"]:
            ax.plot(c["push_time_s"], magnitude, "o" if survived else "x",
                    color="tab:green" if survived else "tab:red", markersize=4)
    times = [c["push_time_s"] for c in cells]
    ax.step(times, [c["survived_Ns"] if c["survived_Ns"] is not None else float("nan") for c in cells],
            where="mid", color="black", linewidth=1.2, label="limit (largest survived)")
    if summary["model_limit"]["available"]:
        ax.plot(times, [c["jstar_Ns"] if c["jstar_Ns"] is not None else float("nan") for c in cells],
                "s--", color="tab:blue", markersize=3, label="model limit J*")
    else:
        ax.text(0.98, 0.97, JSTAR_MISSING, transform=ax.transAxes, ha="right", va="top", color="tab:red")
    tried = [m for c in cells for m, _ in c["tried"]] + [c["jstar_Ns"] or 0 for c in cells]
    ax.set_ylim(0, 1.25 * max(tried + [1.0]))  # room above the runs for the legend
    ax.set_title(f"pulse {pulse:g} s", fontsize=9)
    ax.set_xlabel("push time [s] (phase of the gait cycle)")
    ax.set_ylabel("impulse [N·s]")
    ax.grid(alpha=0.3)


def map_figure(summary, variant, engine, body, direction, cells, path):
    pulses = sorted({c["pulse_s"] for c in cells})
    fig, axes = plt.subplots(1, len(pulses), figsize=(4.2 * len(pulses), 4.0), squeeze=False, sharey=True)
    for ax, pulse in zip(axes[0], pulses):
        _map_panel(ax, [c for c in cells if c["pulse_s"] == pulse], summary, pulse)
    axes[0][0].legend(fontsize=7, loc="upper left")
    fig.suptitle(f"{summary['sweep']}: push towards {direction:g}° ({variant}, {engine}, on {body}); "
                 "● survived  × fell", fontsize=10)
    note = _jstar_note(summary)
    if note:
        fig.text(0.5, -0.02, note, ha="center", fontsize=7, color="tab:red")
    fig.tight_layout()
    fig.savefig(path, dpi=110, bbox_inches="tight")
    plt.close(fig)


def write_figures(summary, out_dir):
    """Returns the paths written."""
    written = []
    for (variant, engine, body), cells in sorted(_groups(summary).items()):
        stem = f"{variant}_{engine}_{body}"
        path = os.path.join(out_dir, f"polar_{stem}.png")
        polar_figure(summary, variant, engine, body, path)
        written.append(path)
        by_direction = defaultdict(list)
        for c in cells:
            by_direction[c["direction_deg"]].append(c)
        for direction, dcells in sorted(by_direction.items()):
            path = os.path.join(out_dir, f"map_{stem}_d{direction:g}.png")
            map_figure(summary, variant, engine, body, direction, dcells, path)
            written.append(path)
    by_setup = defaultdict(set)
    for (variant, engine, body) in _groups(summary):
        by_setup[(engine, body)].add(variant)
    for (engine, body), variants in sorted(by_setup.items()):
        if len(variants) > 1:
            path = os.path.join(out_dir, f"variants_{engine}_{body}.png")
            variants_figure(summary, engine, body, path)
            written.append(path)
    return written
