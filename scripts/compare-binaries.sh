#!/usr/bin/env bash
# Runs the same commands with two hsm binaries and compares every output file byte for byte, after
# replacing each binary's version string with "VERSION" and every measured time with "T"
# (timing.json files are left out; `hsm extract rgbd`'s ms-per-frame figures are masked). Both
# runs write under the same path, so paths in the outputs agree. For refactors that must not
# change behaviour.
#
# Usage: scripts/compare-binaries.sh OLD_HSM NEW_HSM [work dir] [--full | --quick]
#            [--threads OLD,NEW]
#   --full     also the 30-day Willow simulation at seeds 1-3 (about 2 minutes a binary)
#   --quick    a small set (a 3-day office, 2-day simulation, a 2-week cut of aruba, KARD's first
#              three persons): scripts/digest.sh's reproducibility check
#   --threads  the --threads of the old and the new binary's runs (default 2,2); the
#              effective-config.json line that records it is then not compared
# Reads $HSM_DATA (default ../shared/data); steps whose data is missing are skipped and named.
# Exit 0 when every output is the same, 1 when some differ (listed), 2 on usage errors.
set -euo pipefail
here="$(cd "$(dirname "$0")/.." && pwd)"
[ $# -ge 2 ] || { sed -n '2,14p' "$0"; exit 2; }
old=$(readlink -f "$1")
new=$(readlink -f "$2")
shift 2
work="" full=0 quick=0 threads=2,2
while [ $# -gt 0 ]; do
  case "$1" in
    --full) full=1 ;;
    --quick) quick=1 ;;
    --threads) threads=$2; shift ;;
    *) work=$1 ;;
  esac
  shift
done
[ -n "$work" ] || work=$(mktemp -d /tmp/hsm-compare-XXXXXX)
DATA=${HSM_DATA:-$here/../shared/data}
DATA=$(readlink -f "$DATA" || echo "$DATA")
cd "$here"

# run_all HSM OUT THREADS: every command of the comparison, outputs under OUT.
run_all() {
  local H=$1 O=$2 T=$3
  rm -rf "$O" && mkdir -p "$O"
  local q=--quiet
  if [ $quick = 1 ]; then
    run_quick "$@"
    return
  fi
  $H generate office --people 4 --days 14 --seed 1 --out "$O/office-data" $q
  $H map-replay --log "$O/office-data/observations.jsonl" --map "$O/office-data/office.yaml" \
    --config configs/office-demo.yaml --cell-size 0.5 --out "$O/office-grid" $q
  $H map-replay --log "$O/office-data/observations.jsonl" --map "$O/office-data/office.yaml" \
    --places "$O/office-data/places.yaml" --config configs/office-demo.yaml --out "$O/office-places" $q
  $H map-query "$O/office-places/maps.json" --time "day 14 10:30" > "$O/query.txt"
  $H map-query "$O/office-places/maps.json" --time "day 14 12:20" --place kitchen --steps 3 --json \
    > "$O/query.json"
  $H map-query "$O/office-grid/maps.json" --time "day 14 10:30" --png "$O/query.png" > /dev/null
  $H map-merge "$O/office-places/maps.json" "$O/office-places/maps.json" --out "$O/merged" $q
  $H eval timeline "$O/office-data/timelines/p0" --classifiers 0.2,0.8 --threads $T $q \
    --out "$O/eval-office-p0"
  $H simulate --world configs/worlds/thesis-4.3/world.yaml \
    --config configs/worlds/thesis-4.3/simulate.yaml --days 3 --seed 1 $q --out "$O/story-1"
  $H simulate --world configs/worlds/thesis-4.3/world.yaml \
    --config configs/worlds/thesis-4.3/simulate.yaml --days 3 --seed 7 --no-snapshots $q \
    --out "$O/story-7"
  $H simulate --world configs/worlds/drawn-office/world.yaml \
    --config configs/simulate-large-office.yaml --days 3 --threads $T $q --out "$O/drawn-office"
  $H plan --world configs/worlds/thesis-4.3/world.yaml --maps "$O/story-1/maps.json" \
    --time "day 2 13:05" --robot 10,6 --call manager:deliver_document:boss --out "$O/plan" $q \
    > "$O/plan.txt"
  if [ -f "$DATA/timelines/aruba/activity.min" ]; then
    $H map-replay --timeline "$DATA/timelines/aruba" --out "$O/aruba-maps" $q
    $H eval timeline "$DATA/timelines/aruba" --classifiers 0.8 --threads $T $q --out "$O/eval-aruba"
  else
    echo "compare: skipped aruba (no $DATA/timelines/aruba)" >&2
  fi
  if [ -d "$DATA/skeletons/florence" ]; then
    $H extract skeleton "$DATA/skeletons/florence" --format florence --out "$O/florence-features" $q
    $H train skeleton "$O/florence-features/features.csv" \
      --mapping datasets/florence/office-contexts.yaml --protocol all --threads $T \
      --title "Florence 3D" --out "$O/florence-model" $q
    $H classify "$O/florence-features/features.csv" --model "$O/florence-model/model.json" \
      --place sofa --mapping datasets/florence/office-contexts.yaml --back-to-back \
      --out "$O/florence-evidence" $q
  else
    echo "compare: skipped Florence (no $DATA/skeletons/florence)" >&2
  fi
  if [ -f "$DATA/groups/coffeebreak/seq1/features.txt" ]; then
    $H extract groups "$DATA/groups" --alone-label neutral --out "$O/groups" $q
    $H fit-logistic --csv "$O/groups/people.csv" --source H.mprox --source H.ord \
      --source H.maxprox --group alone=concentrating,tired,relaxed,napping,neutral \
      --out "$O/groups-logistic" $q
    $H eval groups "$DATA/groups" --threads $T --out "$O/groups-eval" $q
    printf 'mapping:\n  logistic_model: logistic.json\n' > "$O/groups-logistic/mapping.yaml"
    $H map-replay --log "$O/groups/coffeebreak/seq1/evidence.jsonl" \
      --map "$O/groups/coffeebreak/seq1/scene.yaml" --cell-size 0.5 \
      --config "$O/groups-logistic/mapping.yaml" --out "$O/groups-coffeebreak-map" $q
  else
    echo "compare: skipped the group data sets (no $DATA/groups)" >&2
  fi
  if [ -d "$DATA/skeletons/kard" ]; then
    printf 'camera:\n  height_m: 1.3\n' > "$O/camera.yaml"
    local seqs=a06_s01_e01_realworld,a06_s02_e01_realworld,a16_s01_e01_realworld
    seqs=$seqs,a16_s02_e01_realworld,a02_s01_e01_realworld,a02_s02_e01_realworld
    $H render --skeletons "$DATA/skeletons/kard" --format kard --sequence "$seqs" --views 4 \
      --stride 60 --people 2 --config "$O/camera.yaml" $q --out "$O/rgbd-render"
    $H train hog "$O/rgbd-render" --mapping datasets/kard/office-contexts.yaml --threads $T \
      --title "KARD rendered" --out "$O/rgbd-hog" $q
    $H extract rgbd "$O/rgbd-render" --model "$O/rgbd-hog/model.json" \
      --mapping datasets/kard/office-contexts.yaml --place desk --back-to-back \
      --out "$O/rgbd-extract" $q
  else
    echo "compare: skipped the RGB-D pipeline (no $DATA/skeletons/kard)" >&2
  fi
  if [ $full = 1 ] && [ -f "$DATA/maps/willow/willow-full-0.05.yaml" ]; then
    for seed in 1 2 3; do
      HSM_DATA="$DATA" $H simulate --world configs/worlds/willow/world.yaml \
        --config configs/simulate-large-office.yaml --days 30 --threads $T --seed $seed \
        --no-snapshots $q --out "$O/willow-$seed"
    done
  fi
}

# run_quick HSM OUT THREADS: the --quick set.
run_quick() {
  local H=$1 O=$2 T=$3 q=--quiet
  $H generate office --people 2 --days 3 --seed 5 --out "$O/office" $q
  $H map-replay --log "$O/office/observations.jsonl" --map "$O/office/office.yaml" \
    --config configs/office-demo.yaml --out "$O/replay" $q
  $H map-replay --log "$O/office/observations.jsonl" --map "$O/office/office.yaml" \
    --places "$O/office/places.yaml" --out "$O/places" --map-format binary $q
  $H simulate --world configs/worlds/thesis-4.3/world.yaml \
    --config configs/worlds/thesis-4.3/simulate.yaml --days 2 --threads $T --out "$O/simulate" $q
  $H plan --world configs/worlds/thesis-4.3/world.yaml --maps "$O/simulate/maps.json" \
    --time "day 2 13:05" --robot 10,6 --call manager:deliver_document:boss --out "$O/plan" $q \
    > "$O/plan.txt"
  if [ -f "$DATA/timelines/aruba/activity.min" ]; then
    local tl=$work/aruba-2-weeks
    if [ ! -d "$tl" ]; then
      mkdir -p "$tl"
      cp "$DATA"/timelines/aruba/*.names "$DATA"/timelines/aruba/confusion.matrix "$tl"/
      head -n 20160 "$DATA/timelines/aruba/activity.min" > "$tl/activity.min"
      head -n 20160 "$DATA/timelines/aruba/location.min" > "$tl/location.min"
    fi
    $H eval timeline "$tl" --classifiers 0.2,matrix --variants auto,day+week+T --threads $T $q \
      --out "$O/eval-aruba-2-weeks"
  else
    echo "compare: skipped aruba (no $DATA/timelines/aruba)" >&2
  fi
  if [ -d "$DATA/skeletons/kard" ]; then
    local kard=$work/kard-3-persons
    if [ ! -d "$kard" ]; then
      mkdir -p "$kard"
      cp "$DATA"/skeletons/kard/a*_s0[123]_e0[12]_*.txt "$kard"/
    fi
    $H extract skeleton "$kard" --format kard --out "$O/kard" $q
    $H train skeleton "$O/kard/features.csv" --mapping datasets/kard/office-contexts.yaml \
      --protocol lopo --threads $T --out "$O/kard-model" $q
  else
    echo "compare: skipped KARD (no $DATA/skeletons/kard)" >&2
  fi
}

# normalise DIR VERSION: the version string becomes "VERSION", measured times "T".
normalise() {
  python3 - "$1" "$2" "$3" <<'PY'
import os, re, sys
root, v = sys.argv[1], sys.argv[2].encode()
thread_counts_differ = sys.argv[3] == "1"
times = [(re.compile(rb'("\w*ms_per_frame": )[-0-9.e+]+'), rb"\1T"),
         (re.compile(rb"(detection )[0-9.]+( ms per frame)"), rb"\1T\2")]
for base, _, files in os.walk(root):
    for f in files:
        p = os.path.join(base, f)
        data = open(p, "rb").read()
        new = data.replace(v, b"VERSION")
        if f in ("summary.json", "summary.md") and "rgbd-extract" in base:
            for rx, rep in times:
                new = rx.sub(rep, new)
        if f == "effective-config.json" and thread_counts_differ:
            new = re.sub(rb'\n *"threads": [0-9]+,?', b"", new)
        if new != data:
            open(p, "wb").write(new)
PY
}

vold=$("$old" --version | sed 's/^hsm //')
vnew=$("$new" --version | sed 's/^hsm //')
echo "compare: old $old ($vold)"
echo "compare: new $new ($vnew)"
t0=$(date +%s.%N)
rm -rf "$work/old" "$work/new"
run_all "$old" "$work/run" "${threads%,*}" && mv "$work/run" "$work/old"
t1=$(date +%s.%N)
run_all "$new" "$work/run" "${threads#*,}" && mv "$work/run" "$work/new"
t2=$(date +%s.%N)
printf 'compare: old ran in %.1f s, new in %.1f s\n' "$(echo "$t1 - $t0" | bc)" "$(echo "$t2 - $t1" | bc)"
differ=0
[ "${threads%,*}" = "${threads#*,}" ] || differ=1
normalise "$work/old" "$vold" $differ
normalise "$work/new" "$vnew" $differ
status=0
if diff -rq -x timing.json "$work/old" "$work/new" > "$work/diff.txt"; then
  n=$(find "$work/old" -type f ! -name timing.json | wc -l)
  echo "compare: all $n output files are the same (outputs in $work)"
else
  echo "compare: outputs differ (outputs in $work):"
  cat "$work/diff.txt"
  status=1
fi
exit $status
