#!/usr/bin/python3
"""Where does the right hand end, for targets all around the robot? A map of the hand's error at the end of
configs/scenarios/reach_target.xml (one target held for 10 s: the robot walks toward it, then steps in
place) on a grid of targets, on both engines (docs/balance.md, "Hand accuracy").

usage: hand_accuracy.py [--engines ode,ideal] [--x X ...] [--y Y ...] [--z Z ...] [--window S] [--jobs N]
                        [--set OBJECT.PARAMETER=VALUE ...] [--out DIR] [--scenario FILE]

Per target and engine: the largest and the mean hand error over the last --window seconds (default 2: two
steps and more, so the gait's sway is in it) and at the end, whether the robot fell. Writes DIR/results.csv
and DIR/hand_accuracy.png (one panel per height and engine, each target coloured by its largest error over
the window) and prints a line per run. Runs go through stride.sim.run on threads (the simulation releases
the GIL), --jobs at a time (default: the cores this process may use); --set changes a parameter at t = 0
in every run (as stride-sim --set), e.g. posture.weight=0.1.
"""
import argparse
import concurrent.futures as cf
import csv
import os
import sys
import time
from pathlib import Path

import numpy as np

import stride.sim

ROOT = Path(__file__).resolve().parents[3]
DEFAULT_SCENARIO = ROOT / "configs" / "scenarios" / "reach_target.xml"
FIELDS = ["engine", "x", "y", "z", "fell", "window_max_m", "window_mean_m", "final_m"]


def window_errors(log, window):
    """Largest and mean hand error over the last `window` seconds of a run's log, and its last value."""
    end = log["time"].iloc[-1]
    late = log["hand_error"][log["time"] > end - window - 1e-9]
    return float(late.max()), float(late.mean()), float(log["hand_error"].iloc[-1])


def run_one(scenario, engine, target, window, out_dir, sets):
    """One run with the hand target at `target` and the parameters `sets`: a results row."""
    x, y, z = target
    run = stride.sim.run(scenario, engine=engine, overrides={**sets, "hand.target": f"{x} {y} {z}"},
                         out_dir=out_dir / f"{engine}_{x:+.2f}_{y:+.2f}_{z:.2f}")
    worst, mean, final = window_errors(run.log, window)
    return {"engine": engine, "x": x, "y": y, "z": z, "fell": bool(run.summary["fell"]),
            "window_max_m": worst, "window_mean_m": mean, "final_m": final}


def draw(rows, path, window, title):
    """One panel per height (rows) and engine (columns): each target a disc coloured by its largest error."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.colors import LogNorm

    engines = sorted({r["engine"] for r in rows})
    heights = sorted({r["z"] for r in rows})
    fig, axes = plt.subplots(len(heights), len(engines), figsize=(4.6 * len(engines), 3.9 * len(heights)),
                             squeeze=False, sharex=True, sharey=True)
    norm = LogNorm(vmin=1e-3, vmax=0.1)
    for i, z in enumerate(heights):
        for j, engine in enumerate(engines):
            ax = axes[i][j]
            cell = [r for r in rows if r["z"] == z and r["engine"] == engine]
            ok = [r for r in cell if not r["fell"]]
            sc = ax.scatter([r["x"] for r in ok], [r["y"] for r in ok], c=[max(r["window_max_m"], 1e-3) for r in ok],
                            cmap="viridis_r", norm=norm, s=160, edgecolors="k")
            for r in ok:
                ax.annotate(f"{1000 * r['window_max_m']:.1f}", (r["x"], r["y"]), textcoords="offset points",
                            xytext=(0, 9), ha="center", fontsize=7)
            fell = [r for r in cell if r["fell"]]
            ax.scatter([r["x"] for r in fell], [r["y"] for r in fell], marker="x", c="r", s=60, label="fell")
            ax.plot([0.0], [0.0], marker="^", c="0.4", ms=9)  # the robot's start, facing +x
            ax.set_title(f"{engine}, target z = {z:.2f} m")
            ax.margins(0.12)
            ax.grid(alpha=0.3)
            if i == len(heights) - 1:
                ax.set_xlabel("target x [m]")
            if j == 0:
                ax.set_ylabel("target y [m]")
    fig.colorbar(sc, ax=axes, shrink=0.5, label=f"largest hand error over the last {window:g} s [m] (mm on each disc)")
    fig.suptitle(title)
    fig.savefig(path, dpi=110)
    plt.close(fig)


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--engines", default="ideal,ode")
    p.add_argument("--x", type=float, nargs="+", default=[0.3, 0.6, 0.9, 1.2])
    p.add_argument("--y", type=float, nargs="+", default=[-0.8, -0.5, -0.2, 0.1])
    p.add_argument("--z", type=float, nargs="+", default=[0.7, 0.9, 1.1])
    p.add_argument("--window", type=float, default=2.0, help="seconds at the end the errors are taken over")
    p.add_argument("--jobs", type=int, default=len(os.sched_getaffinity(0)))
    p.add_argument("--set", action="append", default=[], metavar="OBJECT.PARAMETER=VALUE")
    p.add_argument("--out", type=Path, default=ROOT / "out" / "hand_accuracy")
    p.add_argument("--scenario", type=Path, default=DEFAULT_SCENARIO)
    a = p.parse_args(argv)
    engines = [e for e in a.engines.split(",") if e]
    if not engines or any(e not in ("ode", "ideal") for e in engines):
        p.error(f"--engines: expected ode and/or ideal, got '{a.engines}'")
    if a.window <= 0.0:
        p.error(f"--window must be > 0, got {a.window}")
    sets = {}
    for item in a.set:
        name, sep, value = item.partition("=")
        if not sep or "." not in name:
            p.error(f"--set '{item}': expected OBJECT.PARAMETER=VALUE")
        sets[name] = value
    a.out.mkdir(parents=True, exist_ok=True)
    tasks = [(e, (x, y, z)) for z in a.z for y in a.y for x in a.x for e in engines]
    rows, start = [], time.monotonic()
    with cf.ThreadPoolExecutor(max_workers=max(1, a.jobs)) as pool:
        futures = [pool.submit(run_one, a.scenario, e, t, a.window, a.out / "runs", sets) for e, t in tasks]
        for k, f in enumerate(cf.as_completed(futures), 1):
            r = f.result()
            rows.append(r)
            left = (time.monotonic() - start) / k * (len(tasks) - k)
            print(f"[{k}/{len(tasks)}, ~{left:.0f} s left] {r['engine']:5s} target ({r['x']:+.2f}, {r['y']:+.2f}, "
                  f"{r['z']:.2f}): {'fell' if r['fell'] else 'stands'}, last {a.window:g} s max "
                  f"{100 * r['window_max_m']:.2f} cm, mean {100 * r['window_mean_m']:.2f} cm, end "
                  f"{100 * r['final_m']:.2f} cm", flush=True)
    rows.sort(key=lambda r: (r["engine"], r["z"], r["y"], r["x"]))
    with open(a.out / "results.csv", "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=FIELDS)
        w.writeheader()
        w.writerows(rows)
    title = f"Right hand target held 10 s ({a.scenario.name}): where the hand ends"
    draw(rows, a.out / "hand_accuracy.png", a.window, title + "".join(f", {k}={v}" for k, v in sets.items()))
    for e in engines:
        worst = np.array([r["window_max_m"] for r in rows if r["engine"] == e and not r["fell"]])
        print(f"{e}: {len(worst)} targets stand; largest error over the window below 1 cm for {np.sum(worst < 0.01)},"
              f" median {100 * np.median(worst):.2f} cm, worst {100 * worst.max():.2f} cm")
    print(f"wrote {a.out / 'results.csv'} and {a.out / 'hand_accuracy.png'}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
