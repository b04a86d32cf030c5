#!/bin/sh
# Installs what GaitSwarm needs to build and test, from Debian's packages (Debian 12+, Ubuntu 24.04+: Qt 6.4 or newer).
# Fast when everything is already there (no apt-get update). With --bench, also the benchmark peers.
set -eu
PKGS="cmake g++ make qt6-base-dev qt6-serialport-dev libeigen3-dev libqcustomplot-dev libbox2d-dev libmujoco-dev liburdfdom-dev pkg-config"
# The export tests: the Arduino sketches built for the Uno and the Mega (docs/export.md), the MicroPython module run.
PKGS="$PKGS gcc-avr avr-libc arduino-core-avr arduino-mk python3"
if [ "${1:-}" = "--bench" ]; then
  PKGS="$PKGS libbenchmark-dev liborocos-kdl-dev libpagmo-dev"
fi
missing=""
for p in $PKGS; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing="$missing $p"
done
[ -z "$missing" ] && exit 0
SUDO=""
[ "$(id -u)" -eq 0 ] || SUDO="sudo"
echo "Installing:$missing"
$SUDO apt-get update -q
DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -q --no-install-recommends $missing
