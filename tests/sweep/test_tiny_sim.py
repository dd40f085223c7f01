"""The tiny sweep end to end through stride-sim (ideal engine): every cell has a survived and a fallen
magnitude, the rows carry stride-sim's recovery metrics, a row's command reproduces its run, and the same
sweep on one worker gives every run's log again, number for number."""
import json
import os
import shlex
import subprocess
import unittest

import sweep_testing as t


class TinySweep(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.out = t.fresh_dir("tiny")
        cls.proc = t.run_sweep("tiny.xml", cls.out, "--jobs", "2", "--keep-logs")
        cls.rows = t.read_rows(cls.out)

    def test_every_cell_brackets_its_limit(self):
        self.assertEqual(len(self.rows), 8)
        s = t.summary(self.out)
        self.assertEqual(len(s["cells"]), 4)
        for cell in s["cells"]:
            self.assertEqual((cell["status"], cell["survived_Ns"], cell["fell_Ns"]), ("bracketed", 5.0, 60.0), cell)
        self.assertIn("4 s after the end of the last pulse", s["survival_definition"])
        self.assertFalse(s["model_limit"]["available"])

    def test_rows_carry_the_recovery(self):
        for r in self.rows:
            survived = r["survived"] == "true"
            self.assertEqual(r["fell"], "false" if survived else "true")
            self.assertEqual(bool(r["fall_reason"]), not survived)
            self.assertAlmostEqual(float(r["delivered_Ns"]), float(r["magnitude_Ns"]), places=6)
            if survived:
                self.assertEqual(r["settled"], "true")
                self.assertNotEqual(r["steps_to_recover"], "")
            self.assertGreaterEqual(float(r["duration_s"]), float(r["push_time_s"]) + 0.001 + 4 + 1.6 - 1e-9)

    def test_a_row_reproduces_its_run(self):
        row = next(r for r in self.rows if r["survived"] == "true")
        command = shlex.split(row["command"])
        again = t.fresh_dir("tiny-again")
        command[command.index("--out") + 1] = again
        subprocess.run(command, check=True, capture_output=True)
        with open(os.path.join(again, "summary.json")) as f:
            fresh = json.load(f)
        with open(os.path.join(self.out, row["run_dir"], "summary.json")) as f:
            kept = json.load(f)
        for key in ("survived", "fell", "steps_taken", "footsteps"):
            self.assertEqual(fresh[key], kept[key], key)
        self.assertEqual(fresh["recovery"]["settle_time_s"], kept["recovery"]["settle_time_s"])


    def test_one_worker_gives_the_same_logs_as_two(self):
        alone = t.fresh_dir("tiny-one-worker")
        t.run_sweep("tiny.xml", alone, "--jobs", "1", "--keep-logs", "--no-figures")
        runs = sorted(r["run_dir"] for r in self.rows)
        self.assertEqual(runs, sorted(r["run_dir"] for r in t.read_rows(alone)))
        for run in runs:
            a, b = (deterministic_csv(os.path.join(d, run, "log.stlog")) for d in (self.out, alone))
            self.assertGreater(len(a), 100, run)  # a run of its cycles, not an empty log
            self.assertEqual(a, b, f"{run}: the logs differ")


def deterministic_csv(log):
    """The log's rows with every number as its double (stride-log csv --exact), without the wall-clock
    columns (the only ones allowed to differ from run to run)."""
    stride_log = os.environ["STRIDE_LOG"]
    columns = subprocess.run([stride_log, "columns", log], check=True, capture_output=True, text=True).stdout
    kept = [line.split("\t")[0] for line in columns.splitlines()[1:] if line.split("\t")[4] == "0"]
    return subprocess.run([stride_log, "csv", log, "--exact", "--columns", ",".join(kept)], check=True,
                          capture_output=True, text=True).stdout.splitlines()


if __name__ == "__main__":
    unittest.main()
