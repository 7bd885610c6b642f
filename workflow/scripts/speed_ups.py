#!/usr/bin/env python3
"""Runs a Google Benchmark program of hsm on two of its benchmarks and writes how many times
faster one is than the other, its baseline in the same run (docs/workflow.md): a ratio that
holds from machine to machine where a time does not.

  speed_ups.py --program build/mapping_bench --baseline BM_NaiveDenseFuse \
      --benchmark BM_Fuse/mode:0 --out speed-ups.json

speed-ups.json (format hsm.speed-ups): {"speed_ups": {"<benchmark> over <baseline>":
{"speed_up", "baseline_cpu_ms", "benchmark_cpu_ms", "repetitions"}}, "context": the machine as
the library saw it}. The speed-up is the ratio of the two median CPU times over --repetitions.
"""
import argparse
import json
import os
import re
import subprocess
import sys
import tempfile

UNIT_MS = {"ns": 1e-6, "us": 1e-3, "ms": 1.0, "s": 1e3}


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--program", required=True, help="the benchmark program")
    ap.add_argument("--baseline", required=True, help="the benchmark the speed-up is over")
    ap.add_argument("--benchmark", required=True, help="the benchmark whose speed-up is taken")
    ap.add_argument("--repetitions", type=int, default=3)
    ap.add_argument("--min-time", type=float, default=0.2, help="seconds per repetition")
    ap.add_argument("--hsm-version", default="?")
    ap.add_argument("--out", required=True)
    a = ap.parse_args()
    if not os.access(a.program, os.X_OK):
        sys.exit(f"speed_ups: no benchmark program {a.program} (build with HSM_BUILD_BENCH=ON)")
    names = [a.baseline, a.benchmark]
    pattern = "^(" + "|".join(re.escape(n) for n in names) + ")$"
    with tempfile.TemporaryDirectory() as tmp:
        raw = os.path.join(tmp, "run.json")
        r = subprocess.run([a.program, f"--benchmark_filter={pattern}",
                            f"--benchmark_repetitions={a.repetitions}",
                            f"--benchmark_min_time={a.min_time}",
                            "--benchmark_report_aggregates_only=true",
                            f"--benchmark_out={raw}", "--benchmark_out_format=json"],
                           stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
        if r.returncode != 0 or not os.path.exists(raw):
            sys.exit(f"speed_ups: {a.program} failed: {r.stderr.strip()[-500:]}")
        with open(raw, encoding="utf-8") as f:
            run = json.load(f)
    median = {}
    for b in run.get("benchmarks", []):
        if b.get("aggregate_name", "median") == "median" and b.get("run_name", b["name"]) in names:
            if b.get("error_occurred"):
                sys.exit(f"speed_ups: {b['run_name']}: {b.get('error_message', 'failed')}")
            median[b.get("run_name", b["name"])] = b["cpu_time"] * UNIT_MS[b["time_unit"]]
    for n in names:
        if n not in median:
            sys.exit(f"speed_ups: {a.program} has no benchmark {n} (see its --benchmark_list_tests)")
    doc = {"format": "hsm.speed-ups", "version": 1, "hsm_version": a.hsm_version,
           "program": os.path.basename(a.program),
           "context": {k: run.get("context", {}).get(k) for k in ("host_name", "num_cpus",
                                                                  "mhz_per_cpu", "load_avg")},
           "speed_ups": {f"{a.benchmark} over {a.baseline}": {
               "speed_up": median[a.baseline] / median[a.benchmark],
               "baseline_cpu_ms": median[a.baseline], "benchmark_cpu_ms": median[a.benchmark],
               "repetitions": a.repetitions}}}
    with open(a.out + ".tmp", "w", encoding="utf-8") as f:
        json.dump(doc, f, indent=1)
        f.write("\n")
    os.replace(a.out + ".tmp", a.out)


if __name__ == "__main__":
    main()
