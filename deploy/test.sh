#!/usr/bin/env bash
# Installs what is missing, builds, and runs the tests with ctest (prints ctest's summary).
# Usage: deploy/test.sh [release|debug|asan]   (extra ctest arguments via ASYMOV_CTEST_ARGS)
#   release, debug: every test.
#   asan: the unit and single-process tests under AddressSanitizer + UndefinedBehaviorSanitizer (the
#         multi-process DDS, ROS 2, network-namespace, deploy and install tests run in release only:
#         they test timing and processes, not memory, and would take several times longer).
set -euo pipefail
cd "$(dirname "$0")/.."
preset="${1:-release}"
deploy/install-deps.sh
deploy/build.sh "$preset"
# Shared-memory segments left by killed DDS processes of an earlier run.
fastdds shm clean >/dev/null 2>&1 || true
select=()
if [[ "$preset" == "asan" ]]; then
  select=(-LE "multiprocess|distributed|ros2|netns|deploy|install")
  # Leaks are reported by LeakSanitizer; a sanitizer report fails the test.
  export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=0:halt_on_error=1}"
  export LSAN_OPTIONS="${LSAN_OPTIONS:-suppressions=$PWD/deploy/sanitizers/lsan.supp:print_suppressions=0}"
  export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}"
fi
# shellcheck disable=SC2086
ctest --preset "$preset" --timeout 900 "${select[@]}" ${ASYMOV_CTEST_ARGS:-}
