#pragma once
// The stability conditions of the terminal-region design: (17a), (17b) on the weights (13)
// and gains (15), and the terminal region (18). Returned as plain data that a GUI can show
// field by field.
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "core/model/types.hpp"
#include "core/problem/region_membership.hpp"  // (18), which the conditions explain
#include "core/problem/weights.hpp"

namespace wmr {

// One inequality lhs >= rhs with margin = lhs - rhs.
struct ConditionCheck {
  double lhs = 0.0;
  double rhs = 0.0;
  double margin = 0.0;
  bool satisfied = false;
  bool tight = false;  // satisfied with equality (|margin| within rounding)
};

// A closed interval [lo, hi]; empty when no value satisfies the condition.
struct Interval {
  bool empty = true;
  double lo = 0.0;
  double hi = 0.0;
  // The ends are roots of a quadratic, computed with rounding: a gain that meets its
  // condition with equality (the paper's alpha = 4, beta = 1) sits on an end to within a
  // few ulps and counts as inside.
  bool contains(double v) const {
    const double tol = 1e-9 * std::max(1.0, std::abs(v));
    return !empty && v >= lo - tol && v <= hi + tol;
  }
  // The point of the interval nearest to v (v itself when inside); v when empty.
  double nearest(double v) const;
};

struct StabilityReport {
  // Weights and gains that are not finite or not positive (Q and R must be positive
  // definite; alpha, beta >= 0). When any is listed, only the parts below whose own inputs
  // are valid are computed (the has* flags): a bad beta leaves (17a) and alpha's interval.
  std::vector<std::string> invalid;
  bool valid() const { return invalid.empty(); }
  bool hasAlphaInterval = false;  // q11, q22, r11 valid
  bool hasBetaInterval = false;   // q33, r22 valid
  bool has17a = false;            // and alpha
  bool has17b = false;            // and beta

  ConditionCheck c17a;  // alpha - q11 - r11 alpha^2 >= q22
  ConditionCheck c17b;  // beta - q33 - r22 beta^2 >= 0
  Interval alphaInterval;  // alphas that satisfy (17a) for these Q, R
  Interval betaInterval;   // betas that satisfy (17b)
  bool satisfied() const { return valid() && c17a.satisfied && c17b.satisfied; }
  std::string summary() const;  // one paragraph in words, for the CLI and tooltips
};

StabilityReport checkStability(const Weights& w, const TerminalGains& g);

}  // namespace wmr
