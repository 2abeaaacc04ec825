#!/usr/bin/env bash
# Fuzzes the loaders (scene, robot config with every plugin's parameters, URDF arm model) and
# the AX-12 status parser with libFuzzer under ASan + UBSan, SECONDS each (default 60), seeded
# from the repository's own files. A crash, a hang over 1 s or memory over 2 GiB stops a
# target; its input is left in build-fuzz/findings/<target>/. Put each such input under
# tests/fuzz/regressions/<target>/ once fixed: every build's tests replay them.
#   scripts/fuzz.sh [SECONDS]
# MANIP_FUZZ_BUILD=DIR uses a tree already configured with MANIP_FUZZ=ON (the CI's sanitizer
# tree, which has the tests too) instead of configuring build-fuzz.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds="${1:-60}"
./scripts/install-deps.sh
if ! command -v clang++ > /dev/null; then
  SUDO=""; [ "$(id -u)" -ne 0 ] && SUDO=sudo
  $SUDO apt-get install -y -qq --no-install-recommends clang > /dev/null
fi
build="${MANIP_FUZZ_BUILD:-build-fuzz}"
if [ -z "${MANIP_FUZZ_BUILD:-}" ]; then
  # -O1 with line tables, as libFuzzer's docs suggest: quick to build, and stack traces name
  # lines.
  CXX=clang++ cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Debug \
    -DCMAKE_CXX_FLAGS_DEBUG="-O1 -gline-tables-only" -DMANIP_FUZZ=ON -DMANIP_BUILD_TESTS=OFF \
    -DMANIP_BUILD_BENCHMARKS=OFF > /dev/null
fi
cmake --build "$build" -j "$(nproc)"

work="$build/fuzzing"
rm -rf "$work"
declare -A seeds=(
  [scene]="config/scenes benchmarks/scenarios tests/fuzz/regressions/scene"
  [config]="config tests/config tests/fuzz/regressions/config"
  [urdf]="robots tests/robots tests/fuzz/regressions/urdf"
  [ax12_parser]=""
)
failed=()
for target in scene config urdf ax12_parser; do
  corpus="$work/corpus/$target"; findings="$build/findings/$target"
  mkdir -p "$corpus" "$findings"
  for folder in ${seeds[$target]}; do
    [ -d "$folder" ] || continue
    find "$folder" -type f \( -name '*.yaml' -o -name '*.urdf' \) -exec cp {} "$corpus/" \;
  done
  echo "fuzz_$target: $seconds s" >&2
  if ! MANIP_PLUGIN_PATH="$PWD/$build/plugins_out" "$build/bin/fuzz_$target" "$corpus" \
      -max_total_time="$seconds" -timeout=1 -rss_limit_mb=2048 -print_final_stats=1 \
      -artifact_prefix="$findings/" > "$work/$target.log" 2>&1; then
    failed+=("$target")
    tail -30 "$work/$target.log" >&2
  fi
  grep -E "^stat::number_of_executed_units|^stat::new_units_added" "$work/$target.log" | \
    sed "s/^/  fuzz_$target /" >&2 || true
done
if [ ${#failed[@]} -gt 0 ]; then
  echo "fuzzing found problems in: ${failed[*]} (inputs in $build/findings/)" >&2
  exit 1
fi
echo "fuzzing: nothing found in $seconds s per target" >&2
