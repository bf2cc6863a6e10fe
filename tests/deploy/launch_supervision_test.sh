#!/usr/bin/env bash
# launch_supervision_test.sh — deploy/launch.sh supervises its team: started as a plain background
# job of a script (no job control: SIGINT arrives ignored, as from any non-interactive caller), it
# restarts a SIGKILLed roadmap worker under its id, the team plans after the restart, and SIGINT
# still stops launch.sh and every process it started.
# Usage: launch_supervision_test.sh REPO BIN_DIR PROBLEM_DIR DOMAIN_ID
set -uo pipefail
repo="$1"; bin="$2"; problem_dir="$3"; domain="$4"
work="$(mktemp -d "${TMPDIR:-/tmp}/asymov-supervise-test.XXXXXX")"
launch_pid=""
cleanup() {
  [[ -z "$launch_pid" ]] || kill -KILL "$launch_pid" 2>/dev/null || true
  grep -ho 'pid [0-9]*' "$work/launch.out" 2>/dev/null | awk '{print $2}' | xargs -r kill -KILL 2>/dev/null || true
}
trap cleanup EXIT
fail() { echo "FAIL: $*"; cat "$work/launch.out"; for f in "$work"/logs/*.log; do echo "-- $f"; tail -n 20 "$f"; done; exit 1; }
wait_for() {  # PATTERN SECONDS WHAT
  local deadline=$((SECONDS + $2))
  until grep -q "$1" "$work/launch.out"; do
    kill -0 "$launch_pid" 2>/dev/null || fail "launch.sh exited while waiting for: $3"
    (( SECONDS < deadline )) || fail "not within $2 s: $3"
    sleep 0.2
  done
}
plan() {
  "$bin/asymov" plan --distributed --domain "$domain" --quiet -o "$work/$1.json" \
    "$problem_dir/scene.yaml" "$problem_dir/domain.pddl" "$problem_dir/problem.pddl" >"$work/$1.log" 2>&1 ||
    { cat "$work/$1.log"; fail "asymov plan --distributed ($1) failed"; }
  "$bin/asymov" validate --quiet "$work/$1.json" || fail "the plan $1 does not validate"
}

"$repo/deploy/launch.sh" --workers 1 --domain "$domain" --bin "$bin" --log-dir "$work/logs" >"$work/launch.out" 2>&1 &
launch_pid=$!
wait_for "team ready" 60 "the team ready"
worker_pid=$(grep -o 'roadmap-worker-1 pid [0-9]*' "$work/launch.out" | head -1 | awk '{print $3}')
[[ -n "$worker_pid" ]] || fail "launch.sh did not list the worker's pid"
plan before

kill -KILL "$worker_pid"
wait_for "restarting roadmap-worker-1 (restart 1/" 30 "the worker restarted"
new_pid=$(grep -o 'roadmap-worker-1 pid [0-9]*' "$work/launch.out" | tail -1 | awk '{print $3}')
[[ "$new_pid" != "$worker_pid" ]] || fail "no new pid for the restarted worker"
deadline=$((SECONDS + 30))
until [[ $(grep -c '^READY' "$work/logs/roadmap-worker-1.log") -ge 2 ]]; do
  (( SECONDS < deadline )) || fail "the restarted worker was not ready within 30 s"
  sleep 0.2
done
plan after

children=$(grep -o 'pid [0-9]*' "$work/launch.out" | awk '{print $2}')
kill -INT "$launch_pid"
deadline=$((SECONDS + 15))
while kill -0 "$launch_pid" 2>/dev/null; do
  (( SECONDS < deadline )) || fail "launch.sh (a background job without job control) ignored SIGINT"
  sleep 0.1
done
wait "$launch_pid"; rc=$?
launch_pid=""
[[ $rc == 0 ]] || fail "launch.sh exited with $rc after SIGINT"
for pid in $children; do
  kill -0 "$pid" 2>/dev/null && fail "process $pid is still running after launch.sh stopped"
done
echo "PASS: the worker was restarted (pid $worker_pid -> $new_pid), the team planned again, SIGINT stopped it"
rm -rf "$work"
