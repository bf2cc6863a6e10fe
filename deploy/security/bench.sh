#!/usr/bin/env bash
# deploy/security/bench.sh — what DDS Security costs. Two teams side by side on two DDS domains, one
# plain and one with DDS Security (a keystore made here by make-ca.sh): coordinator + 2 roadmap
# workers each. For every seed, `asymov plan --distributed` of the problem on each team, one right
# after the other; prints wall time (client start-up and discovery included) and search time of
# both and their ratios, and whether the plans have the same actions. Then transport_bench
# --security: request/reply round trips with and without security over shm+udp, udp-only, shm-only.
# Usage: deploy/security/bench.sh [BUILD_DIR] [--seeds "1 2 3"] [--problem DIR] [--rounds N]
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
build="$here/build"
if [[ $# -gt 0 && "$1" != --* ]]; then build="$1"; shift; fi
seeds="1 2 3 4 5"
problem="$here/problems/b1"
rounds=2000
while [[ $# -gt 0 ]]; do
  case "$1" in
    --seeds) seeds="$2"; shift 2 ;;
    --problem) problem="$2"; shift 2 ;;
    --rounds) rounds="$2"; shift 2 ;;
    *) echo "bench.sh: unknown argument '$1'" >&2; exit 1 ;;
  esac
done
bin="$build/bin"
work="$(mktemp -d /tmp/asymov-security-bench.XXXXXX)"
pids=()
cleanup() {
  for p in "${pids[@]}"; do kill "$p" 2>/dev/null || true; done
  wait 2>/dev/null || true
  rm -rf "$work"
}
trap cleanup EXIT

ks="$work/keystore"
"$here/deploy/security/make-ca.sh" "$ks" team --task-workers 0 >/dev/null
plain_domain=$((90 + $$ % 5))
secure_domain=$((95 + $$ % 5))
start_team() {  # start_team DOMAIN TAG [security...]
  local domain="$1" tag="$2"
  shift 2
  local sec_c=() sec_w1=() sec_w2=()
  if [[ $# -gt 0 ]]; then
    sec_c=(--security "$ks/enclaves/coordinator")
    sec_w1=(--security "$ks/enclaves/roadmap-1")
    sec_w2=(--security "$ks/enclaves/roadmap-2")
  fi
  "$bin/asymov-roadmap-worker" --id "roadmap-1-$tag" --domain "$domain" "${sec_w1[@]}" >"$work/$tag-w1.log" 2>&1 &
  pids+=($!)
  "$bin/asymov-roadmap-worker" --id "roadmap-2-$tag" --domain "$domain" "${sec_w2[@]}" >"$work/$tag-w2.log" 2>&1 &
  pids+=($!)
  "$bin/asymov-coordinator" --id "coordinator-$tag" --domain "$domain" --min-workers 2 "${sec_c[@]}" \
    >"$work/$tag-c.log" 2>&1 &
  pids+=($!)
  for _ in $(seq 300); do grep -q READY "$work/$tag-c.log" && return 0; sleep 0.1; done
  echo "bench.sh: the $tag coordinator did not start:" >&2
  cat "$work/$tag-c.log" >&2
  exit 1
}
start_team "$plain_domain" plain
start_team "$secure_domain" secure on

now() { date +%s.%N; }
echo "# $(basename "$problem") distributed, coordinator + 2 roadmap workers, plain vs DDS Security (one run)"
printf "%-5s %9s %9s %6s %11s %11s %6s %s\n" seed plain_s secure_s ratio plain_search secure_search ratio same_actions
for seed in $seeds; do
  args=("$problem/scene.yaml" "$problem/domain.pddl" "$problem/problem.pddl" --seed "$seed" --quiet --distributed)
  t0=$(now)
  "$bin/asymov" plan "${args[@]}" -o "$work/plain.json" --domain "$plain_domain" --coordinator coordinator-plain \
    >/dev/null 2>"$work/plain.err" || { cat "$work/plain.err" >&2; exit 1; }
  t1=$(now)
  "$bin/asymov" plan "${args[@]}" -o "$work/secure.json" --domain "$secure_domain" --coordinator coordinator-secure \
    --security "$ks/enclaves/client" >/dev/null 2>"$work/secure.err" || { cat "$work/secure.err" >&2; exit 1; }
  t2=$(now)
  python3 - "$seed" "$t0" "$t1" "$t2" "$work/plain.json" "$work/secure.json" "$work/times" <<'PY'
import json, sys
seed = sys.argv[1]
t0, t1, t2 = map(float, sys.argv[2:5])
plain, secure = (json.load(open(p)) for p in sys.argv[5:7])
def search(doc):
    return doc["statistics"].get("planning_seconds", 0.0)
def actions(doc):
    return [a.get("pddl", "") for a in doc["actions"]]
a, b = t1 - t0, t2 - t1
sa, sb = search(plain), search(secure)
print(f"{seed:<5} {a:9.2f} {b:9.2f} {b / a:6.2f} {sa:11.2f} {sb:11.2f} {sb / sa if sa else 0:6.2f} "
      f"{'yes' if actions(plain) == actions(secure) else 'NO'}")
with open(sys.argv[7], "a") as out:
    out.write(f"{a} {b} {sa} {sb}\n")
PY
done
python3 - "$work/times" <<'PY'
import statistics, sys
rows = [list(map(float, line.split())) for line in open(sys.argv[1])]
cols = list(zip(*rows))
med = [statistics.median(c) for c in cols]
tot = [sum(c) for c in cols]
print(f"median wall {med[0]:.2f} s vs {med[1]:.2f} s (ratio of medians {med[1] / med[0]:.2f}, of totals "
      f"{tot[1] / tot[0]:.2f}); median search {med[2]:.2f} s vs {med[3]:.2f} s (ratio of totals {tot[3] / tot[2]:.2f})")
PY
echo
echo "# request/reply round trips (transport_bench --security --rounds $rounds)"
"$bin/transport_bench" --security --rounds "$rounds"
