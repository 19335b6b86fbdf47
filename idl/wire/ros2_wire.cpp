#include "contimo_wire/ros2_wire.hpp"

namespace contimo::wire::ros2 {

namespace msg = contimo::msg::dds_;
namespace srv = contimo::srv::dds_;

contimo_msgs::Request to_request(const srv::Ik_Request_& in, std::uint64_t request_id) {
  contimo_msgs::Request r;
  r.client_id(client_id);
  r.request_id(request_id);
  r.op(contimo_msgs::OP_IK);
  r.robot(in.robot());
  r.model(contimo_msgs::MODEL_CONSTANT_CURVATURE);
  r.input(std::vector<double>(in.target().begin(), in.target().end()));
  r.seed(in.seed());  // its length (0 or 3; a longer one from a peer that ignores the bound) is validate()'s to check
  r.warm_start(in.warm_start());
  r.deadline_ns(in.deadline_ns());
  return r;
}

srv::Ik_Response_ to_response(const contimo_msgs::Reply& in) {
  srv::Ik_Response_ r;
  r.status(in.status());
  r.message(in.message());
  r.robot_type(in.robot_type());
  r.pose(in.pose());
  r.actuation(in.actuation());
  r.bending_angle(in.bending_angle());
  r.bending_plane(in.bending_plane());
  r.curvature(in.curvature());
  r.passive_angles(in.passive_angles());
  r.jacobian(in.jacobian());
  r.iterations(in.iterations());
  r.residual(in.residual());
  r.seed_source(in.seed_source());
  r.solve_time_us(in.solve_time_us());
  return r;
}

msg::ServiceStatus_ to_status(const contimo_msgs::ServiceStatus& in) {
  msg::ServiceStatus_ s;
  s.instance_id(in.instance_id());
  s.version(in.version());
  s.uptime_s(in.uptime_s());
  s.robots(in.robots());
  s.workers(in.workers());
  s.queue_capacity(in.queue_capacity());
  s.queue_depth(in.queue_depth());
  s.in_flight(in.in_flight());
  s.received(in.received());
  for (const auto& c : in.counts()) {
    msg::OpCount_ o;
    o.op(c.op());
    o.status(c.status());
    o.count(c.count());
    s.counts().push_back(std::move(o));
  }
  for (const auto& l : in.latency()) {
    msg::OpLatency_ o;
    o.op(l.op());
    o.samples(l.samples());
    o.p50_us(l.p50_us());
    o.p90_us(l.p90_us());
    o.p99_us(l.p99_us());
    o.max_us(l.max_us());
    s.latency().push_back(std::move(o));
  }
  s.shutting_down(in.shutting_down());
  s.clients(in.clients());
  s.malformed(in.malformed());
  s.oversized(in.oversized());
  return s;
}

}  // namespace contimo::wire::ros2
