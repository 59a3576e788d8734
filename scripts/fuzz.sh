#!/usr/bin/env bash
# Builds the libFuzzer targets of fuzz/ (clang++, ASan + UBSan) and runs each for SECONDS
# (default 600), one after the other, on one core:
#   scripts/fuzz.sh [SECONDS] [yaml|urdf|sdf|mjcf|expression|log ...]
# Seeds: robots/*.yaml, robots/urdf/*.urdf, robots/sdf/*.sdf, robots/mjcf/*.xml and fuzz/seeds/mjcf/,
# fuzz/seeds/expression/ and fuzz/seeds/log/, the
# inputs kept in fuzz/regressions/<target>/, and what earlier runs added (build/fuzz/corpus/).
# An input that crashes, leaks, times out or runs out of memory is written to
# build/fuzz/findings/<target>/ and the run goes on (each target's dictionary has the hostile
# payloads of tests/data/hostile/ too); keep each one, once fixed, in
# fuzz/regressions/<target>/ (the test suite replays them). The URDF target takes inputs up to
# 512 KiB: 100,000 nested elements, the depth that overflowed TinyXML's recursion.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-600}
shift || true
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=(yaml urdf sdf mjcf expression log)
scripts/install-deps.sh build test

build=build/fuzz
launcher=()
if command -v ccache >/dev/null; then launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache); fi
cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_FLAGS_RELEASE="-O1 -g" \
  -DCMAKE_CXX_COMPILER=clang++ -DEOMGEN_FUZZ=ON -DEOMGEN_BUILD_TESTS=OFF -DEOMGEN_BUILD_EXAMPLES=OFF \
  "${launcher[@]}" >/dev/null
cmake --build "$build" -j "$(nproc)" --target "${targets[@]/#/fuzz_}"

for target in "${targets[@]}"; do
  seeds=$build/seeds/$target corpus=$build/corpus/$target findings=$build/findings/$target
  rm -rf "$seeds"
  mkdir -p "$seeds" "$corpus" "$findings" "$build/logs"
  case "$target" in
    yaml) cp robots/*.yaml "$seeds"/; max_len=8192 ;;
    urdf) cp robots/urdf/*.urdf "$seeds"/ 2>/dev/null || true; max_len=524288 ;;
    sdf) cp robots/sdf/*.sdf "$seeds"/; max_len=65536 ;;
    mjcf) cp robots/mjcf/*.xml fuzz/seeds/mjcf/* "$seeds"/; max_len=65536 ;;
    expression) cp fuzz/seeds/expression/* "$seeds"/; max_len=2048 ;;
    log) cp fuzz/seeds/log/* "$seeds"/; max_len=8192 ;;
    *) echo "fuzz.sh: unknown target '$target' (expected yaml, urdf, sdf, mjcf, expression or log)" >&2; exit 2 ;;
  esac
  if [ -d "fuzz/regressions/$target" ]; then cp "fuzz/regressions/$target"/* "$seeds"/; fi
  # The target's dictionary and the hostile payloads of tests/data/hostile/payloads.txt, as
  # libFuzzer's entries ("..." with \xNN escapes, at most 64 bytes each).
  dict=$build/$target.dict
  { cat "fuzz/$target.dict"; python3 - tests/data/hostile/payloads.txt <<'PY'
import sys
for line in open(sys.argv[1], encoding="utf-8"):
    # C's escapes and \uXXXX; a code point beyond a byte in UTF-8.
    text = line.rstrip("\n").encode("utf-8").decode("unicode_escape")
    raw = b"".join(bytes([ord(c)]) if ord(c) < 256 else c.encode("utf-8") for c in text)
    if raw and len(raw) <= 64:
        print('"' + "".join(chr(b) if 32 <= b < 127 and b not in (34, 92) else "\\x%02x" % b for b in raw) + '"')
PY
  } >"$dict"
  log=$build/logs/$target.log
  echo "fuzz_$target: $seconds s, log $log, findings $findings/"
  # One worker in a child process (-fork=1), so a finding is kept and the run goes on; bounded
  # time and memory per input so that a hang or a blow-up is a finding, not a stuck run.
  "$build/fuzz/fuzz_$target" "$corpus" "$seeds" -fork=1 -ignore_crashes=1 -ignore_timeouts=1 -ignore_ooms=1 \
    -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -max_len="$max_len" \
    -dict="$dict" -artifact_prefix="$findings/" -print_final_stats=1 > "$log" 2>&1 || true
  grep -E '^#[0-9]+: cov' "$log" | tail -1 || tail -3 "$log"
  echo "findings: $(find "$findings" -type f | wc -l)"
done
