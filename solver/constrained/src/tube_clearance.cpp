// tube_clearance (declared in constrained_ik.hpp) lives in the Ipopt-free workspace library: the daemon checks
// Newton answers against the interference constraint in-process without linking Ipopt (Ipopt 3.11 is not
// thread-safe, so the daemon does not link it at all: service/FAST-DDS-NOTES.md).
#include <cmath>
#include <cstdio>

#include "cdr_geometry.hpp"
#include "cdr_interference.hpp"
#include "contimo/constrained_ik.hpp"

namespace contimo {

Vec3 tube_clearance(const RobotModel& model, const Solution& s) {
  if (model.type() != RobotType::cdr) return Vec3::Zero();
  const CdrParams& p = model.description().cdr();
  const auto chains = cdr::chains(p);
  std::array<cdr::TubeAxis, 3> axes;
  for (std::size_t i = 0; i < 3; ++i) {
    const auto ii = static_cast<Eigen::Index>(i);
    const cdr::Vec2 w = s.bending_angle(ii) * cdr::Vec2(std::cos(s.bending_plane(ii)), std::sin(s.bending_plane(ii)));
    axes[i] = cdr::tube_axis(p, chains[i], s.actuation(ii), w);
  }
  return Vec3(cdr::tube_clearance(p, axes[0], axes[1]), cdr::tube_clearance(p, axes[0], axes[2]),
              cdr::tube_clearance(p, axes[1], axes[2]));
}

StructuralInterference structural_interference(const RobotModel& model, const Solution& s) {
  StructuralInterference out;
  if (model.type() != RobotType::cdr) return out;
  const CdrParams& p = model.description().cdr();
  if (!p.interference.structural && !p.interference.workspace_box) return out;
  const auto chains = cdr::chains(p);
  std::array<double, 3> q{};
  std::array<cdr::Vec2, 3> w;
  for (std::size_t i = 0; i < 3; ++i) {
    const auto ii = static_cast<Eigen::Index>(i);
    q[i] = s.actuation(ii);
    w[i] = s.bending_angle(ii) * cdr::Vec2(std::cos(s.bending_plane(ii)), std::sin(s.bending_plane(ii)));
  }
  const cdr::InterferenceHit hit = cdr::structural_interference(p, chains, q, w, s.pose);
  out.clearance = hit.clearance;
  if (hit.kind == cdr::InterferenceKind::none) return out;
  out.kind = cdr::to_string(hit.kind);
  out.chain = hit.a + 1;
  out.other = hit.b + 1;
  return out;
}

std::string StructuralInterference::message() const {
  if (!interferes()) return {};
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f mm", -clearance * 1000.0);
  const std::string by = buf;
  if (kind == "outside-workspace-cuboid") return "the platform is " + by + " outside the design cuboid Omega_initial";
  if (kind == "translator-guideway")
    return "translator " + std::to_string(chain) + " comes " + by + " too close to guideway " + std::to_string(other) +
           " (translator-guideway interference)";
  return "translators " + std::to_string(chain) + " and " + std::to_string(other) + " come " + by +
         " too close (translator-translator interference)";
}

}  // namespace contimo
