#!/usr/bin/env bash
# Installs the Debian packages eomgen needs for a purpose, skipping those already present.
#   scripts/install-deps.sh build|test|bench ...
set -euo pipefail

packages=(cmake ninja-build g++ pkg-config libeigen3-dev libginac-dev libcln-dev libyaml-cpp-dev liburdfdom-dev
  libtinyxml-dev libtinyxml2-dev libcli11-dev libfmt-dev libsdformat-dev libmujoco-dev)
for purpose in "$@"; do
  case "$purpose" in
    build) ;;
    # libclang-rt-14-dev: clang's sanitizer and libFuzzer runtimes (the sanitized test build, fuzz.sh)
    # texlive-latex-base, texlive-pictures: pdflatex with TikZ and pgfplots, which `eomgen report`
    # runs (it says so when they are missing) and the LaTeX tests compile with
    # poppler-utils: the report's test counts the PDF's pages with pdfinfo
    # python3-numpy, octave: the tests run the Python and the MATLAB code that `generate --lang` writes
    # chromium: the report's test loads the page of `report --html` in a headless browser, reads the
    # arm it drew and the script's errors from the DOM and takes screenshots at two times
    test) packages+=(doctest-dev clang libclang-rt-14-dev texlive-latex-base texlive-pictures poppler-utils jq python3-numpy octave
                     chromium) ;;
    bench) packages+=(libbenchmark-dev clang) ;;
    *) echo "install-deps.sh: unknown purpose '$purpose' (expected build, test or bench)" >&2; exit 2 ;;
  esac
done

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed'; then missing+=("$p"); fi
done
[ ${#missing[@]} -eq 0 ] && exit 0

sudo=()
if [ "$(id -u)" -ne 0 ]; then sudo=(sudo); fi
echo "installing: ${missing[*]}" >&2
"${sudo[@]}" apt-get update -qq
DEBIAN_FRONTEND=noninteractive "${sudo[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}" >&2
