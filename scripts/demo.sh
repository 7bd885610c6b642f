#!/usr/bin/env bash
# The main job on the bundled default data: set-up, Release build, then
#  1. hsm generate office: a drawn office, 4 people's seeded routines over 4 weeks, a robot patrol
#  2. hsm map-replay on the patrol log: grid map (picture) and people-staying-location map
#  3. hsm map-query: what the maps expect at a few times
#  4. hsm eval timeline: the ECAI-2016 protocol on one generated person's timeline
#  5. when $HSM_DATA (default ../shared/data) has it, the same on the real aruba timeline
#  6. when $HSM_DATA has it, the skeleton context classifier on the real Florence 3D skeletons:
#     extract, train with leave-one-person-out and leave-frames-out, classify, replay the evidence
#  7. when $HSM_DATA has them, human-human evidence on the real F-formation group data sets:
#     extract groups (mean proximity, orderliness, detected groups), fit-logistic of the evidence
#     against social / not social, the detector's cross-validated evaluation, and a context map
#     of a coffee break replayed with the fitted model
#  8. a simulated week of the office service robot (hsm simulate): the real Willow Garage floor
#     with 24 people when $HSM_DATA has its map, else the bundled drawn office; the hsm policy
#     beside the passive, no-history and oracle baselines, with daily PNG snapshots
#  9. when $HSM_DATA has KARD, the RGB-D pipeline on sequences rendered from its real skeleton
#     motion: hsm render (two people, furniture), hsm train hog (HOG beside the skeleton
#     classifier), hsm extract rgbd (detections scored against the masks, HOG evidence)
# 10. when $HSM_DATA has the object data, the object channel on real Kinect clouds: hsm train
#     objects (Table 4-1 on mOSD's boxes vs cylindric objects, scenes held out), then hsm extract
#     objects (planes, floor / walls / table, proposals classified by that model) on the mOSD
#     tabletops and the PCL office room
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
bash scripts/build.sh build Release
HSM=build/hsm
OUT=${HSM_DEMO_OUT:-out/demo}
DATA=${HSM_DATA:-../shared/data}
threads=$(nproc)
rm -rf "$OUT.tmp" && mkdir -p "$OUT.tmp"

echo "== 1. generating the default office data"
$HSM generate office --people 4 --days 28 --seed 1 --out "$OUT.tmp/office-data"

echo "== 2. map-replay of the robot's patrol log"
$HSM map-replay --log "$OUT.tmp/office-data/observations.jsonl" --map "$OUT.tmp/office-data/office.yaml" \
  --config configs/office-demo.yaml --cell-size 0.5 --out "$OUT.tmp/office-grid"
$HSM map-replay --log "$OUT.tmp/office-data/observations.jsonl" --map "$OUT.tmp/office-data/office.yaml" \
  --places "$OUT.tmp/office-data/places.yaml" --config configs/office-demo.yaml --out "$OUT.tmp/office-places"

echo "== 3. map-query: a Monday morning and lunch time in the fifth week (predicted)"
$HSM map-query "$OUT.tmp/office-places/maps.json" --time "day 28 10:30"
$HSM map-query "$OUT.tmp/office-places/maps.json" --time "day 28 12:20" --place kitchen --steps 3
$HSM map-query "$OUT.tmp/office-grid/maps.json" --time "day 28 10:30" --png "$OUT.tmp/office-grid/monday-10-30.png" >/dev/null
$HSM map-query "$OUT.tmp/office-grid/maps.json" --time "day 28 12:20" --png "$OUT.tmp/office-grid/monday-12-20.png" >/dev/null

echo "== 4. ECAI-2016 protocol on person p0's generated timeline"
$HSM eval timeline "$OUT.tmp/office-data/timelines/p0" --classifiers 0.2,0.8 --threads "$threads" \
  --quiet --out "$OUT.tmp/eval-office-p0"
sed -n '/^| variant/,/^$/p' "$OUT.tmp/eval-office-p0/timeline-report.md"

if [ -f "$DATA/timelines/aruba/activity.min" ]; then
  echo "== 5. the real aruba timeline ($DATA/timelines/aruba)"
  $HSM map-replay --timeline "$DATA/timelines/aruba" --out "$OUT.tmp/aruba-maps"
  $HSM map-query "$OUT.tmp/aruba-maps/maps.json" --time "day 112 07:00"
  $HSM eval timeline "$DATA/timelines/aruba" --threads "$threads" --quiet --out "$OUT.tmp/eval-aruba"
  sed -n '/^| variant/,/^$/p' "$OUT.tmp/eval-aruba/timeline-report.md"
else
  echo "== 5. skipped: no aruba timeline under $DATA (set HSM_DATA to run it)"
fi

if [ -d "$DATA/skeletons/florence" ]; then
  echo "== 6. skeleton context classifier on Florence 3D ($DATA/skeletons/florence)"
  $HSM extract skeleton "$DATA/skeletons/florence" --format florence --out "$OUT.tmp/florence-features"
  $HSM train skeleton "$OUT.tmp/florence-features/features.csv" \
    --mapping datasets/florence/office-contexts.yaml --protocol all --threads "$threads" \
    --title "Florence 3D" --out "$OUT.tmp/florence-model"
  sed -n '/^| system/,/^$/p' "$OUT.tmp/florence-model/report.md"
  $HSM classify "$OUT.tmp/florence-features/features.csv" --model "$OUT.tmp/florence-model/model.json" \
    --place sofa --mapping datasets/florence/office-contexts.yaml --back-to-back \
    --out "$OUT.tmp/florence-evidence"
  printf 'places:\n  - {name: sofa, pose: [0.0, 0.0, 0.0]}\n' > "$OUT.tmp/florence-evidence/places.yaml"
  $HSM map-replay --log "$OUT.tmp/florence-evidence/evidence.jsonl" \
    --places "$OUT.tmp/florence-evidence/places.yaml" --out "$OUT.tmp/florence-maps"
else
  echo "== 6. skipped: no Florence skeletons under $DATA (set HSM_DATA to run it)"
fi

if [ -f "$DATA/groups/coffeebreak/seq1/features.txt" ]; then
  echo "== 7. human-human evidence and conversational groups ($DATA/groups)"
  $HSM extract groups "$DATA/groups" --alone-label neutral --out "$OUT.tmp/groups"
  sed -n '/^| sequence/,/^$/p' "$OUT.tmp/groups/summary.md"
  $HSM fit-logistic --csv "$OUT.tmp/groups/people.csv" --source H.mprox --source H.ord \
    --source H.maxprox --group alone=concentrating,tired,relaxed,napping,neutral \
    --out "$OUT.tmp/groups-logistic"
  sed -n '/^| source/,/^$/p' "$OUT.tmp/groups-logistic/fit-report.md"
  $HSM eval groups "$DATA/groups" --threads "$threads" --out "$OUT.tmp/groups-eval"
  printf 'mapping:\n  logistic_model: logistic.json\n' > "$OUT.tmp/groups-logistic/mapping.yaml"
  $HSM map-replay --log "$OUT.tmp/groups/coffeebreak/seq1/evidence.jsonl" \
    --map "$OUT.tmp/groups/coffeebreak/seq1/scene.yaml" --cell-size 0.5 \
    --config "$OUT.tmp/groups-logistic/mapping.yaml" --out "$OUT.tmp/groups-coffeebreak-map"
else
  echo "== 7. skipped: no group data sets under $DATA (set HSM_DATA to run it)"
fi

if [ -f "$DATA/maps/willow/willow-full-0.05.yaml" ]; then
  world=configs/worlds/willow/world.yaml
else
  world=configs/worlds/drawn-office/world.yaml
fi
echo "== 8. a simulated week of service ($world)"
HSM_DATA="$DATA" $HSM simulate --world "$world" --config configs/simulate-large-office.yaml --days 7 \
  --threads "$threads" --out "$OUT.tmp/simulate-week"
sed -n '/^| policy/,/^$/p' "$OUT.tmp/simulate-week/summary.md"

if [ -d "$DATA/skeletons/kard" ]; then
  echo "== 9. RGB-D pipeline on sequences rendered from KARD's real skeleton motion"
  kard_seqs=a06_s01_e01_realworld,a06_s02_e01_realworld,a06_s03_e01_realworld
  kard_seqs=$kard_seqs,a16_s01_e01_realworld,a16_s02_e01_realworld,a16_s03_e01_realworld
  kard_seqs=$kard_seqs,a02_s01_e01_realworld,a02_s02_e01_realworld,a02_s03_e01_realworld
  $HSM render --skeletons "$DATA/skeletons/kard" --format kard --sequence "$kard_seqs" --views 8 \
    --stride 30 --people 2 --config configs/render-demo.yaml --quiet \
    --out "$OUT.tmp/rgbd-render"
  $HSM train hog "$OUT.tmp/rgbd-render" --mapping datasets/kard/office-contexts.yaml \
    --threads "$threads" --title "KARD rendered (demo)" --out "$OUT.tmp/rgbd-hog"
  sed -n '/^| system/,/^$/p' "$OUT.tmp/rgbd-hog/report.md"
  $HSM extract rgbd "$OUT.tmp/rgbd-render" --model "$OUT.tmp/rgbd-hog/model.json" \
    --mapping datasets/kard/office-contexts.yaml --place desk --back-to-back --out "$OUT.tmp/rgbd-extract"
  cat "$OUT.tmp/rgbd-extract/summary.md"
  echo "(the evidence accuracy above is on the model's own training views: the report's LOPO and"
  echo " LFO figures are the held-out ones)"
else
  echo "== 9. skipped: no KARD skeletons under $DATA (set HSM_DATA to run it)"
fi

if [ -f "$DATA/objects/mosd/learn/learn33.pcd" ]; then
  echo "== 10. objects in real Kinect clouds ($DATA/objects)"
  $HSM train objects --mosd "$DATA/objects/mosd/learn" --hold-out 3 --threads "$threads" --quiet \
    --title "mOSD shapes (demo)" --out "$OUT.tmp/objects-shapes"
  sed -n '/^| Feature/,/^$/p' "$OUT.tmp/objects-shapes/report.md"
  $HSM extract objects "$DATA/objects/mosd/learn" "$DATA/objects/scenes/office1.pcd" --labels mosd \
    --model "$OUT.tmp/objects-shapes/model.json" --quiet --out "$OUT.tmp/objects"
  tail -n 4 "$OUT.tmp/objects/summary.md"
  echo "(the classes in objects.jsonl come from a model trained on these same scenes: the"
  echo " held-out figures are the report's table above)"
else
  echo "== 10. skipped: no object data under $DATA (set HSM_DATA to run it)"
fi

rm -rf "$OUT" && mv "$OUT.tmp" "$OUT"
echo
echo "Outputs in $OUT/:"
echo "  office-data/       generated office: map, places, observations.jsonl, timelines/"
echo "  office-grid/       grid context maps: maps.json, replay.json, maps.png, monday-*.png"
echo "  office-places/     people-staying-location maps: maps.json, replay.json"
echo "  eval-office-p0/    timeline-report.md / .json on the generated timeline"
[ -d "$OUT/eval-aruba" ] && echo "  aruba-maps/, eval-aruba/   the real aruba replay and the ECAI-2016 report"
[ -d "$OUT/florence-model" ] && echo "  florence-*/        skeleton features, model + report.md + confusion-*.png, evidence, maps"
[ -d "$OUT/groups" ] && echo "  groups*/           H evidence logs + people.csv, fitted eq. 2.5 model (reliability-*.png,
                     curves-*.png), groups-eval.md, the coffee-break context map (maps.png)"
echo "  simulate-week/     a simulated week: summary.md, days.csv, tasks.jsonl, observations.jsonl +
                     truth.jsonl (a replay dataset), maps.json, snapshots/day*.png"
[ -d "$OUT/rgbd-render" ] && echo "  rgbd-*/            rendered RGB-D views (TUM layout + masks), the HOG model + report.md
                     + confusion-*.png, detections.jsonl, features.csv, evidence.jsonl"
[ -d "$OUT/objects" ] && echo "  objects-shapes/    object recognition: table-4-1.json, report.md, confusion-*.png, model.json
  objects/           planes.jsonl, objects.jsonl (classified proposals), a PNG per cloud, summary.md"
exit 0
