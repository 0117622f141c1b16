#!/usr/bin/env bash
# Byte-identity check for refactors: runs every algorithm (and every learner
# setting worth telling apart) for a few rounds and keeps each metrics.csv.
#
#   scripts/golden.sh record BUILD_DIR OUT_DIR    # with the reference build
#   scripts/golden.sh compare BUILD_DIR OUT_DIR   # with the changed build
#
# compare exits 1 naming each case whose metrics.csv differs in any column
# the reference has (columns added since are not compared), and compares
# the smoke reproduction's aggregates.
set -euo pipefail
mode=${1:?record|compare}
build=${2:?build dir}
ref=${3:?reference dir}
dtec="$build/dtec"
here=$(cd "$(dirname "$0")/.." && pwd)
config="$here/configs/paper.toml"
rounds=${GOLDEN_ROUNDS:-15}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

# name|algorithm|profile|extra --set values (space separated)
cases=(
  "avg|avg||"
  "avg2k|avg2k||"
  "oracle|oracle||"
  "causal|causal||"
  "dt-opt|dt-opt||"
  "dt-opt-ewma|dt-opt||twin.bias_estimator=\"ewma\""
  "dt-opt-k8|dt-opt||system.users=8 system.user_placement=\"extend_uniform\""
  "fper-tuned|fper-cddpg|tuned|"
  "per-tuned|per-cddpg|tuned|"
  "cddpg-tuned|cddpg|tuned|"
  "offline-tuned|ddpg|tuned|agent.tuned.offline_rounds=12"
  "fper-paper|fper-cddpg|paper|"
  "per-paper|per-cddpg|paper|"
  "cddpg-paper|cddpg|paper|"
  "offline-paper|ddpg|paper|agent.paper.offline_rounds=12"
  "fper-residual|fper-cddpg|tuned|agent.tuned.action_space=\"residual\""
  "fper-direct|fper-cddpg|tuned|agent.tuned.action_space=\"direct\""
  "fper-hindsight|fper-cddpg|tuned|agent.tuned.reward_source=\"twin_hindsight\""
  "fper-hindsight-res|fper-cddpg|tuned|agent.tuned.reward_source=\"twin_hindsight\" agent.tuned.action_space=\"residual\""
  "fper-physical|fper-cddpg|tuned|agent.tuned.reward_source=\"physical\" agent.tuned.reward_baseline=\"none\""
  "fper-td3|fper-cddpg|paper|agent.paper.td3=true"
  "fper-lag|fper-cddpg|tuned|twin.attention_prediction=\"lag\""
  "fper-window|fper-cddpg|tuned|system.hfqoe_horizon=\"window\""
)

# The columns of $1 that $2's header names, in $2's order.
project() {
  awk -F, -v want="$(head -n1 "$2")" 'BEGIN{n=split(want, w, ",")}
    NR==1{for(i=1;i<=NF;i++) at[$i]=i}
    {out=""; for(j=1;j<=n;j++) out=out (j>1?",":"") $(at[w[j]]); print out}' "$1"
}

mkdir -p "$ref"
fail=0
for c in "${cases[@]}"; do
  IFS='|' read -r name alg profile sets <<<"$c"
  args=(run --config "$config" --algorithm "$alg" --rounds "$rounds" --seed 2 --out "$work/$name" --force)
  [ -n "$profile" ] && args+=(--profile "$profile")
  for s in $sets; do args+=(--set "$s"); done
  "$dtec" -q "${args[@]}" >/dev/null
  if [ "$mode" = record ]; then
    cp "$work/$name/metrics.csv" "$ref/$name.csv"
  elif ! project "$work/$name/metrics.csv" "$ref/$name.csv" | cmp -s - "$ref/$name.csv"; then
    echo "DIFFERS: $name"; fail=1
  else
    echo "same: $name"
  fi
done

"$dtec" -q reproduce --profile smoke --jobs 2 --out "$work/smoke" >/dev/null
agg=$(find "$work/smoke" -name 'aggregate*.csv' | sort)
for f in $agg; do
  rel=${f#"$work/smoke/"}
  if [ "$mode" = record ]; then
    mkdir -p "$ref/smoke/$(dirname "$rel")"; cp "$f" "$ref/smoke/$rel"
  elif ! cmp -s "$f" "$ref/smoke/$rel"; then
    echo "DIFFERS: smoke $rel"; fail=1
  else
    echo "same: smoke $rel"
  fi
done
exit $fail
