#!/usr/bin/python3
"""Can the legs land where the walking preview may place a foot? The footstep box of a hierarchy's
point_mass_preview (eq. 12: x along the previous foot in [step_x_min, step_x_max], lateral distance in
[step_lateral_min, step_lateral_max]) checked against the robot's kinematics (docs/balance.md, "Wider
landing regions").

usage: landing_reach.py HIERARCHY.xml [--fractions F ...] [--check-fraction F] [--figure FIGURE.png]

A landing place (x, lateral) of the left sole, relative to the right sole, is reachable at CoM fraction s
when a configuration within the joint limits has both soles flat on the ground at their places, the torso
upright (roll and pitch) and the CoM at the preview's height above the point s of the way from the right
sole to the left one (s = 0: still over the old foot, as at a touchdown that comes early; 0.5: centred).
Prints, per fraction, the corners and edge midpoints of the box and the largest IK residual at each;
exit 1 when a point of the box is not reachable at --check-fraction (default 0.15), 0 when all are.
"""
import argparse
import sys
from pathlib import Path

import numpy as np

import stride
from stride.kinematics import Placement, solve

REACHED = 1e-3  # m / rad: a residual below this is a configuration, above it the legs fall short


def preview_box(controller):
    """The first point_mass_preview's footstep box and CoM height (0 = measured at the first cycle)."""
    name = next((c for c in controller.components() if controller.type_of(c) == "point_mass_preview"), None)
    if name is None:
        raise SystemExit("landing_reach.py: the hierarchy has no point_mass_preview component")
    value = lambda p: float(controller.parameter(name, p))  # noqa: E731
    return (value("step_x_min"), value("step_x_max"), value("step_lateral_min"), value("step_lateral_max"),
            value("com_height"))


def landing_residual(model, x, lateral, fraction, com_height):
    """The IK residual of landing the left sole at (x, lateral) from the right sole at the origin."""
    flat = np.eye(3)
    return solve(model, [Placement("r_sole", [0.0, 0.0, 0.0], flat), Placement("l_sole", [x, lateral, 0.0], flat),
                         Placement("torso", rotation=flat, axes="xy")],
                 com=[fraction * x, fraction * lateral, com_height]).residual


def box_points(x_min, x_max, lateral_min, lateral_max):
    """The corners and edge midpoints of the box."""
    xs, ls = (x_min, 0.5 * (x_min + x_max), x_max), (lateral_min, 0.5 * (lateral_min + lateral_max), lateral_max)
    return [(x, y) for x in xs for y in ls if not (x == xs[1] and y == ls[1])]


def load(hierarchy):
    controller = stride.Controller(str(hierarchy))
    model = stride.Model(str(controller.parameter("robot", "description")))
    x_min, x_max, l_min, l_max, height = preview_box(controller)
    if height == 0.0:
        height = float(model.com(next(iter(model.postures.values())))[2])
    return model, (x_min, x_max, l_min, l_max), height


def draw(model, box, height, fractions, figure):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    xs, ls = np.arange(-0.5, 0.5001, 0.05), np.arange(0.15, 0.4501, 0.05)
    fig, axes = plt.subplots(1, len(fractions), figsize=(4.2 * len(fractions), 3.6), sharey=True)
    for ax, fraction in zip(np.atleast_1d(axes), fractions):
        residual = np.array([[landing_residual(model, x, y, fraction, height) for x in xs] for y in ls])
        ax.pcolormesh(xs, ls, residual < REACHED, cmap="Greens", vmin=0, vmax=1.6, shading="nearest")
        x_min, x_max, l_min, l_max = box
        ax.add_patch(plt.Rectangle((x_min, l_min), x_max - x_min, l_max - l_min, fill=False, lw=2, ec="k"))
        ax.add_patch(plt.Rectangle((-0.2, 0.19), 0.4, 0.11, fill=False, lw=1.5, ec="tab:red", ls="--"))
        ax.set_title(f"CoM {fraction:g} of the way to the new foot")
        ax.set_xlabel("step x [m]")
    np.atleast_1d(axes)[0].set_ylabel("lateral distance [m]")
    fig.suptitle("left sole landing places the legs reach (green); box of the hierarchy (black), the paper's "
                 "(red, dashed)", fontsize=9)
    fig.tight_layout()
    fig.savefig(figure, dpi=110)


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("hierarchy", type=Path)
    parser.add_argument("--fractions", type=float, nargs="+", default=[0.0, 0.15, 0.5])
    parser.add_argument("--check-fraction", type=float, default=0.15)
    parser.add_argument("--figure", type=Path)
    args = parser.parse_args(argv)
    model, box, height = load(args.hierarchy)
    print(f"box x [{box[0]:g}, {box[1]:g}] m, lateral [{box[2]:g}, {box[3]:g}] m, CoM height {height:.4f} m")
    unreachable = []
    for fraction in sorted(set(args.fractions) | {args.check_fraction}):
        row = []
        for x, y in box_points(*box):
            residual = landing_residual(model, x, y, fraction, height)
            row.append(f"({x:+.3f}, {y:.3f}) {residual:.1e}")
            if fraction == args.check_fraction and residual >= REACHED:
                unreachable.append((x, y))
        print(f"s = {fraction:g}: " + "  ".join(row))
    if args.figure:
        draw(model, box, height, args.fractions, args.figure)
    if unreachable:
        print(f"not reachable at s = {args.check_fraction:g}: {unreachable}")
        return 1
    print(f"every point of the box is reachable at s = {args.check_fraction:g}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
