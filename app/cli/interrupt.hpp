#pragma once
// Ctrl-C (SIGINT) and SIGTERM while a verb works. The first signal asks the work to stop
// cleanly: a run stops its robot (zero, ENABLE 0, CLOSE) and finishes its log with the
// outcome "interrupted", a sweep writes the cells that finished. A second signal exits at
// once, with 128 + the signal, after `onSecond` (the robot's stop commands) has run.
//
// A handler (sigaction) only writes the signal's number into a pipe, whichever thread the
// kernel picks, and a thread of the watch's own reads it, so that what a signal triggers runs
// in an ordinary context, never in a signal handler. Handlers, not a blocked mask: a mask
// holds only in the threads started after it, and on Debian 13 Open MPI (loaded with MUMPS)
// starts threads before main, to which the kernel delivered SIGTERM with its default action.
// A signal ignored when the watch starts (nohup, a shell's background job) stays ignored.
// One watch at a time. Threading: construct and destroy on one thread; the callbacks run on
// the watch's thread.
#include <atomic>
#include <csignal>
#include <functional>
#include <mutex>
#include <thread>

namespace wmr::cli {

class InterruptWatch {
 public:
  InterruptWatch();
  ~InterruptWatch();  // restores the dispositions: a signal after the work ends kills as usual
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
  int pipe_[2] = {-1, -1};
  struct sigaction before_[2];  // SIGINT's and SIGTERM's dispositions before the watch
  bool installed_[2] = {false, false};
  std::thread thread_;
};

}  // namespace wmr::cli
