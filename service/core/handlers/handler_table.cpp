// The handler table and the one place a request chooses its handler.
#include "contimo_wire/constrained_wire.hpp"
#include "handlers.hpp"

namespace contimo::service {

HandlerId handler_for(const contimo_msgs::Request& r) {
  switch (r.op()) {
    case contimo_msgs::OP_PING: return HandlerId::ping;
    case contimo_msgs::OP_DESCRIBE: return HandlerId::describe;
    case contimo_msgs::OP_IK:
    case contimo_msgs::OP_FK:
      if (wire::wants_constrained(r)) return HandlerId::constrained;
      if (r.model() == contimo_msgs::MODEL_KINETOSTATIC) return HandlerId::kinetostatic;
      return HandlerId::kinematics;
    case contimo_msgs::OP_PLAN: return HandlerId::plan;
    case contimo_msgs::OP_JOB_START:
    case contimo_msgs::OP_JOB_RESULT:
    case contimo_msgs::OP_JOB_CANCEL: return HandlerId::jobs;
    case contimo_msgs::OP_EVALUATE: return HandlerId::evaluate;
    case contimo_msgs::OP_JOB_FEEDBACK: break;  // a reply's operation: wire::validate refuses it in a request
  }
  return HandlerId::count;
}

std::optional<Refusal> unknown_robot(const Work& work) {
  if (auto message = work.robots->unknown(wire::to_string(work.request.op()), work.request.robot()))
    return Refusal{wire::Code::invalid_request, std::move(*message)};
  return std::nullopt;
}

HandlerTable make_handlers(HandlerContext c) {
  HandlerTable t;
  t[static_cast<std::size_t>(HandlerId::ping)] = make_ping_handler();
  t[static_cast<std::size_t>(HandlerId::describe)] = make_describe_handler();
  t[static_cast<std::size_t>(HandlerId::kinematics)] = make_kinematics_handler(c);
  t[static_cast<std::size_t>(HandlerId::kinetostatic)] = make_kinetostatic_handler(c);
  t[static_cast<std::size_t>(HandlerId::constrained)] = make_constrained_handler(c);
  t[static_cast<std::size_t>(HandlerId::plan)] = make_plan_handler(c);
  t[static_cast<std::size_t>(HandlerId::jobs)] = make_jobs_handler(c);
  t[static_cast<std::size_t>(HandlerId::evaluate)] = make_evaluate_handler(c);
  return t;
}

}  // namespace contimo::service
