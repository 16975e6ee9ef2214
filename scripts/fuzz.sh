#!/usr/bin/env bash
# Builds the libFuzzer targets of tests/fuzz with clang (address and undefined-behaviour
# sanitizers, RRSIM_BUILD_FUZZERS) and runs each for a bounded time from a corpus seeded from the
# samples and the test data. A crash, leak, timeout or out-of-memory fails the script; its input
# is left in BUILD/artifacts/<target>/ and belongs in tests/fuzz/regressions/<target>/ (replayed
# by the normal build's fuzz.replay.<target> test) once the bug is fixed.
#
# The mutation seed is fixed (FUZZ_SEED, default 1) so that a CI run replays a prefix of the same
# search that was run longer before committing; set FUZZ_SEED=0 for a fresh random search.
#
#   scripts/fuzz.sh [BUILD_DIR] [SECONDS_PER_TARGET] [TARGET ...]   (defaults: build-fuzz, 45, all)
set -euo pipefail
cd "$(dirname "$0")/.."
# Ninja for a new build tree (a tree configured before keeps its generator): it compiles a target's
# files while the libraries it links are still being built, which make does not.
export CMAKE_GENERATOR=${CMAKE_GENERATOR:-Ninja}
build=${1:-build-fuzz}
seconds=${2:-45}
seed=${FUZZ_SEED:-1}
shift $(( $# > 2 ? 2 : $# ))
wanted=("$@")

sanitizers="-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all"
CC=clang CXX=clang++ cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_CXX_FLAGS="$sanitizers" -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1" \
  -DRRSIM_BUILD_FUZZERS=ON -DRRSIM_BUILD_TESTS=OFF -DRRSIM_BUILD_CLI=OFF -DRRSIM_BUILD_BENCHMARKS=OFF >/dev/null

# Lines "target regressions-folder seed-folder ...", written by tests/fuzz/CMakeLists.txt.
mapfile -t lines < "$build/fuzz_seeds.txt"
targets=()
for line in "${lines[@]}"; do
  read -r target _ <<< "$line"
  if [ ${#wanted[@]} -eq 0 ] || [[ " ${wanted[*]} " == *" $target "* ]]; then targets+=("$target"); fi
done
cmake --build "$build" -j2 --target "${targets[@]/#/fuzz_}"

export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=0}
export LSAN_OPTIONS=${LSAN_OPTIONS:-suppressions=$PWD/tests/lsan.supp:print_suppressions=0}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-halt_on_error=1:print_stacktrace=1}
failed=0
summary=()
for line in "${lines[@]}"; do
  read -r target seeds <<< "$line"
  [[ " ${targets[*]} " == *" $target "* ]] || continue
  corpus="$build/corpus/$target"
  artifacts="$build/artifacts/$target"
  rm -rf "$artifacts"  # this run's findings only
  mkdir -p "$corpus" "$artifacts"
  log="$build/fuzz_$target.log"
  existing=()
  for s in $seeds; do [ -d "$s" ] && existing+=("$s"); done
  echo "fuzz: $target for $seconds s, mutation seed $seed (seed inputs: ${existing[*]})"
  status=0
  "$build/fuzz/fuzz_$target" -seed="$seed" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -malloc_limit_mb=2048 \
    -print_final_stats=1 -artifact_prefix="$artifacts/" "$corpus" "${existing[@]}" >"$log" 2>&1 || status=$?
  runs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | grep -o '[0-9]*$' || echo "?")
  found=$(find "$artifacts" -type f | wc -l)
  summary+=("$target: $runs executions, exit $status, $found artifact(s) in $artifacts")
  if [ "$status" -ne 0 ] || [ "$found" -ne 0 ]; then
    failed=1
    echo "fuzz: $target FAILED (exit $status); the end of $log:"
    tail -n 40 "$log"
  fi
done
printf 'fuzz: %s\n' "${summary[@]}"
exit $failed
