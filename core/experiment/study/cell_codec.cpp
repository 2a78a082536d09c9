#include "core/experiment/study/cell_codec.hpp"

#include <cstdio>
#include <cstdlib>

namespace wmr::study {

void putNumber(std::string& out, double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, " %a", v);
  out += buf;
}

double takeNumber(const char*& at) {
  char* end = nullptr;
  const double v = std::strtod(at, &end);
  if (end == at) throw StudyError("a journal line cut short");
  at = end;
  return v;
}

long takeInteger(const char*& at) {
  char* end = nullptr;
  const long v = std::strtol(at, &end, 10);
  if (end == at) throw StudyError("a journal line cut short");
  at = end;
  return v;
}

namespace {

void putSummary(std::string& out, const Summary& s) {
  out += " " + std::to_string(s.count);
  for (double v : {s.mean, s.median, s.p95, s.p99, s.max}) putNumber(out, v);
}

Summary takeSummary(const char*& at) {
  Summary s;
  s.count = int(takeInteger(at));
  for (double* v : {&s.mean, &s.median, &s.p95, &s.p99, &s.max}) *v = takeNumber(at);
  return s;
}

}  // namespace

std::string encodeCell(const CellResult& r) {
  if (!r.error.empty()) {
    std::string e = r.error;
    for (char& ch : e)
      if (ch == '\n' || ch == '\r') ch = ' ';
    return "E " + e;
  }
  std::string out = "M " + std::to_string(r.lanes.size());
  for (const CellMetrics& m : r.lanes) {
    const RunMetrics& run = m.run;
    out += " " + std::to_string(int(m.end)) + " " + std::to_string(int(m.verdict)) + " " +
           std::to_string(int(m.atRest));
    for (int k = 0; k < 3; ++k) putNumber(out, run.finalError(k));
    putNumber(out, run.finalPositionError);
    for (int k = 0; k < 2; ++k) putNumber(out, run.finalVelocity(k));
    putSummary(out, run.solveMs);
    putSummary(out, run.iterations);
    putNumber(out, run.gamma);
    out += " " + std::to_string(run.steps) + " " + std::to_string(run.deadlineMisses) + " " +
           std::to_string(run.failures) + " " + std::to_string(int(run.controlsInsideBounds)) + " " +
           std::to_string(int(run.tracking));
    for (double v : {run.settlingTime, run.positionBand, run.orientationBand}) putNumber(out, v);
  }
  return out;
}

void decodeCell(const StudyConfig& c, const std::string& line, CellResult& r) {
  r.done = true;
  r.lanes.clear();
  r.error.clear();
  if (line.rfind("E ", 0) == 0) {
    r.error = line.substr(2);
    return;
  }
  if (line.rfind("M ", 0) != 0) throw StudyError("not a study cell's line: " + line.substr(0, 40));
  const char* at = line.c_str() + 2;
  const std::vector<TerminalDesign> designs = c.designs();
  const long lanes = takeInteger(at);
  if (lanes != long(designs.size())) throw StudyError("a cell's line with another number of designs");
  const CellSettings s = c.cell(r.index);
  for (long lane = 0; lane < lanes; ++lane) {
    CellMetrics m;
    m.design = designs[std::size_t(lane)];
    m.end = RunEnd(takeInteger(at));
    m.verdict = RunVerdict(takeInteger(at));
    m.atRest = takeInteger(at) != 0;
    RunMetrics& run = m.run;
    for (int k = 0; k < 3; ++k) run.finalError(k) = takeNumber(at);
    run.finalPositionError = takeNumber(at);
    for (int k = 0; k < 2; ++k) run.finalVelocity(k) = takeNumber(at);
    run.solveMs = takeSummary(at);
    run.iterations = takeSummary(at);
    run.gamma = takeNumber(at);
    run.steps = int(takeInteger(at));
    run.deadlineMisses = int(takeInteger(at));
    run.failures = int(takeInteger(at));
    run.controlsInsideBounds = takeInteger(at) != 0;
    run.tracking = takeInteger(at) != 0;
    for (double* v : {&run.settlingTime, &run.positionBand, &run.orientationBand}) *v = takeNumber(at);
    // (17) in closed form from the cell's weights and gains, as cellMetrics() computes it.
    m.conditions = checkStability(s.scenario.weights, s.scenario.gains);
    r.lanes.push_back(std::move(m));
  }
}

}  // namespace wmr::study
