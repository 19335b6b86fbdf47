#pragma once
// Constant-curvature arc functions that stay exact and finite at zero bending.
// Below the thresholds the closed forms lose digits to cancellation, so Taylor series take over.

#include <cmath>

namespace contimo::arc {

//! sin(t) / t
inline double sinc(double t) {
  if (std::abs(t) < 1e-4) return 1.0 - t * t / 6.0;
  return std::sin(t) / t;
}

//! d/dt [sin(t) / t]
inline double dsinc(double t) {
  if (std::abs(t) < 0.05) {
    double t2 = t * t;
    return t * (-1.0 / 3.0 + t2 * (1.0 / 30.0 + t2 * (-1.0 / 840.0 + t2 / 45360.0)));
  }
  return (t * std::cos(t) - std::sin(t)) / (t * t);
}

//! (1 - cos t) / t, written as 2 sin^2(t/2) / t to avoid cancellation.
inline double versinc(double t) {
  if (std::abs(t) < 1e-4) return t / 2.0 - t * t * t / 24.0;
  double s = std::sin(0.5 * t);
  return 2.0 * s * s / t;
}

//! d/dt [(1 - cos t) / t]
inline double dversinc(double t) {
  if (std::abs(t) < 0.05) {
    double t2 = t * t;
    return 0.5 + t2 * (-1.0 / 8.0 + t2 * (1.0 / 144.0 - t2 / 5760.0));
  }
  return (t * std::sin(t) - 2.0 * std::pow(std::sin(0.5 * t), 2)) / (t * t);
}

//! dsinc(t) / t, finite at t = 0 (-1/3).
inline double dsinc_over_t(double t) {
  double t2 = t * t;
  if (std::abs(t) < 0.05) return -1.0 / 3.0 + t2 * (1.0 / 30.0 + t2 * (-1.0 / 840.0 + t2 / 45360.0));
  return (t * std::cos(t) - std::sin(t)) / (t2 * t);
}

//! sin and cos from a table of 512 points on [-pi, pi] and Taylor series of the offset (|d| <= pi/512):
//! accurate to about an ulp, several times cheaper than libm's sincos, which dominated the IK's cost.
//! Outside [-pi, pi] it falls back to libm.
class SinCosTable {
 public:
  static constexpr int kPoints = 512;
  SinCosTable() {
    for (int k = 0; k <= kPoints; ++k) {
      const double t = -kPi + 2.0 * kPi * k / kPoints;
      sin_[k] = std::sin(t);
      cos_[k] = std::cos(t);
    }
  }
  void operator()(double t, double& s, double& c) const {
    if (!(t >= -kPi && t <= kPi)) {
      s = std::sin(t);
      c = std::cos(t);
      return;
    }
    const int k = static_cast<int>((t + kPi) * (kPoints / (2.0 * kPi)) + 0.5);
    const double d = t - (-kPi + 2.0 * kPi * k / kPoints), d2 = d * d;
    const double sd = d * (1.0 + d2 * (-1.0 / 6.0 + d2 * (1.0 / 120.0 + d2 * (-1.0 / 5040.0))));
    const double cd = 1.0 + d2 * (-0.5 + d2 * (1.0 / 24.0 + d2 * (-1.0 / 720.0 + d2 / 40320.0)));
    s = sin_[k] * cd + cos_[k] * sd;
    c = cos_[k] * cd - sin_[k] * sd;
  }

 private:
  static constexpr double kPi = 3.14159265358979323846;
  double sin_[kPoints + 1], cos_[kPoints + 1];
};

inline void sincos(double t, double& s, double& c) {
  static const SinCosTable table;
  table(t, s, c);
}

//! Everything a constant-curvature segment needs at angle t, from one sin/cos evaluation.
struct Terms {
  double s, c;                 // sin t, cos t
  double sinc, dsinc;          // sin(t)/t and its derivative
  double versinc, dversinc;    // (1 - cos t)/t and its derivative
};

inline Terms terms(double t) {
  Terms r;
  sincos(t, r.s, r.c);
  const double t2 = t * t;
  if (std::abs(t) < 0.05) {
    // Series: the closed forms below lose digits to cancellation for small t.
    r.sinc = 1.0 + t2 * (-1.0 / 6.0 + t2 * (1.0 / 120.0 + t2 * (-1.0 / 5040.0 + t2 / 362880.0)));
    r.dsinc = t * (-1.0 / 3.0 + t2 * (1.0 / 30.0 + t2 * (-1.0 / 840.0 + t2 / 45360.0)));
    r.versinc = t * (0.5 + t2 * (-1.0 / 24.0 + t2 * (1.0 / 720.0 + t2 * (-1.0 / 40320.0 + t2 / 3628800.0))));
    r.dversinc = 0.5 + t2 * (-1.0 / 8.0 + t2 * (1.0 / 144.0 + t2 * (-1.0 / 5760.0 + t2 / 403200.0)));
  } else {
    // 1 - cos t as 2 sin^2(t/2) would cost another sine; for |t| >= 0.05 the absolute error of 1 - c is ~1e-16.
    const double vers = 1.0 - r.c;
    r.sinc = r.s / t;
    r.dsinc = (t * r.c - r.s) / t2;
    r.versinc = vers / t;
    r.dversinc = (t * r.s - vers) / t2;
  }
  return r;
}

}  // namespace contimo::arc
