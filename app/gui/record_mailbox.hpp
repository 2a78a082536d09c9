#pragma once
// The records of a run on their way from the runner's thread to the GUI thread, bounded.
// Threads: push() on the runner's thread only; drainInto(), close() and peak() on any other
// (the GUI's). When the queue holds `capacity` records the runner waits for the GUI to take
// them: a fast run slows to what the GUI can draw instead of growing without limit, and
// nothing is dropped. A robot's run (5-10 records a second) never comes near the bound.
#include <condition_variable>
#include <cstddef>
#include <mutex>
#include <vector>

#include "core/experiment/step_record.hpp"

namespace wmr::gui {

class RecordMailbox {
 public:
  RecordMailbox(std::size_t lanes, std::size_t capacity);

  // Waits while full, unless closed: then the record is dropped, since nobody will read it.
  void push(int lane, const StepRecord& r);
  // Appends what is queued to out[lane] in order, and wakes a waiting runner. The count.
  std::size_t drainInto(std::vector<std::vector<StepRecord>>& out);
  // The run is being forgotten: a waiting runner goes on, and what it pushes is dropped.
  void close();
  // The most records queued at once so far: never above capacity().
  std::size_t peak() const;
  std::size_t capacity() const { return capacity_; }

 private:
  mutable std::mutex mutex_;
  std::condition_variable space_;
  std::vector<std::vector<StepRecord>> queued_;  // per lane
  std::size_t count_ = 0;
  std::size_t peak_ = 0;
  const std::size_t capacity_;
  bool closed_ = false;
};

}  // namespace wmr::gui
