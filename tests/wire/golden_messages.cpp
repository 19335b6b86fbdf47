// The golden messages (golden_messages.hpp). Values are distinct per field where they can be, so that two fields
// swapped on the wire cannot decode to the same message.
#include "golden_messages.hpp"

namespace contimo::golden {
namespace {

contimo_msgs::Request request(uint64_t id, contimo_msgs::Operation op, const std::string& robot) {
  contimo_msgs::Request r;
  r.client_id(client_id);
  r.request_id(id);
  r.op(op);
  r.robot(robot);
  r.model(contimo_msgs::MODEL_CONSTANT_CURVATURE);
  r.warm_start(false);  // each answer depends on its request alone
  r.sent_ns(1000000 + id);
  return r;
}

contimo_msgs::Reply reply(uint64_t id, contimo_msgs::Operation op, int32_t status) {
  contimo_msgs::Reply r;
  r.client_id(client_id);
  r.request_id(id);
  r.op(op);
  r.status(status);
  r.sent_ns(1000000 + id);
  r.solve_time_us(12.5);
  return r;
}

//! The fields an ik/fk answer fills, each with its own value.
void fill_solution(contimo_msgs::Reply& r) {
  r.robot_type(0);
  r.pose({0.075, 0.0, -0.175});
  r.actuation({0.2, 0.31, 0.32});
  r.bending_angle({0.11, 0.12, 0.13});
  r.bending_plane({0.21, 2.3, 4.4});
  r.curvature({1.5, 2.5, 3.5});
  r.passive_angles({0.01, 0.02, 0.03, 0.04, 0.05, 0.06});
  r.jacobian({1, 2, 3, 4, 5, 6, 7, 8, 9.5});
  r.a({11, 12, 13, 14, 15, 16, 17, 18, 19});
  r.b({21, 22, 23, 24, 25, 26, 27, 28, 29});
  r.inverse_condition_a(0.125);
  r.min_b(0.0625);
  r.det_a_sign(1);
  r.det_b_sign(-1);
  r.near_singular(true);
  r.roots_per_chain({2, 1, 3});
  r.iterations(7);
  r.residual(1e-12);
  r.limit_kind(3);
  r.limit_chain(2);
  r.limit_value(0.7);
  r.limit_lower(0.1);
  r.limit_upper(0.6);
  r.seed_source(contimo_msgs::SEED_CLIENT_CACHE);
}

}  // namespace

std::vector<Named<contimo_msgs::Request>> requests() {
  std::vector<Named<contimo_msgs::Request>> out;
  out.push_back({"request_ping", request(1, contimo_msgs::OP_PING, "")});

  contimo_msgs::Request ik = request(2, contimo_msgs::OP_IK, "cdr");
  ik.input({0.075, 0.0, -0.175});
  ik.seed({0.19, 0.49, 0.49});
  ik.deadline_ns(2000000000);
  out.push_back({"request_ik", ik});

  contimo_msgs::Request fk = request(3, contimo_msgs::OP_FK, "planar");
  fk.input_kind(1);  // curvature
  fk.input({8.0, 3.5, 1.0});
  fk.seed({0.05, 0.0, 0.17});
  out.push_back({"request_fk", fk});

  out.push_back({"request_describe", request(4, contimo_msgs::OP_DESCRIBE, "cdr")});

  contimo_msgs::Request plan = request(5, contimo_msgs::OP_PLAN, "planar");
  plan.motion_spec(R"({"v_max": 0.05, "a_max": 0.25,
  "segments": [{"circle": {"centre": [0, 0], "radius": 0.05, "third": 0}}]})");
  out.push_back({"request_plan", plan});

  contimo_msgs::Request kin = request(6, contimo_msgs::OP_IK, "cdr");
  kin.model(contimo_msgs::MODEL_KINETOSTATIC);
  kin.input({0.075, 0.0, -0.175});
  contimo_msgs::LoadSpec load;
  load.gravity_off(false);
  load.gravity_direction({0.0, 0.0, -1.0});
  load.force({0.0, 0.0, -9.81});
  load.moment({0.0, 0.01, 0.0});
  load.sample_shapes(true);
  kin.load({load});
  out.push_back({"request_kinetostatic_ik", kin});

  contimo_msgs::Request con = request(7, contimo_msgs::OP_IK, "cdr");
  con.input({0.4, 0.0, -0.175});  // beyond reach: the nearest feasible pose
  contimo_msgs::ConstrainedSpec spec;
  spec.policy(contimo_msgs::IK_CONSTRAINED_ALWAYS);
  spec.min_singularity(0.0);
  spec.interference_off(false);
  con.constrained({spec});
  out.push_back({"request_constrained_ik", con});

  contimo_msgs::Request job = request(8, contimo_msgs::OP_JOB_START, "cdr");
  contimo_msgs::JobGoal goal;
  goal.kind(contimo_msgs::JOB_WORKSPACE);
  goal.resolution(0.02);  // a coarse grid: done in well under a second
  goal.phi(0.0);
  goal.interference_off(true);
  job.job({goal});
  out.push_back({"request_job_start", job});
  return out;
}

std::vector<Named<contimo_msgs::Reply>> replies() {
  std::vector<Named<contimo_msgs::Reply>> out;
  out.push_back({"reply_ping", reply(1, contimo_msgs::OP_PING, contimo_msgs::STATUS_OK)});

  contimo_msgs::Reply ik = reply(2, contimo_msgs::OP_IK, contimo_msgs::STATUS_LIMIT_VIOLATION);
  fill_solution(ik);
  ik.message("limit_violation: chain 3 beyond its actuation limit");
  ik.model(contimo_msgs::MODEL_CONSTANT_CURVATURE);
  out.push_back({"reply_ik", ik});

  contimo_msgs::Reply describe = reply(4, contimo_msgs::OP_DESCRIBE, contimo_msgs::STATUS_OK);
  describe.message("robots/cdr.json");
  describe.description(R"({"name": "cdr", "type": "cdr"})");
  out.push_back({"reply_describe", describe});

  contimo_msgs::Reply plan = reply(5, contimo_msgs::OP_PLAN, contimo_msgs::STATUS_OK);
  contimo_msgs::PlanResult p;
  p.duration(1.5);
  p.length(0.31);
  p.check(0);
  p.failed_sample(-1);
  p.failed_time(0.0);
  p.failed_pose({0.0, 0.0, 0.0});
  for (int i = 0; i < 2; ++i) {
    contimo_msgs::TrajectorySampleMsg s;
    s.t(0.02 * i);
    s.segment(i);
    s.s(0.001 * i);
    s.v(0.05);
    s.a(0.25);
    s.pose({0.05, 0.001 * i, 0.0});
    s.actuation({0.004, 0.002, -0.001});
    s.actuation_velocity({0.01, -0.02, 0.03});
    s.bending_angle({0.3, 0.2, 0.1});
    s.singularity(0.5);
    s.det_a_sign(1);
    s.det_b_sign(-1);
    p.samples().push_back(s);
  }
  plan.plan({p});
  out.push_back({"reply_plan", plan});

  contimo_msgs::Reply kin = reply(6, contimo_msgs::OP_IK, contimo_msgs::STATUS_OK);
  fill_solution(kin);
  kin.model(contimo_msgs::MODEL_KINETOSTATIC);
  contimo_msgs::KinetostaticResultMsg k;
  k.compliance({1e-3, 2e-3, 3e-3, 4e-3, 5e-3, 6e-3, 7e-3, 8e-3, 9e-3});
  for (int t = 0; t < 3; ++t) {
    contimo_msgs::TranslatorMsg tr;
    tr.tip_force({1.0 + t, 2.0, 3.0});
    tr.tip_moment({0.1, 0.2 + t, 0.3});
    tr.base_force({-1.0, -2.0, -3.0 - t});
    tr.base_moment({-0.1, -0.2, -0.3});
    tr.pj_bending(0.05 * t);
    tr.dj_bending(0.07 * t);
    if (t == 1) tr.shape({0.0, 0.0, 0.0, 0.001, 0.0, -0.05});
    k.translators()[static_cast<std::size_t>(t)] = tr;
  }
  k.constraint_moment({0.01, 0.02, 0.03});
  k.residual_position(1e-9);
  k.residual_tangent(2e-9);
  k.residual_force(3e-9);
  k.load_steps(4);
  k.inverse_jacobian({9, 8, 7, 6, 5, 4, 3, 2, 1});
  kin.kinetostatic({k});
  out.push_back({"reply_kinetostatic_ik", kin});

  contimo_msgs::Reply con = reply(7, contimo_msgs::OP_IK, contimo_msgs::STATUS_NEAREST_FEASIBLE);
  fill_solution(con);
  contimo_msgs::ConstrainedResultMsg c;
  c.distance(0.19);
  c.max_violation(1e-8);
  contimo_msgs::ActiveConstraintMsg a1, a2;
  a1.name("bending_1");
  a1.value(1.2);
  a1.bound(1.2);
  a2.name("actuation_3_upper");
  a2.value(0.6);
  a2.bound(0.6);
  c.active({a1, a2});
  c.used_ipopt(true);
  c.ipopt_status("Solve_Succeeded");
  c.ipopt_iterations(23);
  con.constrained({c});
  out.push_back({"reply_constrained_ik", con});

  contimo_msgs::JobReply started;
  started.job_id(77);
  started.kind(contimo_msgs::JOB_WORKSPACE);
  started.state(contimo_msgs::JOB_RUNNING);
  contimo_msgs::Reply job_start = reply(8, contimo_msgs::OP_JOB_START, contimo_msgs::STATUS_OK);
  job_start.job({started});
  out.push_back({"reply_job_start", job_start});

  contimo_msgs::JobReply progress = started;
  progress.progress(0.5);
  progress.elapsed_s(1.25);
  contimo_msgs::Reply feedback = reply(8, contimo_msgs::OP_JOB_FEEDBACK, contimo_msgs::STATUS_OK);
  feedback.job({progress});
  out.push_back({"reply_job_feedback", feedback});

  contimo_msgs::WorkspaceResultMsg w;
  w.robot_type(0);
  w.resolution(0.02);
  w.phi(0.0);
  w.interference(false);
  w.origin({-0.02, -0.02, -0.24});
  w.cells({2, 2, 2});
  w.inside_bits({0xa5});  // cells 0, 2, 5 and 7
  w.count(4);
  w.measure(4 * 0.02 * 0.02 * 0.02);
  w.rejected_by_interference(0);
  w.elapsed_s(0.75);
  contimo_msgs::JobReply done = started;
  done.state(contimo_msgs::JOB_COMPLETED);
  done.progress(1.0);
  done.elapsed_s(0.75);
  done.workspace({w});
  contimo_msgs::Reply result = reply(9, contimo_msgs::OP_JOB_RESULT, contimo_msgs::STATUS_OK);
  result.job({done});
  out.push_back({"reply_job_result", result});

  contimo_msgs::Reply over = reply(10, contimo_msgs::OP_IK, contimo_msgs::STATUS_OVERLOADED);
  over.message("overloaded: the queue is full (capacity 256)");
  over.solve_time_us(0.0);
  out.push_back({"reply_overloaded", over});
  return out;
}

std::vector<Named<contimo_msgs::ServiceStatus>> statuses() {
  contimo_msgs::ServiceStatus s;
  s.instance_id("host-1234-abcd");
  s.version("0.9.0");
  s.uptime_s(3600.5);
  s.robots({"cdr", "planar"});
  s.workers(2);
  s.queue_capacity(256);
  s.queue_depth(3);
  s.in_flight(1);
  s.received(100000);
  contimo_msgs::OpCount c1, c2;
  c1.op("ik");
  c1.status(contimo_msgs::STATUS_OK);
  c1.count(99000);
  c2.op("ik");
  c2.status(contimo_msgs::STATUS_OVERLOADED);
  c2.count(12);
  s.counts({c1, c2});
  contimo_msgs::OpLatency l;
  l.op("ik");
  l.samples(5000);
  l.p50_us(80.5);
  l.p90_us(120.25);
  l.p99_us(300.125);
  l.max_us(2000.0);
  s.latency({l});
  s.shutting_down(false);
  s.ipopt_workers(2);
  s.ipopt_restarts(1);
  s.jobs_running(1);
  s.jobs_kept(2);
  s.warm_cache(40);
  s.clients(5);
  s.unroutable(6);
  s.refused_clients(7);
  s.evicted_clients(8);
  s.spoofed(9);
  s.withheld(10);
  s.malformed(11);
  s.oversized(12);
  s.jobs_orphaned(13);
  return {{"status", s}};
}

}  // namespace contimo::golden
