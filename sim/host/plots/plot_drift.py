#!/usr/bin/env python3
"""Where runs of stride-sim stand over time: plot_drift.py OUT.png LABEL=RUN_DIR [LABEL=RUN_DIR ...]

One panel per axis (x, y): the CoM averaged over the scenario's drift window (one gait cycle, from
summary.json), against time, relative to where it started — a walk away from the place shows as a trend,
the sway over the support foot does not. Each run's final `com_drift_m` and `feet_drift_m` go in its label.
"""
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from plot_run import read_log  # noqa: E402


def window_mean(values, n):
    """Running mean over the last n samples (fewer at the start)."""
    out, acc = [], 0.0
    for i, v in enumerate(values):
        acc += v
        if i >= n:
            acc -= values[i - n]
        out.append(acc / min(i + 1, n))
    return out


def main(argv):
    if len(argv) < 3 or any('=' not in a for a in argv[2:]):
        print(__doc__)
        return 2
    fig, axes = plt.subplots(2, 1, figsize=(9, 6), sharex=True)
    for spec in argv[2:]:
        label, run = spec.split('=', 1)
        _, num = read_log(run)
        with open(os.path.join(run, 'summary.json')) as f:
            summary = json.load(f)
        t = num('time')
        n = max(1, round(summary['drift_window_s'] / summary['control_period_s']))
        text = '%s (CoM %.1f cm, feet %.1f cm)' % (label, 100 * summary['com_drift_m'], 100 * summary['feet_drift_m'])
        for ax, axis in zip(axes, 'xy'):
            c = num('com_' + axis)
            m = window_mean(c, n)
            ax.plot(t[2 * n:], [100 * (v - c[0]) for v in m[2 * n:]], label=text)  # from the second full window
    for ax, axis in zip(axes, 'xy'):
        ax.set_ylabel('CoM %s, gait-cycle mean − start [cm]' % axis)
        ax.grid(True, alpha=0.3)
    axes[1].set_xlabel('time [s]')
    axes[0].legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(argv[1], dpi=110)
    print('wrote', argv[1])
    return 0


if __name__ == '__main__':
    sys.exit(main(sys.argv))
