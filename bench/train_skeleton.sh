#!/usr/bin/env bash
# `hsm train skeleton` on KARD against libsvm's own `svm-train` (Debian libsvm-tools) on the
# same standardised data with the same parameters, one core, printed as a ratio. Target: hsm
# takes at most 1.1x svm-train's time. Two pairs, from the same run:
#   plain:      hsm --no-calibration            vs  svm-train          (one C-SVC)
#   calibrated: hsm (5 person-grouped calibration folds + the model)
#                                                vs  svm-train -b 1     (libsvm's 5-fold
#                                                    internal cross-validation + the model)
# hsm's time includes reading the feature table, scaling, writing model.json and the report,
# and exporting the libsvm file that svm-train then reads (the export happens after training).
# Each command runs RUNS times, alternating; the median wall time counts. Builds nothing.
#
# Usage: bench/train_skeleton.sh [path/to/hsm]        (default build/hsm)
#        HSM_DATA=/path/to/data  STRIDE=2  C=1  GAMMA=0.125  RUNS=3  bench/train_skeleton.sh
# (svm-train parses -c and -g as single-precision floats: float-exact values such as 0.125 give
# the bit-identical model on both sides.)
set -euo pipefail

HSM=${1:-build/hsm}
DATA=${HSM_DATA:-../shared/data}
KARD="$DATA/skeletons/kard"
SRC=$(cd "$(dirname "$0")/.." && pwd)
MAPPING="$SRC/datasets/kard/office-contexts.yaml"
STRIDE=${STRIDE:-2}
C=${C:-1}
GAMMA=${GAMMA:-0.125}
RUNS=${RUNS:-3}
TARGET=1.1

if [[ ! -d "$KARD" ]]; then
  echo "train_skeleton: skipped: no KARD skeletons at $KARD (set HSM_DATA)"
  exit 0
fi
if [[ ! -x "$HSM" ]]; then
  echo "train_skeleton: skipped: no hsm binary at $HSM (build it, or pass its path)"
  exit 0
fi
if ! command -v svm-train > /dev/null; then
  echo "train_skeleton: skipped: svm-train not found (apt install libsvm-tools)"
  exit 0
fi

TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT
TIMEFORMAT=%R

"$HSM" extract skeleton "$KARD" --format kard --out "$TMP/features" --quiet
FEATURES="$TMP/features/features.csv"

# wall CMD...: one run's wall time in seconds.
wall() {
  local t
  t=$({ time "$@" > /dev/null 2> "$TMP/err"; } 2>&1) || {
    echo "train_skeleton: failed: $*" >&2
    cat "$TMP/err" >&2
    exit 1
  }
  echo "$t"
}
median() { printf '%s\n' "$@" | sort -g | awk '{v[NR] = $1} END {print v[int((NR + 1) / 2)]}'; }

hsm_train() {  # hsm_train OUT [extra flags]: the joint model only, fixed (C, gamma), no protocol
  local out=$1
  shift
  "$HSM" train skeleton "$FEATURES" --mapping "$MAPPING" --protocol none --models joint \
    --c "$C" --gamma "$GAMMA" --frame-stride "$STRIDE" --threads 1 --quiet \
    --export-libsvm "$TMP/kard.libsvm" --out "$TMP/$out" "$@"
}
svm_train() { svm-train -q -s 0 -t 2 -c "$C" -g "$GAMMA" -e 0.001 -m 200 -h 1 "$@"; }

hsm_train warmup --no-calibration > /dev/null
frames=$(wc -l < "$TMP/kard.libsvm")
plain_hsm=() plain_svm=() cal_hsm=() cal_svm=()
for ((i = 1; i <= RUNS; i++)); do
  plain_hsm+=("$(wall hsm_train plain --no-calibration)")
  plain_svm+=("$(wall svm_train "$TMP/kard.libsvm" "$TMP/plain.model")")
  cal_hsm+=("$(wall hsm_train calibrated)")
  cal_svm+=("$(wall svm_train -b 1 "$TMP/kard.libsvm" "$TMP/prob.model")")
done
ph=$(median "${plain_hsm[@]}")
ps=$(median "${plain_svm[@]}")
ch=$(median "${cal_hsm[@]}")
cs=$(median "${cal_svm[@]}")
# Same model: hsm's support-vector count equals svm-train's.
hsm_sv=$(python3 -c "import json,sys; m=json.load(open('$TMP/plain/model.json')); print(len(m['joint']['svm']['svm']['support_vectors']))")
svm_sv=$(awk '$1 == "total_sv" {print $2}' "$TMP/plain.model")

echo "train_skeleton: KARD, $frames training frames (stride $STRIDE), 9 features, C=$C gamma=$GAMMA, median of $RUNS"
printf '  plain       hsm %6.2f s   svm-train      %6.2f s   ratio %.3f (target <= %s)   SVs %s / %s\n' \
  "$ph" "$ps" "$(awk -v a="$ph" -v b="$ps" 'BEGIN {print a / b}')" "$TARGET" "$hsm_sv" "$svm_sv"
printf '  calibrated  hsm %6.2f s   svm-train -b 1 %6.2f s   ratio %.3f (target <= %s)\n' \
  "$ch" "$cs" "$(awk -v a="$ch" -v b="$cs" 'BEGIN {print a / b}')" "$TARGET"
