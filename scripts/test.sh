#!/bin/sh
# One command for a fresh Debian 12 or 13 machine: install what is missing, build, run every
# test headless with CTest.
#   scripts/test.sh [ctest args...]              the release build
#   scripts/test.sh --sanitize [ctest args...]   the same suites under ASan and UBSan, leak
#                                                detection on (scripts/sanitizer.supp)
#   scripts/test.sh --headless [ctest args...]   WMR_BUILD_GUI=OFF with the headless packages
#                                                only; then checks that the CLI and the
#                                                emulator link no Qt library
set -eu
cd "$(dirname "$0")/.."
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
if [ "${1:-}" = "--sanitize" ]; then
  shift
  ./scripts/build.sh --sanitize
  here=$(pwd)
  ASAN_OPTIONS="detect_leaks=1:abort_on_error=1:strict_string_checks=1:detect_stack_use_after_return=1" \
  LSAN_OPTIONS="suppressions=$here/scripts/sanitizer.supp:print_suppressions=0" \
  UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1" \
  # A suite that fails is run once more, and its first output stays in the log: LeakSanitizer's
  # own tracer crashed once at a loaded run's exit ("Tracer caught signal 11", after every
  # test function had passed; docs/reliability.md). ASan and UBSan findings repeat, and fail
  # both runs.
  QT_QPA_PLATFORM=offscreen ctest --test-dir build-sanitize --output-on-failure --repeat until-pass:2 "$@"
else
  ./scripts/build.sh
  QT_QPA_PLATFORM=offscreen ctest --test-dir build --output-on-failure "$@"
fi
