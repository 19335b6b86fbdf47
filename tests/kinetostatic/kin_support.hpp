#pragma once
// Helpers of the kinetostatic tests: the shipped CDR, the CDR paper's evaluation targets, loads.
#include <cmath>
#include <vector>

#include "contimo_test/robots.hpp"
#include "contimo/kinetostatic.hpp"

namespace contimo::test {

inline RobotDescription cdr_description() { return load_robot_file(robot_path("cdr")); }

//! CDR paper §4.2: circles C1 (150 mm, z -175), C2 (300, -175), C3 (150, -225), C4 (300, -225), every
//! 15 deg, first and last point coinciding: 4 x 25 = 100 targets.
inline std::vector<Vec3> evaluation_targets() {
  std::vector<Vec3> out;
  for (const auto& c : {std::pair<double, double>{0.150, -0.175}, {0.300, -0.175}, {0.150, -0.225}, {0.300, -0.225}})
    for (int k = 0; k <= 24; ++k)
      out.emplace_back(0.5 * c.first * std::cos(15.0 * k * kDeg), 0.5 * c.first * std::sin(15.0 * k * kDeg), c.second);
  return out;
}

//! A 1 kg payload hanging from the platform (plus gravity on the robot itself).
inline Load kilogram() {
  Load l;
  l.force = Vec3(0.0, 0.0, -9.81);
  return l;
}

}  // namespace contimo::test
