// The plan operation on a worker thread: motion spec JSON -> plan_trajectory (constant curvature) or
// plan_loaded_trajectory (the CDR under the spec's constant payload) -> Reply.plan.
#include <algorithm>
#include <stdexcept>

#include "contimo/loaded_robot_model.hpp"
#include "contimo/trajectory.hpp"
#include "contimo_service/engine.hpp"
#include "contimo_wire/kinetostatic_wire.hpp"
#include "contimo_wire/plan_wire.hpp"

namespace contimo::service {

void Engine::solve_plan(const RobotModel& model, const contimo_msgs::Request& r, contimo_msgs::Reply& reply) {
  MotionSpec spec;
  try {
    spec = parse_motion_spec(r.motion_spec());
  } catch (const std::exception& e) {  // invalid_argument naming the key; anything else from the JSON library too
    reply.status(static_cast<int32_t>(wire::Code::invalid_request));
    reply.message(std::string("plan: ") + e.what());
    return;
  }
  // Request.model/Request.load override the spec's "model"/"load" keys, as they do for ik and fk.
  wire::apply_model(r, spec);
  // Bounded work and a bounded reply: the planner refuses a longer motion before it solves anything.
  spec.max_samples = std::min(spec.max_samples, config_.max_plan_samples);
  const auto t0 = Clock::now();
  const auto kin = kinetostatic_.find(r.robot());  // every robot has one (a planar one refuses a loaded spec)
  const Trajectory t = kin == kinetostatic_.end() ? plan_trajectory(model, spec)
                                                  : plan_with_model(model, *kin->second, spec);
  reply.solve_time_us(std::chrono::duration<double, std::micro>(Clock::now() - t0).count());
  reply.robot_type(static_cast<int32_t>(model.type()));
  wire::fill_plan_reply(t, reply);
}

}  // namespace contimo::service
