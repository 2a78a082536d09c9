#include "core/stability/conditions.hpp"

#include <cmath>
#include <sstream>

namespace wmr {

namespace {

// lhs >= rhs, with "tight" when the difference is rounding noise of the terms involved.
ConditionCheck check(double lhs, double rhs, double scale) {
  ConditionCheck c;
  c.lhs = lhs;
  c.rhs = rhs;
  c.margin = lhs - rhs;
  const double tol = 1e-12 * std::max(1.0, scale);
  c.tight = std::abs(c.margin) <= tol;
  c.satisfied = c.margin >= -tol;
  if (c.tight) c.margin = 0.0;
  return c;
}

// The set {a >= 0 : a - c - r a^2 >= 0} is the closed interval between the roots of
// r a^2 - a + c = 0, empty when 4 r c > 1 (r > 0, c > 0).
Interval admissible(double r, double c) {
  Interval iv;
  const double disc = 1.0 - 4.0 * r * c;
  if (disc < -1e-15) return iv;
  const double s = std::sqrt(std::max(disc, 0.0));
  iv.empty = false;
  iv.lo = (1.0 - s) / (2.0 * r);
  iv.hi = (1.0 + s) / (2.0 * r);
  return iv;
}

bool positive(double v) { return std::isfinite(v) && v > 0.0; }

}  // namespace

double Interval::nearest(double v) const {
  if (empty) return v;
  return std::min(std::max(v, lo), hi);
}

StabilityReport checkStability(const Weights& w, const TerminalGains& g) {
  StabilityReport r;
  const auto need = [&r](bool ok, const char* name, const char* what) {
    if (!ok) r.invalid.push_back(std::string(name) + " " + what);
  };
  need(positive(w.q11), "q11", "must be a positive finite number");
  need(positive(w.q22), "q22", "must be a positive finite number");
  need(positive(w.q33), "q33", "must be a positive finite number");
  need(positive(w.r11), "r11", "must be a positive finite number");
  need(positive(w.r22), "r22", "must be a positive finite number");
  need(std::isfinite(g.alpha) && g.alpha >= 0.0, "alpha", "must be a finite number >= 0");
  need(std::isfinite(g.beta) && g.beta >= 0.0, "beta", "must be a finite number >= 0");
  // Each part needs only its own inputs, so that one bad field leaves the other condition.
  const bool qr17a = positive(w.q11) && positive(w.q22) && positive(w.r11);
  const bool qr17b = positive(w.q33) && positive(w.r22);
  r.hasAlphaInterval = qr17a;
  r.hasBetaInterval = qr17b;
  r.has17a = qr17a && std::isfinite(g.alpha) && g.alpha >= 0.0;
  r.has17b = qr17b && std::isfinite(g.beta) && g.beta >= 0.0;
  const double a = g.alpha, b = g.beta;
  // (17a) alpha - q11 - r11 alpha^2 >= q22
  if (r.has17a)
    r.c17a = check(a - w.q11 - w.r11 * a * a, w.q22, std::max({a, w.q11, w.r11 * a * a, w.q22}));
  // (17b) beta - q33 - r22 beta^2 >= 0
  if (r.has17b) r.c17b = check(b - w.q33 - w.r22 * b * b, 0.0, std::max({b, w.q33, w.r22 * b * b}));
  if (r.hasAlphaInterval) r.alphaInterval = admissible(w.r11, w.q11 + w.q22);
  if (r.hasBetaInterval) r.betaInterval = admissible(w.r22, w.q33);
  return r;
}

std::string StabilityReport::summary() const {
  std::ostringstream os;
  if (!valid()) {
    os << "Invalid weights:";
    for (const auto& s : invalid) os << " " << s << ";";
    return os.str();
  }
  const auto say = [&os](const char* name, const ConditionCheck& c) {
    os << name << (c.satisfied ? (c.tight ? " holds with equality" : " holds")
                               : " is violated")
       << " (margin " << c.margin << "). ";
  };
  say("(17a)", c17a);
  say("(17b)", c17b);
  os << (satisfied() ? "The terminal cost (12) decreases inside region (18): stability is "
                       "guaranteed for the terminal-region design."
                     : "The terminal-region design has no stability guarantee with these "
                       "settings.");
  return os.str();
}

}  // namespace wmr
