#!/usr/bin/env bash
# deploy/soak.sh — soak and chaos run of a local team (deploy/launch.sh: a coordinator and N roadmap
# workers, supervised). C client loops send R plan requests (`asymov plan --distributed`, the problems
# of problems/b*, paced evenly over the duration) while a chaos loop, every MIN..MAX s, SIGKILLs a
# worker (launch.sh restarts it), SIGSTOPs one for 3-8 s then SIGCONTs it, or SIGTERMs one; once, at
# --pause-coordinator-at, it pauses the coordinator for 5 s. The coordinator's RSS is sampled every 5 s.
#
# Every answer is checked: exit 0 needs a plan that `asymov validate` accepts; any other exit must be
# a documented code (README "Exit codes"); a request the client did not answer within its bound (the
# time limit + 120 s) is lost; the coordinator must not answer a request twice; a request with no
# fault in the --recovery s before it started nor while it ran must be a plan.
#
# Usage: deploy/soak.sh [--duration S] [--requests R] [--clients C] [--workers N] [--chaos-min S]
#                       [--chaos-max S] [--pause-coordinator-at S|off] [--recovery S] [--time-limit S]
#                       [--domain D] [--bin DIR] [--out DIR] [--seed K] [--transport MODE]
# Defaults: the soak of deploy/README.md: 600 s, 200 requests, 4 clients, 2 workers, chaos every
# 15-30 s, the coordinator paused once at 300 s, recovery 20 s.
# Prints a summary (answers by exit code, plans validated, faults injected, RSS curve) and writes it
# to OUT/summary.txt. Exit status: 0 when every check holds, 1 when one does not, 2 on bad arguments.
set -euo pipefail

repo="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
duration=600 requests=200 clients=4 workers=2 chaos_min=15 chaos_max=30 pause_at=300 recovery=20
time_limit=60 domain=$(( 100 + $$ % 100 )) bin="$repo/build/bin" out="" seed=1 transport=shm+udp

usage() { sed -n '2,21p' "${BASH_SOURCE[0]}" | sed 's/^# \{0,1\}//'; }
number() { [[ "$2" =~ ^[0-9]+$ ]] || { echo "soak.sh: $1 needs a whole number, got '$2'" >&2; exit 2; }; }
while [[ $# -gt 0 ]]; do
  case "$1" in
    --duration) number "$1" "$2"; duration="$2"; shift 2 ;;
    --requests) number "$1" "$2"; requests="$2"; shift 2 ;;
    --clients) number "$1" "$2"; clients="$2"; shift 2 ;;
    --workers) number "$1" "$2"; workers="$2"; shift 2 ;;
    --chaos-min) number "$1" "$2"; chaos_min="$2"; shift 2 ;;
    --chaos-max) number "$1" "$2"; chaos_max="$2"; shift 2 ;;
    --pause-coordinator-at) [[ "$2" == off ]] || number "$1" "$2"; pause_at="$2"; shift 2 ;;
    --recovery) number "$1" "$2"; recovery="$2"; shift 2 ;;
    --time-limit) number "$1" "$2"; time_limit="$2"; shift 2 ;;
    --domain) number "$1" "$2"; domain="$2"; shift 2 ;;
    --bin) bin="$2"; shift 2 ;;
    --out) out="$2"; shift 2 ;;
    --seed) number "$1" "$2"; seed="$2"; shift 2 ;;
    --transport) transport="$2"; shift 2 ;;
    -h|--help) usage; exit 0 ;;
    *) echo "soak.sh: unknown argument '$1' (see --help)" >&2; exit 2 ;;
  esac
done
(( clients >= 1 && requests >= 1 && workers >= 1 )) || { echo "soak.sh: clients, requests, workers >= 1" >&2; exit 2; }
(( chaos_min >= 1 && chaos_max >= chaos_min )) || { echo "soak.sh: need 1 <= --chaos-min <= --chaos-max" >&2; exit 2; }
for exe in asymov asymov-coordinator asymov-roadmap-worker; do
  [[ -x "$bin/$exe" ]] || { echo "soak.sh: $bin/$exe not found (build first: deploy/build.sh)" >&2; exit 2; }
done
[[ -n "$out" ]] || out="$(mktemp -d "${TMPDIR:-/tmp}/asymov-soak.XXXXXX")"
rm -rf "$out/plans" "$out/team" "$out/clients.done"  # of an earlier run into the same folder
mkdir -p "$out/plans" "$out/team"
: >"$out/results.txt" && : >"$out/chaos.txt" && : >"$out/rss.txt"
RANDOM=$seed
problems=()
for p in "$repo"/problems/b*/; do [[ -f "$p/problem.pddl" ]] && problems+=("${p%/}"); done
(( ${#problems[@]} > 0 )) || { echo "soak.sh: no problems/b*/problem.pddl" >&2; exit 2; }

t0=$(date +%s.%N)
now() { awk -v t0="$t0" -v t="$(date +%s.%N)" 'BEGIN { printf "%.1f", t - t0 }'; }

"$repo/deploy/launch.sh" --workers "$workers" --domain "$domain" --bin "$bin" --log-dir "$out/team" \
  --max-restarts 1000 -- --transport "$transport" >"$out/launch.log" 2>&1 &
launch=$!
cleanup() {
  kill -CONT $(pgrep -f -- "--domain $domain" 2>/dev/null) 2>/dev/null || true
  kill -TERM "$launch" 2>/dev/null || true
  wait "$launch" 2>/dev/null || true
}
trap cleanup EXIT
for _ in $(seq 600); do grep -q "team ready" "$out/launch.log" && break; sleep 0.1; done
grep -q "team ready" "$out/launch.log" || { echo "soak.sh: the team did not start:" >&2; cat "$out/launch.log" >&2; exit 1; }
coordinator_pid() { pgrep -f -- "asymov-coordinator --domain $domain " | head -1; }
worker_pids() { pgrep -f -- "asymov-roadmap-worker --id roadmap-[0-9]+-$launch " || true; }

# client K: requests K, K+C, ...; request i starts at i * duration / R s.
client() {
  local k="$1" i
  for (( i = k; i < requests; i += clients )); do
    local at; at=$(awk -v i="$i" -v d="$duration" -v r="$requests" 'BEGIN { printf "%.2f", i * d / r }')
    local wait_s; wait_s=$(awk -v at="$at" -v n="$(now)" 'BEGIN { w = at - n; printf "%.2f", (w > 0 ? w : 0) }')
    sleep "$wait_s"
    local p="${problems[$(( i % ${#problems[@]} ))]}" start rc=0 valid=-
    start=$(now)
    timeout $(( time_limit + 120 )) "$bin/asymov" plan "$p/scene.yaml" "$p/domain.pddl" "$p/problem.pddl" \
      -o "$out/plans/$i.json" --seed "$i" --time-limit "$time_limit" --distributed --domain "$domain" \
      --wait-coordinator 60 --transport "$transport" >"$out/plans/$i.log" 2>&1 || rc=$?
    if (( rc == 0 )); then
      valid=0
      "$bin/asymov" validate "$out/plans/$i.json" >"$out/plans/$i.validate.log" 2>&1 || valid=$?
    fi
    echo "$i $(basename "$p") $start $(now) $rc $valid" >>"$out/results.txt"
  done
}

chaos() {
  local paused=0
  RANDOM=$(( seed + 1 ))
  while true; do
    sleep $(( chaos_min + RANDOM % (chaos_max - chaos_min + 1) ))
    [[ -f "$out/clients.done" ]] && return
    if [[ "$pause_at" != off && $paused == 0 ]] && awk -v n="$(now)" -v p="$pause_at" 'BEGIN { exit !(n >= p) }'; then
      local c; c=$(coordinator_pid)
      echo "$(now) pause-coordinator $c" >>"$out/chaos.txt"
      kill -STOP "$c"; sleep 5; kill -CONT "$c"
      paused=1
      continue
    fi
    mapfile -t pids < <(worker_pids)
    (( ${#pids[@]} > 0 )) || { echo "$(now) none-up" >>"$out/chaos.txt"; continue; }
    local pid="${pids[$(( RANDOM % ${#pids[@]} ))]}"
    case $(( RANDOM % 3 )) in
      0) echo "$(now) kill $pid" >>"$out/chaos.txt"; kill -KILL "$pid" 2>/dev/null || true ;;
      1) local s=$(( 3 + RANDOM % 6 ))
         echo "$(now) stop $pid ${s}s" >>"$out/chaos.txt"
         kill -STOP "$pid" 2>/dev/null || true; sleep "$s"; kill -CONT "$pid" 2>/dev/null || true ;;
      2) echo "$(now) term $pid" >>"$out/chaos.txt"; kill -TERM "$pid" 2>/dev/null || true ;;
    esac
  done
}

rss() {
  while [[ ! -f "$out/clients.done" ]]; do
    local c; c=$(coordinator_pid)
    # t, VmRSS, RssAnon (heap), RssShmem (mapped shared memory: the peers' DDS segments), in kB.
    [[ -z "$c" ]] || echo "$(now) $(awk '/^(VmRSS|RssAnon|RssShmem):/ { printf "%s ", $2 }' "/proc/$c/status" 2>/dev/null)" >>"$out/rss.txt"
    sleep 5
  done
}

echo "soak.sh: $requests requests from $clients clients over $duration s, $workers workers, chaos every" \
     "$chaos_min-$chaos_max s, coordinator pause at $pause_at; domain $domain, $transport; files in $out"
chaos & chaos_pid=$!
rss & rss_pid=$!
client_pids=()
for (( k = 0; k < clients; ++k )); do client "$k" & client_pids+=($!); done
for pid in "${client_pids[@]}"; do wait "$pid"; done
touch "$out/clients.done"
kill "$chaos_pid" 2>/dev/null || true
wait "$chaos_pid" "$rss_pid" 2>/dev/null || true
cleanup
trap - EXIT

# The checks.
documented=" 0 10 11 20 21 30 40 "
answered=$(wc -l <"$out/results.txt")
lost=$(( requests - answered ))
timed_out=$(awk '$5 == 124' "$out/results.txt" | wc -l)
undocumented=$(awk -v d="$documented" '$5 != 124 && index(d, " " $5 " ") == 0' "$out/results.txt" | wc -l)
plans=$(awk '$5 == 0' "$out/results.txt" | wc -l)
invalid=$(awk '$5 == 0 && $6 != 0' "$out/results.txt" | wc -l)
twice=$(grep -ho 'request [^ ]* done' "$out/team/coordinator.log" | sort | uniq -d | wc -l)
faults=$(awk '{ print $1 }' "$out/chaos.txt" | tr '\n' ' ')
# A non-plan answer with no fault in the --recovery s before it started nor while it ran.
unrecovered=$(awk -v faults="$faults" -v r="$recovery" '
  BEGIN { n = split(faults, f, " ") }
  $5 != 0 { near = 0; for (j = 1; j <= n; ++j) if (f[j] + 0 >= $3 - r && f[j] + 0 <= $4 + 0) near = 1
            if (!near) print }' "$out/results.txt")
unrecovered_count=$(printf '%s' "$unrecovered" | grep -c . || true)
{
  echo "soak: $requests requests, $clients clients, $duration s, $workers workers, seed $seed"
  echo "answers by exit code: $(awk '{ print $5 }' "$out/results.txt" | sort -n | uniq -c | awk '{ printf "%s%s x%s", s, $2, $1; s = ", " }')"
  echo "plans: $plans, validated: $(( plans - invalid )), invalid: $invalid"
  echo "lost (no answer): $lost, client bound hit: $timed_out, undocumented exit codes: $undocumented"
  echo "answered twice by the coordinator: $twice"
  echo "faults injected: $(awk '{ print $2 }' "$out/chaos.txt" | sort | uniq -c | awk '{ printf "%s%s x%s", s, $2, $1; s = ", " }')"
  echo "worker restarts by launch.sh: $(grep -c 'restarting roadmap-worker' "$out/launch.log" || true)"
  echo "non-plan answers with no fault from $recovery s before to their end: $unrecovered_count"
  [[ -z "$unrecovered" ]] || printf '  %s\n' "$unrecovered"
  echo "plan time (s) min/median/max: $(awk '$5 == 0 { print $4 - $3 }' "$out/results.txt" | sort -n | awk '{ v[NR] = $1 } END { if (NR) printf "%.1f/%.1f/%.1f", v[1], v[int((NR + 1) / 2)], v[NR] }')"
  echo "coordinator RSS (MiB) every ~30 s: $(awk 'NR % 6 == 1 && $2 != "" { printf "%s%.0f", s, $2 / 1024; s = " " }' "$out/rss.txt")"
  echo "coordinator RSS (MiB) first/max/last: $(awk '$2 != "" { if (!n++) f = $2; if ($2 > m) m = $2; l = $2 } END { printf "%.0f/%.0f/%.0f", f / 1024, m / 1024, l / 1024 }' "$out/rss.txt")"
  echo "coordinator heap RSS (MiB) every ~30 s: $(awk 'NR % 6 == 1 && $3 != "" { printf "%s%.0f", s, $3 / 1024; s = " " }' "$out/rss.txt")"
  echo "coordinator shared-memory RSS (MiB) every ~30 s: $(awk 'NR % 6 == 1 && $4 != "" { printf "%s%.0f", s, $4 / 1024; s = " " }' "$out/rss.txt")"
} | tee "$out/summary.txt"
if (( lost + timed_out + undocumented + invalid + twice + unrecovered_count > 0 )); then
  echo "soak.sh: FAILED (files in $out)"
  exit 1
fi
echo "soak.sh: passed (files in $out)"
