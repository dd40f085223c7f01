"""A figure of one's own from a run's log: the centre of mass and the knee torques of the robot standing on
ODE, pushed at 0.2 s. Run from the checkout's root:
    python3 tests/python/examples/plot_log.py [OUT_DIR]
"""
import pathlib
import sys

import matplotlib

matplotlib.use("Agg")  # files only, no window
import matplotlib.pyplot as plt  # noqa: E402

import stride.sim  # noqa: E402

out = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else "out/plot_log")
push = stride.sim.Push(time=0.2, body="torso", impulse=[3.0, 0.0, 0.0], duration=0.1)
run = stride.sim.run("configs/scenarios/stand.xml", engine="ode", pushes=[push], overrides={"duration": 0.8},
                     out_dir=out)
log = run.log  # a pandas DataFrame, one row per control cycle; run.columns says what each column is

fig, (top, bottom) = plt.subplots(2, 1, sharex=True, figsize=(7, 5))
top.plot(log["time"], 1000 * (log["com_x"] - log["com_x"].iloc[0]), label="CoM x")
top.axvspan(push.time, push.time + push.duration, color="0.9", label="push")
top.set_ylabel("mm")
top.legend()
for column in ["tau_RLEG_JOINT3", "tau_LLEG_JOINT3"]:  # the knees of HRP-2
    bottom.plot(log["time"], log[column], label=column)
bottom.set_xlabel("t [s]")
bottom.set_ylabel("N m")
bottom.legend()
fig.savefig(out / "com_and_knees.png", dpi=100)
print(f"wrote {out / 'com_and_knees.png'} ({len(log)} cycles)")
