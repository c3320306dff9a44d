#!/usr/bin/env bash
# One shard of a `cohabit sweep` per Slurm array task: task I of an array of N runs
#   cohabit sweep SCENARIO [sweep options...] --jobs 1 --shard I/N --out OUTDIR/shard-I
# and the shards are put together afterwards by merge.sbatch (`cohabit sweep-merge`).
#
# Usually submitted by scripts/slurm/submit, which also queues the merge. By hand, from the repo root:
#   sbatch --array=1-8 scripts/slurm/sweep.sbatch OUTDIR SCENARIO [sweep options...]
#   sbatch --array=1-8 scripts/slurm/sweep.sbatch runs/peis scenarios/peis-home/morning.yaml --runs 50 --seed 3
#   sbatch --dependency=afterok:JOBID scripts/slurm/merge.sbatch runs/peis
# The array must be 1-N (task ids are the shard numbers). N is SLURM_ARRAY_TASK_COUNT, or SHARDS when
# set (to rerun only some tasks of an 8-shard sweep: SHARDS=8 sbatch --array=3,5 ...).
# Environment:
#   COHABIT_BIN   the cohabit binary (default build/cohabit; relative paths are from the job's folder)
#   COHABIT_REPO  folder to run in (default: the submit folder); relative OUTDIR/SCENARIO are taken from it
#   COHABIT_JOBS  runs at a time inside one task (default 1; keep it equal to --cpus-per-task)
#   SHARDS        number of shards N (default SLURM_ARRAY_TASK_COUNT)
#   RESUME=1      pass --resume: a requeued task keeps the runs already in its shard folder
# Exit status: that of `cohabit sweep` (0 done, 2 bad input, 4 cannot write); 2 for a bad submission.
#SBATCH --job-name=cohabit-sweep
#SBATCH --ntasks=1
#SBATCH --cpus-per-task=1
#SBATCH --output=slurm-%x-%A_%a.out
set -euo pipefail

die() { echo "sweep.sbatch: $*" >&2; exit 2; }

(( $# >= 2 )) || die "usage: sbatch --array=1-N sweep.sbatch OUTDIR SCENARIO [sweep options...]"
outdir="$1"
scenario="$2"
shift 2

[[ -n "${SLURM_ARRAY_TASK_ID:-}" ]] || die "not an array task: submit with sbatch --array=1-N"
shard="$SLURM_ARRAY_TASK_ID"
shards="${SHARDS:-${SLURM_ARRAY_TASK_COUNT:-}}"
[[ "$shards" =~ ^[1-9][0-9]*$ ]] || die "cannot tell the number of shards (SHARDS='${SHARDS:-}', SLURM_ARRAY_TASK_COUNT='${SLURM_ARRAY_TASK_COUNT:-}')"
if [[ -z "${SHARDS:-}" && "${SLURM_ARRAY_TASK_MAX:-$shards}" != "$shards" ]]; then
  die "array ${SLURM_ARRAY_TASK_MIN:-?}-${SLURM_ARRAY_TASK_MAX:-?} is not 1-$shards: use --array=1-N, or set SHARDS=N"
fi
(( shard >= 1 && shard <= shards )) || die "task id $shard is outside 1-$shards: use --array=1-N"

if [[ -n "${COHABIT_REPO:-}" ]]; then
  cd "$COHABIT_REPO"
fi
bin="${COHABIT_BIN:-build/cohabit}"
[[ -x "$bin" ]] || die "$bin is missing or not executable in $(pwd) (set COHABIT_BIN or COHABIT_REPO)"

jobs=()
resume=()
for arg in "$@"; do
  case "$arg" in
    --shard|--shard=*|--out|--out=*) die "$arg is set by this script: leave it out of the sweep options" ;;
    --jobs|--jobs=*|-j) jobs=(none) ;;
    --resume) resume=(none) ;;
  esac
done
extra=()
[[ ${#jobs[@]} -gt 0 ]] || extra+=(--jobs "${COHABIT_JOBS:-1}")
[[ ${#resume[@]} -gt 0 || "${RESUME:-0}" != 1 ]] || extra+=(--resume)

out="$outdir/shard-$shard"
mkdir -p "$outdir"
echo "sweep.sbatch: job ${SLURM_ARRAY_JOB_ID:-?}_$shard on $(hostname -s): shard $shard/$shards -> $out"
exec "$bin" sweep "$scenario" "$@" "${extra[@]}" --shard "$shard/$shards" --out "$out"
