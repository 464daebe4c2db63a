#!/usr/bin/env bash
# Fuzzes every parser the project writes itself (tests/io/fuzz/fuzz_targets.h)
# with libFuzzer: builds the targets with clang under AddressSanitizer and
# UndefinedBehaviorSanitizer in ./build-fuzz, runs each for SECONDS (default
# 60; two at a time on two cores), and fails if any crashed, leaked, hung
# (> 10 s on one input) or ran out of memory. The inputs that did are copied
# to tests/io/fuzz_regressions/<target>/, where the normal test suite replays
# them (FuzzInputs.*): commit them with the fix.
#
#   scripts/fuzz.sh [SECONDS]
#
# Each target starts from its seeds (tests/io/fuzz_seeds/<target>/, tiny
# files made for this) and the kept regressions; the corpus it grows stays
# in build-fuzz/fuzz/corpus/<target>/ for the next run.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-60}
build=build-fuzz

launcher=()
if command -v ccache >/dev/null; then
  launcher=(-DCMAKE_C_COMPILER_LAUNCHER=ccache -DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
  export CCACHE_BASEDIR="${CCACHE_BASEDIR:-$PWD}"
fi
generator=()
command -v ninja >/dev/null && generator=(-G Ninja)
if [[ ! -f $build/CMakeCache.txt ]]; then
  cmake -S . -B "$build" "${generator[@]}" "${launcher[@]}" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ \
    -DISOMESH_SANITIZE=address,undefined -DISOMESH_BUILD_FUZZERS=ON \
    -DISOMESH_BUILD_TESTS=OFF -DISOMESH_BUILD_BENCH=OFF -DISOMESH_BUILD_PYTHON=OFF
fi
cmake --build "$build" -j "$(nproc)" --target fuzzers

mapfile -t targets < "$build/tests/io/fuzz/fuzz_targets.txt"
# Leaks are bugs here too, except those inside third-party readers listed,
# with their reasons, in scripts/lsan.supp.
export ASAN_OPTIONS="detect_leaks=1:allocator_may_return_null=1"
export LSAN_OPTIONS="suppressions=$PWD/scripts/lsan.supp:print_suppressions=0"
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1"

run_target() {
  local t=$1
  local corpus=$build/fuzz/corpus/$t artifacts=$build/fuzz/artifacts/$t log=$build/fuzz/logs/$t.log
  rm -rf "$artifacts"
  mkdir -p "$corpus" "$artifacts" "$(dirname "$log")"
  local inputs=("$corpus" "tests/io/fuzz_seeds/$t")
  [[ -d tests/io/fuzz_regressions/$t ]] && inputs+=("tests/io/fuzz_regressions/$t")
  "$build/tests/io/fuzz/fuzz_$t" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -max_len=4096 \
    -print_final_stats=1 -artifact_prefix="$artifacts/" "${inputs[@]}" >"$log" 2>&1
}

# Two targets at a time (or as many as there are cores).
mkdir -p "$build/fuzz/logs"
for t in "${targets[@]}"; do
  [[ -d tests/io/fuzz_seeds/$t ]] || { echo "fuzz: no seeds in tests/io/fuzz_seeds/$t" >&2; exit 1; }
  while (($(jobs -rp | wc -l) >= $(nproc))); do wait -n || true; done
  echo "fuzz: $t for ${seconds} s"
  rm -f "$build/fuzz/logs/$t.rc"
  (
    set +e
    run_target "$t"
    echo $? >"$build/fuzz/logs/$t.rc"
  ) &
done
wait
failed=()
for t in "${targets[@]}"; do
  [[ $(cat "$build/fuzz/logs/$t.rc" 2>/dev/null) == 0 ]] || failed+=("$t")
done

for t in "${targets[@]}"; do
  log=$build/fuzz/logs/$t.log
  runs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | grep -o '[0-9]*$' || echo "?")
  echo "fuzz: $t: $runs inputs, corpus $(ls "$build/fuzz/corpus/$t" | wc -l) files"
done
if ((${#failed[@]})); then
  for t in "${failed[@]}"; do
    mkdir -p "tests/io/fuzz_regressions/$t"
    found=$(find "$build/fuzz/artifacts/$t" -type f)
    [[ -n $found ]] && cp $found "tests/io/fuzz_regressions/$t/"
    echo "fuzz: $t FAILED; inputs kept in tests/io/fuzz_regressions/$t/:" >&2
    for f in $found; do echo "  $(basename "$f")" >&2; done
    grep -m1 -B2 -A25 -E 'ERROR: |runtime error|==ERROR|Timeout|out-of-memory|malloc limit' \
      "$build/fuzz/logs/$t.log" >&2 || tail -40 "$build/fuzz/logs/$t.log" >&2
  done
  exit 1
fi
echo "fuzz: every target ran ${seconds} s without a crash"
