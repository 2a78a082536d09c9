#pragma once
// The threads on which the lanes of one run solve side by side (compare mode: one lane per
// design). A fixed set, made once per run and owned by the runner: a thread per lane and
// step would cost more than a short solve. Lane 0 works on the caller's thread, so one lane
// needs no thread at all. Threads: forEach() on the runner's thread only; the workers run
// the jobs it hands them and nothing else.
#include <condition_variable>
#include <cstdint>
#include <exception>
#include <functional>
#include <mutex>
#include <stop_token>
#include <thread>
#include <vector>

namespace wmr {

class LaneWorkers {
 public:
  // `extra`: the threads beside the caller's; forEach() takes up to extra + 1 jobs.
  explicit LaneWorkers(int extra);
  LaneWorkers(const LaneWorkers&) = delete;
  LaneWorkers& operator=(const LaneWorkers&) = delete;

  // Calls job(i) for every i in [0, count), at the same time, and returns when all have
  // returned; rethrows an exception a job threw (lane 0's first), once all of them ended.
  void forEach(int count, const std::function<void(int)>& job);

 private:
  void work(std::stop_token stop, int index);

  std::mutex m_;
  std::condition_variable_any start_;
  std::condition_variable done_;
  const std::function<void(int)>* job_ = nullptr;
  std::uint64_t round_ = 0;
  int count_ = 0;
  int pending_ = 0;
  std::exception_ptr error_;
  std::vector<std::jthread> threads_;  // last: joined before the rest goes away
};

}  // namespace wmr
