#!/usr/bin/env bash
# The fairness study of docs/fairness.md: dt-opt and FPER-CDDPG (profile
# tuned, guided actions) with [fairness] mode = "none" and "guarantee" in
# the paper's cell (fixed B_max and f_max) at K = 8 and 16, seeds 1-5, each
# with checkpoints so that an interrupted study resumes; then the table of
# docs/fairness.md, paired by seed, over the last 100 rounds.
# Usage: scripts/fairness-study.sh [DTEC_BINARY] [OUT_DIR] [ROUNDS] [JOBS]
set -euo pipefail
dtec=${1:-build/dtec}
out=${2:-out/fairness-study}
rounds=${3:-300}
jobs=${4:-$(nproc)}
here=$(cd "$(dirname "$0")/.." && pwd)
mkdir -p "$out"
# The study's own copy of the configuration: later edits cannot change it.
[ -f "$out/paper.toml" ] || cp "$here/configs/paper.toml" "$out/paper.toml"
list=()
for users in 8 16; do
  for alg in dt-opt fper-cddpg; do
    for mode in none guarantee; do
      for seed in 1 2 3 4 5; do list+=("$alg $users $mode $seed"); done
    done
  done
done
printf '%s\n' "${list[@]}" | xargs -P "$jobs" -L 1 bash -c '
  alg=$0 users=$1 mode=$2 seed=$3 dir='"$out"'/$0-k$1-$2-seed$3
  if [ -f "$dir/summary.json" ]; then exit 0; fi
  if [ -f "$dir/run.json" ]; then
    '"$dtec"' -q run --resume "$dir" > "$dir.log" 2>&1
  else
    '"$dtec"' -q run --config '"$out"'/paper.toml --algorithm "$alg" --rounds '"$rounds"' \
      --seed "$seed" --set system.users=$users --set system.user_placement=extend_uniform \
      --set fairness.mode=$mode --out "$dir" --checkpoint-every 50 > "$dir.log" 2>&1
  fi
  if [ -f "$dir/summary.json" ]; then echo "done: $dir"; else echo "FAILED: $dir (see $dir.log)"; fi'
python3 "$here/scripts/fairness-table.py" "$out"
