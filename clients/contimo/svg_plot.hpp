#pragma once
// A trajectory as an SVG picture, written without dependencies: the path seen from above, and position,
// velocity and acceleration along the path over time with their limits drawn.

#include <string>

#include "contimo/trajectory.hpp"

namespace contimo::cli {

std::string trajectory_svg(const std::string& title, const MotionSpec& spec, const Trajectory& trajectory);

}  // namespace contimo::cli
