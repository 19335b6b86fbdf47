#include "format.hpp"
#include "text_util.hpp"

#include <cmath>
#include <cstdio>
#include <sstream>

#include "contimo/actuation_function.hpp"

namespace contimo::cli {
namespace {

constexpr double kDeg = 180.0 / 3.14159265358979323846;

bool uniform(const PlanarParams& p, double PlanarChain::*f) {
  return p.chains[1].*f == p.chains[0].*f && p.chains[2].*f == p.chains[0].*f;
}

// One chain value, or the three when they differ.
std::string chain_value(const PlanarParams& p, double PlanarChain::*f, double scale = 1.0, const char* format = "%g") {
  if (uniform(p, f)) return fmt(format, p.chains[0].*f * scale);
  return fmt(format, p.chains[0].*f * scale) + "/" + fmt(format, p.chains[1].*f * scale) + "/" +
         fmt(format, p.chains[2].*f * scale);
}

std::string function_text(const ActuationFunction& f) {
  if (f.function == 0) return "linear (a = " + fmt("%g", f.tendon_offset) + " m)";
  std::string out = "Table I function " + std::to_string(f.function) + ": " + actuation::formula(f.function) + ", k =";
  for (double k : f.coefficients) out += " " + fmt("%.6g", k);
  return out;
}

std::string planar_text(const PlanarParams& p) {
  std::ostringstream o;
  if (p.base_radius) o << "  base radius " << *p.base_radius << " m;";
  else o << "  bases B_i at points;";
  o << " segment l_C " << chain_value(p, &PlanarChain::segment_length) << " m, tip l_CE "
    << chain_value(p, &PlanarChain::tip_extension) << " m, link l_st " << chain_value(p, &PlanarChain::link_length)
    << " m, platform r_p " << chain_value(p, &PlanarChain::joint_radius) << " m\n";
  if (!uniform(p, &PlanarChain::orientation) || !p.base_radius) {
    o << "  chain orientation psi " << chain_value(p, &PlanarChain::orientation, kDeg, "%.3f") << " deg, platform joint angle "
      << chain_value(p, &PlanarChain::joint_angle, kDeg, "%.3f") << " deg\n";
  }
  o << "  bending within +-" << fmt("%.1f", p.max_bending * kDeg) << " deg, passive joints ["
    << fmt("%.1f", p.passive_min * kDeg) << ", " << fmt("%.1f", p.passive_max * kDeg) << "] deg\n";
  o << "  actuation " << (p.actuator.model == PlanarActuator::Model::linear ? "linear" : "regression")
    << ", tendon displacement in [" << p.actuator.min << ", " << p.actuator.max << "] m\n";
  const auto& c = p.chains;
  const bool same = c[1].actuation.function == c[0].actuation.function && c[2].actuation.function == c[0].actuation.function &&
                    c[1].actuation.coefficients == c[0].actuation.coefficients &&
                    c[2].actuation.coefficients == c[0].actuation.coefficients;
  if (p.actuator.model == PlanarActuator::Model::regression || !same)
    for (std::size_t i = 0; i < 3; ++i) o << "  chain " << i + 1 << " map " << function_text(c[i].actuation) << "\n";
  if (p.motor)
    o << "  motors " << p.motor->steps_per_revolution << " steps/rev, min detectable steps "
      << p.motor->min_detectable_steps[0] << " " << p.motor->min_detectable_steps[1] << " "
      << p.motor->min_detectable_steps[2] << ", drum radius r_act " << fmt("%g", c[0].actuation.drum_radius) << "/"
      << fmt("%g", c[1].actuation.drum_radius) << "/" << fmt("%g", c[2].actuation.drum_radius) << " m\n";
  return o.str();
}

std::string calibration_text(const CalibrationRecord& c) {
  std::ostringstream o;
  o << "  calibrated " << c.date << " from " << c.measurements << " (sha256 " << c.sha256 << ")\n";
  if (!c.method.empty()) o << "    method " << c.method << "\n";
  if (c.selected_function) o << "    Table I function " << c.selected_function << ": " << actuation::formula(c.selected_function) << "\n";
  for (const auto& [name, value] : c.residuals) o << "    " << name << " " << fmt("%.6g", value) << "\n";
  return o.str();
}


}  // namespace

std::string solution_text(const std::string& robot, const std::string& command, const Solution& s,
                          double solve_time_us) {
  std::ostringstream o;
  const bool cdr = s.robot == RobotType::cdr;
  o << robot << " " << command << ": " << to_string(s.status);
  if (s.singularity.near_singular && s.status == Status::ok) o << " (near a singularity)";
  o << "\n";
  if (!s.message.empty()) o << "  " << s.message << "\n";
  if (s.status == Status::invalid_request) return o.str();
  if (cdr) {
    o << "  position        " << row(s.pose, "%10.6f") << "  m\n";
    o << "  actuation q     " << row(s.actuation, "%10.6f") << "  m\n";
    o << "  bending angle   " << row(s.bending_angle, "%10.4f", kDeg) << "  deg\n";
    o << "  bending plane   " << row(s.bending_plane, "%10.4f", kDeg) << "  deg\n";
  } else {
    o << "  pose x y phi    " << fmt("%10.6f", s.pose.x()) << "  " << fmt("%10.6f", s.pose.y()) << "  m   "
      << fmt("%.4f", s.pose.z() * kDeg) << " deg\n";
    o << "  tendon dl       " << row(s.actuation, "%10.6f") << "  m\n";
    o << "  curvature       " << row(s.curvature, "%10.4f") << "  1/m\n";
    o << "  bending angle   " << row(s.bending_angle, "%10.4f", kDeg) << "  deg\n";
    o << "  passive at M    " << row(Vec3(s.passive_angles[0], s.passive_angles[1], s.passive_angles[2]), "%10.4f", kDeg)
      << "  deg\n";
    o << "  passive at P    " << row(Vec3(s.passive_angles[3], s.passive_angles[4], s.passive_angles[5]), "%10.4f", kDeg)
      << "  deg\n";
  }
  o << "  singularity     1/cond(A) " << fmt("%.4f", s.singularity.inverse_condition_a) << ", min|B| "
    << fmt("%.4f", s.singularity.min_b) << "\n";
  o << "  solver          roots per chain " << s.roots_per_chain[0] << " " << s.roots_per_chain[1] << " "
    << s.roots_per_chain[2] << ", " << s.iterations << " iterations, residual " << fmt("%.2e", s.residual)
    << " m, seed " << to_string(s.seed_source) << ", " << fmt("%.1f", solve_time_us) << " us\n";
  return o.str();
}

std::string description_text(const RobotDescription& d) {
  std::ostringstream o;
  o << d.name << " (" << to_string(d.type) << "): " << d.title << "\n  file " << d.source << "\n";
  if (d.type == RobotType::cdr) {
    const CdrParams& p = d.cdr();
    o << "  guideway inclination " << fmt("%.2f", p.inclination * kDeg) << " deg, azimuths "
      << fmt("%.1f", p.azimuth[0] * kDeg) << " " << fmt("%.1f", p.azimuth[1] * kDeg) << " "
      << fmt("%.1f", p.azimuth[2] * kDeg) << " deg\n";
    o << "  slider travel q in [" << p.q_min << ", " << p.q_max << "] m\n";
    o << "  joints L " << p.joint_length << " m, max bending " << fmt("%.2f", p.max_bending * kDeg)
      << " deg; tube D " << p.tube_length << " m, diameter " << p.tube_diameter << " m\n";
    o << "  platform attachment radius " << p.attach_radius[0] << " m\n";
  } else {
    o << planar_text(d.planar());
  }
  o << "  singularity threshold " << d.solver.singularity_threshold << "\n";
  if (d.calibration) o << calibration_text(*d.calibration);
  return o.str();
}

}  // namespace contimo::cli
