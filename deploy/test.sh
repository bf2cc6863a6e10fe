#!/usr/bin/env bash
# Installs what is missing, builds, and runs every test with ctest (prints ctest's summary).
# Usage: deploy/test.sh [release|debug|asan]   (extra ctest arguments via ASYMOV_CTEST_ARGS)
set -euo pipefail
cd "$(dirname "$0")/.."
preset="${1:-release}"
deploy/install-deps.sh
deploy/build.sh "$preset"
# Shared-memory segments left by killed DDS processes of an earlier run.
fastdds shm clean >/dev/null 2>&1 || true
# shellcheck disable=SC2086
ctest --preset "$preset" --timeout 600 ${ASYMOV_CTEST_ARGS:-}
