// Client::plan: the motion spec goes as JSON text, the trajectory comes back in Reply.plan.
#include "contimo_client/client.hpp"
#include "contimo_client/raw.hpp"
#include "contimo_wire/plan_wire.hpp"

namespace contimo::client {

std::future<Result> Client::plan_async(const std::string& robot, const std::string& motion_spec_json,
                                       const CallOptions& o) {
  contimo_msgs::Request r;
  wire::fill_plan_request(robot, motion_spec_json, r);
  return raw::send_async(*this, std::move(r), o);
}

Result Client::plan(const std::string& robot, const std::string& motion_spec_json, const CallOptions& o) {
  return plan_async(robot, motion_spec_json, o).get();
}

Trajectory trajectory_of(const Result& r) {
  if (r.reply && !r.reply->msg.plan().empty()) return wire::to_trajectory(r.reply->msg);
  Trajectory t;
  const auto code = static_cast<int32_t>(r.code);
  t.status = code >= 0 && code <= 6 ? static_cast<Status>(code) : Status::invalid_request;
  t.message = r.message;
  return t;
}

}  // namespace contimo::client
