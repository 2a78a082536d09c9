#!/bin/sh
# One command for a fresh Debian 12 or 13 machine: install what is missing, build, run every
# test headless with CTest.
#   scripts/test.sh [ctest args...]              the release build: the unit suites as soon
#                                                as they are built, then the rest
#   scripts/test.sh --sanitize [ctest args...]   the same suites under ASan and UBSan, leak
#                                                detection on (scripts/sanitizer.supp)
#   scripts/test.sh --tsan [ctest args...]       the suites that cross threads, under
#                                                ThreadSanitizer (scripts/test-sanitized.sh)
#   scripts/test.sh --headless [ctest args...]   WMR_BUILD_GUI=OFF with the headless packages
#                                                only; then checks that the CLI and the
#                                                emulator link no Qt library
set -eu
cd "$(dirname "$0")/.."
# As many suites at once as there are cores: many of them wait on sockets, timers and child
# processes, and one at a time left a core idle for half of the run (docs/reliability.md).
# A -j among the arguments, or CTEST_PARALLEL_LEVEL, still decides.
CTEST_PARALLEL_LEVEL=${CTEST_PARALLEL_LEVEL:-$(nproc)}
export CTEST_PARALLEL_LEVEL
if [ "${1:-}" = "--headless" ]; then
  shift
  ./scripts/install-deps.sh --headless
  ./scripts/build.sh --headless
  QT_QPA_PLATFORM=offscreen ctest --test-dir build-headless --output-on-failure "$@"
  for exe in build-headless/app/wmr-nmpc-cli build-headless/app/pioneer-emu; do
    if ldd "$exe" | grep -i 'libQt'; then
      echo "$0: $exe links Qt" >&2
      exit 1
    fi
  done
  echo "headless: wmr-nmpc-cli and pioneer-emu link no Qt library"
  exit 0
fi
./scripts/install-deps.sh
case "${1:-}" in
  --sanitize | --tsan)
    mode=$1
    shift
    exec ./scripts/test-sanitized.sh "$mode" "$@"
    ;;
esac
# The unit suites first, seconds after they compile: a broken function fails here before
# the rest of the tree is built. Then everything else.
./scripts/build.sh --target tests-unit
QT_QPA_PLATFORM=offscreen ctest --test-dir build -L unit --output-on-failure "$@"
./scripts/build.sh
QT_QPA_PLATFORM=offscreen ctest --test-dir build -LE unit --output-on-failure "$@"
