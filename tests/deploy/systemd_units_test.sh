#!/usr/bin/env bash
# systemd_units_test.sh — the units in deploy/systemd: `systemd-analyze verify` must accept each one
# silently (binaries pointed at BIN_DIR) and `systemd-analyze security` rate each service at most
# 5.0; the command line of every unit, with asymov.env's variables and the unit specifiers expanded,
# run as the units' service user (created from deploy/systemd/asymov.sysusers when this runs as root)
# with systemd's $NOTIFY_SOCKET and $WATCHDOG_USEC, must start the real process, which sends READY=1
# and then feeds the watchdog; a client run as that user gets a plan from the team over the default
# transport (shared memory on one host); SIGTERM sends STOPPING=1 and exits 0 — so a flag renamed in a
# program breaks this test, not a production host.
# Usage: systemd_units_test.sh REPO BIN_DIR DOMAIN_ID [NOTIFY_LISTENER]
set -uo pipefail
repo="$1"; bin="$2"; domain="$3"; listener="${4:-}"
work="$(mktemp -d "${TMPDIR:-/tmp}/asymov-units-test.XXXXXX")"
chmod 0755 "$work"
pids=()
listeners=()
cleanup() { for p in "${pids[@]}" "${listeners[@]}"; do kill -KILL "$p" 2>/dev/null || true; done; }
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
  for u in asymov-coordinator.service asymov-roadmap-worker@1.service asymov-task-worker.service; do
    score=$(systemd-analyze security --offline=yes "$work/$u" 2>&1 | sed -n 's/.*Overall exposure level for .*: \([0-9.]*\).*/\1/p')
    [[ -n "$score" ]] || fail "systemd-analyze security $u gave no score"
    awk -v s="$score" 'BEGIN { exit !(s <= 5.0) }' || fail "systemd-analyze security $u: exposure $score > 5.0"
    echo "$u: exposure $score"
  done
else
  echo "note: systemd-analyze not installed, unit syntax and sandbox not verified"
fi

# The service user, as the units name it (User=), from the sysusers file the install runs.
user=$(sed -n 's/^User=//p' "$work/asymov-coordinator.service")
for u in asymov-roadmap-worker@.service asymov-task-worker.service; do
  [[ "$(sed -n 's/^User=//p' "$work/$u")" == "$user" ]] || fail "$u does not run as $user (one user per host)"
done
as_user=()
if [[ $(id -u) == 0 ]] && command -v setpriv >/dev/null; then
  if ! id "$user" >/dev/null 2>&1; then
    if command -v systemd-sysusers >/dev/null; then
      systemd-sysusers "$repo/deploy/systemd/asymov.sysusers" || fail "systemd-sysusers asymov.sysusers"
    else
      useradd --system --no-create-home --home-dir /var/lib/asymov --shell /usr/sbin/nologin "$user" ||
        fail "useradd $user"
    fi
  fi
  id "$user" >/dev/null 2>&1 || fail "no user $user after systemd-sysusers"
  as_user=(setpriv "--reuid=$user" "--regid=$user" --init-groups)
  echo "running the units' command lines as $user"
else
  echo "note: not root: the units' command lines run as $(id -un), not as their service user"
fi

# The environment file as systemd would read it, with a private domain and state directory.
set -a
# shellcheck disable=SC1091
source "$repo/deploy/systemd/asymov.env"
set +a
ASYMOV_DOMAIN_ID="$domain"
ASYMOV_PROFILES="$repo/deploy/profiles"
ASYMOV_ROADMAP_DIR="$work/roadmaps"
mkdir -p "$ASYMOV_ROADMAP_DIR" "$work/out"
[[ ${#as_user[@]} == 0 ]] || chown "$user:$user" "$ASYMOV_ROADMAP_DIR" "$work/out"
export ASYMOV_DOMAIN_ID ASYMOV_PROFILES ASYMOV_ROADMAP_DIR

exec_line() {  # exec_line UNIT INSTANCE — the ExecStart command with specifiers and ${VARS} expanded
  local line
  line=$(grep '^ExecStart=' "$work/$1" | head -n 1 | cut -d= -f2-)
  line=${line//%i/$2}
  line=${line//%H/$(hostname)}
  eval "echo $line"
}

wait_for() {  # wait_for FILE PATTERN WHAT — grep -q within 60 s
  local deadline=$((SECONDS + 60))
  until grep -q "$2" "$1"; do
    (( SECONDS < deadline )) || fail "$3"
    sleep 0.2
  done
}

run_unit() {  # run_unit UNIT INSTANCE NAME — start it as systemd would, wait for READY=1
  local cmd
  cmd=$(exec_line "$1" "$2")
  local notify=()
  if [[ -n "$listener" ]]; then
    "$listener" "$work/$3.notify" >"$work/$3.notify.log" 2>&1 &
    listeners+=("$!")
    wait_for "$work/$3.notify.log" '^LISTENING' "notify listener for $1 did not start"
    notify=(env "NOTIFY_SOCKET=$work/$3.notify" WATCHDOG_USEC=1000000)
  fi
  # shellcheck disable=SC2086
  (cd "$work" && exec "${as_user[@]}" "${notify[@]}" $cmd) >"$work/$3.log" 2>&1 &
  pids+=("$!")
  local deadline=$((SECONDS + 60))
  until grep -q '^READY' "$work/$3.log"; do
    kill -0 "${pids[-1]}" 2>/dev/null || fail "$1 ($cmd) exited before READY"
    (( SECONDS < deadline )) || fail "$1 ($cmd) not READY within 60 s"
    sleep 0.2
  done
  if [[ -n "$listener" ]]; then
    wait_for "$work/$3.notify.log" '^READY=1' "$1 printed READY but sent no READY=1 to NOTIFY_SOCKET"
  fi
}

run_unit asymov-roadmap-worker@.service 1 roadmap-worker
run_unit asymov-task-worker.service "" task-worker
run_unit asymov-coordinator.service "" coordinator

# A client on this host, as the service user, over the default transport: the team plans.
(cd "$work" && exec "${as_user[@]}" "$bin/asymov" plan --distributed --domain "$domain" \
   "$repo/problems/b5/scene.yaml" "$repo/problems/b5/domain.pddl" "$repo/problems/b5/problem.pddl" \
   -o "$work/out/plan.json" --quiet) >"$work/client.log" 2>&1 || fail "the client got no plan from the units' team"
"$bin/asymov" validate "$work/out/plan.json" >"$work/validate.log" 2>&1 || fail "the team's plan does not validate"

if [[ -n "$listener" ]]; then
  for name in roadmap-worker task-worker coordinator; do
    # WATCHDOG_USEC=1 s: fed every 0.5 s while the DDS loopback works.
    deadline=$((SECONDS + 30))
    until (( $(grep -c '^WATCHDOG=1' "$work/$name.notify.log") >= 3 )); do
      (( SECONDS < deadline )) || fail "$name fed the watchdog fewer than 3 times"
      sleep 0.2
    done
  done
fi
for i in "${!pids[@]}"; do
  kill -TERM "${pids[$i]}"
  wait "${pids[$i]}"; rc=$?
  [[ $rc == 0 ]] || fail "unit process ${pids[$i]} exited with $rc on SIGTERM (systemd would call it failed)"
done
pids=()
if [[ -n "$listener" ]]; then
  for name in roadmap-worker task-worker coordinator; do
    grep -q '^STOPPING=1' "$work/$name.notify.log" || fail "$name sent no STOPPING=1 on SIGTERM"
  done
  for p in "${listeners[@]}"; do kill -TERM "$p" 2>/dev/null; wait "$p" 2>/dev/null; done
  listeners=()
fi
echo "PASS: units verified, sandboxed and notifying; their command lines run as the service user, plan and stop cleanly"
rm -rf "$work"
