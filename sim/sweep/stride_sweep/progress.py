"""Progress with ETA (tqdm) over the runs still to do. A bisecting cell's count is an estimate (high + its
halvings) until the cell ends; runs reused from runs.csv take no time and are left out of the count."""
import logging
import sys
import time

from tqdm import tqdm

log = logging.getLogger("stride.sweep")


class _CellCount:
    def __init__(self, estimate):
        self.estimate, self.reused, self.ran, self.closed = estimate, 0, 0, False

    def share(self):
        """Runs of this cell the bar counts: what ran, plus what is still expected while it is open."""
        return self.ran if self.closed else max(self.estimate - self.reused, self.ran)


class Progress:
    def __init__(self, searches, enabled=True):
        self.cells = {id(s): _CellCount(s.expected_runs()) for s in searches}
        self.fell = 0
        self.done = 0  # counted here: a disabled tqdm bar does not count its updates
        # disable=None: a bar on a terminal; elsewhere (ctest, a pipe) a log line every 30 s instead.
        self.bar = tqdm(total=self._total(), unit="run", dynamic_ncols=True, file=sys.stderr,
                        disable=None if enabled else True, smoothing=0.1)
        self._last_log = self._started = time.monotonic()

    def _total(self):
        return sum(c.share() for c in self.cells.values())

    def reused(self, search, row):
        self.cells[id(search)].reused += 1
        self._retotal()

    def advance(self, search, row):
        self.cells[id(search)].ran += 1
        self.done += 1
        self.fell += row["survived"] != "true"
        self._retotal()
        self.bar.set_postfix_str(f"fell {self.fell}", refresh=False)
        self.bar.update(1)
        self._log_now_and_then()

    def cell_done(self, search):
        self.cells[id(search)].closed = True
        self._retotal()

    def _retotal(self):
        self.bar.total = self._total()

    def _log_now_and_then(self):
        if not self.bar.disable:
            return
        now = time.monotonic()
        if now - self._last_log < 30:
            return
        self._last_log = now
        rate = self.done / max(now - self._started, 1e-9)
        left = max(self._total() - self.done, 0)
        log.info("%d run(s) done (%d not survived), about %d left, ETA %.0f s", self.done, self.fell, left,
                 left / rate if rate else float("nan"))

    def close(self):
        self.bar.close()
