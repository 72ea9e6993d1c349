#!/usr/bin/env python3
"""csgeval's speed-up from more threads on the ThingiCSG models that take it over a second.

    tools/bench-threads.py [--corpus DIR] [--csgeval PATH] [--baseline PATH] [--threads N]
                           [--min-seconds S] [--only REGEX] [--timeout S]

Every model of the corpus (its manifest, inputs present) is evaluated by `csgeval --threads 1
--stats` (geometry time: total minus parse and write); those over --min-seconds (1) are evaluated
again with --threads N (2), in the same run. Prints a line per model and the ratio of the sums:
the figure of issue 12's "total speed-up at 2 threads on models that take over 1 s". With
--baseline, an earlier csgeval runs right after each of these runs, on the same model and thread
count (the machine's speed drifts by tens of percent within an hour: only runs side by side
compare), and both engines' speed-ups and totals are printed. Exit 77 (skipped) when the corpus
is absent.
"""
import argparse
import json
import os
import re
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def geometry_seconds(binary, folder, name, threads, out, timeout):
    try:
        r = subprocess.run([binary, name, "-o", out, "--threads", str(threads), "--stats", "-q"], cwd=folder,
                           capture_output=True, text=True, timeout=timeout)
    except subprocess.TimeoutExpired:
        return None
    for line in reversed((r.stdout + "\n" + r.stderr).splitlines()):
        if line.startswith("{") and r.returncode == 0:
            s = json.loads(line)["seconds"]
            return s["total"] - s["parse"] - s["write"]
    return None


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--corpus", default=os.path.join(ROOT, "..", "shared", "thingicsg"))
    ap.add_argument("--csgeval", default=os.path.join(ROOT, "build", "tools", "csgeval"))
    ap.add_argument("--baseline", default="")
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--min-seconds", type=float, default=1.0)
    ap.add_argument("--only", default="")
    ap.add_argument("--timeout", type=float, default=120)
    args = ap.parse_args()
    args.csgeval = os.path.abspath(args.csgeval)
    baseline = os.path.abspath(args.baseline) if args.baseline else None
    manifest_path = os.path.join(args.corpus, "manifest.json")
    if not os.path.exists(manifest_path):
        print("skipped: corpus absent")
        return 77
    one = many = base_one = base_many = 0.0
    count = 0
    with tempfile.TemporaryDirectory() as tmp:
        out = os.path.join(tmp, "out.stl")
        for m in json.load(open(manifest_path))["models"]:
            if args.only and not re.search(args.only, m["csg"]):
                continue
            folder = os.path.join(args.corpus, os.path.dirname(m["csg"]))
            if m.get("imports") and not all(os.path.exists(os.path.join(folder, f)) for f in m["imports"]):
                continue
            name = os.path.basename(m["csg"])
            t1 = geometry_seconds(args.csgeval, folder, name, 1, out, args.timeout)
            if t1 is None or t1 <= args.min_seconds:
                continue
            b1 = geometry_seconds(baseline, folder, name, 1, out, args.timeout) if baseline else None
            tn = geometry_seconds(args.csgeval, folder, name, args.threads, out, args.timeout)
            bn = geometry_seconds(baseline, folder, name, args.threads, out, args.timeout) if baseline else None
            if tn is None or (baseline and (b1 is None or bn is None)):
                continue
            one, many, count = one + t1, many + tn, count + 1
            line = "%-55s 1 thread %7.2f s  %d threads %7.2f s  %.2fx" % (m["csg"], t1, args.threads, tn, t1 / tn)
            if baseline:
                base_one, base_many = base_one + b1, base_many + bn
                line += "   baseline %7.2f s %7.2f s  %.2fx" % (b1, bn, b1 / bn)
            print(line, flush=True)
    if count == 0:
        print("no model took over %.1f s" % args.min_seconds)
        return 0
    print("models over %.1f s: %d; 1 thread %.2f s, %d threads %.2f s: speed-up %.2fx" %
          (args.min_seconds, count, one, args.threads, many, one / many))
    if baseline:
        print("baseline, same models, each run beside: 1 thread %.2f s, %d threads %.2f s: speed-up %.2fx; "
              "csgeval / baseline: 1 thread %.3f, %d threads %.3f" %
              (base_one, args.threads, base_many, base_one / base_many, one / base_one, args.threads, many / base_many))
    return 0


if __name__ == "__main__":
    sys.exit(main())
