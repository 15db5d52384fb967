#!/usr/bin/env bash
# Installs the Debian 12 packages softgl needs to build, test and benchmark. Idempotent: only
# missing packages are installed. Run as root (or with sudo available).
#   build:  cmake ninja-build g++ pkg-config libstb-dev libcli11-dev
#   tests:  libgtest-dev libgmock-dev libglm-dev (math oracle), libosmesa6-dev libgl-dev
#           libglu1-mesa-dev (Mesa's software OpenGL: image oracle, test/bench only)
#   bench:  libbenchmark-dev; curl ca-certificates (fetch_assets.sh: the npm bunny's tarball
#           when npm is not installed)
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config
  libstb-dev libcli11-dev nlohmann-json3-dev
  libgtest-dev libgmock-dev libglm-dev
  libosmesa6-dev libgl-dev libglu1-mesa-dev
  libbenchmark-dev curl ca-certificates
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "setup: all ${#packages[@]} packages present"
  exit 0
fi

echo "setup: installing ${missing[*]}"
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
