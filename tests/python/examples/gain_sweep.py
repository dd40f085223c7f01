"""Sweep the posture stiffness kp of configs/hrp2_stand.xml (a live parameter) and measure the sway of the
centre of mass after a push, on the ideal engine. Run from the checkout's root:
    python3 tests/python/examples/gain_sweep.py [OUT_DIR]
"""
import pathlib
import sys

import stride
import stride.sim

out = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else "out/gain_sweep")

# What the parameter is: its declaration, read from the loaded hierarchy.
controller = stride.Controller("configs/hrp2_stand.xml")
kp = {spec.name: spec for spec in controller.parameters("posture")}["kp"]
print(kp.describe())
assert kp.live, "only live parameters may change while the controller runs"

push = stride.sim.Push(time=0.1, body="torso", impulse=[4.0, 0.0, 0.0], duration=0.1)
for gain in [5.0, 10.0, 20.0, 40.0]:
    run = stride.sim.run("configs/scenarios/stand.xml", engine="ideal", pushes=[push],
                         overrides={"duration": 0.6, "posture.kp": gain, "posture.kd": 2 * gain ** 0.5},
                         out_dir=out / f"kp_{gain:g}")
    com_x = run.log["com_x"]
    sway = (com_x - com_x.iloc[0]).abs().max()
    print(f"kp = {gain:4.0f} 1/s^2: CoM sway {1000 * sway:6.2f} mm, fell: {run.summary['fell']}")
