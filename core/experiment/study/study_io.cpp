#include "core/experiment/study/study_io.hpp"

#include <charconv>
#include <fstream>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "core/experiment/metrics_json.hpp"

namespace wmr::study {

namespace {

void num(std::ostream& os, double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  os.write(buf, r.ptr - buf);
}

}  // namespace

std::vector<std::string> csvHeader(const StudyConfig& c, bool timing) {
  std::vector<std::string> h;
  for (const StudyAxis& a : c.axes) h.emplace_back(info(a.param).name);
  for (const char* col : {"design", "end", "error", "steps"}) h.emplace_back(col);
  for (const MetricInfo& m : metrics())
    if (timing || !m.timing) h.emplace_back(m.name);
  for (const char* col : {"c17a_holds", "c17b_holds"}) h.emplace_back(col);
  return h;
}

void writeCsv(std::ostream& os, const StudyConfig& c, const std::vector<CellResult>& cells, bool timing) {
  const std::vector<std::string> h = csvHeader(c, timing);
  std::size_t shown = 0;
  for (const MetricInfo& mi : metrics()) shown += timing || !mi.timing ? 1 : 0;
  for (std::size_t i = 0; i < h.size(); ++i) os << (i ? "," : "") << h[i];
  os << "\n";
  const std::vector<TerminalDesign> designs = c.designs();
  for (const CellResult& r : cells) {
    if (!r.done) continue;
    const std::vector<double> values = c.valuesAt(r.index);
    for (std::size_t lane = 0; lane < designs.size(); ++lane) {
      for (std::size_t k = 0; k < values.size(); ++k) {
        if (k) os << ",";
        num(os, values[k]);
      }
      os << "," << toString(designs[lane]) << ",";
      if (!r.error.empty()) {
        // The error's words without the separators of the table.
        std::string e = r.error;
        for (char& ch : e)
          if (ch == ',' || ch == '\n' || ch == '"') ch = ';';
        os << "error," << e << ",0";
        for (std::size_t k = 0; k < shown + 2; ++k) os << ",";
        os << "\n";
        continue;
      }
      const CellMetrics& m = r.lanes.at(lane);
      os << key(m.verdict) << ",," << m.run.steps;
      for (const MetricInfo& mi : metrics()) {
        if (!timing && mi.timing) continue;
        os << ",";
        num(os, mi.value(m));
      }
      os << "," << (m.conditions.c17a.satisfied ? 1 : 0) << "," << (m.conditions.c17b.satisfied ? 1 : 0)
         << "\n";
    }
  }
}

void writeCsv(const std::string& path, const StudyConfig& c, const std::vector<CellResult>& cells, bool timing) {
  std::ofstream f(path);
  if (!f) throw std::runtime_error("cannot write " + path);
  writeCsv(f, c, cells, timing);
  f.flush();
  if (!f) throw std::runtime_error("error while writing " + path);
}

json::Ordered toJson(const StudyConfig& c, const std::vector<CellResult>& cells) {
  json::Ordered axes = json::Ordered::array();
  for (const StudyAxis& a : c.axes)
    axes.push_back({{"param", std::string(info(a.param).name)},
                    {"label", info(a.param).axisLabel()},
                    {"spec", a.text()},
                    {"values", a.values}});
  const std::vector<TerminalDesign> designs = c.designs();
  json::Ordered out = json::Ordered::array();
  int done = 0;
  for (const CellResult& r : cells) {
    if (!r.done) continue;
    ++done;
    json::Ordered cell = {{"column", r.column}, {"row", r.row}};
    const std::vector<double> values = c.valuesAt(r.index);
    for (std::size_t k = 0; k < values.size(); ++k) cell[std::string(info(c.axes[k].param).name)] = values[k];
    if (!r.error.empty()) {
      cell["error"] = r.error;
    } else {
      json::Ordered byDesign = json::Ordered::object();
      const CellSettings s = c.cell(r.index);
      for (std::size_t lane = 0; lane < designs.size(); ++lane) {
        const CellMetrics& m = r.lanes.at(lane);
        Scenario sc = s.scenario;
        sc.design = designs[lane];
        RunOutcome o;
        o.end = m.end;
        o.steps = m.run.steps;
        o.failedSolves = m.run.failures;
        json::Ordered obj = metricsToJson(sc, o, m.run);
        obj["at_rest"] = m.atRest;
        obj["c17a_margin"] = m.conditions.c17a.margin;
        obj["c17a_holds"] = m.conditions.c17a.satisfied;
        obj["c17b_margin"] = m.conditions.c17b.margin;
        obj["c17b_holds"] = m.conditions.c17b.satisfied;
        byDesign[std::string(toString(designs[lane]))] = std::move(obj);
      }
      cell["designs"] = std::move(byDesign);
    }
    out.push_back(std::move(cell));
  }
  return {{"scenario", c.base.scenario.name},
          {"simulator", c.base.simulator.describe()},
          {"solver", std::string(toString(c.base.solver.solver))},
          {"axes", std::move(axes)},
          {"cells_total", c.cells()},
          {"cells_done", done},
          {"cells", std::move(out)}};
}

}  // namespace wmr::study
