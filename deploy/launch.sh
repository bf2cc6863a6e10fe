#!/usr/bin/env bash
# deploy/launch.sh — starts a local asymov team (one coordinator, N roadmap workers, optionally task
# workers) as separate processes on one DDS domain, waits until each says READY, and stops all of them
# cleanly on Ctrl-C / SIGTERM (SIGTERM, then SIGKILL after a bounded wait). Then plan with
#   build/bin/asymov plan --distributed --domain D scene.yaml domain.pddl problem.pddl
#
# Usage: deploy/launch.sh [--workers N] [--task-workers M] [--domain D] [--bin DIR] [--log-dir DIR]
#                         [--roadmap-dir DIR] [--ros2] [-- extra transport flags for every process]
# Extra transport flags (after --) are passed to every process, e.g. -- --transport udp-only, or
# -- --discovery-server 10.0.0.1:11811, or -- --peers 10.0.0.1,10.0.0.2.
# Exit status: 0 after a clean stop, 40 if a process did not become ready, 1 on bad arguments or when
# the coordinator exits on its own.
set -euo pipefail

repo="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
workers=2
task_workers=0
domain="${ASYMOV_DOMAIN_ID:-0}"
bin="$repo/build/bin"
log_dir=""
roadmap_dir=""
ros2=0
ready_timeout=30
extra=()

usage() { sed -n '2,14p' "${BASH_SOURCE[0]}" | sed 's/^# \{0,1\}//'; }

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
    -h|--help) usage; exit 0 ;;
    --) shift; extra=("$@"); break ;;
    *) echo "launch.sh: unknown argument '$1' (see --help)" >&2; exit 1 ;;
  esac
done
[[ "$workers" =~ ^[0-9]+$ ]] || { echo "launch.sh: --workers needs a number, got '$workers'" >&2; exit 1; }
[[ "$task_workers" =~ ^[0-9]+$ ]] || { echo "launch.sh: --task-workers needs a number" >&2; exit 1; }
needed=(asymov-coordinator asymov-roadmap-worker)
[[ $task_workers == 0 ]] || needed+=(asymov-task-worker)
for exe in "${needed[@]}"; do
  [[ -x "$bin/$exe" ]] || { echo "launch.sh: $bin/$exe not found (build first: deploy/build.sh)" >&2; exit 1; }
done
[[ -n "$log_dir" ]] || log_dir="$(mktemp -d "${TMPDIR:-/tmp}/asymov-team.XXXXXX")"
mkdir -p "$log_dir"
[[ -z "$roadmap_dir" ]] || mkdir -p "$roadmap_dir"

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

# start NAME EXE ARGS... — runs one process with its log, remembers its pid.
start() {
  local name="$1"; shift
  "$@" >"$log_dir/$name.log" 2>&1 &
  pids+=("$!")
  names+=("$name")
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
  start "roadmap-worker-$i" "$bin/asymov-roadmap-worker" --id "roadmap-$i-$$" "${common[@]}" "${worker_flags[@]}"
done
for i in $(seq 1 "$task_workers"); do
  start "task-worker-$i" "$bin/asymov-task-worker" --id "task-$i-$$" "${common[@]}"
done
coordinator_flags=(--min-workers "$workers")
[[ $ros2 == 0 ]] || coordinator_flags+=(--ros2)
[[ $task_workers == 0 ]] || coordinator_flags+=(--task-worker any)
[[ $workers != 0 ]] || coordinator_flags=(--embedded-roadmaps)
start coordinator "$bin/asymov-coordinator" "${common[@]}" "${coordinator_flags[@]}"

for idx in "${!pids[@]}"; do wait_ready "${names[$idx]}" "${pids[$idx]}"; done
echo "launch.sh: team ready on domain $domain: coordinator + $workers roadmap worker(s) + $task_workers task" \
     "worker(s); logs in $log_dir; Ctrl-C stops it"
for idx in "${!pids[@]}"; do echo "  ${names[$idx]} pid ${pids[$idx]}"; done

# Watch the team: a worker that dies is reported (the coordinator re-assigns its roadmaps); the
# coordinator dying ends the team.
coordinator_pid="${pids[-1]}"
declare -A reported=()
while true; do
  sleep 0.5 &
  wait $! || true
  [[ $stopping == 0 ]] || break
  for idx in "${!pids[@]}"; do
    pid="${pids[$idx]}"
    if ! kill -0 "$pid" 2>/dev/null && [[ -z "${reported[$pid]:-}" ]]; then
      reported[$pid]=1
      echo "launch.sh: ${names[$idx]} (pid $pid) exited; see $log_dir/${names[$idx]}.log" >&2
    fi
  done
  if ! kill -0 "$coordinator_pid" 2>/dev/null; then
    echo "launch.sh: the coordinator exited, stopping the team" >&2
    trap - INT TERM
    stop_all
    exit 1
  fi
done
