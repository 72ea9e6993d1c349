#!/usr/bin/env python3
"""The peer side of bench_meshing: the same leaves as csgeval's benchmark, meshed by the Manifold
peer (/work/shared/peers/manifold/csg_manifold.py, OpenSCAD-2021-faithful tessellation) and taken
to its boolean operands (snapping, convex hulls), without booleans. Prints one line per model:
csg<TAB>seconds<TAB>failed_leaves."""
import os
import sys
import time
import json

PEER = os.environ.get("CSGEVAL_MANIFOLD_PEER", "/work/shared/peers/manifold")
sys.path.insert(0, PEER)
import csg_manifold as cm  # noqa: E402

SET_OPS = {"group", "union", "difference", "intersection", "color", "render"}
GEOMETRY = {"cube", "sphere", "cylinder", "polyhedron", "import", "surface", "linear_extrude",
            "rotate_extrude", "hull", "minkowski", "resize"}
TWO_D = {"square", "circle", "polygon", "text", "projection", "offset"}


def dim(node):
    if node.name in TWO_D:
        return 2
    if node.name == "import":
        f = node.args.get("file", "")
        return 2 if isinstance(f, str) and f.lower().endswith((".dxf", ".svg")) else 3
    if node.name in GEOMETRY - {"hull", "minkowski", "resize"}:
        return 3
    for c in node.children:
        if "%" in c.modifier or "*" in c.modifier:
            continue
        d = dim(c)
        if d:
            return d
    return 0


def run(corpus, csg):
    path = os.path.join(corpus, csg)
    with open(path) as f:
        text = f.read()
    roots = cm.parse_csg(text)
    ev = cm.Evaluator(os.path.dirname(path))
    failed = 0
    t0 = time.perf_counter()

    def walk(node, stack):
        nonlocal failed
        if "%" in node.modifier or "*" in node.modifier:
            return
        d = dim(node)
        if node.name in GEOMETRY and d == 3:
            try:
                g = ev.eval(node, {})
                if isinstance(g, cm.PolySet):
                    for M in reversed(stack):
                        g = cm.transform_polyset(g, M)
                    cm.to_manifold(g)
            except Exception:
                failed += 1
            return
        if d == 2:
            return
        if node.name == "multmatrix":
            a = cm.Args(node, cm.ARGNAMES.get("multmatrix", []), {})
            stack.append(cm.parse_matrix(a))
            for c in node.children:
                walk(c, stack)
            stack.pop()
            return
        for c in node.children:
            walk(c, stack)

    for r in roots:
        if dim(r) == 2 and not ("%" in r.modifier or "*" in r.modifier):
            try:
                ev.eval(r, {})
            except Exception:
                failed += 1
        else:
            walk(r, [])
    return time.perf_counter() - t0, failed


def main():
    corpus = sys.argv[1]
    with open(os.path.join(corpus, "manifest.json")) as f:
        models = [m["csg"] for m in json.load(f)["models"]]
    cm.warn = lambda msg: None
    for csg in models:
        try:
            secs, failed = run(corpus, csg)
        except Exception:
            secs, failed = 0.0, 1
        print("%s\t%.6f\t%d" % (csg, secs, failed), flush=True)


if __name__ == "__main__":
    main()
