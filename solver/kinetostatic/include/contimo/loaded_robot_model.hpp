#pragma once
//! Trajectories under a constant payload: a RobotModel whose ik/fk are the kinetostatic model's under one fixed
//! Load, so that plan_trajectory (contimo/trajectory.hpp) samples and checks a loaded motion unchanged.

#include <optional>

#include "contimo/kinetostatic.hpp"
#include "contimo/robot_model.hpp"
#include "contimo/trajectory.hpp"

namespace contimo {

//! ik/fk of a KinetostaticModel under a fixed load, as a RobotModel. Solution fields: pose, actuation, bending
//! angle and plane, jacobian and inverse_jacobian (dP/dq, dq/dP at constant load), iterations, residual (the
//! equilibrium's position residual), limit, seed source; a, b and the singularity measures are the
//! constant-curvature model's at the same platform position (its IK seeded with the loaded actuation; its FK at
//! the loaded actuation if that IK fails; near_singular with zero measures if both fail). Why: type I/II
//! singularities are properties of the parallel mechanism's geometry, the load moves the translators by
//! millimetres, and the robot file's threshold is defined on the cc measures.
//!
//! NOT immutable, unlike other RobotModels: each solve warm-starts from the previous converged solve's shooting
//! state (mutable, inside). Use one instance per plan, from one thread; the KinetostaticModel it refers to is
//! shared and must outlive it. The seeds of IkRequest/FkRequest are not used (the shooting state is the seed).
class LoadedRobotModel final : public RobotModel {
 public:
  LoadedRobotModel(const KinetostaticModel& model, Load load);
  ~LoadedRobotModel() override;

  const Load& load() const { return load_; }
  //! The state the next solve starts from (empty: the constant-curvature cold seed).
  const std::optional<ShootingState>& warm_state() const { return warm_; }

 protected:
  void do_ik(const IkRequest& request, Solution& out) const override;
  void do_fk(const FkRequest& request, Solution& out) const override;
  bool supports(FkInput kind) const override { return kind == FkInput::actuation; }

 private:
  void finish(const KinetostaticResult& r, Solution& out) const;

  const KinetostaticModel& model_;
  Load load_;
  std::unique_ptr<RobotModel> cc_;             // singularity measures (see the class comment)
  mutable std::optional<ShootingState> warm_;  // per plan: see the class comment
};

//! MotionLoad (trajectory.hpp) -> Load.
Load to_load(const MotionLoad& load);

//! Plans `spec` with the kinetostatic model under spec.load (whatever spec.model says): every sample's actuation
//! holds the loaded platform on the path. A planar robot or an invalid load: refused as invalid_spec. Never throws.
Trajectory plan_loaded_trajectory(const KinetostaticModel& model, const MotionSpec& spec);

//! Dispatch on spec.model: plan_trajectory with `cc` for constant curvature, plan_loaded_trajectory with
//! `kinetostatic` otherwise (the helper for callers that serve both, e.g. the daemon's plan handler).
Trajectory plan_with_model(const RobotModel& cc, const KinetostaticModel& kinetostatic, const MotionSpec& spec);

}  // namespace contimo
