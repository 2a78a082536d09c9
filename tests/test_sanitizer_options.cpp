// Built in the sanitizer builds only (WMR_SANITIZER). The options that
// scripts/test-sanitized.sh exports must reach every process that CTest starts: a comment
// inside a backslash-continued assignment once left them unexported, and the stage ran
// for months without them. This suite fails then, in the stage itself.
#include <QtTest>

#include <cstdlib>
#include <filesystem>
#include <string>

#if defined(WMR_SANITIZER_address)
#include <sanitizer/asan_interface.h>
#endif

namespace {

std::string env(const char* name) {
  const char* v = std::getenv(name);
  return v ? v : "";
}

// The value of `key` in a sanitizer's colon-separated option string, or "" when absent.
std::string option(const std::string& options, const std::string& key) {
  std::size_t at = 0;
  while (at <= options.size()) {
    const std::size_t end = std::min(options.find(':', at), options.size());
    const std::string item = options.substr(at, end - at);
    if (item.rfind(key + "=", 0) == 0) return item.substr(key.size() + 1);
    at = end + 1;
  }
  return "";
}

}  // namespace

class TestSanitizerOptions : public QObject {
  Q_OBJECT
 private slots:
#if defined(WMR_SANITIZER_address)
  void addressSanitizerOptionsAreExported() {
#ifndef __SANITIZE_ADDRESS__
    QFAIL("built for the ASan stage without -fsanitize=address");
#endif
    const std::string asan = env("ASAN_OPTIONS");
    QVERIFY2(!asan.empty(), "ASAN_OPTIONS is not in the test's environment");
    QCOMPARE(option(asan, "detect_leaks"), std::string("1"));
    QCOMPARE(option(asan, "strict_string_checks"), std::string("1"));
    QCOMPARE(option(asan, "detect_stack_use_after_return"), std::string("1"));
    QCOMPARE(option(asan, "abort_on_error"), std::string("1"));
    const std::string ubsan = env("UBSAN_OPTIONS");
    QCOMPARE(option(ubsan, "halt_on_error"), std::string("1"));
    QCOMPARE(option(ubsan, "print_stacktrace"), std::string("1"));
  }
  // Not only exported but read by the runtime: with detect_stack_use_after_return on, ASan
  // gives this thread a fake stack, and without it none.
  void addressSanitizerAppliedThem() {
    QVERIFY2(__asan_get_current_fake_stack() != nullptr,
             "detect_stack_use_after_return is not in effect");
  }
  void leakSuppressionsFileExists() {
    const std::string file = option(env("LSAN_OPTIONS"), "suppressions");
    QVERIFY2(!file.empty(), "LSAN_OPTIONS names no suppressions file");
    QVERIFY2(std::filesystem::is_regular_file(file), file.c_str());
  }
#elif defined(WMR_SANITIZER_thread)
  void threadSanitizerOptionsAreExported() {
#ifndef __SANITIZE_THREAD__
    QFAIL("built for the TSan stage without -fsanitize=thread");
#endif
    const std::string tsan = env("TSAN_OPTIONS");
    QVERIFY2(!tsan.empty(), "TSAN_OPTIONS is not in the test's environment");
    // Every report of a run is printed (no halt), and any report fails the process.
    QCOMPARE(option(tsan, "exitcode"), std::string("66"));
    QCOMPARE(option(tsan, "die_after_fork"), std::string("0"));
    const std::string file = option(tsan, "suppressions");
    QVERIFY2(std::filesystem::is_regular_file(file), file.c_str());
  }
#else
#error "WMR_SANITIZER is address or thread"
#endif
};

QTEST_GUILESS_MAIN(TestSanitizerOptions)
#include "test_sanitizer_options.moc"
