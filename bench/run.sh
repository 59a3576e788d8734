#!/usr/bin/env bash
# Builds the benchmarks with g++ and clang++ (Release, -O3 -march=native) and prints a Markdown
# table of ns per call. Extra arguments go to the benchmark binary (e.g. --benchmark_min_time=1).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh build bench
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
for cxx in g++ clang++; do
  dir=build/bench-${cxx%++}
  cmake -S . -B "$dir" -G Ninja -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_COMPILER="$cxx" -DEOMGEN_BUILD_BENCH=ON \
    -DEOMGEN_BUILD_TESTS=OFF -DEOMGEN_BUILD_EXAMPLES=OFF >/dev/null
  cmake --build "$dir" --target runtime_bench >/dev/null
  "$dir/bench/runtime_bench" --benchmark_format=csv --benchmark_repetitions=5 --benchmark_report_aggregates_only=true \
    "$@" 2>/dev/null | grep '_median"' >"$out/${cxx%++}.csv"
done

# Pinocchio 3.7 on this 2-core machine, clang 14, -O3 -march=native (ns per call).
reference='ur5/rnea 430
ur5/crba 310
ur5/aba 900
panda/rnea 500
panda/crba 360
panda/aba 1030'

echo "Machine: $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ *//'), $(nproc) cores;" \
  "$(g++ --version | head -1); $(clang++ --version | head -1)"
echo
echo "| benchmark | g++ (ns) | clang++ (ns) | Pinocchio, clang (ns) | clang++ / Pinocchio |"
echo "|---|---:|---:|---:|---:|"
awk -F, -v ref="$reference" '
  BEGIN { n = split(ref, lines, "\n"); for (i = 1; i <= n; i++) { split(lines[i], f, " "); pin[f[1]] = f[2] } }
  FNR == 1 { file++ }
  { name = $1; gsub(/"/, "", name); sub(/_median$/, "", name); t = $4 }
  file == 1 { gcc[name] = t; order[++count] = name }
  file == 2 { clang[name] = t }
  END {
    for (i = 1; i <= count; i++) {
      b = order[i]
      p = (b in pin) ? pin[b] : "";
      r = (p != "") ? sprintf("%.2f", clang[b] / p) : "";
      printf "| %s | %.0f | %.0f | %s | %s |\n", b, gcc[b], clang[b], p, r
    }
  }' "$out/g.csv" "$out/clang.csv"
