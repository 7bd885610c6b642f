#!/usr/bin/env bash
# Reproducibility check: the headline commands (scripts/compare-binaries.sh --quick: generate,
# map-replay in both modes, simulate, plan, eval timeline on a cut of aruba, extract and train
# skeleton on three KARD persons) give byte-identical outputs with --threads 1 and --threads 2,
# and from the optimised build (Release: -O3) and an unoptimised one (-O0, build-O0/, the
# command line only, built here). A figure made on one machine is then the one made on another.
#
# Usage: scripts/digest.sh [OPTIMISED_HSM]     (default build/hsm)
# Exit 0 when every output matches, 1 when one differs (listed), 2 on set-up errors.
set -euo pipefail
cd "$(dirname "$0")/.."
opt=${1:-build/hsm}
[ -x "$opt" ] || { echo "digest: no hsm binary at $opt (build it first)"; exit 2; }
cmake -S . -B build-O0 -G Ninja -DCMAKE_BUILD_TYPE=Debug -DCMAKE_CXX_FLAGS_DEBUG=-O0 \
  -DHSM_BUILD_TESTS=OFF -DHSM_BUILD_BENCH=OFF > /dev/null
cmake --build build-O0 --target hsm -j "$(nproc)" > /dev/null
work=$(mktemp -d /tmp/hsm-digest-XXXXXX)
status=0
echo "digest: --threads 1 against --threads 2"
bash scripts/compare-binaries.sh "$opt" "$opt" "$work/threads" --quick --threads 1,2 || status=1
echo "digest: -O3 against -O0"
bash scripts/compare-binaries.sh "$opt" build-O0/hsm "$work/opt" --quick --threads 1,1 || status=1
[ $status = 1 ] || rm -rf "$work"  # kept for a look when something differs
exit $status
