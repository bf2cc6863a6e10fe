#!/usr/bin/env bash
# deploy/package.sh makes asymov_<version>_amd64.deb; its listing holds the binaries, libraries,
# CMake package, profiles and units under /usr; the extracted asymov --version runs and says the
# version CMake gave it. Usage: package_test.sh SOURCE_DIR BUILD_DIR VERSION
set -euo pipefail
src="$1"
build="$2"
version="$3"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
deb="$("$src/deploy/package.sh" "$build")"
[[ "$(basename "$deb")" == "asymov_${version}_amd64.deb" ]] || { echo "FAIL: package named $deb"; exit 1; }
dpkg-deb -c "$deb" >"$work/list"
for f in ./usr/bin/asymov ./usr/bin/asymov-coordinator ./usr/bin/asymov-roadmap-worker ./usr/bin/asymov-task-worker \
         ./usr/lib/cmake/asymov/asymovConfig.cmake ./usr/share/asymov/profiles/default.xml \
         ./usr/lib/systemd/system/asymov-coordinator.service ./usr/lib/sysusers.d/asymov.conf \
         ./usr/share/doc/asymov/LICENSE \
         ./usr/include/asymov/hybrid/planning_pipeline.h; do
  grep -q " $f\$" "$work/list" || { echo "FAIL: $f not in the package"; cat "$work/list"; exit 1; }
done
dpkg-deb -f "$deb" Package Version Architecture Depends | tee "$work/fields"
grep -q "^Version: $version" "$work/fields" || { echo "FAIL: version field"; exit 1; }
grep -q "^Depends: .*libfastrtps" "$work/fields" || { echo "FAIL: Depends does not name Fast DDS"; exit 1; }
dpkg-deb -e "$deb" "$work/control"
grep -q "systemd-sysusers asymov.conf" "$work/control/postinst" || { echo "FAIL: no postinst creating the service user"; exit 1; }
dpkg-deb -x "$deb" "$work/root"
grep -q "^ExecStart=/usr/bin/asymov-coordinator" "$work/root/usr/lib/systemd/system/asymov-coordinator.service" \
  || { echo "FAIL: unit does not start /usr/bin/asymov-coordinator"; exit 1; }
out="$("$work/root/usr/bin/asymov" --version)"
echo "$out"
[[ "$out" == "asymov $version" ]] || { echo "FAIL: extracted asymov --version said '$out'"; exit 1; }
echo "PASS"
