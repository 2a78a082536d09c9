#!/bin/sh
# One command for a fresh Debian 12 or 13 machine: install what is missing, build, run every
# test headless with CTest.
set -eu
cd "$(dirname "$0")/.."
./scripts/install-deps.sh
./scripts/build.sh
QT_QPA_PLATFORM=offscreen ctest --test-dir build --output-on-failure "$@"
