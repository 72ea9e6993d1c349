"""A folder of the user's own .csg/.scad models as a corpus: each model's reference is made on
the fly by `openscad` (OpenSCAD 2021.01, as the corpus's were) and kept in a cache, so a second
run over an unchanged library does not run OpenSCAD again.

A reference is OpenSCAD's 3MF export (lib3mf keeps float32 coordinates, 6 decimals: the closest
to exact that OpenSCAD 2021.01 writes; its STL and OFF have 6 significant digits), or its SVG for
a 2D model; its figures (volume, area, bounding box, components, Euler characteristic) are
meshdiff's on that mesh, where the corpus's manifest has OpenSCAD's exact ones. The cache key is
the hash of OpenSCAD's version, the model's text and the text of every file it imports, includes
or uses that exists beside it; a cached timeout counts only for a timeout no longer than its own.
"""

import hashlib
import json
import os
import re
import subprocess
import time
from pathlib import Path

from . import children

NAMED_FILES = r'(?:(?:import|surface)\s*\(\s*(?:file|filename)?\s*=?\s*"([^"]*)"|(?:include|use)\s*<([^>]*)>)'
_versions = {}


def models_in(folder):
    """Manifest-like entries for every .csg and .scad file under `folder` (references pending)."""
    folder = Path(folder)
    paths = sorted(p for p in folder.rglob("*") if p.suffix.lower() in (".csg", ".scad") and p.is_file())
    models = []
    for p in paths:
        rel = p.relative_to(folder).as_posix()
        models.append({"csg": rel, "category": rel.split("/")[0] if "/" in rel else ".", "ref": None})
    return models


def default_cache():
    base = os.environ.get("XDG_CACHE_HOME") or str(Path.home() / ".cache")
    return str(Path(base) / "csgeval" / "openscad-references")


def openscad_version(openscad):
    if openscad not in _versions:
        proc = subprocess.run([openscad, "--version"], capture_output=True, text=True, timeout=60)
        _versions[openscad] = (proc.stdout + proc.stderr).strip()
    return _versions[openscad]


def cache_key(src, openscad):
    h = hashlib.sha256(openscad_version(openscad).encode())
    h.update(src.read_bytes())
    for a, b in re.findall(NAMED_FILES, src.read_text(errors="replace")):
        named = src.parent / (a or b)
        if named.is_file():
            h.update(named.name.encode() + b"\0" + named.read_bytes())
    return h.hexdigest()[:32]


def export(openscad, src, mesh, timeout):
    """OpenSCAD's export of the model to `mesh`, written under a temporary name and renamed (a
    concurrent worker never reads half a file). Returns OpenSCAD's process."""
    partial = mesh.with_name(f"{mesh.stem}.{os.getpid()}.part{mesh.suffix}")
    proc = children.run([openscad, "-o", str(partial), str(src)], timeout, capture_output=True, text=True)
    if proc.returncode == 0 and partial.exists():
        partial.replace(mesh)
    else:
        partial.unlink(missing_ok=True)
    return proc


def make_reference(src, folder, key, openscad, timeout, meshdiff):
    """Runs OpenSCAD on the model: the manifest-like reference entry, its mesh in `folder`."""
    mesh = folder / (key + ".3mf")
    start = time.monotonic()
    try:
        proc = export(openscad, src, mesh, timeout)
        seconds = round(time.monotonic() - start, 3)
        if "top level object is empty" in proc.stderr:
            return {"status": "empty", "seconds": seconds}
        if "not a 3D object" in proc.stderr:
            mesh = mesh.with_suffix(".svg")
            proc = export(openscad, src, mesh, timeout)
            if proc.returncode == 0:
                return {"status": "2d", "seconds": seconds, "mesh": str(mesh)}
    except subprocess.TimeoutExpired:
        return {"status": "timeout", "seconds": None, "timeout_seconds": timeout}
    if proc.returncode != 0:
        return {"status": f"error-rc{proc.returncode}", "seconds": seconds,
                "message": (proc.stderr.strip().splitlines() or [""])[-1]}
    fig = json.loads(children.run([meshdiff, str(mesh)], timeout, capture_output=True, text=True).stdout)
    return {"status": "ok", "seconds": seconds, "precision": "3mf-float32", "mesh": str(mesh),
            "volume": fig["volume"], "area": fig["area"], "bbox": fig["bbox"], "components": fig["components"],
            "euler": fig["euler"], "triangles": fig["triangles"], "vertices": fig["vertices"]}


def reference(src, settings):
    """The cached reference of one model, made if missing (safe for concurrent workers: entries
    are written under a temporary name and renamed)."""
    openscad, timeout = settings["openscad"], settings.get("reference_timeout") or settings["timeout"]
    folder = Path(settings.get("reference_cache") or default_cache())
    folder.mkdir(parents=True, exist_ok=True)
    key = cache_key(src, openscad)
    entry = folder / (key + ".json")
    if entry.exists():
        ref = json.loads(entry.read_text())
        if ref["status"] != "timeout" or ref["timeout_seconds"] >= timeout:
            return ref
    ref = make_reference(src, folder, key, openscad, timeout, settings["meshdiff"])
    ref.setdefault("wrapped", False)
    partial = entry.with_suffix(f".{os.getpid()}.part")
    partial.write_text(json.dumps(ref))
    partial.replace(entry)
    return ref
