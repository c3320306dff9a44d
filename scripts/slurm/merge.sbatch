#!/usr/bin/env bash
# Merge the shards of a sweep run by sweep.sbatch:
#   cohabit sweep-merge OUTDIR/shard-* --out OUTDIR/merged
# sweep-merge checks that the shards belong to one sweep and are all complete, and writes results.csv
# (sorted), sweep.json, summary.md and the plots. Submit it after the array job, from the repo root:
#   sbatch --dependency=afterok:ARRAY_JOBID scripts/slurm/merge.sbatch OUTDIR
# (scripts/slurm/submit does both). Environment: COHABIT_BIN (default build/cohabit), COHABIT_REPO
# (folder to run in; default the submit folder), SHARDS (when set: fail unless exactly that many shards).
#SBATCH --job-name=cohabit-merge
#SBATCH --ntasks=1
#SBATCH --cpus-per-task=1
#SBATCH --output=slurm-%x-%j.out
set -euo pipefail
shopt -s nullglob

die() { echo "merge.sbatch: $*" >&2; exit 2; }

(( $# == 1 )) || die "usage: sbatch merge.sbatch OUTDIR"
outdir="$1"
if [[ -n "${COHABIT_REPO:-}" ]]; then
  cd "$COHABIT_REPO"
fi
bin="${COHABIT_BIN:-build/cohabit}"
[[ -x "$bin" ]] || die "$bin is missing or not executable in $(pwd) (set COHABIT_BIN or COHABIT_REPO)"

shard_dirs=("$outdir"/shard-*)
(( ${#shard_dirs[@]} > 0 )) || die "no shard folders in $outdir (expected $outdir/shard-1 ...)"
if [[ -n "${SHARDS:-}" && "${#shard_dirs[@]}" != "$SHARDS" ]]; then
  die "found ${#shard_dirs[@]} shard folders in $outdir, expected $SHARDS"
fi
echo "merge.sbatch: job ${SLURM_JOB_ID:-?}: merging ${#shard_dirs[@]} shards -> $outdir/merged"
exec "$bin" sweep-merge "${shard_dirs[@]}" --out "$outdir/merged"
