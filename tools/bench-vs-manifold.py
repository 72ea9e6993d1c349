#!/usr/bin/env python3
"""csgeval against the Manifold peer on ThingiCSG models, in the same run, single-threaded.

    tools/bench-vs-manifold.py [--corpus DIR] [--csgeval PATH] [--subset fast|all] [--only REGEX]
                               [--timeout S]

Each model is evaluated by `csgeval --threads 1 --stats` (geometry time: total minus parse and
write) and by `../shared/peers/manifold/csg_manifold.py --stats` (its `seconds_eval`); prints a
line per model and the ratio of the sums over the models both completed. Exit 77 (skipped)
when the corpus or the peer is absent.
"""
import argparse
import json
import os
import re
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def run_json(cmd, cwd, timeout):
    try:
        r = subprocess.run(cmd, cwd=cwd, capture_output=True, text=True, timeout=timeout)
    except subprocess.TimeoutExpired:
        return None
    if r.returncode != 0:
        return None
    for line in reversed((r.stdout + "\n" + r.stderr).splitlines()):
        line = line.strip()
        if line.startswith("{"):
            try:
                return json.loads(line)
            except ValueError:
                pass
    return None


def quantile(sorted_values, q):
    return sorted_values[min(len(sorted_values) - 1, int(q * len(sorted_values)))]


def summarize(rows, with_baseline):
    if not rows:
        print("no model completed on every side")
        return
    sides = [("csgeval", 1)] + ([("baseline", 3)] if with_baseline else [])
    peer_sum = sum(r[2] for r in rows)
    print("models all sides completed: %d; Manifold %.2f s" % (len(rows), peer_sum))
    for label, k in sides:
        total = sum(r[k] for r in rows)
        ratios = sorted((r[k] / max(r[2], 1e-4), r[0]) for r in rows)
        values = [x for x, _ in ratios]
        print("%s %.2f s: total ratio %s / Manifold = %.2fx; per model median %.2fx, p90 %.2fx, worst %.2fx; "
              "faster on %d of %d" % (label, total, label, total / peer_sum, quantile(values, 0.5),
                                      quantile(values, 0.9), values[-1], sum(v < 1 for v in values), len(values)))
        print("  ten worst: " + ", ".join("%s %.2fx" % (os.path.basename(n), v) for v, n in reversed(ratios[-10:])))


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--corpus", default=os.path.join(ROOT, "..", "shared", "thingicsg"))
    ap.add_argument("--csgeval", default=os.path.join(ROOT, "build", "tools", "csgeval"))
    ap.add_argument("--baseline", default="")
    ap.add_argument("--threads", type=int, default=1)
    ap.add_argument("--subset", choices=["fast", "all"], default="fast")
    ap.add_argument("--only", default="")
    ap.add_argument("--timeout", type=float, default=120)
    args = ap.parse_args()
    # (The models run from their own folders: binaries named relative to here are made absolute.)
    args.csgeval = os.path.abspath(args.csgeval)
    args.baseline = os.path.abspath(args.baseline) if args.baseline else ""
    peer = os.path.join(args.corpus, "..", "peers", "manifold", "csg_manifold.py")
    manifest_path = os.path.join(args.corpus, "manifest.json")
    if not os.path.exists(manifest_path) or not os.path.exists(peer):
        print("skipped: corpus or Manifold peer absent")
        return 77
    # Without its library the peer fails every model, and every ratio would be missing.
    if subprocess.run([sys.executable, "-c", "import manifold3d"], capture_output=True).returncode != 0:
        print(f"skipped: the Manifold peer needs manifold3d for {sys.executable} "
              f"({sys.executable} -m pip install manifold3d==3.5.4 numpy trimesh pyclipper scipy)")
        return 77
    models = json.load(open(manifest_path))["models"]
    chosen = []
    for m in models:
        ref = m.get("ref", {})
        if args.only and not re.search(args.only, m["csg"]):
            continue
        if args.subset == "fast" and not (ref.get("status") == "ok" and ref.get("seconds", 1e9) <= 2):
            continue
        if m.get("imports") and not all(os.path.exists(os.path.join(args.corpus, os.path.dirname(m["csg"]), f))
                                        for f in m["imports"]):
            continue
        chosen.append(m["csg"])
    rows = []  # (csg, ours, peer, baseline)
    with tempfile.TemporaryDirectory() as tmp:
        def csgeval(binary, folder, name):
            r = run_json([binary, name, "-o", os.path.join(tmp, "ours.stl"), "--threads", str(args.threads), "--stats",
                          "-q"], folder, args.timeout)
            if r is None:
                return None, ""
            faces = r.get("arrangement", {}).get("faces", 0)
            ratio = " faces %d/%d" % (faces, r.get("triangles", 0)) if faces else ""
            return r["seconds"]["total"] - r["seconds"]["parse"] - r["seconds"]["write"], ratio
        for csg in chosen:
            folder = os.path.join(args.corpus, os.path.dirname(csg))
            name = os.path.basename(csg)
            t_ours, faces = csgeval(args.csgeval, folder, name)
            theirs = run_json([sys.executable, os.path.abspath(peer), name, "-o", os.path.join(tmp, "peer.stl"), "--stats"],
                              folder, args.timeout)
            t_peer = None if theirs is None or not theirs.get("ok") else theirs["seconds_eval"]
            t_base, base_faces = csgeval(args.baseline, folder, name) if args.baseline else (None, "")
            fmt = lambda t: "-" if t is None else "%.3f" % t
            line = "%-60s csgeval %8s s  Manifold %8s s" % (csg, fmt(t_ours), fmt(t_peer))
            if t_ours is not None and t_peer is not None and t_peer > 0:
                line += "  %.2fx" % (t_ours / t_peer)
            line += faces
            if args.baseline:
                line += "  | baseline %8s s%s" % (fmt(t_base), base_faces)
            print(line, flush=True)
            if t_ours is not None and t_peer is not None and (t_base is not None or not args.baseline):
                rows.append((csg, t_ours, t_peer, t_base))
    summarize(rows, bool(args.baseline))
    return 0


if __name__ == "__main__":
    sys.exit(main())
