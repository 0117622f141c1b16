#!/usr/bin/env bash
# A real single-node Slurm (Debian's slurm-wlm 22.05, with munge) on this
# machine, for testing the job-array scripts against the real scheduler.
#
#   scripts/slurm-local.sh up       install slurm-wlm if missing, write a
#                                   configuration, start munged, slurmctld and
#                                   slurmd, wait until the node is idle
#   scripts/slurm-local.sh down     stop exactly what `up` started (by PID and
#                                   start time), wait until those processes
#                                   have exited and been reaped, and remove
#                                   everything `up` created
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
# Each daemon runs in the foreground (munged -F, slurmctld -D, slurmd -D) as
# the child of a small keeper shell of its own (in its own session, so the
# caller's terminal signals reach neither) that waits on it: the daemon is
# reaped the moment it exits, whatever PID 1 does with orphans. `down` returns
# only once each daemon's PID is gone from /proc (a zombie still counts as
# there, as it does for pgrep); it then waits a few seconds at most for the
# keepers, which PID 1 reaps (a note, not a failure, if it has not).
#
# Both `up` and `down` are idempotent. Must run as root (it installs
# packages, runs munged as the munge user and the Slurm daemons as root).
#
# Environment:
#   DTEC_SLURM_STATE    state directory            [/tmp/dtec-slurm]
#   DTEC_SLURM_TIMEOUT  seconds to wait for a step [60]
#   DTEC_SLURM_PORT     slurmctld port; slurmd uses PORT+1 [6817]
set -euo pipefail

here=$(cd -- "$(dirname -- "${BASH_SOURCE[0]}")" && pwd)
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
# The state file holds KEY=VALUE lines: DIR, then for each daemon D (MUNGED,
# SLURMCTLD, SLURMD) as it starts D_PID, D_START (its start time, field 22 of
# /proc/PID/stat: with the PID it names one process, zombie or not, and never a
# recycled PID), D_KEEPER and D_KEEPER_START (its keeper shell). It is parsed,
# never sourced.
DIR=''
declare -A S=()

load_state() {
  DIR=''
  S=()
  [ -f "$state_file" ] || return 1
  local k v
  while IFS='=' read -r k v; do
    case $k in
      DIR) DIR=$v ;;
      MUNGED_* | SLURMCTLD_* | SLURMD_*) S[$k]=$v ;;
    esac
  done <"$state_file"
  return 0
}

record() { S[$1]=$2; echo "$1=$2" >>"$state_file"; }

# recorded NAME FIELD: the recorded FIELD (PID, START, KEEPER, KEEPER_START)
# of the daemon NAME, or empty.
recorded() { echo "${S[${1^^}_$2]:-}"; }

# proc_stat PID: ps_state, ps_ppid and ps_start of PID from /proc/PID/stat
# (fails if there is no such process, not even a zombie).
ps_state='' ps_ppid='' ps_start=''
proc_stat() {
  local line f
  [ -n "$1" ] || return 1
  read -r line 2>/dev/null <"/proc/$1/stat" || return 1
  read -r -a f <<<"${line##*) }"
  ps_state=${f[0]} ps_ppid=${f[1]} ps_start=${f[19]}
}

# exists PID START: that very process is still in /proc (running, exiting or a
# zombie not yet reaped).
exists() { [ -n "$2" ] && proc_stat "$1" && [ "$ps_start" = "$2" ]; }

# running PID START: exists and is not a zombie.
running() { exists "$1" "$2" && [ "$ps_state" != Z ]; }

# ours NAME: the daemon NAME is running, is NAME, is the process we started
# (start time) and was started on our directory (its command line names a file
# in $DIR). (A state file of an older slurm-local.sh has no start time: then
# the name and the command line alone.)
ours() {
  local name=$1 pid start comm cmdline
  pid=$(recorded "$name" PID) start=$(recorded "$name" START)
  [ -n "$pid" ] && [ -n "$DIR" ] || return 1
  proc_stat "$pid" && [ "$ps_state" != Z ] || return 1
  [ -z "$start" ] || [ "$ps_start" = "$start" ] || return 1
  comm=$(cat "/proc/$pid/comm" 2>/dev/null) || return 1
  [ "$comm" = "$name" ] || return 1
  cmdline=$(tr '\0' ' ' <"/proc/$pid/cmdline" 2>/dev/null) || return 1
  case $cmdline in *"$DIR/"*) return 0 ;; esac
  return 1
}

all_up() { ours munged && ours slurmctld && ours slurmd; }

slurm() { SLURM_CONF=$DIR/slurm.conf "$@"; }

# --- stopping: scripts/slurm-local-stop.sh (do_down and its helpers) --------
# shellcheck source=slurm-local-stop.sh
source "$here/slurm-local-stop.sh"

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
  local what=$1 i name pid
  shift
  for ((i = 0; i < timeout * 10; i++)); do
    if "$@" >/dev/null 2>&1; then return 0; fi
    # (running, not ours: a daemon may not have exec'd yet.)
    for name in munged slurmctld slurmd; do
      pid=$(recorded "$name" PID)
      [ -z "$pid" ] || running "$pid" "$(recorded "$name" START)" || fail_up "$name exited while waiting for $what"
    done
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

# The keeper shell, run as `setsid bash -c "$keeper" dtec-keeper OUT CMD...`
# (OUT and CMD are arguments, never part of the script). In a session of its
# own and with none of the caller's files open (so no caller's pipe stays
# open), it starts CMD, a daemon in the foreground, in / with stdout and
# stderr to OUT; then, deaf to HUP, INT, TERM and PIPE (the daemon keeps the
# default actions), it prints "KEEPER_PID DAEMON_PID" and waits on the daemon:
# the daemon is reaped the moment it exits, and the keeper exits with it.
# shellcheck disable=SC2016  # expanded by the keeper, not here
keeper='out=$1
shift
for f in /proc/self/fd/*; do n=${f##*/}; [ "$n" -gt 2 ] && exec {n}>&-; done
cd / || exit 1
"$@" </dev/null >"$out" 2>&1 &
trap "" HUP INT TERM PIPE
echo "$$ $!"
exec >/dev/null
wait "$!"'

# start_daemon NAME CMD...: start CMD under its keeper; record both.
start_daemon() {
  local name=$1 key=${1^^} kpid='' pid=''
  shift
  read -r kpid pid < <(setsid bash -c "$keeper" dtec-keeper "$DIR/$name.out" "$@" </dev/null 2>/dev/null) || true
  if [ -z "$pid" ] || [ -z "$kpid" ]; then fail_up "could not start $name"; fi
  record "${key}_PID" "$pid"
  # (A start time read fails only if it is gone already: wait_for says so.)
  if proc_stat "$pid"; then record "${key}_START" "$ps_start"; fi
  if proc_stat "$kpid"; then
    record "${key}_KEEPER" "$kpid"
    record "${key}_KEEPER_START" "$ps_start"
  fi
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
    DIR=''
    S=()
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

  start_daemon munged setpriv --reuid=munge --regid=munge --init-groups \
    munged -F --socket="$DIR/munge/munge.socket.2" --key-file="$DIR/munge/munge.key" \
    --pid-file="$DIR/munge/munged.pid" --log-file="$DIR/munged.log" \
    --seed-file="$DIR/munge/munged.seed"
  wait_for "munged's socket" munge_works

  start_daemon slurmctld slurmctld -D -f "$DIR/slurm.conf"
  wait_for "slurmctld to answer" slurm sinfo -h

  start_daemon slurmd slurmd -D -f "$DIR/slurm.conf" -N "$host"
  wait_for "node $host to be idle" node_idle
  trap - INT TERM

  say "up: node $host idle, $(slurm sinfo -h -o '%c CPUs, %m MB') ($DIR)"
  say "SLURM_CONF=$DIR/slurm.conf  (eval \"\$($(printf %q "$0") env)\")"
}

do_status() {
  if load_state && all_up; then
    say "up ($DIR): munged $(recorded munged PID), slurmctld $(recorded slurmctld PID), slurmd $(recorded slurmd PID)"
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
  if ! load_state || ! all_up; then die "not up (run: $(printf %q "$0") up)"; fi
  printf 'export SLURM_CONF=%q\n' "$DIR/slurm.conf"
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
