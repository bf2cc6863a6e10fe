#!/usr/bin/env bash
# Installs exactly the Debian 12 packages asymov needs to build, test and run.
# Idempotent: prints what is missing, installs only that, and does nothing when all are present.
set -euo pipefail

PACKAGES=(
  build-essential cmake ninja-build pkg-config git clang-format dpkg-dev
  libfastrtps-dev libfastcdr-dev fastddsgen fastdds-tools libssl-dev openssl
  libeigen3-dev libfcl-dev libccd-dev libompl-dev liboctomap-dev libassimp-dev liburdfdom-dev
  libboost-filesystem-dev libboost-system-dev libboost-serialization-dev
  libyaml-cpp-dev nlohmann-json3-dev libcli11-dev libspdlog-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  cyclonedds-dev cyclonedds-tools
  iproute2 procps python3
  chromium fonts-dejavu-core
)

# --fuzz: also clang and libFuzzer (deploy/fuzz.sh; not needed by the default build).
if [ "${1:-}" = "--fuzz" ]; then
  PACKAGES+=(clang-14 libclang-rt-14-dev)
fi

missing=()
for p in "${PACKAGES[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#PACKAGES[@]} packages present, nothing to do"
  exit 0
fi

echo "install-deps: installing ${#missing[@]} missing package(s): ${missing[*]}"
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
echo "install-deps: done"
