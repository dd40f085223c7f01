"""The bisection per cell against a closed form: a fake survival oracle (survived iff J <= J_true)."""
import math
import unittest

import sweep_testing  # noqa: F401  (the sweep's package on the path)
from stride_sweep.bisection import bisection_limit, expected_bisection_runs, grid_limit, next_bisection_probe


def search(low, high, resolution, oracle):
    outcomes, probes = {}, []
    while (m := next_bisection_probe(low, high, resolution, outcomes)) is not None:
        probes.append(m)
        outcomes[m] = oracle(m)
    return bisection_limit(low, high, resolution, outcomes), probes, outcomes


class Bisection(unittest.TestCase):
    def test_brackets_the_true_limit_to_the_resolution(self):
        for j_true in [0.3, 1.0, 7.77, 12.5, 19.999, 20.0, 33.3, 39.4]:
            limit, probes, _ = search(0, 40, 1, lambda j: j <= j_true)
            self.assertEqual(limit.status, "bracketed", j_true)
            self.assertLessEqual(limit.survived_Ns, j_true)
            self.assertGreater(limit.fell_Ns, j_true)
            self.assertLessEqual(limit.fell_Ns - limit.survived_Ns, 1)
            # high + the halvings, and low itself when every probe above it fell
            extra = 1 if limit.survived_Ns == 0 else 0
            self.assertEqual(len(probes), 1 + math.ceil(math.log2(40 / 1)) + extra, j_true)
            self.assertEqual(len(probes), expected_bisection_runs(0, 40, 1) + extra)
            self.assertEqual(len(set(probes)), len(probes))

    def test_survives_high(self):
        limit, probes, _ = search(0, 40, 1, lambda j: True)
        self.assertEqual((limit.status, limit.survived_Ns, probes), ("above_range", 40, [40]))

    def test_falls_at_low(self):
        limit, probes, _ = search(5, 40, 1, lambda j: False)
        self.assertEqual((limit.status, limit.fell_Ns), ("below_range", 5))
        self.assertEqual(probes[-1], 5)  # low is run only once everything above it fell

    def test_below_the_first_probe_but_above_low(self):
        limit, probes, _ = search(5, 40, 1, lambda j: j <= 5.5)
        self.assertEqual((limit.status, limit.survived_Ns), ("bracketed", 5))
        self.assertLessEqual(limit.fell_Ns - limit.survived_Ns, 1)

    def test_replay_runs_nothing_again(self):
        """Given the outcomes of a finished search, the next probe is None; given a prefix, the next probe is
        the one the uninterrupted search made next (what resuming from runs.csv relies on)."""
        _, probes, outcomes = search(0, 40, 1, lambda j: j <= 17.2)
        self.assertIsNone(next_bisection_probe(0, 40, 1, outcomes))
        for k in range(len(probes)):
            prefix = {m: outcomes[m] for m in probes[:k]}
            self.assertEqual(next_bisection_probe(0, 40, 1, prefix), probes[k])

    def test_incomplete(self):
        self.assertEqual(bisection_limit(0, 40, 1, {40: False}).status, "incomplete")


class Grid(unittest.TestCase):
    def test_monotone(self):
        limit = grid_limit((5, 10, 15), {5: True, 10: True, 15: False})
        self.assertEqual((limit.status, limit.survived_Ns, limit.fell_Ns), ("bracketed", 10, 15))

    def test_a_survival_after_a_fall_does_not_count(self):
        limit = grid_limit((5, 10, 15), {5: True, 10: False, 15: True})
        self.assertEqual((limit.survived_Ns, limit.fell_Ns), (5, 10))

    def test_ends(self):
        self.assertEqual(grid_limit((5, 10), {5: False, 10: False}).status, "below_range")
        self.assertEqual(grid_limit((5, 10), {5: True, 10: True}).status, "above_range")
        self.assertEqual(grid_limit((5, 10), {5: True}).status, "incomplete")


if __name__ == "__main__":
    unittest.main()
