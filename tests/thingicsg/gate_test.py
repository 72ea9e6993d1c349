#!/usr/bin/env python3
"""The regression gate (thingicsg/gate.py) on the figures expected.json records: a recorded
`differs` model passes as recorded and within the float-noise margin, fails when a metric gets
worse; `skipped` fails both ways; and, end to end, a deliberately worsened model run through
thingicsg/run against a scratch copy of the corpus fails the gate while the unchanged one passes."""

import copy
import json
import shutil
import tempfile
import unittest
from pathlib import Path

import support
from csgeval_regression import gate, judge

EXPECTED = json.loads(support.EXPECTED.read_text())["models"]
DIFFERS = {m: e for m, e in EXPECTED.items() if e["status"] == "differs"}


def recorded_row(model):
    """A row that reproduces exactly what expected.json records for a `differs` model."""
    e = DIFFERS[model]
    return {"model": model, "ref_status": "ok", "status": "differs", "differs": list(e["differs"]),
            "metrics": copy.deepcopy(e["metrics"]), "note": "differs: " + ", ".join(e["differs"])}


def failures_of(row):
    return gate.regressions([row], EXPECTED)


class RecordedDiffers(unittest.TestCase):
    def test_every_differs_model_records_what_differs_and_by_how_much(self):
        self.assertGreaterEqual(len(DIFFERS), 6)
        for model, e in DIFFERS.items():
            with self.subTest(model=model):
                self.assertTrue(e["differs"])
                for name in e["differs"]:
                    if name in judge.TOLERANCE:
                        self.assertGreater(e["metrics"][name + "_rel"], judge.TOLERANCE[name])
                    else:
                        self.assertNotEqual(*e["metrics"][name])

    def test_the_recorded_figures_pass(self):
        for model in DIFFERS:
            self.assertEqual(failures_of(recorded_row(model)), [], model)

    def test_each_differing_metric_made_worse_fails(self):
        for model, e in DIFFERS.items():
            for name in e["differs"]:
                row = recorded_row(model)
                if name in judge.TOLERANCE:
                    row["metrics"][name + "_rel"] *= 1.5
                else:
                    row["metrics"][name][0] += 1 if row["metrics"][name][0] >= row["metrics"][name][1] else -1
                with self.subTest(model=model, metric=name):
                    failures = failures_of(row)
                    self.assertEqual(len(failures), 1)
                    self.assertIn("differs more than recorded", failures[0])
                    self.assertIn(name, failures[0])

    def test_the_issues_example_a_volume_error_of_half_fails(self):
        row = recorded_row("Basic/cube_cone_1.csg")
        row["metrics"]["volume_rel"] = 0.5
        row["differs"].append("volume")
        self.assertRegex(failures_of(row)[0], r"volume_rel 0\.5 > ")

    def test_float_noise_within_the_margin_passes(self):
        for model, e in DIFFERS.items():
            row = recorded_row(model)
            for name in gate.RELATIVE:
                row["metrics"][name] = e["metrics"][name] * (1 + gate.SLACK / 2) + gate.NOISE / 2
            self.assertEqual(failures_of(row), [], model)

    def test_a_metric_within_tolerance_may_move_within_it_but_not_beyond(self):
        row = recorded_row("BOSL2/spherical_patch.csg")  # differs in volume and area only
        self.assertLess(row["metrics"]["hausdorff_rel"], judge.TOLERANCE["hausdorff"])
        row["metrics"]["hausdorff_rel"] = 0.9 * judge.TOLERANCE["hausdorff"]
        self.assertEqual(failures_of(row), [])
        row["metrics"]["hausdorff_rel"] = 1.1 * judge.TOLERANCE["hausdorff"]
        self.assertIn("hausdorff_rel", failures_of(row)[0])

    def test_an_improvement_is_noted_not_failed(self):
        row = recorded_row("BOSL2/boolean_geometry.csg")
        row["metrics"]["volume_rel"] /= 2
        self.assertEqual(failures_of(row), [])
        self.assertIn("volume_rel", row["improved"])

    def test_a_differs_model_without_recorded_metrics_fails(self):
        row = recorded_row("Basic/cube_cone_1.csg")
        bare = {**EXPECTED, row["model"]: {"status": "differs", "reason": "x"}}
        self.assertIn("no metrics recorded", gate.regressions([row], bare)[0])

    def test_a_match_expected_model_that_differs_fails(self):
        row = recorded_row("Basic/cube_cone_1.csg")
        row["model"] = "Basic/cube_cone_2.csg"
        self.assertIn("differs, expected match", failures_of(row)[0])


class Skipped(unittest.TestCase):
    SKIPPED = next(m for m, e in EXPECTED.items() if e["status"] == "skipped")

    def test_skipped_as_recorded_passes(self):
        row = {"model": self.SKIPPED, "ref_status": "missing-import", "status": "skipped", "note": "x"}
        self.assertEqual(failures_of(row), [])

    def test_recorded_skipped_but_every_input_present_fails(self):
        row = {"model": self.SKIPPED, "ref_status": "missing-import", "status": "valid", "note": ""}
        self.assertIn("expected skipped, but every imported file is present", failures_of(row)[0])

    def test_skipped_but_recorded_as_match_fails(self):
        row = {"model": "Basic/cube_cone_2.csg", "ref_status": "ok", "status": "skipped", "note": "missing x.stl"}
        self.assertIn("skipped, expected match", failures_of(row)[0])


class WorsenedModel(unittest.TestCase):
    """cube_cone_1 with its cone's top radius 1 % larger, in a scratch copy of the corpus: still
    `differs`, but by a volume error far beyond the recorded 6.2e-7."""

    MODEL = "Basic/cube_cone_1.csg"

    def scratch_corpus(self, folder, worsen):
        corpus = support.corpus()
        manifest = json.loads((corpus / "manifest.json").read_text())
        entry = next(m for m in manifest["models"] if m["csg"] == self.MODEL)
        (folder / "Basic" / "ref").mkdir(parents=True)
        shutil.copy(corpus / entry["ref"]["mesh"], folder / entry["ref"]["mesh"])
        text = (corpus / self.MODEL).read_text()
        if worsen:
            self.assertIn("r2 = 1,", text)
            text = text.replace("r2 = 1,", "r2 = 1.01,")
        (folder / self.MODEL).write_text(text)
        (folder / "manifest.json").write_text(json.dumps({"models": [entry]}))
        expected = folder.parent / "expected.json"
        shutil.copy(support.EXPECTED, expected)  # the gate reads a scratch copy, as the issue asks
        return folder, expected

    def run_on(self, worsen):
        with tempfile.TemporaryDirectory() as tmp:
            corpus, expected = self.scratch_corpus(Path(tmp) / "corpus", worsen)
            return support.run_runner("--subset", "all", "--corpus", corpus, "--expected", expected,
                                      "--report", Path(tmp) / "report", "--no-images", *support.tools(),
                                      timeout=300)

    def test_the_unchanged_model_passes(self):
        proc = self.run_on(worsen=False)
        self.assertEqual(proc.returncode, 0, proc.stdout + proc.stderr)

    def test_the_worsened_model_fails_the_gate(self):
        proc = self.run_on(worsen=True)
        self.assertEqual(proc.returncode, 1, proc.stdout + proc.stderr)
        self.assertRegex(proc.stdout, r"FAIL: Basic/cube_cone_1\.csg: differs more than recorded: volume_rel")


if __name__ == "__main__":
    support.main()
