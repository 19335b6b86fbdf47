#pragma once
// Shared helpers for the solver and calibration tests: shipped robots, seeded sampling, property-test counts.

#include <cstdlib>
#include <memory>
#include <random>
#include <string>

#include <gmock/gmock.h>

#include "contimo/robot_model.hpp"

namespace contimo::test {

inline std::string robot_path(const std::string& name) { return std::string(CONTIMO_SOURCE_ROBOT_DIR) + "/" + name + ".json"; }
inline std::unique_ptr<RobotModel> shipped(const std::string& name) { return make_model(load_robot_file(robot_path(name))); }

//! Property-test case count: CONTIMO_PROPERTY_COUNT overrides the default (CI can run millions).
inline int property_count(int fallback = 2000) {
  const char* env = std::getenv("CONTIMO_PROPERTY_COUNT");
  return env && *env ? std::max(1, std::atoi(env)) : fallback;
}
//! Fixed seed, overridable with CONTIMO_PROPERTY_SEED to explore; failures print the seed in use.
inline unsigned long long property_seed() {
  const char* env = std::getenv("CONTIMO_PROPERTY_SEED");
  return env && *env ? std::strtoull(env, nullptr, 10) : 20261212ULL;
}

//! A uniformly random actuation within the robot's limits.
inline Vec3 random_actuation(const RobotModel& m, std::mt19937_64& rng) {
  double lo, hi;
  if (m.type() == RobotType::cdr) {
    lo = m.description().cdr().q_min;
    hi = m.description().cdr().q_max;
  } else {
    lo = m.description().planar().actuator.min;
    hi = m.description().planar().actuator.max;
  }
  std::uniform_real_distribution<double> u(lo, hi);
  return Vec3(u(rng), u(rng), u(rng));
}

//! The last pose along `inside + s dir`, s in [0, s_max], where IK still finds a root (bisection to 1e-18 m):
//! a point of the workspace boundary, where two roots of a chain merge.
inline Vec3 workspace_edge(const RobotModel& m, const Vec3& inside, const Vec3& dir, double s_max) {
  double lo = 0.0, hi = s_max;
  for (int it = 0; it < 60; ++it) {
    const double mid = 0.5 * (lo + hi);
    (m.ik(IkRequest{inside + mid * dir, std::nullopt}).status == Status::unreachable ? hi : lo) = mid;
  }
  return inside + lo * dir;
}

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;

}  // namespace contimo::test
