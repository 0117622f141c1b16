#!/usr/bin/env bash
# Regenerates the binary seeds of fuzz/corpus/ with a dtec binary: gaze
# caches (gaze_cache/), a channel trace (channel_trace/; dtec-channel-ns3
# next to dtec) and checkpoints (checkpoint/) of fuzz/checkpoint.toml's
# run, each as a file (first byte 0) and, for checkpoints, as a payload to be
# sealed (first byte 1); see the fuzzers' comments. Run it when a format's
# version changes. The text seeds (config/, slot/, gaze/) are written by hand;
# those of serve_message/ by build-fuzz/fuzz/serve-message-seeds
# (fuzz/serve_message_seeds.cpp).
# Usage: fuzz/make-seeds.sh PATH/TO/dtec
set -euo pipefail
dtec=${1:?usage: make-seeds.sh PATH/TO/dtec}
cd "$(dirname "$0")/.."
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
prefix() {  # prefix BYTE FILE OUT: OUT = BYTE followed by FILE
  printf "\\x$1" >"$3"
  cat "$2" >>"$3"
}

mkdir -p fuzz/corpus/gaze_cache fuzz/corpus/checkpoint
"$dtec" -q gaze synth --out "$tmp/data" --viewers 2 --videos 2 --seed 3 \
  --config fuzz/corpus/config/short-videos.toml >/dev/null
"$dtec" -q gaze build --dataset "$tmp/data" --users 2 --frames 4 --slots 6 --seed 1 \
  --out "$tmp/cache.bin" >/dev/null
prefix 00 "$tmp/cache.bin" fuzz/corpus/gaze_cache/cache-2x6
prefix 01 "$tmp/cache.bin" fuzz/corpus/gaze_cache/cache-2x6-sealed

mkdir -p fuzz/corpus/channel_trace
"$dtec" channel generate --scenario InH-OfficeOpen --users 1 --slots 3 --seed 1 \
  --sub-slots 1 --sub-bands 2 --out "$tmp/trace.dtct" 2>/dev/null
prefix 00 "$tmp/trace.dtct" fuzz/corpus/channel_trace/trace-1x3
prefix 01 "$tmp/trace.dtct" fuzz/corpus/channel_trace/trace-1x3-sealed

for algorithm in fper-cddpg per-cddpg cddpg ddpg avg oracle; do
  # 3 rounds with a checkpoint after each: the one after round 2 stays.
  "$dtec" -q run --config fuzz/checkpoint.toml --algorithm "$algorithm" --profile paper \
    --rounds 3 --seed 1 --checkpoint-every 1 --out "$tmp/$algorithm" >/dev/null
  file="$tmp/$algorithm/checkpoint.bin"
  prefix 00 "$file" "fuzz/corpus/checkpoint/$algorithm-file"
  # The payload: the file without its 20-byte header and 8-byte checksum.
  size=$(stat -c %s "$file")
  printf '\x01' >"fuzz/corpus/checkpoint/$algorithm-payload"
  tail -c +21 "$file" | head -c $((size - 28)) >>"fuzz/corpus/checkpoint/$algorithm-payload"
done
echo "seeds written: fuzz/corpus/gaze_cache, fuzz/corpus/checkpoint"
