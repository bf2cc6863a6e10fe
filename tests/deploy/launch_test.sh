#!/usr/bin/env bash
# launch_test.sh — deploy/launch.sh end to end: starts a local team (coordinator + 2 roadmap workers)
# on a private domain, plans PROBLEM_DIR with `asymov plan --distributed`, validates the plan, then
# sends SIGINT to launch.sh and checks that it stops every process it started within a bounded time.
# Usage: launch_test.sh REPO BIN_DIR PROBLEM_DIR DOMAIN_ID
set -uo pipefail
repo="$1"; bin="$2"; problem_dir="$3"; domain="$4"
work="$(mktemp -d "${TMPDIR:-/tmp}/asymov-launch-test.XXXXXX")"
launch_pid=""
cleanup() {
  [[ -z "$launch_pid" ]] || kill -KILL "$launch_pid" 2>/dev/null || true
  # Children that survived (a failure of launch.sh) are killed by their logged pids.
  grep -ho 'pid [0-9]*' "$work/launch.out" 2>/dev/null | awk '{print $2}' | xargs -r kill -KILL 2>/dev/null || true
}
trap cleanup EXIT
fail() { echo "FAIL: $*"; cat "$work/launch.out"; for f in "$work"/logs/*.log; do echo "-- $f"; tail -n 20 "$f"; done; exit 1; }

# Job control on: otherwise bash starts background jobs with SIGINT ignored, as if Ctrl-C could
# never reach them (a terminal's Ctrl-C reaches a foreground launch.sh either way).
set -m
"$repo/deploy/launch.sh" --workers 2 --domain "$domain" --bin "$bin" --log-dir "$work/logs" >"$work/launch.out" 2>&1 &
launch_pid=$!
deadline=$((SECONDS + 60))
until grep -q "team ready" "$work/launch.out"; do
  kill -0 "$launch_pid" 2>/dev/null || fail "launch.sh exited before the team was ready"
  (( SECONDS < deadline )) || fail "the team was not ready within 60 s"
  sleep 0.2
done
children=$(grep -o 'pid [0-9]*' "$work/launch.out" | awk '{print $2}')
[[ $(echo "$children" | wc -w) == 3 ]] || fail "expected 3 processes, launch.sh listed: $children"

"$bin/asymov" plan --distributed --domain "$domain" --quiet -o "$work/plan.json" \
  "$problem_dir/scene.yaml" "$problem_dir/domain.pddl" "$problem_dir/problem.pddl" >"$work/plan.log" 2>&1 ||
  { cat "$work/plan.log"; fail "asymov plan --distributed failed"; }
"$bin/asymov" validate --quiet "$work/plan.json" || fail "the plan from the team does not validate"

kill -INT "$launch_pid"
deadline=$((SECONDS + 15))
while kill -0 "$launch_pid" 2>/dev/null; do
  (( SECONDS < deadline )) || fail "launch.sh did not stop within 15 s of SIGINT"
  sleep 0.1
done
wait "$launch_pid"; rc=$?
launch_pid=""
[[ $rc == 0 ]] || fail "launch.sh exited with $rc after SIGINT"
for pid in $children; do
  kill -0 "$pid" 2>/dev/null && fail "process $pid is still running after launch.sh stopped"
done
grep -q "team stopped" "$work/launch.out" || fail "launch.sh did not report the stop"
echo "PASS: team planned $(basename "$problem_dir") and stopped cleanly"
rm -rf "$work"
