#!/usr/bin/env bash
# The nightly evaluation, for cron: runs the workflow (workflow/Snakefile) on a manifest,
# compares every figure with the baselines, appends it to the history, writes the dashboard
# (<out>/report/index.html and report.md) and prints a short summary. Quiet otherwise:
# Snakemake's log goes to <out>/nightly.log.
#
# Usage: scripts/nightly.sh [MANIFEST] [snakemake options...]
#   MANIFEST   default workflow/manifest.yaml (whose baselines are bench/baselines.yaml); the
#              manifest's `baselines:` names its baselines file; the history is
#              <out>/history.jsonl
# Exit codes: 0 every figure holds, 3 a figure regressed or is missing (named), 1 a stage
# failed (the log's end is printed), 2 bad usage or manifest.
set -uo pipefail
cd "$(dirname "$0")/.."
manifest=${1:-workflow/manifest.yaml}
shift || true
[ -f "$manifest" ] || { echo "nightly: no manifest $manifest" >&2; exit 2; }
command -v snakemake > /dev/null || { echo "nightly: needs snakemake (scripts/setup.sh)" >&2; exit 2; }
out=$(python3 -c 'import sys, yaml; print((yaml.safe_load(open(sys.argv[1])) or {}).get("out") or "out/workflow")' "$manifest") || exit 2
baselines=$(python3 -c 'import sys, yaml; print((yaml.safe_load(open(sys.argv[1])) or {}).get("baselines") or "")' "$manifest") || exit 2
# The shipped manifest's figures have their baselines in the repository; another manifest
# names its own (write them from a run with `hsm eval compare RUN RUN --bless FILE`).
if [ -z "$baselines" ] && [ "$(realpath "$manifest")" = "$(realpath workflow/manifest.yaml)" ]; then
  baselines=bench/baselines.yaml
fi
mkdir -p "$out"
log=$out/nightly.log
# One nightly run per output folder; holding it, a lock that a killed run left in Snakemake's
# working folder is stale and is cleared.
exec 9> "$out/.nightly.lock"
flock -n 9 || { echo "nightly: another nightly run is writing $out" >&2; exit 1; }
snakemake --snakefile workflow/Snakefile --configfile "$manifest" --unlock -q > /dev/null 2>&1 || true
start=$(date +%s)
if ! snakemake --snakefile workflow/Snakefile --configfile "$manifest" --cores "$(nproc)" -q \
    --config baselines="$baselines" history="$(realpath "$out")/history.jsonl" --forcerun report "$@" \
    > "$log" 2>&1; then
  if grep -q "manifest:" "$log"; then grep -m1 "manifest:" "$log" >&2; exit 2; fi
  echo "nightly: a stage failed ($log):" >&2
  grep -v "^Select jobs" "$log" | tail -20 >&2
  exit 1
fi
python3 - "$out/report/figures.json" "$(( $(date +%s) - start ))" "$out/report/index.html" <<'PY'
import json, sys
doc = json.load(open(sys.argv[1]))
b = doc.get("baselines", {})
bad = b.get("regressed", []) + b.get("missing", [])
against = (f"against {b['file']}: {b['compared']} compared, {len(b['regressed'])} regressed, "
           f"{len(b['improved'])} improved, {len(b['missing'])} missing" if b else "no baselines")
print(f"nightly: {len(doc['figures'])} figures, hsm {', '.join(doc['hsm_versions'])}, "
      f"{sys.argv[2]} s; {against}; dashboard {sys.argv[3]}")
for name in b.get("regressed", []):
    print(f"  regressed: {name} = {doc['figures'][name]:.4f}")
for name in b.get("missing", []):
    print(f"  missing: {name}")
sys.exit(3 if bad else 0)
PY
