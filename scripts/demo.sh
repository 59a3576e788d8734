#!/usr/bin/env bash
# Builds eomgen and runs its main job on the default robot (the notes' planar 2R arm).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh build
cmake -S . -B build/release -G Ninja -DCMAKE_BUILD_TYPE=Release -DEOMGEN_BUILD_TESTS=OFF >/dev/null
cmake --build build/release --target planar_2r_demo
build/release/examples/planar_2r_demo "$@"
