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


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--corpus", default=os.path.join(ROOT, "..", "shared", "thingicsg"))
    ap.add_argument("--csgeval", default=os.path.join(ROOT, "build", "tools", "csgeval"))
    ap.add_argument("--subset", choices=["fast", "all"], default="fast")
    ap.add_argument("--only", default="")
    ap.add_argument("--timeout", type=float, default=120)
    args = ap.parse_args()
    peer = os.path.join(args.corpus, "..", "peers", "manifold", "csg_manifold.py")
    manifest_path = os.path.join(args.corpus, "manifest.json")
    if not os.path.exists(manifest_path) or not os.path.exists(peer):
        print("skipped: corpus or Manifold peer absent")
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
    ours_sum = peer_sum = 0.0
    both = 0
    with tempfile.TemporaryDirectory() as tmp:
        for csg in chosen:
            folder = os.path.join(args.corpus, os.path.dirname(csg))
            name = os.path.basename(csg)
            ours = run_json([args.csgeval, name, "-o", os.path.join(tmp, "ours.stl"), "--threads", "1", "--stats", "-q"],
                            folder, args.timeout)
            theirs = run_json([sys.executable, os.path.abspath(peer), name, "-o", os.path.join(tmp, "peer.stl"), "--stats"],
                              folder, args.timeout)
            t_ours = None if ours is None else ours["seconds"]["total"] - ours["seconds"]["parse"] - ours["seconds"]["write"]
            t_peer = None if theirs is None or not theirs.get("ok") else theirs["seconds_eval"]
            fmt = lambda t: "-" if t is None else "%.3f" % t
            print("%-60s csgeval %8s s  Manifold %8s s" % (csg, fmt(t_ours), fmt(t_peer)), flush=True)
            if t_ours is not None and t_peer is not None:
                ours_sum += t_ours
                peer_sum += t_peer
                both += 1
    print("models both completed: %d; geometry time csgeval %.2f s, Manifold %.2f s; ratio Manifold / csgeval = %.2fx"
          % (both, ours_sum, peer_sum, peer_sum / ours_sum if ours_sum > 0 else float("nan")))
    return 0


if __name__ == "__main__":
    sys.exit(main())
