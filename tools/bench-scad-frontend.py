#!/usr/bin/env python3
"""Benchmark: the language evaluation of csgeval's own .scad front end
(`csgeval --frontend=native --export-csg F`) against OpenSCAD's (`openscad -o F.csg`), whole
processes, on the bundled examples and the ThingiCSG .scad sources (BOSL2 models included). The
two alternate, best of --repeats each, in the same run; the ratio is openscad's time / csgeval's.

  tools/bench-scad-frontend.py [--corpus DIR] [--examples DIR] [--repeats N] [--only TEXT ...]
"""

import importlib.util
import json
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
spec = importlib.util.spec_from_file_location("compare", ROOT / "tools" / "scad-compare-openscad.py")
compare = importlib.util.module_from_spec(spec)
spec.loader.exec_module(compare)


def best(cmd, cwd, repeats):
    times = []
    for _ in range(repeats):
        t = time.perf_counter()
        subprocess.run(cmd, cwd=cwd, capture_output=True, timeout=1800)
        times.append(time.perf_counter() - t)
    return min(times)


def main():
    ap = compare.model_arguments(__doc__.splitlines()[0])
    ap.add_argument("--repeats", type=int, default=3)
    args = ap.parse_args()
    if not shutil.which("openscad"):
        print("skipped: openscad is not on PATH")
        return 77
    csgeval = Path(args.build) / "tools" / "csgeval"
    ratios = []
    with tempfile.TemporaryDirectory() as tmp:
        out = Path(tmp) / "x.csg"
        for name, path in compare.models(Path(args.examples), Path(args.corpus) if args.corpus else None,
                                         Path(args.manifest)):
            if args.only and not any(o in name for o in args.only):
                continue
            t_openscad, t_csgeval = float("inf"), float("inf")
            for _ in range(args.repeats):  # alternate, so that both see the same machine load
                t_openscad = min(t_openscad, best(["openscad", "-o", str(out), path.name], path.parent, 1))
                t_csgeval = min(t_csgeval, best([str(csgeval), "--frontend=native", "--export-csg", str(out),
                                                 path.name], path.parent, 1))
            ratios.append(t_openscad / t_csgeval)
            print(json.dumps({"model": name, "openscad_s": round(t_openscad, 4), "csgeval_s": round(t_csgeval, 4),
                              "speedup": round(ratios[-1], 2)}), flush=True)
    if ratios:
        print("summary:", json.dumps({"models": len(ratios), "faster": sum(r > 1 for r in ratios),
                                      "min_speedup": round(min(ratios), 2),
                                      "median_speedup": round(statistics.median(ratios), 2),
                                      "max_speedup": round(max(ratios), 2)}))
    return 0


if __name__ == "__main__":
    sys.exit(main())
