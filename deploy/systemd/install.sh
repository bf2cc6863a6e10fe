#!/usr/bin/env bash
# deploy/systemd/install.sh — installs the built binaries and profiles under /usr/local (cmake
# --install) and the systemd units. Then edit /etc/asymov/asymov.env and, e.g.:
#   systemctl enable --now asymov-coordinator asymov-roadmap-worker@1 asymov-roadmap-worker@2
# A host that only adds roadmap workers enables only asymov-roadmap-worker@N.
set -euo pipefail
repo="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
build="${1:-$repo/build}"
cmake --install "$build" --prefix /usr/local
install -d /etc/asymov
[[ -f /etc/asymov/asymov.env ]] || install -m 0644 "$repo/deploy/systemd/asymov.env" /etc/asymov/asymov.env
for unit in asymov.target asymov-coordinator.service asymov-roadmap-worker@.service asymov-task-worker.service; do
  install -m 0644 "$repo/deploy/systemd/$unit" /etc/systemd/system/$unit
done
# The one service user of the units (asymov.sysusers).
install -d /etc/sysusers.d
install -m 0644 "$repo/deploy/systemd/asymov.sysusers" /etc/sysusers.d/asymov.conf
if command -v systemd-sysusers >/dev/null; then
  systemd-sysusers /etc/sysusers.d/asymov.conf
elif ! id asymov >/dev/null 2>&1; then
  useradd --system --no-create-home --home-dir /var/lib/asymov --shell /usr/sbin/nologin asymov
fi
if systemctl is-system-running >/dev/null 2>&1; then systemctl daemon-reload; fi
echo "installed; edit /etc/asymov/asymov.env, then systemctl enable --now asymov-coordinator asymov-roadmap-worker@1"
