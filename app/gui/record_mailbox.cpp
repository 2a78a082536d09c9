#include "app/gui/record_mailbox.hpp"

#include <algorithm>
#include <iterator>

namespace wmr::gui {

RecordMailbox::RecordMailbox(std::size_t lanes, std::size_t capacity)
    : queued_(lanes), capacity_(std::max<std::size_t>(1, capacity)) {}

void RecordMailbox::push(int lane, const StepRecord& r) {
  std::unique_lock lock(mutex_);
  space_.wait(lock, [this] { return closed_ || count_ < capacity_; });
  if (closed_) return;
  queued_.at(std::size_t(lane)).push_back(r);
  peak_ = std::max(peak_, ++count_);
}

std::size_t RecordMailbox::drainInto(std::vector<std::vector<StepRecord>>& out) {
  std::vector<std::vector<StepRecord>> taken;
  {
    std::lock_guard lock(mutex_);
    if (count_ == 0) return 0;
    taken.resize(queued_.size());
    taken.swap(queued_);
    count_ = 0;
  }
  space_.notify_all();
  std::size_t n = 0;
  out.resize(std::max(out.size(), taken.size()));
  for (std::size_t lane = 0; lane < taken.size(); ++lane) {
    n += taken[lane].size();
    std::move(taken[lane].begin(), taken[lane].end(), std::back_inserter(out[lane]));
  }
  return n;
}

void RecordMailbox::close() {
  {
    std::lock_guard lock(mutex_);
    closed_ = true;
    for (auto& q : queued_) q.clear();
    count_ = 0;
  }
  space_.notify_all();
}

std::size_t RecordMailbox::peak() const {
  std::lock_guard lock(mutex_);
  return peak_;
}

}  // namespace wmr::gui
