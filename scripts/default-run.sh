#!/usr/bin/env bash
# The default job of `make run`: the paper's setting (configs/paper.toml),
# 200 DT-update rounds of each baseline policy, seed 1, then a comparison.
# Usage: scripts/default-run.sh PATH/TO/dtec OUT_DIR
set -euo pipefail
dtec=${1:?usage: default-run.sh DTEC_BINARY OUT_DIR}
out=${2:?usage: default-run.sh DTEC_BINARY OUT_DIR}
rounds=${ROUNDS:-200}
mkdir -p "$out"
echo "dtec: paper setting (configs/paper.toml), $rounds rounds per policy, seed 1"
for policy in avg2k avg; do
  # --force: the default job is deterministic, so rerunning it replaces its own results.
  "$dtec" simulate --config configs/paper.toml --policy "$policy" --rounds "$rounds" --seed 1 \
    --out "$out/$policy" --force
done
echo
echo "results: $out/avg2k and $out/avg (metrics.csv per round, summary.json, config.toml)"
echo "next: 'dtec simulate --help', docs/model.md, README.md"
