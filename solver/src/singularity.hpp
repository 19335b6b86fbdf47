#pragma once
// Dimensionless singularity measures shared by both robot families.

#include <Eigen/Eigenvalues>

#include "contimo/types.hpp"

namespace contimo {

//! `a_norm` and `b_norm` are the constraint matrices with rows scaled to unit size by the caller.
inline Singularity measure_singularity(const Mat3& a_norm, const Vec3& b_norm, double threshold) {
  Singularity s;
  Eigen::SelfAdjointEigenSolver<Mat3> eig;
  eig.computeDirect(a_norm.transpose() * a_norm, Eigen::EigenvaluesOnly);
  double lmin = std::max(eig.eigenvalues()(0), 0.0), lmax = eig.eigenvalues()(2);
  s.inverse_condition_a = lmax > 0.0 ? std::sqrt(lmin / lmax) : 0.0;
  s.min_b = b_norm.cwiseAbs().minCoeff();
  double da = a_norm.determinant(), db = b_norm.prod();
  s.det_a_sign = (da > 0) - (da < 0);
  s.det_b_sign = (db > 0) - (db < 0);
  s.near_singular = s.inverse_condition_a < threshold || s.min_b < threshold;
  return s;
}

//! J = -A^-1 B, or zero where A is numerically singular (J is unbounded there; never NaN).
inline Mat3 jacobian_from_constraints(const Mat3& a, const Mat3& b, double inverse_condition_a) {
  if (!(inverse_condition_a > 1e-12)) return Mat3::Zero();
  return -(a.inverse() * b);
}

//! d actuation / d pose = -D^-1 B^-1 A for diagonal B and actuator scale D (d kappa / d actuation; 1 for the
//! CDR), or zero where B is numerically singular (the workspace boundary).
inline Mat3 inverse_jacobian_from_constraints(const Mat3& a, const Vec3& b_diag, const Vec3& d_diag) {
  const Vec3 bd = b_diag.cwiseProduct(d_diag);
  if (!(bd.cwiseAbs().minCoeff() > 1e-300)) return Mat3::Zero();
  return -(bd.cwiseInverse().asDiagonal() * a);
}

}  // namespace contimo
