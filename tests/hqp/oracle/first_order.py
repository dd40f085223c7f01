"""First-order optimality test of a point, level by level (numpy only; independent of the C++ solver).

For level l of a hierarchy (see lexls_dat.read) at x, the directions that keep every level above at its
optimum form the cone
    T = { d : a_i.d = 0 for the rows of levels < l that x violates and for equality rows,
              s_i a_i.d >= 0 for the rows of levels < l at a bound (s_i = +1 at the lower, -1 at the upper) };
level l's objective f_l = sum_i v_i^2 (v the violation; the LexLS format folds the weights into the rows)
is convex and C^1 with gradient g = sum_i v_i a_i, so x minimises f_l over the levels above iff g.d >= 0 on
T, i.e. iff g is a combination of the generators with non-negative weights on the s_i a_i. The equality
generators are projected out (the cascade's SVD null basis), the rest is a non-negative least-squares
problem (the cascade's Lawson-Hanson); its residual r is the test. Applied to levels 0, 1, ... in turn this certifies a point as
the lexicographic optimum, each level's cone resting on the levels above being optimal.

A row is at a bound (or violated) beyond AT_BOUND * (1 + sum_j |a_ij x_j|); a level passes when
|r| <= STATIONARY * (1 + |g|), the cascade's own stationarity tolerance (cascade.py).
"""
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from cascade import _nnls_residual, _null_basis  # noqa: E402  (the oracle's one NNLS and null space)

AT_BOUND = 1e-9
STATIONARY = 1e-8


def residuals(h, x):
    """[(level, |g|, |r|)] for every level but a leading simple-bound level."""
    levels = h['levels']
    out = []
    for l, level in enumerate(levels):
        if level['kind'] == 'bounds':
            continue
        E, C = [], []
        for above in levels[:l]:
            for a, lb, ub in zip(above['A'], above['lb'], above['ub']):
                s = a @ x
                tol = AT_BOUND * (1.0 + np.abs(a * x).sum())
                if lb == ub or s < lb - tol or s > ub + tol:
                    E.append(a)
                elif abs(s - lb) <= tol:
                    C.append(a)
                elif abs(s - ub) <= tol:
                    C.append(-a)
        s = level['A'] @ x
        g = level['A'].T @ (s - np.clip(s, level['lb'], level['ub']))
        Z = _null_basis(np.array(E).reshape(len(E), x.size), x.size)
        gz = Z.T @ g
        # min over mu >= 0 of |gz - Cz^T mu| = |K^T mu + gz| with K = -Cz
        r = _nnls_residual(-np.array(C) @ Z, gz) if C else np.linalg.norm(gz)
        out.append((l, float(np.linalg.norm(g)), float(r)))
    return out


def first_failing_level(h, x):
    """The first level whose first-order test fails at x, or None when x passes on every level (a leading
    simple-bound level fails when x leaves its bounds)."""
    first = h['levels'][0] if h['levels'] else None
    if first is not None and first['kind'] == 'bounds':
        s = first['A'] @ x
        if np.any(np.abs(s - np.clip(s, first['lb'], first['ub'])) > AT_BOUND * (1.0 + np.abs(s))):
            return 0
    for l, g, r in residuals(h, x):
        if r > STATIONARY * (1.0 + g):
            return l
    return None
