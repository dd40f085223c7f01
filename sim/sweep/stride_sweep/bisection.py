"""The magnitude search of one cell, as pure functions of the outcomes known so far.

outcomes maps a magnitude [N·s] to True (survived) or False (fell). Given the same outcomes the same next
probe comes out, so a resumed sweep replays a cell's search from runs.csv without running anything again.
"""
from dataclasses import dataclass


@dataclass(frozen=True)
class CellLimit:
    """The result of a cell's search.

    status: 'bracketed' (survived_Ns survived, fell_Ns fell, nothing in between tried),
            'above_range' (the largest magnitude tried survived: the limit is at least survived_Ns),
            'below_range' (the smallest magnitude tried fell: the limit is below fell_Ns),
            'incomplete' (not all runs are done).
    """
    status: str
    survived_Ns: float = None
    fell_Ns: float = None


def _mid(a, b):
    return round((a + b) / 2.0, 9)


def next_bisection_probe(low, high, resolution, outcomes):
    """The next magnitude to run, or None when the cell is decided.

    high first (a robot that survives it needs no search); then halve the bracket [largest survived, smallest
    fell] until it is no wider than resolution; low itself is run only when every probe above it fell.
    """
    if high not in outcomes:
        return high
    if outcomes[high]:
        return None
    lo, hi = low, high
    while hi - lo > resolution:
        m = _mid(lo, hi)
        if m not in outcomes:
            return m
        lo, hi = (m, hi) if outcomes[m] else (lo, m)
    if lo == low and low not in outcomes:
        return low
    return None


def bisection_limit(low, high, resolution, outcomes):
    if next_bisection_probe(low, high, resolution, outcomes) is not None:
        return CellLimit("incomplete")
    if outcomes[high]:
        return CellLimit("above_range", survived_Ns=high)
    lo, hi = low, high
    while hi - lo > resolution:
        m = _mid(lo, hi)
        lo, hi = (m, hi) if outcomes[m] else (lo, m)
    if not outcomes[lo]:
        return CellLimit("below_range", fell_Ns=lo)
    return CellLimit("bracketed", survived_Ns=lo, fell_Ns=hi)


def grid_limit(values, outcomes):
    """Largest grid value survived with every smaller value survived too (a later survival after a fall is
    not counted: the limit is what the robot survives reliably up to), and the first value that fell."""
    if any(v not in outcomes for v in values):
        return CellLimit("incomplete")
    survived = None
    for v in sorted(values):
        if not outcomes[v]:
            return CellLimit("bracketed" if survived is not None else "below_range", survived, v)
        survived = v
    return CellLimit("above_range", survived_Ns=survived)


def expected_bisection_runs(low, high, resolution):
    """Runs of a cell that falls at high and survives some probe: high + the halvings."""
    runs, width = 1, high - low
    while width > resolution:
        width /= 2.0
        runs += 1
    return runs
