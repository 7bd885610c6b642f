#!/usr/bin/env python3
"""Gathers the headline figures of a workflow run (docs/workflow.md) into figures.json and a
Markdown report.

Each input is an hsm report (timeline-report.json, replay.json, a skeleton report.json,
fit-report.json, groups-eval.json, a simulation summary.json) at
<out>/<kind>/<set>/<stage>/<file>; its "format" key says how to read it. A figure is named
"<kind>/<set>/<what>" and is a number; figures.json maps each name to its value, in the
order of the inputs.
"""
import argparse
import json
import os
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


READERS = {
    "hsm.timeline-report": timeline,
    "hsm.replay": replay,
    "hsm.skeleton-report": skeleton,
    "hsm.fit-logistic-report": fit_logistic,
    "hsm.groups-eval": groups_eval,
    "hsm.simulation": simulation,
}


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", required=True, help="the workflow's output folder")
    ap.add_argument("--figures", required=True, help="figures.json to write")
    ap.add_argument("--markdown", required=True, help="report.md to write")
    ap.add_argument("reports", nargs="*")
    a = ap.parse_args()
    figures, sections = {}, []
    for path in a.reports:
        rel = os.path.relpath(path, a.out).split(os.sep)
        if len(rel) != 4:
            sys.exit(f"report: {path} is not <out>/<kind>/<set>/<stage>/<file>")
        kind, name = rel[0], rel[1]
        with open(path, encoding="utf-8") as f:
            j = json.load(f)
        fmt = j.get("format")
        if fmt not in READERS:
            sys.exit(f"report: {path}: format {fmt!r} is not one the report reads")
        rows = [(what, float(v)) for what, v in READERS[fmt](j)]
        for what, v in rows:
            figures[f"{kind}/{name}/{what}"] = v
        sections.append((f"{kind}/{name}: {rel[2]} ({rel[3]}, hsm {j.get('hsm_version', '?')})", rows))
    with open(a.figures + ".tmp", "w", encoding="utf-8") as f:
        json.dump({"format": "hsm.figures", "version": 1, "figures": figures}, f, indent=1)
        f.write("\n")
    os.replace(a.figures + ".tmp", a.figures)
    lines = ["# hsm workflow report", "", f"{len(figures)} figures from {len(a.reports)} reports.", ""]
    for title, rows in sections:
        lines += [f"## {title}", "", "| figure | value |", "| --- | ---: |"]
        lines += [f"| {what} | {v:.4f} |" for what, v in rows]
        lines.append("")
    with open(a.markdown + ".tmp", "w", encoding="utf-8") as f:
        f.write("\n".join(lines))
    os.replace(a.markdown + ".tmp", a.markdown)


if __name__ == "__main__":
    main()
