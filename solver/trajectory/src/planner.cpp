// Sampling and checking a motion: profile -> pose -> warm-started IK -> limit and singularity checks.
#include <cmath>
#include <sstream>

#include "contimo/trajectory.hpp"
#if CONTIMO_PLAN_INTERFERENCE
#include "contimo/constrained_ik.hpp"  // structural_interference (workspace library, no Ipopt)
#endif

namespace contimo {
namespace {

// One timed piece of the motion: a profile over a stretch of path, then an optional dwell.
struct Phase {
  double t0 = 0.0;           // start time [s]
  Trapezoid profile;
  double dwell = 0.0;        // rest after the profile [s]
  int first = 0, last = 0;   // segments covered (continuous linking covers them all)
};

struct PathMetric {
  double rotation_radius;  // planar: metres per radian of phi; CDR: z is metric already (1)
  bool planar;
  double norm(const Vec3& d) const {
    return planar ? std::sqrt(d.x() * d.x() + d.y() * d.y() + std::pow(rotation_radius * d.z(), 2)) : d.norm();
  }
};

double segment_length(const Segment& s, const PathMetric& m) {
  if (s.kind == Segment::Kind::actuator) return (s.end - s.start).cwiseAbs().maxCoeff();  // the slowest actuator
  return m.norm(s.derivative(0.0));  // constant along lines and arcs
}

CheckKind kind_of(LimitKind k) {
  switch (k) {
    case LimitKind::actuation: return CheckKind::actuation_limit;
    case LimitKind::bending: return CheckKind::bending_limit;
    case LimitKind::passive_joint: return CheckKind::passive_joint_limit;
    case LimitKind::none: break;
  }
  return CheckKind::actuation_limit;
}

Status status_of(CheckKind k) {
  switch (k) {
    case CheckKind::none: return Status::ok;
    case CheckKind::invalid_spec: return Status::invalid_request;
    case CheckKind::unreachable: return Status::unreachable;
    case CheckKind::singular:
    case CheckKind::singularity_crossing: return Status::singular;
    case CheckKind::not_converged: return Status::not_converged;
    default: return Status::limit_violation;
  }
}

Trajectory refuse(CheckKind kind, std::string message) {
  Trajectory t;
  t.status = status_of(kind);
  t.failure = kind;
  t.message = std::move(message);
  return t;
}

bool finite(const Vec3& v) { return v.allFinite(); }

// The CDR's structural interferences at a solved sample, as a sentence (empty when clear or when the robot file
// turns them off). The IK does not see them, so the plan must.
std::string interference_at(const RobotModel& robot, const Solution& sol) {
#if CONTIMO_PLAN_INTERFERENCE
  return structural_interference(robot, sol).message();
#else
  (void)robot;
  (void)sol;
  return {};
#endif
}

}  // namespace

const char* to_string(CheckKind k) {
  switch (k) {
    case CheckKind::none: return "none";
    case CheckKind::invalid_spec: return "invalid_spec";
    case CheckKind::unreachable: return "unreachable";
    case CheckKind::actuation_limit: return "actuation_limit";
    case CheckKind::bending_limit: return "bending_limit";
    case CheckKind::passive_joint_limit: return "passive_joint_limit";
    case CheckKind::actuator_velocity: return "actuator_velocity";
    case CheckKind::singular: return "singular";
    case CheckKind::singularity_crossing: return "singularity_crossing";
    case CheckKind::not_converged: return "not_converged";
    case CheckKind::interference: return "interference";
  }
  return "unknown";
}

Trajectory plan_trajectory(const RobotModel& robot, const MotionSpec& spec) {
  // --- validate the spec ---------------------------------------------------------------------------------------
  if (spec.model == MotionModel::kinetostatic)  // see MotionModel: never plan a loaded motion without its load
    return refuse(CheckKind::invalid_spec, "the motion spec asks for the kinetostatic model: plan it with "
                                           "plan_loaded_trajectory (contimo/loaded_robot_model.hpp)");
  if (spec.segments.empty()) return refuse(CheckKind::invalid_spec, "the motion has no segments");
  if (!(std::isfinite(spec.cycle_time) && spec.cycle_time >= 1e-4 && spec.cycle_time <= 1.0))
    return refuse(CheckKind::invalid_spec, "cycle_time must lie in [1e-4, 1] s");
  if (!make_trapezoid(0.0, spec.v_max, spec.a_max, spec.d_max))
    return refuse(CheckKind::invalid_spec, "v_max, a_max (and d_max if given) must be positive and finite");
  const bool planar = robot.type() == RobotType::planar;
  const double rot = spec.rotation_radius.value_or(planar ? robot.description().planar().mean(&PlanarChain::joint_radius) : 1.0);
  if (!(std::isfinite(rot) && rot > 0.0)) return refuse(CheckKind::invalid_spec, "rotation_radius must be positive");
  const PathMetric metric{rot, planar};
  bool has_actuator = false;
  for (std::size_t i = 0; i < spec.segments.size(); ++i) {
    const Segment& s = spec.segments[i];
    const std::string where = "segment " + std::to_string(i + 1) + ": ";
    if (!finite(s.start) || !finite(s.end) || !s.centre.allFinite() || !std::isfinite(s.radius) ||
        !std::isfinite(s.sweep) || !std::isfinite(s.start_angle) || !std::isfinite(s.dwell_after))
      return refuse(CheckKind::invalid_spec, where + "has a NaN or infinite value");
    if (s.kind == Segment::Kind::arc && !(s.radius > 0.0)) return refuse(CheckKind::invalid_spec, where + "arc radius must be positive");
    if (s.dwell_after < 0.0 || s.dwell_after > 3600.0) return refuse(CheckKind::invalid_spec, where + "dwell must lie in [0, 3600] s");
    has_actuator = has_actuator || s.kind == Segment::Kind::actuator;
  }
  if (has_actuator && spec.linking == Linking::continuous)
    return refuse(CheckKind::invalid_spec, "actuator-space moves are linked rest-to-rest only");
  if (spec.actuator_velocity_limit && !(spec.actuator_velocity_limit->minCoeff() > 0.0 && finite(*spec.actuator_velocity_limit)))
    return refuse(CheckKind::invalid_spec, "actuator_velocity_limit must be positive and finite");

  // --- timing: one phase per segment (rest-to-rest) or one for the whole path (continuous) ----------------------
  std::vector<double> lengths, cumulative{0.0};
  for (const Segment& s : spec.segments) {
    lengths.push_back(segment_length(s, metric));
    cumulative.push_back(cumulative.back() + lengths.back());
  }
  // A finite spec can still overflow its length (a sweep of 1e300 turns): no profile exists for it.
  if (!std::isfinite(cumulative.back()))
    return refuse(CheckKind::invalid_spec, "the path length overflows (a sweep or a coordinate is too large)");
  std::vector<Phase> phases;
  double t = 0.0;
  if (spec.linking == Linking::continuous) {
    Phase p{t, *make_trapezoid(cumulative.back(), spec.v_max, spec.a_max, spec.d_max), spec.segments.back().dwell_after,
            0, static_cast<int>(spec.segments.size()) - 1};
    phases.push_back(p);
    t += p.profile.duration() + p.dwell;
  } else {
    for (std::size_t i = 0; i < spec.segments.size(); ++i) {
      Phase p{t, *make_trapezoid(lengths[i], spec.v_max, spec.a_max, spec.d_max), spec.segments[i].dwell_after,
              static_cast<int>(i), static_cast<int>(i)};
      phases.push_back(p);
      t += p.profile.duration() + p.dwell;
    }
  }
  const double duration = t;
  // Checked before the cast: a spec off the wire can ask for 1e300 s, which no size_t holds (UB to convert).
  const double whole_cycles = std::floor(duration / spec.cycle_time + 1e-9);
  if (!std::isfinite(whole_cycles) || whole_cycles >= static_cast<double>(spec.max_samples)) {
    std::ostringstream m;
    m << "the motion needs about " << whole_cycles + 1 << " samples, more than the limit of " << spec.max_samples
      << ": lengthen cycle_time or shorten the path";
    return refuse(CheckKind::invalid_spec, m.str());
  }
  const auto cycles = static_cast<std::size_t>(whole_cycles);
  const std::size_t count = cycles + 1 + (cycles * spec.cycle_time < duration - 1e-12 ? 1 : 0);
  if (count > spec.max_samples)
    return refuse(CheckKind::invalid_spec, "the motion needs " + std::to_string(count) + " samples, more than the limit of " +
                                               std::to_string(spec.max_samples) + ": lengthen cycle_time or shorten the path");

  Trajectory out;
  out.duration = duration;
  out.length = cumulative.back();
  out.samples.reserve(count);
  std::optional<Vec3> seed = spec.seed;
  std::optional<Vec3> pose_seed;
  std::size_t phase = 0;
  for (std::size_t k = 0; k < count; ++k) {
    TrajectorySample smp;
    smp.t = k == count - 1 ? duration : std::min(static_cast<double>(k) * spec.cycle_time, duration);  // exact end
    while (phase + 1 < phases.size() && smp.t >= phases[phase + 1].t0) ++phase;
    const Phase& ph = phases[phase];
    const Trapezoid::State st = ph.profile.at(smp.t - ph.t0);
    // Which segment along this phase's stretch of path, and how far into it.
    const double s_abs = cumulative[static_cast<std::size_t>(ph.first)] + st.s;
    int seg = ph.first;
    while (seg < ph.last && s_abs >= cumulative[static_cast<std::size_t>(seg + 1)]) ++seg;
    if (k == count - 1) seg = static_cast<int>(spec.segments.size()) - 1;
    const double len = lengths[static_cast<std::size_t>(seg)];
    double u = len > 0.0 ? std::clamp((s_abs - cumulative[static_cast<std::size_t>(seg)]) / len, 0.0, 1.0) : 1.0;
    if (k == count - 1) u = 1.0;  // the last sample is the path's end, not its rounded approximation
    const Segment& g = spec.segments[static_cast<std::size_t>(seg)];
    smp.segment = seg;
    smp.s = s_abs;
    smp.v = st.v;
    smp.a = st.a;

    Solution sol;
    if (g.kind == Segment::Kind::actuator) {
      sol = robot.fk(FkRequest{g.at(u), FkInput::actuation, pose_seed});
      smp.actuation_velocity = len > 0.0 ? Vec3(g.derivative(u) / len * st.v) : Vec3::Zero();
    } else {
      sol = robot.ik(IkRequest{g.at(u), seed});
      const Vec3 pose_rate = len > 0.0 ? Vec3(g.derivative(u) / len * st.v) : Vec3::Zero();
      smp.actuation_velocity = sol.inverse_jacobian * pose_rate;
    }
    smp.pose = g.kind == Segment::Kind::actuator ? sol.pose : g.at(u);
    smp.actuation = sol.actuation;
    smp.bending_angle = sol.bending_angle;
    smp.singularity = std::min(sol.singularity.inverse_condition_a, sol.singularity.min_b);
    smp.det_a_sign = sol.singularity.det_a_sign;
    smp.det_b_sign = sol.singularity.det_b_sign;

    // --- checks: the first violation refuses the whole motion ----------------------------------------------------
    CheckKind fail = CheckKind::none;
    std::string why;
    if (sol.status == Status::unreachable) {
      fail = CheckKind::unreachable;
      why = sol.message;
    } else if (sol.status == Status::limit_violation) {
      fail = kind_of(sol.limit.kind);
      why = sol.message;
    } else if (sol.status != Status::ok) {
      fail = CheckKind::not_converged;
      why = sol.message;
    } else if (std::string hit = interference_at(robot, sol); !hit.empty()) {
      fail = CheckKind::interference;
      why = std::move(hit);
    } else if (sol.singularity.near_singular) {
      fail = CheckKind::singular;
      std::ostringstream m;
      m << "singularity measure " << smp.singularity << " is below the robot's threshold "
        << robot.description().solver.singularity_threshold;
      why = m.str();
    } else if (!out.samples.empty() && (smp.det_a_sign != out.samples.back().det_a_sign ||
                                         smp.det_b_sign != out.samples.back().det_b_sign)) {
      fail = CheckKind::singularity_crossing;
      why = smp.det_a_sign != out.samples.back().det_a_sign
                ? "det A changes sign since the previous sample: the path crosses a parallel singularity"
                : "det B changes sign since the previous sample: the path crosses a serial singularity";
    } else if (spec.actuator_velocity_limit) {
      for (int i = 0; i < 3; ++i)
        if (std::abs(smp.actuation_velocity(i)) > (*spec.actuator_velocity_limit)(i) * (1.0 + 1e-12)) {
          fail = CheckKind::actuator_velocity;
          std::ostringstream m;
          m << "actuator " << i + 1 << " would move at " << std::abs(smp.actuation_velocity(i)) << " per s, above its limit "
            << (*spec.actuator_velocity_limit)(i);
          why = m.str();
          break;
        }
    }
    if (fail != CheckKind::none) {
      Trajectory bad = refuse(fail, "");
      std::ostringstream m;
      m.precision(6);
      m << to_string(fail) << " at sample " << k << " (t = " << smp.t << " s, pose " << smp.pose.x() << ", "
        << smp.pose.y() << ", " << smp.pose.z() << ", segment " << seg + 1 << "): " << why;
      bad.message = m.str();
      bad.failed_sample = static_cast<int>(k);
      bad.failed_time = smp.t;
      bad.failed_pose = smp.pose;
      bad.duration = duration;
      bad.length = out.length;
      return bad;
    }
    seed = sol.actuation;  // warm start: the branch stays continuous along the path
    pose_seed = sol.pose;
    out.samples.push_back(smp);
  }
  out.status = Status::ok;
  return out;
}

}  // namespace contimo
