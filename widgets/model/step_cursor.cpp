#include "widgets/model/step_cursor.hpp"

#include <algorithm>

namespace wmr::widgets {

void StepCursor::setSteps(int n) {
  n = std::max(0, n);
  if (n == steps_) return;
  const int before = step();
  steps_ = n;
  if (!live_) step_ = std::min(step_, steps_ - 1);
  if (step() != before) emit stepChanged(step());
}

void StepCursor::seek(int k) {
  const int before = step();
  const bool wasLive = live_;
  step_ = steps_ == 0 ? -1 : std::clamp(k, 0, steps_ - 1);
  live_ = false;
  if (wasLive) emit liveChanged(false);
  if (step() != before || wasLive) emit stepChanged(step());
}

void StepCursor::follow() {
  if (live_) return;
  const int before = step();
  live_ = true;
  emit liveChanged(true);
  if (step() != before) emit stepChanged(step());
}

}  // namespace wmr::widgets
