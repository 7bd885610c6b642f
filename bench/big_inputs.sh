#!/usr/bin/env bash
# Peak memory and wall time as hsm's inputs grow: an activity timeline (aruba repeated, up to
# 3 years), an observation log (up to 10 GB, --full), named places (up to 100,000, --full),
# people in one camera frame (up to 10,000), a KARD skeleton file (up to 10 million frames,
# --full) and a 100,000 x 100,000 PGM header. Each row: input, size, peak resident memory
# (GNU time's maximum RSS), wall time, exit status and the first line of any error. Times are
# this machine's; compare rows of one run (memory that stays flat, or grows in proportion).
#
# Usage: bench/big_inputs.sh [HSM] [--full] [--only NAME]   (NAME: timeline, log, places,
#        people, skeleton, pgm); inputs go to $HSM_BIG_DIR (default /tmp/hsm-big, reused).
set -euo pipefail
here="$(cd "$(dirname "$0")/.." && pwd)"
hsm=$(readlink -f "${1:-$here/build/hsm}")
full=0 only=""
shift || true
while [ $# -gt 0 ]; do
  case "$1" in
    --full) full=1 ;;
    --only) only=$2; shift ;;
  esac
  shift
done
data=${HSM_DATA:-$here/../shared/data}
dir=${HSM_BIG_DIR:-/tmp/hsm-big}
mkdir -p "$dir"
gen="$dir/gen.py"
cat > "$gen" <<'PY'
import math, os, random, sys
kind, out, n = sys.argv[1], sys.argv[2], int(sys.argv[3])
labels = ["concentrating", "tired", "relaxed", "napping", "social", "neutral"]
header = '{"format":"hsm.observations","version":1,"labels":%s}\n' % str(labels).replace("'", '"')
random.seed(1)
dists = []
for _ in range(61):
    d = [random.randrange(1, 100) for _ in range(6)]
    q = [round(x / sum(d), 4) for x in d]
    q[-1] = round(1 - sum(q[:-1]), 4)
    dists.append(",".join("%.4f" % x for x in q))
with open(out, "w") as f:
    if kind == "log":  # n bytes of place records over 20 places, 10 s apart
        f.write(header)
        written, i, buf = 0, 0, []
        while written < n:
            line = '{"t":%d,"place":"p%d","evidence":[{"source":"S","dist":[%s]}]}\n' % (
                i * 10, i % 20, dists[i % 61])
            buf.append(line)
            written += len(line)
            i += 1
            if len(buf) == 200000:
                f.write("".join(buf))
                buf = []
        f.write("".join(buf))
    elif kind == "places":  # n places, each observed three times
        f.write(header)
        for i in range(3 * n):
            f.write('{"t":%d,"place":"p%d","evidence":[{"source":"S","dist":[%s]}]}\n' % (
                i, i % n, dists[i % 61]))
    elif kind == "people":  # 60 camera records of n people each, in a 40 m x 40 m free room
        f.write(header)
        for r in range(60):
            people = ",".join(
                '{"x":%.2f,"y":%.2f,"evidence":[{"source":"S","dist":[%s]}]}' % (
                    random.uniform(0.5, 39.5), random.uniform(0.5, 39.5), dists[(r + k) % 61])
                for k in range(n))
            f.write('{"t":%d,"pose":{"x":20,"y":20,"theta":0},"fov":{"angle":6.2,"range":30},'
                    '"people":[%s]}\n' % (r * 60, people))
    elif kind == "kard":  # one KARD file of n frames (15 joints, millimetres)
        base = [(0, 600), (0, 450), (-180, 450), (-200, 150), (-200, -150), (180, 450),
                (200, 150), (200, -150), (0, 150), (-100, -50), (-100, -500), (-100, -940),
                (100, -50), (100, -500), (100, -940)]
        block = []
        for k in range(100):
            block.append("".join("%.3f %.3f %.3f\n" % (x + 5 * math.sin(k), y, 2500 + k)
                                 for x, y in base))
        block = "".join(block)
        for _ in range(n // 100):
            f.write(block)
PY

printf '| input | size | peak memory | wall time | exit | error |\n| --- | --- | --- | --- | --- | --- |\n'
# row NAME SIZE CMD...: runs CMD under GNU time and prints one table row.
row() {
  local name=$1 size=$2
  shift 2
  local log="$dir/time.txt" err="$dir/err.txt" rc=0
  /usr/bin/time -f "%M %e" -o "$log" "$@" > /dev/null 2> "$err" || rc=$?
  read -r kb secs < <(tail -1 "$log")
  local e
  e=$(grep -m1 'hsm: error' "$err" | cut -c1-150 | sed 's/|/\\|/g' || true)
  printf '| %s | %s | %.0f MB | %.1f s | %s | %s |\n' "$name" "$size" "$(echo "$kb / 1024" | bc -l)" \
    "$secs" "$rc" "$e"
}
want() { [ -z "$only" ] || [ "$only" = "$1" ]; }

if want timeline && [ -f "$data/timelines/aruba/activity.min" ]; then
  for reps in 1 3 10; do
    tl="$dir/aruba-x$reps"
    if [ ! -f "$tl/location.min" ]; then
      mkdir -p "$tl"
      cp "$data"/timelines/aruba/*.names "$tl"/
      for f in activity location; do
        for _ in $(seq "$reps"); do cat "$data/timelines/aruba/$f.min"; done > "$tl/$f.min"
      done
    fi
    row timeline "$((112 * reps)) days" "$hsm" map-replay --timeline "$tl" --out "$dir/o" --quiet
  done
fi
if want log; then
  sizes="100000000 1000000000"
  [ $full = 1 ] && sizes="$sizes 10000000000"
  for b in $sizes; do
    f="$dir/log-$b.jsonl"
    [ -f "$f" ] || python3 "$gen" log "$f" "$b"
    row "observation log" "$(python3 -c "print(f'{$b / 1e9:g} GB')")" \
      "$hsm" map-replay --log "$f" --out "$dir/o" --map-format binary --quiet
  done
fi
if want places; then
  counts="1000 10000"
  [ $full = 1 ] && counts="$counts 100000"
  for n in $counts; do
    f="$dir/places-$n.jsonl"
    [ -f "$f" ] || python3 "$gen" places "$f" "$n"
    row places "$n" "$hsm" map-replay --log "$f" --out "$dir/o" --quiet
    row "places, binary maps" "$n" "$hsm" map-replay --log "$f" --out "$dir/o" --map-format binary \
      --quiet
  done
fi
if want people; then
  # A 40 m x 40 m free room at 5 cm.
  if [ ! -f "$dir/room.yaml" ]; then
    python3 -c "
import sys
w = 800
open('$dir/room.pgm', 'wb').write(b'P5\n%d %d\n255\n' % (w, w) + bytes([254]) * (w * w))"
    printf 'image: room.pgm\nresolution: 0.05\norigin: [0, 0, 0]\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n' \
      > "$dir/room.yaml"
  fi
  for n in 100 1000 10000; do
    f="$dir/people-$n.jsonl"
    [ -f "$f" ] || python3 "$gen" people "$f" "$n"
    row "people in one frame (60 frames)" "$n" "$hsm" map-replay --log "$f" --map "$dir/room.yaml" \
      --cell-size 1 --out "$dir/o" --map-format binary --quiet
  done
fi
if want skeleton; then
  counts="100000 1000000"
  [ $full = 1 ] && counts="$counts 10000000"
  for n in $counts; do
    k="$dir/kard-$n"
    if [ ! -f "$k/a01_s01_e01_realworld.txt" ]; then
      mkdir -p "$k"
      python3 "$gen" kard "$k/a01_s01_e01_realworld.txt" "$n"
    fi
    row "skeleton frames (KARD file)" "$n" "$hsm" extract skeleton "$k" --format kard \
      --out "$dir/o" --quiet
  done
fi
if want pgm; then
  printf 'P5\n100000 100000\n255\n' > "$dir/huge.pgm"
  printf 'image: huge.pgm\nresolution: 0.05\norigin: [0, 0, 0]\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n' \
    > "$dir/huge.yaml"
  printf '{"format":"hsm.observations","version":1,"labels":["a","b"]}\n' > "$dir/empty.jsonl"
  row "PGM header" "100000 x 100000" "$hsm" map-replay --log "$dir/empty.jsonl" \
    --map "$dir/huge.yaml" --out "$dir/o" --quiet
fi
