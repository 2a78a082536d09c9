#include "app/cli/interrupt.hpp"

#include <cerrno>
#include <csignal>
#include <cstdio>
#include <fcntl.h>
#include <poll.h>
#include <system_error>
#include <unistd.h>

namespace wmr::cli {

namespace {

constexpr int kSignals[2] = {SIGINT, SIGTERM};
std::atomic<int> writeEnd{-1};  // the current watch's pipe, for the handler

// Async-signal-safe: one write(2) of one byte; errno kept for the interrupted code.
void onSignal(int sig) {
  const int saved = errno;
  const int fd = writeEnd.load();
  const unsigned char b = static_cast<unsigned char>(sig);
  if (fd >= 0) (void)!write(fd, &b, 1);
  errno = saved;
}

}  // namespace

const char* InterruptWatch::describe(int signal) {
  return signal == SIGINT ? "SIGINT (Ctrl-C)" : signal == SIGTERM ? "SIGTERM" : "a signal";
}

InterruptWatch::InterruptWatch() {
  if (pipe2(pipe_, O_CLOEXEC | O_NONBLOCK) != 0)
    throw std::system_error(errno, std::generic_category(), "signal watch: pipe");
  writeEnd = pipe_[1];
  for (int i = 0; i < 2; ++i) {
    struct sigaction now {};
    sigaction(kSignals[i], nullptr, &before_[i]);
    if (before_[i].sa_handler == SIG_IGN) continue;  // nohup, a background job: keep it so
    now.sa_handler = onSignal;
    sigemptyset(&now.sa_mask);
    now.sa_flags = SA_RESTART;
    installed_[i] = sigaction(kSignals[i], &now, nullptr) == 0;
  }
  thread_ = std::thread([this] { watch(); });
}

InterruptWatch::~InterruptWatch() {
  done_ = true;
  thread_.join();
  for (int i = 0; i < 2; ++i)
    if (installed_[i]) sigaction(kSignals[i], &before_[i], nullptr);
  writeEnd = -1;
  // A signal that came while the work was ending, after the watch's thread stopped reading,
  // ends the program as the signal would have, unless one was taken already (that one's
  // exit code is the caller's to return).
  unsigned char b = 0;
  const bool late = read(pipe_[0], &b, 1) == 1;
  close(pipe_[0]);
  close(pipe_[1]);
  if (late && signal_.load() == 0) raise(b);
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
  int taken = 0;
  while (!done_) {
    pollfd p{pipe_[0], POLLIN, 0};
    if (poll(&p, 1, 100) <= 0) continue;  // done_ is seen within 0.1 s
    unsigned char b = 0;
    if (read(pipe_[0], &b, 1) != 1) continue;
    const int sig = b;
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
