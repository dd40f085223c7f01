"""runs.csv, summary.json and the figures, with a closed-form stand-in for stride-sim (fake_stride_sim.py:
survived iff |J| <= 20 + 10 cos(direction)) and for stride-jstar (fake_stride_jstar.py)."""
import math
import os
import unittest

import fake_stride_sim
import sweep_testing as t
from stride_sweep import summary

FAKE_SIM = os.path.join(t.HERE, "fake_stride_sim.py")
FAKE_JSTAR = os.path.join(t.HERE, "fake_stride_jstar.py")


class Outputs(unittest.TestCase):
    def test_limits_summary_and_figures_without_jstar(self):
        out = t.fresh_dir("outputs")
        t.run_sweep("tiny_bisect.xml", out, sim=FAKE_SIM)
        s = t.summary(out)
        self.assertFalse(s["model_limit"]["available"])
        self.assertIn("stride-jstar not found", s["model_limit"]["reason"])
        limits = {a["direction_deg"]: a["limit_Ns"] for a in s["all_phase_limits"]}
        self.assertEqual(limits, {0.0: 30.0, 90.0: 20.0})  # closed form 30 and 20, on the 5 N·s bisection grid
        for cell in s["cells"]:
            self.assertEqual(cell["status"], "bracketed")
            self.assertIsNone(cell["jstar_Ns"])
            self.assertEqual(cell["fell_Ns"] - cell["survived_Ns"], 5)
        self.assertEqual(s["survival_definition"], "fake: |J| <= 20 + 10 cos(direction)")
        for name in ("polar_base_ideal_torso.png", "map_base_ideal_torso_d0.png", "map_base_ideal_torso_d90.png"):
            self.assertGreater(os.path.getsize(os.path.join(out, name)), 10000, name)
        rows = t.read_rows(out)
        self.assertEqual(len(rows), 16)
        run_dir = os.path.join(out, rows[0]["run_dir"])
        self.assertEqual(sorted(os.listdir(run_dir)), ["command.txt", "summary.json"])  # log.stlog removed
        with open(os.path.join(run_dir, "command.txt")) as f:
            self.assertEqual(f.read().strip(), rows[0]["command"])

    def test_variants_side_by_side(self):
        out = t.fresh_dir("outputs-variants")
        t.run_sweep("tiny_variants.xml", out, sim=FAKE_SIM)
        limits = {(a["variant"], a["direction_deg"]): a["limit_Ns"] for a in t.summary(out)["all_phase_limits"]}
        self.assertEqual(limits, {("base", 0.0): 30.0, ("base", 90.0): 20.0, ("wider", 0.0): 35.0, ("wider", 90.0): 25.0})
        self.assertGreater(os.path.getsize(os.path.join(out, "variants_ideal_torso.png")), 10000)
        single = t.fresh_dir("outputs-single")
        t.run_sweep("tiny_bisect.xml", single, sim=FAKE_SIM)
        self.assertFalse(os.path.exists(os.path.join(single, "variants_ideal_torso.png")))  # one variant: no comparison

    def test_a_subset_of_the_variants(self):
        out = t.fresh_dir("outputs-subset")
        t.run_sweep("tiny_variants.xml", out, "--variants", "wider", "--no-figures", sim=FAKE_SIM)
        limits = {(a["variant"], a["direction_deg"]): a["limit_Ns"] for a in t.summary(out)["all_phase_limits"]}
        self.assertEqual(limits, {("wider", 0.0): 35.0, ("wider", 90.0): 25.0})
        self.assertEqual({r["variant"] for r in t.read_rows(out)}, {"wider"})
        proc = t.run_sweep("tiny_variants.xml", t.fresh_dir("outputs-unknown"), "--variants", "wider,widest",
                           sim=FAKE_SIM, check=False)
        self.assertEqual(proc.returncode, 2)
        self.assertIn("no variant 'widest' in the file; it has base, wider", proc.stderr)

    def test_the_runs_with_the_most_changes_are_listed(self):
        out = t.fresh_dir("outputs-changes")
        t.run_sweep("tiny_variants.xml", out, "--no-figures", sim=FAKE_SIM)
        rows = t.read_rows(out)
        for r in rows:  # every run's worst cycle and capped cycles, as the stand-in reported them
            magnitude, direction = float(r["magnitude_Ns"]), math.radians(float(r["direction_deg"]))
            self.assertEqual(int(r["changes_max"]), fake_stride_sim.changes(magnitude, direction), r)
            self.assertAlmostEqual(float(r["changes_max_time_s"]), float(r["push_time_s"]) + 0.005, places=9)
            self.assertEqual(r["unsolved_cycles"], "0" if r["survived"] == "true" else "2")
        s = t.summary(out)
        self.assertEqual([(g["variant"], g["engine"]) for g in s["most_changes"]], [("base", "ideal"), ("wider", "ideal")])
        with open(os.path.join(out, "tables.md")) as f:
            tables = f.read()
        for g in s["most_changes"]:
            mine = [r for r in rows if r["variant"] == g["variant"]]
            expected = sorted((int(r["changes_max"]) for r in mine), reverse=True)[:summary.MOST_CHANGES_LISTED]
            self.assertEqual([r["changes_max"] for r in g["runs"]], expected)
            top = g["runs"][0]
            self.assertIn(top["command"], {r["command"] for r in mine})
            self.assertIn(f"## Most active-set changes in one cycle: {g['variant']}, ideal", tables)
            self.assertIn(f"| {top['changes_max']} | {top['changes_max_time_s']:g} | {top['unsolved_cycles']} | torso | "
                          f"{top['direction_deg']:g}° |", tables)

    def test_jstar_ratio(self):
        out = t.fresh_dir("outputs-jstar")
        proc = t.run_sweep("tiny.xml", out, "--jstar", FAKE_JSTAR, sim=FAKE_SIM)
        s = t.summary(out)
        self.assertTrue(s["model_limit"]["available"], proc.stderr)
        self.assertEqual(s["model_limit"]["inputs"]["base"]["start_time_s"], 0.2)  # walk_in_place's schedule
        for cell in s["cells"]:
            self.assertEqual(cell["jstar_Ns"], 25 + cell["phase_index"])
            self.assertAlmostEqual(cell["ratio_to_jstar"], cell["survived_Ns"] / cell["jstar_Ns"], places=6)
        with open(os.path.join(out, "tables.md")) as f:
            tables = f.read()
        for cell in s["cells"]:  # every cell's limit, J* and ratio, as docs/balance.md quotes them
            text = f"{cell['survived_Ns']:g}" + ("+" if cell["status"] == "above_range" else "")
            self.assertIn(f"{text} / {cell['jstar_Ns']:.1f} ({cell['ratio_to_jstar']:.2f})", tables)
        self.assertIn("| dir | ", tables)

    def test_keep_logs(self):
        out = t.fresh_dir("outputs-logs")
        t.run_sweep("tiny.xml", out, "--keep-logs", "--no-figures", sim=FAKE_SIM)
        self.assertIn("log.stlog", os.listdir(os.path.join(out, t.read_rows(out)[0]["run_dir"])))

    def test_a_partial_last_line_is_dropped_and_its_run_redone(self):
        out = t.fresh_dir("outputs-partial")
        t.run_sweep("tiny.xml", out, "--no-figures", sim=FAKE_SIM)
        path = os.path.join(out, "runs.csv")
        with open(path) as f:
            lines = f.readlines()
        with open(path, "w") as f:
            f.writelines(lines[:-1])
            f.write(lines[-1][:20])  # a write cut short by a kill
        proc = t.run_sweep("tiny.xml", out, "--no-figures", sim=FAKE_SIM)
        self.assertIn("dropping an incomplete last line", proc.stderr)
        self.assertIn("1 run(s) done now, 7 reused", proc.stderr)
        rows = t.read_rows(out)
        self.assertEqual(len(rows), 8)
        self.assertEqual(len({tuple(r[c] for c in t.KEY) for r in rows}), 8)

    def test_other_settings_in_the_same_folder_are_refused(self):
        out = t.fresh_dir("outputs-settings")
        t.run_sweep("tiny.xml", out, "--no-figures", sim=FAKE_SIM)
        other = os.path.join(t.WORK, os.path.basename(out) + "-other.xml")
        with open(os.path.join(t.HERE, "tiny.xml")) as f:
            text = f.read().replace("<contact", '<run after_push="5"/>\n  <contact')
        with open(other, "w") as f:
            f.write(text.replace("../../configs", os.path.join(t.REPO, "configs")))
        proc = t.run_sweep(other, out, "--no-figures", sim=FAKE_SIM, check=False)
        self.assertEqual(proc.returncode, 1)
        self.assertIn("'after_push_s' was 4.0", proc.stderr)


if __name__ == "__main__":
    unittest.main()
