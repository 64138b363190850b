# shellcheck shell=bash
# slurm_local.sh: a real single-node Slurm cluster (munged + slurmctld + slurmd) on localhost,
# for tests. Everything lives in one temporary directory (config, munge key and socket, state,
# spool, logs, pid files); nothing in /etc or /var is used or changed, and free ports are picked
# for each run, so two runs (or a system Slurm) do not clash. Needs the Debian packages
# slurm-wlm and munge (Slurm 22.05) and, for slurmd, root.
#
# Use from a test script (bash; `set -euo pipefail` is fine):
#
#   source "$(dirname "$0")/slurm_local.sh"
#   trap slurm_local_stop EXIT              # or call it from the test's own EXIT trap
#   slurm_local_start || exit 77            # prints "slurm_local: cannot start: <reason>"
#   sbatch --array=0-2 --output="$SLURM_LOCAL_DIR/job-%A_%a.out" job.sh
#   slurm_local_wait_jobs 300 || { slurm_local_logs; exit 1; }
#   slurm_local_stop                        # idempotent; the trap may call it again
#
# Functions:
#   slurm_local_available         0 if the binaries are there and we can run slurmd; else
#                                 prints "slurm_local: cannot start: <reason>" and returns 1.
#   slurm_local_start [WORKDIR]   starts munged, slurmctld and slurmd and waits (at most
#                                 $SLURM_LOCAL_TIMEOUT s, default 30) for the node to be idle.
#                                 WORKDIR (created if missing; keep its path under 80 characters:
#                                 Unix socket paths are short) holds everything; default: a new
#                                 mktemp -d directory, removed by slurm_local_stop. Returns 0
#                                 with the exports below, or 1 after printing the one line
#                                 "slurm_local: cannot start: <reason>" on stdout (the reason
#                                 quotes the failing daemon's fatal/error log lines) and
#                                 stopping what it started. Unsets inherited SLURM_* variables.
#   slurm_local_stop              cancels all jobs, stops the daemons and any job step left,
#                                 removes the directory if slurm_local_start made it
#                                 (SLURM_LOCAL_KEEP=1 keeps it). Always returns 0; safe to call
#                                 twice or when start failed or never ran.
#   slurm_local_wait_idle [SECS]  waits until the node is idle (no job running); 1 on timeout.
#   slurm_local_wait_jobs [SECS]  waits (default 600 s) until squeue lists no job; 1 on timeout.
#                                 Quicker than `sbatch --wait`, which polls at growing intervals
#                                 (a 5 s array job returns after 10 s). There is no accounting
#                                 (no sacct): tests judge jobs by the files they write.
#   slurm_local_logs              prints the tails of the daemons' logs (for a failure report).
#
# Exported by slurm_local_start: SLURM_CONF (what every Slurm command reads), SLURM_LOCAL_DIR,
# SLURM_LOCAL_NODE (node name), SLURM_LOCAL_CPUS, SLURM_LOCAL_PARTITION (debug),
# SLURM_LOCAL_CTLD_PORT, SLURM_LOCAL_SLURMD_PORT. Inherited SLURM_*/SBATCH_*/SALLOC_*/SRUN_*
# variables (as inside a real Slurm job) are unset so that they do not steer the commands.
#
# Settings (environment): SLURM_LOCAL_TIMEOUT (s per daemon to come up, default 30),
# SLURM_LOCAL_KEEP=1 (keep the directory), SLURM_LOCAL_DEBUG (SlurmctldDebug/SlurmdDebug level,
# default info), SLURM_LOCAL_EXTRA_CONF (lines appended to slurm.conf), SLURM_LOCAL_PORT (first
# slurmctld port to try, slurmd gets the next; default: a free pair in 20000-29999),
# SLURM_LOCAL_MAX_SECONDS (watchdog's limit, default 7200).
#
# Cluster: one node with the CPUs `slurmd -C` reports, select/cons_tres with CR_Core (an array
# job runs one task per core at once), RealMemory = the machine's but at most 1024 MB (memory is
# not a consumable; a job asking --mem above it is refused), proctrack/linuxproc, no cgroups, no
# accounting, partition "debug" without time limit, jobs run as the submitting user (root).
# SLURM_LOCAL_EXTRA_CONF lines come last, and in slurm.conf the last value of a key wins.
#
# A watchdog (this file run as a script, in its own session) stops the cluster if the shell that
# started it dies without calling slurm_local_stop (e.g. ctest killed it on timeout), or after
# $SLURM_LOCAL_MAX_SECONDS. The daemons fork into the background with their output in files, so
# they never hold the test's stdout (ctest would wait for it) nor show up in the caller's `wait`.
# In CMake, give the test SKIP_RETURN_CODE 77 so that "cannot start" counts as skipped.

_slurm_local_fail() {
  echo "slurm_local: cannot start: $*"
  return 1
}

# What went wrong, on one line, from daemon logs/outputs: the last "fatal" line, else the last
# three "error" lines (without the harmless PMIx ones), else the last line; no timestamps.
_slurm_local_why() {
  local f files=() text="" noise='pmix|MPI: Cannot create context|specified more than once|state file|NOTE: Trying backup'

  for f in "$@"; do [[ -s $f ]] && files+=("$f"); done
  ((${#files[@]})) || { echo "(nothing in its log)"; return 0; }
  text=$(cat "${files[@]}" | grep -vE "$noise" || true)
  text=$( (grep -i 'fatal' <<<"$text" | tail -n 1) || true)
  [[ -n $text ]] || text=$(cat "${files[@]}" | grep -vE "$noise" |
    grep -i 'error' | tail -n 3 || true)
  [[ -n $text ]] || text=$(cat "${files[@]}" | tail -n 1 || true)
  sed -E 's/^\[[^]]*\] //; s/[[:space:]]+/ /g; s/ $//' <<<"$text" | awk 'NF { printf "%s%s", (n++ ? " | " : ""), $0 } END { print "" }'
}

# 0 if the daemon of pid file $1, started at second $2, has died (or never wrote its pid file
# within 5 s). Remembers the pid it saw in the variable named $3.
_slurm_local_gone() {
  local pid
  if pid=$(_slurm_local_pid "$1"); then
    printf -v "$3" '%s' "$pid"
    return 1
  fi
  if [[ -n ${!3} ]]; then return 0; fi
  ((SECONDS - $2 > 5))
}

slurm_local_available() {
  local b
  # The daemons are in /usr/sbin, which a non-login PATH may lack.
  case ":$PATH:" in *:/usr/sbin:*) ;; *) export PATH="$PATH:/usr/sbin" ;; esac
  for b in munged munge unmunge slurmctld slurmd sinfo sbatch squeue scancel scontrol timeout setsid ps; do
    if ! command -v "$b" >/dev/null 2>&1; then
      _slurm_local_fail "$b not found (apt-get install slurm-wlm munge)"
      return 1
    fi
  done
  if [[ $(id -u) -ne 0 ]]; then
    _slurm_local_fail "not root (slurmd must run as root to start job steps)"
    return 1
  fi
  return 0
}

# A TCP port pair (p, p+1) that nothing on this machine uses, below the ephemeral range.
_slurm_local_free_ports() {
  local used p i
  used=$(cat /proc/net/tcp /proc/net/tcp6 2>/dev/null | awk '$1 ~ /^[0-9]+:$/ { n = split($2, a, ":"); print a[n] }' |
    while read -r hex; do [[ $hex =~ ^[0-9A-Fa-f]+$ ]] && echo $((16#$hex)); done | sort -u || true)
  for ((i = 0; i < 200; i++)); do
    p=$((20000 + (RANDOM * 32768 + RANDOM) % 5000 * 2))
    if ! grep -qxE "$p|$((p + 1))" <<<"$used"; then
      echo "$p"
      return 0
    fi
  done
  return 1
}

# Runs a Slurm client command with the local config and a time limit.
_slurm_local_cmd() {
  SLURM_CONF="$SLURM_LOCAL_DIR/slurm.conf" timeout 15 "$@"
}

_slurm_local_pid() { # pid from a pid file if that process is alive
  local f=$1 pid
  [[ -s $f ]] || return 1
  pid=$(head -n 1 "$f" 2>/dev/null || true)
  [[ $pid =~ ^[0-9]+$ ]] && kill -0 "$pid" 2>/dev/null && echo "$pid"
}

_slurm_local_write_conf() {
  local d=$1 node=$2 hw=$3 port=$4 mem=$5 comm=$6 user
  user=$(id -un)
  cat >"$d/slurm.conf" <<EOF
# Written by tests/cli/slurm_local.sh for a single-node test cluster.
ClusterName=slurmlocal
SlurmctldHost=$node(127.0.0.1)
SlurmUser=$user
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$d/munge/munge.socket
SlurmctldPort=$port
SlurmdPort=$((port + 1))
${comm:+CommunicationParameters=$comm}
StateSaveLocation=$d/state
SlurmdSpoolDir=$d/spool
SlurmctldPidFile=$d/run/slurmctld.pid
SlurmdPidFile=$d/run/slurmd.pid
SlurmctldLogFile=$d/log/slurmctld.log
SlurmdLogFile=$d/log/slurmd.log
SlurmctldDebug=${SLURM_LOCAL_DEBUG:-info}
SlurmdDebug=${SLURM_LOCAL_DEBUG:-info}
MailProg=/bin/true
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
SchedulerType=sched/backfill
MpiDefault=none
ReturnToService=2
KillWait=5
InactiveLimit=0
NodeName=$node NodeAddr=127.0.0.1 $hw RealMemory=$mem State=UNKNOWN
PartitionName=debug Nodes=ALL Default=YES MaxTime=INFINITE State=UP
${SLURM_LOCAL_EXTRA_CONF:-}
EOF
}

# Node state word from sinfo ("idle", "mixed", "down*", ...), or "" if slurmctld does not answer.
_slurm_local_node_state() {
  _slurm_local_cmd sinfo -h -N -n "$SLURM_LOCAL_NODE" -o '%T' 2>/dev/null | head -n 1 || true
}

slurm_local_wait_idle() {
  local secs=${1:-30} end state
  end=$((SECONDS + secs))
  while ((SECONDS < end)); do
    state=$(_slurm_local_node_state)
    [[ $state == idle ]] && return 0
    sleep 0.5
  done
  echo "slurm_local: node $SLURM_LOCAL_NODE not idle after ${secs}s (state: ${state:-no answer})"
  return 1
}

slurm_local_wait_jobs() {
  local secs=${1:-600} end left=""
  end=$((SECONDS + secs))
  while ((SECONDS < end)); do
    left=$(_slurm_local_cmd squeue -h -o %i 2>/dev/null) || left="(squeue failed)"
    [[ -z $left ]] && return 0
    sleep 0.5
  done
  echo "slurm_local: jobs still queued after ${secs}s: $(tr '\n' ' ' <<<"$left")"
  return 1
}

slurm_local_logs() {
  local f
  for f in "${SLURM_LOCAL_DIR:-/nonexistent}"/log/*.log "${SLURM_LOCAL_DIR:-/nonexistent}"/munge/munged.log; do
    [[ -f $f ]] || continue
    echo "== $f"
    tail -n 20 "$f" || true
  done
}

slurm_local_start() {
  local d=${1:-} owned=0 node hw cpus mem port comm="" attempt state end v t0 seen why reason
  slurm_local_available || return 1
  for v in $(compgen -e); do
    case $v in
      SLURM_LOCAL_* | SLURM_CONF) ;;
      SLURM_* | SBATCH_* | SALLOC_* | SRUN_* | SQUEUE_* | SINFO_* | SCONTROL_*) unset "$v" ;;
    esac
  done
  if [[ -n ${SLURM_LOCAL_DIR:-} && -f ${SLURM_LOCAL_DIR}/.running ]]; then
    _slurm_local_fail "already running in $SLURM_LOCAL_DIR (call slurm_local_stop first)"
    return 1
  fi
  if [[ -z $d ]]; then
    d=$(mktemp -d "${TMPDIR:-/tmp}/slurm_local.XXXXXX") || { _slurm_local_fail "mktemp -d failed"; return 1; }
    owned=1
  else
    mkdir -p "$d" || { _slurm_local_fail "cannot create $d"; return 1; }
    d=$(cd "$d" && pwd -P)
  fi
  if ((${#d} > 80)); then
    ((owned)) && rm -rf "$d"
    _slurm_local_fail "path $d is too long for Unix sockets (keep it under 80 characters)"
    return 1
  fi
  export SLURM_LOCAL_DIR=$d
  echo "$owned" >"$d/.owned"
  mkdir -p "$d/munge" "$d/munge/private" "$d/state" "$d/spool" "$d/log" "$d/run"
  chmod 0755 "$d/munge"
  chmod 0700 "$d/munge/private"
  touch "$d/.running"

  # The node as slurmd sees it (slurmd -C needs no config): name and CPU layout.
  hw=$(slurmd -C 2>/dev/null | head -n 1 || true)
  node=$(sed -n 's/^NodeName=\([^ ]*\) .*/\1/p' <<<"$hw")
  mem=$(sed -n 's/.* RealMemory=\([0-9]*\).*/\1/p' <<<"$hw")
  cpus=$(sed -n 's/.* CPUs=\([0-9]*\).*/\1/p' <<<"$hw")
  if [[ -z $node || -z $cpus ]]; then
    slurm_local_stop
    _slurm_local_fail "slurmd -C printed no node description: '$hw'"
    return 1
  fi
  hw=$(grep -oE '(CPUs|Boards|SocketsPerBoard|CoresPerSocket|ThreadsPerCore)=[0-9]+' <<<"$hw" | tr '\n' ' ')
  mem=${mem:-1024}
  ((mem > 1024)) && mem=1024
  # Bind to 127.0.0.1 only where the host name resolves to loopback (else keep the default).
  if getent hosts "$node" 2>/dev/null | awk '{ print $1 }' | grep -q '^127\.'; then
    comm="NoInAddrAny,NoCtldInAddrAny"
  fi
  export SLURM_LOCAL_NODE=$node SLURM_LOCAL_CPUS=$cpus SLURM_LOCAL_PARTITION=debug

  # MUNGE: own key, socket, pid, log and seed files; -f because a caller's mktemp -d parent is
  # 0700 and munged otherwise insists that every directory above the socket be searchable by all.
  if ! mungekey -c -k "$d/munge/private/munge.key" >"$d/log/mungekey.out" 2>&1; then
    dd if=/dev/urandom of="$d/munge/private/munge.key" bs=1 count=1024 2>/dev/null
  fi
  chmod 0400 "$d/munge/private/munge.key"
  SLURM_LOCAL_DAEMON_OF=$d munged -f --key-file="$d/munge/private/munge.key" \
    --socket="$d/munge/munge.socket" --pid-file="$d/run/munged.pid" \
    --log-file="$d/munge/munged.log" --seed-file="$d/munge/private/munged.seed" \
    </dev/null >"$d/log/munged.out" 2>&1 || {
    why=$(_slurm_local_why "$d/log/munged.out" "$d/munge/munged.log")
    slurm_local_stop
    _slurm_local_fail "munged failed: $why"
    return 1
  }
  end=$((SECONDS + 10))
  until [[ -S $d/munge/munge.socket ]] && _slurm_local_pid "$d/run/munged.pid" >/dev/null &&
    munge -n -S "$d/munge/munge.socket" 2>/dev/null | unmunge -S "$d/munge/munge.socket" >/dev/null 2>&1; do
    if ((SECONDS >= end)); then
      why=$(_slurm_local_why "$d/log/munged.out" "$d/munge/munged.log")
      slurm_local_stop
      _slurm_local_fail "munged did not come up: $why"
      return 1
    fi
    sleep 0.2
  done

  # The watchdog: stops everything if this shell dies without slurm_local_stop.
  if command -v setsid >/dev/null 2>&1; then
    setsid -f bash "${BASH_SOURCE[0]}" --watchdog "$$" "$d" "${SLURM_LOCAL_MAX_SECONDS:-7200}" \
      </dev/null >/dev/null 2>&1 || true
  fi

  # slurmctld on a free port pair (slurmd takes port + 1); a port taken in the meantime by
  # someone else shows as "Address already in use": then pick again.
  export SLURM_CONF=$d/slurm.conf
  for attempt in 1 2 3; do
    if [[ $attempt == 1 && -n ${SLURM_LOCAL_PORT:-} ]]; then
      port=$SLURM_LOCAL_PORT
    else
      port=$(_slurm_local_free_ports) || { slurm_local_stop; _slurm_local_fail "no free TCP port pair"; return 1; }
    fi
    _slurm_local_write_conf "$d" "$node" "$hw" "$port" "$mem" "$comm"
    export SLURM_LOCAL_CTLD_PORT=$port SLURM_LOCAL_SLURMD_PORT=$((port + 1))
    [[ -f $d/log/slurmctld.log ]] && mv "$d/log/slurmctld.log" "$d/log/slurmctld.log.$((attempt - 1))"
    t0=$SECONDS
    seen=""
    state="exited with an error"
    if SLURM_LOCAL_DAEMON_OF=$d slurmctld -i -f "$d/slurm.conf" </dev/null >"$d/log/slurmctld.out" 2>&1; then
      end=$((SECONDS + ${SLURM_LOCAL_TIMEOUT:-30}))
      state="no answer to scontrol ping"
      while ((SECONDS < end)); do
        grep -q 'Address already in use' "$d/log/slurmctld.log" 2>/dev/null && break
        if SLURM_CONF="$d/slurm.conf" timeout 2 scontrol ping 2>/dev/null | grep -q 'is UP'; then
          state=up
          break
        fi
        _slurm_local_gone "$d/run/slurmctld.pid" "$t0" seen && break
        sleep 0.3
      done
    fi
    if [[ $state != up ]] && grep -q 'Address already in use' "$d/log/slurmctld.log" 2>/dev/null; then
      _slurm_local_kill_pidfile "$d/run/slurmctld.pid"
      continue
    fi
    break
  done
  if [[ $state != up ]]; then
    why=$(_slurm_local_why "$d/log/slurmctld.out" "$d/log/slurmctld.log")
    slurm_local_stop
    _slurm_local_fail "slurmctld did not come up ($state): $why"
    return 1
  fi

  t0=$SECONDS
  seen="" # set by _slurm_local_gone
  : "$seen"
  state=""
  if ! SLURM_LOCAL_DAEMON_OF=$d slurmd -f "$d/slurm.conf" -N "$node" </dev/null >"$d/log/slurmd.out" 2>&1; then
    state=failed
  else
    end=$((SECONDS + ${SLURM_LOCAL_TIMEOUT:-30}))
    while ((SECONDS < end)); do
      state=$(_slurm_local_node_state)
      [[ $state == idle ]] && break
      [[ $state == *drain* || ($state == down* && $state != "down*") ]] && break
      _slurm_local_gone "$d/run/slurmd.pid" "$t0" seen && { state="$state, slurmd died"; break; }
      sleep 0.3
    done
  fi
  if [[ $state != idle ]]; then
    why=$(_slurm_local_why "$d/log/slurmd.out" "$d/log/slurmd.log")
    if [[ $state == failed ]]; then
      why="slurmd exited with an error: $why"
    else
      reason=$(_slurm_local_cmd sinfo -h -R -o '%E' 2>/dev/null | head -n 1 || true)
      # shellcheck disable=SC2016
      why="node $node not idle after $((SECONDS - t0)) s (sinfo state '${state}'${reason:+, reason '$reason'}); slurmd: $why"
    fi
    slurm_local_stop
    _slurm_local_fail "$why"
    return 1
  fi
  return 0
}

# Sends TERM to the given processes at once, then KILL to those left after 5 s.
_slurm_local_kill_pids() {
  local pid i left
  [[ -n ${*:-} ]] || return 0
  kill -TERM "$@" 2>/dev/null || true
  for ((i = 0; i < 50; i++)); do
    left=""
    for pid in "$@"; do kill -0 "$pid" 2>/dev/null && left+=" $pid"; done
    [[ -n $left ]] || return 0
    sleep 0.1
  done
  # shellcheck disable=SC2086
  kill -KILL $left 2>/dev/null || true
  return 0
}

# The same for the live processes named in the given pid files.
_slurm_local_kill_pidfile() {
  local f pid pids=""
  for f in "$@"; do
    pid=$(_slurm_local_pid "$f") && pids+=" $pid"
  done
  # shellcheck disable=SC2086
  _slurm_local_kill_pids $pids
}

# Processes started for directory $1: those with SLURM_LOCAL_DAEMON_OF=$1 in their environment
# (the daemons), the slurmstepds working in $1 (slurmd starts them with an environment of their
# own, in $1/log), and all their descendants (the job scripts).
_slurm_local_own_pids() {
  local d=$1 p exe roots="" tree
  for p in $(grep -lzxF "SLURM_LOCAL_DAEMON_OF=$d" /proc/[0-9]*/environ 2>/dev/null || true); do
    p=${p#/proc/}
    p=${p%/environ}
    [[ $p == "$$" || $p == "${BASHPID:-}" ]] || roots+=" $p"
  done
  for p in $(find /proc/[0-9]*/cwd -maxdepth 0 \( -lname "$d" -o -lname "$d/*" \) 2>/dev/null || true); do
    p=${p#/proc/}
    p=${p%/cwd}
    exe=$(readlink "/proc/$p/exe" 2>/dev/null || true)
    [[ ${exe##*/} == slurmstepd* ]] && roots+=" $p"
  done
  [[ -n $roots ]] || return 0
  tree=$(ps -e -o pid= -o ppid= 2>/dev/null || true)
  awk -v roots="$roots" -v self="$$" '
    { parent[$1] = $2; pids[NR] = $1 }
    END {
      n = split(roots, r, " "); for (i = 1; i <= n; i++) mine[r[i]] = 1
      do { added = 0
        for (i in pids) { p = pids[i]; if (!(p in mine) && (parent[p] in mine)) { mine[p] = 1; added = 1 } }
      } while (added)
      for (p in mine) if (p != self) print p
    }' <<<"$tree"
}

# Stops everything that belongs to directory $1 (used by slurm_local_stop and the watchdog).
_slurm_local_teardown() {
  local d=$1 pids f pid i
  [[ -n $d && -d $d ]] || return 0
  if _slurm_local_pid "$d/run/slurmctld.pid" >/dev/null; then
    # shellcheck disable=SC2046
    SLURM_CONF="$d/slurm.conf" timeout 10 scancel --quiet \
      $(SLURM_CONF="$d/slurm.conf" timeout 10 squeue -h -o %F 2>/dev/null | sort -u || true) >/dev/null 2>&1 || true
    # Jobs end within KillWait (5 s) once cancelled; without a slurmd they never would.
    for ((i = 0; i < 40; i++)); do
      _slurm_local_pid "$d/run/slurmd.pid" >/dev/null || break
      [[ -z $(SLURM_CONF="$d/slurm.conf" timeout 5 squeue -h -o %i 2>/dev/null || true) ]] && break
      sleep 0.2
    done
  fi
  # The daemons, the watchdog, and any job step (and its job) that scancel did not end.
  pids=$(_slurm_local_own_pids "$d" | tr '\n' ' ' || true)
  for f in slurmd slurmctld munged watchdog; do
    pid=$(_slurm_local_pid "$d/run/$f.pid") && pids+=" $pid"
  done
  # shellcheck disable=SC2086
  _slurm_local_kill_pids $pids
  pids=$(_slurm_local_own_pids "$d" | tr '\n' ' ' || true)
  # shellcheck disable=SC2086
  [[ -n ${pids// /} ]] && { kill -KILL $pids 2>/dev/null || true; }
  rm -f "$d/.running"
  if [[ $(cat "$d/.owned" 2>/dev/null || echo 0) == 1 && ${SLURM_LOCAL_KEEP:-0} != 1 ]]; then
    rm -rf "$d"
  fi
  return 0
}

slurm_local_stop() {
  local d=${SLURM_LOCAL_DIR:-}
  [[ -n $d ]] || return 0
  _slurm_local_teardown "$d" || true
  if [[ ${SLURM_CONF:-} == "$d/slurm.conf" ]]; then unset SLURM_CONF; fi
  unset SLURM_LOCAL_DIR SLURM_LOCAL_NODE SLURM_LOCAL_CPUS SLURM_LOCAL_PARTITION \
    SLURM_LOCAL_CTLD_PORT SLURM_LOCAL_SLURMD_PORT
  return 0
}

# Run as a script: the watchdog, `bash slurm_local.sh --watchdog PID DIR MAXSECONDS`.
if [[ ${BASH_SOURCE[0]} == "$0" && ${1:-} == --watchdog ]]; then
  _wd_parent=$2 _wd_dir=$3 _wd_max=$4
  echo "$$" >"$_wd_dir/run/watchdog.pid"
  trap '' HUP INT
  _wd_sleep=""
  # slurm_local_stop ends the watchdog with TERM once it has done the work itself.
  trap '[[ -n $_wd_sleep ]] && kill "$_wd_sleep" 2>/dev/null; exit 0' TERM
  _wd_end=$((SECONDS + _wd_max))
  while kill -0 "$_wd_parent" 2>/dev/null && [[ -f $_wd_dir/.running ]] && ((SECONDS < _wd_end)); do
    sleep 1 &
    _wd_sleep=$!
    wait "$_wd_sleep" || true
    _wd_sleep=""
  done
  trap '' TERM
  rm -f "$_wd_dir/run/watchdog.pid"
  [[ -f $_wd_dir/.running ]] && _slurm_local_teardown "$_wd_dir"
  exit 0
fi
