"""Helpers of the sweep tests: paths, running the sweep, comparable rows, a Dask cluster on localhost."""
import csv
import json
import os
import signal
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.abspath(os.path.join(HERE, "..", ".."))
SWEEP = os.path.join(REPO, "sim", "sweep", "run_sweep.py")
SIM = os.environ.get("STRIDE_SIM", os.path.join(REPO, "build", "bin", "stride-sim"))
WORK = os.environ.get("SWEEP_TEST_WORK", tempfile.gettempdir())
PYTHON = "/usr/bin/python3"
sys.path.insert(0, os.path.join(REPO, "sim", "sweep"))

KEY = ("variant", "engine", "body", "direction_deg", "pulse_s", "phase_index", "magnitude_Ns")
# Columns that measure the machine, not the run.
TIMING = ("wall_s", "peak_cycle_ms", "solve_ms_max")


def fresh_dir(name):
    return tempfile.mkdtemp(prefix=f"{name}-", dir=WORK)


def sweep_command(sweep_file, out_dir, *extra, sim=SIM):
    return [PYTHON, SWEEP, os.path.join(HERE, sweep_file), "--out", out_dir, "--sim", sim, "--no-progress",
            "--jstar", os.path.join(out_dir, "no-stride-jstar"), *extra]


def run_sweep(sweep_file, out_dir, *extra, sim=SIM, check=True):
    proc = subprocess.run(sweep_command(sweep_file, out_dir, *extra, sim=sim), capture_output=True, text=True)
    if check and proc.returncode != 0:
        raise AssertionError(f"sweep failed ({proc.returncode}):\n{proc.stderr}")
    return proc


def read_rows(out_dir):
    with open(os.path.join(out_dir, "runs.csv"), newline="") as f:
        return list(csv.DictReader(f))


def comparable(rows, out_dir):
    """Rows without the timing columns, the command's output folder replaced, sorted by their key."""
    from stride_sweep.rows import row_key
    out = []
    for r in rows:
        r = {k: v for k, v in r.items() if k not in TIMING}
        r["command"] = r["command"].replace(os.path.abspath(out_dir), "OUT")
        out.append(r)
    return sorted(out, key=row_key)


def summary(out_dir):
    with open(os.path.join(out_dir, "summary.json")) as f:
        return json.load(f)


def wait_for(predicate, timeout, what):
    end = time.monotonic() + timeout
    while time.monotonic() < end:
        if predicate():
            return
        time.sleep(0.01)
    raise AssertionError(f"timed out waiting for {what}")


def children(pid):
    """PIDs whose parent is pid (from /proc)."""
    found = []
    for entry in os.listdir("/proc"):
        if entry.isdigit():
            try:
                with open(f"/proc/{entry}/stat") as f:
                    fields = f.read().rsplit(")", 1)[1].split()
            except OSError:
                continue
            if int(fields[1]) == pid:
                found.append(int(entry))
    return found


class DaskCluster:
    """A real `dask scheduler` on 127.0.0.1 (a free port) and `dask worker` processes; stops exactly the
    processes it started."""

    def __init__(self, workers=2):
        self.dir = fresh_dir("dask")
        self.scheduler_file = os.path.join(self.dir, "scheduler.json")
        self.procs = []
        self.scheduler = self._start(["dask", "scheduler", "--host", "127.0.0.1", "--port", "0", "--no-dashboard",
                                      "--scheduler-file", self.scheduler_file], "scheduler")
        wait_for(lambda: os.path.exists(self.scheduler_file), 60, "the Dask scheduler")
        wait_for(self._readable, 10, "the scheduler file")
        self.workers = [self.add_worker(i) for i in range(workers)]

    def _readable(self):
        try:
            with open(self.scheduler_file) as f:
                self.address = json.load(f)["address"]
            return True
        except (OSError, ValueError, KeyError):
            return False

    def _start(self, command, name):
        log = open(os.path.join(self.dir, f"{name}.log"), "w")
        proc = subprocess.Popen(command, stdout=log, stderr=subprocess.STDOUT)
        self.procs.append(proc)
        return proc

    def add_worker(self, index):
        """A worker without nanny: the process that runs the tasks is the one started (and killed) here."""
        return self._start(["dask", "worker", self.address, "--nthreads", "1", "--no-nanny", "--no-dashboard",
                            "--host", "127.0.0.1", "--name", f"w{index}"], f"worker{index}")

    def wait_workers(self, count):
        from distributed import Client
        with Client(self.address, timeout="30s") as client:
            client.wait_for_workers(count, timeout=60)

    def stop(self):
        for proc in reversed(self.procs):
            if proc.poll() is None:
                proc.send_signal(signal.SIGTERM)
        for proc in self.procs:
            try:
                proc.wait(timeout=20)
            except subprocess.TimeoutExpired:
                proc.kill()
                proc.wait()

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.stop()
