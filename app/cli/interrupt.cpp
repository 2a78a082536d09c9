#include "app/cli/interrupt.hpp"

#include <csignal>
#include <cstdio>
#include <ctime>
#include <pthread.h>
#include <unistd.h>

namespace wmr::cli {

namespace {

sigset_t watched() {
  sigset_t s;
  sigemptyset(&s);
  sigaddset(&s, SIGINT);
  sigaddset(&s, SIGTERM);
  return s;
}

}  // namespace

const char* InterruptWatch::describe(int signal) {
  return signal == SIGINT ? "SIGINT (Ctrl-C)" : signal == SIGTERM ? "SIGTERM" : "a signal";
}

InterruptWatch::InterruptWatch() {
  const sigset_t s = watched();
  pthread_sigmask(SIG_BLOCK, &s, nullptr);
  thread_ = std::thread([this] { watch(); });
}

InterruptWatch::~InterruptWatch() {
  done_ = true;
  thread_.join();
  // A signal that came while the work was ending is still pending: it ends the program as
  // the signal would have, once unblocked, unless one was taken already (that one's exit code
  // is the caller's to return).
  if (signal_.load() == 0) {
    const sigset_t s = watched();
    pthread_sigmask(SIG_UNBLOCK, &s, nullptr);
  }
}

void InterruptWatch::onFirst(std::function<void(int)> f) {
  std::lock_guard lock(mutex_);
  first_ = std::move(f);
}

void InterruptWatch::onSecond(std::function<void()> f) {
  std::lock_guard lock(mutex_);
  second_ = std::move(f);
}

void InterruptWatch::watch() {
  const sigset_t s = watched();
  const timespec poll{0, 100 * 1000 * 1000};  // done_ is seen within 0.1 s
  int taken = 0;
  while (!done_) {
    siginfo_t info;
    const int sig = sigtimedwait(&s, &info, &poll);
    if (sig <= 0) continue;
    if (++taken == 1) {
      signal_ = sig;
      std::fprintf(stderr, "\n%s: stopping (again to exit at once)\n", describe(sig));
      std::lock_guard lock(mutex_);
      if (first_) first_(sig);
      continue;
    }
    std::fprintf(stderr, "\n%s again: exiting now\n", describe(sig));
    {
      std::lock_guard lock(mutex_);
      if (second_) second_();
    }
    std::fflush(stderr);
    _exit(exitCode(signal_.load()));
  }
}

}  // namespace wmr::cli
