#pragma once
// The robot's packet clock as the client sees it: SIP arrival times on the steady clock,
// and from the last few dozen of them the robot's own SIP period and the jitter of the
// arrivals. A robot's period is not the nominal 100 ms (AMRISim's is about 100.72 ms), so
// a controller on a 200 ms wall-clock grid sees one packet instead of two now and then;
// the estimate is what a packet grid and the pose's age are measured against
// (docs/robot.md, "Timing of the link").
#include <array>
#include <chrono>
#include <cstddef>

namespace wmr::pioneer {

class SipTiming {
 public:
  using Clock = std::chrono::steady_clock;
  // One SIP arrived at `t` (the times increase).
  void arrived(Clock::time_point t);
  void clear() { *this = SipTiming{}; }
  // Mean period over the window, s: 0 before two arrivals. Lost packets count as the
  // periods they span, so they do not lengthen the estimate.
  double period() const { return period_; }
  // Root mean square of each interval's deviation from that period, s.
  double jitter() const { return jitter_; }
  std::size_t samples() const { return count_; }

 private:
  static constexpr std::size_t kWindow = 64;
  std::array<Clock::time_point, kWindow> times_{};
  std::size_t count_ = 0;  // arrivals taken in, all of them (the window holds the last kWindow)
  double period_ = 0.0, jitter_ = 0.0;
};

}  // namespace wmr::pioneer
