#!/usr/bin/env python3
"""csgeval's own .scad front end against `openscad -o x.csg`, model by model: the .csg text
(`csgeval --export-csg F --csg-digits 6`, byte for byte and as canonical --dump-ast text) and the
messages (ECHO, WARNING, ... lines), with both programs' times measured in the same run.

  tools/scad-compare-openscad.py [--examples DIR] [--corpus DIR] [--only TEXT ...] [--report FILE]

--examples: OpenSCAD's bundled examples (default /usr/share/openscad/examples).
--corpus: the ThingiCSG .scad sources (tools/extract-thingicsg-scad.py writes them); the models
are those of the shared corpus's manifest (--manifest) that have a .scad there.
--expected FILE: a JSON object {model: reason} of models that cannot match (unseeded rands():
OpenSCAD seeds its generator from the clock); they count as expected differences.
Exit status: 0 all match (or differ as expected), 1 some differ, 77 openscad is missing.
"""

import argparse
import json
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent


def timed(cmd, cwd, timeout):
    t = time.perf_counter()
    p = subprocess.run(cmd, cwd=cwd, capture_output=True, errors="replace", text=True, timeout=timeout)
    return p, time.perf_counter() - t


def canonical(csgeval, path):
    p = subprocess.run([str(csgeval), "--dump-ast", str(path)], capture_output=True, text=True, errors="replace")
    return p.stdout if p.returncode == 0 else "error: " + p.stderr


def models(examples, corpus, manifest):
    out = []
    if examples and examples.is_dir():
        out += [("examples/" + p.relative_to(examples).as_posix(), p) for p in sorted(examples.rglob("*.scad"))]
    if corpus and corpus.is_dir() and manifest.exists():
        for m in json.loads(manifest.read_text())["models"]:
            p = corpus / (m["csg"][:-4] + ".scad")
            if p.exists():
                out.append((m["csg"][:-4] + ".scad", p))
    return out


def model_arguments(description):
    """The options that say which models (shared with tools/bench-scad-frontend.py)."""
    ap = argparse.ArgumentParser(description=description)
    ap.add_argument("--examples", default="/usr/share/openscad/examples")
    ap.add_argument("--corpus", default="")
    ap.add_argument("--manifest", default=str(ROOT.parent / "shared" / "thingicsg" / "manifest.json"))
    ap.add_argument("--build", default=str(ROOT / "build"))
    ap.add_argument("--only", nargs="*", default=[])
    return ap


def main():
    ap = model_arguments(__doc__.splitlines()[0])
    ap.add_argument("--report", default="")
    ap.add_argument("--expected", default=str(ROOT / "tests" / "scad" / "expected_differences.json"))
    ap.add_argument("--timeout", type=float, default=600)
    args = ap.parse_args()
    if not shutil.which("openscad"):
        print("skipped: openscad is not on PATH")
        return 77
    csgeval = Path(args.build) / "tools" / "csgeval"
    expected = json.loads(Path(args.expected).read_text()) if Path(args.expected).exists() else {}
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        tmp = Path(tmp)
        for name, path in models(Path(args.examples) if args.examples else None, Path(args.corpus) if args.corpus else None,
                                 Path(args.manifest)):
            if args.only and not any(o in name for o in args.only):
                continue
            ref, mine = tmp / "ref.csg", tmp / "mine.csg"
            for f in (ref, mine):
                f.unlink(missing_ok=True)
            p_ref, t_ref = timed(["openscad", "-o", str(ref), path.name], path.parent, args.timeout)
            p_mine, t_mine = timed([str(csgeval), "--frontend=native", "--export-csg", str(mine), "--csg-digits", "6",
                                    path.name], path.parent, args.timeout)
            ref_text = ref.read_text(errors="replace") if ref.exists() else None
            mine_text = mine.read_text(errors="replace") if mine.exists() else None
            # csgeval adds its own error line after a parse error; the rest is openscad's output.
            mine_msgs = "".join(l for l in p_mine.stderr.splitlines(True) if not l.startswith("csgeval: "))
            row = {"model": name, "csg_bytes": ref_text == mine_text,
                   "messages": mine_msgs == p_ref.stderr + p_ref.stdout,
                   "openscad_s": round(t_ref, 3), "csgeval_s": round(t_mine, 3)}
            row["tree"] = row["csg_bytes"] or (ref_text is not None and mine_text is not None and
                                                canonical(csgeval, ref) == canonical(csgeval, mine))
            row["match"] = row["tree"] and row["messages"]
            if not row["match"] and name in expected:
                row["expected_difference"] = expected[name]
            rows.append(row)
            print(json.dumps(row), flush=True)
    summary = {"models": len(rows), "match": sum(r["match"] for r in rows),
               "expected_differences": sum("expected_difference" in r for r in rows),
               "same_tree": sum(r["tree"] for r in rows), "same_messages": sum(r["messages"] for r in rows),
               "faster": sum(r["csgeval_s"] < r["openscad_s"] for r in rows)}
    print("summary:", json.dumps(summary))
    if args.report:
        Path(args.report).write_text(json.dumps({"summary": summary, "models": rows}, indent=1))
    return 0 if summary["match"] + summary["expected_differences"] == summary["models"] else 1


if __name__ == "__main__":
    sys.exit(main())
