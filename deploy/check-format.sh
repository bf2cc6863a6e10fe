#!/usr/bin/env bash
# Checks that every tracked C++ file is formatted with the repository's .clang-format (clang-format 14,
# as Debian 12 ships it). Prints the files that are not and exits 1; `deploy/check-format.sh --fix`
# formats them in place.
set -euo pipefail
cd "$(dirname "$0")/.."
command -v clang-format >/dev/null || { echo "check-format: clang-format missing (deploy/install-deps.sh)" >&2; exit 30; }
mapfile -t files < <(git ls-files '*.cpp' '*.h' '*.c' '*.hpp')
if [[ "${1:-}" == "--fix" ]]; then
  clang-format -i "${files[@]}"
  exit 0
fi
bad=()
for f in "${files[@]}"; do
  clang-format --dry-run -Werror "$f" >/dev/null 2>&1 || bad+=("$f")
done
if [[ ${#bad[@]} -gt 0 ]]; then
  printf 'not formatted (deploy/check-format.sh --fix): %s\n' "${bad[@]}"
  exit 1
fi
echo "check-format: ${#files[@]} files formatted"
