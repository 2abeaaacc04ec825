#!/usr/bin/env bash
# The AX-12 driver's reply timing on a loaded machine (a script to run by hand, not a CI test):
# `manip run` of the sample scene on config/handeye_dynamixel.yaml against build/bin/virtual-ax12,
# RUNS times, with both cores kept busy (stress-ng --cpu 2, or two `yes` loops without it). No
# fault is injected, so every run that ends with actuator_fault is a false fault.
#
#   scripts/ax12-under-load.sh [-n RUNS] [--speed-scale S] [--time-scale T] [--timeout S]
#                              [--stress ARGS | --no-load] [--build DIR]
#
#   -n RUNS          runs (default 20)
#   --stress ARGS    the stress-ng load instead of "--cpu 2" (such as "--cpu 6" for more
#                    processes than cores, or "--cpu 2 --vm 2 --vm-bytes 256M")
#   --speed-scale S  the virtual servos move S times faster than real ones (default 1)
#   --time-scale T   the config's time_scale, < 1 runs the trajectories faster (default 1)
#   --timeout S      puts an explicit reply timeout in the config (0.02 was the old fixed one);
#                    without it the driver computes its own, as the shipped config does
#   --no-load        the same runs on an idle machine
#
# At real speed a run takes about 30 s (the planner's part is a fraction of a second). Prints one
# line a run and a summary; the output of each failed run is kept in a folder it names. Exit
# status 0 when there was no false fault, 1 when there was, 2 on bad usage or a missing build.
set -euo pipefail
cd "$(dirname "$0")/.."

runs=20 speed_scale=1 time_scale=1 timeout="" load=1 build=build stress="--cpu 2"
while [ $# -gt 0 ]; do
  case "$1" in
    -n) runs=$2; shift 2 ;;
    --speed-scale) speed_scale=$2; shift 2 ;;
    --time-scale) time_scale=$2; shift 2 ;;
    --timeout) timeout=$2; shift 2 ;;
    --stress) stress=$2; shift 2 ;;
    --no-load) load=0; shift ;;
    --build) build=$2; shift 2 ;;
    -h | --help) sed -n '2,/^set -e/p' "$0" | sed '$d' | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) echo "ax12-under-load: unknown option '$1' (see --help)" >&2; exit 2 ;;
  esac
done
for tool in manip virtual-ax12; do
  if [ ! -x "$build/bin/$tool" ]; then
    echo "ax12-under-load: $build/bin/$tool is missing: build first" >&2
    exit 2
  fi
done

work=$(mktemp -d /tmp/ax12-under-load.XXXXXX)
load_pids=() bus_pid=""
# Only the processes this script started, by their IDs.
cleanup() {
  if [ -n "$bus_pid" ]; then kill "$bus_pid" 2>/dev/null || true; fi
  for pid in "${load_pids[@]}"; do kill "$pid" 2>/dev/null || true; done
  wait 2>/dev/null || true
}
trap cleanup EXIT
trap 'exit 130' INT TERM

start_load() {
  if command -v stress-ng >/dev/null; then
    # shellcheck disable=SC2086 # the options, word by word
    stress-ng $stress --quiet &
    load_pids+=($!)
    load_name="stress-ng $stress"
  else
    for _ in 1 2; do
      yes >/dev/null &
      load_pids+=($!)
    done
    load_name="2 x yes > /dev/null (stress-ng is not installed)"
  fi
}

# The shipped config, pointed at the virtual bus's port, with the requested scales.
write_config() {
  local port=$1 extra="\n    time_scale: $time_scale"
  [ -n "$timeout" ] && extra+="\n    timeout: $timeout"
  sed -e "s#/dev/ttyUSB0#$port$extra#" -e "s#\.\./robots#$PWD/robots#" \
    config/handeye_dynamixel.yaml >"$work/config.yaml"
}

# One run; sets `result` to ok, false_fault or other (a failure that is not the actuator's:
# planning, bad input), and keeps the output of a failed run.
one_run() {
  local port_file="$work/port" out="$work/run-$1.json" err="$work/run-$1.err" status=0
  rm -f "$port_file"
  "$build/bin/virtual-ax12" "$speed_scale" >"$port_file" &
  bus_pid=$!
  for _ in $(seq 100); do [ -s "$port_file" ] && break; sleep 0.05; done
  write_config "$(head -n 1 "$port_file")"
  "$build/bin/manip" run config/scenes/move_to_centre.yaml --config "$work/config.yaml" --json \
    >"$out" 2>"$err" || status=$?
  kill "$bus_pid" 2>/dev/null || true
  wait "$bus_pid" 2>/dev/null || true
  bus_pid=""
  if [ "$status" = 0 ]; then
    rm -f "$out" "$err"
    result=ok
  elif grep -q '"actuator_fault"' "$out"; then
    result=false_fault
  else
    result="other (exit $status)"
  fi
}

load_name="none"
[ "$load" = 1 ] && start_load
echo "ax12-under-load: $runs runs, load: $load_name, speed_scale $speed_scale," \
  "time_scale $time_scale, timeout ${timeout:-computed by the driver}"
ok=0 false_faults=0 other=0
for k in $(seq "$runs"); do
  started=$EPOCHREALTIME
  one_run "$k"
  seconds=$(awk "BEGIN { print $EPOCHREALTIME - $started }")
  case "$result" in
    ok) ok=$((ok + 1)) ;;
    false_fault) false_faults=$((false_faults + 1)) ;;
    *) other=$((other + 1)) ;;
  esac
  message=""
  [ "$result" != ok ] && message=$(grep -o '"message": "[^"]*"' "$work/run-$k.json" | head -n 1)
  printf 'run %2d: %-12s %6.1f s %s\n' "$k" "$result" "$seconds" "$message"
done
echo "runs: $runs, ok: $ok, false faults: $false_faults, other failures: $other (load: $load_name)"
if [ $((false_faults + other)) -gt 0 ]; then
  echo "the output of the failed runs is in $work"
else
  rm -rf "$work"
fi
[ "$false_faults" = 0 ]
