#!/usr/bin/env bash
# Map files, JSON against binary: the demo's grid maps (a drawn office, 4 people over 4 weeks,
# the robot's patrol replayed onto a 0.5 m grid, configs/office-demo.yaml) written as maps.json
# and maps.hsmb by `hsm map-replay --map-format`, then read back by `hsm map-query` (reading the
# file is nearly all its work). Prints both sizes and the median wall time of each query, and
# the ratios, from the same run; checks that both files answer alike. Builds nothing.
#
# Usage: bench/map_format.sh [path/to/hsm]      RUNS=5 DAYS=28 bench/map_format.sh
set -euo pipefail

HSM=${1:-build/hsm}
RUNS=${RUNS:-5}
DAYS=${DAYS:-28}
if [[ ! -x "$HSM" ]]; then
  echo "map_format: skipped: no hsm binary at $HSM (build it, or pass its path)"
  exit 0
fi
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT
TIMEFORMAT=%R
cd "$(dirname "$0")/.."

"$HSM" generate office --people 4 --days "$DAYS" --seed 1 --out "$TMP/data" --quiet
for fmt in json binary; do
  "$HSM" map-replay --log "$TMP/data/observations.jsonl" --map "$TMP/data/office.yaml" \
    --config configs/office-demo.yaml --cell-size 0.5 --map-format "$fmt" --out "$TMP/$fmt" --quiet
done
json="$TMP/json/maps.json" bin="$TMP/binary/maps.hsmb"

# median_time FILE: the median wall time of RUNS queries of FILE.
median_time() {
  local times=()
  for _ in $(seq "$RUNS"); do
    times+=($( { time "$HSM" map-query "$1" --time "day $DAYS 10:30" --json > "$TMP/q.json"; } 2>&1))
  done
  printf '%s\n' "${times[@]}" | sort -n | sed -n "$(( (RUNS + 1) / 2 ))p"
}
tj=$(median_time "$json")
"$HSM" map-query "$json" --time "day $DAYS 10:30" --json | python3 -c 'import json,sys; print(json.dumps(json.load(sys.stdin)["results"]))' > "$TMP/a"
tb=$(median_time "$bin")
"$HSM" map-query "$bin" --time "day $DAYS 10:30" --json | python3 -c 'import json,sys; print(json.dumps(json.load(sys.stdin)["results"]))' > "$TMP/b"
cmp -s "$TMP/a" "$TMP/b" && same=yes || same=NO
sj=$(stat -c %s "$json") sb=$(stat -c %s "$bin")
python3 - "$sj" "$sb" "$tj" "$tb" "$same" << 'PY'
import sys
sj, sb, tj, tb, same = int(sys.argv[1]), int(sys.argv[2]), float(sys.argv[3]), float(sys.argv[4]), sys.argv[5]
print(f"maps.json  {sj / 1e6:8.2f} MB   map-query {tj:6.3f} s (the baseline)")
print(f"maps.hsmb  {sb / 1e6:8.2f} MB   map-query {tb:6.3f} s")
print(f"binary: {sj / sb:.0f}x smaller, read {tj / max(tb, 1e-3):.1f}x faster; same answers: {same}")
PY
