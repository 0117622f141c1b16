#!/usr/bin/env bash
# Re-measures the numbers of docs/oracle.md: the oracle's optimality gap
# against an independent reference search (3000 random slots, total noise;
# 600 with psd noise), the K = 16 selection against a 60x search budget,
# the cost per slot (Google Benchmark), and 200-round runs of the oracle and
# both baselines in the paper's setting.
# Usage: scripts/oracle-gap-study.sh BUILD_DIR OUT_DIR   (BUILD_DIR holds
# dtec, dtec-test-oracle and dtec-bench, built Release)
set -euo pipefail
build=${1:?usage: oracle-gap-study.sh BUILD_DIR OUT_DIR}
out=${2:?usage: oracle-gap-study.sh BUILD_DIR OUT_DIR}
mkdir -p "$out"
tests="$build/dtec-test-oracle"
# The large studies may exceed the unit test's 0.1% assertion (docs/oracle.md
# reports where): their numbers are the result, not their exit status.
study() { "$tests" "$@" || true; }

echo "== gap study, total noise (3000 slots, reference: grid + 8 random starts)"
DTEC_ORACLE_GAP_SLOTS=3000 DTEC_ORACLE_GAP_STARTS=8 DTEC_ORACLE_GAP_SEED=2 \
  study --gtest_filter='OracleGap.With*' | grep -E '^(gap study|slot)' | tee "$out/gap-total.txt"

echo "== gap study, psd noise (600 slots)"
DTEC_ORACLE_GAP_SLOTS=600 DTEC_ORACLE_GAP_STARTS=8 DTEC_ORACLE_GAP_SEED=3 \
  DTEC_ORACLE_GAP_NOISE=psd \
  study --gtest_filter='OracleGap.With*' | grep -E '^(gap study|slot)' | tee "$out/gap-psd.txt"

echo "== K = 16 selection (50 slots)"
DTEC_ORACLE_K16_SLOTS=50 study --gtest_filter='OracleGap.LargeK*' | grep -E '^K = 16' \
  | tee "$out/k16.txt"

echo "== cost per slot"
"$build/dtec-bench" --benchmark_filter='Oracle|AdaptiveAverage' --benchmark_repetitions=3 \
  --benchmark_report_aggregates_only=true | tee "$out/bench.txt"

echo "== 200 rounds, paper setting, seed 1"
for alg in oracle avg avg2k; do
  "$build/dtec" run --config configs/paper.toml --algorithm "$alg" --rounds 200 --seed 1 \
    --out "$out/run-$alg" --force | sed -n 1p | tee -a "$out/runs.txt"
done
