"""A short stride-sim run for the viewer's tests, into a folder of its own (ideal engine, no figures)."""

import os
import subprocess


def simulate(sim, scenario, folder, duration):
    """The run folder of `duration` seconds of `scenario`; raises AssertionError with stride-sim's stderr."""
    run = os.path.join(folder, "run")
    result = subprocess.run([sim, scenario, "--engine", "ideal", "--duration", str(duration), "--no-plots",
                             "--out", run], capture_output=True, text=True)
    if result.returncode != 0:
        raise AssertionError(f"stride-sim exited with {result.returncode}:\n{result.stderr[-2000:]}")
    return run
