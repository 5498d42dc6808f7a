#!/bin/sh
# Bit-for-bit check of the FVM solver against an earlier revision of it.
#
#   tools/bench/bit_check.sh [BASE_REV]      (default BASE_REV: 83079a2, the solver before tuning)
#
# Builds tools/bench/fvm_bit_check twice, in $BIT_CHECK_ROOT (default /tmp/fvm-bit-check):
#   base: a copy of the working tree in which the solver's own files (solver_files below) are
#         replaced by their BASE_REV versions (or removed where BASE_REV has none);
#   new:  a copy of the working tree as it is.
# Everything else (Riemann solvers, EOS, boundaries, run loop) is the same in both, so any
# difference comes from the solver. Runs both on 1 and 2 threads and compares the final states,
# and checks the row HLLC against hllc_flux on random states.
set -eu
base_rev=${1:-83079a2}
root=${BIT_CHECK_ROOT:-/tmp/fvm-bit-check}
src=$(git -C "$(dirname "$0")" rev-parse --show-toplevel)
solver_files="sim/fvm/ctu_solver.hpp sim/fvm/ctu_solver.cpp sim/fvm/reconstruction.hpp
  sim/fvm/ctu_rows.hpp sim/fvm/ctu_rows.cpp sim/fvm/riemann_rows.hpp sim/fvm/riemann_rows.cpp
  sim/fvm/CMakeLists.txt"

# Both trees are copies, without the renderer (not needed here), so that half-finished work
# elsewhere in the tree does not stop the check.
for tree in base new; do
  rm -rf "$root/$tree-src"
  mkdir -p "$root/$tree-src"
  (cd "$src" && tar -c --exclude='./build*' --exclude=./runs --exclude=./.git --exclude=./render .) |
    tar -x -C "$root/$tree-src"
done
for f in $solver_files; do
  if git -C "$src" cat-file -e "$base_rev:$f" 2>/dev/null; then
    git -C "$src" show "$base_rev:$f" > "$root/base-src/$f"
  else
    rm -f "$root/base-src/$f"
  fi
done

for tree in base new; do
  cmake -S "$root/$tree-src" -B "$root/build-$tree" -DCMAKE_BUILD_TYPE=Release \
    -DBLAST_BUILD_TESTS=OFF > "$root/configure-$tree.log" 2>&1
  cmake --build "$root/build-$tree" -j2 --target fvm_bit_check > "$root/build-$tree.log" 2>&1 ||
    { echo "build of the $tree tree failed: see $root/build-$tree.log"; exit 2; }
done

OMP_NUM_THREADS=2 "$root/build-base/tools/bench/fvm_bit_check" write "$root/base.bin" > /dev/null
status=0
"$root/build-new/tools/bench/fvm_bit_check" hllc || status=1
for threads in 1 2; do
  echo "new solver on $threads thread(s) vs $base_rev:"
  OMP_NUM_THREADS=$threads "$root/build-new/tools/bench/fvm_bit_check" compare "$root/base.bin" ||
    status=1
done
exit $status
