#!/usr/bin/env bash
# Builds everything and runs every test: the release build, then the same tests under
# AddressSanitizer + UndefinedBehaviorSanitizer. Usage: scripts/test.sh [--no-asan]
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
scripts/fetch_assets.sh   # real test meshes into assets/ (git-ignored)
jobs=$(nproc)

cmake --preset release -DSOFTGL_BUILD_TESTS=ON >/dev/null
cmake --build --preset release -j "$jobs"
ctest --preset release -j "$jobs"

if [ "${1:-}" != "--no-asan" ]; then
  cmake --preset asan -DSOFTGL_BUILD_TESTS=ON >/dev/null
  cmake --build --preset asan -j "$jobs"
  ctest --preset asan -j "$jobs"
fi
