#include "core/experiment/study/study_slice.hpp"

#include <cmath>
#include <map>

#include "core/experiment/study/splitmix.hpp"

namespace wmr::study {


std::vector<std::vector<double>> latinHypercube(const std::vector<StudyAxis>& axes, int count, std::uint64_t seed) {
  SplitMix rng{seed};
  std::vector<std::vector<double>> points(std::size_t(count), std::vector<double>(axes.size()));
  for (std::size_t k = 0; k < axes.size(); ++k) {
    const StudyAxis& a = axes[k];
    std::vector<std::size_t> strata(static_cast<std::size_t>(count));
    for (std::size_t i = 0; i < strata.size(); ++i) strata[i] = i;
    for (std::size_t i = strata.size(); i > 1; --i) std::swap(strata[i - 1], strata[rng.below(i)]);
    const bool whole = info(a.param).integer;
    for (std::size_t i = 0; i < strata.size(); ++i) {
      const double u = (double(strata[i]) + rng.uniform()) / double(count);  // in [0, 1)
      double v;
      if (a.scale == AxisScale::List || a.values.size() < 2) {
        v = a.values[std::min(a.values.size() - 1, std::size_t(u * double(a.values.size())))];
      } else {
        const double lo = a.values.front(), hi = a.values.back();
        v = a.scale == AxisScale::Log ? lo * std::pow(hi / lo, u) : lo + u * (hi - lo);
      }
      points[i][k] = whole ? std::round(v) : v;
    }
  }
  return points;
}

double nearestOnAxis(const StudyAxis& axis, double value) {
  double best = axis.values.front(), gap = INFINITY;
  for (double v : axis.values) {
    const double d = axis.scale == AxisScale::Log && v > 0 && value > 0 ? std::abs(std::log(v / value))
                                                                        : std::abs(v - value);
    if (d < gap) {
      gap = d;
      best = v;
    }
  }
  return best;
}

StudyConfig sliceConfig(const StudyConfig& c, const Slice& s) {
  StudyConfig out = c;
  out.axes = {c.axes[std::size_t(s.a)], c.axes[std::size_t(s.b)]};
  out.samples.clear();
  for (std::size_t k = 0; k < c.axes.size(); ++k)
    if (int(k) != s.a && int(k) != s.b) apply(out.base, c.axes[k].param, s.at[k]);
  return out;
}

std::vector<CellResult> sliceCells(const StudyConfig& c, const std::vector<CellResult>& cells, const Slice& s) {
  const StudyConfig slice = sliceConfig(c, s);
  std::vector<CellResult> out(std::size_t(slice.cells()));
  for (std::size_t i = 0; i < out.size(); ++i) {
    out[i].index = int(i);
    out[i].column = int(i) % slice.columns();
    out[i].row = int(i) / slice.columns();
  }
  for (const CellResult& r : cells) {
    const std::vector<double> v = c.valuesAt(r.index);
    bool on = true;
    for (std::size_t k = 0; k < v.size() && on; ++k)
      if (int(k) != s.a && int(k) != s.b) on = v[k] == s.at[k];
    if (!on) continue;
    // The grid's coordinates along a and b.
    int ia = 0, ib = 0, rest = r.index;
    for (std::size_t k = 0; k < c.axes.size(); ++k) {
      const int n = int(c.axes[k].values.size());
      if (int(k) == s.a) ia = rest % n;
      if (int(k) == s.b) ib = rest % n;
      rest /= n;
    }
    CellResult copy = r;
    copy.index = ib * slice.columns() + ia;
    copy.column = ia;
    copy.row = ib;
    out[std::size_t(copy.index)] = std::move(copy);
  }
  return out;
}

Slice defaultSlice(const StudyConfig& c, const std::vector<CellResult>& cells, const MetricInfo& metric, int lane) {
  if (c.axes.size() < 2) throw StudyError("a slice needs two axes");
  Slice best;
  for (const StudyAxis& a : c.axes) best.at.push_back(nearestOnAxis(a, valueOf(c.base, a.param)));
  double bestShare = -1.0;
  for (int a = 0; a < int(c.axes.size()); ++a)
    for (int b = a + 1; b < int(c.axes.size()); ++b) {
      std::map<std::pair<double, double>, std::pair<double, int>> groups;  // sum, count
      double sum = 0.0, sumSq = 0.0;
      int n = 0;
      for (const CellResult& r : cells) {
        if (!r.done || !r.error.empty()) continue;
        const double x = metric.value(r.lanes.at(std::size_t(lane)));
        if (!std::isfinite(x)) continue;
        const std::vector<double> v = c.valuesAt(r.index);
        auto& g = groups[{v[std::size_t(a)], v[std::size_t(b)]}];
        g.first += x;
        ++g.second;
        sum += x;
        sumSq += x * x;
        ++n;
      }
      if (n == 0) continue;
      const double mean = sum / n, total = sumSq - n * mean * mean;
      double between = 0.0;
      for (const auto& [key, g] : groups) between += g.second * std::pow(g.first / g.second - mean, 2);
      const double share = total > 0.0 ? between / total : 0.0;
      if (share > bestShare) {
        bestShare = share;
        best.a = a;
        best.b = b;
      }
    }
  return best;
}

}  // namespace wmr::study
