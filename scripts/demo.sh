#!/usr/bin/env bash
# Builds eomgen and runs its main job on the default robot, the notes' planar 2R arm: the model
# as eomgen reads it from robots/planar_2r.yaml, then M, c, g from the numeric reference.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh build
cmake -S . -B build/release -G Ninja -DCMAKE_BUILD_TYPE=Release -DEOMGEN_BUILD_TESTS=OFF >/dev/null
cmake --build build/release --target eomgen planar_2r_demo
build/release/generator/eomgen info robots/planar_2r.yaml
echo
build/release/examples/planar_2r_demo "$@"
