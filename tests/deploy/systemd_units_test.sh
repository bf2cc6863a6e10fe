#!/usr/bin/env bash
# systemd_units_test.sh — the units in deploy/systemd: `systemd-analyze verify` must accept each one
# silently (binaries pointed at BIN_DIR), and the command line of every unit, with asymov.env's
# variables and the unit specifiers expanded, must start the real process (READY) and stop it with
# exit 0 on SIGTERM — so a flag renamed in a program breaks this test, not a production host.
# Usage: systemd_units_test.sh REPO BIN_DIR DOMAIN_ID
set -uo pipefail
repo="$1"; bin="$2"; domain="$3"
work="$(mktemp -d "${TMPDIR:-/tmp}/asymov-units-test.XXXXXX")"
pids=()
cleanup() { for p in "${pids[@]}"; do kill -KILL "$p" 2>/dev/null || true; done; }
trap cleanup EXIT
fail() { echo "FAIL: $*"; for f in "$work"/*.log; do echo "-- $f"; tail -n 20 "$f"; done; exit 1; }

units=(asymov-coordinator.service asymov-roadmap-worker@.service asymov-task-worker.service asymov.target)
for u in "${units[@]}"; do
  [[ -f "$repo/deploy/systemd/$u" ]] || fail "missing unit deploy/systemd/$u"
  sed "s#/usr/local/bin#$bin#g" "$repo/deploy/systemd/$u" >"$work/$u"
done
if command -v systemd-analyze >/dev/null; then
  for u in asymov-coordinator.service asymov-roadmap-worker@1.service asymov-task-worker.service; do
    out=$(systemd-analyze verify --man=no "$work/$u" 2>&1 | grep -v "^$")
    [[ -z "$out" ]] || fail "systemd-analyze verify $u: $out"
  done
else
  echo "note: systemd-analyze not installed, unit syntax not verified"
fi

# The environment file as systemd would read it, with a private domain and state directory.
set -a
# shellcheck disable=SC1091
source "$repo/deploy/systemd/asymov.env"
set +a
ASYMOV_DOMAIN_ID="$domain"
ASYMOV_PROFILES="$repo/deploy/profiles"
ASYMOV_ROADMAP_DIR="$work/roadmaps"
mkdir -p "$ASYMOV_ROADMAP_DIR"
export ASYMOV_DOMAIN_ID ASYMOV_PROFILES ASYMOV_ROADMAP_DIR

exec_line() {  # exec_line UNIT INSTANCE — the ExecStart command with specifiers and ${VARS} expanded
  local line
  line=$(grep '^ExecStart=' "$work/$1" | head -n 1 | cut -d= -f2-)
  line=${line//%i/$2}
  line=${line//%H/$(hostname)}
  eval "echo $line"
}

run_unit() {  # run_unit UNIT INSTANCE NAME — start it, wait for READY
  local cmd
  cmd=$(exec_line "$1" "$2")
  # shellcheck disable=SC2086
  $cmd >"$work/$3.log" 2>&1 &
  pids+=("$!")
  local deadline=$((SECONDS + 60))
  until grep -q '^READY' "$work/$3.log"; do
    kill -0 "${pids[-1]}" 2>/dev/null || fail "$1 ($cmd) exited before READY"
    (( SECONDS < deadline )) || fail "$1 ($cmd) not READY within 60 s"
    sleep 0.2
  done
}

run_unit asymov-roadmap-worker@.service 1 roadmap-worker
run_unit asymov-task-worker.service "" task-worker
run_unit asymov-coordinator.service "" coordinator
for i in "${!pids[@]}"; do
  kill -TERM "${pids[$i]}"
  wait "${pids[$i]}"; rc=$?
  [[ $rc == 0 ]] || fail "unit process ${pids[$i]} exited with $rc on SIGTERM (systemd would call it failed)"
done
pids=()
echo "PASS: units verified and their command lines start and stop cleanly"
rm -rf "$work"
