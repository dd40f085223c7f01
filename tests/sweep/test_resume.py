"""A sweep stopped mid-way by a real signal (SIGKILL: no chance to clean up; SIGINT: Ctrl-C) resumes: the
finished rows are kept as they were, none is run again, and the final rows equal an uninterrupted sweep's.
Usage: test_resume.py KILL|INT"""
import os
import signal
import subprocess
import sys
import unittest

import sweep_testing as t

SIGNAL = signal.SIGKILL
SWEEP = "tiny_bisect.xml"  # 4 cells × 4 bisection runs, ideal engine


def data_lines(out):
    path = os.path.join(out, "runs.csv")
    if not os.path.exists(path):
        return []
    with open(path) as f:
        return [line for line in f.readlines()[1:] if line.endswith("\n")]


class Resume(unittest.TestCase):
    def test_resume_after_signal(self):
        reference = t.fresh_dir("resume-reference")
        t.run_sweep(SWEEP, reference, "--jobs", "1", "--no-figures")
        expected = t.comparable(t.read_rows(reference), reference)

        out = t.fresh_dir(f"resume-{SIGNAL.name}")
        command = t.sweep_command(SWEEP, out, "--jobs", "1", "--no-figures")
        first = subprocess.Popen(command, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
        t.wait_for(lambda: len(data_lines(out)) >= 3, 60, "three finished runs")
        first.send_signal(SIGNAL)
        _, stderr = first.communicate(timeout=60)
        kept = data_lines(out)
        self.assertLess(len(kept), len(expected), "the sweep ended before the signal: nothing was interrupted")
        if SIGNAL == signal.SIGINT:
            self.assertEqual(first.returncode, 130, stderr)
            self.assertIn("the same command resumes", stderr)
        else:
            self.assertEqual(first.returncode, -signal.SIGKILL)

        second = subprocess.run(command, capture_output=True, text=True)
        self.assertEqual(second.returncode, 0, second.stderr)
        lines = data_lines(out)
        self.assertEqual(lines[: len(kept)], kept, "finished rows were changed")
        self.assertIn(f"{len(expected) - len(kept)} run(s) done now, {len(kept)} reused", second.stderr)
        rows = t.read_rows(out)
        self.assertEqual(len({tuple(r[c] for c in t.KEY) for r in rows}), len(rows), "a run was done twice")
        self.assertEqual(t.comparable(rows, out), expected)
        self.assertEqual(t.summary(out)["all_phase_limits"], t.summary(reference)["all_phase_limits"])


if __name__ == "__main__":
    SIGNAL = {"KILL": signal.SIGKILL, "INT": signal.SIGINT}[sys.argv.pop(1)]
    unittest.main()
