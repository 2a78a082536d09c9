#pragma once
// The progress of a study on stderr (sweep, robustness): points done of the total, the
// elapsed time, an estimate of the time left, the rate and the failures so far. One line per
// point while points are slow, at most two a second when they are fast, and one every 5 s
// between points (the elapsed time goes on; "estimating..." until a point of this run has
// finished and given the estimate a basis).
#include <chrono>
#include <condition_variable>
#include <mutex>
#include <string>
#include <thread>

#include "core/experiment/study/study.hpp"

namespace wmr::cli {

class ProgressLine {
 public:
  // `unit`: what a point is called ("cells", "loops").
  ProgressLine(bool quiet, std::string unit) : quiet_(quiet), unit_(std::move(unit)) {}
  ~ProgressLine() { stop(); }
  // A study of `total` points starts now, `resumed` of them already done: its first line,
  // then the ticks.
  void start(int total, int resumed = 0);
  void stop();
  void operator()(const study::StudyProgress& p);

 private:
  void print();  // under mutex_

  bool quiet_;
  std::string unit_;
  std::mutex mutex_;
  std::condition_variable_any wake_;
  std::chrono::steady_clock::time_point start_{}, last_{};
  study::StudyProgress shown_;
  std::jthread ticker_;
};

}  // namespace wmr::cli
