"""Stride's per-cycle logs (``log.stlog``, docs/logs.md) as pandas DataFrames, in one call::

    import stride.log
    df = stride.log.load("out/reach_push/log.stlog")     # one row per control cycle, a column per element
    df = stride.log.load(path, columns=["com_*", "tau"], start=2.0, stop=4.0)
    df.attrs["units"]["com_x"]                            # 'm'
    stride.log.columns(path)                              # name, quantity, unit, format, wall_clock
    stride.log.info(path)                                 # metadata, rows, chunks, whether the file was cut

A run killed mid-way reads up to its last complete chunk (``info(path)["cut"]`` says so). Columns are
selected by shell globs on a column's name or its quantity, as ``stride-log`` does; ``time`` is always kept.
Text columns (``status``, ``solver_status``) are categorical, integer columns (flags, counts) int64.
"""

import fnmatch

from stride._core import LogError, read_log  # noqa: F401  (LogError: a file that is not a log, or damaged)

__all__ = ["LogError", "columns", "info", "load"]


def _matches(column, patterns):
    name, quantity = column[0], column[1]
    return patterns is None or any(fnmatch.fnmatchcase(name, p) or fnmatch.fnmatchcase(quantity, p) for p in patterns)


def _selected(schema, patterns):
    if patterns is not None:
        patterns = [patterns] if isinstance(patterns, str) else list(patterns)
        for p in patterns:
            if not any(_matches(c, [p]) for c in schema):
                raise KeyError(f"columns: {p!r} matches no column of the log (stride.log.columns lists them)")
    chosen = [i for i, c in enumerate(schema) if c[0] == "time" or _matches(c, patterns)]
    return sorted(chosen, key=lambda i: schema[i][0] != "time")


def load(path, columns=None, start=None, stop=None):
    """The log at ``path`` as a DataFrame: one row per cycle; ``columns`` (globs) selects columns, ``start``
    and ``stop`` [s] the rows with start <= time <= stop. ``attrs`` holds ``units``, ``quantities``,
    ``wall_clock`` (columns of measured computing time) and ``metadata`` (what the run was)."""
    import numpy
    import pandas

    raw = read_log(str(path))
    schema, values = raw["columns"], raw["values"]
    chosen = _selected(schema, columns)
    rows = slice(None)
    if start is not None or stop is not None:
        names = [c[0] for c in schema]
        if "time" not in names:
            raise KeyError("start/stop: the log has no 'time' column")
        t = values[:, names.index("time")]
        keep = numpy.ones(len(t), dtype=bool)
        if start is not None:
            keep &= t >= start
        if stop is not None:
            keep &= t <= stop
        rows = keep
    data = {}
    for i in chosen:
        name, _, _, form, _, labels = schema[i]
        x = values[rows, i]
        if form == "text":
            data[name] = pandas.Categorical.from_codes(x.astype(numpy.int64), categories=labels)
        elif form == "integer" and numpy.isfinite(x).all():
            data[name] = x.astype(numpy.int64)
        else:
            data[name] = x
    frame = pandas.DataFrame(data, copy=False)
    frame.attrs["units"] = {schema[i][0]: schema[i][2] for i in chosen}
    frame.attrs["quantities"] = {schema[i][0]: schema[i][1] for i in chosen}
    frame.attrs["wall_clock"] = [schema[i][0] for i in chosen if schema[i][4]]
    frame.attrs["metadata"] = dict(raw["metadata"])
    return frame


def columns(path):
    """What each column of the log is: a DataFrame with ``column``, ``quantity``, ``unit``, ``format`` and
    ``wall_clock``, in row order."""
    import pandas

    schema = read_log(str(path))["columns"]
    return pandas.DataFrame([c[:5] for c in schema], columns=["column", "quantity", "unit", "format", "wall_clock"])


def info(path):
    """``metadata`` (dict), ``rows``, ``chunks``, ``columns`` (count) and ``cut``: whether the file ends in an
    incomplete chunk (a killed run, or one still writing), with ``trailing_bytes`` not read."""
    raw = read_log(str(path))
    return {
        "metadata": dict(raw["metadata"]),
        "rows": raw["values"].shape[0],
        "columns": raw["values"].shape[1],
        "chunks": raw["chunks"],
        "cut": raw["trailing_bytes"] > 0,
        "trailing_bytes": raw["trailing_bytes"],
    }
