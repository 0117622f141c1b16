#!/usr/bin/env bash
# Re-measures the baseline numbers quoted in docs/model.md (rewards over
# 1000 rounds for seeds 1-3, the adaptive margin sweep, the no-drift check).
# Usage: scripts/measure-baselines.sh [DTEC_BINARY] [OUT_DIR]
set -euo pipefail
dtec=${1:-build/dtec}
out=${2:-out/measure-baselines}
mkdir -p "$out"
for policy in avg2k avg; do
  for seed in 1 2 3; do
    "$dtec" simulate --config configs/paper.toml --policy "$policy" --rounds 1000 --seed "$seed" \
      --out "$out/$policy-$seed" --force | head -1
  done
done
for margin in 0.05 0.10 0.15; do
  printf '[baseline]\nadaptive_margin = %s\n' "$margin" > "$out/margin-$margin.toml"
  "$dtec" simulate --config "$out/margin-$margin.toml" --policy avg --rounds 1000 --seed 1 \
    --out "$out/margin-$margin" --force | head -1 | sed "s/^/margin $margin: /"
done
cat > "$out/nodrift.toml" <<'TOML'
[world]
rate_bias_mean = 0.0
rate_bias_noise_std = 0.0
rate_regime_rate_per_slot = 0.0
cpu_bias_mean = 0.0
cpu_bias_noise_std = 0.0
cpu_regime_rate_per_slot = 0.0
TOML
for policy in avg2k avg; do
  "$dtec" simulate --config "$out/nodrift.toml" --policy "$policy" --rounds 1000 --seed 1 \
    --out "$out/nodrift-$policy" --force | head -1 | sed 's/^/no drift: /'
done
