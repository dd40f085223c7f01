"""The sweep loop: each cell asks for its next magnitudes, runs are submitted to a backend, every finished
run is stored at once and fed back to its cell. Cells run in parallel; a bisecting cell runs one at a time."""
import glob
import logging
import os
import shutil

from .bisection import bisection_limit, expected_bisection_runs, grid_limit, next_bisection_probe
from .cells import Run
from .commands import command_text, sim_command
from .rows import make_row, survived

log = logging.getLogger("stride.sweep")


class RunFailed(Exception):
    """stride-sim reported an error (not a fall): the sweep stops, finished rows stay in runs.csv."""


class CellSearch:
    """The magnitudes one cell needs, from the outcomes it has (grid: all at once; bisection: one by one)."""

    def __init__(self, cell, magnitudes):
        self.cell = cell
        self.magnitudes = magnitudes
        self.outcomes = {}
        self.in_flight = set()

    def wanted(self):
        if self.magnitudes.bisect:
            if self.in_flight:
                return []
            m = next_bisection_probe(self.magnitudes.low, self.magnitudes.high, self.magnitudes.resolution,
                                     self.outcomes)
            return [] if m is None else [m]
        return [v for v in self.magnitudes.values if v not in self.outcomes and v not in self.in_flight]

    def limit(self):
        m = self.magnitudes
        if m.bisect:
            return bisection_limit(m.low, m.high, m.resolution, self.outcomes)
        return grid_limit(m.values, self.outcomes)

    def expected_runs(self):
        m = self.magnitudes
        return expected_bisection_runs(m.low, m.high, m.resolution) if m.bisect else len(m.values)


class Sweep:
    def __init__(self, spec, cells, store, backend, out_dir, sim_binary, keep_logs, progress):
        self.spec = spec
        self.variants = {v.name: v for v in spec.variants}
        self.searches = [CellSearch(c, spec.magnitudes) for c in cells]
        self.store = store
        self.backend = backend
        self.out_dir = out_dir
        self.sim_binary = sim_binary
        self.keep_logs = keep_logs
        self.progress = progress
        self.tasks = {}
        self.reused = 0
        self.ran = 0
        self.search_rows = {}

    def run(self):
        """Runs every cell to its end; returns the searches (with their outcomes)."""
        for search in self.searches:
            self._advance(search)
        while self.backend.busy():
            task_id, result = self.backend.next_done()
            search, run, run_dir, command = self.tasks.pop(task_id)
            search.in_flight.discard(run.magnitude_Ns)
            if isinstance(result, BaseException):
                raise RunFailed(f"run {run.folder_name()} failed: {result!r}")
            if not result["ok"]:
                raise RunFailed(f"stride-sim exited with status {result['returncode']} for {run.folder_name()}:\n"
                                f"{result['stderr'].strip()}\ncommand: {command}")
            row = make_row(run, result["summary"], result["wall_s"], os.path.relpath(run_dir, self.out_dir),
                           command)
            self.store.append(row)
            self.ran += 1
            self._record(search, run, row)
            self.progress.advance(search, row)
            self._advance(search)
        return self.searches

    def _advance(self, search):
        """Feeds a cell the stored outcomes it asks for, then submits what is left to run."""
        while True:
            wanted = search.wanted()
            if not wanted:
                break
            missing = []
            for m in wanted:
                run = Run(search.cell, m)
                row = self.store.get(run.key())
                if row is None:
                    missing.append(run)
                else:
                    self.reused += 1
                    self._record(search, run, row)
                    self.progress.reused(search, row)
            if missing:
                for run in missing:
                    self._submit(search, run)
                break
        if not search.in_flight:
            self.progress.cell_done(search)  # nothing wanted and nothing running: the cell is decided

    def _record(self, search, run, row):
        search.outcomes[run.magnitude_Ns] = survived(row)
        self.search_rows.setdefault(search.cell.key(), []).append(row)

    def _submit(self, search, run):
        run_dir = os.path.join(self.out_dir, "runs", run.folder_name())
        command = sim_command(self.spec, self.variants, run, self.sim_binary, run_dir)
        text = command_text(command)
        task_id = run.folder_name()  # a run is submitted at most once per sweep
        self.tasks[task_id] = (search, run, run_dir, text)
        search.in_flight.add(run.magnitude_Ns)
        self.backend.submit(task_id, {"command": command, "run_dir": run_dir, "keep_logs": self.keep_logs,
                                      "command_text": text})


def remove_abandoned_attempts(out_dir):
    """Folders of runs that never finished (a worker lost, a sweep stopped); their runs were redone or will
    be. Returns how many were removed."""
    abandoned = glob.glob(os.path.join(out_dir, "runs", "*.attempt-*"))
    for path in abandoned:
        shutil.rmtree(path, ignore_errors=True)
    return len(abandoned)
