#!/usr/bin/env bash
# Set-up, build and the whole CTest suite. Real-data tests read $HSM_DATA (default
# ../shared/data) and skip, saying why, when it is absent.
# HSM_SANITIZE=1 scripts/test.sh runs the suite under ASan + UBSan (in build-sanitize/).
# Then the reproducibility check (scripts/digest.sh: outputs identical across --threads and
# across -O3 / -O0 builds; HSM_DIGEST=0 skips it), and every fuzz target runs for HSM_FUZZ_SECONDS (default 20; 0: none), scripts/fuzz.sh: a
# crash fails the suite.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
if [ "${HSM_SANITIZE:-0}" = "1" ]; then dir=build-sanitize; type=Debug; else dir=build; type=Release; fi
bash scripts/build.sh "$dir" "$type"
export HSM_DATA=${HSM_DATA:-$(pwd)/../shared/data}
if [ ! -d "$HSM_DATA" ]; then
  echo "test: no real data at $HSM_DATA: the tests that need it are skipped (set HSM_DATA)"
fi
cd "$dir"
ctest --output-on-failure -j "$(nproc)"
cd ..
if [ "${HSM_DIGEST:-1}" != "0" ]; then bash scripts/digest.sh "$dir/hsm"; fi
fuzz_seconds=${HSM_FUZZ_SECONDS:-20}
if [ "$fuzz_seconds" != "0" ]; then bash scripts/fuzz.sh "$fuzz_seconds"; fi
