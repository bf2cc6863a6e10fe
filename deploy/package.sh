#!/usr/bin/env bash
# Builds the Debian package of a configured, built tree with CPack: prints the path of
# <build>/package/asymov_<version>_amd64.deb (everything `cmake --install` installs, under /usr).
# Usage: deploy/package.sh [BUILD_DIR]   (default: build/, the release preset; run deploy/build.sh first)
set -euo pipefail
repo="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="$(cd "${1:-$repo/build}" && pwd)"
command -v dpkg-shlibdeps >/dev/null || { echo "package.sh: dpkg-shlibdeps missing (apt-get install dpkg-dev)" >&2; exit 30; }
(cd "$build" && cpack -G DEB --config CPackConfig.cmake >"$build/cpack.log" 2>&1) \
  || { cat "$build/cpack.log" >&2; exit 1; }
version="$(sed -n 's/^set(CPACK_PACKAGE_VERSION "\(.*\)")$/\1/p' "$build/CPackConfig.cmake")"
deb="$build/package/asymov_${version}_amd64.deb"
[[ -f "$deb" ]] || { echo "package.sh: $deb was not made (see $build/cpack.log)" >&2; exit 1; }
echo "$deb"
