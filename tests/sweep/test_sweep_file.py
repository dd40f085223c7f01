"""Sweep files: the shipped ones parse; bad ones are refused with file:line, the element and what was
expected, and the command exits 1 without a traceback."""
import os
import subprocess
import tempfile
import textwrap
import unittest

import sweep_testing as t
from stride_sweep.cells import Run, expand_cells
from stride_sweep.commands import sim_command
from stride_sweep.spec import load_sweep
from stride_sweep.xmlfile import SweepFileError

SCENARIO = os.path.join(t.REPO, "configs", "scenarios", "walk_in_place.xml")


def write(text):
    fd, path = tempfile.mkstemp(suffix=".xml", dir=t.WORK)
    with os.fdopen(fd, "w") as f:
        f.write(textwrap.dedent(text).lstrip())
    return path


def minimal(body):
    return f"""\
    <sweep name="s">
      <scenario file="{SCENARIO}"/>
      <phases origin="2" count="4"/>
      <magnitude values="5 10"/>
    {body}
    </sweep>
    """


class ShippedFiles(unittest.TestCase):
    def test_push_map(self):
        spec = load_sweep(os.path.join(t.REPO, "configs", "sweeps", "push_map.xml"))
        self.assertEqual(spec.directions_deg, (0, 45, 90, 135, 180, 225, 270, 315))
        self.assertEqual(spec.pulses_s, (0.001, 0.1, 0.3))
        self.assertEqual((spec.magnitudes.low, spec.magnitudes.high, spec.magnitudes.resolution), (0, 40, 1))
        self.assertEqual(len(expand_cells(spec)), 8 * 16 * 3)
        self.assertEqual([spec.phases.time(i) for i in (0, 7, 15)], [2.05, 2.75, 3.55])
        self.assertEqual(spec.duration(3.55, 0.3), 9.45)

    def test_shipped_coarse_map_samples_both_double_supports(self):
        spec = load_sweep(os.path.join(t.REPO, "configs", "sweeps", "push_map_coarse.xml"))
        self.assertEqual(len(expand_cells(spec)), 8 * 8 * 2)
        # walk_in_place: touchdowns at 2.7 and 3.5 s, each followed by 0.1 s of double support
        self.assertEqual([spec.phases.time(i) for i in (3, 7)], [2.75, 3.55])

    def test_defaults(self):
        spec = load_sweep(write(minimal("")))
        self.assertEqual(spec.engines, ("ode",))
        self.assertEqual(len(spec.directions_deg), 8)
        self.assertEqual(spec.phases.cycle, 1.6)
        self.assertEqual(spec.pulses_s, (0.001,))
        self.assertEqual(spec.bodies, ("torso",))
        self.assertEqual([v.name for v in spec.variants], ["base"])
        self.assertEqual((spec.after_push_s, spec.settle_window_s), (4.0, 1.6))

    def test_variants(self):
        three = os.path.join(t.REPO, "configs", "hrp2_walking_3level.xml")
        spec = load_sweep(write(minimal(f"""
          <variants>
            <variant name="kd10"><set object="torso" parameter="kd" value="10"/></variant>
            <variant name="three" hierarchy="{three}"/>
          </variants>""")))
        self.assertEqual(spec.variants[0].sets, (("torso.kd", "10"),))
        self.assertTrue(spec.variants[1].hierarchy.endswith("hrp2_walking_3level.xml"))

    def test_perturbed_variant(self):
        spec = load_sweep(write(minimal("""
          <variants>
            <variant name="heavy"><perturb key="mass" value="0.05"/><perturb key="seed" value="3"/></variant>
          </variants>""")))
        self.assertEqual(spec.variants[0].perturbs, (("mass", "0.05"), ("seed", "3")))
        run = Run(expand_cells(spec)[0], 5.0)
        command = sim_command(spec, {v.name: v for v in spec.variants}, run, "stride-sim", t.WORK)
        self.assertEqual(command[-4:], ["--perturb", "mass=0.05", "--perturb", "seed=3"])


class BadFiles(unittest.TestCase):
    def expect(self, text, line, element, words):
        path = write(text)
        with self.assertRaises(SweepFileError) as caught:
            load_sweep(path)
        message = str(caught.exception)
        self.assertTrue(message.startswith(f"{path}:{line}:"), message)
        if element:
            self.assertIn(f"<{element}>", message)
        self.assertIn(words, message)

    def test_not_xml(self):
        self.expect("<sweep name='s'>\n<phases>\n</sweep>\n", 3, None, "not well-formed")

    def test_missing_file(self):
        with self.assertRaises(SweepFileError) as caught:
            load_sweep(os.path.join(t.WORK, "no-such-sweep.xml"))
        self.assertIn("cannot read", str(caught.exception))

    def test_unknown_attribute(self):
        self.expect(minimal('  <pulses duration="0.1"/>'), 5, "pulses", "unknown attribute 'duration'")

    def test_not_a_number(self):
        self.expect(minimal('  <pulses durations="0.1 fast"/>'), 5, "pulses", "\"fast\" is not a number")

    def test_grid_and_bisection(self):
        text = minimal("").replace('<magnitude values="5 10"/>', '<magnitude values="5" low="0"/>')
        self.expect(text, 4, "magnitude", "either values")

    def test_high_below_low(self):
        text = minimal("").replace('<magnitude values="5 10"/>', '<magnitude low="9" high="3" resolution="1"/>')
        self.expect(text, 4, "magnitude", "must be above low")

    def test_unknown_engine(self):
        self.expect(minimal('  <engines names="ode mujoco"/>'), 5, "engines", "engine 'mujoco' is unknown")

    def test_missing_scenario_file(self):
        self.expect(minimal("").replace(SCENARIO, "nowhere.xml"), 2, "scenario", "no such file")

    def test_missing_phases(self):
        self.expect(minimal("").replace('  <phases origin="2" count="4"/>\n', ""), 1, "sweep", "missing element <phases>")

    def test_short_after_push(self):
        self.expect(minimal('  <run after_push="2"/>'), 5, "run", "must be at least 4")

    def test_unexpected_element(self):
        self.expect(minimal('  <variants><set object="a" parameter="b" value="1"/></variants>'), 5, "set",
                    "unexpected element inside <variants>")
        self.expect(minimal('  <variants><variant name="v"><perturb key="gravity" value="1"/></variant></variants>'), 5,
                    "perturb", "'gravity' is not one of mass, com")
        self.expect(minimal('  <variants><variant name="v"><perturb key="mass" value="-1"/></variant></variants>'), 5,
                    "perturb", "value")

    def test_duplicate_variant(self):
        self.expect(minimal('  <variants>\n<variant name="a"/>\n<variant name="a"/>\n</variants>'), 7, "variant",
                    "used twice")

    def test_command_exits_1_without_traceback(self):
        path = write(minimal('  <pulses durations="-1"/>'))
        proc = subprocess.run([t.PYTHON, t.SWEEP, path, "--out", t.fresh_dir("bad"), "--sim", "/bin/true"],
                              capture_output=True, text=True)
        self.assertEqual(proc.returncode, 1, proc.stderr)
        self.assertIn(f"{path}:5: <pulses> attribute durations=\"-1\" must be positive", proc.stderr)
        self.assertNotIn("Traceback", proc.stderr)

    def test_usage_exits_2(self):
        proc = subprocess.run([t.PYTHON, t.SWEEP, "--jobs", "x"], capture_output=True, text=True)
        self.assertEqual(proc.returncode, 2)
        self.assertNotIn("Traceback", proc.stderr)


class DefaultJobs(unittest.TestCase):
    """Without --jobs the local pool runs one stride-sim per core the process may use."""

    def test_one_per_core_of_the_affinity_mask(self):
        from unittest import mock
        from stride_sweep import backends
        with mock.patch.object(backends.os, "sched_getaffinity", return_value={0, 3, 5}, create=True):
            self.assertEqual(backends.default_jobs(), 3)
            backend = backends.LocalBackend(None)
            try:
                self.assertEqual(backend.jobs, 3)
            finally:
                backend.close()
        with mock.patch.object(backends.os, "sched_getaffinity", side_effect=AttributeError, create=True), \
                mock.patch.object(backends.os, "cpu_count", return_value=7):
            self.assertEqual(backends.default_jobs(), 7)
        self.assertEqual(backends.LocalBackend(2).jobs, 2)


if __name__ == "__main__":
    unittest.main()
