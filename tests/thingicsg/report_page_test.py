#!/usr/bin/env python3
"""report.html of a finished run (--baseline: the report folder of the fast subset's ctest run)
opened in headless Chromium: it loads without errors, shows one loaded image pair (csgeval,
OpenSCAD) per model that has both, a diff picture for each model that differs, rows worst first,
and the status filters hide and show rows. --screenshot PATH keeps a picture of the page."""

import json
import unittest
from pathlib import Path

import cdp
import support
from csgeval_regression import report_html

ROWS = """[...document.querySelectorAll('tr.model')].map(tr => {
  const loaded = cls => { const i = tr.querySelector('td.' + cls + ' img');
                          return i ? (i.complete && i.naturalWidth > 0) : null; };
  return {model: tr.dataset.model, status: tr.dataset.status, ours: loaded('ours'),
          reference: loaded('reference'), diff: loaded('diff'), visible: tr.style.display !== 'none',
          placeholders: [...tr.querySelectorAll('.none')].map(d => d.textContent)};
})"""


class ReportPage(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        folder = Path(support.paths.baseline or "")
        if not (folder / "report.html").exists():
            raise unittest.SkipTest(f"no report.html in {folder} (the thingicsg_fast run makes it)")
        if cdp.chromium() is None:
            raise unittest.SkipTest("no chromium (tools/install-deps.sh installs it)")
        cls.report = json.loads((folder / "report.json").read_text())
        cls.browser = cdp.Browser(cdp.chromium())
        cls.browser.load((folder / "report.html").resolve().as_uri(), 1400, 1000)
        cls.rows = cls.browser.evaluate(ROWS)

    @classmethod
    def tearDownClass(cls):
        cls.browser.close()

    def test_the_page_loads_without_errors(self):
        self.assertEqual(self.browser.errors(), [])
        if support.paths.screenshot:
            self.browser.screenshot(Path(support.paths.screenshot))

    def test_one_row_per_model(self):
        self.assertEqual(sorted(r["model"] for r in self.rows), sorted(r["model"] for r in self.report["models"]))

    def test_one_loaded_image_pair_per_model_with_both(self):
        by_model = {r["model"]: r for r in self.rows}
        pairs = 0
        for row in self.report["models"]:
            shown = by_model[row["model"]]
            with self.subTest(model=row["model"]):
                if {"ours", "reference"} <= set(row.get("pictures", {})):
                    self.assertTrue(shown["ours"] and shown["reference"], shown)
                    pairs += 1
                else:  # the cell says why there is no picture
                    self.assertTrue(shown["placeholders"], shown)
        drawn = [r for r in self.report["models"] if r["status"] in ("match", "differs") and r["ref_status"] == "ok"]
        self.assertGreaterEqual(pairs, len(drawn))

    def test_a_diff_picture_for_every_model_that_differs(self):
        differs = [r for r in self.rows if r["status"] == "differs"]
        self.assertTrue(all(r["diff"] for r in differs), differs)

    def test_rows_are_worst_first(self):
        order = [report_html.ORDER.get(r["status"], 0) for r in self.rows]
        failing = report_html.failing_models(self.report["summary"]["failures"])
        self.assertEqual(order[len(failing):], sorted(order[len(failing):]))

    def test_a_status_filter_hides_and_shows_its_rows(self):
        statuses = [r["status"] for r in self.rows]
        status = max(set(statuses), key=statuses.count)
        box = f"document.querySelector('#filters input[data-status=\"{status}\"]')"
        self.browser.evaluate(f"{box}.click()")
        hidden = [r for r in self.browser.evaluate(ROWS) if not r["visible"]]
        self.assertEqual(len(hidden), statuses.count(status))
        self.assertTrue(all(r["status"] == status for r in hidden))
        self.browser.evaluate(f"{box}.click()")
        self.assertTrue(all(r["visible"] for r in self.browser.evaluate(ROWS)))


if __name__ == "__main__":
    support.main()
