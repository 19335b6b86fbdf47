// Trapezoidal velocity profile in closed form.
#include <cmath>

#include "contimo/trajectory.hpp"

namespace contimo {

std::optional<Trapezoid> make_trapezoid(double distance, double v_max, double a_max, std::optional<double> d_max) {
  const double d = d_max.value_or(a_max);
  auto usable = [](double x) { return std::isfinite(x) && x > 0.0; };
  if (!usable(v_max) || !usable(a_max) || !usable(d) || !std::isfinite(distance) || distance < 0.0) return std::nullopt;
  Trapezoid p;
  p.distance = distance;
  p.accel = a_max;
  p.decel = d;
  if (distance == 0.0) return p;
  // Reaching v_max and stopping again takes v^2/(2a) + v^2/(2d); shorter moves peak lower (triangle).
  const double ramps = v_max * v_max * (0.5 / a_max + 0.5 / d);
  if (ramps <= distance) {
    p.v_peak = v_max;
    p.t_cruise = (distance - ramps) / v_max;
  } else {
    p.v_peak = std::sqrt(2.0 * distance * a_max * d / (a_max + d));
  }
  p.t_accel = p.v_peak / a_max;
  p.t_decel = p.v_peak / d;
  return p;
}

Trapezoid::State Trapezoid::at(double t) const {
  if (!(t > 0.0)) return {0.0, 0.0, distance > 0.0 ? accel : 0.0};
  const double t1 = t_accel, t2 = t_accel + t_cruise, t3 = duration();
  if (t >= t3) return {distance, 0.0, 0.0};
  if (t < t1) return {0.5 * accel * t * t, accel * t, accel};
  const double s1 = 0.5 * v_peak * t_accel;
  if (t < t2) return {s1 + v_peak * (t - t1), v_peak, 0.0};
  // Deceleration measured back from the end, so the end is reached exactly.
  const double r = t3 - t;
  return {distance - 0.5 * decel * r * r, decel * r, -decel};
}

}  // namespace contimo
