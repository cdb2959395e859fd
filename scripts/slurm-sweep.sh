#!/usr/bin/env bash
# Submits a skidpad sweep to Slurm: a job array with one shard a task, then a merge job that
# starts when every task has succeeded.
#
#   scripts/slurm-sweep.sh SHARDS OUT SCENARIO --mu LIST [other `skidpad sweep` options]
#   scripts/slurm-sweep.sh --recover OUT
#
# Task K (--array=1-SHARDS) runs `skidpad sweep SCENARIO ... --shard K/SHARDS --jobs CPUS
# --out OUT/shard-K`; the merge job runs `skidpad merge OUT/shard-1 ... OUT/shard-SHARDS --out
# OUT/merged`, which runs the bisection for mu* and writes the figures. Before submitting, the
# sweep's arguments are checked by a dry run (nothing is submitted when they are bad) and CPUS
# (default 4) against the CPUs of the partition's nodes (sinfo). The job scripts are written
# to OUT/job.sh and OUT/merge.sh with absolute paths, and every SBATCH_* variable (partition,
# time limit, ...) is kept in OUT/slurm.env, so that a rerun submits exactly the same jobs:
#   CPUS=2 SBATCH_PARTITION=short SBATCH_TIMELIMIT=1:00:00 \
#     scripts/slurm-sweep.sh 8 study scenarios/tight-circle.toml --mu 0.1:0.8:15 \
#     --controller twisting,qc3 --set simulation.duration=12
# If a task fails (or is cancelled, killed, out of time), the merge can never start: fix the
# cause, then `scripts/slurm-sweep.sh --recover OUT` resubmits the unfinished shards (each
# resumes where it stopped) and a merge that depends on them, replacing the stuck one.
# Every node must see the binary, the scenario and OUT at the same paths (README, "Slurm").
set -euo pipefail

say() { echo "slurm-sweep: $*" >&2; }
die() { say "$*"; exit 2; }
usage() { sed -n '2,24p' "$0" >&2; exit 2; }

# Submits the given shards (a list "2,5") of OUT's job.sh, then a merge depending on them,
# cancelling the merge job that waited on the earlier submission; updates OUT/slurm.env.
submit() {
  local shards=$1 array merged
  # shellcheck disable=SC1091
  source "$out/slurm.env"
  array=$(sbatch --parsable --array="$shards" "$out/job.sh")
  array=${array%%;*}
  if [ -n "${MERGE_JOB:-}" ] && squeue -h -j "$MERGE_JOB" -o %i 2>/dev/null | grep -q .; then
    say "cancelling merge job $MERGE_JOB (it waited on the failed tasks: $(squeue -h -j "$MERGE_JOB" -o %r 2>/dev/null))"
    scancel "$MERGE_JOB"
  fi
  merged=$(sbatch --parsable --dependency=afterok:"$array" "$out/merge.sh")
  merged=${merged%%;*}
  sed -i -e "/^ARRAY_JOB=/d" -e "/^MERGE_JOB=/d" "$out/slurm.env"
  printf 'ARRAY_JOB=%s\nMERGE_JOB=%s\n' "$array" "$merged" >>"$out/slurm.env"
  say "array job $array (shards $shards of $SHARDS into $out/shard-K, logs $out/logs/shard-K-<job>.log)"
  say "merge job $merged into $out/merged after every shard succeeded (log $out/logs/merge-<job>.log)"
  say "if a task fails: fix the cause, then: $(printf '%q' "$script") --recover $(printf '%q' "$out")"
}

script=$(cd "$(dirname "$0")" && pwd)/$(basename "$0")

if [ "${1:-}" = --recover ]; then
  [ $# -eq 2 ] || usage
  out=$(cd "$2" 2>/dev/null && pwd) || die "$2: no such directory"
  [ -f "$out/slurm.env" ] || die "$out: not a directory made by slurm-sweep.sh (no slurm.env)"
  # shellcheck disable=SC1091
  source "$out/slurm.env"
  if squeue -h -j "$ARRAY_JOB" -o %i 2>/dev/null | grep -q .; then
    die "array job $ARRAY_JOB still has tasks queued or running; recover after they end"
  fi
  todo=()
  for ((k = 1; k <= SHARDS; k++)); do  # a shard is done when its final files are written
    [ -f "$out/shard-$k/results.json" ] || todo+=("$k")
  done
  if [ ${#todo[@]} -eq 0 ]; then
    if [ -f "$out/merged/results.json" ]; then say "nothing to do: $out/merged is complete"; exit 0; fi
    say "every shard is done; resubmitting only the merge"
    if [ -n "${MERGE_JOB:-}" ] && squeue -h -j "$MERGE_JOB" -o %i 2>/dev/null | grep -q .; then
      scancel "$MERGE_JOB"
    fi
    merged=$(sbatch --parsable "$out/merge.sh")
    sed -i "/^MERGE_JOB=/d" "$out/slurm.env"
    echo "MERGE_JOB=${merged%%;*}" >>"$out/slurm.env"
    say "merge job ${merged%%;*} into $out/merged"
    exit 0
  fi
  list=$(IFS=,; echo "${todo[*]}")
  say "shards not finished: $list (their logs: $out/logs/shard-K-*.log)"
  submit "$list"
  exit 0
fi

[ $# -ge 3 ] || usage
shards=$1 out=$2
shift 2
case $shards in '' | *[!0-9]* | 0) die "SHARDS must be a whole number >= 1, not '$shards'" ;; esac
skidpad=${SKIDPAD:-$(cd "$(dirname "$0")/.." && pwd)/build/skidpad}  # the binary to run
skidpad=$(cd "$(dirname "$skidpad")" 2>/dev/null && pwd)/$(basename "$skidpad") ||
  die "$skidpad: no such binary (build first, or set SKIDPAD)"
[ -x "$skidpad" ] || die "$skidpad: no such binary (build first, or set SKIDPAD)"
command -v sbatch >/dev/null || die "sbatch not found: is this a Slurm login node?"

# The scenario and every path-like argument absolute, as the tasks run elsewhere.
scenario=$1
shift
[ -f "$scenario" ] || die "$scenario: no such scenario file"
scenario=$(cd "$(dirname "$scenario")" && pwd)/$(basename "$scenario")
for a in "$@"; do
  case $a in --out | --out=* | --shard | --shard=* | --jobs | --jobs=*)
    die "$a: slurm-sweep.sh sets --out, --shard and --jobs itself" ;;
  esac
done

# The sweep's arguments checked before anything is submitted.
if ! plan=$("$skidpad" sweep "$scenario" "$@" --shard 1/1 --dry-run 2>&1); then
  say "the sweep's arguments are refused, nothing submitted:"
  echo "$plan" >&2
  exit 2
fi
runs=$(echo "$plan" | sed -n 's/^dry run: \([0-9]*\) grid runs.*/\1/p')
[ -n "$runs" ] && [ "$shards" -gt "$runs" ] &&
  die "SHARDS = $shards but the sweep has $runs grid runs: use at most $runs"

# CPUS a task against the largest node of the partition (a request no node can hold pends
# forever without a word).
partition=${SBATCH_PARTITION:-}
node_cpus=$(sinfo -h ${partition:+-p "$partition"} -o %c 2>/dev/null | tr -d '+' | sort -n | tail -1)
if [ -z "$node_cpus" ]; then
  die "sinfo lists no nodes${partition:+ in partition $partition}: is the partition right?"
fi
if [ -n "${CPUS:-}" ]; then
  case $CPUS in '' | *[!0-9]* | 0) die "CPUS must be a whole number >= 1, not '$CPUS'" ;; esac
  [ "$CPUS" -le "$node_cpus" ] ||
    die "CPUS=$CPUS but the nodes of ${partition:-the default partition} have at most $node_cpus CPUs"
  cpus=$CPUS
else
  cpus=$((node_cpus < 4 ? node_cpus : 4))
  [ "$cpus" -eq 4 ] || say "CPUS=$cpus a task: the nodes of ${partition:-the default partition} have $node_cpus"
fi

mkdir -p "$out/logs"
out=$(cd "$out" && pwd)
[ ! -e "$out/slurm.env" ] || die "$out already holds a submitted sweep (slurm.env): use --recover, or another OUT"

# The job scripts: absolute paths, the shard given explicitly (never read from the array's
# environment), one worker a CPU.
args=$(printf ' %q' "$scenario" "$@")
q() { printf '%q' "$1"; }
{
  echo "#!/usr/bin/env bash"
  echo "#SBATCH --job-name=skidpad-sweep"
  echo "#SBATCH --cpus-per-task=$cpus"
  echo "#SBATCH --output=$out/logs/shard-%a-%A.log"
  echo "# Shard \$SLURM_ARRAY_TASK_ID of $shards (written by slurm-sweep.sh; rerun with --recover)."
  echo "set -euo pipefail"
  echo "k=\${SLURM_ARRAY_TASK_ID:?submit with sbatch --array=K}"
  echo "exec $(q "$skidpad") sweep$args --shard \"\$k/$shards\" --jobs $cpus --out $(q "$out")/shard-\"\$k\""
} >"$out/job.sh"
dirs=$(for ((k = 1; k <= shards; k++)); do printf ' %q' "$out/shard-$k"; done)
{
  echo "#!/usr/bin/env bash"
  echo "#SBATCH --job-name=skidpad-merge"
  echo "#SBATCH --cpus-per-task=$cpus"
  echo "#SBATCH --output=$out/logs/merge-%j.log"
  echo "exec $(q "$skidpad") merge$dirs --out $(q "$out")/merged --jobs $cpus"
} >"$out/merge.sh"
chmod +x "$out/job.sh" "$out/merge.sh"
{
  echo "# slurm-sweep.sh state: the submission's SBATCH_* variables and jobs"
  echo "SHARDS=$shards"
  while IFS= read -r name; do
    printf 'export %s=%q\n' "$name" "${!name}"
  done < <(compgen -e | grep '^SBATCH_' || true)
} >"$out/slurm.env"

say "$runs grid runs in $shards shards of at most $(((runs + shards - 1) / shards)), $cpus CPUs a task; arguments checked by a dry run"
submit "1-$shards"
