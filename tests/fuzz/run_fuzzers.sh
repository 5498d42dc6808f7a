#!/usr/bin/env bash
# Builds the libFuzzer targets (clang, ASan + UBSan) in build-fuzz/ and runs each for a while
# on a scratch copy of its corpus; new inputs stay in build-fuzz/fuzz-work/<target>/, crashes
# in build-fuzz/fuzz-work/<target>-artifacts/. See README.md here.
#
#   bash tests/fuzz/run_fuzzers.sh [seconds per target, default 300] [scene|state ...]
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
cd "$here"
seconds=${1:-300}
shift || true
targets=("${@:-scene state}")
targets=(${targets[*]})
build=${FUZZ_BUILD_DIR:-build-fuzz}
CC=clang CXX=clang++ cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DBLAST_BUILD_FUZZERS=ON -DBLAST_BUILD_TESTS=OFF -DBLAST_BUILD_BENCHMARKS=OFF \
  -DBLAST_NATIVE=OFF >/dev/null
nice -n 5 cmake --build "$build" -j "${JOBS:-2}" --target "${targets[@]/#/fuzz_}"
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-halt_on_error=1:print_stacktrace=1}
for t in "${targets[@]}"; do
  work="$build/fuzz-work/$t"
  artifacts="$build/fuzz-work/$t-artifacts"
  mkdir -p "$work" "$artifacts"
  max_len=$([[ $t == scene ]] && echo 8192 || echo 81920)
  # One worker process, restarted after a crash so that the run goes on and collects every
  # crash (HDF5 1.10 itself crashes on some corrupted files: README.md here says how to tell
  # them from ours). Each gets its dictionary.
  nice -n 5 "$build/tests/fuzz/fuzz_$t" -fork=1 -ignore_crashes=1 -ignore_timeouts=1 \
    -ignore_ooms=1 -max_total_time="$seconds" -max_len="$max_len" \
    -timeout=10 -rss_limit_mb=2048 -dict="tests/fuzz/$t.dict" \
    -artifact_prefix="$artifacts/" -print_final_stats=1 "$work" "tests/fuzz/corpus/$t"
done
