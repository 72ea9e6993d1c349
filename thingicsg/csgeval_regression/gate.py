"""The regression gate: what makes a run fail against thingicsg/expected.json.

A run fails on
- every invalid output and every crash;
- a model whose status ranks below the one recorded for it (a missing entry expects match, or
  valid without a reference);
- a `differs` model one of whose recorded metrics got worse, or with no recorded metrics;
- a model recorded as `skipped` that now has every imported file (it must be recorded as what
  it does), and a model that is skipped but recorded as anything else.

Margin for a recorded relative metric (volume_rel, area_rel, bbox_rel, hausdorff_rel): it gets
worse when the new value exceeds max(tolerance, recorded * (1 + SLACK) + NOISE), where
- tolerance is judge.TOLERANCE (TOLERANCE_2D for a 2D area): a metric that was within it may move
  within it, and fails only when it starts to differ;
- SLACK = 1 %: the Hausdorff distance is sampled at the result's vertices, edge midpoints and
  centroids, so a new triangulation of the same surface moves it a little;
- NOISE = 1e-12: double rounding in the volume and area sums (about 1e-15 of the value).
An integer pair (components, euler: [csgeval, reference]) gets worse when the two move apart.
Improvements are noted on the row (`improved`), never failures; `--record-metrics` writes the
run's figures into expected.json.
"""

import json
from pathlib import Path

from . import judge

SLACK = 0.01
NOISE = 1e-12
RELATIVE = ("volume_rel", "area_rel", "bbox_rel", "hausdorff_rel")
PAIRS = ("components", "euler")


def expected_status(row, expected):
    want = expected.get(row["model"], {}).get("status")
    if want is None:
        want = "match" if row["ref_status"] in judge.WITH_REFERENCE else "valid"
    return want


def tolerance(row, name):
    if row.get("ref_status") == "2d":
        return judge.TOLERANCE_2D
    return judge.TOLERANCE[name[:-len("_rel")]]


def allowed(row, name, recorded):
    return max(tolerance(row, name), recorded * (1 + SLACK) + NOISE)


def gated(metrics):
    """The metrics the gate records and compares."""
    return {k: v for k, v in metrics.items() if k in RELATIVE or k in PAIRS}


def metric_regressions(row, entry):
    """How a `differs` row's metrics compare with the recorded ones: (worse, better) texts."""
    recorded = entry.get("metrics")
    if recorded is None:
        return ["no metrics recorded in expected.json (thingicsg/run --record-metrics)"], []
    now = row.get("metrics", {})
    worse, better = [], []
    for name, was in recorded.items():
        if name not in now:
            worse.append(f"{name} no longer measured (was {was})")
        elif name in RELATIVE:
            limit = allowed(row, name, was)
            if not now[name] <= limit:
                worse.append(f"{name} {now[name]:.3g} > {limit:.3g} (recorded {was:.3g})")
            elif now[name] < was * (1 - SLACK) and was > tolerance(row, name):
                better.append(f"{name} {was:.3g} -> {now[name]:.3g}")
        elif name in PAIRS:
            apart, was_apart = abs(now[name][0] - now[name][1]), abs(was[0] - was[1])
            if apart > was_apart:
                worse.append(f"{name} {now[name][0]} vs {now[name][1]} (recorded {was[0]} vs {was[1]})")
            elif apart < was_apart:
                better.append(f"{name} {was[0]} vs {was[1]} -> {now[name][0]} vs {now[name][1]}")
    return worse, better


def regressions(rows, expected):
    """The failure lines of a run; sets row['expected'] and, for improvements, row['improved']."""
    failures = []
    for row in rows:
        status, model = row["status"], row["model"]
        entry = expected.get(model, {})
        want = row["expected"] = expected_status(row, expected)
        note = row.get("note", "")
        if status == "skipped" or want == "skipped":
            if status != want:
                failures.append(f"{model}: {status}, expected {want} ({note})" if status == "skipped" else
                                f"{model}: expected skipped, but every imported file is present and it is "
                                f"{status} now: record that in expected.json ({note})")
            continue
        if status in ("invalid", "crash"):
            failures.append(f"{model}: {status} ({note})")
        elif judge.RANK.get(status, 0) < judge.RANK.get(want, 0):
            failures.append(f"{model}: {status}, expected {want} ({note})")
        elif judge.RANK.get(status, 0) > judge.RANK.get(want, 0):
            row["improved"] = f"{want} -> {status}"
        elif status == "differs" and want == "differs":
            worse, better = metric_regressions(row, entry)
            if worse:
                failures.append(f"{model}: differs more than recorded: " + "; ".join(worse))
            if better:
                row["improved"] = "; ".join(better)
    return failures


def record_metrics(rows, path):
    """Writes the metrics of every row that differs as expected into the expected file.
    Returns the models written."""
    path = Path(path)
    data = json.loads(path.read_text())
    written = []
    for row in rows:
        entry = data["models"].get(row["model"])
        if entry is None or entry.get("status") != "differs" or row["status"] != "differs":
            continue
        entry["differs"] = row.get("differs", [])
        entry["metrics"] = gated(row.get("metrics", {}))
        written.append(row["model"])
    path.write_text(json.dumps(data, indent=1))
    return written
