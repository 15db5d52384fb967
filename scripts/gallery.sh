#!/usr/bin/env bash
# The main job: builds softgl and renders the gallery of every task and demo into ./gallery
# (open gallery/index.html). Extra arguments go to `softgl gallery` (e.g. -o DIR).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
scripts/fetch_assets.sh   # real test meshes into assets/ (git-ignored)
cmake --preset release >/dev/null
cmake --build --preset release -j "$(nproc)" --target softgl
./build/release/src/app/softgl gallery "$@"
