#!/usr/bin/env bash
# Coverage-guided fuzzing of hsm's readers with libFuzzer (Clang, ASan + UBSan): builds the
# targets of fuzz/ in build-fuzz/ and runs each for SECONDS (default 20), from a corpus seeded
# with fuzz/seeds/<target>/ and, where it has them, real files of $HSM_DATA (default
# ../shared/data), and with the format's tokens of fuzz/dicts/<target>.dict. A target's corpus
# grows in build-fuzz/corpus/<target>/ from run to run. A crash, a sanitizer report or an
# exception other than hsm's own errors stops that target; its input is written to
# build-fuzz/crash/<target>/ and the script exits 1 after the others have run.
#
# Usage: scripts/fuzz.sh [SECONDS] [TARGET...]      (targets: the fuzz/<name>_fuzz.cc names)
set -euo pipefail
cd "$(dirname "$0")/.."

seconds=${1:-20}
shift || true
data=${HSM_DATA:-../shared/data}
command -v clang++ > /dev/null || { echo "fuzz: needs clang++ (apt install clang)"; exit 2; }
CC=clang CXX=clang++ cmake -S . -B build-fuzz -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DHSM_FUZZ=ON -DHSM_BUILD_TESTS=OFF -DHSM_BUILD_BENCH=OFF -DHSM_FAST_BUILD=OFF > /dev/null
targets=("$@")
if [ ${#targets[@]} -eq 0 ]; then
  # Every target, but those with an open finding that hsm cannot fix yet (fuzz/open-findings:
  # "target: why"), which are named here and run only when asked for by name.
  for f in fuzz/*_fuzz.cc; do
    t=$(basename "$f" _fuzz.cc)
    why=$(grep -s "^$t:" fuzz/open-findings | cut -d: -f2- || true)
    if [ -n "$why" ]; then echo "fuzz $t skipped, an open finding:$why"; else targets+=("$t"); fi
  done
fi
if ! ninja -C build-fuzz $(printf 'fuzz_%s ' "${targets[@]}") > build-fuzz/build.log 2>&1; then
  echo "fuzz: building the targets failed (build-fuzz/build.log):"
  grep -m10 -E 'error|FAILED' build-fuzz/build.log || tail -20 build-fuzz/build.log
  exit 2
fi

# Real files to seed from, per target (the small ones: libFuzzer caps an input's length).
seed_real() {
  case "$1" in
    pcd) ls "$data"/objects/scenes/milk*.pcd 2> /dev/null || true ;;
    mesh) ls "$data"/objects/meshes/gazebo/cardboard_box/meshes/*.dae 2> /dev/null || true ;;
  esac
}

# Leaks inside third-party libraries (assimp) are not findings: fuzz/lsan.supp names them.
export LSAN_OPTIONS="suppressions=$(pwd)/fuzz/lsan.supp${LSAN_OPTIONS:+:$LSAN_OPTIONS}"
failed=()
for t in "${targets[@]}"; do
  corpus=build-fuzz/corpus/$t crash=build-fuzz/crash/$t
  mkdir -p "$corpus" "$crash"
  cp -n fuzz/seeds/"$t"/* "$corpus"/ 2> /dev/null || true
  for f in $(seed_real "$t"); do
    if [ "$t" = mesh ]; then  # the mesh target's first byte picks the format: 1 is COLLADA
      [ -f "$corpus/$(basename "$f")" ] || { printf '\001'; cat "$f"; } > "$corpus/$(basename "$f")"
    else
      cp -n "$f" "$corpus"/
    fi
  done
  log=build-fuzz/$t.log
  opts=()
  [ -f fuzz/dicts/"$t".dict ] && opts=(-dict=fuzz/dicts/"$t".dict)
  # Meshes and bags are read in a forked child that hsm watches (core/watched_child.h); the
  # child inherits libFuzzer's malloc limit, which would report a large allocation of assimp or
  # rosbag there as the fuzzer's own out-of-memory. hsm's watch bounds the child instead.
  case "$t" in mesh | rosbag) opts+=(-rss_limit_mb=0) ;; esac
  if build-fuzz/fuzz_"$t" "$corpus" "${opts[@]}" -max_total_time="$seconds" \
      -artifact_prefix="$crash/" -print_final_stats=1 > "$log" 2>&1; then
    execs=$(grep -ao 'stat::number_of_executed_units: *[0-9]*' "$log" | tail -1 | grep -o '[0-9]*$' || echo ?)
    cov=$(grep -ao 'cov: [0-9]*' "$log" | tail -1 | grep -o '[0-9]*' || echo ?)
    printf 'fuzz %-16s ok: %s runs in %s s, coverage %s edges, corpus %s inputs\n' "$t" "$execs" \
      "$seconds" "$cov" "$(ls "$corpus" | wc -l)"
  else
    printf 'fuzz %-16s FAILED: see %s and %s\n' "$t" "$log" "$crash"
    grep -a -m3 -E 'ERROR|SUMMARY|terminate|what\(\)' "$log" || true
    failed+=("$t")
  fi
done
[ ${#failed[@]} -eq 0 ] || { echo "fuzz: ${#failed[@]} target(s) failed: ${failed[*]}"; exit 1; }
