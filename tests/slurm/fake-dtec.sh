#!/usr/bin/env bash
# A stand-in for `dtec reproduce` and `dtec merge` with their interface and a
# few seconds of work, to test the Slurm machinery (scripts/slurm-local.sh,
# scripts/sweep.sbatch, scripts/merge.sbatch, scripts/test-slurm.sh) without
# the real reproduction:
#
#   DTEC=$PWD/tests/slurm/fake-dtec.sh scripts/test-slurm.sh build
#
#   fake-dtec.sh reproduce --profile P [--jobs N] [--shard I/N] --out DIR
#       runs (k = 0..11) go to figures fig4, fig5, fig6 (k % 3); shard I/N
#       takes the runs with k % N == I-1; each run writes
#       DIR/<fig>/runs/run-k.csv and sleeps a little.
#   fake-dtec.sh merge --out DIR SHARD_DIR...
#       DIR/<fig>/aggregate.csv: the header and every run's row, sorted.
# FAKE_DTEC_FAIL_SHARD=I makes shard I fail (exit 1), to test failures.
set -euo pipefail

die() { echo "fake-dtec: error: $*" >&2; exit 2; }
runs=12
figs=(fig4 fig5 fig6)

reproduce() {
  local profile='' jobs=1 shard=1/1 out=''
  while [ $# -gt 0 ]; do
    case $1 in
      --help) echo "Usage: fake-dtec.sh reproduce --profile P [--jobs N] [--shard I/N] --out DIR"; return 0 ;;
      --profile) profile=$2; shift 2 ;;
      --jobs) jobs=$2; shift 2 ;;
      --shard) shard=$2; shift 2 ;;
      --out) out=$2; shift 2 ;;
      *) die "reproduce: unknown argument $1" ;;
    esac
  done
  if [ -z "$profile" ] || [ -z "$out" ]; then die "reproduce: --profile and --out are required"; fi
  local i=${shard%/*} n=${shard#*/} k fig
  if [ "$i" -lt 1 ] || [ "$i" -gt "$n" ]; then die "reproduce: bad --shard $shard"; fi
  [ "${FAKE_DTEC_FAIL_SHARD:-0}" != "$i" ] || die "reproduce: shard $i fails (FAKE_DTEC_FAIL_SHARD)"
  for ((k = 0; k < runs; k++)); do
    [ $((k % n)) -eq $((i - 1)) ] || continue
    fig=${figs[k % 3]}
    mkdir -p "$out/$fig/runs"
    if [ ! -e "$out/$fig/runs/run-$k.csv" ]; then   # finished runs are skipped
      sleep 0.5
      printf 'run,profile,value\n%d,%s,%d\n' "$k" "$profile" $(((k * 7919) % 1000)) >"$out/$fig/runs/run-$k.csv"
    fi
  done
  echo "fake-dtec: reproduce $profile shard $shard with $jobs jobs into $out"
}

merge() {
  local out='' dirs=() fig d f
  while [ $# -gt 0 ]; do
    case $1 in
      --help) echo "Usage: fake-dtec.sh merge --out DIR SHARD_DIR..."; return 0 ;;
      --out) out=$2; shift 2 ;;
      -*) die "merge: unknown option $1" ;;
      *) dirs+=("$1"); shift ;;
    esac
  done
  if [ -z "$out" ] || [ ${#dirs[@]} -eq 0 ]; then die "merge: --out DIR and at least one shard directory are required"; fi
  for fig in "${figs[@]}"; do
    mkdir -p "$out/$fig"
    {
      echo run,profile,value
      for d in "${dirs[@]}"; do
        for f in "$d/$fig"/runs/run-*.csv; do
          if [ -e "$f" ]; then sed 1d "$f"; fi
        done
      done | sort -t, -k1,1n
    } >"$out/$fig/aggregate.csv"
  done
  echo "fake-dtec: merged ${#dirs[@]} shards into $out"
}

[ $# -ge 1 ] || die "usage: fake-dtec.sh reproduce|merge ..."
cmd=$1
shift
case $cmd in
  reproduce) reproduce "$@" ;;
  merge) merge "$@" ;;
  *) die "unknown command $cmd" ;;
esac
