#!/usr/bin/env bash
# netns_team_test.sh — three "hosts" as network namespaces joined by veth pairs to a bridge (in a
# fourth namespace), UDP only, discovery through a Fast DDS discovery server: the coordinator and the
# discovery server on host A, one roadmap worker on each of hosts B and C. Plans a problem across them
# with `asymov plan --distributed`, validates the plan independently, checks that both remote workers
# served roadmaps, and prints per-host figures. Namespaces and processes are removed even on failure.
#
# Usage: netns_team_test.sh BIN_DIR SCENE DOMAIN PROBLEM [SEED]
# Exit: 0 pass, 1 fail, 77 skipped (not root, or no `ip netns`).
set -uo pipefail

bin="$1"; scene="$2"; domain_file="$3"; problem="$4"; seed="${5:-1}"
if [[ $(id -u) != 0 ]] || ! command -v ip >/dev/null || ! ip netns list >/dev/null 2>&1; then
  echo "SKIP: needs root and ip netns"; exit 77
fi

tag="asy$$"
hosts=(a b c)
declare -A addr=([a]=10.199.0.1 [b]=10.199.0.2 [c]=10.199.0.3)
sw="${tag}sw"
work="$(mktemp -d "${TMPDIR:-/tmp}/asymov-netns.XXXXXX")"
pids=()
status=1

cleanup() {
  local pid
  for pid in "${pids[@]}"; do kill -TERM "$pid" 2>/dev/null || true; done
  for _ in $(seq 30); do
    local alive=0
    for pid in "${pids[@]}"; do kill -0 "$pid" 2>/dev/null && alive=1; done
    [[ $alive == 0 ]] && break
    sleep 0.1
  done
  for pid in "${pids[@]}"; do kill -KILL "$pid" 2>/dev/null || true; done
  wait 2>/dev/null || true
  for h in "${hosts[@]}"; do ip netns del "$tag$h" 2>/dev/null || true; done
  ip netns del "$sw" 2>/dev/null || true
  if [[ $status == 0 ]]; then rm -rf "$work"; else echo "logs kept in $work"; fi
}
trap cleanup EXIT
trap 'exit 1' INT TERM

fail() {
  echo "FAIL: $*"
  for f in "$work"/*.log; do echo "---- $f"; tail -n 25 "$f"; done
  exit 1
}

# --- the network: bridge br0 in namespace $sw, one veth pair per host ----------------------------
ip netns add "$sw" || fail "cannot create namespace $sw"
ip -n "$sw" link add br0 type bridge
ip -n "$sw" link set br0 up
ip -n "$sw" link set lo up
for h in "${hosts[@]}"; do
  ns="$tag$h"
  ip netns add "$ns" || fail "cannot create namespace $ns"
  ip link add "${tag}${h}0" netns "$ns" type veth peer name "${tag}${h}1" netns "$sw" ||
    fail "cannot create the veth pair of host $h"
  ip -n "$ns" link set "${tag}${h}0" name eth0
  ip -n "$ns" addr add "${addr[$h]}/24" dev eth0
  ip -n "$ns" link set eth0 up
  ip -n "$ns" link set lo up
  ip -n "$sw" link set "${tag}${h}1" master br0
  ip -n "$sw" link set "${tag}${h}1" up
done

# --- the team ----------------------------------------------------------------------------------
server="${addr[a]}:11811"
flags=(--domain 7 --transport discovery-client-udp --discovery-server "$server")

run_on() {  # run_on HOST NAME CMD... — background process in a host's namespace, logged
  local h="$1" name="$2"; shift 2
  ip netns exec "$tag$h" "$@" >"$work/$name.log" 2>&1 &
  pids+=("$!")
}
wait_log() {  # wait_log NAME PATTERN SECONDS
  local deadline=$((SECONDS + $3))
  until grep -q "$2" "$work/$1.log" 2>/dev/null; do
    (( SECONDS < deadline )) || fail "$1 did not print '$2' within $3 s"
    sleep 0.2
  done
}

run_on a discovery fastdds discovery -i 0 -l "${addr[a]}" -p 11811
wait_log discovery "Server is running" 20
run_on b worker-b "$bin/asymov-roadmap-worker" --id "worker-b-$tag" "${flags[@]}"
run_on c worker-c "$bin/asymov-roadmap-worker" --id "worker-c-$tag" "${flags[@]}"
wait_log worker-b '^READY' 30
wait_log worker-c '^READY' 30
run_on a coordinator "$bin/asymov-coordinator" --min-workers 2 "${flags[@]}"
wait_log coordinator '^READY' 60

start=$SECONDS
ip netns exec "${tag}a" "$bin/asymov" plan --distributed "${flags[@]}" --seed "$seed" --json-stats \
  -o "$work/plan.json" "$scene" "$domain_file" "$problem" >"$work/plan.log" 2>&1
rc=$?
elapsed=$((SECONDS - start))
[[ $rc == 0 ]] || fail "asymov plan --distributed exited with $rc"
"$bin/asymov" validate "$work/plan.json" >"$work/validate.log" 2>&1 || fail "the plan does not validate"

stats=$(grep '^{' "$work/plan.log" | tail -n 1)
echo "PASS: B1 planned across 3 namespaces (UDP only, discovery server) in ${elapsed} s wall"
echo "per-host figures (from the plan statistics):"
for h in b c; do
  w="worker-$h-$tag"
  req=$(grep -o "\"$w\":{\"dropped\":[a-z]*,\"requests\":[0-9]*}" <<<"$stats" | grep -o '[0-9]*}$' | tr -d '}')
  maps=$(grep -o "\"roadmaps_by_worker\":{[^}]*}" <<<"$stats" | grep -o "\"$w\":[0-9]*" | cut -d: -f2)
  [[ -n "$req" && "$req" -gt 0 ]] || fail "host $h served no roadmap requests"
  echo "  host $h ($w): ${req} roadmap requests, ${maps:-0} roadmaps grown"
done
echo "  plan: $(grep -o '"actions":[0-9]*' <<<"$stats" | head -n 1), $(grep -o '"planning_seconds":[0-9.]*' <<<"$stats")"
status=0
exit 0
