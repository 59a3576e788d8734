#!/usr/bin/env bash
# Builds eomgen and runs its main job on the default robot, the notes' planar 2R arm
# (robots/planar_2r.yaml): derives and prints its equations of motion, verifies them against the
# numeric Newton-Euler reference at random states, and emits its C++ header into
# build/release/demo/ (with the operation count of every function).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh build
cmake -S . -B build/release -G Ninja -DCMAKE_BUILD_TYPE=Release -DEOMGEN_BUILD_TESTS=OFF >/dev/null
cmake --build build/release --target eomgen
robot=${1:-robots/planar_2r.yaml}
build/release/generator/eomgen print "$robot"
echo
build/release/generator/eomgen verify "$robot"
echo
build/release/generator/eomgen generate "$robot" -o build/release/demo --stats
echo "header: $(ls build/release/demo/*.hpp | head -1)"
