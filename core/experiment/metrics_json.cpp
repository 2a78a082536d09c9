#include "core/experiment/metrics_json.hpp"

#include <nlohmann/json.hpp>

#include "core/experiment/run_verdict.hpp"

namespace wmr {

json::Ordered toJson(const Summary& s) {
  return {{"count", s.count}, {"mean", s.mean}, {"median", s.median},
                      {"p95", s.p95},     {"p99", s.p99},   {"max", s.max}};
}

json::Ordered metricsToJson(const Scenario& s, const RunOutcome& out, const RunMetrics& m) {
  json::Ordered o{{"scenario", s.name},
                 {"design", std::string(toString(s.design))},
                 {"end", key(verdictOf(out))},
                 {"outcome", describeOutcome(out)},
                 {"message", out.message},
                 {"failed_solves", out.failedSolves},
                 {"steps", m.steps},
                 {"xe_mm", m.finalError(0) * 1000.0},
                 {"ye_mm", m.finalError(1) * 1000.0},
                 {"thetae_rad", m.finalError(2)},
                 {"final_v", m.finalVelocity(0)},
                 {"final_omega", m.finalVelocity(1)},
                 {"last_command_v", out.lastCommand(0)},
                 {"last_command_omega", out.lastCommand(1)},
                 {"C_ms", toJson(m.solveMs)},
                 {"iterations", toJson(m.iterations)},
                 {"gamma", m.gamma},
                 {"deadline_misses", m.deadlineMisses},
                 {"failures", m.failures},
                 {"controls_inside_bounds", m.controlsInsideBounds},
                 {"plans_outside_bounds", m.plansOutsideBounds}};
  if (m.tracking) {
    o["settling_time_s"] = m.settlingTime;
    o["position_band_m"] = m.positionBand;
    o["orientation_band_rad"] = m.orientationBand;
  }
  return o;
}

}  // namespace wmr
