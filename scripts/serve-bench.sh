#!/usr/bin/env bash
# The serving measurements of docs/performance.md ("Serving"), (a)-(e): a
# `dtec serve` pinned to one core (SERVER_CPU, default 0) and the load
# generator build/dtec-serve-load to another (LOAD_CPU, default 1), each
# measurement against a fresh server (new state directory, no sessions).
#   (a) K = 4, dt-opt, 1 session open loop at 100 slots/s; the same reports
#       decided in-process (no RPC): the RPC's overhead
#   (b) K = 16 (extend_uniform), dt-opt, the same load
#   (c) K = 4, 64 sessions closed loop: decisions/s, dt-opt and avg2k
#   (d) (a) over TLS (a self-signed certificate made with openssl) against
#       (a) with local credentials, run in turns
#   (e) (a) while a second load process makes 1000 calls/s with a bad token,
#       each on a new connection, against (a) alone, in turns
# Each run writes OUT/NAME.json (dtec-serve-load --json) and its table to
# OUT/summary.md with the server's CPU per decision and its own latency
# (its /metrics histogram, OUT/NAME-metrics.txt), after the wake-up
# lateness of a sleeping thread on each core (what the machine gives any
# thread).
# Usage: scripts/serve-bench.sh [BUILD_DIR] [OUT_DIR]
#   DURATION_S (default 20) seconds counted per run, after 1 s of warm-up;
#   REPEATS (default 3) turns of the A/B pairs of (d) and (e).
set -euo pipefail
build=${1:-build}
out=${2:-out/serve-bench}
duration=${DURATION_S:-20}
repeats=${REPEATS:-3}
server_cpu=${SERVER_CPU:-0}
load_cpu=${LOAD_CPU:-1}
cd "$(dirname "$0")/.."
for b in "$build/dtec" "$build/dtec-serve-load"; do
  [ -x "$b" ] || { echo "serve-bench: $b missing (cmake --build $build --target dtec dtec-serve-load)" >&2; exit 2; }
done
mkdir -p "$out"
tmp=$(mktemp -d)
server_pid=
cleanup() {
  if [ -n "$server_pid" ]; then kill -TERM "$server_pid" 2>/dev/null || true; wait "$server_pid" 2>/dev/null || true; fi
  rm -rf "$tmp"
}
trap cleanup EXIT

token=$(od -An -tx1 -N16 /dev/urandom | tr -d ' \n')
echo "bench $token" >"$tmp/tokens"
echo "$token" >"$tmp/token"
echo "not-a-token-of-this-server-0000" >"$tmp/bad-token"
openssl req -x509 -newkey rsa:2048 -nodes -days 2 -subj "/CN=localhost" \
  -addext "subjectAltName=DNS:localhost,IP:127.0.0.1" \
  -keyout "$tmp/key.pem" -out "$tmp/cert.pem" 2>/dev/null
{
  echo "# dtec serve benchmarks, $(date -u +%Y-%m-%dT%H:%M:%SZ), commit $(git rev-parse --short HEAD 2>/dev/null || echo '?')"
  echo "# server on CPU $server_cpu, load on CPU $load_cpu, $duration s per run"
  lscpu | head -20 | sed 's/^/# /'
} >"$out/summary.md"

cpu_ticks() { awk '{print $14 + $15}' "/proc/$1/stat"; }  # utime + stime, in clock ticks

# start_server NAME ARGS...: a fresh server on a free loopback port (and a
# metrics port: its decision-latency histogram is read after the run)
start_server() {
  local name=$1
  shift
  rm -f "$tmp/port"
  taskset -c "$server_cpu" "$build/dtec" -q serve --config configs/paper.toml --listen 127.0.0.1:0 \
    --metrics-listen 127.0.0.1:0 --state "$tmp/state-$name" --tokens "$tmp/tokens" \
    --port-file "$tmp/port" --max-sessions 1000 "$@" >"$out/server-$name.log" 2>&1 &
  server_pid=$!
  for _ in $(seq 100); do [ -s "$tmp/port" ] && break; sleep 0.1; done
  [ -s "$tmp/port" ] || { echo "serve-bench: the server of $name did not start" >&2; cat "$out/server-$name.log" >&2; exit 1; }
  port=$(sed -n 1p "$tmp/port")
  metrics_port=$(sed -n 2p "$tmp/port")
}
stop_server() {
  kill -TERM "$server_pid"
  wait "$server_pid" || true
  server_pid=
}
# server_report NAME TICKS: the server's CPU per counted decision over the
# run (warm-up included, so an upper bound) and its own decision latency
# (report in -> decision out, the /metrics histogram's buckets: p50 and p99
# are "at most" the bucket's bound)
server_report() {
  local name=$1 ticks=$2
  curl -s "http://127.0.0.1:$metrics_port/metrics" >"$out/$name-metrics.txt" || true
  python3 - "$out/$name.json" "$out/$name-metrics.txt" "$ticks" "$(getconf CLK_TCK)" <<'PY' | tee -a "$out/summary.md"
import json, re, sys
r = json.load(open(sys.argv[1]))
buckets = [(float(m.group(1)), int(m.group(2))) for m in re.finditer(
    r'^dtec_decision_latency_seconds_bucket\{le="([^"]+)"\} (\d+)$', open(sys.argv[2]).read(), re.M)]
total = buckets[-1][1] if buckets else 0
def bound(q):
    for le, n in buckets:
        if n >= q * total:
            return "%g ms" % (le * 1e3)
    return "?"
ticks, hz = int(sys.argv[3]), int(sys.argv[4])
cpu = ticks / hz
n = r["decisions"]
print("server: %.2f s CPU over the run, %.1f us per counted decision; its own latency "
      "(report in -> decision out, %d decisions): p50 <= %s, p99 <= %s" %
      (cpu, 1e6 * cpu / n if n else float("nan"), total, bound(0.5), bound(0.99)))
PY
}
# load NAME ARGS...: the load generator on its core, its table into the summary
load() {
  local name=$1
  shift
  echo "## $name (load average $(cut -d' ' -f1-3 /proc/loadavg))" >>"$out/summary.md"
  taskset -c "$load_cpu" "$build/dtec-serve-load" --json "$out/$name.json" --label "$name" \
    --duration-s "$duration" "$@" | tee -a "$out/summary.md"
}
# measure NAME SERVER_ARGS... -- LOAD_ARGS...: a fresh server, the load, the server's side
measure() {
  local name=$1
  shift
  local server_args=()
  while [ "$1" != "--" ]; do server_args+=("$1"); shift; done
  shift
  start_server "$name" "${server_args[@]}"
  local t0
  t0=$(cpu_ticks "$server_pid")
  load "$name" --connect "127.0.0.1:$port" --token-file "$tmp/token" "$@"
  server_report "$name" $(( $(cpu_ticks "$server_pid") - t0 ))
  stop_server
}
k16=(--set system.users=16 --set system.user_placement=extend_uniform)

echo "wake-up lateness of a thread sleeping 1 ms at a time, on each core"
for cpu in "$server_cpu" "$load_cpu"; do
  echo "## wakeups-cpu$cpu (load average $(cut -d' ' -f1-3 /proc/loadavg))" >>"$out/summary.md"
  taskset -c "$cpu" "$build/dtec-serve-load" --wakeups --duration-s 10 \
    --json "$out/wakeups-cpu$cpu.json" | tee -a "$out/summary.md"
done

echo "(a) K = 4, dt-opt, 1 session at 100 slots/s; in-process baseline"
measure a-k4-open --algorithm dt-opt -- --sessions 1 --rate 100
load a-k4-in-process --in-process --algorithm dt-opt --sessions 1 --rate 100

echo "(b) K = 16, dt-opt, 1 session at 100 slots/s; in-process baseline"
measure b-k16-open --algorithm dt-opt "${k16[@]}" -- --sessions 1 --rate 100 "${k16[@]}"
load b-k16-in-process --in-process --algorithm dt-opt --sessions 1 --rate 100 "${k16[@]}"

echo "(c) K = 4, 64 sessions closed loop, dt-opt and avg2k; in-process alike"
for algorithm in dt-opt avg2k; do
  measure "c-k4-closed-64-$algorithm" --algorithm "$algorithm" -- --sessions 64 --closed
  load "c-k4-in-process-closed-64-$algorithm" --in-process --algorithm "$algorithm" --sessions 64 --closed
done

echo "(d) TLS against local credentials, $repeats turns"
for r in $(seq "$repeats"); do
  measure "d-local-$r" --algorithm dt-opt -- --sessions 1 --rate 100
  measure "d-tls-$r" --algorithm dt-opt --tls-cert "$tmp/cert.pem" --tls-key "$tmp/key.pem" -- \
    --tls-ca "$tmp/cert.pem" --tls-server-name localhost --sessions 1 --rate 100
done

echo "(e) 1000 unauthenticated calls/s beside the load, against none, $repeats turns"
for r in $(seq "$repeats"); do
  measure "e-quiet-$r" --algorithm dt-opt -- --sessions 1 --rate 100
  start_server "e-flood-$r" --algorithm dt-opt
  # The flood (on the load's core) starts first and outlasts the measured run.
  taskset -c "$load_cpu" "$build/dtec-serve-load" --connect "127.0.0.1:$port" \
    --token-file "$tmp/bad-token" --attempts 1000 --duration-s "$((duration + 3))" \
    --json "$out/e-flood-$r-attempts.json" --label "e-flood-$r-attempts" \
    >"$out/e-flood-$r-attempts.txt" 2>&1 &
  flood_pid=$!
  sleep 1
  t0=$(cpu_ticks "$server_pid")
  load "e-flood-$r" --connect "127.0.0.1:$port" --token-file "$tmp/token" --sessions 1 --rate 100
  server_report "e-flood-$r" $(( $(cpu_ticks "$server_pid") - t0 ))
  wait "$flood_pid" || true
  { echo "## e-flood-$r-attempts"; cat "$out/e-flood-$r-attempts.txt"; } >>"$out/summary.md"
  curl -s "http://127.0.0.1:$metrics_port/metrics" | grep '^dtec_auth_failures_total' >>"$out/summary.md" || true
  stop_server
done
echo "serve-bench: results in $out (summary.md, *.json, *-metrics.txt)"
