#!/bin/sh
# Installs the Debian 12 or 13 packages WMR-NMPC Lab builds, tests and runs with.
# Only what is missing is installed; nothing is downloaded from outside Debian.
#   scripts/install-deps.sh              everything: the desktop app, the figures, the Qt suites
#   scripts/install-deps.sh --headless   core, the CLI and the emulator only, no Qt (a robot's PC)
#   scripts/install-deps.sh --package    everything, and what CPack's DEB generator runs:
#                                        dpkg-dev (dpkg-shlibdeps) and file (scripts/package.sh)
# liblapack-dev and libblas-dev: Debian 12's ipopt.pc links -llapack -lblas, but
# coinor-libipopt-dev does not pull in the development links (a fresh bookworm root failed
# to link without them).
set -eu
PACKAGES="cmake ninja-build ccache g++ pkg-config \
  libeigen3-dev coinor-libipopt-dev libboost-dev \
  liblapack-dev libblas-dev nlohmann-json3-dev libcli11-dev libopenmpi-dev openmpi-bin"
GUI_PACKAGES="qt6-base-dev qt6-base-dev-tools libqcustomplot-dev libgl-dev xvfb xauth imagemagick"
case "${1:-}" in
  --headless) ;;
  "") PACKAGES="$PACKAGES $GUI_PACKAGES" ;;
  --package) PACKAGES="$PACKAGES $GUI_PACKAGES dpkg-dev file" ;;
  *) echo "usage: $0 [--headless|--package]" >&2; exit 64 ;;
esac
missing=""
for p in $PACKAGES; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing="$missing $p"
done
if [ -n "$missing" ]; then
  SUDO=""
  [ "$(id -u)" -eq 0 ] || SUDO="sudo"
  echo "installing:$missing"
  $SUDO apt-get update
  # shellcheck disable=SC2086  # $missing is a list of package names, one word each
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y --no-install-recommends $missing
fi
