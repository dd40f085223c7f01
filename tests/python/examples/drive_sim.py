"""Drive the simulation from a Python loop, one control cycle at a time: the robot stands on ODE, the loop
pushes it when the centre of mass has settled and watches the capture point with the model.
Run from the checkout's root:
    python3 tests/python/examples/drive_sim.py
"""
import numpy as np

import stride
import stride.sim

sim = stride.sim.Sim("configs/scenarios/stand.xml", engine="ode")
model = stride.Model("robots/hrp2/hrp2.robot.xml")
omega = np.sqrt(9.81 / model.com(sim.q)[2])  # of the linear inverted pendulum

pushed_at = None
largest = 0.0
while sim.time < 1.0 - 1e-9:
    result = sim.step()
    if result["status"] != "Solved":
        print(f"t = {result['time']:.3f} s: {result['status']} ({result['message']})")
    com, com_velocity = model.com(sim.q), model.com_jacobian(sim.q) @ sim.v
    capture_point = com[:2] + com_velocity[:2] / omega
    if pushed_at is None and sim.time >= 0.2 - 1e-9:
        sim.apply_push("torso", [5.0, 0.0, 0.0], duration=0.1)  # from now on
        pushed_at = sim.time
    if pushed_at is not None:
        largest = max(largest, capture_point[0] - com[0])

print(f"{sim.cycles} cycles; pushed at {pushed_at:.3f} s; the capture point led the CoM by up to "
      f"{1000 * largest:.1f} mm; feet in contact: {sim.feet_in_contact}")
