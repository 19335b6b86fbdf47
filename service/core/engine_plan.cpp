// The plan operation on a worker thread: motion spec JSON -> contimo::plan_trajectory -> Reply.plan.
#include <algorithm>
#include <stdexcept>

#include "contimo/trajectory.hpp"
#include "contimo_service/engine.hpp"
#include "contimo_wire/plan_wire.hpp"

namespace contimo::service {

void Engine::solve_plan(const RobotModel& model, const contimo_msgs::Request& r, contimo_msgs::Reply& reply) {
  if (r.model() != contimo_msgs::MODEL_CONSTANT_CURVATURE) {  // validate() may let other models through later
    reply.status(static_cast<int32_t>(wire::Code::invalid_request));
    reply.message("plan: only the constant-curvature model plans trajectories");
    return;
  }
  MotionSpec spec;
  try {
    spec = parse_motion_spec(r.motion_spec());
  } catch (const std::exception& e) {  // invalid_argument naming the key; anything else from the JSON library too
    reply.status(static_cast<int32_t>(wire::Code::invalid_request));
    reply.message(std::string("plan: ") + e.what());
    return;
  }
  // Bounded work and a bounded reply: the planner refuses a longer motion before it solves anything.
  spec.max_samples = std::min(spec.max_samples, config_.max_plan_samples);
  const auto t0 = Clock::now();
  const Trajectory t = plan_trajectory(model, spec);
  reply.solve_time_us(std::chrono::duration<double, std::micro>(Clock::now() - t0).count());
  reply.robot_type(static_cast<int32_t>(model.type()));
  wire::fill_plan_reply(t, reply);
}

}  // namespace contimo::service
