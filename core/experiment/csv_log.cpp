#include "core/experiment/csv_log.hpp"

#include <charconv>
#include <fstream>
#include <stdexcept>

namespace wmr {

const std::vector<std::string>& csvColumns() {
  static const std::vector<std::string> cols = {
      "t",        "x",         "y",          "theta",      "x_r",        "y_r",
      "theta_r",  "v_r",       "omega_r",    "x_e",        "y_e",        "theta_e",
      "v",        "omega",     "cost",       "iterations", "solve_ms",   "status",
      "fallback", "violation", "x_eT",       "y_eT",       "theta_eT",   "terminal_in_region"};
  return cols;
}

namespace {

void num(std::ostream& os, double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  os.write(buf, r.ptr - buf);
}

}  // namespace

void writeCsvLog(std::ostream& os, const std::vector<StepRecord>& records) {
  const auto& cols = csvColumns();
  for (std::size_t i = 0; i < cols.size(); ++i) os << (i ? "," : "") << cols[i];
  os << "\n";
  for (const StepRecord& r : records) {
    const StepResult& s = r.solve;
    const ErrorState xeT = s.predictedErrors.empty() ? ErrorState::Zero() : s.predictedErrors.back();
    for (double v : {r.t, r.x(0), r.x(1), r.x(2), r.ref.x, r.ref.y, r.ref.theta, r.ref.v,
                     r.ref.omega, r.xe(0), r.xe(1), r.xe(2), r.u(0), r.u(1), s.cost}) {
      num(os, v);
      os << ",";
    }
    os << s.iterations << ",";
    num(os, s.solveMs);
    // Status words contain spaces but no commas: no quoting needed.
    os << "," << toString(s.status) << ","
       << (s.fallback == StepResult::Fallback::None
               ? "none"
               : s.fallback == StepResult::Fallback::PreviousPlan ? "previous-plan" : "stop")
       << ",";
    num(os, s.constraintViolation);
    for (int i = 0; i < 3; ++i) {
      os << ",";
      num(os, xeT(i));
    }
    os << "," << (s.terminalRegion.insideClosed() ? 1 : 0) << "\n";
  }
}

void writeCsvLog(const std::string& path, const std::vector<StepRecord>& records) {
  std::ofstream out(path);
  if (!out) throw std::runtime_error("cannot write " + path);
  writeCsvLog(out, records);
  out.flush();  // the last buffer too: a full disk must not pass unseen
  if (!out) throw std::runtime_error("error while writing " + path);
}

}  // namespace wmr
