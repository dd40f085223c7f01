"""One stride-sim run, as a task: runs where it is called (a pool thread or a Dask worker).

Standard library only: Dask ships this module to its workers by value, so a worker needs no Python path to
the sweep, only the build and the configs at the same path (a shared filesystem).
"""
import json
import os
import shutil
import socket
import subprocess
import time
import uuid

LOG_FILES = ("log.stlog", "footsteps_plan.csv")  # the per-cycle files of a run


def _pdeathsig_prefix():
    """A stride-sim dies with the process that started it (a killed worker or sweep leaves no orphan)."""
    return ["setpriv", "--pdeathsig", "KILL", "--"] if shutil.which("setpriv") else []


def run_task(task, started=None, ended=None):
    """task: {"command": [...], "command_text": str, "run_dir": str, "keep_logs": bool}; started/ended are
    called with the process (the local pool tracks its processes with them). The command's '--out' value is replaced by a
    fresh folder next to run_dir, renamed to run_dir once the run is complete, so that a run redone after a
    lost worker never meets a half-written folder."""
    run_dir = task["run_dir"]
    attempt = f"{run_dir}.attempt-{uuid.uuid4().hex[:8]}"
    command = list(task["command"])
    command[command.index("--out") + 1] = attempt
    os.makedirs(attempt)
    start = time.monotonic()
    proc = subprocess.Popen(_pdeathsig_prefix() + command, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE,
                            text=True, errors="replace")
    if started:
        started(proc)
    try:
        _, stderr = proc.communicate()
    finally:
        if ended:
            ended(proc)
    wall = time.monotonic() - start
    if proc.returncode != 0:
        shutil.rmtree(attempt, ignore_errors=True)
        return {"ok": False, "returncode": proc.returncode, "stderr": stderr[-4000:], "wall_s": wall}
    with open(os.path.join(attempt, "summary.json")) as f:
        summary = json.load(f)
    if not task.get("keep_logs"):
        for name in LOG_FILES:
            p = os.path.join(attempt, name)
            if os.path.exists(p):
                os.remove(p)
    with open(os.path.join(attempt, "command.txt"), "w") as f:
        f.write(task["command_text"] + "\n")
    if os.path.exists(run_dir):
        shutil.rmtree(run_dir)
    os.rename(attempt, run_dir)
    return {"ok": True, "summary": summary, "wall_s": wall, "host": socket.gethostname()}

