#include "core/robot/sip_timing.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace wmr::pioneer {

void SipTiming::arrived(Clock::time_point t) {
  times_[count_ % kWindow] = t;
  ++count_;
  const std::size_t n = std::min(count_, kWindow);
  if (n < 2) return;
  const auto at = [&](std::size_t i) {  // i-th oldest arrival in the window
    return times_[(count_ - n + i) % kWindow];
  };
  std::vector<double> gaps(n - 1);
  for (std::size_t i = 1; i < n; ++i) gaps[i - 1] = std::chrono::duration<double>(at(i) - at(i - 1)).count();
  // The median gap is one period however many packets were lost or came in bursts.
  std::vector<double> sorted = gaps;
  std::nth_element(sorted.begin(), sorted.begin() + sorted.size() / 2, sorted.end());
  const double median = sorted[sorted.size() / 2];
  if (!(median > 0.0)) return;
  // Whole periods spanned by the window: one per gap (a late packet followed by an early one
  // is two periods, however each gap rounds), more only when the span holds more medians
  // than arrivals (lost packets). The mean over many arrivals, which the jitter of single
  // arrivals does not move.
  const double span = std::chrono::duration<double>(at(n - 1) - at(0)).count();
  const double periods = std::max(double(n - 1), std::round(span / median));
  period_ = span / periods;
  // The jitter of the gaps of one period (a lost packet's gap is not jitter).
  double sq = 0.0;
  int ones = 0;
  for (const double g : gaps)
    if (g < 1.5 * period_) {
      sq += (g - period_) * (g - period_);
      ++ones;
    }
  jitter_ = ones > 0 ? std::sqrt(sq / ones) : 0.0;
}

}  // namespace wmr::pioneer
