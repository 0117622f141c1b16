#!/usr/bin/env bash
# A real single-node Slurm (Debian's slurm-wlm 22.05, with munge) on this
# machine, for testing the job-array scripts against the real scheduler.
#
#   scripts/slurm-local.sh up       install slurm-wlm if missing, write a
#                                   configuration, start munged, slurmctld and
#                                   slurmd, wait until the node is idle
#   scripts/slurm-local.sh down     stop exactly what `up` started (by PID) and
#                                   remove everything it created
#   scripts/slurm-local.sh status   exit 0 and print the node if up, 3 if not
#   scripts/slurm-local.sh env      print `export SLURM_CONF=...` for callers:
#                                   eval "$(scripts/slurm-local.sh env)"
#
# Everything lives in one temporary directory of its own (mktemp -d
# /tmp/dtec-slurm.XXXXXX): slurm.conf, munge key, socket and seed, daemon
# state, spool, PID and log files. Its location and the daemons' PIDs are
# recorded in the state file $DTEC_SLURM_STATE/state (default
# /tmp/dtec-slurm/state). Nothing is written to /etc or /run: the daemons are
# started with `-f` on our slurm.conf, every client command gets SLURM_CONF,
# and munged runs on its own socket and key (slurm.conf's AuthInfo=socket=).
# The only lasting change is the installed packages (and the users munge and
# slurm that they create); `down` leaves those.
#
# Both `up` and `down` are idempotent. Must run as root (it installs
# packages, runs munged as the munge user and the Slurm daemons as root).
#
# Environment:
#   DTEC_SLURM_STATE    state directory            [/tmp/dtec-slurm]
#   DTEC_SLURM_TIMEOUT  seconds to wait for a step [60]
#   DTEC_SLURM_PORT     slurmctld port; slurmd uses PORT+1 [6817]
set -euo pipefail

here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
state_dir=${DTEC_SLURM_STATE:-/tmp/dtec-slurm}
state_file=$state_dir/state
timeout=${DTEC_SLURM_TIMEOUT:-60}
ctld_port=${DTEC_SLURM_PORT:-6817}
marker=.dtec-slurm-local   # in the temporary directory: proves it is ours

say() { echo "slurm-local: $*"; }
die() { echo "slurm-local: error: $*" >&2; exit 1; }

usage() {
  sed -n '2,/^set -euo/p' "${BASH_SOURCE[0]}" | sed '$d; s/^# \{0,1\}//' >&2
  exit 2
}

# --- state ------------------------------------------------------------------
# The state file holds KEY=VALUE lines: DIR, then MUNGED_PID, SLURMCTLD_PID,
# SLURMD_PID as each daemon starts. It is parsed, never sourced.
DIR='' MUNGED_PID='' SLURMCTLD_PID='' SLURMD_PID=''

load_state() {
  DIR='' MUNGED_PID='' SLURMCTLD_PID='' SLURMD_PID=''
  [ -f "$state_file" ] || return 1
  local k v
  while IFS='=' read -r k v; do
    case $k in
      DIR) DIR=$v ;;
      MUNGED_PID) MUNGED_PID=$v ;;
      SLURMCTLD_PID) SLURMCTLD_PID=$v ;;
      SLURMD_PID) SLURMD_PID=$v ;;
    esac
  done <"$state_file"
  return 0
}

record() { echo "$1=$2" >>"$state_file"; }

# ours PID NAME: PID is alive, is NAME, and was started on our directory (its
# command line names a file in $DIR), so a recycled PID is never mistaken.
ours() {
  local pid=$1 name=$2 comm cmdline
  [ -n "$pid" ] && [ -n "$DIR" ] || return 1
  comm=$(cat "/proc/$pid/comm" 2>/dev/null) || return 1
  [ "$comm" = "$name" ] || return 1
  cmdline=$(tr '\0' ' ' <"/proc/$pid/cmdline" 2>/dev/null) || return 1
  case $cmdline in *"$DIR/"*) return 0 ;; esac
  return 1
}

all_up() {
  ours "$MUNGED_PID" munged && ours "$SLURMCTLD_PID" slurmctld && ours "$SLURMD_PID" slurmd
}

slurm() { SLURM_CONF=$DIR/slurm.conf "$@"; }

# --- stopping ---------------------------------------------------------------
# stop PID NAME: TERM, wait up to 15 s, then KILL.
stop() {
  local pid=$1 name=$2 i
  ours "$pid" "$name" || return 0
  kill -TERM "$pid" 2>/dev/null || true
  for ((i = 0; i < 150; i++)); do
    ours "$pid" "$name" || { say "stopped $name (pid $pid)"; return 0; }
    sleep 0.1
  done
  say "$name (pid $pid) did not stop after TERM within 15 s; sending KILL"
  kill -KILL "$pid" 2>/dev/null || true
  for ((i = 0; i < 50; i++)); do
    ours "$pid" "$name" || return 0
    sleep 0.1
  done
  die "could not stop $name (pid $pid)"
}

# Job steps (slurmstepd) outlive slurmd, so cancel every job first and wait
# until none is left on the node.
cancel_jobs() {
  ours "$SLURMCTLD_PID" slurmctld || return 0
  local jobs i
  jobs=$(slurm squeue -h -o %i 2>/dev/null || true)
  [ -n "$jobs" ] || return 0
  say "cancelling jobs: ${jobs//$'\n'/ }"
  # shellcheck disable=SC2086
  slurm scancel $jobs 2>/dev/null || true
  # Without slurmd the jobs cannot finish: stop_leftovers ends their steps.
  ours "$SLURMD_PID" slurmd || return 0
  for ((i = 0; i < timeout * 10; i++)); do
    [ -z "$(slurm squeue -h -o %i 2>/dev/null || true)" ] && return 0
    sleep 0.1
  done
  say "jobs still listed after ${timeout} s: $(slurm squeue -h -o '%i %T' 2>/dev/null | tr '\n' ' ')"
}

# Live processes (not zombies) that use our directory: their command line,
# working directory or an open file is in it. After the daemons have stopped
# these can only be what they left: a job step (slurmstepd keeps slurmd.log
# open), slurmscriptd.
leftovers() {
  local p pid line st comm args f
  [ -n "$DIR" ] || return 0
  for p in /proc/[0-9]*; do
    pid=${p#/proc/}
    read -r line 2>/dev/null <"$p/stat" || continue
    st=${line##*) }
    st=${st%% *}
    [ "$st" != Z ] || continue
    comm=${line#*(}
    comm=${comm%)*}
    args=()
    mapfile -d '' args 2>/dev/null <"$p/cmdline" || continue
    case " ${args[*]} " in *"$DIR/"*) echo "$pid"; continue ;; esac
    # Open files and working directory: only the Slurm and munge processes
    # (readlink per file descriptor is slow over every process).
    case $comm in slurm* | munge*) ;; *) continue ;; esac
    for f in "$p/cwd" "$p"/fd/*; do
      case $(readlink "$f" 2>/dev/null) in
        "$DIR" | "$DIR"/*) echo "$pid"; break ;;
      esac
    done
  done
}

# with_descendants PID...: those PIDs and all their live descendants (a job
# step's tasks do not mention our directory, but are children of its step).
with_descendants() {
  local p line rest st ppid queue=("$@") out=() x
  local -A kids=() seen=()
  for p in /proc/[0-9]*; do
    read -r line 2>/dev/null <"$p/stat" || continue
    rest=${line##*) }
    read -r st ppid _ <<<"$rest"
    [ "$st" != Z ] || continue
    kids[$ppid]+=" ${p#/proc/}"
  done
  while [ ${#queue[@]} -gt 0 ]; do
    x=${queue[0]}
    queue=("${queue[@]:1}")
    [ -z "${seen[$x]:-}" ] || continue
    seen[$x]=1
    out+=("$x")
    # shellcheck disable=SC2206  # a list of PIDs
    [ -z "${kids[$x]:-}" ] || queue+=(${kids[$x]})
  done
  echo "${out[@]}"
}

alive() {
  local line st
  read -r line 2>/dev/null <"/proc/$1/stat" || return 1
  st=${line##*) }
  [ "${st%% *}" != Z ]
}

stop_leftovers() {
  local pids pid i left
  pids=$(leftovers)
  [ -n "$pids" ] || return 0
  # shellcheck disable=SC2086  # a list of PIDs
  pids=$(with_descendants $pids)
  for pid in $pids; do
    say "stopping leftover $(cat "/proc/$pid/comm" 2>/dev/null || echo process) (pid $pid)"
    kill -TERM "$pid" 2>/dev/null || true
  done
  for ((i = 0; i < 50; i++)); do
    left=''
    for pid in $pids; do alive "$pid" && left+=" $pid"; done
    [ -n "$left" ] || break
    sleep 0.1
  done
  if [ -n "$left" ]; then
    say "sending KILL to what did not stop after TERM within 5 s:$left"
    for pid in $left; do kill -KILL "$pid" 2>/dev/null || true; done
    sleep 0.5
  fi
  pids=$(leftovers)
  [ -z "$pids" ] || die "processes still using $DIR after KILL: ${pids//$'\n'/ }"
}

remove_dir() {
  [ -n "$DIR" ] || return 0
  if [ -d "$DIR" ]; then
    [ -e "$DIR/$marker" ] || die "$DIR has no $marker file; not removing it (remove $state_file by hand if it is stale)"
    rm -rf -- "$DIR"
    say "removed $DIR"
  fi
}

do_down() {
  if ! load_state; then
    if [ -d "$state_dir" ]; then rmdir -- "$state_dir" 2>/dev/null || true; fi
    say "not up (no $state_file); nothing to do"
    return 0
  fi
  cancel_jobs
  stop "$SLURMD_PID" slurmd
  stop "$SLURMCTLD_PID" slurmctld
  stop "$MUNGED_PID" munged
  stop_leftovers
  remove_dir
  rm -f -- "$state_file"
  rmdir -- "$state_dir" 2>/dev/null || true
  say "down"
}

# --- starting ---------------------------------------------------------------
# The end of each daemon's log (its .out, stdout and stderr, where the daemon
# failed before opening its log file).
log_tails() {
  local d f
  for d in munged slurmctld slurmd; do
    f=$DIR/$d.log
    [ -s "$f" ] || f=$DIR/$d.out
    [ -s "$f" ] || continue
    echo "----- last lines of $f" >&2
    tail -n 8 "$f" >&2
  done
}

fail_up() {
  echo "slurm-local: error: $*" >&2
  log_tails
  if grep -qs 'Address already in use' "$DIR"/*.log "$DIR"/*.out; then
    echo "slurm-local: hint: port $ctld_port or $((ctld_port + 1)) is taken (another Slurm?); choose others with DTEC_SLURM_PORT=N" >&2
  fi
  echo "slurm-local: stopping what was started" >&2
  do_down >&2 || true
  exit 1
}

# wait_for WHAT CMD...: poll CMD every 0.1 s until it succeeds; fail with the
# logs after $timeout s, or as soon as a daemon we started has died.
wait_for() {
  local what=$1 i
  shift
  for ((i = 0; i < timeout * 10; i++)); do
    if "$@" >/dev/null 2>&1; then return 0; fi
    # (kill -0: our own children, just started; `ours` would fail until
    # they have exec'd.)
    if [ -n "$MUNGED_PID" ] && ! kill -0 "$MUNGED_PID" 2>/dev/null; then fail_up "munged exited while waiting for $what"; fi
    if [ -n "$SLURMCTLD_PID" ] && ! kill -0 "$SLURMCTLD_PID" 2>/dev/null; then fail_up "slurmctld exited while waiting for $what"; fi
    if [ -n "$SLURMD_PID" ] && ! kill -0 "$SLURMD_PID" 2>/dev/null; then fail_up "slurmd exited while waiting for $what"; fi
    sleep 0.1
  done
  fail_up "timed out after ${timeout} s waiting for $what"
}

munge_works() {
  munge -n --socket="$DIR/munge/munge.socket.2" | unmunge --socket="$DIR/munge/munge.socket.2"
}

node_idle() {
  [ "$(slurm sinfo -h -o %t 2>/dev/null)" = idle ]
}

install_slurm() {
  local cmd
  for cmd in slurmctld slurmd sbatch munged mungekey setpriv; do
    command -v "$cmd" >/dev/null 2>&1 || { bash "$here/install-deps.sh" slurm-wlm; break; }
  done
  for cmd in slurmctld slurmd sbatch squeue sinfo scancel munged munge unmunge mungekey setpriv; do
    command -v "$cmd" >/dev/null 2>&1 || die "$cmd not found after installing slurm-wlm"
  done
  id munge >/dev/null 2>&1 || die "user munge does not exist (the munge package creates it)"
}

write_conf() {
  local host=$1 hw
  # The node's hardware as slurmd sees it ("CPUs=2 Boards=1 ... RealMemory=N").
  hw=$(slurmd -C | sed -n 's/^NodeName=[^ ]* //p')
  [ -n "$hw" ] || die "slurmd -C printed no node line"
  cat >"$DIR/slurm.conf" <<EOF
# Written by scripts/slurm-local.sh up; removed by down.
ClusterName=dtec-local
SlurmctldHost=$host(127.0.0.1)
SlurmctldPort=$ctld_port
SlurmdPort=$((ctld_port + 1))
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$DIR/munge/munge.socket.2
StateSaveLocation=$DIR/ctld-state
SlurmdSpoolDir=$DIR/slurmd-spool
SlurmctldPidFile=$DIR/slurmctld.pid
SlurmdPidFile=$DIR/slurmd.pid
SlurmctldLogFile=$DIR/slurmctld.log
SlurmdLogFile=$DIR/slurmd.log
PlugStackConfig=$DIR/plugstack.conf
MailProg=/bin/true
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
MpiDefault=none
ReturnToService=2
KillWait=5
# A job whose dependency can never be met (e.g. merge after a failed shard)
# is cancelled instead of pending forever, so sbatch --wait on it returns.
DependencyParameters=kill_invalid_depend
NodeName=$host NodeAddr=127.0.0.1 $hw State=UNKNOWN
PartitionName=local Nodes=ALL Default=YES MaxTime=INFINITE State=UP
EOF
  : >"$DIR/plugstack.conf"
}

do_up() {
  [ "$(id -u)" -eq 0 ] || die "must run as root (munged runs as the munge user, the slurm daemons as root)"
  if load_state; then
    if all_up; then
      say "already up ($DIR); SLURM_CONF=$DIR/slurm.conf"
      return 0
    fi
    say "stale state in $state_file (a daemon is gone); cleaning it up first"
    do_down
    DIR='' MUNGED_PID='' SLURMCTLD_PID='' SLURMD_PID=''
  fi

  install_slurm

  local host
  host=$(uname -n)
  host=${host%%.*}
  [ -n "$host" ] || die "empty host name (uname -n)"

  mkdir -p "$state_dir"
  if [ -L "$state_dir" ] || [ ! -O "$state_dir" ]; then
    die "$state_dir is not a directory owned by $(id -un); set DTEC_SLURM_STATE to another directory"
  fi
  chmod 0700 "$state_dir"
  DIR=$(mktemp -d /tmp/dtec-slurm.XXXXXX)
  chmod 0755 "$DIR"   # munged (as munge) must reach its directory below
  : >"$DIR/$marker"
  : >"$state_file"
  record DIR "$DIR"
  trap 'fail_up "interrupted"' INT TERM

  # munge: own key, socket, PID, log and seed, in a directory owned by munge.
  # (munged wants its socket's directory searchable by all, as /run/munge.)
  mkdir -m 0700 "$DIR/ctld-state" "$DIR/slurmd-spool"
  mkdir -m 0755 "$DIR/munge"
  chown munge:munge "$DIR/munge"
  mungekey --create --keyfile="$DIR/munge/munge.key" >/dev/null 2>&1 \
    || fail_up "mungekey --create --keyfile=$DIR/munge/munge.key failed"
  chown munge:munge "$DIR/munge/munge.key"
  chmod 0400 "$DIR/munge/munge.key"
  write_conf "$host"

  # Each daemon gets a session of its own (setsid), so that the caller's
  # terminal signals do not reach it: only `down` stops it. setsid and
  # setpriv both exec, so $! is the daemon's own PID.
  setsid setpriv --reuid=munge --regid=munge --init-groups \
    munged -F --socket="$DIR/munge/munge.socket.2" --key-file="$DIR/munge/munge.key" \
    --pid-file="$DIR/munge/munged.pid" --log-file="$DIR/munged.log" \
    --seed-file="$DIR/munge/munged.seed" \
    </dev/null >"$DIR/munged.out" 2>&1 &
  MUNGED_PID=$!
  record MUNGED_PID "$MUNGED_PID"
  wait_for "munged's socket" munge_works

  setsid slurmctld -D -f "$DIR/slurm.conf" </dev/null >"$DIR/slurmctld.out" 2>&1 &
  SLURMCTLD_PID=$!
  record SLURMCTLD_PID "$SLURMCTLD_PID"
  wait_for "slurmctld to answer" slurm sinfo -h

  setsid slurmd -D -f "$DIR/slurm.conf" -N "$host" </dev/null >"$DIR/slurmd.out" 2>&1 &
  SLURMD_PID=$!
  record SLURMD_PID "$SLURMD_PID"
  wait_for "node $host to be idle" node_idle
  trap - INT TERM

  say "up: node $host idle, $(slurm sinfo -h -o '%c CPUs, %m MB') ($DIR)"
  say "SLURM_CONF=$DIR/slurm.conf  (eval \"\$($0 env)\")"
}

do_status() {
  if load_state && all_up; then
    say "up ($DIR): munged $MUNGED_PID, slurmctld $SLURMCTLD_PID, slurmd $SLURMD_PID"
    slurm sinfo
    return 0
  fi
  if [ -f "$state_file" ]; then
    say "not up (stale $state_file: a daemon is gone; \`down\` cleans it up)"
  else
    say "not up"
  fi
  return 3
}

do_env() {
  if ! load_state || ! all_up; then die "not up (run: $0 up)"; fi
  echo "export SLURM_CONF=$DIR/slurm.conf"
}

[ $# -eq 1 ] || usage
case $1 in
  up) do_up ;;
  down) do_down ;;
  status) do_status ;;
  env) do_env ;;
  -h | --help | help) usage ;;
  *) usage ;;
esac
