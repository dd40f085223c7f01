"""Where runs execute: a local pool of stride-sim processes, or a Dask distributed scheduler.

Both offer submit(task_id, task) and next_done() -> (task_id, result or exception), so the sweep's logic
(adaptive: a cell's next magnitude depends on the last outcome) is the same for both.
"""
import concurrent.futures as cf
import logging
import os
import threading
import uuid

from . import runner

log = logging.getLogger("stride.sweep")


class BackendError(Exception):
    pass


def default_jobs():
    """One stride-sim per core this process may run on (its affinity mask, e.g. under taskset or a
    container's cpuset), else per core of the machine: each run is single-threaded."""
    try:
        return max(1, len(os.sched_getaffinity(0)))
    except (AttributeError, OSError):
        return os.cpu_count() or 1


class LocalBackend:
    """Threads that each wait on one stride-sim process: the processes do the work, one per core."""

    def __init__(self, jobs):
        self.jobs = jobs or default_jobs()
        self._pool = cf.ThreadPoolExecutor(max_workers=self.jobs, thread_name_prefix="run")
        self._pending = {}
        self._live = set()  # running stride-sim processes, killed when the sweep is stopped
        self._lock = threading.Lock()
        self._stopping = False

    def _started(self, proc):
        with self._lock:
            self._live.add(proc)
            if self._stopping:
                proc.kill()

    def _ended(self, proc):
        with self._lock:
            self._live.discard(proc)

    def describe(self):
        return f"local pool of {self.jobs} process(es)"

    def submit(self, task_id, task):
        self._pending[self._pool.submit(runner.run_task, task, self._started, self._ended)] = task_id

    def next_done(self):
        done, _ = cf.wait(self._pending, return_when=cf.FIRST_COMPLETED)
        future = next(iter(done))
        task_id = self._pending.pop(future)
        error = future.exception()
        return task_id, (error if error is not None else future.result())

    def busy(self):
        return bool(self._pending)

    def close(self, cancel=False):
        if cancel:
            with self._lock:
                self._stopping = True
                for proc in self._live:
                    proc.kill()
        self._pool.shutdown(wait=True, cancel_futures=cancel)


class DaskBackend:
    """A Dask distributed scheduler at ADDRESS (tcp://HOST:PORT); a task whose worker dies is rerun by Dask on
    another worker (its allowed-failures rule), and the sweep sees only the completed result."""

    def __init__(self, address):
        try:
            import cloudpickle
            from distributed import Client, as_completed
        except ImportError as e:
            raise BackendError(f"--scheduler needs Dask distributed (Debian python3-distributed): {e}") from None
        # Shipped by value: the workers need not import the sweep's package.
        cloudpickle.register_pickle_by_value(runner)
        try:
            self._client = Client(address, timeout="20s")
        except (OSError, TimeoutError) as e:
            raise BackendError(f"cannot reach the Dask scheduler at {address}: {e}") from None
        self._as_completed = as_completed()
        self._pending = {}
        self._futures = {}
        self._session = uuid.uuid4().hex[:8]  # keys unique even on a scheduler that saw an earlier sweep
        self.address = address

    def describe(self):
        workers = self._client.scheduler_info().get("workers", {})
        threads = sum(w.get("nthreads", 0) for w in workers.values())
        return f"Dask scheduler {self.address} ({len(workers)} worker(s), {threads} thread(s))"

    def submit(self, task_id, task):
        # pure=False: a run is never deduplicated against another one by Dask's hashing.
        future = self._client.submit(runner.run_task, task, pure=False, key=f"run-{self._session}-{task_id}")
        self._pending[future.key] = task_id
        self._futures[future.key] = future
        self._as_completed.add(future)

    def next_done(self):
        future = next(self._as_completed)
        task_id = self._pending.pop(future.key)
        self._futures.pop(future.key, None)
        if future.status == "error":
            return task_id, future.exception()
        if future.status == "cancelled":
            return task_id, BackendError("the task was cancelled by the scheduler")
        return task_id, future.result()

    def busy(self):
        return bool(self._pending)

    def close(self, cancel=False):
        if cancel and self._pending:
            self._client.cancel(list(self._futures.values()))
        self._client.close()
