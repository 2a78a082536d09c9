#include "app/cli/progress_line.hpp"

#include <algorithm>
#include <cstdio>

namespace wmr::cli {

void ProgressLine::start(int total, int resumed) {
  if (quiet_) return;
  stop();
  std::lock_guard lock(mutex_);
  start_ = std::chrono::steady_clock::now();
  shown_ = study::StudyProgress{};
  shown_.total = total;
  shown_.done = shown_.resumed = resumed;
  print();
  ticker_ = std::jthread([this](std::stop_token stop) {
    std::unique_lock lock(mutex_);
    while (!stop.stop_requested()) {
      wake_.wait_for(lock, stop, std::chrono::seconds(1), [] { return false; });
      if (!stop.stop_requested() && std::chrono::steady_clock::now() - last_ >= std::chrono::seconds(5)) print();
    }
  });
}

void ProgressLine::stop() {
  if (ticker_.joinable()) {
    ticker_.request_stop();
    ticker_.join();
  }
}

void ProgressLine::operator()(const study::StudyProgress& p) {
  if (quiet_) return;
  std::lock_guard lock(mutex_);
  shown_ = p;
  // The first point always: it gives the estimate its basis.
  if (p.done > p.resumed + 1 && p.done < p.total &&
      std::chrono::steady_clock::now() - last_ < std::chrono::milliseconds(500))
    return;
  print();
}

void ProgressLine::print() {
  last_ = std::chrono::steady_clock::now();
  const study::StudyProgress& p = shown_;
  const double now = std::max(p.elapsedS, std::chrono::duration<double>(last_ - start_).count());
  char estimate[64] = ", estimating...";
  if (p.done == p.total) estimate[0] = '\0';
  else if (const auto left = p.remainingAt(now))
    std::snprintf(estimate, sizeof estimate, ", about %.1f s left", *left);
  char rate[96] = "";
  if (p.estimated())
    std::snprintf(rate, sizeof rate, ", %.3g %s/s, %d failed", p.rate(), unit_.c_str(), p.failures);
  std::fprintf(stderr, "  %d/%d %s (%3.0f %%)  %.1f s elapsed%s%s\n", p.done, p.total, unit_.c_str(),
               p.total > 0 ? 100.0 * p.done / p.total : 0.0, now, estimate, rate);
}

}  // namespace wmr::cli
