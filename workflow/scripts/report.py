#!/usr/bin/env python3
"""Gathers the headline figures of a workflow run (docs/workflow.md) into figures.json and a
dashboard: report/index.html (static, nothing to download) and the same as report.md.

Each input is an hsm report (timeline-report.json, replay.json, a skeleton report.json,
fit-report.json, groups-eval.json, a HOG report.json, an extract-rgbd summary.json, an object
training report.json, a simulation summary.json, a benchmark's speed-ups.json) at
<out>/<kind>/<set>/<stage>/<file>; its "format" key says how to read it. A figure is named
"<kind>/<set>/<what>" and is a number; figures.json maps each name to its value. With
--baselines, `hsm eval compare` judges every figure against the baselines (regressed, improved,
missing); --history appends the run's figures to a JSON Lines file, whose earlier runs draw the
trend of each figure. The pictures of each stage (confusion matrices, reliability diagrams,
maps, the simulator's last snapshot) and those given with --pictures are shown per set.
"""
import argparse
import datetime
import glob
import html
import json
import os
import subprocess
import sys


def timeline(j):
    for r in j["results"]:
        yield f"pooled accuracy, classifier {r['classifier']}, {r['variant']}", r["pooled_accuracy"]


def replay(j):
    s = j["stats"]
    if s.get("scored"):
        yield "replay accuracy", s["accuracy"]
    yield "replay mean log-loss", s["mean_log_loss"]


def skeleton(j):
    for protocol, p in sorted(j["protocols"].items()):
        for system, r in sorted(p["systems"].items()):
            yield f"{protocol} accuracy, {system}", r["pooled"]["accuracy"]


def fit_logistic(j):
    for source, s in sorted(j["sources"].items()):
        yield f"{source} held-out accuracy", s["test"]["accuracy"]
        yield f"{source} held-out mean log-likelihood", s["test"]["mean_log_likelihood"]


def groups_eval(j):
    for m in j["methods"]:
        for t, name in (("t2_3", "T=2/3"), ("t1", "T=1")):
            yield f"{m['method']} held-out F1 {name}", m["pooled_held_out"][t]["f1"]


def simulation(j):
    for policy, p in sorted(j["policies"].items()):
        if policy != "oracle":
            yield f"{policy} ratio to oracle", p["ratio_to_oracle"]


def rgbd_extract(j):
    sc = j.get("score") or {}
    for key, what in (("precision", "detection precision"), ("recall", "detection recall"),
                      ("recall_in_range", "detection recall in range")):
        if key in sc:
            yield what, sc[key]
    ev = j.get("evidence") or {}
    if ev.get("scored"):  # the HOG model's evidence on the views it was trained on
        yield "evidence accuracy on the training views", ev["accuracy"]


def object_training(j):
    for row in j["protocol"]["rows"]:
        yield f"{row['feature']} pooled accuracy", row["pooled"]["accuracy"]


def anomalies(j):
    for k in j["kinds"]:
        if "auc" in k:
            yield f"{k['kind']} ROC AUC", k["auc"]


def presence(j):
    for m in j["models"]:
        yield f"presence {m['model']} Brier score", m["brier"]
        yield f"presence {m['model']} log-loss", m["log_loss"]


def speed_ups(j):
    for name, r in j["speed_ups"].items():
        yield f"{name} speed-up", r["speed_up"]


READERS = {
    "hsm.timeline-report": timeline,
    "hsm.replay": replay,
    "hsm.skeleton-report": skeleton,
    "hsm.hog-report": skeleton,  # the same protocols, with the HOG systems beside the skeleton's
    "hsm.rgbd-extract": rgbd_extract,
    "hsm.object-training-report": object_training,
    "hsm.fit-logistic-report": fit_logistic,
    "hsm.groups-eval": groups_eval,
    "hsm.simulation": simulation,
    "hsm.speed-ups": speed_ups,
    "hsm.anomaly-eval": anomalies,
    "hsm.presence-eval": presence,
}

# The pictures a stage folder may hold, shown in this order; of the simulator's daily snapshots
# only the last day's.
PICTURES = ("maps.png", "confusion-*.png", "reliability-*.png", "curves-*.png", "roc.png")


def stage_pictures(stage_dir):
    found = []
    for pattern in PICTURES:
        found += sorted(glob.glob(os.path.join(stage_dir, pattern)))
    snapshots = sorted(glob.glob(os.path.join(stage_dir, "snapshots", "*.png")))
    return found + snapshots[-1:]


def write_atomic(path, text):
    with open(path + ".tmp", "w", encoding="utf-8") as f:
        f.write(text)
    os.replace(path + ".tmp", path)


def compare(hsm, baselines, figures_json):
    """`hsm eval compare` of the run's figures against the baselines, as its JSON."""
    r = subprocess.run([hsm, "eval", "compare", baselines, figures_json, "--json"],
                       capture_output=True, text=True)
    if r.returncode not in (0, 3):
        sys.exit(f"report: hsm eval compare failed: {r.stderr.strip()}")
    return json.loads(r.stdout)


def read_history(path):
    """The earlier runs of a JSON Lines history, oldest first; lines that are not a run's
    figures (a run killed while appending) are skipped."""
    runs = []
    if path and os.path.exists(path):
        with open(path, encoding="utf-8") as f:
            for line in f:
                try:
                    run = json.loads(line)
                except json.JSONDecodeError:
                    continue
                if isinstance(run, dict) and isinstance(run.get("figures"), dict):
                    runs.append(run)
    return runs


def svg_trend(values, baseline, tolerance_band, width=160, height=28):
    """A small line of a figure's values over the runs (oldest left), the baseline dashed and
    its tolerance shaded; None for no value in a run."""
    pts = [(i, v) for i, v in enumerate(values) if v is not None]
    if not pts:
        return ""
    ys = [v for _, v in pts] + ([baseline] if baseline is not None else [])
    if tolerance_band:
        ys += list(tolerance_band)
    lo, hi = min(ys), max(ys)
    if hi - lo < 1e-12:
        lo, hi = lo - 0.5 * max(abs(lo), 1e-3), hi + 0.5 * max(abs(hi), 1e-3)
    n = max(len(values) - 1, 1)

    def xy(i, v):  # a run alone is drawn at the right end, where the latest run is
        x = 2 + (width - 4) * (i / n if len(values) > 1 else 1)
        return x, height - 2 - (height - 4) * (v - lo) / (hi - lo)

    parts = [f'<svg class="trend" width="{width}" height="{height}" viewBox="0 0 {width} {height}"'
             ' xmlns="http://www.w3.org/2000/svg" role="img">']
    if tolerance_band:
        _, y1 = xy(0, tolerance_band[1])
        _, y0 = xy(0, tolerance_band[0])
        parts.append(f'<rect x="0" y="{y1:.1f}" width="{width}" height="{max(y0 - y1, 0.5):.1f}" '
                     'fill="#e3ecf7"/>')
    if baseline is not None:
        _, yb = xy(0, baseline)
        parts.append(f'<line x1="0" y1="{yb:.1f}" x2="{width}" y2="{yb:.1f}" stroke="#7a8aa0" '
                     'stroke-dasharray="3,2" stroke-width="1"/>')
    line = " ".join(f"{x:.1f},{y:.1f}" for x, y in (xy(i, v) for i, v in pts))
    parts.append(f'<polyline points="{line}" fill="none" stroke="#1f5fa8" stroke-width="1.5"/>')
    x, y = xy(*pts[-1])
    parts.append(f'<circle cx="{x:.1f}" cy="{y:.1f}" r="2.2" fill="#1f5fa8"/>')
    parts.append(f"<title>{len(pts)} runs: {pts[0][1]:.4g} .. {pts[-1][1]:.4g}</title></svg>")
    return "".join(parts)


def text_trend(values):
    """The same trend as block characters, for the Markdown report."""
    vs = [v for v in values if v is not None]
    if len(vs) < 2:
        return ""
    lo, hi = min(vs), max(vs)
    blocks = "▁▂▃▄▅▆▇█"
    return "".join(" " if v is None else blocks[0 if hi - lo < 1e-12 else
                                                 min(7, int(8 * (v - lo) / (hi - lo)))]
                   for v in values)


STYLE = """
body { font: 14px/1.45 system-ui, sans-serif; margin: 24px auto; max-width: 1180px; color: #1d2430;
       padding: 0 16px; }
h1 { font-size: 24px; margin-bottom: 4px; } h3 { font-size: 15px; margin: 18px 0 4px; } h2 { font-size: 18px; margin-top: 32px;
  border-bottom: 1px solid #d5dbe3; padding-bottom: 4px; }
.summary { font-size: 16px; padding: 10px 14px; border-radius: 6px; margin: 14px 0; }
.summary.ok { background: #e6f4ea; border: 1px solid #9fd3ad; }
.summary.bad { background: #fbe9e7; border: 1px solid #f0a9a0; }
table { border-collapse: collapse; width: 100%; margin: 8px 0 16px; }
th, td { padding: 3px 8px; border-bottom: 1px solid #e6e9ee; text-align: left; vertical-align: middle; }
td.num { text-align: right; font-variant-numeric: tabular-nums; }
table.figures { table-layout: fixed; } table.figures td:first-child { overflow-wrap: anywhere; }
table.figures col.what { width: 44%; } table.figures col.n { width: 9%; }
table.figures col.tol { width: 12%; } table.figures col.trend { width: 18%; }
th { background: #f3f5f8; font-weight: 600; }
tr.regressed td, tr.missing td { background: #fde7e4; }
tr.improved td, tr.holds td { background: #f1f9f3; }
span.tag { border-radius: 3px; padding: 1px 6px; font-size: 12px; color: #fff; }
span.regressed, span.missing { background: #c5352a; } span.holds { background: #2f8a46; }
span.improved { background: #1b6e34; } span.new, span.none { background: #7a8aa0; }
.pictures { display: flex; flex-wrap: wrap; gap: 12px; }
figure { margin: 0; max-width: 370px; } figure img { max-width: 100%; border: 1px solid #d5dbe3; }
figcaption { font-size: 12px; color: #56607a; }
.meta { color: #56607a; }
"""


def render(doc, comparison, history, sections, pictures, out_dir, report_dir):
    """index.html and report.md of the run."""
    figures = doc["figures"]
    rows = {r["name"]: r for r in (comparison or {}).get("figures", [])}
    runs = history[-60:]
    counts = (comparison or {}).get("counts", {})
    bad = counts.get("regressed", 0) + counts.get("missing", 0)
    now = datetime.datetime.now(datetime.timezone.utc).strftime("%Y-%m-%d %H:%M UTC")
    versions = ", ".join(doc["hsm_versions"])
    if comparison:
        summary = (f"{counts.get('holds', 0) + counts.get('improved', 0) + counts.get('regressed', 0)}"
                   f" figures against {comparison['old']['path']}: {counts.get('regressed', 0)} "
                   f"regressed, {counts.get('missing', 0)} missing, {counts.get('improved', 0)} "
                   f"improved, {counts.get('new', 0)} without a baseline")
    else:
        summary = f"{len(figures)} figures; no baselines to compare with"

    def trend_values(name):
        return [r["figures"].get(name) for r in runs]

    def status(name):
        r = rows.get(name)
        return r["change"] if r else "none"

    def band(r):
        if not r or r.get("old") is None:
            return None
        allowed = r["tolerance"] * (abs(r["old"]) if r["relative"] else 1)
        return (r["old"] - allowed, r["old"] + allowed)

    h = ["<!doctype html>", '<html lang="en"><head><meta charset="utf-8">',
         '<meta name="viewport" content="width=device-width, initial-scale=1">',
         f"<title>hsm evaluation {html.escape(now)}</title><style>{STYLE}</style></head><body>",
         "<h1>hsm evaluation</h1>",
         f'<p class="meta">{html.escape(now)} · hsm {html.escape(versions)} · {len(figures)} '
         f"figures from {len(sections)} reports · {len(runs)} run{'' if len(runs) == 1 else 's'} "
         "in the history</p>",
         f'<p class="summary {"bad" if bad else "ok"}">{html.escape(summary)}</p>']
    md = ["# hsm evaluation", "", f"{now} · hsm {versions} · {len(figures)} figures from "
          f"{len(sections)} reports · {len(runs)} run{'' if len(runs) == 1 else 's'} in the "
          "history", "", f"**{summary}**", ""]
    problems = [r for r in rows.values() if r["change"] in ("regressed", "missing")]
    if problems:
        h.append("<h2>Regressed or missing</h2><table><tr><th>figure</th><th>baseline</th>"
                 "<th>this run</th><th></th></tr>")
        md += ["## Regressed or missing", "", "| figure | baseline | this run | |",
               "| --- | ---: | ---: | --- |"]
        for r in problems:
            new = "-" if r["new"] is None else f"{r['new']:.4f}"
            h.append(f'<tr class="{r["change"]}"><td>{html.escape(r["name"])}</td>'
                     f'<td class="num">{r["old"]:.4f}</td><td class="num">{new}</td>'
                     f'<td><span class="tag {r["change"]}">{r["change"]}</span></td></tr>')
            md.append(f"| {r['name']} | {r['old']:.4f} | {new} | {r['change']} |")
        h.append("</table>")
        md.append("")
    # Per set: an overview row, then its stages' tables and its pictures.
    sets = {}
    for title, kind_name, names in sections:
        sets.setdefault(kind_name, []).append((title, names))
    h.append("<h2>Sets</h2><table><tr><th>set</th><th>figures</th><th>regressed or missing</th>"
             "<th></th></tr>")
    md += ["## Sets", "", "| set | figures | regressed or missing |", "| --- | ---: | ---: |"]
    for kind_name, stages in sets.items():
        names = [n for _, ns in stages for n in ns]
        nbad = sum(status(n) in ("regressed", "missing") for n in names)
        judged = any(status(n) in ("holds", "improved") for n in names)
        st = "regressed" if nbad else ("holds" if judged else ("new" if names and all(
            status(n) == "new" for n in names) else "none"))
        anchor = html.escape(kind_name.replace("/", "-"))
        h.append(f'<tr class="{st}"><td><a href="#{anchor}">{html.escape(kind_name)}</a></td>'
                 f'<td class="num">{len(names)}</td><td class="num">{nbad}</td>'
                 f'<td><span class="tag {st}">{st}</span></td></tr>')
        md.append(f"| {kind_name} | {len(names)} | {nbad} |")
    h.append("</table>")
    md.append("")
    for kind_name, stages in sets.items():
        h.append(f'<h2 id="{html.escape(kind_name.replace("/", "-"))}">{html.escape(kind_name)}</h2>')
        md += [f"## {kind_name}", ""]
        for title, names in stages:
            h.append(f"<h3>{html.escape(title)}</h3>")
            h.append('<table class="figures"><colgroup><col class="what"><col class="n">'
                     '<col class="n"><col class="tol"><col class="trend"><col></colgroup>'
                     "<tr><th>figure</th><th>this run</th><th>baseline</th>"
                     "<th>tolerance</th><th>trend</th><th></th></tr>")
            md += [f"### {title}", "", "| figure | this run | baseline | trend | |",
                   "| --- | ---: | ---: | --- | --- |"]
            for name in names:
                r, st, v = rows.get(name), status(name), figures[name]
                base = "" if not r or r.get("old") is None else f"{r['old']:.4f}"
                tol = ""
                if r and r.get("old") is not None:
                    tol = (f"{100 * r['tolerance']:.3g} %" if r["relative"]
                           else f"{r['tolerance']:.3g}") + " (" + r["better"] + ")"
                values = trend_values(name)
                what = name.split("/", 2)[2]
                h.append(f'<tr class="{st}"><td>{html.escape(what)}</td>'
                         f'<td class="num">{v:.4f}</td><td class="num">{base}</td><td>{tol}</td>'
                         f'<td>{svg_trend(values, r["old"] if r else None, band(r))}</td>'
                         f'<td><span class="tag {st}">{st}</span></td></tr>')
                md.append(f"| {what} | {v:.4f} | {base} | {text_trend(values)} | {st} |")
            h.append("</table>")
            md.append("")
        pics = pictures.get(kind_name, [])
        if pics:
            h.append('<div class="pictures">')
            for p in pics:
                rel = os.path.relpath(p, report_dir)
                cap = os.path.relpath(p, out_dir)
                h.append(f'<figure><a href="{html.escape(rel)}"><img src="{html.escape(rel)}" '
                         f'alt="{html.escape(cap)}"></a>'
                         f"<figcaption>{html.escape(cap)}</figcaption></figure>")
                md.append(f"![{cap}]({rel})")
            h.append("</div>")
            md.append("")
    h.append("</body></html>")
    return "\n".join(h) + "\n", "\n".join(md) + "\n"


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", required=True, help="the workflow's output folder")
    ap.add_argument("--figures", required=True, help="figures.json to write")
    ap.add_argument("--markdown", required=True, help="report.md to write")
    ap.add_argument("--html", required=True, help="index.html to write")
    ap.add_argument("--hsm", default="hsm", help="the hsm binary (for `hsm eval compare`)")
    ap.add_argument("--baselines", help="baselines YAML to judge the figures by")
    ap.add_argument("--history", help="JSON Lines file to append this run's figures to")
    ap.add_argument("--pictures", nargs="*", default=[],
                    help="more pictures at <out>/<kind>/<set>/<stage>/<file>, shown with their set")
    ap.add_argument("reports", nargs="*")
    a = ap.parse_args()
    figures, sections, versions_seen, pictures = {}, [], set(), {}

    def where(path):
        rel = os.path.relpath(path, a.out).split(os.sep)
        if len(rel) < 4 or rel[0] == "..":
            sys.exit(f"report: {path} is not <out>/<kind>/<set>/<stage>/<file>")
        return rel

    for path in a.reports:
        rel = where(path)
        kind, name = rel[0], rel[1]
        with open(path, encoding="utf-8") as f:
            j = json.load(f)
        fmt = j.get("format")
        if fmt not in READERS:
            sys.exit(f"report: {path}: format {fmt!r} is not one the report reads")
        versions_seen.add(str(j.get("hsm_version", "?")))
        names = []
        for what, v in READERS[fmt](j):
            figures[f"{kind}/{name}/{what}"] = float(v)
            names.append(f"{kind}/{name}/{what}")
        kind_name = f"{kind}/{name}"
        pictures.setdefault(kind_name, []).extend(stage_pictures(os.path.dirname(path)))
        sections.append((f"{rel[2]} ({rel[3]}, hsm {j.get('hsm_version', '?')})", kind_name,
                         names))
    for p in a.pictures:
        rel = where(p)
        kind_name = f"{rel[0]}/{rel[1]}"
        pictures.setdefault(kind_name, []).insert(0, p)
    versions = sorted(versions_seen)
    doc = {"format": "hsm.figures", "version": 1, "hsm_versions": versions, "figures": figures}
    write_atomic(a.figures, json.dumps(doc, indent=1) + "\n")
    comparison = None
    if a.baselines:
        comparison = compare(a.hsm, a.baselines, a.figures)
        by_change = {}
        for r in comparison["figures"]:
            by_change.setdefault(r["change"], []).append(r["name"])
        c = comparison["counts"]
        doc["baselines"] = {"file": a.baselines,
                            "compared": c["holds"] + c["regressed"] + c["improved"],
                            "regressed": by_change.get("regressed", []),
                            "improved": by_change.get("improved", []),
                            "missing": by_change.get("missing", [])}
        write_atomic(a.figures, json.dumps(doc, indent=1) + "\n")
    history = read_history(a.history)
    entry = {"date": datetime.datetime.now(datetime.timezone.utc).isoformat(timespec="seconds"),
             "hsm_versions": versions, "figures": figures}
    if a.history:
        with open(a.history, "a", encoding="utf-8") as f:
            f.write(json.dumps(entry) + "\n")
    report_dir = os.path.dirname(os.path.abspath(a.html))
    page, md = render(doc, comparison, history + [entry], sections, pictures,
                      os.path.abspath(a.out), report_dir)
    write_atomic(a.markdown, md)
    write_atomic(a.html, page)


if __name__ == "__main__":
    main()
