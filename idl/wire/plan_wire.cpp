#include "contimo_wire/plan_wire.hpp"

#include "array_conversions.hpp"
#include "contimo_wire/wire.hpp"

namespace contimo::wire {
namespace {

using arrays::get;
using arrays::put;

CheckKind check_kind(int32_t k) {
  const int32_t last = static_cast<int32_t>(CheckKind::interference);
  return k >= 0 && k <= last ? static_cast<CheckKind>(k) : CheckKind::none;
}

}  // namespace

void fill_plan_request(const std::string& robot, const std::string& motion_spec_json, contimo_msgs::Request& out) {
  out.op(contimo_msgs::OP_PLAN);
  out.robot(robot);
  out.motion_spec(motion_spec_json);
  out.input().clear();
  out.seed().clear();
}

void fill_plan_reply(const Trajectory& t, contimo_msgs::Reply& out) {
  out.status(static_cast<int32_t>(t.status));
  out.message(t.message);
  contimo_msgs::PlanResult p;
  p.duration(t.duration);
  p.length(t.length);
  p.check(static_cast<int32_t>(t.failure));
  p.failed_sample(t.failed_sample);
  p.failed_time(t.failed_time);
  put(t.failed_pose, p.failed_pose());
  p.samples().resize(t.samples.size());
  for (std::size_t k = 0; k < t.samples.size(); ++k) {
    const TrajectorySample& s = t.samples[k];
    contimo_msgs::TrajectorySampleMsg& m = p.samples()[k];
    m.t(s.t);
    m.segment(s.segment);
    m.s(s.s);
    m.v(s.v);
    m.a(s.a);
    put(s.pose, m.pose());
    put(s.actuation, m.actuation());
    put(s.actuation_velocity, m.actuation_velocity());
    put(s.bending_angle, m.bending_angle());
    m.singularity(s.singularity);
    m.det_a_sign(s.det_a_sign);
    m.det_b_sign(s.det_b_sign);
  }
  out.plan().clear();
  out.plan().push_back(std::move(p));
}

Trajectory to_trajectory(const contimo_msgs::Reply& r) {
  Trajectory t;
  const int32_t st = r.status();
  t.status = st >= 0 && st <= 6 ? static_cast<Status>(st) : Status::invalid_request;
  t.message = r.message();
  if (r.plan().empty()) return t;  // refused before any planning: nothing to say where
  const contimo_msgs::PlanResult& p = r.plan().front();
  t.duration = p.duration();
  t.length = p.length();
  t.failure = check_kind(p.check());
  t.failed_sample = p.failed_sample();
  t.failed_time = p.failed_time();
  t.failed_pose = get(p.failed_pose());
  t.samples.resize(p.samples().size());
  for (std::size_t k = 0; k < t.samples.size(); ++k) {
    const contimo_msgs::TrajectorySampleMsg& m = p.samples()[k];
    TrajectorySample& s = t.samples[k];
    s.t = m.t();
    s.segment = m.segment();
    s.s = m.s();
    s.v = m.v();
    s.a = m.a();
    s.pose = get(m.pose());
    s.actuation = get(m.actuation());
    s.actuation_velocity = get(m.actuation_velocity());
    s.bending_angle = get(m.bending_angle());
    s.singularity = m.singularity();
    s.det_a_sign = m.det_a_sign();
    s.det_b_sign = m.det_b_sign();
  }
  return t;
}

std::size_t plan_reply_size(std::size_t samples) {
  contimo_msgs::Reply r;
  contimo_msgs::PlanResult p;
  p.samples().resize(samples);
  r.plan().push_back(std::move(p));
  return contimo_msgs::Reply::getCdrSerializedSize(r);
}

}  // namespace contimo::wire
