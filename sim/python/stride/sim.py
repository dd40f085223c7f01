"""Stride's simulation host from Python (docs/python.md).

Whole runs, as ``stride-sim`` does them (summary.json and log.stlog in a folder)::

    import stride.sim
    run = stride.sim.run("configs/scenarios/stand.xml", engine="ideal", overrides={"duration": 0.5})
    run.summary["fell"], run.log["com_x"]          # a dict, a pandas DataFrame

One control cycle at a time, from a Python loop::

    sim = stride.sim.Sim("configs/scenarios/stand.xml", engine="ode")
    sim.apply_push("torso", [2.0, 0.0, 0.0], at=0.2, duration=0.1)
    while sim.time < 1.0:
        sim.step()
    sim.q, sim.v                                    # the simulated state now

The GIL is released while a simulation runs: threads can run simulations in parallel.
"""

import json
import numbers
import os

import stride.log
from stride import _sim  # imports stride._core: ScenarioError derives from stride.Error

ScenarioError = _sim.ScenarioError
Push = _sim.Push
set_log_level = _sim.set_log_level

__all__ = ["Push", "Run", "ScenarioError", "Sim", "run", "set_log_level"]

# Keys of `overrides` that change the run rather than a parameter of the controller.
_RUN_KEYS = ("duration", "control_period")


def _text(value):
    """A Python value in the text form of a hierarchy file's parameter (numbers, bools, vectors)."""
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, numbers.Integral):  # NumPy's integers too
        return str(int(value))
    if isinstance(value, numbers.Real):
        return repr(float(value))
    if isinstance(value, str):
        return value
    try:
        return " ".join(repr(float(x)) for x in value)
    except TypeError:
        raise TypeError(f"cannot write {value!r} as a parameter value") from None


def _split_overrides(overrides):
    """(run options, parameter changes) of an overrides dict; ValueError for a key that is neither."""
    options, sets = {}, []
    for key, value in (overrides or {}).items():
        if key in _RUN_KEYS:
            options[key] = float(value)
        elif "." in key:
            sets.append((key, _text(value)))
        else:
            raise ValueError(f"override '{key}': expected one of {', '.join(_RUN_KEYS)} or 'object.parameter'")
    return options, sets


def _pushes(pushes):
    return [p if isinstance(p, Push) else Push(**p) for p in (pushes or [])]


class Run:
    """The outputs of a finished run: ``out_dir``, ``summary`` (summary.json as a dict), ``log`` (log.stlog
    as a pandas DataFrame by stride.log.load, one row per control cycle, read on first use) and ``columns``
    (stride.log.columns: each column's quantity, unit and format, as a DataFrame)."""

    def __init__(self, out_dir):
        self.out_dir = out_dir
        with open(os.path.join(out_dir, "summary.json")) as f:
            self.summary = json.load(f)
        self._log = None
        self._columns = None

    @property
    def log(self):
        if self._log is None:
            self._log = stride.log.load(os.path.join(self.out_dir, "log.stlog"))
        return self._log

    @property
    def columns(self):
        if self._columns is None:
            self._columns = stride.log.columns(os.path.join(self.out_dir, "log.stlog"))
        return self._columns

    def __repr__(self):
        return f"<Run {self.out_dir}: fell={self.summary.get('fell')}, cycles={self.summary.get('cycles')}>"


def run(scenario, engine=None, overrides=None, pushes=None, out_dir=None, plots=False, dump_problems=False):
    """Runs a scenario file to its end, as ``stride-sim`` does, and returns its Run.

    engine: 'ode' or 'ideal' (None: the scenario's). overrides: {'duration': s, 'control_period': s} and
    parameter values at t = 0 by 'object.parameter' (as ``stride-sim --set``), e.g. {'posture.kp': 20}.
    pushes: extra Push objects (or dicts of Push's arguments). out_dir: where the outputs go (None:
    out/<scenario name>, as stride-sim). plots: draw the figures. dump_problems: every cycle's problem to
    problems.lexls. Raises stride.ConfigError (hierarchy), stride.sim.ScenarioError (scenario file),
    ValueError or RuntimeError."""
    options, sets = _split_overrides(overrides)
    out = _sim.run_scenario(os.fspath(scenario), engine, options.get("duration"), options.get("control_period"),
                            sets, _pushes(pushes), os.fspath(out_dir) if out_dir is not None else "", plots,
                            dump_problems)
    return Run(out)


class Sim:
    """A scenario stepped one control cycle at a time: the host's controller, engine ('ode' or 'ideal'),
    parameter timeline and pushes, without its log, summary or figures.

    Sim(scenario, engine=None, overrides=None): overrides are parameter values at t = 0 by
    'object.parameter' (the run length is the caller's loop, so no 'duration'). The state is that of the
    scenario's initial posture; step() runs one cycle (the controller on the simulated state, then the
    engine over one control period) and returns the controller's result as a dict (status, iterations,
    solve_time...). q, v, qdd and tau are read-only views: the next step changes them."""

    def __init__(self, scenario, engine=None, overrides=None):
        options, sets = _split_overrides(overrides)
        if options:
            raise ValueError(f"Sim takes no {', '.join(options)} override: the caller's loop decides how long it runs")
        self._s = _sim.Session(os.fspath(scenario), engine, sets)

    def reset(self):
        """Back to t = 0: a new controller from the hierarchy file, the engine at the initial posture. Pushes
        added with apply_push are dropped (the scenario's own stay)."""
        self._s.reset()

    def step(self, cycles=1):
        """Runs `cycles` control cycles (GIL released); returns the last cycle's result. Raises RuntimeError
        when the command is not finite or the simulation diverges (then reset())."""
        return self._s.step(cycles)

    def apply_push(self, body, impulse, at=None, duration=0.1):
        """A push on frame `body`: `impulse` [N s] (world frame) delivered over `duration` s from time `at`
        (None: now). ODE: a force pulse impulse/duration; ideal: a velocity jump (docs/sim.md)."""
        self._s.add_push(Push(self._s.time if at is None else float(at), body, impulse, duration))

    def set_parameter(self, name, value):
        """Changes 'object.parameter' (or 'term.active', 'term.weight') before the next cycle."""
        self._s.set_parameter(name, _text(value))

    def signal(self, name):
        """A controller signal 'object.name' of the last cycle (a copy)."""
        return self._s.signal(name)

    def output(self, name):
        """A controller output 'object.name' of the last cycle (a copy)."""
        return self._s.output(name)

    time = property(lambda self: self._s.time, doc="simulated time [s]: the time of the next cycle")
    cycles = property(lambda self: self._s.cycles, doc="cycles run since the start")
    control_period = property(lambda self: self._s.control_period, doc="s")
    engine = property(lambda self: self._s.engine, doc="'ode' or 'ideal'")
    q = property(lambda self: self._s.q, doc="configuration now (nq)")
    v = property(lambda self: self._s.v, doc="velocity now (nv)")
    qdd = property(lambda self: self._s.qdd, doc="q̈ (nv) of the last cycle")
    tau = property(lambda self: self._s.tau, doc="τ (nj) of the last cycle")
    feet = property(lambda self: self._s.feet, doc="the sole frames of the scenario")
    feet_in_contact = property(lambda self: self._s.feet_in_contact, doc="per foot: touched the ground in the last step")
    non_foot_contact = property(lambda self: self._s.non_foot_contact,
                                doc="the first link other than a foot that touched the ground ('' while none has; ode)")
    push_reports = property(lambda self: self._s.push_reports(), doc="per push: the impulse delivered so far")

    def __repr__(self):
        return f"<Sim {self.engine} t={self.time:.3f} s>"
