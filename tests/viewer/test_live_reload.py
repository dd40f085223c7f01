#!/usr/bin/python3
"""Hierarchy reload in a live session, in a real browser: walk_in_place (ideal engine) runs live while its
hierarchy file (a copy) is saved twice.

    - a broken file (a parameter that is not a number) is refused: the page shows the controller's message
      with the file and line of the fault, and the robot keeps walking on the old hierarchy (both feet
      leave the ground in turn, the CoM stays up);
    - a valid file (the posture term's stiffness ×10 and the CoP velocity term gone) is taken at the next
      cycle: the page's term list loses the term, the ramp's report is shown, the torque step the switch
      added over the ramp is within the ramp's bound and below the jump of a switch at once, and the robot
      walks on;
    - the session's record holds both verdicts, and its saved scenario reruns the reload: with the same
      ramp the same torque steps, with the <reload>'s ramp set to 0 an added step equal to the jump — both
      with the file the hierarchy includes broken after the session (the scenario reads copies of it).

Usage: test_live_reload.py --sim stride-sim --root SOURCE_DIR [--chromium chromium]
"""

import json
import os
import re
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path[:0] = [HERE, os.path.join(HERE, "..", "..", "sim", "viewer")]
from chromium import Chromium  # noqa: E402
from live_session import arguments, check, LiveSim, copy_configs, write_scenario  # noqa: E402

POSTURE = '<term name="posture" type="joint_pd" kp="10"'
COP_VELOCITY = '<term name="cop_velocity" type="cop_velocity" weight="0.2236"/>'
REPORT = re.compile(r"ramped over (\d+) cycle\(s\), added a torque step of at most ([\d.]+) N·m \(the ramp's bound ([\d.]+), "
                    r"its first cycle ([\d.]+) N·m\); switched at once: ([\d.]+) N·m over the same cycles, ([\d.]+) N·m at the first")


def walks(browser, simulated, timeout=60):
    """Polls the page's rows until the run has advanced `simulated` seconds (a stalled run fails after `timeout`
    seconds of wall clock, whatever the machine's speed): whether each foot left the ground and the lowest CoM
    height."""
    left = right = False
    lowest = float("inf")
    start = now = browser.evaluate("window.strideViewer.state()")["time"]
    deadline = time.monotonic() + timeout
    while now - start < simulated:
        check(time.monotonic() < deadline, f"the run advanced {now - start:.2f} s of its {simulated} s in {timeout} s")
        row = browser.evaluate("window.strideViewer.logRow()")
        left |= row["l_sole_contact"] < 0.5
        right |= row["r_sole_contact"] < 0.5
        lowest = min(lowest, row["com_z"])
        time.sleep(0.03)
        now = browser.evaluate("window.strideViewer.state()")["time"]
    check(left and right and lowest > 0.6, f"the robot did not walk on: left foot lifted {left}, right {right}, CoM down to {lowest:.3f} m")


def wait_events(browser, predicate, what, timeout=20):
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        found = [e for e in browser.evaluate("window.strideViewer.events") if predicate(e)]
        if found:
            return found[-1]
        time.sleep(0.05)
    raise AssertionError(f"no event {what}: {browser.evaluate('window.strideViewer.events')}")


def rerun(sim, saved, folder, ramp):
    path = os.path.join(folder, f"rerun_{ramp}.xml")
    with open(saved) as f:
        text = re.sub(r'(<reload [^>]*ramp=")[^"]*"', rf'\g<1>{ramp}"', f.read())
    with open(path, "w") as f:
        f.write(text)
    result = subprocess.run([sim, path, "--no-plots", "--out", os.path.join(folder, f"rerun_{ramp}")],
                            capture_output=True, text=True)
    check(result.returncode == 0, f"the saved scenario with ramp {ramp} did not run: {result.stderr[-2000:]}")
    found = REPORT.search(result.stdout + result.stderr)
    check(found, f"the rerun with ramp {ramp} reported no torque step:\n{(result.stdout + result.stderr)[-2000:]}")
    return dict(zip(("cycles", "step", "bound", "first", "at_once", "jump"), map(float, found.groups())))


def main():
    args = arguments(log_tool=False)
    with tempfile.TemporaryDirectory(prefix="stride-reload-") as folder:
        configs = copy_configs(args.root, folder)
        scenario = write_scenario(configs, "live_walk", "walk_in_place")
        hierarchy = os.path.join(configs, "hrp2_walking.xml")
        with open(hierarchy) as f:
            original = f.read()
        check(POSTURE in original and COP_VELOCITY in original, "hrp2_walking.xml no longer has the terms this test edits")
        line = original[:original.index(POSTURE)].count("\n") + 1
        run = os.path.join(folder, "live")
        saved = os.path.join(folder, "saved.xml")
        with LiveSim(args.sim, scenario, run, "--engine", "ideal", "--paused", "--duration", "40", "--ramp", "0.2",
                     "--save-scenario", saved) as sim, Chromium(args.chromium) as browser:
            browser.set_viewport(1280, 800)
            browser.open(sim.url)
            check(browser.wait_for("document.body && document.body.dataset.ready", 60) == "true", "the live page did not start")
            browser.evaluate("document.querySelector('footer [data-act=resume]').click()")
            browser.wait_for("window.strideViewer.state() && window.strideViewer.state().time > 1.0", 20)

            with open(hierarchy, "w") as f:
                f.write(original.replace(POSTURE, POSTURE.replace('kp="10"', 'kp="ten"')))
            refused = wait_events(browser, lambda e: e["command"] == "reload" and not e["ok"], "refusing the broken file")
            shown = browser.wait_for("window.strideViewer.reloadText().includes('refused') && window.strideViewer.reloadText()", 10)
            where = f"hrp2_walking.xml:{line}:"
            check(where in refused["message"] and where in shown and "'ten'" in shown,
                  f"the refusal shown is {shown!r} (expected {where} and the value)")
            walks(browser, 2.0)

            with open(hierarchy, "w") as f:
                f.write(original.replace(POSTURE, POSTURE.replace('kp="10"', 'kp="100"')).replace(COP_VELOCITY, ""))
            taken = wait_events(browser, lambda e: e["command"] == "reload" and e["ok"], "taking the valid file")
            report = wait_events(browser, lambda e: e["command"] == "reload" and e.get("torque_step") is not None,
                                 "reporting the ramp")
            step, at_once = report["torque_step"], report["torque_jump"]
            numbers = REPORT.search(report["message"])
            check(numbers, f"the ramp's report reads {report['message']!r}")
            cycles, bound, first, jump = int(numbers.group(1)), float(numbers.group(3)), float(numbers.group(4)), float(numbers.group(6))
            # The ramp's promise: no step of the switch beyond its bound, and 1/n of the jump at its first cycle.
            check(cycles == 40 and step <= bound + 1e-3, f"the ramp added a step of {step} N·m (bound {bound})")
            check(abs(first - jump / cycles) < 1e-3 and first < jump, f"the ramp's first cycle added {first} N·m of the jump {jump}")
            check("torque step the switch added" in browser.wait_for("window.strideViewer.reloadText()", 5),
                  f"the page does not show the ramp's report: {browser.evaluate('window.strideViewer.reloadText()')!r}")
            check(browser.wait_for("!document.querySelector('[data-term=cop_velocity]') && !!document.querySelector('[data-term=posture]')", 10),
                  "the page's terms still list cop_velocity after the reload")
            walks(browser, 2.0)
            check(not browser.exceptions, f"the page threw: {browser.exceptions}")
            check(sim.stop() == 130, f"stride-sim did not stop on SIGINT:\n{sim.output()[-2000:]}")
        with open(os.path.join(run, "summary.json")) as f:
            check(not json.load(f)["fell"], "the robot fell")
        with open(os.path.join(run, "live_commands.jsonl")) as f:
            reloads = [json.loads(x) for x in f if '"reload"' in x]
        check([r["ok"] for r in reloads] == [False, True] and where in reloads[0]["message"],
              f"live_commands.jsonl's reloads: {reloads}")
        # The saved scenario reads the included file as the session read it (a copy beside each hierarchy copy),
        # not as it is now: broken after the session, the reruns below do not notice.
        with open(saved) as f:
            copies = re.findall(r'<include file="([^"]*hrp2_walking_components\.xml)" copy="([^"]*)"', f.read())
        check(len(copies) == 2 and all(os.path.isfile(c) for _, c in copies),
              f"the saved scenario lacks the copies of the included file for the start and the reload: {copies}")
        with open(os.path.join(configs, "hrp2_walking_components.xml"), "w") as f:
            f.write("<stride><robot broken")
        same = rerun(args.sim, saved, folder, 0.2)
        check(abs(same["step"] - step) < 1e-3 and abs(same["at_once"] - at_once) < 1e-3, f"the rerun's steps {same}, the live run's {step}, {at_once}")
        without = rerun(args.sim, saved, folder, 0)
        check(without["cycles"] == 1 and without["step"] == without["jump"] and abs(without["jump"] - jump) < 1e-3,
              f"without the ramp the switch added {without} (the live run's jump {jump})")
    print(f"reload at {taken['time']:.3f} s: refused file shown as {where}; the 0.2 s ramp's switch added at most "
          f"{step:.3f} N·m (bound {bound:.3f}; {first:.3f} N·m at its first cycle); at once over the same cycles {at_once:.3f} N·m, "
          f"{jump:.3f} at the first")


if __name__ == "__main__":
    main()
