#!/usr/bin/env bash
# deploy/launch.sh — starts a local asymov team (one coordinator, N roadmap workers, optionally task
# workers) as separate processes on one DDS domain, waits until each says READY, supervises them (a
# process that exits is restarted under its id with back-off 1, 2, 4 ... 30 s, at most
# --max-restarts times each; the back-off resets after 60 s up), and stops all of them cleanly on
# SIGINT / SIGTERM however it was started (SIGTERM, then SIGKILL after a bounded wait). Then plan with
#   build/bin/asymov plan --distributed --domain D scene.yaml domain.pddl problem.pddl
#
# Usage: deploy/launch.sh [--workers N] [--task-workers M] [--domain D] [--bin DIR] [--log-dir DIR]
#                         [--roadmap-dir DIR] [--ros2] [--max-restarts K] [--security KEYSTORE]
#                         [-- extra transport flags for every process]
# --security KEYSTORE: DDS Security with the enclaves of deploy/security/make-ca.sh KEYSTORE team
# (coordinator, roadmap-I, task-I); plan with --security KEYSTORE/enclaves/client (docs/security.md).
# Extra transport flags (after --) are passed to every process, e.g. -- --transport udp-only, or
# -- --discovery-server 10.0.0.1:11811, or -- --peers 10.0.0.1,10.0.0.2.
# Exit status: 0 after a clean stop, 40 if a process did not become ready, 1 on bad arguments or when
# the coordinator exited more than --max-restarts times.
set -euo pipefail

# A script started with `cmd &` from another script gets SIGINT and SIGQUIT ignored, and bash cannot
# trap a signal ignored on entry: re-exec once through perl (Essential in Debian) with them reset.
if [[ -z "${ASYMOV_LAUNCH_REEXEC:-}" ]]; then
  export ASYMOV_LAUNCH_REEXEC=1
  exec perl -e '$SIG{INT} = "DEFAULT"; $SIG{QUIT} = "DEFAULT"; exec {$ARGV[0]} @ARGV or die "launch.sh: cannot re-exec: $!\n"' \
    -- "$BASH" "${BASH_SOURCE[0]}" "$@"
fi
unset ASYMOV_LAUNCH_REEXEC

repo="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
workers=2
task_workers=0
domain="${ASYMOV_DOMAIN_ID:-0}"
bin="$repo/build/bin"
log_dir=""
roadmap_dir=""
ros2=0
keystore=""
ready_timeout=30
max_restarts=10
extra=()

usage() { sed -n '2,19p' "${BASH_SOURCE[0]}" | sed 's/^# \{0,1\}//'; }

while [[ $# -gt 0 ]]; do
  case "$1" in
    --workers) workers="$2"; shift 2 ;;
    --task-workers) task_workers="$2"; shift 2 ;;
    --domain) domain="$2"; shift 2 ;;
    --bin) bin="$2"; shift 2 ;;
    --log-dir) log_dir="$2"; shift 2 ;;
    --roadmap-dir) roadmap_dir="$2"; shift 2 ;;
    --ros2) ros2=1; shift ;;
    --ready-timeout) ready_timeout="$2"; shift 2 ;;
    --max-restarts) max_restarts="$2"; shift 2 ;;
    --security) keystore="$2"; shift 2 ;;
    -h|--help) usage; exit 0 ;;
    --) shift; extra=("$@"); break ;;
    *) echo "launch.sh: unknown argument '$1' (see --help)" >&2; exit 1 ;;
  esac
done
[[ "$workers" =~ ^[0-9]+$ ]] || { echo "launch.sh: --workers needs a number, got '$workers'" >&2; exit 1; }
[[ "$task_workers" =~ ^[0-9]+$ ]] || { echo "launch.sh: --task-workers needs a number" >&2; exit 1; }
[[ "$max_restarts" =~ ^[0-9]+$ ]] || { echo "launch.sh: --max-restarts needs a number" >&2; exit 1; }
needed=(asymov-coordinator asymov-roadmap-worker)
[[ $task_workers == 0 ]] || needed+=(asymov-task-worker)
for exe in "${needed[@]}"; do
  [[ -x "$bin/$exe" ]] || { echo "launch.sh: $bin/$exe not found (build first: deploy/build.sh)" >&2; exit 1; }
done
[[ -n "$log_dir" ]] || log_dir="$(mktemp -d "${TMPDIR:-/tmp}/asymov-team.XXXXXX")"
mkdir -p "$log_dir"
[[ -z "$roadmap_dir" ]] || mkdir -p "$roadmap_dir"
# --security: every process's enclave must be there before anything starts.
if [[ -n "$keystore" ]]; then
  enclaves=(coordinator)
  for i in $(seq 1 "$workers"); do enclaves+=("roadmap-$i"); done
  for i in $(seq 1 "$task_workers"); do enclaves+=("task-$i"); done
  for e in "${enclaves[@]}"; do
    [[ -d "$keystore/enclaves/$e" ]] || {
      echo "launch.sh: $keystore/enclaves/$e not found (make it with deploy/security/make-ca.sh $keystore team" \
           "--workers $workers --task-workers $task_workers)" >&2
      exit 1
    }
  done
fi
# sec=(--security KEYSTORE/enclaves/NAME), or empty without --security.
enclave() { sec=(); [[ -z "$keystore" ]] || sec=(--security "$keystore/enclaves/$1"); }

pids=()
names=()
stopping=0

stop_all() {
  stopping=1
  local pid
  for pid in "${pids[@]}"; do kill -TERM "$pid" 2>/dev/null || true; done
  # Bounded wait (5 s), then SIGKILL whatever is left.
  for _ in $(seq 50); do
    local alive=0
    for pid in "${pids[@]}"; do kill -0 "$pid" 2>/dev/null && alive=1; done
    [[ $alive == 0 ]] && break
    sleep 0.1
  done
  for pid in "${pids[@]}"; do
    if kill -0 "$pid" 2>/dev/null; then
      echo "launch.sh: pid $pid did not stop within 5 s, killing it" >&2
      kill -KILL "$pid" 2>/dev/null || true
    fi
  done
  wait 2>/dev/null || true
  echo "launch.sh: team stopped (logs in $log_dir)"
}

on_signal() {
  trap - INT TERM
  echo "launch.sh: stopping the team"
  stop_all
  exit 0
}
trap on_signal INT TERM

# start NAME EXE ARGS... — runs one process with its log (appended to on restarts), remembers its
# pid and its command line (for restarts).
declare -A cmdline=() restarts=() started_at=() next_start=() backoff=()
start() {
  local name="$1"; shift
  cmdline[$name]="$(printf '%q ' "$@")"
  restarts[$name]=0
  backoff[$name]=1
  "$@" >>"$log_dir/$name.log" 2>&1 &
  pids+=("$!")
  names+=("$name")
  started_at[$name]=$SECONDS
}

# restart IDX — starts process IDX again with its command line.
restart() {
  local idx="$1" name="${names[$1]}"
  restarts[$name]=$((restarts[$name] + 1))
  echo "launch.sh: restarting $name (restart ${restarts[$name]}/$max_restarts)" >&2
  eval "${cmdline[$name]}" '>>"$log_dir/$name.log" 2>&1 &'
  pids[$idx]=$!
  started_at[$name]=$SECONDS
  echo "  $name pid ${pids[$idx]}"
}

wait_ready() {
  local name="$1" pid="$2"
  local deadline=$((SECONDS + ready_timeout))
  until grep -q '^READY' "$log_dir/$name.log" 2>/dev/null; do
    if ! kill -0 "$pid" 2>/dev/null; then
      echo "launch.sh: $name exited before it was ready:" >&2
      tail -n 20 "$log_dir/$name.log" >&2
      stop_all; exit 40
    fi
    if (( SECONDS >= deadline )); then
      echo "launch.sh: $name not ready after ${ready_timeout} s (log: $log_dir/$name.log)" >&2
      stop_all; exit 40
    fi
    sleep 0.1
  done
}

common=(--domain "$domain" "${extra[@]}")
worker_flags=()
[[ -z "$roadmap_dir" ]] || worker_flags+=(--roadmap-dir "$roadmap_dir")
for i in $(seq 1 "$workers"); do
  enclave "roadmap-$i"
  start "roadmap-worker-$i" "$bin/asymov-roadmap-worker" --id "roadmap-$i-$$" "${common[@]}" "${worker_flags[@]}" \
    "${sec[@]}"
done
for i in $(seq 1 "$task_workers"); do
  enclave "task-$i"
  start "task-worker-$i" "$bin/asymov-task-worker" --id "task-$i-$$" "${common[@]}" "${sec[@]}"
done
coordinator_flags=(--min-workers "$workers")
[[ $ros2 == 0 ]] || coordinator_flags+=(--ros2)
[[ $task_workers == 0 ]] || coordinator_flags+=(--task-worker any)
[[ $workers != 0 ]] || coordinator_flags=(--embedded-roadmaps)
enclave coordinator
start coordinator "$bin/asymov-coordinator" "${common[@]}" "${coordinator_flags[@]}" "${sec[@]}"

for idx in "${!pids[@]}"; do wait_ready "${names[$idx]}" "${pids[$idx]}"; done
echo "launch.sh: team ready on domain $domain: coordinator + $workers roadmap worker(s) + $task_workers task" \
     "worker(s); logs in $log_dir; Ctrl-C stops it"
for idx in "${!pids[@]}"; do echo "  ${names[$idx]} pid ${pids[$idx]}"; done

# Supervise: a process that exits is reported and restarted after its back-off (1, 2, 4 ... 30 s; back
# to 1 s once it has run for 60 s); past --max-restarts a worker is left down, the coordinator ends
# the team.
while true; do
  sleep 0.5 &
  wait $! || true
  [[ $stopping == 0 ]] || break
  for idx in "${!pids[@]}"; do
    pid="${pids[$idx]}"
    name="${names[$idx]}"
    kill -0 "$pid" 2>/dev/null && { (( SECONDS - started_at[$name] < 60 )) || backoff[$name]=1; continue; }
    if [[ -z "${next_start[$name]:-}" ]]; then
      rc=0; wait "$pid" 2>/dev/null || rc=$?
      echo "launch.sh: $name (pid $pid) exited with status $rc; see $log_dir/$name.log" >&2
      if (( restarts[$name] >= max_restarts )); then
        if [[ $name == coordinator ]]; then
          echo "launch.sh: the coordinator exited $max_restarts times, stopping the team" >&2
          trap - INT TERM
          stop_all
          exit 1
        fi
        echo "launch.sh: $name restarted $max_restarts times; leaving it down" >&2
        next_start[$name]=never
        continue
      fi
      next_start[$name]=$((SECONDS + backoff[$name]))
      backoff[$name]=$(( backoff[$name] * 2 > 30 ? 30 : backoff[$name] * 2 ))
    fi
    if [[ ${next_start[$name]} != never ]] && (( SECONDS >= next_start[$name] )); then
      unset "next_start[$name]"
      restart "$idx"
    fi
  done
done
