#include "actuator_map.hpp"

#include <cmath>

namespace contimo {
namespace {

double signed_root(double x, double n) { return std::copysign(std::pow(std::abs(x), 1.0 / n), x); }

}  // namespace

ActuatorMap::ActuatorMap(const PlanarActuator& actuator, double segment_length)
    : a_(actuator), gain_(1.0 / (actuator.tendon_offset * segment_length)) {}

double ActuatorMap::kappa(double dl) const {
  if (a_.model == PlanarActuator::Model::linear) return gain_ * dl;
  const auto& k = a_.coefficients;
  return k[0] + k[1] * dl + k[2] * signed_root(dl, 2) + k[3] * std::cbrt(dl) + k[4] * signed_root(dl, 4);
}

double ActuatorMap::dkappa(double dl) const {
  if (a_.model == PlanarActuator::Model::linear) return gain_;
  const auto& k = a_.coefficients;
  const double x = std::max(std::abs(dl), 1e-12);
  return k[1] + k[2] * 0.5 * std::pow(x, -0.5) + k[3] / 3.0 * std::pow(x, -2.0 / 3.0) + k[4] * 0.25 * std::pow(x, -0.75);
}

bool ActuatorMap::displacement(double kappa_target, double& dl) const {
  if (a_.model == PlanarActuator::Model::linear) {
    dl = kappa_target / gain_;
    return true;
  }
  const double span = a_.max - a_.min;
  double lo = a_.min - span, hi = a_.max + span;
  double flo = kappa(lo) - kappa_target, fhi = kappa(hi) - kappa_target;
  if (flo > 0.0 || fhi < 0.0) return false;
  // Safeguarded Newton: the root terms make the slope unbounded at dl = 0, where bisection takes over.
  double x = 0.5 * (lo + hi);
  for (int it = 0; it < 200; ++it) {
    const double f = kappa(x) - kappa_target;
    if (f == 0.0) break;
    if (f < 0.0) lo = x; else hi = x;
    double next = x - f / dkappa(x);
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    if (std::abs(next - x) <= 1e-17 + 1e-15 * std::abs(x)) {
      x = next;
      break;
    }
    x = next;
  }
  dl = x;
  return true;
}

bool ActuatorMap::increasing() const {
  constexpr int kSamples = 2000;
  double prev = kappa(a_.min);
  for (int i = 1; i <= kSamples; ++i) {
    const double k = kappa(a_.min + (a_.max - a_.min) * i / kSamples);
    if (!(k > prev)) return false;
    prev = k;
  }
  return true;
}

}  // namespace contimo
