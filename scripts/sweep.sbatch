#!/usr/bin/env bash
#SBATCH --job-name=dtec-sweep
#
# One shard of a reproduction sweep per array task (docs/cluster.md):
#
#   N=16
#   export DTEC=/shared/dtec/build/dtec PROFILE=full OUT=/shared/sweeps/full
#   mkdir -p "$OUT/logs"
#   jid=$(sbatch --parsable --array=0-$((N-1)) --cpus-per-task=4 \
#           --time=... --mem=... --output="$OUT/logs/%A_%a.out" \
#           scripts/sweep.sbatch)
#   DTEC=$DTEC OUT=$OUT SHARDS=$N sbatch --dependency=afterok:$jid \
#           --output="$OUT/logs/merge-%j.out" scripts/merge.sbatch
#
# Array task T of an array of N (--array=0-$((N-1))) runs
#
#   "$DTEC" reproduce --profile "$PROFILE" --jobs $SLURM_CPUS_PER_TASK \
#       --shard $((T+1))/N --out "$OUT/shard-T"
#
# Input, from the environment (sbatch exports the caller's environment by
# default; or pass --export=ALL,DTEC=...,PROFILE=...,OUT=...):
#   DTEC     the dtec binary (a path every node can reach)
#   PROFILE  the reproduction profile: smoke, quick or full
#   OUT      output directory on a filesystem every node shares (absolute)
#   SHARDS   number of shards N; default SLURM_ARRAY_TASK_COUNT, which needs
#            the array to be 0-(N-1). Set it when re-submitting only some
#            indices (--array=3,7 SHARDS=16), so shard T stays T+1/16.
# reproduce skips finished runs and resumes half-finished ones from their
# checkpoints, so re-submitting a pre-empted or failed task is always safe.
set -euo pipefail

die() { echo "sweep.sbatch: error: $*" >&2; exit 2; }

[ -n "${SLURM_ARRAY_TASK_ID:-}" ] \
  || die "not an array task: submit with sbatch --array=0-\$((N-1)) scripts/sweep.sbatch"
[ -n "${DTEC:-}" ] || die "DTEC is not set (the dtec binary: DTEC=/path/to/dtec sbatch ...)"
command -v "$DTEC" >/dev/null 2>&1 || die "DTEC=$DTEC is not an executable on $(uname -n)"
[ -n "${PROFILE:-}" ] || die "PROFILE is not set (smoke, quick or full)"
[ -n "${OUT:-}" ] || die "OUT is not set (the sweep's output directory, on a shared filesystem)"
case $OUT in /*) ;; *) die "OUT=$OUT is not an absolute path" ;; esac

task=$SLURM_ARRAY_TASK_ID
if [ -n "${SHARDS:-}" ]; then
  n=$SHARDS
  case $n in '' | *[!0-9]*) die "SHARDS=$n is not a positive integer" ;; esac
  [ "$n" -ge 1 ] || die "SHARDS=$n is not a positive integer"
else
  n=${SLURM_ARRAY_TASK_COUNT:-}
  [ -n "$n" ] || die "SLURM_ARRAY_TASK_COUNT is not set (Slurm older than 19.05?): set SHARDS"
  if [ "${SLURM_ARRAY_TASK_MIN:-}" != 0 ] || [ "${SLURM_ARRAY_TASK_MAX:-}" != $((n - 1)) ]; then
    die "array is ${SLURM_ARRAY_TASK_MIN:-?}-${SLURM_ARRAY_TASK_MAX:-?} with $n tasks, not 0-$((n - 1)): set SHARDS to the sweep's number of shards"
  fi
fi
[ "$task" -lt "$n" ] || die "array index $task is out of range for $n shards (indices 0-$((n - 1)))"

jobs=${SLURM_CPUS_PER_TASK:-1}
mkdir -p "$OUT"
echo "sweep.sbatch: job ${SLURM_ARRAY_JOB_ID:-?}_$task on $(uname -n): shard $((task + 1))/$n, profile $PROFILE, $jobs jobs, out $OUT/shard-$task"
# exec: Slurm's signals (pre-emption, time limit) go to dtec itself.
exec "$DTEC" reproduce --profile "$PROFILE" --jobs "$jobs" --shard "$((task + 1))/$n" --out "$OUT/shard-$task"
