#pragma once
// Forward-mode automatic differentiation with a fixed number of directions and no heap:
// Dual<double, N> carries a gradient, Dual<Dual<double, N>, N> a gradient and a Hessian.
// The NMPC differentiates its small per-interval functions (at most 5 inputs) with it, so
// Ipopt gets exact first and second derivatives without finite differences.
#include <array>
#include <cmath>

namespace wmr::ad {

template <class T, int N>
struct Dual {
  T v{};
  std::array<T, N> d{};

  Dual() = default;
  Dual(double c) : v(c) {}  // a constant: all derivatives zero
  Dual(T value, const std::array<T, N>& grad) : v(value), d(grad) {}
};

template <class T, int N>
Dual<T, N> operator+(const Dual<T, N>& a, const Dual<T, N>& b) {
  Dual<T, N> r;
  r.v = a.v + b.v;
  for (int i = 0; i < N; ++i) r.d[i] = a.d[i] + b.d[i];
  return r;
}
template <class T, int N>
Dual<T, N> operator-(const Dual<T, N>& a, const Dual<T, N>& b) {
  Dual<T, N> r;
  r.v = a.v - b.v;
  for (int i = 0; i < N; ++i) r.d[i] = a.d[i] - b.d[i];
  return r;
}
template <class T, int N>
Dual<T, N> operator-(const Dual<T, N>& a) {
  Dual<T, N> r;
  r.v = -a.v;
  for (int i = 0; i < N; ++i) r.d[i] = -a.d[i];
  return r;
}
template <class T, int N>
Dual<T, N> operator*(const Dual<T, N>& a, const Dual<T, N>& b) {
  Dual<T, N> r;
  r.v = a.v * b.v;
  for (int i = 0; i < N; ++i) r.d[i] = a.d[i] * b.v + a.v * b.d[i];
  return r;
}
template <class T, int N>
Dual<T, N> operator*(double c, const Dual<T, N>& a) {
  Dual<T, N> r;
  r.v = c * a.v;
  for (int i = 0; i < N; ++i) r.d[i] = c * a.d[i];
  return r;
}
template <class T, int N>
Dual<T, N> operator*(const Dual<T, N>& a, double c) {
  return c * a;
}
template <class T, int N>
Dual<T, N> operator+(const Dual<T, N>& a, double c) {
  Dual<T, N> r = a;
  r.v = r.v + c;
  return r;
}
template <class T, int N>
Dual<T, N> operator+(double c, const Dual<T, N>& a) {
  return a + c;
}
template <class T, int N>
Dual<T, N> operator-(const Dual<T, N>& a, double c) {
  return a + (-c);
}
template <class T, int N>
Dual<T, N> operator-(double c, const Dual<T, N>& a) {
  return (-a) + c;
}

template <class T, int N>
Dual<T, N> sin(const Dual<T, N>& a) {
  using std::cos;
  using std::sin;
  const T c = cos(a.v);
  Dual<T, N> r;
  r.v = sin(a.v);
  for (int i = 0; i < N; ++i) r.d[i] = c * a.d[i];
  return r;
}
template <class T, int N>
Dual<T, N> cos(const Dual<T, N>& a) {
  using std::cos;
  using std::sin;
  const T s = sin(a.v);
  Dual<T, N> r;
  r.v = cos(a.v);
  for (int i = 0; i < N; ++i) r.d[i] = -(s * a.d[i]);
  return r;
}

// Second-order seeds: input i of N with value x.
template <int N>
using Dual2 = Dual<Dual<double, N>, N>;

template <int N>
Dual2<N> seed2(double x, int i) {
  Dual2<N> r;
  r.v.v = x;
  r.v.d[i] = 1.0;
  r.d[i].v = 1.0;
  return r;
}

template <int N>
Dual<double, N> seed1(double x, int i) {
  Dual<double, N> r;
  r.v = x;
  r.d[i] = 1.0;
  return r;
}

// Accessors that work on double, Dual and Dual2 alike.
inline double value(double x) { return x; }
template <class T, int N>
double value(const Dual<T, N>& x) {
  return value(x.v);
}
template <int N>
double gradient(const Dual2<N>& f, int i) {
  return f.v.d[i];
}
template <int N>
double hessian(const Dual2<N>& f, int i, int j) {
  return f.d[i].d[j];
}

}  // namespace wmr::ad
