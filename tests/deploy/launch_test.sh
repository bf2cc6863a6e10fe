#!/usr/bin/env bash
# launch_test.sh — deploy/launch.sh end to end: starts a local team (coordinator + 2 roadmap workers)
# on a private domain, plans PROBLEM_DIR with `asymov plan --distributed`, validates the plan, then
# sends SIGINT to launch.sh and checks that it stops every process it started within a bounded time.
# With --security: the team is started with launch.sh --security (a keystore from make-ca.sh), the
# client plans with its enclave, and a client without one finds no coordinator (exit 40).
# Usage: launch_test.sh REPO BIN_DIR PROBLEM_DIR DOMAIN_ID [--security]
set -uo pipefail
repo="$1"; bin="$2"; problem_dir="$3"; domain="$4"; secure="${5:-}"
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
team_security=()
client_security=()
if [[ "$secure" == --security ]]; then
  "$repo/deploy/security/make-ca.sh" "$work/keystore" team --workers 2 --task-workers 0 >/dev/null ||
    fail "make-ca.sh could not make the keystore"
  team_security=(--security "$work/keystore")
  client_security=(--security "$work/keystore/enclaves/client" --wait-coordinator 40)
fi
"$repo/deploy/launch.sh" --workers 2 --domain "$domain" --bin "$bin" --log-dir "$work/logs" "${team_security[@]}" \
  >"$work/launch.out" 2>&1 &
launch_pid=$!
deadline=$((SECONDS + 60))
until grep -q "team ready" "$work/launch.out"; do
  kill -0 "$launch_pid" 2>/dev/null || fail "launch.sh exited before the team was ready"
  (( SECONDS < deadline )) || fail "the team was not ready within 60 s"
  sleep 0.2
done
children=$(grep -o 'pid [0-9]*' "$work/launch.out" | awk '{print $2}')
[[ $(echo "$children" | wc -w) == 3 ]] || fail "expected 3 processes, launch.sh listed: $children"

"$bin/asymov" plan --distributed --domain "$domain" --quiet -o "$work/plan.json" "${client_security[@]}" \
  "$problem_dir/scene.yaml" "$problem_dir/domain.pddl" "$problem_dir/problem.pddl" >"$work/plan.log" 2>&1 ||
  { cat "$work/plan.log"; fail "asymov plan --distributed failed"; }
"$bin/asymov" validate --quiet "$work/plan.json" || fail "the plan from the team does not validate"
if [[ "$secure" == --security ]]; then
  "$bin/asymov" plan --distributed --domain "$domain" --quiet -o "$work/plain.json" --wait-coordinator 3 \
    "$problem_dir/scene.yaml" "$problem_dir/domain.pddl" "$problem_dir/problem.pddl" >"$work/plain.log" 2>&1
  rc=$?
  [[ $rc == 40 ]] || { cat "$work/plain.log"; fail "a client without an enclave got exit $rc, not 40"; }
  grep -q "no asymov coordinator" "$work/plain.log" || { cat "$work/plain.log"; fail "no 'no asymov coordinator'"; }
fi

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
echo "PASS: team planned $(basename "$problem_dir")${secure:+ with DDS Security} and stopped cleanly"
rm -rf "$work"
