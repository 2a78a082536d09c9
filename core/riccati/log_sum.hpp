#pragma once
// A sum of logarithms of positive numbers taken as the logarithm of their product, the
// product kept in range by moving its binary exponent aside. The barrier of the interior
// point method sums four logarithms per stage at every merit evaluation, and std::log was a
// tenth of a structured solve's instructions (docs/performance.md); this takes one.
#include <cmath>
#include <limits>

namespace wmr::riccati {

class LogSum {
 public:
  void add(double x) {
    if (!(x > 0.0) || !std::isfinite(x)) {
      bad_ = true;  // the sum of logarithms would not be finite either
      return;
    }
    // m_ and x both within 2^+-500, so that their product is a normal double.
    if (x < 0x1p-500 || x > 0x1p500) x = split(x);
    m_ *= x;
    if (m_ < 0x1p-500 || m_ > 0x1p500) m_ = split(m_);
  }
  // Not finite (NaN) when some number added was not positive and finite.
  double value() const {
    if (bad_) return std::numeric_limits<double>::quiet_NaN();
    return std::log(m_) + double(e_) * 0.69314718055994530942;  // ln 2
  }

 private:
  // x's mantissa in [0.5, 1); its exponent goes to e_.
  double split(double x) {
    int e = 0;
    x = std::frexp(x, &e);
    e_ += e;
    return x;
  }

  double m_ = 1.0;
  long e_ = 0;
  bool bad_ = false;
};

}  // namespace wmr::riccati
