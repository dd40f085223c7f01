"""runs.csv: every finished run appended and flushed at once; read back on restart so nothing is redone."""
import csv
import io
import logging
import os

from .rows import COLUMNS, row_key

log = logging.getLogger("stride.sweep")


class StoreError(Exception):
    pass


class RunStore:
    def __init__(self, path):
        self.path = path
        self.rows = {}
        self._load()
        self._file = open(path, "a", newline="")
        if os.path.getsize(path) == 0:
            self._write(COLUMNS)

    def _load(self):
        if not os.path.exists(self.path):
            return
        with open(self.path, newline="") as f:
            text = f.read()
        if not text:
            return
        complete = text if text.endswith("\n") else text[: text.rfind("\n") + 1]
        if len(complete) != len(text):
            # A sweep killed while writing its last row: that run is redone.
            log.warning("%s: dropping an incomplete last line (an interrupted write)", self.path)
            with open(self.path, "w", newline="") as f:
                f.write(complete)
        reader = csv.reader(io.StringIO(complete))
        header = next(reader, None)
        if header != COLUMNS:
            raise StoreError(f"{self.path}:1: the header is not the one of runs.csv (another program's file? "
                             "use another --out)")
        for line, values in enumerate(reader, start=2):
            if len(values) != len(COLUMNS):
                raise StoreError(f"{self.path}:{line}: {len(values)} fields, expected {len(COLUMNS)}")
            row = dict(zip(COLUMNS, values))
            self.rows.setdefault(row_key(row), row)

    def _write(self, values):
        buffer = io.StringIO()
        csv.writer(buffer, lineterminator="\n").writerow(values)
        self._file.write(buffer.getvalue())  # one write per row: a kill leaves at most one partial line
        self._file.flush()
        os.fsync(self._file.fileno())

    def get(self, key):
        return self.rows.get(key)

    def append(self, row):
        self._write([row[c] for c in COLUMNS])
        self.rows[row_key(row)] = row

    def close(self):
        self._file.close()
