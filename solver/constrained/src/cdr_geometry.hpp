#pragma once
// CDR translator geometry in bending-vector form w = theta e(delta) (smooth at theta = 0), with derivatives
// with respect to (q, w_x, w_y). Shared by the NLP, the clearance check and the workspace analysis.

#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <cmath>

#include "arc.hpp"
#include "contimo/robot_description.hpp"

namespace contimo::cdr {

using Vec2 = Eigen::Vector2d;
using Mat33 = Eigen::Matrix3d;  // d(3-vector)/d(q, w_x, w_y)

struct Chain {
  Vec3 u;       // unit guideway direction
  Vec3 attach;  // C_i - P
};

inline std::array<Chain, 3> chains(const CdrParams& p) {
  std::array<Chain, 3> out;
  for (std::size_t i = 0; i < 3; ++i) {
    const double ca = std::cos(p.inclination), b = p.azimuth[i];
    out[i].u = Vec3(ca * std::cos(b), ca * std::sin(b), std::sin(p.inclination));
    out[i].attach = p.attach_radius[i] * Vec3(std::cos(p.attach_angle[i]), std::sin(p.attach_angle[i]), 0.0);
  }
  return out;
}

//! Tip C_i = S_i + (a w, -h) of a translator and its derivative.
inline Vec3 tip(const CdrParams& p, const Chain& c, double q, const Vec2& w, Mat33* d = nullptr) {
  const double L = p.joint_length, D = p.tube_length, t = w.norm();
  const double sh = arc::sinc(0.5 * t), st = arc::sinc(t);
  const double a = L * sh * sh + D * st, h = 2 * L * st + D * std::cos(t);
  if (d) {
    // da/dt / t and dh/dt / t, finite at t = 0.
    const double a_t = 0.5 * L * sh * arc::dsinc_over_t(0.5 * t) + D * arc::dsinc_over_t(t);
    const double h_t = 2 * L * arc::dsinc_over_t(t) - D * st;
    d->col(0) = c.u;
    d->block<2, 2>(0, 1) = a * Eigen::Matrix2d::Identity() + a_t * w * w.transpose();
    d->block<1, 2>(2, 1) = -h_t * w.transpose();
  }
  return q * c.u + Vec3(a * w.x(), a * w.y(), -h);
}

//! The tube's axis: from the PJ's end (top) along dir for the tube length, with derivatives.
struct TubeAxis {
  Vec3 top, dir;
  Mat33 dtop, ddir;
};

inline TubeAxis tube_axis(const CdrParams& p, const Chain& c, double q, const Vec2& w) {
  const double L = p.joint_length, t = w.norm();
  const double sh = arc::sinc(0.5 * t), st = arc::sinc(t), dst = arc::dsinc_over_t(t);
  const double b = 0.5 * L * sh * sh, b_t = 0.25 * L * sh * arc::dsinc_over_t(0.5 * t);  // PJ chord / theta
  TubeAxis ax;
  ax.top = q * c.u + Vec3(b * w.x(), b * w.y(), -L * st);
  ax.dtop.col(0) = c.u;
  ax.dtop.block<2, 2>(0, 1) = b * Eigen::Matrix2d::Identity() + b_t * w * w.transpose();
  ax.dtop.block<1, 2>(2, 1) = -L * dst * w.transpose();
  ax.dir = Vec3(st * w.x(), st * w.y(), -std::cos(t));
  ax.ddir.col(0).setZero();
  ax.ddir.block<2, 2>(0, 1) = st * Eigen::Matrix2d::Identity() + dst * w * w.transpose();
  ax.ddir.block<1, 2>(2, 1) = st * w.transpose();
  return ax;
}

//! tube_axis's top and dir only (the same expressions, so the same values), for checks that need no gradient.
inline TubeAxis tube_line(const CdrParams& p, const Chain& c, double q, const Vec2& w) {
  const double L = p.joint_length, t = w.norm();
  const double sh = arc::sinc(0.5 * t), st = arc::sinc(t);
  const double b = 0.5 * L * sh * sh;
  TubeAxis ax;
  ax.top = q * c.u + Vec3(b * w.x(), b * w.y(), -L * st);
  ax.dir = Vec3(st * w.x(), st * w.y(), -std::cos(t));
  return ax;
}

//! Closest points p1 + s d1, p2 + r d2 of two segments, s and r in [0, 1] (Ericson, Real-Time Collision Detection 5.1.9).
inline void closest_params(const Vec3& p1, const Vec3& d1, const Vec3& p2, const Vec3& d2, double& s, double& r) {
  const Vec3 w0 = p1 - p2;
  const double a = d1.squaredNorm(), e = d2.squaredNorm(), f = d2.dot(w0), c = d1.dot(w0), b = d1.dot(d2);
  const double denom = a * e - b * b;
  s = denom > 1e-14 * a * e ? std::clamp((b * f - c * e) / denom, 0.0, 1.0) : 0.0;
  r = (b * s + f) / e;
  if (r < 0.0) {
    r = 0.0;
    s = std::clamp(-c / a, 0.0, 1.0);
  } else if (r > 1.0) {
    r = 1.0;
    s = std::clamp((b - c) / a, 0.0, 1.0);
  }
}

//! Axis distance of two tubes minus the tube diameter, and its gradient with respect to (q, w) of each
//! (closest-point parameters held fixed: the envelope theorem makes that the gradient where they are unique).
inline double tube_clearance(const CdrParams& p, const TubeAxis& i, const TubeAxis& j, Eigen::RowVector3d* gi = nullptr,
                             Eigen::RowVector3d* gj = nullptr) {
  const double D = p.tube_length;
  double s = 0.0, r = 0.0;
  closest_params(i.top, D * i.dir, j.top, D * j.dir, s, r);
  const Vec3 diff = (i.top + s * D * i.dir) - (j.top + r * D * j.dir);
  const double dist = diff.norm();
  if (gi && gj) {
    const Eigen::RowVector3d n = dist > 1e-15 ? Eigen::RowVector3d(diff.transpose() / dist) : Eigen::RowVector3d::Zero();
    *gi = n * (i.dtop + s * D * i.ddir);
    *gj = -n * (j.dtop + r * D * j.ddir);
  }
  return dist - p.tube_diameter;
}

}  // namespace contimo::cdr

namespace contimo::cdr {

//! d/dt [dsinc(t)/t] / t, finite at 0.
inline double ddsinc_over_t_over_t(double t) {
  const double t2 = t * t;
  if (std::abs(t) < 0.2) return 1.0 / 15.0 + t2 * (-1.0 / 210.0 + t2 * (1.0 / 7560.0 - t2 / 498960.0));
  return (-t2 * std::sin(t) - 3.0 * t * std::cos(t) + 3.0 * std::sin(t)) / (t2 * t2 * t);
}
//! d^2/dt^2 [(1 - cos t)/t] / t, finite at 0.
inline double d2versinc_over_t(double t) {
  const double t2 = t * t;
  if (std::abs(t) < 0.1) return -0.25 + t2 * (1.0 / 36.0 + t2 * (-1.0 / 960.0 + t2 / 50400.0));
  return (t2 * std::cos(t) - 2.0 * t * std::sin(t) + 2.0 * (1.0 - std::cos(t))) / (t2 * t2);
}
//! d^2/dt^2 [sin(t)/t].
inline double d2sinc(double t) {
  const double t2 = t * t;
  if (std::abs(t) < 0.05) return -1.0 / 3.0 + t2 * (1.0 / 10.0 + t2 * (-1.0 / 168.0 + t2 / 6480.0));
  return (-t2 * std::sin(t) - 2.0 * t * std::cos(t) + 2.0 * std::sin(t)) / (t2 * t);
}

//! The chain's normalised serial measure b = -n . u (n: unit normal of the reach surface, as the Newton solver's
//! B), written in w so it is smooth at theta = 0, and its gradient with respect to w.
inline double serial_measure(const CdrParams& p, const Chain& c, const Vec2& w, Eigen::RowVector2d* grad = nullptr) {
  const double L = p.joint_length, D = p.tube_length, t = w.norm();
  const double g = 2 * L * arc::dsinc_over_t(t) - D * arc::sinc(t);          // h'(t) / t
  const double rho1 = 2 * L * arc::dversinc(t) + D * std::cos(t);            // rho'(t)
  const Vec2 u = c.u.head<2>();
  const double uz = c.u.z(), wu = w.dot(u);
  const double N = g * wu + rho1 * uz, Dn = std::sqrt(g * g * t * t + rho1 * rho1);
  const double b = -N / Dn;
  if (grad) {
    const double g1 = 2 * L * ddsinc_over_t_over_t(t) - D * arc::dsinc_over_t(t);  // g'(t) / t
    const double rho2 = 2 * L * d2versinc_over_t(t) - D * arc::sinc(t);            // rho''(t) / t
    const double h2 = 2 * L * d2sinc(t) - D * std::cos(t);                         // h''(t)
    const Eigen::RowVector2d dN = g * u.transpose() + (g1 * wu + rho2 * uz) * w.transpose();
    const Eigen::RowVector2d dD = (g * h2 + rho1 * rho2) / Dn * w.transpose();
    *grad = -dN / Dn + N / (Dn * Dn) * dD;
  }
  return b;
}

}  // namespace contimo::cdr
