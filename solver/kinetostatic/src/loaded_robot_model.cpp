// The kinetostatic model under a fixed load as a RobotModel, and plans under a constant payload.
#include "contimo/loaded_robot_model.hpp"

#include <cmath>

namespace contimo {
namespace {

Trajectory refused(std::string message) {
  Trajectory t;
  t.status = Status::invalid_request;
  t.failure = CheckKind::invalid_spec;
  t.message = std::move(message);
  return t;
}

}  // namespace

LoadedRobotModel::LoadedRobotModel(const KinetostaticModel& model, Load load)
    : RobotModel(model.description()), model_(model), load_(std::move(load)), cc_(make_model(model.description())) {}

LoadedRobotModel::~LoadedRobotModel() = default;

void LoadedRobotModel::do_ik(const IkRequest& request, Solution& out) const {
  KinetostaticIkRequest r;
  r.target = request.target;
  r.load = load_;
  r.warm_start = warm_;
  finish(model_.ik(r), out);
}

void LoadedRobotModel::do_fk(const FkRequest& request, Solution& out) const {
  KinetostaticFkRequest r;
  r.actuation = request.input;
  r.load = load_;
  r.warm_start = warm_;
  finish(model_.fk(r), out);
}

void LoadedRobotModel::finish(const KinetostaticResult& r, Solution& out) const {
  out.status = r.status;
  out.message = r.message;
  out.pose = r.pose;
  out.actuation = r.actuation;
  out.bending_angle = r.bending_angle;
  out.bending_plane = r.bending_plane;
  out.jacobian = r.jacobian;
  out.inverse_jacobian = r.inverse_jacobian;
  out.iterations = r.iterations;
  out.residual = r.residual.position;
  out.limit = r.limit;
  out.seed_source = r.seed_source;
  out.roots_per_chain = {1, 1, 1};
  // A converged state (ok, or a limit outside the range) is the next sample's warm start; the path is continuous.
  if (r.status == Status::ok || r.status == Status::limit_violation) warm_ = r.state;
  if (r.status != Status::ok && r.status != Status::limit_violation) return;
  // Singularity measures: the cc geometry at the same platform position (see the header for why).
  Solution cc = cc_->ik(IkRequest{r.pose, r.actuation});
  if (cc.status != Status::ok && cc.status != Status::limit_violation)
    cc = cc_->fk(FkRequest{r.actuation, FkInput::actuation, r.pose});
  if (cc.status == Status::ok || cc.status == Status::limit_violation) {
    out.a = cc.a;
    out.b = cc.b;
    out.singularity = cc.singularity;
  } else {
    out.singularity = Singularity{};
    out.singularity.near_singular = true;  // no geometric measure: refuse rather than pass it off as regular
  }
}

Load to_load(const MotionLoad& l) {
  Load load;
  load.gravity = l.gravity;
  load.gravity_direction = l.gravity_direction;
  load.force = l.force;
  load.moment = l.moment;
  return load;
}

Trajectory plan_loaded_trajectory(const KinetostaticModel& model, const MotionSpec& spec) {
  if (model.description().type != RobotType::cdr)
    return refused("the kinetostatic model is defined for the CDR only; robot '" + model.description().name +
                   "' is " + to_string(model.description().type));
  const MotionLoad& l = spec.load;
  if (!l.force.allFinite() || !l.moment.allFinite()) return refused("the load's force and moment must be finite");
  if (l.gravity_direction && !(std::abs(l.gravity_direction->norm() - 1.0) <= 1e-6))
    return refused("the load's gravity direction must be a unit vector");
  const LoadedRobotModel loaded(model, to_load(l));  // one per plan: it carries the warm start along the path
  MotionSpec cc_spec = spec;
  // plan_trajectory refuses kinetostatic specs (MotionModel); the robot model given here is the loaded one.
  cc_spec.model = MotionModel::constant_curvature;
  return plan_trajectory(loaded, cc_spec);
}

Trajectory plan_with_model(const RobotModel& cc, const KinetostaticModel& kinetostatic, const MotionSpec& spec) {
  return spec.model == MotionModel::kinetostatic ? plan_loaded_trajectory(kinetostatic, spec)
                                                 : plan_trajectory(cc, spec);
}

}  // namespace contimo
