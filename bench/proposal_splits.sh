#!/usr/bin/env bash
# Object proposals on the mOSD learn scenes, scored against their labels for the two halves
# that the proposal defaults were chosen and scored on (docs/results.md): A = learn0-3, 17-18,
# 25-26, 33-36 (chosen on), B = learn4-7, 19-20, 27-28, 37-40, and per scene group of each.
# Prints one line per set: objects, proposals, matched, precision, recall, F1. Extra arguments
# go to `hsm extract objects` (e.g. --config my.yaml); with OLD=/path/to/old/hsm it prints that
# binary's lines too, from the same run. Builds nothing.
#
# Usage: bench/proposal_splits.sh [path/to/hsm] [extract objects options...]
set -euo pipefail

HSM=${1:-build/hsm}
shift || true
DATA=${HSM_DATA:-$(cd "$(dirname "$0")/../.." && pwd)/shared/data}/objects/mosd/learn
if [[ ! -x "$HSM" || ! -d "$DATA" ]]; then
  echo "proposal_splits: skipped: no hsm binary at $HSM or no mOSD scenes at $DATA"
  exit 0
fi
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT

declare -A SETS=(
  [A-boxes]="0 1 2 3" [A-stacked]="17 18" [A-occluded]="25 26" [A-cylindric]="33 34 35 36"
  [B-boxes]="4 5 6 7" [B-stacked]="19 20" [B-occluded]="27 28" [B-cylindric]="37 38 39 40")

# score BIN NAME SCENES...: one line for these scenes.
score() {
  local bin=$1 name=$2
  shift 2
  local dir="$TMP/in-$name"
  rm -rf "$dir" && mkdir -p "$dir"
  for s in "$@"; do ln -s "$DATA/learn$s.pcd" "$dir/"; done
  "$bin" extract objects "$dir" --labels mosd --quiet --out "$TMP/out-$name" "${EXTRA[@]}" > /dev/null
  python3 - "$TMP/out-$name/summary.json" "$name" << 'PY'
import json, sys
s = json.load(open(sys.argv[1]))
p = s["object_score"]
print(f"{sys.argv[2]:<14} objects {p['objects']:>3}  proposals {p['proposals']:>3}  matched {p['matched']:>3}"
      f"  P {p['precision']:.3f}  R {p['recall']:.3f}  F1 {p['f1']:.3f}"
      f"  over {p['over_segmented']} under {p['under_segmented']}")
PY
}

EXTRA=("$@")
for bin in "$HSM" ${OLD:+"$OLD"}; do
  echo "== $bin"
  for half in A B; do
    all=()
    for g in boxes stacked occluded cylindric; do
      score "$bin" "$half-$g" ${SETS[$half-$g]}
      all+=(${SETS[$half-$g]})
    done
    score "$bin" "$half" "${all[@]}"
  done
done
