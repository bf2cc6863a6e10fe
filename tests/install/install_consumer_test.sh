#!/usr/bin/env bash
# Installs the build tree into a temporary prefix, builds tests/install/consumer against it with
# find_package(asymov CONFIG), and plans B5 with it; then checks that an installed binary finds its
# QoS profiles under the prefix (not in the source tree) and prints the version.
# Usage: install_consumer_test.sh SOURCE_DIR BUILD_DIR
set -euo pipefail
src="$1"
build="$2"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
prefix="$work/prefix"

cmake --install "$build" --prefix "$prefix" >"$work/install.log"
for f in bin/asymov bin/asymov-coordinator bin/asymov-roadmap-worker bin/asymov-task-worker bin/asymov-task \
         lib/cmake/asymov/asymovConfig.cmake lib/cmake/asymov/asymov-targets.cmake \
         include/asymov/hybrid/planning_pipeline.h include/asymov/core/version.h include/asymov/idl/envelope.h \
         share/asymov/profiles/default.xml share/asymov/problems/b5/scene.yaml \
         share/asymov/problems/ipc/gripper/domain.pddl lib/systemd/system/asymov-coordinator.service; do
  [[ -e "$prefix/$f" ]] || { echo "FAIL: $f not installed"; exit 1; }
done
# Units start the binaries of this prefix.
grep -q "^ExecStart=$prefix/bin/asymov-coordinator" "$prefix/lib/systemd/system/asymov-coordinator.service" \
  || { echo "FAIL: unit does not start $prefix/bin/asymov-coordinator"; exit 1; }
# No file of the installation names the source or build tree.
if grep -rIl -e "$src" -e "$build" "$prefix/share" "$prefix/include" "$prefix/lib/cmake" "$prefix/lib/systemd"; then
  echo "FAIL: installed files name the source or build tree"; exit 1
fi

cmake -S "$src/tests/install/consumer" -B "$work/consumer" -G Ninja -DCMAKE_BUILD_TYPE=Release \
      -DCMAKE_PREFIX_PATH="$prefix" >"$work/configure.log" || { cat "$work/configure.log"; exit 1; }
cmake --build "$work/consumer" >"$work/build.log" || { cat "$work/build.log"; exit 1; }
out="$("$work/consumer/plan_with_asymov" "$prefix/share/asymov/problems/b5/scene.yaml" \
       "$prefix/share/asymov/problems/b5/domain.pddl" "$prefix/share/asymov/problems/b5/problem.pddl")"
echo "$out"
[[ "$out" =~ actions\ [1-9][0-9]*\ valid\ 1 ]] || { echo "FAIL: consumer did not plan B5"; exit 1; }

# The installed binaries: --version, and the profiles of the prefix (the source tree's are hidden).
"$prefix/bin/asymov" --version | grep -q "^asymov [0-9]" || { echo "FAIL: asymov --version"; exit 1; }
for b in asymov-task asymov-roadmap asymov-task-worker asymov-roadmap-worker asymov-coordinator asymov-scene-octomap; do
  "$prefix/bin/$b" --version | grep -q "^$b [0-9]" || { echo "FAIL: $b --version"; exit 1; }
done
# A service started from the prefix with ASYMOV_PROFILES unset uses <prefix>/share/asymov/profiles:
# give it a profiles folder there that cannot load and expect the error to name it.
mv "$prefix/share/asymov/profiles/default.xml" "$prefix/share/asymov/profiles/default.xml.off"
set +e
env -u ASYMOV_PROFILES timeout 20 "$prefix/bin/asymov-task-worker" --domain 199 >"$work/worker.log" 2>&1
rc=$?
set -e
cat "$work/worker.log"
grep -q "$prefix/share/asymov/profiles" "$work/worker.log" \
  || { echo "FAIL: installed worker did not look for its profiles under the prefix (exit $rc)"; exit 1; }
echo "PASS"
