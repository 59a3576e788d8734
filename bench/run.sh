#!/usr/bin/env bash
# Builds the benchmarks with g++ and clang++ (Release, -O3 -march=native) and prints a Markdown
# report: the runtime's ns per call, the emitted headers against the runtime (with
# the target ratios), and eomgen generate's time, memory and op counts (g++ build).
# Extra arguments go to the benchmark binaries (e.g. --benchmark_min_time=1).
# EOMGEN_BENCH_GENERATION=0 skips the generation table, EOMGEN_BENCH_IDENTIFY=0 the identification one; EOMGEN_BENCH_JOBS sets the build's -j (2).
# Each benchmark binary runs from EOMGEN_BENCH_COPIES (3) fresh copies of itself: byte-identical
# copies, their code placed anew in memory, time one function differently (1.37x apart for the
# UR5's inverse dynamics in four copies). The tables give the best median over the copies and the
# spread, the worst over the best.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh build bench
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
generation=${EOMGEN_BENCH_GENERATION:-1}
copies=${EOMGEN_BENCH_COPIES:-3}
# Google Benchmark's CSV lines of every copy -> one line per benchmark: "name",,,best,spread (the
# median's cpu_time, column 4, least over the copies; the greatest over the least).
best_and_spread() {
  awk -F, '{
    t = $4 + 0
    if (!($1 in best)) { order[++n] = $1; best[$1] = t; worst[$1] = t }
    if (t < best[$1]) best[$1] = t
    if (t > worst[$1]) worst[$1] = t
  }
  END { for (i = 1; i <= n; i++) { k = order[i]; printf "%s,,,%g,%.2f\n", k, best[k], (best[k] > 0 ? worst[k] / best[k] : 1) } }' "$1"
}
identification=${EOMGEN_BENCH_IDENTIFY:-1}
for cxx in g++ clang++; do
  dir=build/bench-${cxx%++}
  cmake -S . -B "$dir" -G Ninja -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_COMPILER="$cxx" -DEOMGEN_BUILD_BENCH=ON \
    -DEOMGEN_BUILD_TESTS=OFF -DEOMGEN_BUILD_EXAMPLES=OFF >/dev/null
  targets=(runtime_bench emitted_bench)
  if [ "$cxx" = g++ ] && [ "$generation" != 0 ]; then targets+=(generation_bench); fi
  if [ "$cxx" = g++ ] && [ "$identification" != 0 ]; then targets+=(identify_bench); fi
  cmake --build "$dir" --parallel "${EOMGEN_BENCH_JOBS:-2}" --target "${targets[@]}" >/dev/null
  for b in runtime_bench emitted_bench; do
    all="$out/$b-${cxx%++}.all.csv"
    : >"$all"
    for _ in $(seq "$copies"); do
      cp "$dir/bench/$b" "$out/$b.copy"
      "$out/$b.copy" --benchmark_format=csv --benchmark_repetitions=5 --benchmark_report_aggregates_only=true \
        "$@" 2>/dev/null | grep '_median"' >>"$all"
      rm -f "$out/$b.copy"
    done
    best_and_spread "$all" >"$out/$b-${cxx%++}.csv"
  done
done
if [ "$generation" != 0 ]; then build/bench-g/bench/generation_bench >"$out/generation.md"; fi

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
echo "### Runtime"
echo
echo "Best median of $copies fresh copies of each binary; spread: the worst copy's over the best."
echo
echo "| benchmark | g++ (ns) | clang++ (ns) | spread g++, clang++ | Pinocchio, clang (ns) | clang++ / Pinocchio |"
echo "|---|---:|---:|---:|---:|---:|"
awk -F, -v ref="$reference" '
  BEGIN { n = split(ref, lines, "\n"); for (i = 1; i <= n; i++) { split(lines[i], f, " "); pin[f[1]] = f[2] } }
  FNR == 1 { file++ }
  { name = $1; gsub(/"/, "", name); sub(/_median$/, "", name); t = $4 }
  file == 1 { gcc[name] = t; gs[name] = $5; order[++count] = name }
  file == 2 { clang[name] = t; cs[name] = $5 }
  END {
    for (i = 1; i <= count; i++) {
      b = order[i]
      p = (b in pin) ? pin[b] : "";
      r = (p != "") ? sprintf("%.2f", clang[b] / p) : "";
      printf "| %s | %.0f | %.0f | %s, %s | %s | %s |\n", b, gcc[b], clang[b], gs[b], cs[b], p, r
    }
  }' "$out/runtime_bench-g.csv" "$out/runtime_bench-clang.csv"

echo
echo "### Emitted code against the runtime"
echo
echo "generated/ROBOT.hpp against the runtime on the same model and the same pool of random states;"
echo "coriolis_vector + gravity_vector is one call of each, summed; it has no target ratio."
echo
echo "| robot | function | compiler | emitted (ns) | runtime (ns) | spread emitted, runtime | emitted / runtime | target |"
echo "|---|---|---|---:|---:|---:|---:|---|"
# emitted function : runtime algorithm : target ratio (empty: none)
pairs='inverse_dynamics:rnea:0.5 mass_matrix:crba:0.7 forward_dynamics:aba:0.7 coriolis_plus_gravity:nle:'
awk -F, -v pairs="$pairs" '
  BEGIN { np = split(pairs, p, " "); for (i = 1; i <= np; i++) { split(p[i], f, ":"); em[i] = f[1]; rt[i] = f[2]; tg[i] = f[3] } }
  FNR == 1 { file++ }
  {
    name = $1; gsub(/"/, "", name); sub(/_median$/, "", name)
    split(name, part, "/"); robot = part[1]
    if (!(robot in seen)) { seen[robot] = 1; robots[++nr] = robot }
    t[file, name] = $4
    spread[file, name] = $5
  }
  END {
    split("g++ clang++", cc, " ")
    for (r = 1; r <= nr; r++)
      for (i = 1; i <= np; i++)
        for (c = 1; c <= 2; c++) {
          e = t[c, robots[r] "/emitted/" em[i]]; x = t[c, robots[r] "/runtime/" rt[i]]
          if (e == "" || x == "") continue
          ratio = e / x
          target = (tg[i] != "") ? sprintf("<= %s: %s", tg[i], (ratio <= tg[i] + 0) ? "met" : "missed") : ""
          # Speed round two: the UR5'"'"'s and the Panda'"'"'s inverse dynamics at most 0.15x and 70 ns.
          if (em[i] == "inverse_dynamics" && (robots[r] == "ur5" || robots[r] == "panda"))
            target = sprintf("<= 0.15 and <= 70 ns: %s", (ratio <= 0.15 && e <= 70) ? "met" : "missed")
          fn = (em[i] == "coriolis_plus_gravity") ? "coriolis_vector + gravity_vector" : em[i]
          printf "| %s | %s vs %s | %s | %.0f | %.0f | %s, %s | %.2f | %s |\n", robots[r], fn, rt[i], cc[c], e, x,
                 spread[c, robots[r] "/emitted/" em[i]], spread[c, robots[r] "/runtime/" rt[i]], ratio, target
        }
  }' "$out/emitted_bench-g.csv" "$out/emitted_bench-clang.csv"

if [ "$generation" != 0 ]; then
  echo
  echo "### Generation"
  echo
  echo "emit::generate_header (every function of the header) per description, g++ build; each case in its"
  echo "own process. Time is the best of 3 runs (one from 15 joints on)."
  echo
  cat "$out/generation.md"
fi

if [ "$identification" != 0 ]; then
  echo
  echo "### Identification"
  echo
  echo "eomgen identify (g++ build) in a child process, its wall time and peak resident memory."
  echo
  build/bench-g/bench/identify_bench
fi
