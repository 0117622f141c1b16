#!/usr/bin/env bash
# Runs every fuzz target for SECONDS from its committed seed corpus
# (fuzz/corpus/TARGET/, read only); new inputs go to BUILD/corpus/TARGET/.
# A finding (crash, sanitizer report, an exception other than InputError,
# a hang of more than 10 s, more than 2 GiB) is saved under BUILD/findings/
# and fails the run; every target runs either way.
# Usage: fuzz/run-fuzzers.sh BUILD_DIR SECONDS
set -uo pipefail
build=${1:?usage: run-fuzzers.sh BUILD_DIR SECONDS}
seconds=${2:?usage: run-fuzzers.sh BUILD_DIR SECONDS}
cd "$(dirname "$0")/.."
failed=()
for target in config slot gaze gaze_cache channel_trace checkpoint serve_message; do
  corpus="$build/corpus/$target"
  findings="$build/findings"
  mkdir -p "$corpus" "$findings"
  log="$build/fuzz-$target.log"
  echo "fuzz: $target for ${seconds} s"
  if "$build/fuzz/fuzz-$target" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 \
      -print_final_stats=1 -artifact_prefix="$findings/$target-" \
      "$corpus" "fuzz/corpus/$target" >"$log" 2>&1; then
    grep -E "^(stat::number_of_executed_units|stat::new_units_added)" "$log" | tr '\n' ' '
    echo
  else
    echo "fuzz: $target FAILED (log: $log)"
    grep -E "^(finding|==[0-9]+==ERROR|SUMMARY|.*runtime error)" "$log" | head -5
    ls "$findings"/"$target"-* 2>/dev/null | head -3
    failed+=("$target")
  fi
done
if [ ${#failed[@]} -gt 0 ]; then
  echo "fuzz: findings in: ${failed[*]}" >&2
  exit 1
fi
echo "fuzz: no findings"
