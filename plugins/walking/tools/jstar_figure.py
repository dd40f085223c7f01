#!/usr/bin/python3
"""J* against the phase of the gait, one panel per pulse, from the OUT.csv of stride-jstar.

usage: jstar_figure.py OUT.csv FIGURE.png START_TIME CYCLE_START
  START_TIME   the schedule's start_time (scenario time, s); CYCLE_START: schedule time of the cycle shown
"""
import csv
import sys
from collections import defaultdict

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt


def main(path, figure, start_time, cycle_start):
    series = defaultdict(list)
    for row in csv.DictReader(open(path)):
        phase = float(row["time_s"]) - start_time - cycle_start
        series[(float(row["pulse_s"]), int(round(float(row["direction_deg"]))))].append((phase, float(row["jstar_Ns"])))
    pulses = sorted({p for p, _ in series})
    fig, axes = plt.subplots(1, len(pulses), figsize=(5 * len(pulses), 4), sharey=True)
    for ax, pulse in zip(axes, pulses):
        for (p, d), points in sorted(series.items()):
            if p != pulse or d not in (0, 45, 90, 270):
                continue
            points.sort()
            ax.plot([x for x, _ in points], [y for _, y in points], label=f"{d}°")
        for touchdown in (0.1, 0.9):  # touchdowns of the cycle (schedule time 0.9 + 0.8 k)
            ax.axvspan(touchdown, touchdown + 0.1, color="0.9")
            ax.axvspan(touchdown - 0.05, touchdown, color="0.75")
        ax.set_title("impulse" if pulse == 0 else f"pulse {pulse:g} s")
        ax.set_xlabel("time in the gait cycle [s]")
        ax.grid(True, alpha=0.3)
    axes[0].set_ylabel("J* [N·s]")
    axes[0].legend(title="direction")
    fig.suptitle("J* walking in place (light grey: double support, dark grey: touchdown freeze)", fontsize=10)
    fig.tight_layout()
    fig.savefig(figure, dpi=110)


if __name__ == "__main__":
    if len(sys.argv) != 5:
        sys.exit(__doc__)
    main(sys.argv[1], sys.argv[2], float(sys.argv[3]), float(sys.argv[4]))
