// plan on a solver thread: motion spec JSON -> plan_trajectory (constant curvature) or the CDR under the spec's
// constant payload (kinetostatic) -> Reply.plan. Plans are the expensive requests: heavy (fair_queue.hpp).
#include <algorithm>
#include <stdexcept>

#include "contimo/loaded_robot_model.hpp"
#include "contimo/trajectory.hpp"
#include "contimo_wire/kinetostatic_wire.hpp"
#include "contimo_wire/plan_wire.hpp"
#include "handlers.hpp"

namespace contimo::service {
namespace {

class PlanHandler final : public Handler {
 public:
  explicit PlanHandler(HandlerContext c) : c_(c) {}
  Where where() const override { return Where::solver; }
  bool heavy() const override { return true; }
  std::optional<Refusal> validate(const Work& work) const override { return unknown_robot(work); }

  void handle(std::size_t, const Work& work, contimo_msgs::Reply& reply) override {
    const contimo_msgs::Request& r = work.request;
    const RobotModel& model = *work.robots->find(r.robot());
    reply.model(static_cast<int32_t>(r.model()));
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
    spec.max_samples = std::min(spec.max_samples, c_.config.max_plan_samples);
    const auto t0 = Clock::now();
    const KinetostaticModel* loaded = work.robots->kinetostatic(r.robot());  // a planar one refuses a loaded spec
    const Trajectory t = loaded ? plan_with_model(model, *loaded, spec) : plan_trajectory(model, spec);
    reply.solve_time_us(us_since(t0));
    reply.robot_type(static_cast<int32_t>(model.type()));
    wire::fill_plan_reply(t, reply);
  }

 private:
  HandlerContext c_;
};

}  // namespace

std::unique_ptr<Handler> make_plan_handler(HandlerContext c) { return std::make_unique<PlanHandler>(c); }

}  // namespace contimo::service
