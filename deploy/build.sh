#!/usr/bin/env bash
# Configures and builds asymov with a CMake preset (default: release). Binaries land in build/bin/.
# Usage: deploy/build.sh [release|debug|asan]
set -euo pipefail
cd "$(dirname "$0")/.."
preset="${1:-release}"
jobs="${ASYMOV_JOBS:-$(nproc)}"
cmake --preset "$preset" >/dev/null
cmake --build --preset "$preset" -j "$jobs"
