#!/usr/bin/env bash
# One-step set-up for a fresh Debian 12 machine: installs the missing Debian packages, builds,
# then either runs the default scene (`run`) or the whole test suite (`test`).
#
#   bash tools/setup.sh run     # install, build, simulate scenes/sedov.toml into runs/sedov/
#   bash tools/setup.sh test    # install, build, run every test (ctest)
#   bash tools/setup.sh sanitize  # install, then a second build with AddressSanitizer and
#                                 # UndefinedBehaviorSanitizer; run the unit and stability tests
#
# Environment: BUILD_DIR (default build), SANITIZE_BUILD_DIR (default build-sanitize),
# JOBS (default: number of cores).
set -euo pipefail

mode=${1:-run}
here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$here"
build_dir=${BUILD_DIR:-build}
jobs=${JOBS:-$(nproc 2>/dev/null || echo 2)}

# Every package the project needs, from Debian 12 (bookworm).
packages=(
  build-essential cmake git pkg-config
  libeigen3-dev catch2 libtomlplusplus-dev libcli11-dev libbenchmark-dev
  libosmesa6-dev libpng-dev libfreetype-dev fonts-dejavu-core
  libhdf5-dev
)

missing=()
for p in "${packages[@]}"; do
  status=$(dpkg-query -W -f='${Status}' "$p" 2>/dev/null || true)
  [[ "$status" == "install ok installed" ]] || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "setup: installing ${missing[*]}"
  if [[ $(id -u) -eq 0 ]]; then
    sudo_cmd=()
  elif command -v sudo >/dev/null; then
    sudo_cmd=(sudo)
  else
    echo "setup: not root and no sudo; as root run:" >&2
    echo "  apt-get update && apt-get install -y --no-install-recommends ${missing[*]}" >&2
    exit 1
  fi
  "${sudo_cmd[@]}" apt-get update -qq
  DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

if [[ "$mode" == sanitize ]]; then
  # A separate build: instrumented code is 2-3x slower and must not be the one users run.
  # RelWithDebInfo keeps line numbers in the reports; only the unit and stability test
  # executables are built (no renderer, no blast command), which is what the pass runs.
  sanitize_dir=${SANITIZE_BUILD_DIR:-build-sanitize}
  cmake -S . -B "$sanitize_dir" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DBLAST_SANITIZE=ON \
        -DBLAST_BUILD_BENCHMARKS=OFF
  cmake --build "$sanitize_dir" -j "$jobs" --target unit_and_stability_tests
  # Any report fails the test: UBSan stops at the first one instead of printing and going on.
  export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=0:strict_string_checks=1}
  export UBSAN_OPTIONS=${UBSAN_OPTIONS:-halt_on_error=1:print_stacktrace=1}
  ctest --test-dir "$sanitize_dir" --output-on-failure -j "$jobs" --timeout 900 \
        -L '^(unit|stability)$'
  exit 0
fi

cmake -S . -B "$build_dir" -DCMAKE_BUILD_TYPE=Release
cmake --build "$build_dir" -j "$jobs"

case "$mode" in
  run)
    "$build_dir/tools/blast" run scenes/sedov.toml
    ;;
  test)
    ctest --test-dir "$build_dir" --output-on-failure -j "$jobs" --timeout 900
    ;;
  *)
    echo "usage: bash tools/setup.sh run|test|sanitize" >&2
    exit 2
    ;;
esac
