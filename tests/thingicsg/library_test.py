#!/usr/bin/env python3
"""thingicsg/run --library on a folder of the user's own models, references made by openscad
on the fly and cached: a 3D .scad and a 2D .csg match their references; a model on which
csgeval dies by a signal is a `crash` row, locally and on Dask; a model whose run kills the
Dask worker itself (every time, on every worker) is a `crash` row too, never a lost model; a
second run reuses the cached references; both ways give the same rows."""

import json
import shutil
import stat
import tempfile
import unittest
from pathlib import Path

import support
from csgeval_regression.report import comparable
from dask_test import cluster_modules

MODELS = {
    "parts/bracket.scad": "difference() { cube([4, 3, 2]); translate([1, 1, -1]) cylinder(r = 0.5, h = 4, $fn = 12); }\n",
    "ring.csg": "difference() {\n\tcircle($fn = 16, $fa = 12, $fs = 2, r = 2);\n"
                "\tcircle($fn = 16, $fa = 12, $fs = 2, r = 1);\n}\n",
    "crash_csgeval.csg": "cube(size = [1, 1, 1], center = false);\n",
    "kill_worker.csg": "cube(size = [2, 2, 2], center = false);\n",
}
# csgeval, except on the two models above: it dies of SIGSEGV, or kills its parent (a Dask worker).
WRAPPER = """#!/bin/sh
case "$1" in
  *crash_csgeval.csg) kill -SEGV $$ ;;
  *kill_worker.csg) kill -KILL $PPID; exit 3 ;;
esac
exec {csgeval} "$@"
"""


def setUpModule():
    Library.make()


def tearDownModule():
    if hasattr(Library, "tmp"):
        Library.tmp.cleanup()


class Library(unittest.TestCase):
    @classmethod
    def make(cls):
        """The library, and its local run (shared by both classes: the module's fixture)."""
        support.tools()
        if shutil.which("openscad") is None:
            raise unittest.SkipTest("no openscad (the references are made by it)")
        cls.tmp = tempfile.TemporaryDirectory()
        root = Path(cls.tmp.name)
        cls.library, cls.cache = root / "library", root / "cache"
        for name, text in MODELS.items():
            (cls.library / name).parent.mkdir(parents=True, exist_ok=True)
            (cls.library / name).write_text(text)
        cls.csgeval = root / "csgeval"
        cls.csgeval.write_text(WRAPPER.format(csgeval=Path(support.paths.csgeval).resolve()))
        cls.csgeval.chmod(cls.csgeval.stat().st_mode | stat.S_IXUSR)
        cls.local = cls.run_on(root / "local", "--jobs", "2", "--only", "^(?!kill_worker)")
        cls.cached = sorted(cls.cache.iterdir())  # before another test's run adds kill_worker's

    @classmethod
    def run_on(cls, report, *args):
        proc = support.run_runner("--library", cls.library, "--reference-cache", cls.cache, "--report", report,
                                  "--csgeval", cls.csgeval, "--meshdiff", support.paths.meshdiff, *args,
                                  timeout=600)
        rows = json.loads((report / "report.json").read_text())["models"]
        return proc, {r["model"]: r for r in rows}

    def test_the_models_match_their_references_made_by_openscad(self):
        proc, rows = self.local
        self.assertEqual(rows["parts/bracket.scad"]["status"], "match", rows["parts/bracket.scad"])
        self.assertEqual(rows["parts/bracket.scad"]["ref_status"], "ok")
        self.assertEqual(rows["ring.csg"]["status"], "match", rows["ring.csg"])
        self.assertEqual(rows["ring.csg"]["ref_status"], "2d")
        self.assertEqual(sorted(rows["parts/bracket.scad"]["pictures"]), ["ours", "reference"])

    def test_a_csgeval_crash_is_a_crash_row_and_fails_the_run(self):
        proc, rows = self.local
        self.assertEqual(rows["crash_csgeval.csg"]["status"], "crash")
        self.assertIn("signal 11", rows["crash_csgeval.csg"]["note"])
        self.assertEqual(proc.returncode, 1)
        self.assertIn("FAIL: crash_csgeval.csg: crash", proc.stdout)

    def test_the_references_are_cached_and_reused(self):
        entries = [e for e in self.cached if e.suffix == ".json"]
        self.assertEqual(len(entries), 3)  # bracket, ring, crash_csgeval
        statuses = sorted(json.loads(e.read_text())["status"] for e in entries)
        self.assertEqual(statuses, ["2d", "ok", "ok"])
        self.assertEqual(sorted(e.suffix for e in self.cached), [".3mf", ".3mf", ".json", ".json", ".json", ".svg"])
        made = {e: e.stat().st_mtime_ns for e in self.cached}
        proc, rows = self.run_on(Path(self.tmp.name) / "again", "--only", "^(?!kill_worker)", "--no-images")
        self.assertEqual({e: e.stat().st_mtime_ns for e in self.cached}, made)
        self.assertEqual(rows["parts/bracket.scad"]["status"], "match")



class OnDask(unittest.TestCase):
    """The same library on a LocalCluster of 2 worker processes, in two runs: the models that
    do not kill workers (a worker that dies takes the tasks it holds down with it, which would
    count a failure against them too), then the one that does."""

    @classmethod
    def setUpClass(cls):
        cluster_modules()
        import dask
        from distributed import LocalCluster

        # One death per task before the scheduler gives up on it (the default is 3).
        with dask.config.set({"distributed.scheduler.allowed-failures": 1}):
            cls.cluster = LocalCluster(n_workers=2, threads_per_worker=1, processes=True, host="127.0.0.1",
                                       dashboard_address="127.0.0.1:0")

    @classmethod
    def tearDownClass(cls):
        cls.cluster.close()

    def run_on_dask(self, name, only):
        return Library.run_on(Path(Library.tmp.name) / name, "--scheduler", self.cluster.scheduler_address,
                              "--only", only)

    def test_the_same_rows_as_locally_a_csgeval_crash_included(self):
        proc, rows = self.run_on_dask("dask", "^(?!kill_worker)")
        self.assertEqual(proc.returncode, 1, proc.stdout[-2000:])
        self.assertEqual({m: comparable(r) for m, r in rows.items()},
                         {m: comparable(r) for m, r in Library.local[1].items()})

    def test_a_model_that_kills_every_worker_it_runs_on_is_a_crash_row(self):
        proc, rows = self.run_on_dask("dask-killer", "^kill_worker")
        self.assertEqual(proc.returncode, 1, proc.stdout[-2000:])
        self.assertEqual(rows["kill_worker.csg"]["status"], "crash")
        self.assertIn("every Dask worker that ran it died", rows["kill_worker.csg"]["note"])


if __name__ == "__main__":
    support.main()
