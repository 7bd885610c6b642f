#!/usr/bin/env bash
# Start-up cost of hsm: wall time and peak memory (max RSS) of `hsm --version` and of a small
# `hsm map-query` (a week of two people's places), each run many times, for this build and a
# baseline binary measured in the same run. Targets: at most 20 ms and 15 MiB each.
#
# Usage: bench/startup.sh [hsm] [baseline hsm] [runs (default 40)]
#   The baseline is any other hsm binary, e.g. one built from an older commit:
#     git worktree add /tmp/hsm-old <commit> && (cd /tmp/hsm-old && scripts/build.sh)
#     bench/startup.sh build/hsm /tmp/hsm-old/build/hsm
#   Without a baseline only this build is measured.
set -euo pipefail
here="$(cd "$(dirname "$0")/.." && pwd)"
hsm="${1:-$here/build/hsm}"
base="${2:-}"
runs="${3:-40}"
work=$(mktemp -d /tmp/hsm-startup-XXXXXX)
trap 'rm -rf "$work"' EXIT
# The small map, made by this build.
"$hsm" generate office --people 2 --days 7 --seed 1 --out "$work/data" --quiet
"$hsm" map-replay --log "$work/data/observations.jsonl" --places "$work/data/places.yaml" \
  --map "$work/data/office.yaml" \
  --out "$work/maps" --quiet
python3 - "$hsm" "$base" "$runs" "$work/maps/maps.json" <<'PY'
import os, statistics, subprocess, sys, time
hsm, base, runs, maps = sys.argv[1], sys.argv[2], int(sys.argv[3]), sys.argv[4]
commands = [("--version", ["--version"]),
            ("map-query", ["map-query", maps, "--time", "day 6 10:30"])]

def measure(binary, args):
    walls, rss = [], []
    for i in range(runs + 2):
        t0 = time.perf_counter()
        p = subprocess.run([binary] + args, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        wall = time.perf_counter() - t0
        if p.returncode != 0:
            sys.exit("startup: %s %s failed" % (binary, " ".join(args)))
        # Peak memory through /usr/bin/time: a child started from this Python process would
        # report Python's own resident size as its peak (the kernel keeps the larger of the
        # pre-exec and post-exec peaks).
        t = subprocess.run(["/usr/bin/time", "-f", "%M", binary] + args,
                           stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
        if i >= 2:  # the first runs warm the page cache
            walls.append(wall)
            rss.append(int(t.stderr.strip().splitlines()[-1]) / 1024.0)  # KiB -> MiB
    return statistics.median(walls) * 1000, max(rss)

def libs(binary):
    out = subprocess.run([binary, "--version"], env=dict(os.environ, LD_TRACE_LOADED_OBJECTS="1"),
                         capture_output=True, text=True).stdout
    return len([l for l in out.splitlines() if l.strip()])

print("hsm start-up, median wall time and peak RSS over %d runs (targets: 20 ms, 15 MiB)" % runs)
rows = []
for name, args in commands:
    new = measure(hsm, args)
    old = measure(base, args) if base else None
    line = "  %-10s this build %6.1f ms %5.1f MiB" % (name, new[0], new[1])
    if old:
        line += "   baseline %6.1f ms %5.1f MiB   ratio %.2f time, %.2f memory" % (
            old[0], old[1], new[0] / old[0], new[1] / old[1])
    ok = new[0] <= 20 and new[1] <= 15
    print(line + ("   (within target)" if ok else "   (OVER TARGET)"))
print("  shared libraries loaded: this build %d%s" %
      (libs(hsm), ", baseline %d" % libs(base) if base else ""))
PY
