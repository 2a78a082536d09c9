#!/bin/sh
# One command for a fresh Debian 12 or 13 machine: install what is missing, build, and start
# WMR-NMPC Lab on the embedded simulator.
set -eu
cd "$(dirname "$0")/.."
./scripts/install-deps.sh
./scripts/build.sh
exec build/app/wmr-nmpc "$@"
