// Path geometry: lines, arcs, actuator moves and the composite shapes built from them.
#include <cmath>

#include "contimo/trajectory.hpp"

namespace contimo {

Segment line(const Vec3& from, const Vec3& to) {
  Segment s;
  s.kind = Segment::Kind::line;
  s.start = from;
  s.end = to;
  return s;
}

Segment arc(const Eigen::Vector2d& centre, double radius, double start_angle, double sweep, double third_from,
            double third_to) {
  Segment s;
  s.kind = Segment::Kind::arc;
  s.centre = centre;
  s.radius = radius;
  s.start_angle = start_angle;
  s.sweep = sweep;
  s.start = Vec3(centre.x() + radius * std::cos(start_angle), centre.y() + radius * std::sin(start_angle), third_from);
  s.end = Vec3(centre.x() + radius * std::cos(start_angle + sweep), centre.y() + radius * std::sin(start_angle + sweep),
               third_to);
  return s;
}

Segment actuator_move(const Vec3& from, const Vec3& to) {
  Segment s = line(from, to);
  s.kind = Segment::Kind::actuator;
  return s;
}

std::vector<Segment> rectangle(const Vec3& c, double w, double h) {
  const Vec3 a = c, b = c + Vec3(w, 0, 0), d = c + Vec3(w, h, 0), e = c + Vec3(0, h, 0);
  return {line(a, b), line(b, d), line(d, e), line(e, a)};
}

std::vector<Segment> polyline(const std::vector<Vec3>& points) {
  std::vector<Segment> out;
  for (std::size_t i = 1; i < points.size(); ++i) out.push_back(line(points[i - 1], points[i]));
  return out;
}

std::vector<Segment> pick_and_place(const Vec3& pick, const Vec3& place, double lift, double dwell_pick,
                                    double dwell_place) {
  const Vec3 up(0.0, 0.0, lift);
  // A zero-length first segment carries the dwell at the pick pose.
  std::vector<Segment> out{line(pick, pick), line(pick, pick + up), line(pick + up, place + up), line(place + up, place)};
  out.front().dwell_after = dwell_pick;
  out.back().dwell_after = dwell_place;
  return out;
}

Vec3 Segment::at(double u) const {
  if (u >= 1.0) return end;  // exactly, whatever rounding the interpolation would add
  if (kind != Kind::arc) return start + u * (end - start);
  const double a = start_angle + u * sweep;
  return Vec3(centre.x() + radius * std::cos(a), centre.y() + radius * std::sin(a), start.z() + u * (end.z() - start.z()));
}

Vec3 Segment::derivative(double u) const {
  if (kind != Kind::arc) return end - start;
  const double a = start_angle + u * sweep;
  return Vec3(-radius * sweep * std::sin(a), radius * sweep * std::cos(a), end.z() - start.z());
}

}  // namespace contimo
