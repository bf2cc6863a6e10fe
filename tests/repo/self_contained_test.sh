#!/usr/bin/env bash
# The repository stands on its own: no tracked file (CMake, code, test, script, doc) may name a path
# outside it — a sibling folder of the clone, or an absolute path of one machine.
# Usage: self_contained_test.sh SOURCE_DIR
set -euo pipefail
cd "$1"
# The patterns are spelt in pieces so that this file does not match itself.
dotdot='\.\./'
patterns=(
  "${dotdot}shared"                  # the sibling reference folder of the developers' machines
  "(^|[^.a-z_])shared/(benchmarks|notes|seed|hooks)"
  "/work/""(main|\\.library)"      # absolute paths of the developers' machines
)
found=0
for p in "${patterns[@]}"; do
  if git ls-files -z | xargs -0 grep -nIE -e "$p" -- 2>/dev/null | grep -v '^tests/repo/self_contained_test.sh:'; then
    found=1
  fi
done
if [[ $found -ne 0 ]]; then
  echo "FAIL: the lines above point outside the repository; copy what they need into it"
  exit 1
fi
echo "PASS: no tracked file points outside the repository"
