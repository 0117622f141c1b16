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
#       each on a new connection (and, apart, all on one connection),
#       against (a) alone, in turns
#   (f) K = 4, FPER-CDDPG learning asynchronously in each of 64 sessions at
#       the real slot rate (F / frame rate: 1.875 slots/s), updates from the
#       100th transition on (agent.tuned.learning_starts = 100), for
#       LEARN_DURATION_S (default 170: three rounds); the server's learner
#       lag (/metrics) sampled every second (LEARN_SET, LEARN_SERVER_ARGS:
#       other settings)
# Each run writes OUT/NAME-RUN.json (dtec-serve-load --json) and its table to
# OUT/summary.md with the server's CPU per decision and its own latency
# (its /metrics histogram, OUT/NAME-metrics.txt), after the wake-up
# lateness of a sleeping thread on each core (what the machine gives any
# thread).
# Usage: scripts/serve-bench.sh [BUILD_DIR] [OUT_DIR]
#   DURATION_S (default 20) seconds counted per run, after 1 s of warm-up;
#   REPEATS (default 3) runs of each measurement ((d) and (e) in turns);
#   PARTS (default "a b c d e f") the measurements to run;
#   OUT/medians.md: each measurement's median over its runs.
set -euo pipefail
build=${1:-build}
out=${2:-out/serve-bench}
duration=${DURATION_S:-20}
repeats=${REPEATS:-3}
parts=" ${PARTS:-a b c d e f} "
part() { [[ "$parts" == *" $1 "* ]]; }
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
  taskset -c "$server_cpu" "$build/dtec" ${quiet--q} serve --config configs/paper.toml --listen 127.0.0.1:0 \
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
# server_report NAME TICKS: the server's CPU over the run per decision it
# made (warm-up included; at 100 slots/s mostly its idle cost) and its own decision latency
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
per = 1e6 * cpu / total if total else float("nan")
print("server: %.2f s CPU over the run, %.1f us per decision it made; its own latency "
      "(report in -> decision out, %d decisions): p50 <= %s, p99 <= %s" %
      (cpu, per, total, bound(0.5), bound(0.99)))
json.dump({"cpu_s": cpu, "cpu_us_per_decision": per, "own_p50_at_most": bound(0.5),
           "own_p99_at_most": bound(0.99)}, open(sys.argv[1][:-5] + "-server.json", "w"))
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

if part a; then
echo "(a) K = 4, dt-opt, 1 session at 100 slots/s; in-process baseline; $repeats runs"
for r in $(seq "$repeats"); do
  measure "a-k4-open-$r" --algorithm dt-opt -- --sessions 1 --rate 100
  load "a-k4-in-process-$r" --in-process --algorithm dt-opt --sessions 1 --rate 100
done
fi

if part b; then
echo "(b) K = 16, dt-opt, 1 session at 100 slots/s; in-process baseline; $repeats runs"
for r in $(seq "$repeats"); do
  measure "b-k16-open-$r" --algorithm dt-opt "${k16[@]}" -- --sessions 1 --rate 100 "${k16[@]}"
  load "b-k16-in-process-$r" --in-process --algorithm dt-opt --sessions 1 --rate 100 "${k16[@]}"
done
fi

if part c; then
echo "(c) K = 4, 64 sessions closed loop, dt-opt and avg2k; in-process alike; $repeats runs"
for r in $(seq "$repeats"); do
  for algorithm in dt-opt avg2k; do
    measure "c-k4-closed-64-$algorithm-$r" --algorithm "$algorithm" -- --sessions 64 --closed
    load "c-k4-in-process-closed-64-$algorithm-$r" --in-process --algorithm "$algorithm" \
      --sessions 64 --closed
  done
done
fi

if part d; then
echo "(d) TLS against local credentials, $repeats turns"
for r in $(seq "$repeats"); do
  measure "d-local-$r" --algorithm dt-opt -- --sessions 1 --rate 100
  measure "d-tls-$r" --algorithm dt-opt --tls-cert "$tmp/cert.pem" --tls-key "$tmp/key.pem" -- \
    --tls-ca "$tmp/cert.pem" --tls-server-name localhost --sessions 1 --rate 100
done
fi

if part e; then
echo "(e) 1000 unauthenticated calls/s beside the load (each on a new connection; all on one), against none, $repeats turns"
for r in $(seq "$repeats"); do
  measure "e-quiet-$r" --algorithm dt-opt -- --sessions 1 --rate 100
  for flood in new reuse; do
    name="e-flood-$flood-$r"
    flood_args=()
    [ "$flood" = reuse ] && flood_args=(--reuse-connection)
    start_server "$name" --algorithm dt-opt
    # The flood (on the load's core) starts first and outlasts the measured run.
    # It stands for remote clients, so its own CPU yields to the measuring
    # load generator on their shared core (nice 10): what is measured is the
    # server's side of it.
    nice -n 10 taskset -c "$load_cpu" "$build/dtec-serve-load" --connect "127.0.0.1:$port" \
      --token-file "$tmp/bad-token" --attempts 1000 "${flood_args[@]}" \
      --duration-s "$((duration + 3))" --json "$out/$name-attempts.json" \
      --label "$name-attempts" >"$out/$name-attempts.txt" 2>&1 &
    flood_pid=$!
    sleep 1
    t0=$(cpu_ticks "$server_pid")
    load "$name" --connect "127.0.0.1:$port" --token-file "$tmp/token" --sessions 1 --rate 100
    server_report "$name" $(( $(cpu_ticks "$server_pid") - t0 ))
    wait "$flood_pid" || true
    { echo "## $name-attempts"; cat "$out/$name-attempts.txt"; } >>"$out/summary.md"
    curl -s "http://127.0.0.1:$metrics_port/metrics" | grep '^dtec_auth_failures_total' >>"$out/summary.md" || true
    stop_server
  done
done
fi

if part f; then
echo "(f) K = 4, FPER-CDDPG learning in 64 sessions at 1.875 slots/s, ${LEARN_DURATION_S:-170} s"
# LEARN_SET: the configuration override of server and load (a hash of it
# is checked at the handshake); LEARN_SERVER_ARGS: more for the server only
# (--learning sync, say).
read -r -a learn <<<"${LEARN_SET:---set agent.tuned.learning_starts=100}"
read -r -a learn_server <<<"${LEARN_SERVER_ARGS:-}"
saved_duration=$duration
duration=${LEARN_DURATION_S:-170}
name="f-learning-64-1"
quiet=""  # its log: checkpoints and fallbacks counted below
start_server "$name" --algorithm fper-cddpg "${learn[@]}" ${learn_server[@]+"${learn_server[@]}"}
unset quiet
# On the load's core: a curl started on the server's core every second
# delayed the decisions there by its start-up (p99 13.8 ms, every second slot).
( while kill -0 "$server_pid" 2>/dev/null; do
    curl -s "http://127.0.0.1:$metrics_port/metrics" | awk '/^dtec_learner_lag_rounds /{print $2}'
    sleep 1
  done ) >"$out/$name-lag.txt" 2>/dev/null &
taskset -a -p -c "$load_cpu" $! >/dev/null
sampler_pid=$!
t0=$(cpu_ticks "$server_pid")
load "$name" --connect "127.0.0.1:$port" --token-file "$tmp/token" --sessions 64 --rate 1.875 \
  --samples "$out/$name-samples.csv" "${learn[@]}"
server_report "$name" $(( $(cpu_ticks "$server_pid") - t0 ))
stop_server
wait "$sampler_pid" 2>/dev/null || true
# A round's first decisions (a learner's checkpoint is taken before them)
# apart from the others.
python3 - "$out/$name-samples.csv" "$(awk -F' = ' '/^slots_per_round/{print $2+0}' configs/paper.toml)" <<'PY' | tee -a "$out/summary.md"
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))
spr = int(sys.argv[2])
def q(v, p):
    v = sorted(v)
    return v[min(len(v) - 1, int(p * len(v)))] if v else float("nan")
for label, keep in (("a round's first decisions", lambda s: s % spr == 0),
                    ("the other decisions", lambda s: s % spr != 0)):
    v = [float(r["latency_ms"]) for r in rows if keep(int(r["slot"]))]
    print("%s: %d, p50 %.3f ms, p90 %.3f ms, p99 %.3f ms" % (label, len(v), q(v, .5), q(v, .9), q(v, .99)))
PY
sort -g "$out/$name-lag.txt" | tail -1 | sed 's/^/learner lag, the largest sample (rounds): /' | tee -a "$out/summary.md"
echo "checkpoints logged: $(grep -c 'event=checkpoint ' "$out/server-$name.log" || true); fallbacks logged: $(grep -c 'event=fallback' "$out/server-$name.log" || true)" | tee -a "$out/summary.md"
duration=$saved_duration
fi

# Each measurement's median over its runs (NAME-1, NAME-2, ...).
python3 - "$out" <<'PY' | tee "$out/medians.md"
import glob, json, os, re, statistics, sys
out = sys.argv[1]
runs = {}
for f in sorted(glob.glob(os.path.join(out, "*.json"))):
    m = re.match(r"(.*)-(\d+)\.json$", os.path.basename(f))
    if not m or m.group(1).endswith("-attempts"):
        continue
    r = json.load(open(f))
    if "latency_ms" not in r:
        continue
    server = f[:-5] + "-server.json"
    r["server"] = json.load(open(server)) if os.path.exists(server) else {}
    runs.setdefault(m.group(1), []).append(r)
med = lambda xs: statistics.median(xs) if xs else float("nan")
print("| measurement | runs | decisions/s | p50 ms | p90 ms | p99 ms | p99.9 ms | max ms | server CPU us/decision |")
print("|---|---|---|---|---|---|---|---|---|")
for name, rs in runs.items():
    l = lambda k: med([r["latency_ms"][k] for r in rs])
    cpu = [r["server"]["cpu_us_per_decision"] for r in rs if r["server"]]
    print("| %s | %d | %.0f | %.3f | %.3f | %.3f | %.3f | %.3f | %s |" % (
        name, len(rs), med([r["decisions_per_s"] for r in rs]), l("p50"), l("p90"), l("p99"),
        l("p99_9"), l("max"), "%.1f" % med(cpu) if cpu else "-"))
PY
echo "serve-bench: results in $out (summary.md, medians.md, *.json, *-metrics.txt)"
