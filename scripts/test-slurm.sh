#!/usr/bin/env bash
# make test-slurm: the sharded smoke reproduction, run as a job array on a
# real (local, single-node) Slurm and merged, gives the same aggregated
# results, byte for byte, as one unsharded run.
#
#   scripts/test-slurm.sh BUILD_DIR
#
#  1. scripts/slurm-local.sh up (if it is already up, it is used and left up)
#  2. sbatch the smoke reproduction as a 2-task array (scripts/sweep.sbatch)
#     and the merge as a job that depends on it (afterok, scripts/merge.sbatch);
#     sbatch --wait on the merge; every array task and the merge must have
#     COMPLETED with exit code 0
#  3. the reference: dtec reproduce --profile smoke --out REF, unsharded,
#     outside Slurm (and dtec merge --out REF-merged REF if reproduce itself
#     writes no aggregate file)
#  4. the merged files named aggregate*.csv (at any depth) must be the same
#     set of paths as the reference's, each equal byte for byte; none at all
#     is a failure
#  5. scripts/slurm-local.sh down, from a trap: also after a failure or an
#     interrupt
#
# Work directory: BUILD_DIR/test-slurm (cleared first, kept afterwards for
# inspection: shards/, merged/, reference/, logs/).
# Environment:
#   DTEC                the binary under test        [BUILD_DIR/dtec]
#   TEST_SLURM_PROFILE  reproduction profile         [smoke]
#   TEST_SLURM_SHARDS   array size                   [2]
#   TEST_SLURM_PATTERN  compared file names (find -name) [aggregate*.csv]
#   TEST_SLURM_TIMEOUT  seconds to wait for the jobs [3600]
set -euo pipefail

say() { echo "test-slurm: $*"; }
die() { echo "test-slurm: error: $*" >&2; exit 1; }

[ $# -eq 1 ] || { echo "usage: $0 BUILD_DIR" >&2; exit 2; }
here=$(cd -- "$(dirname -- "${BASH_SOURCE[0]}")" && pwd)
slurm_local=$here/slurm-local.sh
[ -d "$1" ] || die "build directory $1 does not exist (run make build)"
build=$(cd -- "$1" && pwd)
dtec=${DTEC:-$build/dtec}
case $dtec in /*) ;; *) dtec=$PWD/$dtec ;; esac
profile=${TEST_SLURM_PROFILE:-smoke}
shards=${TEST_SLURM_SHARDS:-2}
pattern=${TEST_SLURM_PATTERN:-aggregate*.csv}
limit=${TEST_SLURM_TIMEOUT:-3600}
work=$build/test-slurm
# $work in an sbatch --output pattern: a literal % is %% there.
work_pat=${work//[%]/%%}

[ -x "$dtec" ] || die "$dtec is not an executable (run make build)"
# (`dtec NOSUCH --help` prints the main help and exits 0: look for the
# subcommand's own "Usage: ... CMD" line.)
for cmd in reproduce merge; do
  help=$("$dtec" "$cmd" --help 2>&1 || true)
  grep -qE "^Usage: .* $cmd( |\$)" <<<"$help" \
    || die "$dtec has no '$cmd' command ('$dtec $cmd --help' shows no 'Usage: ... $cmd')"
done

now() { date +%s.%N; }
since() { awk -v a="$1" -v b="$(now)" 'BEGIN { printf "%.1f", b - a }'; }
t_start=$(now)
times=()

was_up=false
exec 3>&1 4>&2
finish() {
  local rc=$? t
  trap - EXIT INT TERM
  exec 1>&3 2>&4   # a signal may come while a command's output is redirected
  if ! $was_up; then
    t=$(now)
    if bash "$slurm_local" down; then times+=("down $(since "$t") s"); else rc=1; fi
  else
    say "Slurm was up before the test: left up"
  fi
  times+=("total $(since "$t_start") s")
  if [ -n "$bg" ] && kill -0 "$bg" 2>/dev/null; then kill -TERM "$bg" 2>/dev/null || true; fi
  say "wall times: $(printf '%s, ' "${times[@]}" | sed 's/, $//')"
  if [ "$rc" -eq 0 ]; then
    say "$compared passed, 0 failed"
  else
    case $rc in 130 | 143) say "interrupted" ;; esac
    say "FAILED (work directory $work)"
    say "0 passed, 1 failed"
  fi
  exit "$rc"
}
compared=0
bg=''
trap finish EXIT
trap 'exit 130' INT
trap 'exit 143' TERM

rm -rf -- "$work"
mkdir -p "$work/logs"

if bash "$slurm_local" status >/dev/null 2>&1; then
  was_up=true
  say "using the local Slurm that is already up"
else
  t=$(now)
  bash "$slurm_local" up
  times+=("up $(since "$t") s")
fi
eval "$(bash "$slurm_local" env)"

show_logs() {
  local f
  for f in "$work"/logs/*.out; do
    [ -e "$f" ] || continue
    echo "----- $f" >&2
    tail -n 30 "$f" >&2
  done
}

# in_bg CMD...: run CMD as a background child and wait for it, so that a
# signal to this script runs the trap at once (bash runs traps only between
# commands, but `wait` is interrupted); finish stops the child.
in_bg() {
  local rc=0
  "$@" &
  bg=$!
  wait "$bg" || rc=$?
  bg=''
  return "$rc"
}

# job_ok JOBID WHAT: every record of JOBID (each array task) COMPLETED, exit 0.
job_ok() {
  local jid=$1 what=$2 lines bad
  lines=$(scontrol -o show job "$jid") || { echo "test-slurm: error: scontrol show job $jid failed" >&2; return 1; }
  bad=$(grep -v -E 'JobState=COMPLETED .*ExitCode=0:0( |$)' <<<"$lines" || true)
  if [ -n "$bad" ]; then
    echo "test-slurm: error: $what (job $jid) did not complete with exit code 0:" >&2
    sed -E 's/^(JobId=[0-9]+)( ArrayJobId=[0-9]+ ArrayTaskId=[0-9]+)?.* (JobState=[A-Z_]+ Reason=[^ ]*) .* (ExitCode=[0-9:]+).*/  \1\2 \3 \4/' <<<"$bad" >&2
    return 1
  fi
  say "$what (job $jid): $(wc -l <<<"$lines") record(s) COMPLETED with exit code 0"
}

cpus=$(sinfo -h -o %c | head -n 1)
per_task=$((cpus / shards))
[ "$per_task" -ge 1 ] || per_task=1

# The sharded sweep and its merge, as docs/cluster.md describes them.
t=$(now)
export DTEC=$dtec PROFILE=$profile OUT=$work/shards SHARDS=$shards MERGED=$work/merged
array_job=$(sbatch --parsable --array=0-$((shards - 1)) --cpus-per-task="$per_task" \
  --job-name=dtec-test-sweep --chdir="$work" --output="$work_pat/logs/sweep-%A_%a.out" \
  "$here/sweep.sbatch")
array_job=${array_job%%;*}
say "submitted the $profile sweep as array job $array_job ($shards tasks, $per_task CPUs each)"
merge_rc=0
in_bg timeout "$limit" sbatch --wait --parsable --dependency=afterok:"$array_job" \
  --job-name=dtec-test-merge --chdir="$work" --output="$work_pat/logs/merge-%j.out" \
  "$here/merge.sbatch" >"$work/logs/merge-job-id" || merge_rc=$?
merge_job=$(cat "$work/logs/merge-job-id")
merge_job=${merge_job%%;*}
[ -n "$merge_job" ] || { show_logs; die "submitting scripts/merge.sbatch failed (sbatch returned $merge_rc)"; }
[ "$merge_rc" -ne 124 ] || { show_logs; die "the jobs did not finish within $limit s"; }
if ! job_ok "$array_job" "sweep array" || ! job_ok "$merge_job" "merge" || [ "$merge_rc" -ne 0 ]; then
  show_logs
  die "the Slurm jobs failed (sbatch --wait on the merge returned $merge_rc)"
fi
times+=("sweep+merge on Slurm $(since "$t") s")
unset DTEC PROFILE OUT SHARDS MERGED

# The unsharded reference, outside Slurm.
t=$(now)
in_bg "$dtec" reproduce --profile "$profile" --jobs "$(nproc)" --out "$work/reference" >"$work/logs/reference.out" 2>&1 \
  || { tail -n 30 "$work/logs/reference.out" >&2; die "unsharded reference run failed (log: $work/logs/reference.out)"; }
ref=$work/reference
if [ -z "$(find "$ref" -type f -name "$pattern" | head -n 1)" ]; then
  say "the unsharded run wrote no $pattern itself: merging it alone"
  "$dtec" merge --out "$work/reference-merged" "$ref" >>"$work/logs/reference.out" 2>&1 \
    || { tail -n 30 "$work/logs/reference.out" >&2; die "merging the reference failed"; }
  ref=$work/reference-merged
fi
times+=("unsharded reference $(since "$t") s")

# Byte-for-byte comparison of the aggregated files.
list() { (cd "$1" && find . -type f -name "$pattern" | sed 's|^\./||' | LC_ALL=C sort); }
merged_files=$(list "$work/merged")
ref_files=$(list "$ref")
[ -n "$merged_files" ] || die "no file named $pattern under $work/merged: nothing to compare"
if [ "$merged_files" != "$ref_files" ]; then
  diff <(echo "$ref_files") <(echo "$merged_files") | sed 's/^/  /' >&2 || true
  die "the merged and the reference runs have different $pattern files (< reference, > merged)"
fi
failed=0
while IFS= read -r f; do
  if cmp -s "$ref/$f" "$work/merged/$f"; then
    compared=$((compared + 1))
  else
    echo "test-slurm: error: $f differs between the merged shards and the unsharded run:" >&2
    diff "$ref/$f" "$work/merged/$f" | head -n 10 >&2 || true
    failed=$((failed + 1))
  fi
done <<<"$merged_files"
[ "$failed" -eq 0 ] || die "$failed of $((compared + failed)) aggregated files differ"
say "$compared aggregated files identical (merged $shards shards vs unsharded): $(echo "$merged_files" | tr '\n' ' ')"
