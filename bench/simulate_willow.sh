#!/usr/bin/env bash
# Times `hsm simulate` on the Willow Garage world over 30 days with 2 threads (target < 60 s) and
# prints the hsm / passive / no-history reward ratios to the oracle.
# Usage: bench/simulate_willow.sh [path/to/hsm] [out dir] [seed (default 1)]
set -euo pipefail
here="$(cd "$(dirname "$0")/.." && pwd)"
hsm="${1:-$here/build/hsm}"
out="${2:-$(mktemp -d /tmp/hsm-sim-willow-XXXXXX)}"
seed="${3:-1}"
start=$(date +%s.%N)
"$hsm" simulate --world "$here/configs/worlds/willow/world.yaml" --days 30 --threads 2 --seed "$seed" \
  --config "$here/configs/simulate-large-office.yaml" \
  --no-snapshots --quiet --out "$out"
end=$(date +%s.%N)
python3 - "$out/summary.json" "$start" "$end" <<'PY'
import json, sys
s = json.load(open(sys.argv[1]))
print("hsm simulate willow, 30 days, seed %d, 2 threads: %.1f s (target < 60 s)" %
      (s["options"]["seed"], float(sys.argv[3]) - float(sys.argv[2])))
for name, p in s["policies"].items():
    r = p.get("ratio_to_oracle")
    print("  %-10s reward %8.1f  ratio to oracle %s  disturbances %d" %
          (name, p["total_reward"], "-" if r is None else "%.3f" % r, p["disturbances"]))
PY
