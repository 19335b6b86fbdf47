#pragma once
// Forward-mode dual numbers: a value and its derivatives along N directions. Integrating the rods with them gives
// the exact shooting Jacobian (of the discretised equations) in one pass instead of N extra integrations.

#include <array>
#include <cmath>

namespace contimo::kin {

template <int N>
struct Dual {
  double v = 0.0;
  std::array<double, N> d{};

  Dual() = default;
  Dual(double value) : v(value) {}  // NOLINT: constants promote implicitly, as in arithmetic
  static Dual variable(double value, int k) {
    Dual x(value);
    x.d[static_cast<std::size_t>(k)] = 1.0;
    return x;
  }
};

template <int N> inline Dual<N> operator+(Dual<N> a, const Dual<N>& b) {
  a.v += b.v;
  for (int k = 0; k < N; ++k) a.d[k] += b.d[k];
  return a;
}
template <int N> inline Dual<N> operator-(Dual<N> a, const Dual<N>& b) {
  a.v -= b.v;
  for (int k = 0; k < N; ++k) a.d[k] -= b.d[k];
  return a;
}
template <int N> inline Dual<N> operator-(Dual<N> a) {
  a.v = -a.v;
  for (int k = 0; k < N; ++k) a.d[k] = -a.d[k];
  return a;
}
template <int N> inline Dual<N> operator*(const Dual<N>& a, const Dual<N>& b) {
  Dual<N> r(a.v * b.v);
  for (int k = 0; k < N; ++k) r.d[k] = a.d[k] * b.v + a.v * b.d[k];
  return r;
}
template <int N> inline Dual<N> operator*(Dual<N> a, double s) {
  a.v *= s;
  for (int k = 0; k < N; ++k) a.d[k] *= s;
  return a;
}
template <int N> inline Dual<N> operator*(double s, Dual<N> a) { return a * s; }
template <int N> inline Dual<N> operator+(Dual<N> a, double s) { a.v += s; return a; }
template <int N> inline Dual<N> operator+(double s, Dual<N> a) { a.v += s; return a; }
template <int N> inline Dual<N> operator-(Dual<N> a, double s) { a.v -= s; return a; }
template <int N> inline Dual<N> operator-(double s, const Dual<N>& a) { return -a + s; }

template <int N> inline void sincos(const Dual<N>& a, Dual<N>& s, Dual<N>& c) {
  const double sv = std::sin(a.v), cv = std::cos(a.v);
  s.v = sv;
  c.v = cv;
  for (int k = 0; k < N; ++k) {
    s.d[k] = cv * a.d[k];
    c.d[k] = -sv * a.d[k];
  }
}
inline void sincos(double a, double& s, double& c) {
  s = std::sin(a);
  c = std::cos(a);
}

inline double value(double x) { return x; }
template <int N> inline double value(const Dual<N>& x) { return x.v; }

}  // namespace contimo::kin
