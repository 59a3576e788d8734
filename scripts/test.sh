#!/usr/bin/env bash
# Builds everything and runs every test: with g++ (the main build), then the runtime suites again
# with clang++, so that both compilers keep the code warning-free and correct.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh build test
jobs=$(nproc)

cmake -S . -B build/test-gcc -G Ninja -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_COMPILER=g++ >/dev/null
cmake --build build/test-gcc -j "$jobs"
(cd build/test-gcc && ctest --output-on-failure -j "$jobs")

cmake -S . -B build/test-clang -G Ninja -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_COMPILER=clang++ >/dev/null
cmake --build build/test-clang -j "$jobs"
(cd build/test-clang && ctest --output-on-failure -j "$jobs")
