"""A model's status (DESIGN.md, "How a result is judged"); gate.py decides what fails a run.

Statuses, best first: match (agrees with the reference within DESIGN.md's tolerances) or valid
(no reference: the output is a valid solid); differs (with the metrics that differ);
unsupported (csgeval says so); error; timeout; invalid (a written file is not closed, or
self-intersects, or a failed run left a file) and crash (killed by a signal), which always fail.
skipped: the corpus lacks an imported file.
"""

import json
import math
import re
import subprocess

from . import children

TOLERANCE = {"volume": 1e-6, "area": 1e-6, "bbox": 1e-6, "hausdorff": 1e-5}
# OpenSCAD's SVG keeps 6 significant digits: areas agree to about 1e-6 at best.
TOLERANCE_2D = 1e-5
WITH_REFERENCE = ("ok", "empty", "2d")  # the manifest's reference statuses that come with a result
RANK = {"match": 5, "valid": 5, "differs": 4, "unsupported": 3, "error": 2, "timeout": 1, "invalid": 0, "crash": 0}


def meshdiff(tool, files, timeout):
    proc = children.run([tool, *map(str, files)], timeout, capture_output=True, text=True)
    if proc.returncode not in (0, 1):
        raise RuntimeError("meshdiff: " + proc.stderr.strip())
    return json.loads(proc.stdout)


def relative(a, b):
    return 0.0 if a == b else abs(a - b) / max(abs(b), 1e-300)


def diagonal(bbox):
    return math.dist(bbox[0], bbox[1])


def failed_run(row):
    text = row.get("error", "")
    if "not supported" in text or "unsupported" in text:
        return "unsupported"
    return "error"


def compare_3d(row, model, corpus, out, tool, timeout):
    ref = model["ref"]
    d = meshdiff(tool, [out, corpus / ref["mesh"]], timeout)
    ours, theirs = d["result"], d["reference"]
    # The manifest's figures come from OpenSCAD's exact result; the mesh only gives the Hausdorff
    # distance and the shells.
    diag = diagonal(ref["bbox"])
    corner = max(abs(ours["bbox"][k][i] - ref["bbox"][k][i]) for k in range(2) for i in range(3))
    m = {
        "volume_rel": relative(ours["volume"], ref["volume"]),
        "area_rel": relative(ours["area"], ref["area"]),
        "bbox_rel": corner / diag if diag > 0 else corner,
        "hausdorff_rel": d["hausdorff"] / diag if diag > 0 else d["hausdorff"],
        "components": [ours["components"], ref["components"]],
        "euler": [ours["euler"], ref["euler"]],
        "shells": [ours["shells"], theirs["shells"]],
        "triangles": [ours["triangles"], ref["triangles"]],
    }
    row["metrics"] = m
    row["bbox"] = ours["bbox"]
    row["valid_output"] = ours["valid"]
    if not ours["valid"]:
        row.update(status="invalid", note=invalid_note(ours))
        return
    diffs = [k for k in ("volume", "area", "bbox", "hausdorff") if not m[k + "_rel"] <= TOLERANCE[k]]
    # Shells are counted on the meshes; the reference STL is float32, whose rounding can join
    # shells that touch, so they are reported, not judged (components and Euler come from the
    # exact result, in the manifest).
    diffs += [k for k in ("components", "euler") if m[k][0] != m[k][1]]
    if diffs:
        row.update(status="differs", differs=diffs, note="differs: " + ", ".join(diffs))
        # Evidence for expected.json: is OpenSCAD's own result a valid solid?
        fig = meshdiff(tool, [corpus / ref["mesh"]], timeout)
        row["reference_self_intersections"] = fig["self_intersections"]
        if fig["self_intersections"]:
            row["note"] += f" (OpenSCAD's reference self-intersects: {fig['self_intersections']} triangle pairs)"
    else:
        row["status"] = "match"


def invalid_note(fig):
    parts = []
    if not fig["closed"]:
        parts.append("not closed")
    if fig["self_intersections"]:
        parts.append(f"{fig['self_intersections']} self-intersecting pairs")
    if fig["degenerate_triangles"]:
        parts.append(f"{fig['degenerate_triangles']} degenerate triangles")
    if fig.get("misoriented_shells"):
        parts.append(f"{fig['misoriented_shells']} shells nested with the wrong orientation")
    return "invalid output: " + ", ".join(parts)


def svg_paths(path):
    """The closed paths of an OpenSCAD-style SVG ("M x,y L x,y ... z") as point lists, y as in
    the SVG (OpenSCAD negates it on export)."""
    text = path.read_text()
    return [[tuple(map(float, p.split(","))) for p in re.findall(r"-?[\d.eE+-]+,-?[\d.eE+-]+", sub)]
            for d in re.findall(r'd="([^"]*)"', text) for sub in re.findall(r"M([^z]*)z", d)]


def svg_area(path):
    """Signed area of the SVG's paths; y is flipped, so negate."""
    total = 0.0
    for pts in svg_paths(path):
        total += sum(pts[i][0] * pts[(i + 1) % len(pts)][1] - pts[(i + 1) % len(pts)][0] * pts[i][1]
                     for i in range(len(pts))) / 2
    return -total


def svg_box(path):
    """The bounding box of the SVG's paths in the model's coordinates (z = 0), None if empty."""
    pts = [p for path_points in svg_paths(path) for p in path_points]
    if not pts:
        return None
    xs, ys = [p[0] for p in pts], [-p[1] for p in pts]
    return [[min(xs), min(ys), 0.0], [max(xs), max(ys), 0.0]]


def judge(row, model, corpus, out, exit_code, tool, timeout):
    """Sets row['status'] (and 'note', 'metrics') for a finished csgeval run."""
    ref = model["ref"]
    if exit_code != 0 and row.get("partial_output"):
        row.update(status="invalid", note="a failed run left an output file behind")
        return
    empty = exit_code != 0 and "top level object is empty" in row.get("error", "")
    try:
        if ref["status"] == "empty":
            if empty:
                row.update(status="match", note="empty, as OpenSCAD's result")
            elif exit_code == 0:
                row.update(status="differs", note="OpenSCAD's result is empty, csgeval's is not")
            else:
                row.update(status=failed_run(row), note=row["error"])
            return
        if exit_code != 0:
            if empty and ref["status"] == "ok":
                row.update(status="differs", note="csgeval's result is empty")
            else:
                row.update(status=failed_run(row), note=row["error"])
            return
        if ref["status"] == "2d":
            ours, theirs = svg_area(out), svg_area(corpus / ref["mesh"])
            row["metrics"] = {"area_rel": relative(ours, theirs)}
            row["bbox"] = svg_box(out)
            ok = row["metrics"]["area_rel"] <= TOLERANCE_2D
            row.update(status="match" if ok else "differs", note="" if ok else "differs: 2D area")
            if not ok:
                row["differs"] = ["area"]
            return
        if ref["status"] == "ok":
            compare_3d(row, model, corpus, out, tool, timeout)
            return
        # No reference (OpenSCAD timed out or crashed): the output must be a valid solid.
        fig = meshdiff(tool, [out], timeout)
        row["valid_output"] = fig["valid"]
        row["bbox"] = fig["bbox"]
        row["metrics"] = {"volume": fig["volume"], "area": fig["area"], "components": fig["components"],
                          "euler": fig["euler"], "triangles": fig["triangles"]}
        if fig["valid"]:
            row.update(status="valid", note=f"no reference (OpenSCAD: {ref['status']}); the output is a valid solid")
        else:
            row.update(status="invalid", note=invalid_note(fig))
    except subprocess.TimeoutExpired:
        row.update(status="error", note="meshdiff did not finish")
    except (RuntimeError, OSError, ValueError, KeyError) as e:
        row.update(status="error", note=f"comparison failed: {e}")
