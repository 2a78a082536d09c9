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
  // Whole periods spanned by the window: the mean over many arrivals, which the jitter of
  // single arrivals does not move.
  double periods = 0.0;
  for (const double g : gaps) periods += std::max(1.0, std::round(g / median));
  period_ = std::chrono::duration<double>(at(n - 1) - at(0)).count() / periods;
  double sq = 0.0;
  for (const double g : gaps) {
    const double k = std::max(1.0, std::round(g / median));
    sq += (g - k * period_) * (g - k * period_) / k;
  }
  jitter_ = std::sqrt(sq / periods);
}

}  // namespace wmr::pioneer
