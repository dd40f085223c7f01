#!/usr/bin/python3
"""The frame-rate probe (sim/viewer/frame_rate.py, `./stride view RUN --frame-rate`) on a short run:

    - it reports the page's rows and load time, the renderer and the quality the page chose, and for the run
      paused and playing a positive frame rate with the CPU per frame of the GPU process and the renderer
      (what it exists to tell apart); --quality high is the quality reported;
    - a run too short for the measurement, a bad --size and a missing run folder each fail with a message
      naming what was expected.
It checks what is reported, not how fast: speeds are measured, never asserted (docs/viewer.md, "Measured").

Usage: test_frame_rate.py --sim stride-sim --probe frame_rate.py --bundle DIR --urdf FILE --scenario FILE
                          [--chromium chromium]
"""

import argparse
import os
import re
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from runs import simulate  # noqa: E402

RUN_S, SECONDS = 2.5, 1


def check(condition, message):
    if not condition:
        raise AssertionError(message)


def probe(args, run, *extra):
    return subprocess.run([sys.executable, args.probe, run, "--frame-rate", "--bundle", args.bundle, "--urdf", args.urdf,
                           "--chromium", args.chromium, *extra], capture_output=True, text=True, timeout=120)


def check_report(result, quality):
    check(result.returncode == 0, f"the probe exited {result.returncode}: {result.stderr[-2000:]}")
    out = result.stdout
    page = re.search(r"page: (\d+) rows \(([\d.]+) s\) ready in (\d+) ms; quality (\w+) on (.+); window 1280x800", out)
    check(page and int(page.group(1)) == round(RUN_S / 0.005) and page.group(4) == quality,
          f"the page line is not that of a {RUN_S} s run at quality {quality}: {out}")
    for state in ("paused", "playing 1x"):
        line = re.search(rf"^{state}: ([\d.]+) frames/s; CPU per frame: (.*)$", out, re.M)
        check(line and float(line.group(1)) > 0, f"no frame rate {state}: {out}")
        kinds = dict((k, float(ms)) for k, ms in re.findall(r"([\w-]+) ([\d.]+) ms", line.group(2)))
        check(kinds.get("gpu-process", 0) > 0 and kinds.get("renderer", 0) > 0,
              f"{state}: the CPU per frame lacks the GPU process or the renderer: {line.group(2)}")
    check(out.startswith("machine: "), f"the report does not name the machine first: {out}")
    return page.group(5)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    for option in ("--sim", "--probe", "--bundle", "--urdf", "--scenario"):
        parser.add_argument(option, required=True)
    parser.add_argument("--chromium", default="chromium")
    args = parser.parse_args()
    with tempfile.TemporaryDirectory(prefix="stride-frame-rate-test-") as folder:
        run = simulate(args.sim, args.scenario, folder, RUN_S)
        renderer = check_report(probe(args, run, "--seconds", str(SECONDS)), "fast")
        check_report(probe(args, run, "--seconds", str(SECONDS), "--quality", "high"), "high")
        for extra, expected in ((("--seconds", "2"), "too short to play for --seconds 2"),
                                (("--size", "12x"), "expected WIDTHxHEIGHT")):
            refused = probe(args, run, *extra)
            check(refused.returncode != 0 and expected in refused.stderr, f"{extra}: {refused.returncode} {refused.stderr}")
        missing = probe(args, os.path.join(folder, "nothing"))
        check(missing.returncode != 0 and "nothing" in missing.stderr, f"a missing run: {missing.returncode} {missing.stderr}")
    print(f"frame-rate probe: both qualities reported on {renderer}; refusals named")


if __name__ == "__main__":
    main()
