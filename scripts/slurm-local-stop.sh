# The stopping half of scripts/slurm-local.sh (`down`), which sources it:
# its functions use that script's state (S, DIR, state_file, ...) and
# helpers (say, die, ours, running, recorded, slurm). Not run on its own.

# --- stopping ---------------------------------------------------------------
# wait_gone SECONDS PID START: poll until that process has left /proc.
wait_gone() {
  local n=$(($1 * 10)) i
  for ((i = 0; i < n; i++)); do
    exists "$2" "$3" || return 0
    sleep 0.1
  done
  ! exists "$2" "$3"
}

# stop NAME: TERM, wait up to 15 s, then KILL; return once the process is gone
# from /proc, reaped, not merely exiting or a zombie.
stop() {
  local name=$1 pid start
  pid=$(recorded "$name" PID) start=$(recorded "$name" START)
  [ -n "$pid" ] || return 0
  if [ -z "$start" ]; then
    # An older state file: identify it the old way, then by its start time.
    ours "$name" || return 0
    proc_stat "$pid" || return 0
    start=$ps_start
  fi
  exists "$pid" "$start" || return 0
  kill -TERM "$pid" 2>/dev/null || true
  if wait_gone 15 "$pid" "$start"; then say "stopped $name (pid $pid)"; return 0; fi
  if [ "$ps_state" != Z ]; then
    say "$name (pid $pid) did not stop after TERM within 15 s; sending KILL"
    kill -KILL "$pid" 2>/dev/null || true
    if wait_gone 5 "$pid" "$start"; then say "killed $name (pid $pid)"; return 0; fi
  fi
  if [ "$ps_state" = Z ]; then
    die "$name (pid $pid) has exited but is still a zombie: its parent (pid $ps_ppid, $(cat "/proc/$ps_ppid/comm" 2>/dev/null || echo '?')) has not reaped it"
  fi
  die "could not stop $name (pid $pid)"
}

# wait_reaped PID:START...: wait up to 5 s until those processes (already
# stopped: keepers, leftovers) are gone from /proc. PID 1 reaps what was
# orphaned, on this kind of machine up to about a second late; one it never
# reaps is only noted, since nothing of ours can reap it.
wait_reaped() {
  local i x left
  for ((i = 0; i <= 50; i++)); do
    left=''
    for x in "$@"; do exists "${x%%:*}" "${x#*:}" && left+=" ${x%%:*}"; done
    [ -n "$left" ] || return 0
    [ "$i" -lt 50 ] && sleep 0.1
  done
  say "note: not yet reaped by their parent after 5 s (zombies, harmless):$left"
}

# Job steps (slurmstepd) outlive slurmd, so cancel every job first and wait
# until none is left on the node.
cancel_jobs() {
  ours slurmctld || return 0
  local jobs i
  jobs=$(slurm squeue -h -o %i 2>/dev/null || true)
  [ -n "$jobs" ] || return 0
  say "cancelling jobs: ${jobs//$'\n'/ }"
  # shellcheck disable=SC2086
  slurm scancel $jobs 2>/dev/null || true
  # Without slurmd the jobs cannot finish: stop_leftovers ends their steps.
  ours slurmd || return 0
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

# What down has stopped and waits on at the end (wait_reaped): PID:START.
stopped=()

stop_leftovers() {
  local pids pid i left
  pids=$(leftovers)
  [ -n "$pids" ] || return 0
  # shellcheck disable=SC2086  # a list of PIDs
  pids=$(with_descendants $pids)
  for pid in $pids; do
    say "stopping leftover $(cat "/proc/$pid/comm" 2>/dev/null || echo process) (pid $pid)"
    if proc_stat "$pid"; then stopped+=("$pid:$ps_start"); fi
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
  stop slurmd
  stop slurmctld
  stop munged
  # Each keeper exits as soon as it has reaped its daemon (so it is no
  # leftover); PID 1 reaps the keeper.
  local name kpid kstart i
  stopped=()
  for name in slurmd slurmctld munged; do
    kpid=$(recorded "$name" KEEPER) kstart=$(recorded "$name" KEEPER_START)
    if [ -z "$kpid" ] || [ -z "$kstart" ]; then continue; fi
    stopped+=("$kpid:$kstart")
    for ((i = 0; i < 50; i++)); do running "$kpid" "$kstart" || break; sleep 0.1; done
  done
  stop_leftovers
  wait_reaped "${stopped[@]}"
  remove_dir
  rm -f -- "$state_file"
  rmdir -- "$state_dir" 2>/dev/null || true
  say "down"
}
