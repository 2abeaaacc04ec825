#!/usr/bin/env bash
# Installs what is missing, builds with warnings as errors, and runs every test; then the
# same tests again in an AddressSanitizer + UndefinedBehaviorSanitizer build.
# Then each libFuzzer target for 5 s. Set MANIP_SKIP_SANITIZERS=1 or MANIP_SKIP_FUZZ=1 to skip
# those passes.
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/install-deps.sh
jobs=$(nproc)

cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release -DMANIP_WERROR=ON >/dev/null
cmake --build build -j "$jobs"
ctest --test-dir build --output-on-failure -j "$jobs"

if [ "${MANIP_SKIP_SANITIZERS:-0}" != 1 ]; then
  # Optimised, so the planners and the simulator run at a useful speed under the sanitizers.
  # Line tables only (-g1): the sanitizers' reports name the lines, at a fraction of full
  # debug information's build time.
  cmake -S . -B build-asan -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DMANIP_WERROR=ON \
    -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O2 -g1 -DNDEBUG" \
    -DMANIP_SANITIZE=ON -DMANIP_BUILD_BENCHMARKS=OFF >/dev/null
  cmake --build build-asan -j "$jobs"
  # All but the push-aside-and-back run, the nudge past a crowded row (26 s in Release, its
  # set-downs time out under the sanitizers) and the long games read from the camera (the
  # laid-out one, the chains of pushes, and the corners reached by a set-down or a nudge),
  # which take minutes there; their planner, collision,
  # relocation, camera, shift and simulator code runs sanitized in the other tests. The chain
  # games also pin one game's course, and the app's planning budgets are seconds: several
  # times slower, a search times out and the game takes another (valid) course. The arm family
  # (reference planner against the product on random arms) runs its planners' code sanitized
  # in test_reference_planner and the planner tests; under the sanitizers its time limits
  # would decide what it compares.
  ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1 \
    LSAN_OPTIONS="suppressions=$PWD/tests/sanitizers/lsan.supp" \
    ctest --test-dir build-asan --output-on-failure -j "$jobs" \
    -E "RestorePutsTheBlockerBack|LaidOutGameReadFromTheCamera|AFarSquareIsFilledByAChainOfPushes|AChainGoesOn|AWalledInCornerIsReached|FilledAfterANudge|ReachedByNudgingAPiece|ArmFamily"
fi

# Each fuzz target for a few seconds (scripts/fuzz.sh; longer runs by hand).
if [ "${MANIP_SKIP_FUZZ:-0}" != 1 ]; then
  ./scripts/fuzz.sh 5
fi
