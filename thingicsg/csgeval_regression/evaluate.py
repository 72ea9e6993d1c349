"""One model's task, the same whether it runs in the runner's own threads or on a Dask worker:
csgeval on the model, the judgement against OpenSCAD's reference (judge.py), the pictures for
report.html (render.py). It returns the report row and the pictures' bytes; it never raises for
anything a model can do (a crash of csgeval is a row with status `crash`).

A job is {"model": a manifest entry, "corpus": the corpus folder as the worker sees it,
"package": None, or {path in the corpus: bytes} when the inputs travel with the task}."""

import json
import os
import re
import shutil
import signal
import subprocess
import tempfile
import time
import traceback
from pathlib import Path

from . import children, judge, library, render

# The top level of a `wrapped` model is one mesh that OpenSCAD exports without CGAL; its
# reference went through CGAL inside this cube (README of the corpus), so csgeval gets the same.
WRAP_HEAD = "intersection() {\n\tcube(size = [1e7, 1e7, 1e7], center = true);\n\tgroup() {\n"
WRAP_TAIL = "\t}\n}\n"
IMPORTED = r'(?:import|surface)\s*\(\s*(?:file|filename)?\s*=?\s*"([^"]*)"'


def imported_files(src):
    """The files import()/surface() name, as written in the model."""
    return re.findall(IMPORTED, src.read_text(errors="replace"))


def missing_imports(src):
    """The imported files that are not beside the model (the manifest does not flag every such
    model as missing-import)."""
    return sorted({n for n in imported_files(src) if not (src.parent / n).exists()})


def wrapped_input(src, name, work):
    """The model inside the 10^7 cube, with import paths made absolute (it is written elsewhere)."""
    folder = src.parent

    def absolute(match):
        path = match.group(2)
        return match.group(1) + (path if os.path.isabs(path) else str(folder / path)) + '"'

    text = re.sub(r'((?:file|filename)\s*=\s*")([^"]*)"', absolute, src.read_text())
    body = "".join("\t\t" + line + "\n" for line in text.splitlines())
    out = work / "inputs" / name
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text(WRAP_HEAD + body + WRAP_TAIL)
    return out


def worker_threads():
    """csgeval's --threads on a Dask worker: the machine's cores over the worker's task slots."""
    try:
        from distributed import get_worker
        slots = get_worker().state.nthreads
    except (ImportError, ValueError, AttributeError):
        slots = 1
    return max(1, (os.cpu_count() or 1) // max(1, slots))


def run_csgeval(row, src, out, settings):
    """csgeval on one input; fills the row's run fields. Returns its exit code, None on a timeout."""
    cmd = [settings["csgeval"], str(src), "-o", str(out), "--stats",
           "--threads", str(settings.get("threads") or worker_threads())]
    if settings["format_name"] and out.suffix != ".svg":
        cmd += ["--export-format", settings["format_name"]]
    start = time.monotonic()
    proc = children.popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    try:
        stdout, stderr = proc.communicate(timeout=settings["timeout"])
    except subprocess.TimeoutExpired:
        os.killpg(proc.pid, signal.SIGKILL)
        proc.communicate()
        row.update(status="timeout", csgeval_seconds=None,
                   note=f"csgeval did not finish in {settings['timeout']:g} s", partial_output=out.exists())
        return None
    row["csgeval_seconds"] = round(time.monotonic() - start, 3)
    row["exit_code"] = proc.returncode
    row["warnings"] = [line for line in stderr.splitlines() if line.startswith("WARNING")][:20]
    if stdout.strip():
        try:
            row["stats"] = json.loads(stdout.strip().splitlines()[-1])
        except json.JSONDecodeError:
            pass
    errors = [line for line in stderr.splitlines() if line.startswith("csgeval:")]
    row["error"] = errors[-1] if errors else ""
    if proc.returncode < 0:
        row.update(status="crash", note=f"killed by signal {-proc.returncode}")
    return proc.returncode


def new_row(model, ref):
    return {"model": model["csg"], "category": model["category"], "ref_status": ref["status"],
            "openscad_seconds": ref.get("seconds") if ref["status"] in judge.WITH_REFERENCE else None,
            "wrapped": bool(ref.get("wrapped"))}


def evaluate_model(model, corpus, work, settings):
    """The row and the pictures of one model whose inputs are under `corpus`."""
    src = corpus / model["csg"]
    ref = model.get("ref") or library.reference(src, settings)
    row = new_row(model, ref)
    missing = missing_imports(src)
    if ref["status"] == "missing-import" or missing:
        row.update(status="skipped", note="imported files not in the corpus: " + ", ".join(missing[:4])
                   + (" ..." if len(missing) > 4 else ""))
        return row, {}
    if ref.get("wrapped"):
        src = wrapped_input(src, model["csg"], work)
    two_d = ref["status"] == "2d"
    out = work / "out" / (str(Path(model["csg"]).with_suffix("")) + "." + ("svg" if two_d else settings["format_ext"]))
    out.parent.mkdir(parents=True, exist_ok=True)
    if out.exists():
        out.unlink()
    code = run_csgeval(row, src, out, settings)
    if code is not None and code >= 0:
        row["partial_output"] = code != 0 and out.exists()
        judge.judge(row, {**model, "ref": ref}, corpus, out, code, settings["meshdiff"], settings["timeout"])
    ours = out if code == 0 and row["status"] not in ("invalid", "crash") else None
    reference = corpus / ref["mesh"] if ref.get("mesh") else None
    return row, pictures(row, ours, reference, ref, work, settings)


def pictures(row, ours, reference, ref, work, settings):
    """report.html's pictures of the model (none when --no-images or nothing to draw)."""
    if not settings.get("images") or (ours is None and reference is None):
        return {}
    folder = Path(tempfile.mkdtemp(prefix="pictures-", dir=work))
    try:
        return render.pictures(row, ours, reference, (row.get("bbox"), ref.get("bbox")), folder,
                               settings["meshdiff"], settings["openscad"])
    except Exception as e:  # a picture that cannot be made never changes the model's status
        row["image_notes"] = [f"no pictures: {type(e).__name__}: {e}"]
        return {}
    finally:
        shutil.rmtree(folder, ignore_errors=True)


def unpack(package, folder):
    for name, data in package.items():
        path = folder / name
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_bytes(data)


def relative_paths(row, prefixes):
    """Paths in the row's messages relative to the corpus, so that a row reads the same
    wherever it ran."""
    def strip(text):
        for p in prefixes:
            text = text.replace(p, "")
        return text

    for key in ("note", "error"):
        if isinstance(row.get(key), str):
            row[key] = strip(row[key])
    row["warnings"] = [strip(w) for w in row.get("warnings", [])]
    if "stats" in row and isinstance(row["stats"].get("input"), str):
        row["stats"]["input"] = strip(row["stats"]["input"])


def evaluate(job, settings):
    """The task: {"row": ..., "pictures": {name: png bytes}}. `settings["work"]` is the folder
    for inputs and outputs (the report folder when local); without it, a private temporary one."""
    model = job["model"]
    scratch = None
    try:
        work = Path(settings["work"]) if settings.get("work") else Path(tempfile.mkdtemp(prefix="thingicsg-"))
        scratch = None if settings.get("work") else work
        corpus = Path(job["corpus"])
        if job.get("package") is not None:
            corpus = work / "corpus"
            unpack(job["package"], corpus)
        row, pictures = evaluate_model(model, corpus, work, settings)
        relative_paths(row, [str(work / "inputs") + os.sep, str(corpus) + os.sep])
        return {"row": row, "pictures": pictures}
    except Exception as e:  # a defect of the runner must still leave the model's row
        ref = model.get("ref") or {"status": "unknown"}
        row = new_row(model, ref)
        row.update(status="error", note=f"runner: {type(e).__name__}: {e}",
                   traceback=traceback.format_exc(limit=4))
        return {"row": row, "pictures": {}}
    finally:
        if scratch is not None:
            shutil.rmtree(scratch, ignore_errors=True)
