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

std::vector<std::string> csvHeader(const StudyConfig& c) {
  std::vector<std::string> h;
  for (const StudyAxis& a : c.axes) h.emplace_back(info(a.param).name);
  for (const char* col : {"design", "end", "error", "steps"}) h.emplace_back(col);
  for (const MetricInfo& m : metrics()) h.emplace_back(m.name);
  for (const char* col : {"c17a_holds", "c17b_holds"}) h.emplace_back(col);
  return h;
}

void writeCsv(std::ostream& os, const StudyConfig& c, const std::vector<CellResult>& cells) {
  const std::vector<std::string> h = csvHeader(c);
  for (std::size_t i = 0; i < h.size(); ++i) os << (i ? "," : "") << h[i];
  os << "\n";
  const std::vector<TerminalDesign> designs = c.designs();
  for (const CellResult& r : cells) {
    if (!r.done) continue;
    for (std::size_t lane = 0; lane < designs.size(); ++lane) {
      num(os, c.axes[0].values[std::size_t(r.column)]);
      if (c.axes.size() > 1) {
        os << ",";
        num(os, c.axes[1].values[std::size_t(r.row)]);
      }
      os << "," << toString(designs[lane]) << ",";
      if (!r.error.empty()) {
        // The error's words without the separators of the table.
        std::string e = r.error;
        for (char& ch : e)
          if (ch == ',' || ch == '\n' || ch == '"') ch = ';';
        os << "error," << e << ",0";
        for (std::size_t k = 0; k < metrics().size() + 2; ++k) os << ",";
        os << "\n";
        continue;
      }
      const CellMetrics& m = r.lanes.at(lane);
      os << key(m.verdict) << ",," << m.run.steps;
      for (const MetricInfo& mi : metrics()) {
        os << ",";
        num(os, mi.value(m));
      }
      os << "," << (m.conditions.c17a.satisfied ? 1 : 0) << "," << (m.conditions.c17b.satisfied ? 1 : 0)
         << "\n";
    }
  }
}

void writeCsv(const std::string& path, const StudyConfig& c, const std::vector<CellResult>& cells) {
  std::ofstream f(path);
  if (!f) throw std::runtime_error("cannot write " + path);
  writeCsv(f, c, cells);
  f.flush();
  if (!f) throw std::runtime_error("error while writing " + path);
}

json::Ordered toJson(const StudyConfig& c, const std::vector<CellResult>& cells) {
  json::Ordered axes = json::Ordered::array();
  for (const StudyAxis& a : c.axes)
    axes.push_back({{"param", std::string(info(a.param).name)},
                    {"label", std::string(info(a.param).label)},
                    {"spec", a.text()},
                    {"values", a.values}});
  const std::vector<TerminalDesign> designs = c.designs();
  json::Ordered out = json::Ordered::array();
  int done = 0;
  for (const CellResult& r : cells) {
    if (!r.done) continue;
    ++done;
    json::Ordered cell = {{"column", r.column}, {"row", r.row}};
    cell[std::string(info(c.axes[0].param).name)] = c.axes[0].values[std::size_t(r.column)];
    if (c.axes.size() > 1) cell[std::string(info(c.axes[1].param).name)] = c.axes[1].values[std::size_t(r.row)];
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
          {"solver", c.solver.solver},
          {"axes", std::move(axes)},
          {"cells_total", c.cells()},
          {"cells_done", done},
          {"cells", std::move(out)}};
}

}  // namespace wmr::study
