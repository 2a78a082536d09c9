#!/bin/sh
# The suites under the sanitizers, with their options exported to every process CTest starts
# (tests/test_sanitizer_options checks that they arrive and take effect):
#   scripts/test-sanitized.sh --sanitize [ctest args...]  every suite under ASan + UBSan, leak
#                                                         detection on, in build-sanitize/
#   scripts/test-sanitized.sh --tsan [ctest args...]      the suites labelled `threads` under
#                                                         ThreadSanitizer, in build-tsan/
# scripts/test.sh --sanitize and --tsan call it after installing what is missing.
#
# A failed suite is never retried when the log holds a sanitizer's finding. One documented
# cause alone earns a second run: LeakSanitizer's own tracer crashing at a loaded program's
# exit ("Tracer caught signal", docs/reliability.md). The retried suites are named in the
# output, and their first output stays in the log above.
set -eu
cd "$(dirname "$0")/.."
here=$(pwd)
mode=${1:-}
[ $# -gt 0 ] && shift
case "$mode" in
  --sanitize)
    dir=build-sanitize
    # The suites and the programs they start, not the benchmarks (tests-all).
    ./scripts/build.sh --sanitize --target tests-all
    ASAN_OPTIONS="detect_leaks=1:abort_on_error=1:strict_string_checks=1:detect_stack_use_after_return=1"
    LSAN_OPTIONS="suppressions=$here/scripts/sanitizer.supp:print_suppressions=0"
    UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
    export ASAN_OPTIONS LSAN_OPTIONS UBSAN_OPTIONS
    ;;
  --tsan)
    dir=build-tsan
    ./scripts/build.sh --tsan --target tests-threads
    # die_after_fork=0: the suites start the CLI and the emulator with QProcess (fork, then
    # exec at once). ignore_noninstrumented_modules=1: Debian's Qt is not instrumented, so
    # TSan cannot see its futex-based QMutex and QWaitCondition, and reported the QtTest
    # watchdog's own wait condition and the thread pool's tasks in every suite (false
    # positives, docs/reliability.md); the project's code is instrumented and still checked.
    TSAN_OPTIONS="exitcode=66:second_deadlock_stack=1:history_size=4:die_after_fork=0:ignore_noninstrumented_modules=1:suppressions=$here/scripts/tsan.supp"
    export TSAN_OPTIONS
    set -- -L threads "$@"
    ;;
  *)
    echo "usage: $0 --sanitize|--tsan [ctest args...]" >&2
    exit 64
    ;;
esac
log="$dir/Testing/sanitized-ctest.log"
mkdir -p "$dir/Testing"
status=0
QT_QPA_PLATFORM=offscreen ctest --test-dir "$dir" --output-on-failure --output-log "$log" "$@" ||
  status=$?
[ "$status" -eq 0 ] && exit 0

findings='ERROR: AddressSanitizer|ERROR: LeakSanitizer: detected|runtime error:|WARNING: ThreadSanitizer'
# The console's log and CTest's own, which holds every suite's whole output.
if grep -Eq "$findings" "$log" "$dir/Testing/Temporary/LastTest.log"; then
  echo "$0: a sanitizer reported a finding (above): not retried" >&2
  exit "$status"
fi
if ! grep -q 'Tracer caught signal' "$log" "$dir/Testing/Temporary/LastTest.log"; then
  echo "$0: suites failed without a documented cause to retry for: not retried" >&2
  exit "$status"
fi
failed="$dir/Testing/Temporary/LastTestsFailed.log"
names=$(cut -d: -f2 "$failed" | tr '\n' ' ')
echo "ci: RETRIED once (LeakSanitizer's tracer crashed, docs/reliability.md): $names"
QT_QPA_PLATFORM=offscreen ctest --test-dir "$dir" --output-on-failure --rerun-failed
