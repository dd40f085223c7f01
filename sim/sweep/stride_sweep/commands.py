"""The stride-sim command line of one run: the base scenario, the push, the variant, the run length."""
import os
import shlex

from .cells import canonical


def push_argument(run):
    c = run.cell
    jx, jy, jz = c.impulse(run.magnitude_Ns)
    return ",".join([canonical(c.push_time_s), c.body, canonical(jx), canonical(jy), canonical(jz),
                     canonical(c.pulse_s)])


def sim_command(spec, variants, run, sim_binary, run_dir):
    """The command as a list; its text (shlex) goes into the run's row and command.txt."""
    c = run.cell
    variant = variants[c.variant]
    command = [sim_binary, spec.scenario, "--engine", c.engine, "--no-plots",
               "--duration", canonical(spec.duration(c.push_time_s, c.pulse_s)),
               "--out", os.path.abspath(run_dir), "--push", push_argument(run)]
    if spec.period_s is not None:
        command += ["--period", canonical(spec.period_s)]
    if variant.hierarchy:
        command += ["--hierarchy", variant.hierarchy]
    for target, value in variant.sets:
        command += ["--set", f"{target}={value}"]
    for key, value in variant.perturbs:
        command += ["--perturb", f"{key}={value}"]
    return command


def command_text(command):
    return shlex.join(command)
