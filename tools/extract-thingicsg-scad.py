#!/usr/bin/env python3
"""Writes the .scad sources of the ThingiCSG models that the shared corpus holds (its manifest's
models only: the corpus README asks that the others stay unseen), with the files they include,
use or import, from a clone of github.com/BrunoLevy/thingiCSG and of BOSL2 (its submodule, at
the commit thingiCSG pins). The sources keep their authors' licences; they are not part of csgeval.

  tools/extract-thingicsg-scad.py --thingicsg GIT_DIR --bosl2 GIT_DIR --out DIR [--corpus DIR]
"""

import argparse
import json
import os
import re
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent


def show(repo, rev, path):
    p = subprocess.run(["git", "-C", str(repo), "show", f"{rev}:{path}"], capture_output=True)
    return p.stdout if p.returncode == 0 else None


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--thingicsg", required=True)
    ap.add_argument("--bosl2", required=True)
    ap.add_argument("--out", required=True)
    ap.add_argument("--corpus", default=str(ROOT.parent / "shared" / "thingicsg"))
    args = ap.parse_args()
    corpus, out = Path(args.corpus), Path(args.out)
    tree = subprocess.run(["git", "-C", args.thingicsg, "ls-tree", "HEAD", "DATABASE/BOSL2/BOSL2"],
                          capture_output=True, text=True, check=True).stdout.split()
    bosl2_commit = tree[2]

    def write(rel, data):
        (out / rel).parent.mkdir(parents=True, exist_ok=True)
        (out / rel).write_bytes(data)

    todo = []
    for m in json.loads((corpus / "manifest.json").read_text())["models"]:
        rel = m["csg"][:-4] + ".scad"
        data = show(args.thingicsg, "HEAD", "DATABASE/" + rel)
        if data is None:
            continue  # a model the corpus has only as .csg
        write(rel, data)
        todo.append(rel)
        for imported in m["imports"]:
            src = corpus / Path(m["csg"]).parent / imported
            if src.exists():
                write(str(Path(m["csg"]).parent / imported), src.read_bytes())
    seen = set()
    while todo:
        rel = todo.pop()
        if rel in seen:
            continue
        seen.add(rel)
        text = (out / rel).read_bytes().decode("latin-1")
        for name in re.findall(r"\b(?:include|use)\s*<([^>]*)>", text):
            dep = os.path.normpath(str(Path(rel).parent / name))
            if (out / dep).exists():
                todo.append(dep)
                continue
            if dep.startswith("BOSL2/BOSL2/"):
                data = show(args.bosl2, bosl2_commit, dep[len("BOSL2/BOSL2/"):])
            else:
                data = show(args.thingicsg, "HEAD", "DATABASE/" + dep)
            if data is not None:
                write(dep, data)
                todo.append(dep)
    print(f"{len(seen)} files in {out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
