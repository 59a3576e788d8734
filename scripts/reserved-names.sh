#!/usr/bin/env bash
# Writes generator/description/platform_names.inc: the names that the headers the emitted code
# includes already take, on this machine's compilers (g++ and clang++, Debian's glibc, libstdc++
# and Eigen), which a name in a description must not take (description/names.cpp):
#   - every object-like macro (a parameter called errno or M_PI would be replaced by its value),
#     C++ (Eigen/Core, cmath, cstring, limits; C++17 and GNU++17) and C (math.h; C99, GNU11);
#   - every name declared in the global namespace of the C++ header's includes (a robot called
#     sin or time would make the header's namespace clash with a function).
# Names beginning with '_' are left out: the identifier rule refuses them all.
#   scripts/reserved-names.sh        rewrite the file; review the diff and commit it
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh build test
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
printf '#include <Eigen/Core>\n#include <cmath>\n#include <cstring>\n#include <limits>\n' >"$tmp/header.cpp"
printf '#include <math.h>\n' >"$tmp/header.c"
{
  for std in c++17 gnu++17; do
    g++ -std=$std -I/usr/include/eigen3 -dM -E "$tmp/header.cpp"
    clang++ -std=$std -I/usr/include/eigen3 -dM -E "$tmp/header.cpp"
  done
  for std in c99 gnu11; do gcc -std=$std -dM -E "$tmp/header.c"; clang -std=$std -dM -E "$tmp/header.c"; done
} | awk '$1 == "#define" && $2 !~ /\(/ && $2 !~ /^_/ { print $2 }' | LC_ALL=C sort -u >"$tmp/macros"
clang++ -std=c++17 -I/usr/include/eigen3 -fsyntax-only -Xclang -ast-dump=json "$tmp/header.cpp" |
  jq -r '.inner[] | (select(.kind == "LinkageSpecDecl") | .inner[]?), select(.kind != "LinkageSpecDecl") | .name // empty' |
  grep -v '^_' | LC_ALL=C sort -u >"$tmp/globals"
quote() { awk '{ printf "    \"%s\",\n", $0 }' "$1"; }
{
  echo "// Written by scripts/reserved-names.sh; do not edit. The object-like macros and the global"
  echo "// names of the headers that emitted code includes, as g++ $(g++ -dumpversion) and clang++ $(clang++ -dumpversion) see them."
  echo "static const char* const platform_macros[] = {"
  quote "$tmp/macros"
  echo "};"
  echo "static const char* const platform_globals[] = {"
  quote "$tmp/globals"
  echo "};"
} >generator/description/platform_names.inc
echo "generator/description/platform_names.inc: $(wc -l <"$tmp/macros") macros, $(wc -l <"$tmp/globals") global names"
