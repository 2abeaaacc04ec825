#!/usr/bin/env bash
# scripts/bench-campaign.sh against one unsharded manip-bench with the same arguments: three
# local shards (GNU parallel), and a Slurm job array (its tasks run here one by one, then
# --merge-only), each make exactly the unsharded runs: the same planner configs, scenarios and
# seeds in the merged Planner Arena database and runs.tsv, the same measurements for the
# native planner (deterministic given the seed), the same rows in the merged results.md.
set -euo pipefail
bench="$1"; source_dir="$2"
campaign="$source_dir/scripts/bench-campaign.sh"
work=$(mktemp -d); trap 'rm -rf "$work"' EXIT
mkdir "$work/scenarios"
cp "$source_dir/benchmarks/scenarios/square4.yaml" "$source_dir/benchmarks/scenarios/game_move2.yaml" "$work/scenarios/"
args=(--scenarios "$work/scenarios" --planners 'native,ompl{planner: RRTConnect}' --runs 2 --time-limit 10)

"$bench" "${args[@]}" --out "$work/whole" > /dev/null 2>&1
ompl_benchmark_statistics "$work/whole/ompl.log" -d "$work/whole.db" > /dev/null

compare() {  # compare FOLDER: its merged results against the unsharded run's
  python3 - "$work/whole" "$work/whole.db" "$1" "$1/benchmark.db" <<'PY'
import csv, sqlite3, sys
whole, whole_db, merged, merged_db = sys.argv[1:]

def db_runs(path):  # plannerConfig -> sorted (scenario, seed) of its runs
    db = sqlite3.connect(path)
    runs = {}
    for name, scenario, seed in db.execute(
            "select p.name, r.scenario, r.seed from runs r join plannerConfigs p on r.plannerid = p.id"):
        runs.setdefault(name, []).append((scenario, seed))
    return {name: sorted(list) for name, list in runs.items()}

def tsv_runs(folder):
    with open(folder + "/runs.tsv") as f:
        return {(r["planner"], r["scenario"], r["seed"]): r for r in csv.DictReader(f, delimiter="\t")}

def table_rows(folder):  # (planner, scenario) -> solved column of results.md
    rows = {}
    for line in open(folder + "/results.md"):
        cells = [c.strip() for c in line.strip().strip("|").split("|")]
        if len(cells) == 5 and cells[0] not in ("planner", "---"):
            rows[(cells[0], cells[1])] = cells[4]
    return rows

a, b = db_runs(whole_db), db_runs(merged_db)
assert a == b, (a, b)
assert sorted(a) == ["manip_native_sat2d", "manip_ompl{planner: RRTConnect}_sat2d"], sorted(a)
assert all(len(runs) == 4 for runs in a.values()), a
a, b = tsv_runs(whole), tsv_runs(merged)
assert sorted(a) == sorted(b), (sorted(a), sorted(b))
for key, run in a.items():
    if key[0].startswith("native/"):
        same = ("solved", "iterations", "collision_checks", "joint_length", "tool_length")
        assert all(run[f] == b[key][f] for f in same), (key, run, b[key])
a, b = table_rows(whole), table_rows(merged)
assert sorted(a) == sorted(b), (sorted(a), sorted(b))
assert all(a[k] == b[k] for k in a if k[0].startswith("native/")), (a, b)
print("ok:", merged, "holds the", sum(1 for _ in a), "rows and the runs of the unsharded run")
PY
}

# Three local shards, two at a time.
"$campaign" --shards 3 --jobs 2 --bench "$bench" --out "$work/local" -- "${args[@]}" > "$work/local.txt"
grep -q "re-check failures: 0 of 8 runs" "$work/local.txt"
for i in 1 2 3; do grep -q "re-check failures: 0 of [0-9] runs" "$work/local/shard-$i/table.txt"; done
compare "$work/local"

# A Slurm array: a stand-in sbatch records the submission; the tasks then run here.
mkdir "$work/bin"
printf '#!/bin/sh\necho "$@" > "%s/submitted"\necho "Submitted batch job 42"\n' "$work" > "$work/bin/sbatch"
chmod +x "$work/bin/sbatch"
PATH="$work/bin:$PATH" "$campaign" --slurm --shards 3 --bench "$bench" --out "$work/slurm" -- "${args[@]}" 2> "$work/slurm.txt"
grep -q "^#SBATCH --array=1-3$" "$work/slurm/campaign.sbatch"
grep -q "campaign.sbatch" "$work/submitted"
grep -q -- "--merge-only --shards 3" "$work/slurm.txt"
for i in 1 2 3; do SLURM_ARRAY_TASK_ID=$i bash "$work/slurm/campaign.sbatch" > /dev/null 2>&1; done
"$campaign" --merge-only --shards 3 --bench "$bench" --out "$work/slurm" > /dev/null
compare "$work/slurm"
# Without sbatch the campaign is written, not submitted, and the script says how to go on.
if ! command -v sbatch > /dev/null; then
  "$campaign" --slurm --shards 2 --bench "$bench" --out "$work/nosbatch" -- "${args[@]}" 2> "$work/nosbatch.txt"
  grep -q "sbatch not found" "$work/nosbatch.txt"
  grep -q "sbatch $work/nosbatch/campaign.sbatch" "$work/nosbatch.txt"
fi
# A missing shard stops the merge.
rm "$work/slurm/shard-2/runs.tsv"
status=0
"$campaign" --merge-only --shards 3 --bench "$bench" --out "$work/slurm" 2> "$work/missing.txt" || status=$?
[ "$status" -eq 2 ] && grep -q "no results from shard-2" "$work/missing.txt"
echo "ok: sharded campaigns make the unsharded runs"
