#!/usr/bin/env bash
# Wall time of one ECAI-2016 timeline variant on the aruba data (161,280 minutes, 112 days, one
# core), printed beside the number of scored minutes and, from the same run, three baselines:
# hsm's single model (dirichlet day+week+T-prior), the thesis' own model (variant day+week+T,
# Bayes maps, eq. 2.18 product) and the process start alone (`hsm --version`). Target: under
# 0.3 s; the ECAI-2016 benchmark's FreMEn-2 takes about 3 s here for the same replay (quoted, not run: its code is not part of hsm). Builds nothing.
#
# Usage: bench/eval_timeline.sh [path/to/hsm]     (default build/hsm)
#        HSM_DATA=/path/to/data bench/eval_timeline.sh   (default ../shared/data)
set -euo pipefail

HSM=${1:-build/hsm}
DATA=${HSM_DATA:-../shared/data}
TIMELINE="$DATA/timelines/aruba"
RUNS=5
TARGET_S=0.3

if [[ ! -f "$TIMELINE/activity.min" ]]; then
  echo "eval_timeline: skipped: no aruba timeline at $TIMELINE (set HSM_DATA)"
  exit 0
fi
if [[ ! -x "$HSM" ]]; then
  echo "eval_timeline: skipped: no hsm binary at $HSM (build it, or pass its path)"
  exit 0
fi

TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT
TIMEFORMAT=%R

# median_wall LABEL CMD...: runs CMD $RUNS times, prints the median wall time in seconds.
median_wall() {
  local times=() t i
  for ((i = 1; i <= RUNS; i++)); do
    t=$({ time "$@" > /dev/null 2> "$TMP/err"; } 2>&1) || {
      echo "eval_timeline: failed: $*" >&2
      cat "$TMP/err" >&2
      exit 1
    }
    times+=("$t")
  done
  printf '%s\n' "${times[@]}" | sort -g | sed -n "$(((RUNS + 1) / 2))p"
}

run_variant() {
  median_wall "$HSM" eval timeline "$TIMELINE" --classifiers 0.8 --variants "$1" --threads 1 \
    --quiet --out "$TMP/$2"
}

hsm_variant='auto'
single_variant='dirichlet day+week+T-prior'
thesis_variant='day+week+T'
t_hsm=$(run_variant "$hsm_variant" hsm)
t_single=$(run_variant "$single_variant" single)
t_thesis=$(run_variant "$thesis_variant" thesis)
t_start=$(median_wall "$HSM" --version)
scored=$(python3 -c 'import json,sys; print(json.load(open(sys.argv[1]))["results"][0]["scored"])' \
  "$TMP/hsm/timeline-report.json")
replay() {
  python3 -c 'import json,sys; print("%.3f" % json.load(open(sys.argv[1]))["runs"][0]["seconds"])' \
    "$TMP/$1/timing.json"
}

echo "hsm eval timeline on aruba (112 days), classifier 0.8, one thread, median of $RUNS runs"
echo "  scored minutes:                     $scored"
echo "  '$hsm_variant' (hsm default, model choice of 6):  ${t_hsm} s wall, $(replay hsm) s of it the replay"
echo "  baseline '$single_variant' (one model):  ${t_single} s wall, $(replay single) s of it the replay"
echo "  baseline '$thesis_variant' (thesis):        ${t_thesis} s wall, $(replay thesis) s of it the replay"
echo "  baseline process start (hsm --version):     ${t_start} s"
python3 -c "import sys; t=float(sys.argv[1]); print('  target %.1f s: %s' % (float(sys.argv[2]), 'met' if t <= float(sys.argv[2]) else 'NOT met'))" "$t_hsm" "$TARGET_S"
echo "  reference: the ECAI-2016 benchmark's FreMEn-2 takes about 3 s for the same replay"
