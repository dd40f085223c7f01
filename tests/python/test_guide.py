"""The example scripts of docs/python.md run (from the checkout's root, as the guide says) and print what
they promise. That the guide shows exactly these files is checked by python_guide_code_is_the_examples."""
import os
import subprocess
import sys

import pytest

from conftest import ROOT

EXAMPLES = ROOT / "tests" / "python" / "examples"


def run_example(name, *args):
    out = subprocess.run([sys.executable, str(EXAMPLES / name), *map(str, args)], cwd=ROOT, capture_output=True,
                         text=True, env=dict(os.environ), timeout=240)
    assert out.returncode == 0, out.stderr
    assert "Warning" not in out.stderr and "No artists" not in out.stderr, out.stderr
    return out.stdout


def test_gain_sweep(tmp_path):
    text = run_example("gain_sweep.py", tmp_path)
    assert "'kp' (real" in text and text.count("CoM sway") == 4 and "fell: True" not in text


def test_plot_log(tmp_path):
    text = run_example("plot_log.py", tmp_path)
    assert (tmp_path / "com_and_knees.png").stat().st_size > 10000 and "160 cycles" in text


def test_drive_sim():
    text = run_example("drive_sim.py")
    assert "200 cycles; pushed at 0.200 s" in text


@pytest.mark.parametrize("name", sorted(p.name for p in EXAMPLES.glob("*.py")))
def test_every_example_is_run_here(name):
    assert f"test_{name[:-3]}" in globals(), f"examples/{name} has no test in test_guide.py"
