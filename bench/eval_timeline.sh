#!/usr/bin/env bash
# Wall time of one ECAI-2016 timeline variant on the Aruba data (161,280 minutes, 112 days):
#   hsm eval timeline $HSM_DATA/timelines/aruba --classifiers 0.8 \
#       --variants 'dirichlet day+week+T' --threads 1 --quiet --out <tmp>
# run 5 times; prints the median wall time, the number of scored minutes, the target (0.3 s) and
# the reference (FreMEn-2 of the ECAI-2016 benchmark: about 3 s), and the per-variant seconds
# that the report itself measured (timing.json; the report itself in older builds). Builds
# nothing.
#
# Usage: bench/eval_timeline.sh [path/to/hsm]     (default build/hsm)
#        HSM_DATA=/path/to/data bench/eval_timeline.sh   (default ../shared/data)
set -euo pipefail

HSM=${1:-build/hsm}
DATA=${HSM_DATA:-../shared/data}
TIMELINE="$DATA/timelines/aruba"
VARIANT='dirichlet day+week+T'
RUNS=5
TARGET_S=0.3

if [[ ! -f "$TIMELINE/activity.min" ]]; then
  echo "eval_timeline: skipped: no Aruba timeline at $TIMELINE (set HSM_DATA)"
  exit 0
fi
if [[ ! -x "$HSM" ]]; then
  echo "eval_timeline: skipped: no hsm binary at $HSM (build it, or pass its path)"
  exit 0
fi
if ! command -v python3 > /dev/null; then
  echo "eval_timeline: skipped: python3 is needed to read the JSON report"
  exit 0
fi

TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT

TIMEFORMAT=%R
times=()
for ((i = 1; i <= RUNS; i++)); do
  out="$TMP/run$i"
  # `time` writes to the group's stderr; hsm's own stderr goes to a log.
  t=$({ time "$HSM" eval timeline "$TIMELINE" --classifiers 0.8 --variants "$VARIANT" \
    --threads 1 --quiet --out "$out" 2> "$TMP/hsm$i.log"; } 2>&1) || {
    echo "eval_timeline: hsm failed (run $i):" >&2
    cat "$TMP/hsm$i.log" >&2
    exit 1
  }
  times+=("$t")
done

python3 - "$TMP" "$RUNS" "$TARGET_S" "$VARIANT" "${times[@]}" << 'EOF'
import json, os, statistics, sys

tmp, runs, target, variant = sys.argv[1], int(sys.argv[2]), float(sys.argv[3]), sys.argv[4]
walls = [float(t) for t in sys.argv[5:]]
median = statistics.median(walls)


def timings(run):
    """(variant, classifier, scored, seconds) of one run: timing.json, else the report."""
    d = f"{tmp}/run{run}"
    if os.path.exists(f"{d}/timing.json"):
        rows = json.load(open(f"{d}/timing.json"))["runs"]
    else:
        rows = json.load(open(f"{d}/timeline-report.json"))["results"]
    return [(r["variant"], r["classifier"], r.get("scored"), r.get("seconds")) for r in rows]


report = json.load(open(f"{tmp}/run1/timeline-report.json"))
accuracy = {(r["variant"], r["classifier"]): r.get("pooled_accuracy") for r in report["results"]}
scored = next((r["scored"] for r in report["results"] if "scored" in r), None)
if scored is None:
    scored = next((s for _, _, s, _ in timings(1) if s is not None), 0)
print(f"hsm eval timeline, Aruba ({report.get('days', '?')} days), classifier 0.8, "
      f"variant '{variant}', 1 thread")
print(f"  wall time, median of {runs}: {median:.3f} s  (runs: "
      + ", ".join(f"{w:.3f}" for w in walls) + ")")
print(f"  scored minutes: {scored}  ({median / scored * 1e6:.2f} us per scored minute)"
      if scored else "  scored minutes: 0")
print(f"  target: {target:.1f} s  ({'met' if median <= target else 'NOT met'}); "
      "reference: FreMEn-2 about 3 s")
per = {}
for i in range(1, runs + 1):
    for v, c, _, secs in timings(i):
        if secs is not None:
            per.setdefault((v, c), []).append(secs)
print("  per-variant seconds from the report (replay only, median of runs):")
for (v, c), secs in per.items():
    acc = accuracy.get((v, c))
    print(f"    {v} (C={c}): {statistics.median(secs):.3f} s"
          + (f", pooled accuracy {acc:.4f}" if acc is not None else ""))
EOF
exit 0
