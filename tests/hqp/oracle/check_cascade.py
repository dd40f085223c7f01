"""Checks the cascade oracle and the first-order test on small hierarchies known in closed form."""
import os
import sys
import tempfile

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import cascade  # noqa: E402
import first_order  # noqa: E402
import lexls_dat  # noqa: E402

INF = 1e12


def general(rows, lb, ub):
    A = np.array(rows, dtype=float)
    lb, ub = np.array(lb, dtype=float), np.array(ub, dtype=float)
    return dict(kind='general', A=A, lb=lb, ub=ub, status=np.where(lb == ub, 3, 0), index=np.zeros(len(lb), int))


def bounds(n, index, lb, ub):
    A = np.zeros((len(index), n))
    A[np.arange(len(index)), index] = 1.0
    lb, ub = np.array(lb, dtype=float), np.array(ub, dtype=float)
    return dict(kind='bounds', A=A, lb=lb, ub=ub, status=np.where(lb == ub, 3, 0), index=np.array(index))


CASES = [
    # name, hierarchy, expected norms, expected x (or None when not unique)
    ('inconsistent equalities then a free level',
     dict(n=2, levels=[general([[1, 0], [1, 0]], [1, 3], [1, 3]), general([[1, 1]], [0], [0])]),
     [2.0, 0.0], [2.0, -2.0]),
    ('projection onto a half-plane',
     dict(n=2, levels=[general([[1, 1]], [-INF], [1]), general([[1, 0], [0, 1]], [2, 2], [2, 2])]),
     [0.0, 4.5], [0.5, 0.5]),
    ('bounds beat a lower level; infeasible pair of one-sided rows',
     dict(n=2, levels=[bounds(2, [0], [0], [1]), general([[1, 0]], [2], [INF]),
                       general([[0, 1], [0, 1]], [-INF, 1], [-1, INF])]),
     [0.0, 1.0, 2.0], [1.0, 0.0]),
    ('conflicting inequality levels pin the variable, then minimal norm',
     dict(n=2, levels=[general([[1, 0]], [-INF], [0]), general([[1, 0]], [1], [INF]),
                       general([[1, 0], [0, 1]], [5, 3], [5, 3]), general(np.eye(2), [0, 0], [0, 0])]),
     [0.0, 1.0, 25.0, 9.0], [0.0, 3.0]),
    ('rank-deficient level: duplicated row with a box',
     dict(n=3, levels=[general([[1, 1, 0], [2, 2, 0]], [1, 4], [1, 4]), general([[1, -1, 0]], [3], [4]),
                       general([[0, 0, 1]], [7], [7]), general(np.eye(3), [0, 0, 0], [0, 0, 0])]),
     # level 1: min (s-1)^2 + (2s-4)^2 over s = x1 + x2: s = 9/5, norm (4/5)^2 + (2/5)^2 = 0.8
     [0.8, 0.0, 0.0, (1.8 / 2 + 1.5) ** 2 + (1.8 / 2 - 1.5) ** 2 + 49.0],
     [1.8 / 2 + 1.5, 1.8 / 2 - 1.5, 7.0]),
]


def main():
    bad = 0
    for name, h, norms, x in CASES:
        h = dict(h, hier_type=210, sol_guess=None, solution=None)
        got = cascade.solve(h)
        k = cascade.lex_compare(got['norms'], norms, 1e-9)
        ok = k is None and (x is None or np.allclose(got['x'], x, atol=1e-7))
        # the file round trip of the Python reader/writer must not change the problem
        with tempfile.TemporaryDirectory() as d:
            path = os.path.join(d, 'case.dat')
            lexls_dat.write(path, h)
            back = lexls_dat.read(path)
            same = all(np.array_equal(a[key], b[key]) for a, b in zip(h['levels'], back['levels'])
                       for key in ('A', 'lb', 'ub', 'status'))
        if x is not None:  # the first-order test passes at the optimum, fails 1e-3 away from it
            x = np.array(x, dtype=float)
            passes = first_order.first_failing_level(h, x) is None
            moved = [first_order.first_failing_level(h, x + 1e-3 * e) is not None for e in np.eye(x.size)]
            if not passes or not all(moved):
                print('   first-order test: at the optimum %s, 1e-3 away along each axis %s'
                      % ('passes' if passes else 'FAILS', moved))
                ok = False
        print('%-70s %s  norms %s' % (name, 'ok' if ok and same else 'FAIL', got['norms']))
        if not (ok and same):
            print('   expected norms %s x %s, got x %s, file round trip %s' % (norms, x, got['x'], same))
            bad += 1
    # lexicographic comparison: the first differing level decides
    assert cascade.lex_compare([1.0, 5.0], [1.0, 5.0]) is None
    assert cascade.lex_compare([1.0, 5.0], [1.1, 0.0]) == 0
    assert cascade.lex_compare([1.0, 5.0], [1.0, 5.1]) == 1
    assert cascade.lex_compare([1e6, 0.0], [1e6 + 1e-3, 0.0]) is None  # relative at large values
    return 1 if bad else 0


if __name__ == '__main__':
    sys.exit(main())
