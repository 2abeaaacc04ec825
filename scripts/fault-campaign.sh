#!/usr/bin/env bash
# Runs the fault campaign of tests/faults/cases.txt against a build tree: every case must end
# with its exit status and its message within 10 s. With --long, also the cases that take
# minutes: the virtual servo bus with both cores busy (scripts/ax12-under-load.sh) and each
# fuzz target for 60 s (scripts/fuzz.sh).
#   scripts/fault-campaign.sh [--long] [BUILD_DIR]     (default: build)
set -uo pipefail
cd "$(dirname "$0")/.."
long=0
if [ "${1:-}" = "--long" ]; then long=1; shift; fi
root=$PWD
BUILD=$(cd "${1:-build}" && pwd)
export BUILD
export MANIP="$BUILD/bin/manip" TICTACTOE="$BUILD/bin/tictactoe"
export CONFIG="$root/config/handeye_sim.yaml"
passed=0 failed=0
while IFS= read -r line; do
  case "$line" in '#'* | '') continue ;; esac
  expected=$(echo "${line%%|*}" | tr -d ' ')
  rest=${line#*|}
  command=${rest%|*}
  want=${rest##*|}
  want=${want# }
  WORK=$(mktemp -d)
  export WORK
  output=$(cd tests/faults && timeout 10 bash -c "$command" 2>&1)
  status=$?
  rm -rf "$WORK"
  if [ "$status" = 124 ]; then
    verdict="hang (over 10 s)"
  elif [ "$status" != "$expected" ]; then
    verdict="exit $status, expected $expected"
  elif [[ "$output" != *"$want"* ]]; then
    verdict="no '$want' in the output"
  else
    passed=$((passed + 1))
    continue
  fi
  failed=$((failed + 1))
  echo "FAIL:$command" >&2
  echo "  $verdict" >&2
  echo "$output" | head -5 | sed 's/^/  | /' >&2
done < tests/faults/cases.txt
echo "fault campaign: $passed passed, $failed failed" >&2
if [ "$long" = 1 ]; then
  ./scripts/ax12-under-load.sh || failed=$((failed + 1))
  ./scripts/fuzz.sh 60 || failed=$((failed + 1))
fi
[ "$failed" = 0 ]
