#include "svg_plot.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <sstream>

namespace contimo::cli {
namespace {

struct Box {
  double x, y, w, h;  // panel position in the picture [px]
};

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g", v);
  return buf;
}

std::string escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '<') out += "&lt;";
    else if (c == '>') out += "&gt;";
    else if (c == '&') out += "&amp;";
    else out += c;
  }
  return out;
}

// One panel: axes, a polyline of (x, y) points scaled into the box, optional dashed limit lines.
class Panel {
 public:
  Panel(std::ostringstream& o, Box b, double x0, double x1, double y0, double y1)
      : o_(o), b_(b), x0_(x0), x1_(x1 > x0 ? x1 : x0 + 1.0), y0_(y0), y1_(y1 > y0 ? y1 : y0 + 1.0) {}
  double px(double x) const { return b_.x + (x - x0_) / (x1_ - x0_) * b_.w; }
  double py(double y) const { return b_.y + b_.h - (y - y0_) / (y1_ - y0_) * b_.h; }
  void frame(const std::string& title, const std::string& xlabel, const std::string& ylabel) {
    o_ << "<rect x='" << b_.x << "' y='" << b_.y << "' width='" << b_.w << "' height='" << b_.h
       << "' fill='none' stroke='#888'/>\n";
    o_ << "<text x='" << b_.x << "' y='" << b_.y - 6 << "' font-size='13'>" << escape(title) << "</text>\n";
    o_ << "<text x='" << b_.x + b_.w / 2 << "' y='" << b_.y + b_.h + 28 << "' font-size='11' text-anchor='middle'>"
       << escape(xlabel) << "</text>\n";
    o_ << "<text x='" << b_.x - 44 << "' y='" << b_.y + b_.h / 2 << "' font-size='11' transform='rotate(-90 "
       << b_.x - 44 << " " << b_.y + b_.h / 2 << ")' text-anchor='middle'>" << escape(ylabel) << "</text>\n";
    for (int i = 0; i <= 4; ++i) {
      const double xv = x0_ + (x1_ - x0_) * i / 4, yv = y0_ + (y1_ - y0_) * i / 4;
      o_ << "<text x='" << px(xv) << "' y='" << b_.y + b_.h + 14 << "' font-size='10' text-anchor='middle'>" << num(xv)
         << "</text>\n";
      o_ << "<text x='" << b_.x - 4 << "' y='" << py(yv) + 3 << "' font-size='10' text-anchor='end'>" << num(yv)
         << "</text>\n";
    }
  }
  void line(const std::vector<std::pair<double, double>>& pts, const std::string& colour) {
    o_ << "<polyline fill='none' stroke='" << colour << "' stroke-width='1.5' points='";
    for (const auto& p : pts) o_ << px(p.first) << "," << py(p.second) << " ";
    o_ << "'/>\n";
  }
  void limit(double y, const std::string& label) {
    o_ << "<line x1='" << b_.x << "' x2='" << b_.x + b_.w << "' y1='" << py(y) << "' y2='" << py(y)
       << "' stroke='#c00' stroke-dasharray='5,4'/>\n";
    o_ << "<text x='" << b_.x + b_.w - 4 << "' y='" << py(y) - 3 << "' font-size='10' fill='#c00' text-anchor='end'>"
       << escape(label) << "</text>\n";
  }
  void marker(double x, double y, const std::string& label) {
    o_ << "<circle cx='" << px(x) << "' cy='" << py(y) << "' r='5' fill='#c00'/>\n";
    o_ << "<text x='" << px(x) + 8 << "' y='" << py(y) << "' font-size='11' fill='#c00'>" << escape(label) << "</text>\n";
  }

 private:
  std::ostringstream& o_;
  Box b_;
  double x0_, x1_, y0_, y1_;
};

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
