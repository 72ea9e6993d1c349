"""report.html: one row per model, worst first (the gate's failures, then by status, a model that
differs by its largest relative metric), with csgeval's result and OpenSCAD's reference drawn
from one camera (render.py), the picture of where they differ, the metrics and times; a
checkbox per status filters the rows. Self-contained but for the pictures in images/."""

import html
from collections import Counter

from . import render, report

ORDER = {"crash": 0, "invalid": 0, "timeout": 1, "error": 2, "unsupported": 3, "differs": 4,
         "match": 5, "valid": 5, "skipped": 6}
RELATIVE = ("volume_rel", "area_rel", "bbox_rel", "hausdorff_rel")

STYLE = """
body { font: 14px system-ui, sans-serif; margin: 1.5em; color: #222; }
pre { background: #f4f4f4; padding: .6em; }
table { border-collapse: collapse; }
td, th { border-bottom: 1px solid #ddd; padding: 4px 8px; vertical-align: top; text-align: left; }
td.picture { width: 164px; text-align: center; }
td.picture img { width: 160px; height: 160px; }
.none { width: 160px; height: 160px; display: flex; align-items: center; justify-content: center;
        background: #f4f4f4; color: #777; font-size: 12px; }
.status { font-weight: 600; }
.crash, .invalid, .fail { color: #b00; } .timeout, .error, .unsupported { color: #b60; }
.differs { color: #a70; } .match, .valid { color: #080; } .skipped { color: #777; }
#filters label { margin-right: 1em; }
.legend span { display: inline-block; width: 1em; height: 1em; vertical-align: middle; margin: 0 .3em 0 1em; }
td.metrics { font-family: monospace; font-size: 12px; white-space: nowrap; }
td.note { max-width: 28em; font-size: 12px; }
"""

SCRIPT = """
function applyFilters() {
  const shown = new Set([...document.querySelectorAll('#filters input[data-status]')]
                        .filter(b => b.checked).map(b => b.dataset.status));
  const failuresOnly = document.getElementById('failures-only').checked;
  for (const row of document.querySelectorAll('tr.model')) {
    const visible = shown.has(row.dataset.status) && (!failuresOnly || row.dataset.fails === 'yes');
    row.style.display = visible ? '' : 'none';
  }
}
document.querySelectorAll('#filters input').forEach(b => b.addEventListener('change', applyFilters));
"""


def severity(row):
    m = row.get("metrics", {})
    return max([m[k] for k in RELATIVE if isinstance(m.get(k), (int, float))] or [0])


def failing_models(failures):
    return {f.split(": ", 1)[0] for f in failures}


def worst_first(rows, failures):
    failing = failing_models(failures)
    return sorted(rows, key=lambda r: (r["model"] not in failing, ORDER.get(r["status"], 0), -severity(r), r["model"]))


def picture(row, name, alt, missing):
    path = row.get("pictures", {}).get(name)
    if path:
        return (f'<td class="picture {name}"><a href="{html.escape(path)}"><img src="{html.escape(path)}" '
                f'alt="{html.escape(alt)}"></a></td>')
    return f'<td class="picture {name}"><div class="none">{html.escape(missing)}</div></td>'


def missing_text(row, name):
    if name == "reference":
        return "no reference" + (f" (OpenSCAD: {row['ref_status']})" if row["ref_status"] != "ok" else "")
    if name == "ours":
        return {"skipped": "not run", "timeout": "timed out", "crash": "crashed"}.get(row["status"], "no result")
    return "" if row["status"] != "differs" else "no picture"


def metrics_cell(row):
    m = row.get("metrics", {})
    lines = [f"{k[:-4]} {report.fmt(m[k])}" for k in RELATIVE if k in m]
    lines += [f"{k} {report.pair(m[k])}" for k in ("components", "euler") if k in m]
    return "<br>".join(html.escape(x) for x in lines) or "-"


def model_row(row, failing):
    fails = row["model"] in failing
    ours, theirs = row.get("csgeval_seconds"), row.get("openscad_seconds")
    times = f"csgeval {report.fmt(ours, 2)} s<br>OpenSCAD {report.fmt(theirs, 2)} s"
    note = row.get("note", "") + ("; " + "; ".join(row["image_notes"]) if row.get("image_notes") else "")
    expected = row.get("expected", "-")
    return (f'<tr class="model" data-status="{row["status"]}" data-fails="{"yes" if fails else "no"}" '
            f'data-model="{html.escape(row["model"])}">'
            f'<td>{html.escape(row["model"])}</td>'
            f'<td class="status {row["status"]}">{row["status"]}'
            f'{" <span class=fail>(fails)</span>" if fails else ""}<br><small>expected {expected}</small></td>'
            + picture(row, "ours", "csgeval's result", missing_text(row, "ours"))
            + picture(row, "reference", "OpenSCAD's reference", missing_text(row, "reference"))
            + picture(row, "diff", "where they differ", missing_text(row, "diff"))
            + f'<td class="metrics">{metrics_cell(row)}</td><td>{times}</td>'
            f'<td class="note">{html.escape(note)}</td></tr>')


def filters(rows):
    counts = Counter(r["status"] for r in rows)
    boxes = [f'<label><input type="checkbox" data-status="{s}" checked> {s} ({counts[s]})</label>'
             for s in sorted(counts, key=lambda s: (ORDER.get(s, 0), s))]
    boxes.append('<label><input type="checkbox" id="failures-only"> failures only</label>')
    return '<div id="filters">' + "".join(boxes) + "</div>"


def legend():
    items = "".join(f'<span style="background:{c}"></span>{html.escape(t)}' for t, c in render.LEGEND)
    return f'<p class="legend">Where they differ: csgeval\'s faces by distance to OpenSCAD\'s surface{items}</p>'


def write(folder, rows, summary, args):
    failing = failing_models(summary["failures"])
    body = "\n".join(model_row(r, failing) for r in worst_first(rows, summary["failures"]))
    page = f"""<!doctype html>
<html lang="en"><head><meta charset="utf-8"><title>ThingiCSG report</title><style>{STYLE}</style></head>
<body>
<h1>ThingiCSG report</h1>
<p>{html.escape(report.run_line(args))}</p>
<pre>{html.escape(report.summary_text(summary))}</pre>
{"".join(f"<p class=fail>FAIL: {html.escape(f)}</p>" for f in summary["failures"])}
{filters(rows)}
{legend()}
<table id="models"><thead><tr><th>model</th><th>status</th><th>csgeval</th><th>OpenSCAD</th><th>where they differ</th>
<th>metrics (relative)</th><th>time</th><th>note</th></tr></thead>
<tbody>
{body}
</tbody></table>
<script>{SCRIPT}</script>
</body></html>
"""
    (folder / "report.html").write_text(page)
