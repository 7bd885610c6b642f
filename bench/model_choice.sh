#!/usr/bin/env bash
# The mapping's online model choice ("auto") against every fixed variant of `hsm eval timeline`,
# on aruba and on generated offices that no mapping default was chosen on (2, 4 and 8 people,
# three seeds each in 21-29, 56 days; every person's timeline), in both classifier modes and for the weak
# (0.2), strong (0.8) and data set ("matrix") classifiers. Prints, per timeline set, mode and
# classifier: auto's pooled accuracy, the best fixed variant's (and which), and the gap; then the
# worst gap and the accuracies pooled over the generated timelines. Extra arguments go to
# `hsm eval timeline` (e.g. --config my.yaml). Builds nothing.
#
# Usage: bench/model_choice.sh [path/to/hsm] [eval timeline options...]
#        OFFICES="4:3" ARUBA=0 bench/model_choice.sh   (other offices, as people:seed; no aruba)
set -euo pipefail

HSM=${1:-build/hsm}
shift || true
EXTRA=("$@")
DATA=${HSM_DATA:-$(cd "$(dirname "$0")/../.." && pwd)/shared/data}
if [[ ! -x "$HSM" ]]; then
  echo "model_choice: skipped: no hsm binary at $HSM"
  exit 0
fi
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT

declare -a TIMELINES=()
if [[ ${ARUBA:-1} == 1 && -f "$DATA/timelines/aruba/activity.min" ]]; then
  TIMELINES+=("aruba:$DATA/timelines/aruba")
fi
for office in ${OFFICES:-2:21 2:22 2:23 4:24 4:25 4:26 8:27 8:28 8:29}; do
  people=${office%%:*}
  seed=${office#*:}
  out="$TMP/gen-$people-$seed"
  "$HSM" generate office --people "$people" --days 56 --seed "$seed" --quiet --out "$out"
  for p in "$out"/timelines/*/; do TIMELINES+=("gen-$people-$seed/$(basename "$p"):$p"); done
done

for mode in row sampled; do
  for entry in "${TIMELINES[@]}"; do
    name=${entry%%:*}
    dir=${entry#*:}
    "$HSM" eval timeline "$dir" --classifiers 0.2,0.8,matrix --classifier-mode "$mode" \
      --threads 2 --quiet --out "$TMP/eval/$mode/$name" "${EXTRA[@]}"
  done
done

python3 - "$TMP/eval" << 'PY'
import glob, json, os, sys
from collections import defaultdict

root = sys.argv[1]
rows = []  # (mode, set, timeline, classifier, {variant: (correct, scored)})
for path in sorted(glob.glob(os.path.join(root, "*", "**", "timeline-report.json"), recursive=True)):
    rel = os.path.relpath(os.path.dirname(path), root)
    mode, name = rel.split(os.sep, 1)
    by = defaultdict(dict)
    for r in json.load(open(path))["results"]:
        by[r["classifier"]][r["variant"]] = (r["correct"], r["scored"])
    for clf, v in by.items():
        rows.append((mode, name.split(os.sep)[0], name, clf, v))

worst = (1.0, None)
worst_by = {}
pooled = defaultdict(lambda: defaultdict(lambda: [0, 0]))
print(f"{'mode':<8}{'timeline':<18}{'classifier':<11}{'auto':>7}{'best fixed':>12}  {'(variant)':<28}{'gap':>7}")
for mode, group, name, clf, v in rows:
    acc = {k: c / s for k, (c, s) in v.items() if s}
    fixed = {k: a for k, a in acc.items() if k != "auto"}
    best = max(fixed, key=fixed.get)
    gap = acc["auto"] - fixed[best]
    if gap < worst[0]:
        worst = (gap, f"{mode} {name} {clf}")
    if gap < worst_by.get((mode, clf), (1.0,))[0]:
        worst_by[(mode, clf)] = (gap, name)
    print(f"{mode:<8}{name:<18}{clf:<11}{acc['auto']:>7.3f}{fixed[best]:>12.3f}  ({best:<26}){gap:>+7.3f}")
    if group != "aruba":
        for k, (c, s) in v.items():
            pooled[(mode, clf)][k][0] += c
            pooled[(mode, clf)][k][1] += s
print(f"\nworst gap of auto to the best fixed variant: {worst[0]:+.3f} ({worst[1]})")
for (mode, clf), (gap, name) in sorted(worst_by.items()):
    print(f"  {mode:<8}{clf:<8} worst gap {gap:+.3f} ({name})")
print("\npooled over the generated timelines:")
for (mode, clf), v in sorted(pooled.items()):
    acc = {k: c / s for k, (c, s) in v.items() if s}
    fixed = {k: a for k, a in acc.items() if k != "auto"}
    best = max(fixed, key=fixed.get)
    print(f"  {mode:<8}{clf:<8} auto {acc['auto']:.3f}   best fixed {fixed[best]:.3f} ({best})"
          f"   dirichlet day+week+T-prior {acc['dirichlet day+week+T-prior']:.3f}")
PY
