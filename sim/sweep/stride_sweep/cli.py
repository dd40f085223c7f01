"""stride sweep FILE [options]: the push-recovery map of a sweep file (docs/sweeps.md)."""
import argparse
import dataclasses
import logging
import os
import signal
import sys

from .backends import BackendError, DaskBackend, LocalBackend
from .cells import expand_cells
from .driver import RunFailed, Sweep, remove_abandoned_attempts
from .model_limit import compute_model_limits
from .progress import Progress
from .rows import SummaryError
from .settings import SettingsMismatch, check_or_write
from .spec import ENGINES, load_sweep
from .store import RunStore, StoreError
from .summary import write_summary
from .tables import write_tables
from .xmlfile import SweepFileError

log = logging.getLogger("stride.sweep")
REPO = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", "..", ".."))


class _Formatter(logging.Formatter):
    """spdlog's default look: [2024-01-01 12:00:00.123] [info] message."""

    def format(self, record):
        stamp = self.formatTime(record, "%Y-%m-%d %H:%M:%S") + f".{int(record.msecs):03d}"
        return f"[{stamp}] [{record.levelname.lower()}] {record.getMessage()}"


def _parser():
    p = argparse.ArgumentParser(prog="stride sweep", description=__doc__.split("\n")[0])
    p.add_argument("file", metavar="FILE", help="sweep file (configs/sweeps/*.xml)")
    p.add_argument("--engine", choices=ENGINES, help="run only this engine (replaces the file's <engines>)")
    p.add_argument("--variants", metavar="NAME[,NAME...]",
                   help="run only these variants of the file (its order kept; default: all)")
    p.add_argument("--out", metavar="DIR", help="output folder (default: out/sweeps/<name>[_<engine>])")
    p.add_argument("--jobs", type=int, metavar="N", help="local pool size (default: one per core the process may use)")
    p.add_argument("--scheduler", metavar="tcp://HOST:PORT", help="run on this Dask distributed scheduler")
    p.add_argument("--keep-logs", action="store_true", help="keep each run's log.stlog and footsteps_plan.csv")
    p.add_argument("--sim", metavar="EXE", default=os.path.join(REPO, "build", "bin", "stride-sim"),
                   help="stride-sim binary (default: build/bin/stride-sim)")
    p.add_argument("--jstar", metavar="EXE", default=os.path.join(REPO, "build", "bin", "stride-jstar"),
                   help="stride-jstar binary for the model limit (default: build/bin/stride-jstar)")
    p.add_argument("--no-progress", action="store_true", help="no progress bar (log lines instead)")
    p.add_argument("--no-figures", action="store_true", help="write runs.csv and summary.json only")
    return p


def _prepare(args):
    spec = load_sweep(args.file)
    if args.engine:
        spec = dataclasses.replace(spec, engines=(args.engine,))
    if args.variants:
        spec = dataclasses.replace(spec, variants=_selected_variants(spec.variants, args.variants))
    if args.jobs is not None and args.jobs < 1:
        raise SystemExit(_usage("--jobs must be at least 1"))
    if args.jobs is not None and args.scheduler:
        raise SystemExit(_usage("--jobs is for the local pool; Dask's workers set their own threads"))
    if not os.path.isfile(args.sim):
        raise RunFailed(f"stride-sim not found at {args.sim} (build it: ./stride build)")
    default_out = os.path.join(REPO, "out", "sweeps", spec.name + (f"_{args.engine}" if args.engine else ""))
    out_dir = os.path.abspath(args.out or default_out)
    os.makedirs(os.path.join(out_dir, "runs"), exist_ok=True)
    return spec, out_dir


def _selected_variants(variants, names):
    """The variants named in `names` (comma-separated), in the file's order; an unknown name is a usage error."""
    wanted = [n.strip() for n in names.split(",") if n.strip()]
    known = [v.name for v in variants]
    unknown = [n for n in wanted if n not in known]
    if unknown or not wanted:
        raise SystemExit(_usage(f"--variants {names!r}: no variant {', '.join(map(repr, unknown)) or 'named'} in "
                                f"the file; it has {', '.join(known)}"))
    return tuple(v for v in variants if v.name in wanted)


def _usage(message):
    _parser().print_usage(sys.stderr)
    print(f"stride sweep: error: {message}", file=sys.stderr)
    return 2


def _finish(spec, out_dir, sweep, store, args):
    cells = [s.cell for s in sweep.searches]
    limits = compute_model_limits(spec, cells, args.jstar, out_dir)
    if not limits.available:
        log.warning("%s", limits.reason)
    counts = {"total": len(store.rows), "this_sweep": sweep.ran + sweep.reused, "ran_now": sweep.ran,
              "reused": sweep.reused}
    summary = write_summary(os.path.join(out_dir, "summary.json"), spec, sweep.searches, sweep.search_rows,
                            limits, counts, out_dir)
    write_tables(summary, os.path.join(out_dir, "tables.md"))
    if not args.no_figures:
        from .figures import write_figures
        figures = write_figures(summary, out_dir)
        log.info("%d figure(s) written", len(figures))
    for a in summary["all_phase_limits"]:
        limit = (f"survived {a['limit_Ns']:g} N·s at every phase" if a["limit_Ns"] is not None else
                 f"fell at the smallest magnitude tried in phase {a['weakest_phase_index']}")
        log.info("%s %s %s pulse %g s direction %g°: %s", a["variant"], a["engine"], a["body"], a["pulse_s"],
                 a["direction_deg"], limit)
    log.info("results: %s (runs.csv, summary.json, tables.md, figures)", out_dir)


def run(args):
    spec, out_dir = _prepare(args)
    check_or_write(out_dir, spec)
    store = RunStore(os.path.join(out_dir, "runs.csv"))
    cells = expand_cells(spec)
    backend = DaskBackend(args.scheduler) if args.scheduler else LocalBackend(args.jobs)
    log.info("sweep %s: %d cell(s), %s, %d finished run(s) already in %s", spec.name, len(cells),
             backend.describe(), len(store.rows), os.path.join(out_dir, "runs.csv"))
    progress = None
    sweep = None
    try:
        sweep = Sweep(spec, cells, store, backend, out_dir, os.path.abspath(args.sim), args.keep_logs, None)
        progress = Progress(sweep.searches, enabled=not args.no_progress)
        sweep.progress = progress
        sweep.run()
        progress.close()
        backend.close()
    except BaseException:
        if progress is not None:
            progress.close()
        backend.close(cancel=True)
        store.close()
        kept = len(store.rows)
        log.info("stopped: %d finished run(s) kept in runs.csv; the same command resumes", kept)
        raise
    log.info("%d run(s) done now, %d reused from runs.csv", sweep.ran, sweep.reused)
    abandoned = remove_abandoned_attempts(out_dir)
    if abandoned:
        log.info("%d abandoned run folder(s) removed (runs lost with a worker or a stopped sweep, redone)",
                 abandoned)
    _finish(spec, out_dir, sweep, store, args)
    store.close()
    return 0


def _interrupt(signum, _frame):
    raise KeyboardInterrupt(signal.Signals(signum).name)


def main(argv=None):
    handler = logging.StreamHandler(sys.stderr)
    handler.setFormatter(_Formatter())
    logging.basicConfig(level=logging.INFO, handlers=[handler])
    logging.getLogger("matplotlib").setLevel(logging.WARNING)
    signal.signal(signal.SIGTERM, _interrupt)
    args = _parser().parse_args(argv)
    try:
        return run(args)
    except (SweepFileError, StoreError, SettingsMismatch, BackendError, RunFailed, SummaryError) as e:
        log.error("%s", e)
        return 1
    except KeyboardInterrupt:
        log.warning("interrupted")
        return 130
