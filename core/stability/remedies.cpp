#include "core/stability/remedies.hpp"

#include <algorithm>
#include <cmath>

#include "core/stability/conditions.hpp"

namespace wmr {

namespace {

// A weight p that enters the margin linearly, margin' = margin + dm_dp (p' - p): the value
// where margin' = 0, kept only if it is still a positive weight.
Remedy linear(const char* name, double p, double dmDp, double margin) {
  Remedy r{name, dmDp > 0.0 ? 1 : -1, std::nullopt, false};
  if (dmDp != 0.0) {
    const double t = p - margin / dmDp;
    // A target at rounding distance from 0 (q33 = 0.01 with a margin of -0.01) is no weight.
    if (std::isfinite(t) && t > 1e-9 * std::abs(p)) r.target = t;
  }
  return r;
}

// The gain of a condition gain - c - r gain^2 >= rhs: its interval when there is one; else
// the direction of the vertex 1/(2r), where the margin is largest, without a target.
Remedy gainMove(const char* name, double gain, const Interval& iv, double r) {
  Remedy m{name, 0, std::nullopt, true};
  if (!iv.empty) {
    m.target = iv.nearest(gain);
    m.direction = *m.target > gain ? 1 : -1;
  } else {
    m.direction = 1.0 / (2.0 * r) > gain ? 1 : -1;
  }
  return m;
}

std::vector<Remedy> ordered(Remedy gain, std::vector<std::pair<Remedy, double>> weights) {
  std::vector<Remedy> out{std::move(gain)};
  // The smallest relative change first; weights that cannot do it alone last.
  std::stable_sort(weights.begin(), weights.end(), [](const auto& a, const auto& b) {
    const auto rel = [](const std::pair<Remedy, double>& x) {
      return x.first.target ? std::abs(*x.first.target - x.second) / x.second : INFINITY;
    };
    return rel(a) < rel(b);
  });
  for (auto& [r, p] : weights) out.push_back(std::move(r));
  return out;
}

}  // namespace

// (17a): margin = alpha - q11 - r11 alpha^2 - q22.
std::vector<Remedy> remedies17a(const Weights& w, const TerminalGains& g) {
  const StabilityReport rep = checkStability(w, g);
  if (!rep.has17a || rep.c17a.satisfied) return {};
  const double m = rep.c17a.margin, a = g.alpha;
  return ordered(gainMove("alpha", a, rep.alphaInterval, w.r11),
                 {{linear("q11", w.q11, -1.0, m), w.q11},
                  {linear("q22", w.q22, -1.0, m), w.q22},
                  {linear("r11", w.r11, -a * a, m), w.r11}});
}

// (17b): margin = beta - q33 - r22 beta^2.
std::vector<Remedy> remedies17b(const Weights& w, const TerminalGains& g) {
  const StabilityReport rep = checkStability(w, g);
  if (!rep.has17b || rep.c17b.satisfied) return {};
  const double m = rep.c17b.margin, b = g.beta;
  return ordered(gainMove("beta", b, rep.betaInterval, w.r22),
                 {{linear("q33", w.q33, -1.0, m), w.q33}, {linear("r22", w.r22, -b * b, m), w.r22}});
}

}  // namespace wmr
