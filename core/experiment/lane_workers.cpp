#include "core/experiment/lane_workers.hpp"

#include <algorithm>
#include <stdexcept>

namespace wmr {

LaneWorkers::LaneWorkers(int extra) {
  threads_.reserve(std::size_t(std::max(0, extra)));
  for (int i = 1; i <= extra; ++i)
    threads_.emplace_back([this, i](std::stop_token st) { work(st, i); });
}

void LaneWorkers::forEach(int count, const std::function<void(int)>& job) {
  if (count > int(threads_.size()) + 1)
    throw std::logic_error("LaneWorkers: more jobs than threads");
  {
    std::lock_guard lock(m_);
    job_ = &job;
    count_ = count;
    pending_ = std::max(0, count - 1);
    error_ = nullptr;
    ++round_;
  }
  start_.notify_all();
  std::exception_ptr mine;
  if (count > 0) {
    try {
      job(0);
    } catch (...) {
      mine = std::current_exception();
    }
  }
  std::unique_lock lock(m_);
  // Every job must have ended before `job` (the caller's) goes out of scope.
  done_.wait(lock, [this] { return pending_ == 0; });
  job_ = nullptr;
  if (mine) std::rethrow_exception(mine);
  if (error_) std::rethrow_exception(error_);
}

void LaneWorkers::work(std::stop_token stop, int index) {
  std::uint64_t seen = 0;
  std::unique_lock lock(m_);
  for (;;) {
    if (!start_.wait(lock, stop, [&] { return round_ != seen; })) return;  // stop requested
    seen = round_;
    if (index >= count_) continue;
    const std::function<void(int)>& job = *job_;
    lock.unlock();
    std::exception_ptr error;
    try {
      job(index);
    } catch (...) {
      error = std::current_exception();
    }
    lock.lock();
    if (error && !error_) error_ = error;
    if (--pending_ == 0) done_.notify_all();
  }
}

}  // namespace wmr
