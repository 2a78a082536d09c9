#!/bin/sh
# One command for a fresh Debian 12 or 13 machine: install what is missing, build, run every
# test headless with CTest.
#   scripts/test.sh [ctest args...]              the release build
#   scripts/test.sh --sanitize [ctest args...]   the same suites under ASan and UBSan, leak
#                                                detection on (scripts/sanitizer.supp)
set -eu
cd "$(dirname "$0")/.."
./scripts/install-deps.sh
if [ "${1:-}" = "--sanitize" ]; then
  shift
  ./scripts/build.sh --sanitize
  here=$(pwd)
  ASAN_OPTIONS="detect_leaks=1:abort_on_error=1:strict_string_checks=1:detect_stack_use_after_return=1" \
  LSAN_OPTIONS="suppressions=$here/scripts/sanitizer.supp:print_suppressions=0" \
  UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1" \
  QT_QPA_PLATFORM=offscreen ctest --test-dir build-sanitize --output-on-failure "$@"
else
  ./scripts/build.sh
  QT_QPA_PLATFORM=offscreen ctest --test-dir build --output-on-failure "$@"
fi
