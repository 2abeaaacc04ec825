#!/usr/bin/env bash
# Installs what is missing, builds with warnings as errors, and runs every test; then the
# tests that exercise memory again in an AddressSanitizer + UndefinedBehaviorSanitizer build,
# and each libFuzzer target for 5 s. Set MANIP_SKIP_SANITIZERS=1 or
# MANIP_SKIP_FUZZ=1 to skip those passes. Each stage's time goes to stderr.
set -euo pipefail
cd "$(dirname "$0")/.."
stage() { echo "run-tests: $1 done at ${SECONDS} s" >&2; }
./scripts/install-deps.sh
stage "installing"
jobs=$(nproc)

cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release -DMANIP_WERROR=ON >/dev/null
cmake --build build -j "$jobs"
stage "release build"
ctest --test-dir build --output-on-failure -j "$jobs"
stage "release tests"

if [ "${MANIP_SKIP_SANITIZERS:-0}" != 1 ]; then
  # Optimised, so the planners and the simulator run at a useful speed under the sanitizers.
  # Line tables only (-g1): the sanitizers' reports name the lines, at a fraction of full
  # debug information's build time.
  cmake -S . -B build-asan -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DMANIP_WERROR=ON \
    -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O2 -g1 -DNDEBUG" \
    -DMANIP_SANITIZE=ON -DMANIP_BUILD_BENCHMARKS=OFF >/dev/null
  cmake --build build-asan -j "$jobs"
  stage "sanitizer build"
  # The tree builds no whole-program runs (tests/CMakeLists.txt: MANIP_SANITIZED). Of the rest,
  # all but the long games and moves that only repeat the plain pass: the push-aside-and-back
  # run, the nudge past a crowded row, and the games read from the camera (the laid-out one,
  # the chains of pushes, the corners reached by a set-down or a nudge), which take minutes
  # there and whose planning budgets, seconds, would decide their course. Their planner,
  # collision, relocation, camera, shift and simulator code runs sanitized in the other tests.
  ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1 \
    LSAN_OPTIONS="suppressions=$PWD/tests/sanitizers/lsan.supp" \
    ctest --test-dir build-asan --output-on-failure -j "$jobs" \
    -E "RestorePutsTheBlockerBack|LaidOutGameReadFromTheCamera|AFarSquareIsFilledByAChainOfPushes|AChainGoesOn|AWalledInCornerIsReached|FilledAfterANudge|ReachedByNudgingAPiece"
  stage "sanitizer tests"
fi

# Each fuzz target for a few seconds (scripts/fuzz.sh, its own clang tree; longer runs by hand).
if [ "${MANIP_SKIP_FUZZ:-0}" != 1 ]; then
  ./scripts/fuzz.sh 5
  stage "fuzzing"
fi
