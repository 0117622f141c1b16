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
# OUT/summary.md; the server's CPU time per run is in OUT/server-cpu.txt.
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
: >"$out/server-cpu.txt"

cpu_ticks() { awk '{print $14 + $15}' "/proc/$1/stat"; }  # utime + stime of a process

# start_server NAME ARGS...: a fresh server on a free loopback port
start_server() {
  local name=$1
  shift
  rm -f "$tmp/port"
  taskset -c "$server_cpu" "$build/dtec" -q serve --config configs/paper.toml --listen 127.0.0.1:0 \
    --state "$tmp/state-$name" --tokens "$tmp/tokens" --port-file "$tmp/port" --max-sessions 1000 \
    "$@" >"$out/server-$name.log" 2>&1 &
  server_pid=$!
  for _ in $(seq 100); do [ -s "$tmp/port" ] && break; sleep 0.1; done
  [ -s "$tmp/port" ] || { echo "serve-bench: the server of $name did not start" >&2; cat "$out/server-$name.log" >&2; exit 1; }
  port=$(head -1 "$tmp/port")
  server_ticks=$(cpu_ticks "$server_pid")
}
stop_server() {
  local ticks
  ticks=$(cpu_ticks "$server_pid")
  echo "$1 server CPU $(( (ticks - server_ticks) ))/$(getconf CLK_TCK) s" >>"$out/server-cpu.txt"
  kill -TERM "$server_pid"
  wait "$server_pid" || true
  server_pid=
}
# load NAME ARGS...: the load generator on its core, its table into the summary
load() {
  local name=$1
  shift
  echo "## $name" >>"$out/summary.md"
  taskset -c "$load_cpu" "$build/dtec-serve-load" --json "$out/$name.json" --label "$name" \
    --duration-s "$duration" "$@" | tee -a "$out/summary.md"
}
remote() { echo --connect "127.0.0.1:$port" --token-file "$tmp/token"; }
k16=(--set system.users=16 --set system.user_placement=extend_uniform)

echo "(a) K = 4, dt-opt, 1 session at 100 slots/s; in-process baseline"
start_server a --algorithm dt-opt
load a-k4-open $(remote) --sessions 1 --rate 100
stop_server a-k4-open
load a-k4-in-process --in-process --algorithm dt-opt --sessions 1 --rate 100

echo "(b) K = 16, dt-opt, 1 session at 100 slots/s; in-process baseline"
start_server b --algorithm dt-opt "${k16[@]}"
load b-k16-open $(remote) --sessions 1 --rate 100 "${k16[@]}"
stop_server b-k16-open
load b-k16-in-process --in-process --algorithm dt-opt --sessions 1 --rate 100 "${k16[@]}"

echo "(c) K = 4, 64 sessions closed loop, dt-opt and avg2k"
for algorithm in dt-opt avg2k; do
  start_server "c-$algorithm" --algorithm "$algorithm"
  load "c-k4-closed-64-$algorithm" $(remote) --sessions 64 --closed
  stop_server "c-k4-closed-64-$algorithm"
  load "c-k4-in-process-closed-64-$algorithm" --in-process --algorithm "$algorithm" --sessions 64 --closed
done

echo "(d) TLS against local credentials, $repeats turns"
for r in $(seq "$repeats"); do
  start_server "d-local-$r" --algorithm dt-opt
  load "d-local-$r" $(remote) --sessions 1 --rate 100
  stop_server "d-local-$r"
  start_server "d-tls-$r" --algorithm dt-opt --tls-cert "$tmp/cert.pem" --tls-key "$tmp/key.pem"
  load "d-tls-$r" $(remote) --tls-ca "$tmp/cert.pem" --tls-server-name localhost --sessions 1 --rate 100
  stop_server "d-tls-$r"
done

echo "(e) 1000 unauthenticated calls/s beside the load, against none, $repeats turns"
for r in $(seq "$repeats"); do
  start_server "e-quiet-$r" --algorithm dt-opt
  load "e-quiet-$r" $(remote) --sessions 1 --rate 100
  stop_server "e-quiet-$r"
  start_server "e-flood-$r" --algorithm dt-opt
  # The flood starts first and outlasts the measured run (its warm-up included).
  taskset -c "$load_cpu" "$build/dtec-serve-load" --connect "127.0.0.1:$port" \
    --token-file "$tmp/bad-token" --attempts 1000 --duration-s "$((duration + 3))" \
    --json "$out/e-flood-$r-attempts.json" --label "e-flood-$r-attempts" \
    >"$out/e-flood-$r-attempts.txt" 2>&1 &
  flood_pid=$!
  sleep 1
  load "e-flood-$r" $(remote) --sessions 1 --rate 100
  wait "$flood_pid" || true
  { echo "## e-flood-$r-attempts"; cat "$out/e-flood-$r-attempts.txt"; } >>"$out/summary.md"
  stop_server "e-flood-$r"
done
echo "serve-bench: results in $out (summary.md, *.json, server-cpu.txt)"
