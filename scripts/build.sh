#!/usr/bin/env bash
# Configures and builds hsm. Usage: scripts/build.sh [build-dir] [CMake build type]
# HSM_SANITIZE=1 builds with AddressSanitizer + UndefinedBehaviorSanitizer.
set -euo pipefail
cd "$(dirname "$0")/.."
dir=${1:-build}
type=${2:-Release}
cmake -S . -B "$dir" -G Ninja -DCMAKE_BUILD_TYPE="$type" -DHSM_SANITIZE="${HSM_SANITIZE:-0}" >/dev/null
cmake --build "$dir" -j "$(nproc)"
