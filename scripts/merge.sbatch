#!/usr/bin/env bash
#SBATCH --job-name=dtec-merge
#
# Merges the shards of a sweep (scripts/sweep.sbatch) once all have finished:
#
#   DTEC=... OUT=... SHARDS=N sbatch --dependency=afterok:$jid scripts/merge.sbatch
#
# runs "$DTEC" merge --out "$OUT/merged" "$OUT/shard-0" ... "$OUT/shard-(N-1)".
# afterok on an array job waits for every task and runs only if all of them
# succeeded; a missing shard directory is an error here, never a silently
# smaller merge.
#
# Input, from the environment:
#   DTEC    the dtec binary
#   OUT     the sweep's output directory (absolute)
#   SHARDS  the sweep's number of shards N
#   MERGED  where the merged results go [$OUT/merged]
set -euo pipefail

die() { echo "merge.sbatch: error: $*" >&2; exit 2; }

[ -n "${DTEC:-}" ] || die "DTEC is not set (the dtec binary)"
command -v "$DTEC" >/dev/null 2>&1 || die "DTEC=$DTEC is not an executable on $(uname -n)"
[ -n "${OUT:-}" ] || die "OUT is not set (the sweep's output directory)"
case $OUT in /*) ;; *) die "OUT=$OUT is not an absolute path" ;; esac
case ${SHARDS:-} in '' | *[!0-9]*) die "SHARDS='${SHARDS:-}' is not a positive integer (the sweep's number of shards)" ;; esac
[ "$SHARDS" -ge 1 ] || die "SHARDS=$SHARDS is not a positive integer"
merged=${MERGED:-$OUT/merged}

shards=()
for ((i = 0; i < SHARDS; i++)); do
  [ -d "$OUT/shard-$i" ] || die "$OUT/shard-$i is missing: shard $((i + 1))/$SHARDS has not run (re-submit sweep.sbatch with --array=$i SHARDS=$SHARDS)"
  shards+=("$OUT/shard-$i")
done

echo "merge.sbatch: job ${SLURM_JOB_ID:-?} on $(uname -n): merging $SHARDS shards of $OUT into $merged"
exec "$DTEC" merge --out "$merged" "${shards[@]}"
