#!/usr/bin/env bash
# Bad planner and collision world names and bad parameters on manip-bench's command line: the
# loader's message (what, and where in the item), exit status 2, and no run started.
set -euo pipefail
bench="$1"; source_dir="$2"
work=$(mktemp -d); trap 'rm -rf "$work"' EXIT
# One quick scenario, should a check let a benchmark start.
cp "$source_dir/benchmarks/scenarios/square4.yaml" "$work/"
failures=0
# expect_error MESSAGE ARGS...: manip-bench ARGS exits 2 and its stderr holds MESSAGE.
expect_error() {
  local message="$1"; shift
  local status=0 output
  output=$("$bench" "$@" 2>&1) || status=$?
  if [ "$status" -ne 2 ] || ! grep -qF -- "$message" <<< "$output"; then
    echo "FAILED: manip-bench $* exited $status, expected 2 and: $message"
    echo "$output" | sed 's/^/    /'
    failures=$((failures + 1))
  fi
}
expect_run_error() {
  local message="$1"; shift
  expect_error "$message" --scenarios "$work" --runs 1 --time-limit 2 "$@"
}
expect_run_error "--planners 'my_plannr':1:1: planner: no planner plugin named 'my_plannr'." --planners native,my_plannr
expect_run_error "planner plugins found:" --planners my_plannr
expect_run_error "--planners 'sat2d_collision':1:1: planner: plugin 'sat2d_collision' has role 'collision_world', not 'planner'" --planners sat2d_collision
expect_run_error "--planners 'ompl{planner: BiTRRT, range: 0.3}':1:23: planner 'ompl': unknown parameter 'range'" --planners 'ompl{planner: BiTRRT, range: 0.3}'
expect_run_error "--planners 'ompl{parameters: {rang: 2}}':1:19: OMPL RRTConnect has no parameter 'rang'" --planners 'ompl{parameters: {rang: 2}}'
expect_run_error "--planners 'ompl{planner: Nope}':1:6: planner 'ompl': unknown OMPL planner 'Nope'" --planners 'ompl{planner: Nope}'
expect_run_error "--planners 'ompl{planner: BiTRRT':1:" --planners 'ompl{planner: BiTRRT'
expect_run_error "invalid YAML" --planners 'ompl{planner: [BiTRRT}'
expect_run_error "recursive aliases are not allowed" --planners 'ompl{&a [*a]}'
expect_run_error "--planners 'ompl[1]':1:1: planner: no planner plugin named 'ompl[1]'" --planners 'ompl[1]'
expect_run_error "--planners 'native{step: 1}':1:8: planner 'rrt_connect': unknown parameter 'step'" --planners 'native{step: 1}'
expect_run_error "--planners 'ompl:':1:6: a name is missing here" --planners 'ompl:'
expect_run_error "--collision 'sat3d':1:1: collision_world: no collision_world plugin named 'sat3d'." --collision sat2d,sat3d
expect_run_error "--collision 'bullet{margin: 1}':1:8: collision_world 'bullet_collision': unknown parameter 'margin'" --collision 'bullet{margin: 1}'
expect_run_error "--planners: 'native' is listed twice" --planners native,native
expect_run_error "no_such_config.yaml: no such file" --config "$source_dir/no_such_config.yaml"
expect_error "runs.tsv: cannot open" --merge "$work" --out "$work/merged"
expect_error "--merge takes only --out, not --planners" --merge "$work" --planners native
[ "$failures" -eq 0 ] || { echo "$failures of the error checks failed"; exit 1; }
echo "ok: every bad name and parameter was refused with its message"
