#pragma once
// Ctrl-C (SIGINT) and SIGTERM while a verb works. The first signal asks the work to stop
// cleanly: a run stops its robot (zero, ENABLE 0, CLOSE) and finishes its log with the
// outcome "interrupted", a sweep writes the cells that finished. A second signal exits at
// once, with 128 + the signal, after `onSecond` (the robot's stop commands) has run.
//
// The signals are taken by a thread of the watch's own (sigtimedwait), so that what they
// trigger runs in an ordinary context, never in a signal handler. Construct the watch before
// any other thread starts (the robot link's, the runner's workers): threads inherit the
// blocked signals, so that none of them is ended by one.
#include <atomic>
#include <functional>
#include <mutex>
#include <thread>

namespace wmr::cli {

class InterruptWatch {
 public:
  InterruptWatch();
  ~InterruptWatch();  // restores the signal mask: a signal after the work ends kills as usual
  InterruptWatch(const InterruptWatch&) = delete;
  InterruptWatch& operator=(const InterruptWatch&) = delete;

  // Called on the watch's thread with the signal; set them before the work starts.
  void onFirst(std::function<void(int)> f);
  void onSecond(std::function<void()> f);
  // Drops both callbacks when it goes out of scope: declared after what they use, it keeps
  // a late signal from reaching objects already destroyed.
  struct Forget {
    explicit Forget(InterruptWatch& w) : watch(w) {}
    ~Forget() {
      watch.onFirst({});
      watch.onSecond({});
    }
    InterruptWatch& watch;
  };
  // 0 until a signal came, then SIGINT or SIGTERM.
  int signal() const { return signal_.load(); }
  // 130 for SIGINT, 143 for SIGTERM, as a shell reports a program that the signal ended.
  static int exitCode(int signal) { return 128 + signal; }
  static const char* describe(int signal);  // "SIGINT (Ctrl-C)", "SIGTERM"

 private:
  void watch();

  std::mutex mutex_;
  std::function<void(int)> first_;
  std::function<void()> second_;
  std::atomic<int> signal_{0};
  std::atomic<bool> done_{false};
  std::thread thread_;
};

}  // namespace wmr::cli
