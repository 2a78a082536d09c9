#pragma once
// The metrics of every lane added up as the run goes (MetricsAccumulator: 12-28 bytes a
// step), so that a run whose records are not kept (RunOptions::keepRecords) still gets them.
#include <vector>

#include "core/experiment/metrics.hpp"
#include "core/experiment/run_observer.hpp"

namespace wmr {

class SampleRecorder final : public RunObserver {
 public:
  explicit SampleRecorder(const std::vector<Scenario>& lanes) {
    for (const Scenario& s : lanes) lanes_.emplace_back(s);
  }
  void onStep(int lane, const StepRecord& r) override { lanes_.at(std::size_t(lane)).add(r); }
  RunMetrics metrics(int lane, const RunOutcome& outcome) const {
    return lanes_.at(std::size_t(lane)).finish(outcome);
  }

 private:
  std::vector<MetricsAccumulator> lanes_;
};

}  // namespace wmr
