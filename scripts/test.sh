#!/usr/bin/env bash
# Builds everything and runs every test twice: with g++ (Release), then with clang++ under
# AddressSanitizer and UndefinedBehaviorSanitizer (EOMGEN_SANITIZE, -O1, any report fatal), so
# that both compilers keep the code warning-free and correct, and a memory error, a leak or
# undefined behaviour anywhere in the suite (the CLI runs included) fails it.
#   scripts/test.sh              both builds
#   scripts/test.sh --sanitize   the sanitized clang++ build only
set -euo pipefail
cd "$(dirname "$0")/.."
sanitize_only=false
case "${1:-}" in
  "") ;;
  --sanitize) sanitize_only=true ;;
  *) echo "usage: scripts/test.sh [--sanitize]" >&2; exit 2 ;;
esac
scripts/install-deps.sh build test
jobs=$(nproc)

if ! $sanitize_only; then
  cmake -S . -B build/test-gcc -G Ninja -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_COMPILER=g++ -DEOMGEN_PCH=ON -DEOMGEN_UNITY=ON >/dev/null
  cmake --build build/test-gcc -j "$jobs"
  (cd build/test-gcc && ctest --output-on-failure -j "$jobs")
fi

# -O1: the sanitizers' usual level; it compiles faster than -O3 and keeps the runs near as fast
# (the tests' own code at -O0, tests/CMakeLists.txt). The examples are built and run by the g++
# build.
cmake -S . -B build/test-sanitize -G Ninja -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_FLAGS_RELEASE="-O1 -DNDEBUG" \
  -DCMAKE_CXX_COMPILER=clang++ -DEOMGEN_SANITIZE=ON -DEOMGEN_BUILD_EXAMPLES=OFF -DEOMGEN_PCH=ON -DEOMGEN_UNITY=ON >/dev/null
cmake --build build/test-sanitize -j "$jobs"
(cd build/test-sanitize && ctest --output-on-failure -j "$jobs")
