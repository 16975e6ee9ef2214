#!/usr/bin/env bash
# Builds rrsim and its tests with AddressSanitizer and UndefinedBehaviorSanitizer (gcc, -O2: the
# slowest planner tests ran 10 to 25% faster than at -O1, and the tree compiled in no more time;
# line tables only: -g1 keeps file:line in the reports and compiles in about half the time of -g;
# benchmarks off; the GoogleTest files themselves without UBSan, which doubles their compile time:
# tests/CMakeLists.txt) and runs the test suite but for the tests labelled slow (below); any
# sanitizer report fails the run.
#
#   scripts/sanitize.sh [BUILD_DIR]   (default: build-asan)
set -euo pipefail
cd "$(dirname "$0")/.."
# Ninja for a new build tree (a tree configured before keeps its generator): it compiles a target's
# files while the libraries it links are still being built, which make does not.
export CMAKE_GENERATOR=${CMAKE_GENERATOR:-Ninja}
build=${1:-build-asan}
flags="-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all"
cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_CXX_FLAGS="$flags" -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O2 -g1" \
  -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined" -DCMAKE_SHARED_LINKER_FLAGS="-fsanitize=address,undefined" \
  -DRRSIM_TEST_COMPILE_OPTIONS=-fno-sanitize=undefined -DRRSIM_BUILD_BENCHMARKS=OFF >/dev/null
cmake --build "$build" -j2
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1:strict_string_checks=1:detect_stack_use_after_return=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-halt_on_error=1:print_stacktrace=1}
export LSAN_OPTIONS=${LSAN_OPTIONS:-suppressions=$PWD/tests/lsan.supp:print_suppressions=0}
# The tests labelled slow (every assimp test model imported and modeled; the mutated meshes, which
# the mesh fuzz target covers here; the determinism test, every command run twice; the variants of
# the checker tests and the failing plan of six, tests/cli/CMakeLists.txt) run in the Release suite
# only: under ASan they would take most of the CI budget. The command-line tests drop
# stack-use-after-return detection (tests/cli/CMakeLists.txt); the unit tests keep every check.
# Three feed-check tests are left out here as well: two search 1- and 2-degree lattices of ten
# joints from several goals (110 s of the run's CPU under ASan), the same search code that
# FeedCheck's other four tests drive there, and one plans seed 1 through every attempt on every
# goal to find it stuck (50 to 75 s under ASan; PathPlanner's tests plan failing scenes there).
# And three of PathPlanner's: the test of the pull-back's last three retries, which plans five
# generated scenes through ten attempts each (4.5 s of CPU in Release) by the same code as the
# pull-back's other tests; the test of the pushes on a 25-joint arm (3 s in Release; the pushes on
# the sample scenes and seed 62 run there too); and the comparison of seed 1023's least-motion
# path with and without the shortening (two more plans through twelve attempts: 90 s under ASan;
# the three least-motion paths are shortened there by the test before it). And the checker tests'
# Python checker is not run again on the sanitizer build's paths (RRSIM_TESTS_SKIP_CHECKER,
# tests/cli/path_passes_rrcheck.py): rrsim plan still runs under the sanitizers, and the Release
# suite checks the same paths.
export RRSIM_TESTS_SKIP_CHECKER=1
ctest --test-dir "$build" --output-on-failure -j2 --timeout 900 -LE slow \
  -E '^(FeedCheck\.(LooksAgainOnAFinerLatticeBeforeItBlocks|BlockedMeansFromEveryGoalThePlannerTries|ThePlannerIsStuckWhereTheLatticeBlocks)|PathPlanner\.(PullBackLetsTheBodyLagFurtherWhereNothingElsePasses|PushesOnALongArmKeepItsLinksOnTheirSideOfTheWalls|LeastMotionPathIsShortenedByDefault))$'
