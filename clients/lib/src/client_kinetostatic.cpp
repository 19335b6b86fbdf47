// Kinetostatic ik/fk calls: the same request path as ik/fk, with the model and the load section set.
#include "contimo/kinetostatic.hpp"
#include "contimo_client/client.hpp"
#include "contimo_client/raw.hpp"
#include "contimo_wire/kinetostatic_wire.hpp"

namespace contimo::client {
namespace {

CallOptions kinetostatic(CallOptions o) {
  o.model = MotionModel::kinetostatic;  // send() writes the model from the options
  return o;
}

}  // namespace

std::future<Result> Client::kinetostatic_ik_async(const std::string& robot, const KinetostaticIkRequest& request,
                                                  const CallOptions& o) {
  contimo_msgs::Request r;
  r.robot(robot);
  wire::fill_kinetostatic_ik(request, r);
  return raw::send_async(*this, std::move(r), kinetostatic(o));
}

std::future<Result> Client::kinetostatic_fk_async(const std::string& robot, const KinetostaticFkRequest& request,
                                                  const CallOptions& o) {
  contimo_msgs::Request r;
  r.robot(robot);
  wire::fill_kinetostatic_fk(request, r);
  return raw::send_async(*this, std::move(r), kinetostatic(o));
}

Result Client::kinetostatic_ik(const std::string& robot, const KinetostaticIkRequest& request, const CallOptions& o) {
  return kinetostatic_ik_async(robot, request, o).get();
}

Result Client::kinetostatic_fk(const std::string& robot, const KinetostaticFkRequest& request, const CallOptions& o) {
  return kinetostatic_fk_async(robot, request, o).get();
}

KinetostaticResult kinetostatic_of(const Result& r) {
  if (r.reply) return wire::to_kinetostatic_result(r.reply->msg);
  KinetostaticResult s;
  const auto c = static_cast<int32_t>(r.code);
  s.status = c >= 0 && c <= 6 ? static_cast<Status>(c) : Status::invalid_request;
  s.message = c >= 0 && c <= 6 ? r.message : std::string(wire::to_string(r.code)) + (r.message.empty() ? "" : ": " + r.message);
  return s;
}

}  // namespace contimo::client
