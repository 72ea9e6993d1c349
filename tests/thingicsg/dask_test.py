#!/usr/bin/env python3
"""thingicsg/run --scheduler on a Dask LocalCluster of 2 worker processes on the loopback
interface: the fast subset, with one worker killed (SIGKILL) while it runs a model, gives the
report of the local run (--baseline: the fast subset's ctest report): the same models, statuses,
metrics, notes and pictures. The killed worker's children die with it (no csgeval left behind),
and its model is run again elsewhere."""

import json
import os
import signal
import subprocess
import sys
import tempfile
import time
import unittest
from pathlib import Path

import support

from csgeval_regression.report import comparable

POLL = 0.02  # seconds between looks at the workers' processes (the event is what we wait for)


def cluster_modules():
    try:
        import distributed  # noqa: F401
        import psutil  # noqa: F401
    except ImportError as e:
        raise unittest.SkipTest(f"{e.name} is not installed (tools/install-deps.sh installs thingicsg/requirements.txt)")


def csgeval_running_on(worker_pid, csgeval):
    """The model csgeval is evaluating under this worker process right now, if any."""
    import psutil

    try:
        for child in psutil.Process(worker_pid).children(recursive=True):
            cmd = child.cmdline()
            if cmd and cmd[0] == csgeval:
                return child, cmd[1]
    except psutil.Error:  # the process ended while we looked
        pass
    return None, None


def journal_lines(report):
    try:
        return len((report / "rows.jsonl").read_text().splitlines())
    except FileNotFoundError:
        return 0


class KilledWorker(unittest.TestCase):
    def test_a_worker_killed_mid_model_changes_nothing_in_the_report(self):
        cluster_modules()
        import psutil
        from distributed import LocalCluster

        support.corpus()
        tools = support.tools()
        baseline_file = Path(support.paths.baseline or "") / "report.json"
        if not baseline_file.exists():
            raise unittest.SkipTest(f"no local baseline {baseline_file} (the thingicsg_fast run makes it)")
        baseline = json.loads(baseline_file.read_text())
        csgeval = str(Path(support.paths.csgeval).resolve())

        with tempfile.TemporaryDirectory() as tmp, \
                LocalCluster(n_workers=2, threads_per_worker=1, processes=True, host="127.0.0.1",
                             dashboard_address="127.0.0.1:0") as cluster:
            report = Path(tmp) / "report"
            workers = [n.process.pid for n in cluster.workers.values()]
            run = subprocess.Popen([sys.executable, str(support.RUNNER), "--subset", "fast",
                                    "--scheduler", cluster.scheduler_address, "--corpus", support.paths.corpus,
                                    "--report", report, "--csgeval-threads", "1", *tools],
                                   stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
            victim = model = None
            deadline = time.monotonic() + 300
            # The event: a few models done, and a worker running csgeval on the next one.
            while victim is None and run.poll() is None and time.monotonic() < deadline:
                if journal_lines(report) >= 5:
                    for pid in workers:
                        child, model = csgeval_running_on(pid, csgeval)
                        if child is not None:
                            victim, orphans = pid, [child]
                            break
                time.sleep(POLL)
            self.assertIsNotNone(victim, "no worker was seen running csgeval")
            orphans += [c for c in psutil.Process(victim).children(recursive=True) if c not in orphans]
            os.kill(victim, signal.SIGKILL)
            output, _ = run.communicate(timeout=600)
            _, alive = psutil.wait_procs(orphans, timeout=30)
            self.assertEqual(alive, [], "the killed worker's children outlived it")
            self.assertFalse(psutil.pid_exists(victim) and psutil.Process(victim).status() != psutil.STATUS_ZOMBIE)
            self.assertEqual(run.returncode, 0, output[-3000:])
            result = json.loads((report / "report.json").read_text())

        rows = {r["model"]: comparable(r) for r in result["models"]}
        expected = {r["model"]: comparable(r) for r in baseline["models"]}
        self.assertEqual(sorted(rows), sorted(expected))
        killed_model = next(m for m in rows if model.endswith(m))
        self.assertEqual(rows[killed_model], expected[killed_model])
        for name in expected:
            self.assertEqual(rows[name], expected[name], name)
        self.assertEqual(result["summary"]["counts"], baseline["summary"]["counts"])


if __name__ == "__main__":
    support.main()
