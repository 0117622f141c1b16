#!/usr/bin/env bash
# The learning study of docs/results.md: 1000-round runs of every learner
# (profile tuned) and of FPER-CDDPG (profile paper), seeds 1-3, in parallel
# on all cores, each with checkpoints so that an interrupted study resumes.
# Usage: scripts/learning-study.sh [DTEC_BINARY] [OUT_DIR] [ROUNDS]
set -euo pipefail
dtec=${1:-build/dtec}
out=${2:-out/learning-study}
rounds=${3:-1000}
mkdir -p "$out"
# The study's own copy of the configuration: later edits cannot change it.
[ -f "$out/paper.toml" ] || cp configs/paper.toml "$out/paper.toml"
jobs=()
for run in "fper-cddpg tuned" "fper-cddpg paper" "per-cddpg tuned" "cddpg tuned" "ddpg tuned"; do
  for seed in 1 2 3; do jobs+=("$run $seed"); done
done
printf '%s\n' "${jobs[@]}" | xargs -P "$(nproc)" -L 1 bash -c '
  alg=$0 profile=$1 seed=$2 dir='"$out"'/$0-$1-seed$2
  if [ -f "$dir/summary.json" ]; then exit 0; fi
  if [ -f "$dir/run.json" ]; then
    '"$dtec"' -q run --resume "$dir" > "$dir.log" 2>&1
  else
    '"$dtec"' -q run --config '"$out"'/paper.toml --algorithm "$alg" --profile "$profile" \
      --rounds '"$rounds"' --seed "$seed" --out "$dir" --checkpoint-every 50 > "$dir.log" 2>&1
  fi
  if [ -f "$dir/summary.json" ]; then echo "done: $dir"; else echo "FAILED: $dir (see $dir.log)"; fi'
