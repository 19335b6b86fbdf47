#include "svg_plot.hpp"

#include "svg_panel.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <sstream>

namespace contimo::cli {
namespace {

using svg::escape;
using svg::num;
using svg::Panel;

// Enough points of the geometric path to draw it (also when planning was refused).
std::vector<Vec3> path_points(const MotionSpec& spec) {
  std::vector<Vec3> pts;
  for (const Segment& s : spec.segments)
    for (int k = 0; k <= 64; ++k) pts.push_back(s.at(k / 64.0));
  return pts;
}

}  // namespace

std::string trajectory_svg(const std::string& title, const MotionSpec& spec, const Trajectory& tr) {
  std::ostringstream o;
  const double W = 980, H = 640;
  o << "<svg xmlns='http://www.w3.org/2000/svg' width='" << W << "' height='" << H << "' font-family='sans-serif'>\n";
  o << "<rect width='100%' height='100%' fill='white'/>\n";
  o << "<text x='20' y='24' font-size='15' font-weight='bold'>" << escape(title) << "</text>\n";
  o << "<text x='20' y='42' font-size='12'>" << escape(std::string(to_string(tr.status)) + (tr.message.empty() ? "" : ": " + tr.message))
    << "</text>\n";

  // Path from above, equal scales on x and y.
  const std::vector<Vec3> pts = path_points(spec);
  double xmin = 1e300, xmax = -1e300, ymin = 1e300, ymax = -1e300;
  for (const Vec3& p : pts) {
    xmin = std::min(xmin, p.x()); xmax = std::max(xmax, p.x());
    ymin = std::min(ymin, p.y()); ymax = std::max(ymax, p.y());
  }
  const double span = std::max({xmax - xmin, ymax - ymin, 1e-3}) * 1.1, cx = 0.5 * (xmin + xmax), cy = 0.5 * (ymin + ymax);
  Panel path(o, {70, 80, 360, 360}, cx - span / 2, cx + span / 2, cy - span / 2, cy + span / 2);
  path.frame("path seen from above", "x [m]", "y [m]");
  std::vector<std::pair<double, double>> xy;
  for (const Vec3& p : pts) xy.emplace_back(p.x(), p.y());
  path.line(xy, "#999");
  std::vector<std::pair<double, double>> sampled;
  for (const auto& s : tr.samples) sampled.emplace_back(s.pose.x(), s.pose.y());
  if (!sampled.empty()) path.line(sampled, "#1f5fbf");
  if (tr.failed_sample >= 0) path.marker(tr.failed_pose.x(), tr.failed_pose.y(), to_string(tr.failure));

  // Position, velocity, acceleration along the path over time.
  const double T = std::max(tr.duration, 1e-6), dmax = spec.d_max.value_or(spec.a_max);
  auto series = [&](const std::function<double(const TrajectorySample&)>& f) {
    std::vector<std::pair<double, double>> out;
    for (const auto& s : tr.samples) out.emplace_back(s.t, f(s));
    return out;
  };
  Panel pos(o, {540, 80, 400, 130}, 0.0, T, 0.0, std::max(tr.length, 1e-6) * 1.05);
  pos.frame("position along the path", "t [s]", "s [m]");
  pos.line(series([](const TrajectorySample& s) { return s.s; }), "#1f5fbf");
  Panel vel(o, {540, 270, 400, 130}, 0.0, T, 0.0, spec.v_max * 1.2);
  vel.frame("velocity", "t [s]", "v [m/s]");
  vel.limit(spec.v_max, "v_max " + num(spec.v_max));
  vel.line(series([](const TrajectorySample& s) { return s.v; }), "#1f5fbf");
  Panel acc(o, {540, 460, 400, 130}, 0.0, T, -dmax * 1.2, spec.a_max * 1.2);
  acc.frame("acceleration", "t [s]", "a [m/s^2]");
  acc.limit(spec.a_max, "a_max " + num(spec.a_max));
  acc.limit(-dmax, "-d_max " + num(dmax));
  acc.line(series([](const TrajectorySample& s) { return s.a; }), "#1f5fbf");
  o << "</svg>\n";
  return o.str();
}

}  // namespace contimo::cli
