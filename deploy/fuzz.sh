#!/usr/bin/env bash
# Builds the libFuzzer harnesses (tests/fuzz) in build-fuzz/ with clang and runs one or all of them:
#   deploy/fuzz.sh pddl|scene|plan|wire|all SECONDS
# Corpora live in build-fuzz/corpus/<target> (seeded from problems/; tests/fuzz/regressions/<target>
# holds the inputs that once crashed, run every time), crashes in
# build-fuzz/crashes/<target>. Exit status 1 when a harness found a crash. FUZZ_SEED=N makes a run
# repeatable (CI uses it); FUZZ_RUNS=N stops after N inputs (SECONDS 0: no time limit), e.g.
#   FUZZ_RUNS=1000000 deploy/fuzz.sh wire 0
set -euo pipefail
cd "$(dirname "$0")/.."
target=${1:-all}
seconds=${2:-60}
"$(dirname "$0")/install-deps.sh" --fuzz
if [ "$target" = all ]; then targets=(pddl scene plan wire); else targets=("$target"); fi
for t in "${targets[@]}"; do
  case "$t" in pddl|scene|plan|wire) ;; *) echo "fuzz.sh: unknown target '$t' (pddl, scene, plan, wire, all)" >&2; exit 2 ;; esac
done

if [ ! -f build-fuzz/build.ninja ]; then
  CXX=clang++ cmake -S . -B build-fuzz -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DASYMOV_BUILD_FUZZERS=ON \
    -DASYMOV_BUILD_TESTS=OFF -DASYMOV_BUILD_BENCHMARKS=OFF
fi
cmake --build build-fuzz --target "${targets[@]/#/fuzz_}"

seed() {  # seed corpus of a target, from the shipped problems
  local t=$1 dir=build-fuzz/corpus/$1
  mkdir -p "$dir"
  [ -n "$(ls -A "$dir")" ] && return 0
  case "$t" in
    pddl)
      for d in problems/*/domain.pddl problems/ipc/*/domain.pddl problems/ipc-numeric/*/domain.pddl; do
        for p in "$(dirname "$d")"/*.pddl; do
          [ "$p" = "$d" ] && continue
          { cat "$d"; printf '\0'; cat "$p"; } > "$dir/$(echo "$p" | tr / _)"
        done
      done ;;
    scene)
      for f in problems/*/scene*.yaml; do cp "$f" "$dir/$(echo "$f" | tr / _)"; done ;;
    plan)
      if [ -x build/bin/asymov ]; then
        build/bin/asymov plan problems/b5/scene.yaml problems/b5/domain.pddl problems/b5/problem.pddl \
          -o "$dir/b5.json" --quiet --time-limit 60 || true
      fi
      printf '{"format": "asymov-plan", "version": 1}' > "$dir/minimal.json" ;;
    wire)  # one well-formed message per receiver, written by the harness itself
      ASYMOV_FUZZ_SEED_DIR="$dir" build-fuzz/bin/fuzz_wire -runs=0 >/dev/null 2>&1 ;;
  esac
}

status=0
for t in "${targets[@]}"; do
  seed "$t"
  mkdir -p "build-fuzz/crashes/$t"
  echo "fuzz.sh: $t for $seconds s"
  extra=()
  # No per-input leak check for wire and scene: the wire harness keeps workers between inputs
  # (loading a scene per input would cost most of the time) and the scene loader's libraries keep
  # static state, so nearly every input looked like a leak and LeakSanitizer's scan after it took
  # 75% of the time. LeakSanitizer still checks when the run ends (a report fails the run below).
  case "$t" in wire|scene) extra+=(-detect_leaks=0) ;; esac
  [ -n "${FUZZ_SEED:-}" ] && extra+=(-seed="$FUZZ_SEED")
  [ -n "${FUZZ_RUNS:-}" ] && extra+=(-runs="$FUZZ_RUNS")
  # Inputs that once crashed (tests/fuzz/regressions/<target>) run first, every time.
  regressions=()
  [ -d "tests/fuzz/regressions/$t" ] && regressions+=("tests/fuzz/regressions/$t")
  if ! build-fuzz/bin/fuzz_"$t" "build-fuzz/corpus/$t" "${regressions[@]}" "${extra[@]}" -max_total_time="$seconds" -timeout=10 \
      -rss_limit_mb=4096 -max_len=65536 -print_final_stats=1 -artifact_prefix="build-fuzz/crashes/$t/" \
      2>&1 | tee "build-fuzz/$t.log" | grep -E "^#[0-9]+.*(DONE|pulse)|ERROR|SUMMARY|stat::"; then
    :
  fi
  if ls "build-fuzz/crashes/$t"/{crash,timeout,oom,leak}-* >/dev/null 2>&1; then
    echo "fuzz.sh: $t found crashes: $(ls "build-fuzz/crashes/$t")"
    status=1
  fi
  if grep -qE "ERROR: (LeakSanitizer|AddressSanitizer)" "build-fuzz/$t.log"; then
    echo "fuzz.sh: $t: a sanitizer reported an error (build-fuzz/$t.log)"
    status=1
  fi
done
exit $status
