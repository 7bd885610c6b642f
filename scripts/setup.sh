#!/usr/bin/env bash
# Installs every system package hsm needs, from Debian 12's archive (idempotent: installs only
# what is missing; runs apt-get update only then). Needs root or sudo.
set -euo pipefail
PKGS=(
  build-essential cmake ninja-build pkg-config git
  nlohmann-json3-dev libyaml-cpp-dev libeigen3-dev libcli11-dev
  libopencv-dev libsvm-dev libsvm-tools liblinear-dev
  libpng-dev zlib1g-dev libgtest-dev libgmock-dev libbenchmark-dev python3 time
  libpcl-dev libassimp-dev librosbag-dev libsensor-msgs-dev libtf2-msgs-dev
  clang libclang-rt-14-dev snakemake slurm-wlm munge chromium
)
missing=()
for p in "${PKGS[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "setup: all ${#PKGS[@]} system packages present"
  exit 0
fi
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
echo "setup: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
