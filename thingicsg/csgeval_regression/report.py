"""report.md and report.json of a ThingiCSG run: a row per model, and the summary (counts per
status, share of matches among the models with a reference, csgeval time against OpenSCAD's on
the models both completed, the slowest models, the models OpenSCAD could not finish)."""

import json
import time
from collections import Counter

from .judge import WITH_REFERENCE


# What of a row depends on when, where and with how many threads it ran: csgeval's time, and of
# its statistics all but the result's figures (its own timings, the input's path, and the
# arrangement's internal counters, which depend on the thread count).
RESULT_STATS = ("dimension", "vertices", "triangles", "volume", "area")


def comparable(row):
    """A row without what may differ between two runs of the same build on the same inputs."""
    out = {k: v for k, v in row.items() if k not in ("csgeval_seconds", "stats")}
    out["stats"] = {k: v for k, v in row.get("stats", {}).items() if k in RESULT_STATS}
    return out


def summarize(rows, failures):
    counts = Counter(r["status"] for r in rows)
    with_ref = [r for r in rows if r["ref_status"] in WITH_REFERENCE and r["status"] != "skipped"]
    matches = sum(r["status"] == "match" for r in with_ref)
    both = [r for r in with_ref if r["status"] in ("match", "differs") and r.get("csgeval_seconds") is not None
            and r.get("openscad_seconds")]
    ours = sum(r["csgeval_seconds"] for r in both)
    theirs = sum(r["openscad_seconds"] for r in both)
    no_ref = [r for r in rows if r["ref_status"] not in WITH_REFERENCE and r["status"] != "skipped"]
    slowest = sorted((r for r in rows if r.get("csgeval_seconds") is not None),
                     key=lambda r: -r["csgeval_seconds"])[:10]
    return {
        "models": len(rows),
        "counts": dict(sorted(counts.items())),
        "with_reference": len(with_ref),
        "skipped": sorted(r["model"] for r in rows if r["status"] == "skipped"),
        "match": matches,
        "match_share": matches / len(with_ref) if with_ref else None,
        "timing": {"models": len(both), "csgeval_seconds": round(ours, 3), "openscad_seconds": round(theirs, 3),
                   "ratio": ours / theirs if theirs else None},
        "without_reference": {
            "models": len(no_ref),
            "completed": sum(r["status"] in ("valid", "invalid") for r in no_ref),
            "valid": sum(r["status"] == "valid" for r in no_ref),
            "by_openscad_status": dict(Counter(r["ref_status"] for r in no_ref)),
        },
        "slowest": [{"model": r["model"], "csgeval_seconds": r["csgeval_seconds"],
                     "openscad_seconds": r.get("openscad_seconds")} for r in slowest],
        "failures": failures,
    }


def summary_text(s):
    t = s["timing"]
    nr = s["without_reference"]
    share = f"{100 * s['match_share']:.1f} %" if s["match_share"] is not None else "-"
    ratio = f"{t['ratio']:.3f}" if t["ratio"] is not None else "-"
    lines = [
        f"models: {s['models']}  " + "  ".join(f"{k}: {v}" for k, v in s["counts"].items()),
        f"with an OpenSCAD reference (and every input file): {s['with_reference']}, match: {s['match']} ({share})",
        f"time on the {t['models']} models both completed: csgeval {t['csgeval_seconds']:.2f} s, "
        f"OpenSCAD {t['openscad_seconds']:.2f} s, ratio {ratio}",
        f"without a reference (OpenSCAD timed out or failed): {nr['models']}, csgeval completed {nr['completed']}, "
        f"valid {nr['valid']}",
    ]
    return "\n".join(lines)


def fmt(x, digits=1):
    if x is None:
        return "-"
    if isinstance(x, float):
        return f"{x:.{digits}e}" if x and (abs(x) < 1e-2 or abs(x) >= 1e4) else f"{x:.{digits + 2}g}"
    return str(x)


def pair(p):
    """ "ours vs reference" for a pair, the value alone when they agree or there is no reference."""
    if p is None or p == []:
        return "-"
    if not isinstance(p, (list, tuple)):
        return str(p)
    return str(p[0]) if p[0] == p[1] else f"{p[0]} vs {p[1]}"


def where(args):
    if args.scheduler:
        return f"Dask scheduler {args.scheduler} ({args.inputs} inputs)"
    return f"{args.jobs} job(s)"


def run_line(args):
    source = f"library `{args.corpus}`" if args.library else f"subset `{args.subset}`"
    return f"{source}, {where(args)}, timeout {args.timeout:g} s, output `{args.format}`."


def write(folder, rows, summary, failures, args):
    meta = {"date": time.strftime("%Y-%m-%d %H:%M:%S"), "subset": args.subset, "jobs": args.jobs,
            "scheduler": args.scheduler, "library": bool(args.library),
            "timeout": args.timeout, "corpus": str(args.corpus), "format": args.format}
    (folder / "report.json").write_text(json.dumps({"run": meta, "summary": summary, "models": rows}, indent=1))
    out = ["# ThingiCSG report", "", f"{meta['date']}, {run_line(args)} Pictures: report.html.", "",
           "```", summary_text(summary), "```", ""]
    if failures:
        out += ["## Failures", ""] + [f"- {f}" for f in failures] + [""]
    out += ["## Slowest (csgeval)", "", "| model | csgeval s | OpenSCAD s |", "|---|---:|---:|"]
    out += [f"| {s['model']} | {s['csgeval_seconds']:.2f} | {fmt(s['openscad_seconds'])} |" for s in summary["slowest"]]
    out += ["", "## Models", "",
            "| model | status | expected | ΔV/V | ΔA/A | bbox | Hausdorff | components | Euler | shells | "
            "csgeval s | OpenSCAD s | ratio | note |",
            "|---|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---|"]
    for r in rows:
        m = r.get("metrics", {})
        ours, theirs = r.get("csgeval_seconds"), r.get("openscad_seconds")
        ratio = f"{ours / theirs:.2f}" if ours is not None and theirs else "-"
        note = r.get("note", "").replace("|", "\\|").replace("\n", " ")[:160]
        out.append(f"| {r['model']} | {r['status']} | {r.get('expected', '-')} | {fmt(m.get('volume_rel'))} | "
                   f"{fmt(m.get('area_rel'))} | {fmt(m.get('bbox_rel'))} | {fmt(m.get('hausdorff_rel'))} | "
                   f"{pair(m.get('components'))} | {pair(m.get('euler'))} | {pair(m.get('shells'))} | "
                   f"{fmt(ours, 2) if ours is not None else '-'} | {fmt(theirs, 2) if theirs else '-'} | {ratio} | "
                   f"{note} |")
    (folder / "report.md").write_text("\n".join(out) + "\n")
