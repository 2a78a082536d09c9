#pragma once
// sin and cos of one angle together, for the model's hot loops. glibc's sin and cos save and
// restore the floating-point rounding mode on every call, and on this project's machines that
// was half of their time; both were about a third of a structured solve (docs/performance.md,
// "the model's own sines"). This kernel is a Cody-Waite reduction to
// |r| <= pi/4 followed by the Taylor series of sin and cos there, truncated where the next
// term is below 1e-19 relative; it agrees with glibc to within 2 ulp for |x| < 1e5
// (test_model sinCosAgreesWithTheLibrary) and falls back to it beyond, and for inf and NaN.
#include <cmath>

namespace wmr {

struct SinCos {
  double s, c;
};

inline SinCos sinCos(double x) {
  constexpr double kLimit = 1e5;  // |k| < 2^16: k * kPio2a and k * kPio2b are exact
  if (!(std::abs(x) < kLimit)) return {std::sin(x), std::cos(x)};
  // Below 2^-27, x^3 / 6 and x^2 / 2 are under half an ulp: sin x = x (its sign kept), cos x = 1.
  if (std::abs(x) < 0x1p-27) return {x, 1.0};
  // pi/2 = kPio2a + kPio2b + kPio2c, the first two with 33 significant bits.
  constexpr double kPio2a = 1.5707963267341256;
  constexpr double kPio2b = 6.077100506303966e-11;
  constexpr double kPio2c = 2.0222662487959506e-21;
  constexpr double kTwoOverPi = 0.6366197723675814;
  constexpr double kRound = 6755399441055744.0;  // 1.5 * 2^52: adding it rounds to an integer
  const double kd = (x * kTwoOverPi + kRound) - kRound;
  const double r = ((x - kd * kPio2a) - kd * kPio2b) - kd * kPio2c;
  const double z = r * r;
  // sin r = r (1 - z/3! + z^2/5! - ... - z^8/17!), cos r = 1 - z/2! + ... + z^9/18!.
  const double ps =
      -1.0 / 6 + z * (1.0 / 120 + z * (-1.0 / 5040 + z * (1.0 / 362880 + z * (-1.0 / 39916800 +
      z * (1.0 / 6227020800 + z * (-1.0 / 1307674368000 + z * (1.0 / 355687428096000 +
      z * (-1.0 / 121645100408832000.0))))))));
  const double pc =
      1.0 / 24 + z * (-1.0 / 720 + z * (1.0 / 40320 + z * (-1.0 / 3628800 + z * (1.0 / 479001600 +
      z * (-1.0 / 87178291200 + z * (1.0 / 20922789888000 + z * (-1.0 / 6402373705728000.0 +
      z * (1.0 / 2432902008176640000.0))))))));
  const double s = r + r * z * ps;
  const double c = 1.0 - 0.5 * z + z * z * pc;
  switch (static_cast<long long>(kd) & 3) {
    case 0: return {s, c};
    case 1: return {c, -s};
    case 2: return {-s, -c};
    default: return {-c, s};
  }
}

}  // namespace wmr
