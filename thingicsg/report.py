"""report.md and report.json of a ThingiCSG run: a row per model, and the summary (counts per
status, share of matches among the models with a reference, csgeval time against OpenSCAD's on
the models both completed, the slowest models, the models OpenSCAD could not finish)."""

import json
import time
from collections import Counter

WITH_REFERENCE = ("ok", "empty", "2d")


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


def write(folder, rows, summary, failures, args):
    meta = {"date": time.strftime("%Y-%m-%d %H:%M:%S"), "subset": args.subset, "jobs": args.jobs,
            "timeout": args.timeout, "corpus": str(args.corpus), "format": args.format}
    (folder / "report.json").write_text(json.dumps({"run": meta, "summary": summary, "models": rows}, indent=1))
    out = ["# ThingiCSG report", "",
           f"{meta['date']}, subset `{args.subset}`, {args.jobs} job(s), timeout {args.timeout:g} s, "
           f"output `{args.format}`.", "", "```", summary_text(summary), "```", ""]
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
