#include "core/experiment/study/study_boundary.hpp"

#include <cmath>
#include <limits>
#include <map>
#include <algorithm>
#include <optional>
#include <utility>

namespace wmr::study {

namespace {

// (17) at a map point; the weights and gains set directly, since a point between or beyond
// the cells may lie outside a field's range (then the weights are invalid).
StabilityReport reportAt(const StudyConfig& c, double x, double y) {
  RunSettings at = c.base;
  const auto set = [&](const StudyAxis& a, double index) {
    if (a.param->conditions) a.param->assign(at, a.valueAt(index));
  };
  set(c.axes.at(0), x);
  if (c.axes.size() > 1) set(c.axes[1], y);
  Weights w = at.scenario.weights;
  TerminalGains g = at.scenario.gains;
  if (c.keepGainsAdmissible) keepAdmissible(w, g);
  return checkStability(w, g);
}

// One condition's margin and whether it holds (a tight one holds: the paper's beta = 1 meets
// (17b) with equality, margin 0 everywhere, and draws no line).
struct Sample {
  double margin;
  bool holds;
};

Sample sample(const StabilityReport& r, int condition) {
  if (!r.valid()) return {-std::numeric_limits<double>::infinity(), false};
  const ConditionCheck& k = condition == 0 ? r.c17a : r.c17b;
  return {k.margin, k.satisfied};
}

// Where on the edge from a to b the margin crosses zero, as a fraction of the edge.
double crossing(double a, double b) {
  if (!std::isfinite(a) || !std::isfinite(b) || a == b) return 0.5;
  return std::clamp(a / (a - b), 0.0, 1.0);
}

}  // namespace

bool admissibleAt(const StudyConfig& c, double x, double y) { return reportAt(c, x, y).satisfied(); }

Admissibility admissibility(const StudyConfig& c, int resolution) {
  Admissibility out;
  const int nx = c.columns() * resolution + 1, ny = c.rows() * resolution + 1;
  const auto px = [&](int i) { return -0.5 + double(i) / resolution; };
  const auto py = [&](int j) { return -0.5 + double(j) / resolution; };
  std::vector<StabilityReport> f(std::size_t(nx) * std::size_t(ny));
  bool anyIn = false, anyOut = false;
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      StabilityReport& r = f[std::size_t(j) * nx + i];
      r = reportAt(c, px(i), py(j));
      (r.satisfied() ? anyIn : anyOut) = true;
    }
  if (!anyOut) return out;
  if (!anyIn) {
    out.kind = Admissibility::Kind::Nowhere;
    return out;
  }
  out.kind = Admissibility::Kind::Partly;
  // Marching squares on each condition's margin, keeping the pieces of its zero line along
  // which the other condition holds: together, the edge of the region where both hold.
  // Corners 0..3 counter-clockwise from the bottom left, edges bottom, right, top, left.
  for (int condition = 0; condition < 2; ++condition)
    for (int j = 0; j + 1 < ny; ++j)
      for (int i = 0; i + 1 < nx; ++i) {
        const std::size_t at[4] = {std::size_t(j) * nx + i, std::size_t(j) * nx + i + 1,
                                   std::size_t(j + 1) * nx + i + 1, std::size_t(j + 1) * nx + i};
        Sample v[4];
        for (int k = 0; k < 4; ++k) v[k] = sample(f[at[k]], condition);
        const double x0 = px(i), x1 = px(i + 1), y0 = py(j), y1 = py(j + 1);
        // Each crossing computed from its edge's lower end, so that the two squares that
        // share an edge get the same point and the pieces join.
        const auto along = [](double from, double to, const Sample& a, const Sample& b) {
          return from + crossing(a.margin, b.margin) * (to - from);
        };
        Point edge[4];
        bool cut[4];
        cut[0] = v[0].holds != v[1].holds;
        if (cut[0]) edge[0] = {along(x0, x1, v[0], v[1]), y0};
        cut[1] = v[1].holds != v[2].holds;
        if (cut[1]) edge[1] = {x1, along(y0, y1, v[1], v[2])};
        cut[2] = v[2].holds != v[3].holds;
        if (cut[2]) edge[2] = {along(x0, x1, v[3], v[2]), y1};
        cut[3] = v[3].holds != v[0].holds;
        if (cut[3]) edge[3] = {x0, along(y0, y1, v[0], v[3])};
        const int cuts = cut[0] + cut[1] + cut[2] + cut[3];
        const auto add = [&](int a, int b) {
          // A grid point where a condition holds with equality touches the line at a point.
          if (edge[a].x == edge[b].x && edge[a].y == edge[b].y) return;
          const double mx = 0.5 * (edge[a].x + edge[b].x), my = 0.5 * (edge[a].y + edge[b].y);
          const StabilityReport mid = reportAt(c, mx, my);
          const bool otherHolds = mid.valid() && (condition == 0 ? mid.c17b : mid.c17a).satisfied;
          if (otherHolds) out.boundary.push_back({edge[a].x, edge[a].y, edge[b].x, edge[b].y});
        };
        if (cuts == 2) {
          int a = -1, b = -1;
          for (int e = 0; e < 4; ++e)
            if (cut[e]) (a < 0 ? a : b) = e;
          add(a, b);
        } else if (cuts == 4) {
          // A saddle: the centre decides which corners the inside joins.
          const bool centreIn = sample(reportAt(c, 0.5 * (x0 + x1), 0.5 * (y0 + y1)), condition).holds;
          if (centreIn == v[0].holds) {
            add(0, 1);
            add(2, 3);
          } else {
            add(0, 3);
            add(1, 2);
          }
        }
      }
  return out;
}

std::vector<std::vector<Point>> polylines(const std::vector<Segment>& segments) {
  // Ends that the marching squares computed from either side of an edge agree to rounding.
  const auto key = [](double x, double y) {
    return std::pair<long long, long long>(std::llround(x * 1e7), std::llround(y * 1e7));
  };
  std::multimap<std::pair<long long, long long>, std::size_t> at;
  for (std::size_t i = 0; i < segments.size(); ++i) {
    at.emplace(key(segments[i].x0, segments[i].y0), i);
    at.emplace(key(segments[i].x1, segments[i].y1), i);
  }
  std::vector<bool> used(segments.size(), false);
  std::vector<std::vector<Point>> out;
  const auto next = [&](const Point& p) -> std::optional<std::size_t> {
    const auto [lo, hi] = at.equal_range(key(p.x, p.y));
    for (auto it = lo; it != hi; ++it)
      if (!used[it->second]) return it->second;
    return std::nullopt;
  };
  const auto extend = [&](std::vector<Point>& line) {
    while (auto i = next(line.back())) {
      used[*i] = true;
      const Segment& s = segments[*i];
      const bool fromStart = key(s.x0, s.y0) == key(line.back().x, line.back().y);
      line.push_back(fromStart ? Point{s.x1, s.y1} : Point{s.x0, s.y0});
    }
  };
  for (std::size_t i = 0; i < segments.size(); ++i) {
    if (used[i]) continue;
    used[i] = true;
    std::vector<Point> line{{segments[i].x0, segments[i].y0}, {segments[i].x1, segments[i].y1}};
    extend(line);
    std::reverse(line.begin(), line.end());
    extend(line);
    out.push_back(std::move(line));
  }
  return out;
}

}  // namespace wmr::study
