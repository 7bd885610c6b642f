#!/usr/bin/env python3
"""Gathers the headline figures of a workflow run (docs/workflow.md) into figures.json and a
Markdown report.

Each input is an hsm report (timeline-report.json, replay.json, a skeleton report.json,
fit-report.json, groups-eval.json, a simulation summary.json) at
<out>/<kind>/<set>/<stage>/<file>; its "format" key says how to read it. A figure is named
"<kind>/<set>/<what>" and is a number; figures.json maps each name to its value, in the
order of the inputs. With --baselines, each baseline figure is compared with the run (a figure
worse than its value by more than its tolerance has regressed; one not in the run is missing);
--history appends the run's figures to a JSON Lines file; --write-baselines writes the run's
figures as a baselines file.
"""
import argparse
import datetime
import json
import os
import sys

import yaml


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


def default_baseline(name, value):
    """A figure's baseline entry: lower is better for losses, else higher; the tolerance 0.005
    for a figure in [0, 1] (accuracies, F1, ratios), 1 % of its size for others."""
    better = "lower" if "log-loss" in name else "higher"
    tol = 0.005 if 0 <= value <= 1 else round(0.01 * abs(value), 6)
    return {"value": round(value, 6), "tolerance": tol, "better": better}


def compare(figures, baselines):
    """Each baseline figure against the run: (regressed, improved, missing) lists of
    (name, run value, baseline entry)."""
    regressed, improved, missing = [], [], []
    for name, b in baselines.items():
        if not isinstance(b, dict) or "value" not in b:
            sys.exit(f"report: baseline '{name}' needs a value (and tolerance, better)")
        tol, better = float(b.get("tolerance", 0)), b.get("better", "higher")
        if better not in ("higher", "lower"):
            sys.exit(f"report: baseline '{name}': better must be higher or lower, not {better!r}")
        if name not in figures:
            missing.append((name, None, b))
            continue
        gain = figures[name] - float(b["value"])
        if better == "lower":
            gain = -gain
        if gain < -tol:
            regressed.append((name, figures[name], b))
        elif gain > tol:
            improved.append((name, figures[name], b))
    return regressed, improved, missing


def write_baselines(path, figures, versions):
    out = {"figures": {n: default_baseline(n, v) for n, v in figures.items()}}
    head = (f"# hsm workflow baselines: the figures of a run of hsm {', '.join(versions)} on "
            f"{datetime.date.today().isoformat()} (workflow/scripts/report.py --write-baselines),\n"
            "# each with the tolerance a change may move it by before it counts as regressed.\n")
    write_atomic(path, head + yaml.safe_dump(out, sort_keys=False, allow_unicode=True))


def write_atomic(path, text):
    with open(path + ".tmp", "w", encoding="utf-8") as f:
        f.write(text)
    os.replace(path + ".tmp", path)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", help="the workflow's output folder")
    ap.add_argument("--figures", help="figures.json to write")
    ap.add_argument("--markdown", help="report.md to write")
    ap.add_argument("--bless", metavar="FIGURES_JSON",
                    help="with --write-baselines: the baselines of an earlier run's figures.json")
    ap.add_argument("--baselines", help="baselines YAML: figures: {name: {value, tolerance, better}}")
    ap.add_argument("--write-baselines", help="write this run's figures as a baselines YAML")
    ap.add_argument("--history", help="JSON Lines file to append this run's figures to")
    ap.add_argument("reports", nargs="*")
    a = ap.parse_args()
    if a.bless:
        if not a.write_baselines:
            ap.error("--bless needs --write-baselines")
        with open(a.bless, encoding="utf-8") as f:
            blessed = json.load(f)
        write_baselines(a.write_baselines, blessed["figures"], blessed.get("hsm_versions", []))
        return
    if not (a.out and a.figures and a.markdown):
        ap.error("--out, --figures and --markdown are needed (or --bless)")
    figures, sections, versions_seen = {}, [], set()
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
        versions_seen.add(str(j.get("hsm_version", "?")))
        rows = [(what, float(v)) for what, v in READERS[fmt](j)]
        for what, v in rows:
            figures[f"{kind}/{name}/{what}"] = v
        sections.append((f"{kind}/{name}: {rel[2]} ({rel[3]}, hsm {j.get('hsm_version', '?')})", rows))
    versions = sorted({v for v in versions_seen})
    doc = {"format": "hsm.figures", "version": 1, "hsm_versions": versions, "figures": figures}
    baselines = {}
    if a.baselines:
        with open(a.baselines, encoding="utf-8") as f:
            baselines = (yaml.safe_load(f) or {}).get("figures") or {}
        regressed, improved, missing = compare(figures, baselines)
        doc["baselines"] = {
            "file": a.baselines,
            "compared": len(baselines) - len(missing),
            "regressed": [n for n, _, _ in regressed],
            "improved": [n for n, _, _ in improved],
            "missing": [n for n, _, _ in missing],
        }
    write_atomic(a.figures, json.dumps(doc, indent=1) + "\n")
    if a.history:
        entry = {"date": datetime.datetime.now(datetime.timezone.utc).isoformat(timespec="seconds"),
                 "hsm_versions": versions, "figures": figures}
        with open(a.history, "a", encoding="utf-8") as f:
            f.write(json.dumps(entry) + "\n")
    if a.write_baselines:
        write_baselines(a.write_baselines, figures, versions)
    lines = ["# hsm workflow report", "", f"{len(figures)} figures from {len(a.reports)} reports "
             f"(hsm {', '.join(versions)}).", ""]
    if a.baselines:
        b = doc["baselines"]
        lines += [f"Against `{a.baselines}`: {b['compared']} figures compared, "
                  f"**{len(b['regressed'])} regressed**, {len(b['improved'])} improved, "
                  f"{len(b['missing'])} missing from this run.", ""]
        if regressed or improved or missing:
            lines += ["| figure | this run | baseline | tolerance | |", "| --- | ---: | ---: | ---: | --- |"]
            for tag, group in (("regressed", regressed), ("missing", missing), ("improved", improved)):
                for n, v, e in group:
                    shown = "-" if v is None else f"{v:.4f}"
                    lines.append(f"| {n} | {shown} | {float(e['value']):.4f} | {e.get('tolerance', 0)} | {tag} |")
            lines.append("")
    for title, rows in sections:
        kind_name = title.split(":")[0]
        lines += [f"## {title}", "", "| figure | value | baseline |", "| --- | ---: | ---: |"]
        for what, v in rows:
            e = baselines.get(f"{kind_name}/{what}")
            lines.append(f"| {what} | {v:.4f} | {'' if e is None else format(float(e['value']), '.4f')} |")
        lines.append("")
    write_atomic(a.markdown, "\n".join(lines))


if __name__ == "__main__":
    main()
