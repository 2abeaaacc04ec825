#!/usr/bin/env bash
# The comparison harness end to end on two scenarios: its outputs exist, the re-check passes,
# a planner with parameters gets a row of its own named with them, a config's roles are used
# where the command line sets none, and Debian's ompl_benchmark_statistics turns its log into
# a Planner Arena database.
set -euo pipefail
bench="$1"; source_dir="$2"
work=$(mktemp -d); trap 'rm -rf "$work"' EXIT
mkdir "$work/scenarios"
cp "$source_dir/benchmarks/scenarios/square4.yaml" "$source_dir/benchmarks/scenarios/game_move2.yaml" "$work/scenarios/"
bitrrt='ompl{planner: BiTRRT, parameters: {range: 0.3}}'
"$bench" --scenarios "$work/scenarios" --planners "native,ompl:RRTConnect,$bitrrt" --collision sat2d,bullet --runs 2 --out "$work/out" > "$work/table.txt"
grep -q "re-check failures: 0 of 24 runs" "$work/table.txt"
grep -q "native/bullet" "$work/out/results.md"
# Start-up beside planning: whole `manip` processes timed, with the first scene by name.
grep -Eq "^start-up \(median of 5 whole processes\): check-config [0-9.]+ ms, plan game_move2 [0-9.]+ ms$" "$work/table.txt"
grep -q "^start-up (median of 5" "$work/out/results.md"
status=0; "$bench" --scenarios "$work/scenarios" --planners native --runs 1 --startup-runs -1 > /dev/null 2> "$work/startup.txt" || status=$?
[ "$status" -eq 2 ] || { echo "--startup-runs -1: expected exit 2, got $status"; exit 1; }
grep -q "startup-runs must be between 0 and 1000" "$work/startup.txt"
# Without a manip beside it the line says so, and the runs are still written.
mkdir "$work/alone"; cp "$bench" "$work/alone/"
"$work/alone/$(basename "$bench")" --config "$source_dir/config/handeye_sim.yaml" --scenarios "$work/scenarios" --planners native --runs 1 --out "$work/alone/out" > "$work/alone.txt"
grep -q "^start-up: not measured (cannot start .*manip: No such file or directory)$" "$work/alone.txt"
[ "$(wc -l < "$work/alone/out/runs.tsv")" -eq 3 ]
grep -qF "| $bitrrt/sat2d | ALL |" "$work/out/results.md"
grep -qF "| $bitrrt/bullet | square4 |" "$work/out/results.md"
python3 -c 'import sys, xml.dom.minidom; xml.dom.minidom.parse(sys.argv[1])' "$work/out/plot.svg"
[ "$(wc -l < "$work/out/runs.tsv")" -eq 25 ]  # a header and one line a run
# Without --collision the config's collision world plays (this one's is Bullet).
"$bench" --config "$source_dir/tests/config/handeye_bullet_rrt.yaml" --scenarios "$work/scenarios" --planners native --runs 1 --startup-runs 0 > "$work/config.txt"
grep -q "^native/bullet  *ALL " "$work/config.txt"
! grep -q "sat2d" "$work/config.txt"
# A request that pushes blockers aside and back: each blocker's own phases are re-checked with
# that blocker carried, where the others then stand (a walk that attached only the request's
# object failed every such run).
mkdir "$work/relocating"
cp "$source_dir/config/scenes/blocked_centre.yaml" "$work/relocating/"
"$bench" --scenarios "$work/relocating" --planners native --collision sat2d --runs 1 --time-limit 90 --startup-runs 0 > "$work/relocating.txt"
grep -q "re-check failures: 0 of 1 runs" "$work/relocating.txt"
grep -Eq "^native/sat2d +blocked_centre .* 100%" "$work/relocating.txt"
# Two shards make the same runs as one, split in two.
"$bench" --scenarios "$work/scenarios" --planners native --runs 2 --shard 1/2 --startup-runs 0 --out "$work/s1" > /dev/null
"$bench" --scenarios "$work/scenarios" --planners native --runs 2 --shard 2/2 --out "$work/s2" > /dev/null
ompl_benchmark_statistics "$work/out/ompl.log" "$work/s1/ompl.log" "$work/s2/ompl.log" -d "$work/bench.db" > /dev/null
python3 - "$work/bench.db" "$bitrrt" <<'PY'
import sqlite3, sys
db = sqlite3.connect(sys.argv[1])
runs = db.execute("select count(*) from runs").fetchone()[0]
planners = {row[0] for row in db.execute("select name from plannerConfigs")}
assert runs == 24 + 2 + 2, runs
assert "manip_native_sat2d" in planners and "manip_ompl:RRTConnect_bullet" in planners, planners
assert "manip_" + sys.argv[2] + "_sat2d" in planners, planners
solved = db.execute("select min(solved) from runs").fetchone()[0]
assert solved == 1, solved
print("ok:", runs, "runs,", sorted(planners))
PY
