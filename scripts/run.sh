#!/bin/sh
# One command for a fresh Debian 12 machine: install what is missing, build, and start
# WMR-NMPC Lab on the embedded simulator.
set -eu
cd "$(dirname "$0")/.."
./scripts/install-deps.sh
./scripts/build.sh
if [ -x build/app/wmr-nmpc ]; then
  exec build/app/wmr-nmpc "$@"
fi
# The desktop app is not built yet: show the catalogue and the stability report instead.
build/app/wmr-nmpc-cli scenarios
exec build/app/wmr-nmpc-cli conditions --scenario forward-90
