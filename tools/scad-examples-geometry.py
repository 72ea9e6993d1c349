#!/usr/bin/env python3
"""OpenSCAD's bundled examples rendered by csgeval's own .scad front end, against OpenSCAD's exact
result (DESIGN.md's tolerances and exact topology).

For each example: `openscad -o ref.nef3 X.scad` (its exact CGAL result, cached), converted to OFF
by nef3_to_off; `csgeval --frontend=native X.scad -o mine.off`; then meshdiff (volume, area,
bounding box, Hausdorff distance, components, Euler characteristic). Two results have no exact
export in OpenSCAD: a 2D one (its SVG keeps 6 digits) and a lone mesh without a boolean ("Not a
CGALNefPoly"). For those, csgeval's full-precision tree of the example (`--export-csg`, the tree
tools/scad-compare-openscad.py checks against openscad's) is wrapped (extruded by 1 for a 2D result,
and intersected with a 10^7 cube as the corpus does) and both programs' exact results are compared.
With --also-openscad-frontend, csgeval through `openscad -o X.csg` (6-digit numbers) as well.

  tools/scad-examples-geometry.py [--examples DIR] [--cache DIR] [--only NAME ...] [--build DIR]

Exit status: 0 every example matches, 1 one does not, 77 openscad or the examples are missing.
"""

import argparse
import json
import os
import shutil
import subprocess
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "thingicsg"))
from csgeval_regression import judge  # noqa: E402  (meshdiff, svg_area, tolerances)


def run(cmd, cwd, timeout):
    t = time.time()
    p = subprocess.run(cmd, cwd=cwd, capture_output=True, text=True, errors="replace", timeout=timeout)
    return p, time.time() - t


def reference(example, examples, cache, tools, timeout):
    """The cached reference: ('3d', off) / ('2d', svg) / ('empty', None) / ('error', log)."""
    out = cache / example.with_suffix("")
    out.parent.mkdir(parents=True, exist_ok=True)
    src = examples / example
    nef, svg, log = out.with_suffix(".nef3"), out.with_suffix(".svg"), out.with_suffix(".log")
    if not log.exists():
        p, _ = run(["openscad", "-o", str(nef), src.name], src.parent, timeout)
        text = p.stdout + p.stderr
        if "not a 3D object" in text:
            p, _ = run(["openscad", "-o", str(svg), src.name], src.parent, timeout)
            text += p.stdout + p.stderr
        log.write_text(text)
    text = log.read_text()
    if "top level object is empty" in text:
        return "empty", None
    if svg.exists() or "not a 3D object" in text:
        return "2d", svg
    if "Not a CGALNefPoly" in text:
        return "mesh", None
    off = out.with_suffix(".off")
    if nef.exists() and not off.exists():
        subprocess.run([str(tools["nef3_to_off"]), str(nef), str(off)], timeout=timeout)
    return ("3d", off) if off.exists() else ("error", text)


def evaluate(example, examples, frontend, kind, tools, scratch, timeout):
    src = examples / example
    ext = ".svg" if kind == "2d" else ".off"
    out = scratch / (example.with_suffix("").as_posix().replace("/", "_") + "." + frontend + ext)
    if out.exists():
        out.unlink()
    p, seconds = run([str(tools["csgeval"]), "--frontend=" + frontend, src.name, "-o", str(out), "-q"],
                     src.parent, timeout)
    return p, out, seconds


# A lone mesh is no Nef polyhedron in OpenSCAD ("Not a CGALNefPoly"): the cube makes it one.
WRAPPERS = {
    "2d": ("intersection() {\n\tcube(size = [1e7, 1e7, 1e7], center = true);\n\tlinear_extrude(height = 1) {\n",
           "\t}\n}\n", "2D, compared extruded"),
    "mesh": ("intersection() {\n\tcube(size = [1e7, 1e7, 1e7], center = true);\n\tgroup() {\n", "\t}\n}\n",
             "a lone mesh, compared intersected with a 10^7 cube"),
}


def compare_wrapped(kind, example, examples, cache, tools, scratch, timeout):
    """The example's full-precision tree wrapped, OpenSCAD's exact result against csgeval's."""
    before, after, note = WRAPPERS[kind]
    src = examples / example
    stem = example.with_suffix("").as_posix().replace("/", "_")
    # A copy of the example's folder: the wrapped tree's file references are relative to it.
    folder = scratch / "folders" / example.parent
    shutil.copytree(src.parent, folder, dirs_exist_ok=True)
    tree, wrapped = scratch / (stem + ".tree.csg"), folder / (stem + ".wrapped.csg")
    p, seconds = run([str(tools["csgeval"]), "--frontend=native", "--export-csg", str(tree), src.name, "-o",
                      str(scratch / (stem + (".svg" if kind == "2d" else ".off"))), "-q"], src.parent, timeout)
    if p.returncode != 0:
        return "error", {"note": p.stderr.strip()[-200:]}, seconds
    try:
        wrapped.write_text(before + tree.read_text() + after)
        ref_nef = cache / (example.with_suffix("").as_posix() + ".wrapped.nef3")
        ref_off = ref_nef.with_suffix(".off")
        if not ref_off.exists():
            run(["openscad", "-o", str(ref_nef), wrapped.name], folder, timeout)
            subprocess.run([str(tools["nef3_to_off"]), str(ref_nef), str(ref_off)], timeout=timeout)
        if not ref_off.exists():
            return "no reference", {"note": "openscad gave no .nef3 for the wrapped tree"}, seconds
        mine = scratch / (stem + ".wrapped.off")
        p, more = run([str(tools["csgeval"]), wrapped.name, "-o", str(mine), "-q"], folder, timeout)
    finally:
        wrapped.unlink(missing_ok=True)
    status, metrics = compare("3d", ref_off, p, mine, tools, timeout)
    metrics["note"] = note
    return status, metrics, seconds + more


def compare(kind, ref, p, out, tools, timeout):
    if kind == "empty":
        return ("match", {}) if "top level object is empty" in p.stderr else ("differs", {"note": "not empty"})
    if p.returncode != 0:
        return "error", {"note": p.stderr.strip().splitlines()[-1] if p.stderr.strip() else "failed"}
    if kind == "2d":
        rel = judge.relative(judge.svg_area(out), judge.svg_area(ref))
        return ("match" if rel <= judge.TOLERANCE_2D else "differs"), {"area_rel": rel}
    d = judge.meshdiff(str(tools["meshdiff"]), [out, ref], timeout)
    metrics = {k: d[k] for k in ("volume_rel", "area_rel", "bbox_rel", "hausdorff_rel")}
    metrics["euler"] = [d["result"]["euler"], d["reference"]["euler"]]
    metrics["components"] = [d["result"]["components"], d["reference"]["components"]]
    metrics["differences"] = d.get("differences", [])
    return ("match" if d["match"] else "differs"), metrics


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--examples", default="/usr/share/openscad/examples")
    ap.add_argument("--cache", default=str(ROOT / "build" / "scad-examples-reference"))
    ap.add_argument("--build", default=str(ROOT / "build"))
    ap.add_argument("--only", nargs="*", default=[])
    ap.add_argument("--also-openscad-frontend", action="store_true")
    ap.add_argument("--timeout", type=float, default=1800)
    args = ap.parse_args()
    examples = Path(args.examples)
    build = Path(args.build)
    tools = {"csgeval": build / "tools" / "csgeval", "meshdiff": build / "tools" / "meshdiff",
             "nef3_to_off": build / "tests" / "scad" / "nef3_to_off"}
    if not shutil.which("openscad") or not examples.is_dir():
        print("skipped: openscad or the bundled examples are missing")
        return 77
    scratch = Path(args.cache) / "csgeval"
    scratch.mkdir(parents=True, exist_ok=True)
    names = sorted(p.relative_to(examples) for p in examples.rglob("*.scad"))
    if args.only:
        names = [n for n in names if any(o in n.as_posix() for o in args.only)]
    frontends = ["native"] + (["openscad"] if args.also_openscad_frontend else [])
    failures = 0
    rows = []
    for name in names:
        kind, ref = reference(name, examples, Path(args.cache), tools, args.timeout)
        for frontend in frontends:
            if kind == "error":
                status, metrics, seconds = "no reference", {"note": ref.strip().splitlines()[-1:]}, 0
            elif kind in WRAPPERS and frontend == "native":
                status, metrics, seconds = compare_wrapped(kind, name, examples, Path(args.cache), tools, scratch,
                                                           args.timeout)
            elif kind == "mesh" or (kind == "2d" and ref is None):
                status, metrics, seconds = "not compared", {}, 0
            else:
                p, out, seconds = evaluate(name, examples, frontend, kind, tools, scratch, args.timeout)
                status, metrics = compare(kind, ref, p, out, tools, args.timeout)
            if frontend == "native" and status not in ("match", "no reference", "not compared"):
                failures += 1
            rows.append({"example": name.as_posix(), "frontend": frontend, "kind": kind, "status": status,
                         "seconds": round(seconds, 3), **metrics})
            print(json.dumps(rows[-1]), flush=True)
    counts = {}
    for r in rows:
        counts.setdefault(r["frontend"], {}).setdefault(r["status"], 0)
        counts[r["frontend"]][r["status"]] += 1
    print("summary:", json.dumps(counts))
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
