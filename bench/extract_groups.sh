#!/usr/bin/env bash
# `hsm extract groups` on 25,000 frames of 6 people at 15 frames/s (two conversational groups
# of three, 28 minutes), written by this script: a tracker that updates poses once a second,
# so each pose is held for 15 frames ("held"), and the same scene with every frame moved
# ("moving"), where nothing can be reused. Prints the median wall time of each, and with a
# baseline binary (OLD) its times and the ratios; and the peak memory of each. Builds nothing.
#
# Usage: bench/extract_groups.sh [path/to/hsm]             (default build/hsm)
#        OLD=/path/to/old/hsm FRAMES=25000 RUNS=3 bench/extract_groups.sh
set -euo pipefail

HSM=${1:-build/hsm}
OLD=${OLD:-}
FRAMES=${FRAMES:-25000}
RUNS=${RUNS:-3}

if [[ ! -x "$HSM" ]]; then
  echo "extract_groups: skipped: no hsm binary at $HSM (build it, or pass its path)"
  exit 0
fi
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT
TIMEFORMAT=%R

# scene DIR HOLD: FRAMES frames, poses redrawn every HOLD frames (seeded, deterministic).
scene() {
  python3 - "$1" "$FRAMES" "$2" << 'PY'
import math, os, random, sys
out, frames, hold = sys.argv[1], int(sys.argv[2]), int(sys.argv[3])
random.seed(1)
os.makedirs(out, exist_ok=True)
base = []
for g, (cx, cy) in enumerate([(200, 200), (450, 260)]):
    for k in range(3):
        a = 2 * math.pi * k / 3
        base.append((3 * g + k + 1, cx + 60 * math.cos(a), cy + 60 * math.sin(a), a + math.pi))
with open(f"{out}/features.txt", "w") as f, open(f"{out}/groundtruth.txt", "w") as gt:
    for t in range(1, frames + 1):
        if (t - 1) % hold == 0:
            cur = [(i, x + random.gauss(0, 3), y + random.gauss(0, 3),
                    (th + random.gauss(0, 0.2)) % (2 * math.pi)) for i, x, y, th in base]
        f.write(f"frame {t}\n" + "".join(f"{i} {x:.3f} {y:.3f} {th:.5f}\n" for i, x, y, th in cur))
        if (t - 1) % 75 == 0:
            gt.write(f"frame {t}\n1 2 3\n4 5 6\n")
with open(f"{out}/settings.json", "w") as f:
    f.write('{"set": "bench"}\n')
PY
}
scene "$TMP/held" 15
scene "$TMP/moving" 1

# median BINARY SCENE: median wall seconds of RUNS runs.
median() {
  local times=()
  for ((r = 0; r < RUNS; ++r)); do
    times+=("$( { time "$1" extract groups "$2" --fps 15 --out "$TMP/out" --quiet > /dev/null; } 2>&1)")
  done
  printf '%s\n' "${times[@]}" | sort -g | sed -n "$(((RUNS + 1) / 2))p"
}

held=$(median "$HSM" "$TMP/held")
moving=$(median "$HSM" "$TMP/moving")
echo "extract_groups: $FRAMES frames of 6 people, median of $RUNS runs"
echo "  held poses (15 frames each): ${held} s"
echo "  moving every frame:          ${moving} s   (held / moving = $(python3 -c "print(f'{$held / $moving:.2f}')"))"
# peak BINARY SCENE: peak resident memory of one run, MB (GNU time; "?" without it).
peak() {
  [[ -x /usr/bin/time ]] || { echo "?"; return; }
  /usr/bin/time -f %M "$1" extract groups "$2" --fps 15 --out "$TMP/out" --quiet 2>&1 > /dev/null |
    tail -1 | awk '{printf "%.0f", $1 / 1024}'
}
echo "  peak memory, held poses:     $(peak "$HSM" "$TMP/held") MB"
if [[ -n "$OLD" ]]; then
  old=$(median "$OLD" "$TMP/held")
  old_moving=$(median "$OLD" "$TMP/moving")
  echo "  baseline $OLD, held poses:   ${old} s   (baseline / this = $(python3 -c "print(f'{$old / $held:.2f}')")x)"
  echo "  baseline, moving every frame: ${old_moving} s   (baseline / this = $(python3 -c "print(f'{$old_moving / $moving:.2f}')")x)"
  echo "  baseline peak memory, held:  $(peak "$OLD" "$TMP/held") MB"
fi
