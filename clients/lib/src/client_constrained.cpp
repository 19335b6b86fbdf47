// Constrained IK calls: a Request with a constrained section; the daemon solves it in its Ipopt worker pool.
#include "contimo_client/client.hpp"
#include "contimo_client/raw.hpp"
#include "contimo_wire/constrained_wire.hpp"

namespace contimo::client {

std::future<Result> Client::constrained_ik_async(const std::string& robot, const ConstrainedIkRequest& request,
                                                 const CallOptions& o) {
  contimo_msgs::Request r;
  r.robot(robot);
  wire::fill_constrained(request, r);
  return raw::send_async(*this, std::move(r), o);
}

Result Client::constrained_ik(const std::string& robot, const ConstrainedIkRequest& request, const CallOptions& o) {
  return constrained_ik_async(robot, request, o).get();
}

ConstrainedIkResult constrained_of(const Result& r) {
  if (r.reply) return wire::to_constrained_result(r.reply->msg);
  ConstrainedIkResult out;
  out.solution = r.solution;
  return out;
}

}  // namespace contimo::client
