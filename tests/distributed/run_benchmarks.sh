#!/usr/bin/env bash
# Distributed vs embedded planning time (issue 7's benchmark): for each problem folder and seed, runs
# `asymov plan` embedded and `asymov plan --distributed` against 1 coordinator + 2 roadmap workers
# started here (own DDS domain), checks both plans have the same actions, and prints wall times and
# the ratio distributed / embedded (goal <= 1.25), for the whole command (wall: includes the client's
# DDS discovery) and for the search alone (planning_seconds of the plan files). Then roadmap growth with 1 vs 2 workers
# (distributed_growth_bench). Usage:
#   tests/distributed/run_benchmarks.sh BUILD_DIR [--seeds "1 2 3"] [--time-limit S] [PROBLEM_DIR...]
# Default problems: problems/b1 and a B6 instance (4 robots, 12 boxes, 4 rooms) from asymov bench-gen.
set -euo pipefail
build=${1:?usage: run_benchmarks.sh BUILD_DIR [--seeds "1 2"] [--time-limit S] [PROBLEM_DIR...]}
shift
seeds="1 2 3"
limit=60
problems=()
while [ $# -gt 0 ]; do
  case "$1" in
    --seeds) seeds=$2; shift 2 ;;
    --time-limit) limit=$2; shift 2 ;;
    *) problems+=("$1"); shift ;;
  esac
done
here=$(cd "$(dirname "$0")/../.." && pwd)
bin=$build/bin
work=$(mktemp -d /tmp/asymov-dist-bench.XXXXXX)
domain=$((85 + $$ % 5))
pids=()
cleanup() {
  for p in "${pids[@]}"; do kill "$p" 2>/dev/null || true; done
  wait 2>/dev/null || true
  rm -rf "$work"
}
trap cleanup EXIT
if [ ${#problems[@]} -eq 0 ]; then
  "$bin/asymov" bench-gen --rooms 4 --robots 4 --boxes 12 --seed 2 -o "$work/b6-4-12" >/dev/null
  problems=("$here/problems/b1" "$work/b6-4-12")
fi
for w in 1 2; do
  "$bin/asymov-roadmap-worker" --id "bench-w$w-$$" --domain $domain >"$work/w$w.log" 2>&1 &
  pids+=($!)
done
"$bin/asymov-coordinator" --id "bench-c-$$" --domain $domain --min-workers 2 >"$work/c.log" 2>&1 &
pids+=($!)
for _ in $(seq 100); do grep -q READY "$work/c.log" && break; sleep 0.1; done

now() { date +%s.%N; }
printf "%-10s %4s %6s %9s %9s %6s %10s %10s %6s %s\n" problem seed exit emb_wall dist_wall ratio emb_search dist_search ratio same_actions
for dir in "${problems[@]}"; do
  name=$(basename "$dir")
  for seed in $seeds; do
    args=("$dir/scene.yaml" "$dir/domain.pddl" "$dir/problem.pddl" --seed "$seed" --time-limit "$limit" --quiet)
    t0=$(now); set +e
    "$bin/asymov" plan "${args[@]}" -o "$work/emb.json" >/dev/null 2>&1; rc_e=$?
    t1=$(now)
    "$bin/asymov" plan "${args[@]}" -o "$work/dist.json" --distributed --domain $domain >/dev/null 2>"$work/dist.err"; rc_d=$?
    t2=$(now); set -e
    python3 - "$t0" "$t1" "$t2" "$name" "$seed" "$rc_e" "$rc_d" "$work/emb.json" "$work/dist.json" <<'PY'
import json, sys
t0, t1, t2 = map(float, sys.argv[1:4])
name, seed, rc_e, rc_d, emb, dist = sys.argv[4:10]
e, d = t1 - t0, t2 - t1
se = sd = float('nan')
same = '-'
if rc_e == '0' and rc_d == '0':
    a, b = json.load(open(emb)), json.load(open(dist))
    same = 'yes' if [x['pddl'] for x in a['actions']] == [x['pddl'] for x in b['actions']] else 'NO'
    se, sd = a['statistics']['planning_seconds'], b['statistics']['planning_seconds']
print('%-10s %4s %6s %9.2f %9.2f %6.2f %10.2f %10.2f %6.2f %s' % (name, seed, rc_e + '/' + rc_d, e, d, d / e, se, sd, sd / se, same))
PY
  done
done
echo
echo "roadmap growth, 1 vs 2 workers (B6 scene, 52 roadmaps x 150 nodes):"
scene=${problems[-1]}/scene.yaml
"$bin/distributed_growth_bench" --scene "$scene" --nodes 150 --domain $((domain + 5)) 2>/dev/null | grep -v '^\['
echo "load average: $(cut -d' ' -f1-3 /proc/loadavg)"
