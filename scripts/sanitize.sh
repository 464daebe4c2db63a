#!/usr/bin/env bash
# The second CI configuration: the test suite under AddressSanitizer (with
# LeakSanitizer) and UndefinedBehaviorSanitizer. Builds ./build-asan (GCC,
# RelWithDebInfo, ISOMESH_SANITIZE=address,undefined, no benchmarks) and runs
# ctest there; any sanitizer report fails the test it happens in.
#
#   scripts/sanitize.sh [ctest arguments...]
#
# -O1 with line tables only: half the compile time of -O2 -g (measured on a
# test file: 10.7 s against 23 s) with stack traces that still name lines.
#
# Tests labelled "heavy" (tests/CMakeLists.txt) run in full in the normal
# suite; here on a bounded subset of their cases (ISOMESH_HEAVY_STRIDE).
set -euo pipefail
cd "$(dirname "$0")/.."
build=build-asan

launcher=()
if command -v ccache >/dev/null; then
  launcher=(-DCMAKE_C_COMPILER_LAUNCHER=ccache -DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
  export CCACHE_BASEDIR="${CCACHE_BASEDIR:-$PWD}"
fi
generator=()
command -v ninja >/dev/null && generator=(-G Ninja)
if [[ ! -f $build/CMakeCache.txt ]]; then
  cmake -S . -B "$build" "${generator[@]}" "${launcher[@]}" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DCMAKE_C_FLAGS_RELWITHDEBINFO="-O1 -g1 -DNDEBUG" -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1 -DNDEBUG" \
    -DISOMESH_SANITIZE=address,undefined -DISOMESH_BUILD_BENCH=OFF -DISOMESH_BUILD_PYTHON=OFF
fi
cmake --build "$build" -j "$(nproc)"

# allocator_may_return_null with a cap: a damaged file's absurd size claim
# fails as bad_alloc, as it does without ASan, instead of aborting the test.
export ASAN_OPTIONS="detect_leaks=1:strict_string_checks=1:check_initialization_order=1:max_allocation_size_mb=2048:allocator_may_return_null=1"
export LSAN_OPTIONS="suppressions=$PWD/scripts/lsan.supp:print_suppressions=0"
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1"
status=0
ctest --test-dir "$build" --output-on-failure -j "$(nproc)" -LE heavy "$@" || status=1
# The heavy tests on every 4th of their cases (ASan makes each case of the
# damaged-VDB test cost a fork and gigabyte allocations: 8 min for all).
ISOMESH_HEAVY_STRIDE=4 ctest --test-dir "$build" --output-on-failure -j "$(nproc)" -L heavy "$@" || status=1
exit $status
