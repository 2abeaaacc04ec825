#!/usr/bin/env bash
# A manip-bench campaign in N shards (manip-bench --shard i/N): on this machine's cores or on
# several machines over ssh with GNU parallel, or as a Slurm job array; then the shards merged
# into DIR/benchmark.db (Planner Arena, through ompl_benchmark_statistics) and DIR/results.md,
# DIR/plot.svg and DIR/runs.tsv computed from all runs (manip-bench --merge). The shards make
# exactly the runs, with the same seeds, of one unsharded manip-bench with the same arguments.
set -euo pipefail

usage() {
  cat <<EOF
usage: $(basename "$0") --shards N [--jobs J] [--sshlogin HOSTS | --slurm] [--bench PATH]
                        --out DIR -- MANIP_BENCH_ARGS
       $(basename "$0") --merge-only --shards N [--bench PATH] --out DIR

  --shards N      split the runs into N shards (manip-bench --shard i/N)
  --jobs J        shards run at once on each machine (default: one per core)
  --sshlogin H    run the shards on these hosts: GNU parallel's --sshlogin ('host1,8/host2'; ':'
                  is this machine). Every host needs the same build at the same path, this same
                  working folder, and rsync; each shard's folder is copied back into DIR.
  --slurm         write DIR/campaign.sbatch (a job array of N tasks) and submit it with sbatch
                  if there is one; when the array has finished, merge with --merge-only
  --merge-only    only merge DIR/shard-1 .. DIR/shard-N
  --bench PATH    the manip-bench to run (default: the one beside this script, then
                  build/bin/manip-bench of this source tree, then the one on PATH)
  --out DIR       the campaign's folder: shard-I/ for each shard, then the merged files

MANIP_BENCH_ARGS are manip-bench's own options but --shard, --out and --merge, e.g.
  $(basename "$0") --shards 4 --out campaign -- --runs 20 --planners native,ompl:RRTConnect
EOF
}

die() {
  echo "$(basename "$0"): $*" >&2
  exit 2
}

shards="" jobs="" hosts="" slurm=0 merge_only=0 bench="" out=""
while [ $# -gt 0 ]; do
  case "$1" in
    --shards) shards="${2:-}"; shift 2 || die "--shards needs a number" ;;
    --jobs) jobs="${2:-}"; shift 2 || die "--jobs needs a number" ;;
    --sshlogin) hosts="${2:-}"; shift 2 || die "--sshlogin needs hosts" ;;
    --slurm) slurm=1; shift ;;
    --merge-only) merge_only=1; shift ;;
    --bench) bench="${2:-}"; shift 2 || die "--bench needs a path" ;;
    --out) out="${2:-}"; shift 2 || die "--out needs a folder" ;;
    -h | --help) usage; exit 0 ;;
    --) shift; break ;;
    *) usage >&2; die "unknown option '$1' (manip-bench's own options go after --)" ;;
  esac
done
bench_args=("$@")

[[ "$shards" =~ ^[1-9][0-9]*$ ]] || { usage >&2; die "--shards N is required (N >= 1)"; }
[ -n "$out" ] || { usage >&2; die "--out DIR is required"; }
[ -z "$jobs" ] || [[ "$jobs" =~ ^[1-9][0-9]*$ ]] || die "--jobs must be a number >= 1"
[ -z "$hosts" ] || [ "$slurm" = 0 ] || die "--sshlogin and --slurm exclude each other"
for arg in "${bench_args[@]}"; do
  case "$arg" in
    --shard | --shard=* | --out | --out=* | --merge | --merge=*)
      die "'$arg' is set by the campaign: leave it out of MANIP_BENCH_ARGS" ;;
  esac
done

here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
if [ -z "$bench" ]; then
  for candidate in "$here/manip-bench" "$here/../build/bin/manip-bench" \
    "$(command -v manip-bench || true)"; do
    if [ -n "$candidate" ] && [ -x "$candidate" ]; then bench="$candidate" && break; fi
  done
  [ -n "$bench" ] || die "no manip-bench found: build it or give --bench PATH"
fi
[ -x "$bench" ] || die "--bench $bench is not an executable"
# Absolute paths: the shards may run elsewhere (ssh hosts, Slurm nodes) in another folder.
bench=$(realpath "$bench")
out=$(realpath -m "$out")

merge() {
  command -v ompl_benchmark_statistics > /dev/null ||
    die "ompl_benchmark_statistics not found (Debian package ompl-demos)"
  local folders=() logs=() missing=()
  for i in $(seq 1 "$shards"); do
    folders+=("$out/shard-$i")
    logs+=("$out/shard-$i/ompl.log")
    [ -f "$out/shard-$i/runs.tsv" ] && [ -f "$out/shard-$i/ompl.log" ] || missing+=("shard-$i")
  done
  [ ${#missing[@]} -eq 0 ] || die "no results from ${missing[*]} in $out (see the shards' output)"
  rm -f "$out/benchmark.db"  # ompl_benchmark_statistics adds to an existing database
  ompl_benchmark_statistics "${logs[@]}" -d "$out/benchmark.db" > "$out/ompl_statistics.txt"
  "$bench" --merge "${folders[@]}" --out "$out"
  echo "$(basename "$0"): $shards shards merged into $out/benchmark.db, results.md, plot.svg" >&2
}

if [ "$merge_only" = 1 ]; then
  merge
  exit
fi
mkdir -p "$out"
rm -rf "$out"/shard-*  # an earlier campaign's shard must not pass for one of this one

if [ "$slurm" = 1 ]; then
  script="$out/campaign.sbatch"
  {
    echo "#!/usr/bin/env bash"
    echo "#SBATCH --job-name=manip-bench"
    echo "#SBATCH --array=1-$shards"
    echo "#SBATCH --cpus-per-task=1"
    echo "#SBATCH --output=$out/shard-%a.txt"
    echo "set -euo pipefail"
    echo "cd $(printf '%q' "$PWD")"
    [ -z "${MANIP_PLUGIN_PATH:-}" ] || echo "export MANIP_PLUGIN_PATH=$(printf '%q' "$MANIP_PLUGIN_PATH")"
    echo "exec $(printf '%q ' "$bench" "${bench_args[@]}")--shard \"\$SLURM_ARRAY_TASK_ID/$shards\" \\"
    echo "  --out $(printf '%q' "$out")/shard-\"\$SLURM_ARRAY_TASK_ID\""
  } > "$script"
  merge_command="$0 --merge-only --shards $shards --bench $(printf '%q' "$bench") --out $(printf '%q' "$out")"
  if command -v sbatch > /dev/null; then
    sbatch "$script"
    echo "$(basename "$0"): submitted $script; when the array has finished, merge with:" >&2
  else
    echo "$(basename "$0"): sbatch not found: wrote $script but submitted nothing." >&2
    echo "  Submit it on the cluster:  sbatch $script" >&2
    echo "  When the array has finished, merge with:" >&2
  fi
  echo "  $merge_command" >&2
  exit 0
fi

command -v parallel > /dev/null ||
  die "GNU parallel not found: install it (Debian package parallel) or use --slurm"
# The command line for one shard ({} is its number), quoted here: GNU parallel hands it to a
# shell, locally or on a host, and %q also keeps parallel's replacement strings out of the
# arguments (a planner's parameters are in braces).
q_out=$(printf '%q' "$out")
command="mkdir -p $q_out/shard-{} && $(printf '%q ' "$bench" "${bench_args[@]}")"
command+="--shard {}/$shards --out $q_out/shard-{} > $q_out/shard-{}/table.txt"
options=(--line-buffer --tagstring "shard {}/$shards" --workdir "$PWD")
[ -z "$jobs" ] || options+=(--jobs "$jobs")
if [ -n "$hosts" ]; then
  options+=(--sshlogin "$hosts" --return "$out/shard-{}")
  [ -z "${MANIP_PLUGIN_PATH:-}" ] || options+=(--env MANIP_PLUGIN_PATH)
fi
status=0
parallel "${options[@]}" "$command" ::: $(seq 1 "$shards") || status=$?
# A shard whose paths failed the re-check (exit 1) still has results: merge, then report it.
merge || exit
exit "$status"
