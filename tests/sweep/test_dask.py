"""The sweep on a real Dask distributed cluster on localhost (`dask scheduler` and two `dask worker`
processes): the rows equal the local pool's; a worker killed while it runs a task loses no result."""
import os
import signal
import subprocess
import sys
import unittest

import sweep_testing as t


class DaskMatchesLocal(unittest.TestCase):
    def test_rows_equal_the_local_pool(self):
        local = t.fresh_dir("dask-local")
        t.run_sweep("tiny.xml", local, "--jobs", "2", "--no-figures")
        with t.DaskCluster(workers=2) as cluster:
            cluster.wait_workers(2)
            out = t.fresh_dir("dask")
            proc = t.run_sweep("tiny.xml", out, "--scheduler", cluster.address, "--no-figures")
        self.assertIn("2 worker(s)", proc.stderr)
        self.assertEqual(t.comparable(t.read_rows(out), out), t.comparable(t.read_rows(local), local))
        self.assertEqual(t.summary(out)["cells"], t.summary(local)["cells"])


class WorkerDeath(unittest.TestCase):
    def test_a_worker_killed_mid_run_loses_no_result(self):
        """Worker 0 is SIGKILLed while one of its stride-sim processes runs (seen in /proc as its child):
        that run dies with it (stride-sim gets SIGKILL when its parent dies), Dask reruns the task on worker 1,
        and the sweep ends with every row, each once. ODE runs (about 2 s each) leave time to see the child."""
        with t.DaskCluster(workers=2) as cluster:
            cluster.wait_workers(2)
            victim = cluster.workers[0]
            out = t.fresh_dir("dask-death")
            command = t.sweep_command("tiny.xml", out, "--scheduler", cluster.address, "--engine", "ode",
                                      "--no-figures")
            sweep = subprocess.Popen(command, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
            t.wait_for(lambda: t.children(victim.pid), 120, "a stride-sim run on worker 0")
            victim.send_signal(signal.SIGKILL)
            victim.wait()
            _, stderr = sweep.communicate(timeout=300)
        self.assertEqual(sweep.returncode, 0, stderr)
        rows = t.read_rows(out)
        self.assertEqual(len(rows), 8)
        self.assertEqual(len({tuple(r[c] for c in t.KEY) for r in rows}), 8)
        self.assertIn("abandoned run folder(s) removed", stderr)  # the run the dead worker never finished
        self.assertEqual(os.listdir(os.path.join(out, "runs")).__len__(), 8)


if __name__ == "__main__":
    # test_dask.py local|death runs one of the two (ctest registers them separately)
    chosen = {"local": "DaskMatchesLocal", "death": "WorkerDeath"}.get(sys.argv[1] if len(sys.argv) > 1 else "")
    if chosen:
        sys.argv.pop(1)
    unittest.main(defaultTest=chosen)
