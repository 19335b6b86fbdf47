// Writes the fuzzers' seed corpus: <out>/fuzz_request (a Request of every operation, valid and refused ones,
// serialised by the guarded Request type support), <out>/fuzz_reply (the replies a daemon sends for them, from
// real solves of the shipped robots) and <out>/fuzz_motion_spec (the README's and the CLI's motion specs).
// Deterministic: the build runs it into the build folder, and tests/fuzz/corpus/ holds a committed copy
// (fuzz.corpus_current checks the two agree).
//   contimo_fuzz_make_corpus OUT_DIR
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <limits>
#include <string>
#include <vector>

#include "contimo/constrained_ik.hpp"
#include "contimo/kinetostatic.hpp"
#include "contimo/robot_description.hpp"
#include "contimo/robot_model.hpp"
#include "contimo/trajectory.hpp"
#include "contimo/workspace.hpp"
#include "contimo_idl/guarded_types.hpp"
#include "contimo_wire/calibration_wire.hpp"
#include "contimo_wire/design_wire.hpp"
#include "contimo_wire/constrained_wire.hpp"
#include "contimo_wire/job_wire.hpp"
#include "contimo_wire/kinetostatic_wire.hpp"
#include "contimo_wire/plan_wire.hpp"
#include "contimo_wire/wire.hpp"

namespace fs = std::filesystem;
using namespace contimo;
using eprosima::fastrtps::rtps::SerializedPayload_t;

namespace {

fs::path out_dir;

void write_file(const std::string& target, const std::string& name, const void* data, std::size_t size) {
  const fs::path dir = out_dir / target;
  fs::create_directories(dir);
  std::ofstream f(dir / name, std::ios::binary | std::ios::trunc);
  f.write(static_cast<const char*>(data), static_cast<std::streamsize>(size));
  if (!f) throw std::runtime_error("cannot write " + (dir / name).string());
}

template <class Sample>
void write_sample(eprosima::fastdds::dds::TypeSupport& type, const std::string& target, const std::string& name,
                  Sample& sample) {
  SerializedPayload_t p(type.get_serialized_size_provider(&sample)());
  if (!type.serialize(&sample, &p)) throw std::runtime_error("cannot serialise " + name);
  write_file(target, name + ".cdr", p.data, p.length);
}

contimo_msgs::Request base(contimo_msgs::Operation op, const std::string& robot, uint64_t id) {
  contimo_msgs::Request r;
  r.client_id("fuzz-host-1234-1-abcd");
  r.request_id(id);
  r.op(op);
  r.robot(robot);
  r.sent_ns(123456789);
  return r;
}

const char* readme_spec = R"({
  "linking": "rest_to_rest",        // or "continuous": one profile over the whole path, constant cruise speed
  "v_max": 0.05, "a_max": 0.25, "d_max": 0.25, "cycle_time": 0.02,
  "actuator_velocity_limit": [0.02, 0.02, 0.02],          // optional, per actuator [m/s]
  "seed": [0.3, 0.3, 0.3],                                // optional IK seed of the first sample
  "model": "kinetostatic",                                // optional: "cc" (default) or "kinetostatic" (CDR)
  "load": {"force": [0, 0, -9.81], "moment": [0, 0, 0],    // kinetostatic only: the constant payload [N, N m],
           "gravity": true, "gravity_direction": [0, 0, -1]},  // the robot's weight on/off, a unit direction
  "segments": [
    {"line": {"from": [0, 0, -0.2], "to": [0.05, 0, -0.2]}, "dwell": 0.5},
    {"arc": {"centre": [0, 0], "radius": 0.05, "start_angle": 0, "sweep": 1.57, "from": -0.2, "to": -0.2}},
    {"circle": {"centre": [0, 0], "radius": 0.05, "third": -0.2}},
    {"rectangle": {"corner": [-0.05, -0.05, -0.2], "width": 0.1, "height": 0.1}},
    {"polyline": [[0, 0, -0.2], [0.01, 0, -0.2], [0.01, 0.01, -0.2]]},
    {"actuator": {"from": [0.3, 0.3, 0.3], "to": [0.31, 0.3, 0.3]}},
    {"pick_and_place": {"pick": [0, 0, -0.22], "place": [0.05, 0, -0.22], "lift": 0.03,
                        "dwell_pick": 0.1, "dwell_place": 0.1}}
  ]
}
)";

// name -> spec text: the README's file format, the CLI's shorthand examples as specs, short plannable ones.
const std::vector<std::pair<std::string, std::string>> motion_specs = {
    {"readme_full", readme_spec},
    {"circle_planar", R"({"linking": "continuous", "v_max": 0.05, "a_max": 0.25, "segments": [{"circle": {"centre": [0, 0], "radius": 0.05, "third": 0}}]})"},
    {"pick_and_place_cdr", R"({"v_max": 0.4, "a_max": 4, "segments": [{"pick_and_place": {"pick": [-0.1, 0, -0.225], "place": [0.1, 0.05, -0.225], "lift": 0.04}}]})"},
    {"line_singular_planar", R"({"v_max": 0.05, "a_max": 0.25, "segments": [{"line": {"from": [0, 0, -0.5], "to": [-0.09, 0, -0.5]}}]})"},
    {"short_line_cdr", R"({"v_max": 0.1, "a_max": 1, "cycle_time": 0.05, "segments": [{"line": {"from": [0, 0, -0.2], "to": [0.01, 0, -0.2]}}]})"},
    {"short_arc_planar", R"({"v_max": 0.1, "a_max": 1, "cycle_time": 0.05, "rotation_radius": 0.05, "segments": [{"arc": {"centre": [0, 0], "radius": 0.01, "sweep": 0.5, "from": 0, "to": 0.1}}]})"},
    {"actuator_cdr", R"({"v_max": 0.1, "a_max": 1, "cycle_time": 0.1, "seed": [0.3, 0.3, 0.3], "segments": [{"actuator": {"from": [0.3, 0.3, 0.3], "to": [0.31, 0.3, 0.3]}}]})"},
    {"rectangle_max_samples", R"({"v_max": 0.05, "a_max": 0.5, "max_samples": 40, "segments": [{"rectangle": {"corner": [-0.01, -0.01, -0.2], "width": 0.02, "height": 0.02}, "dwell": 0.1}]})"},
    {"polyline_continuous", R"({"linking": "continuous", "v_max": 0.05, "a_max": 0.5, "d_max": 0.4, "actuator_velocity_limit": [0.1, 0.1, 0.1], "segments": [{"polyline": [[0, 0, -0.2], [0.01, 0, -0.2], [0.01, 0.01, -0.21]]}]})"},
    {"kinetostatic_load", R"({"model": "kinetostatic", "load": {"force": [0, 0, -2], "gravity": false}, "v_max": 0.1, "a_max": 1, "segments": [{"line": {"from": [0, 0, -0.2], "to": [0.005, 0, -0.2]}}]})"},
    {"comments_zero_length", "// a comment\n{\"v_max\": 0.1, \"a_max\": 1, /* block */ \"segments\": [{\"line\": {\"from\": [0, 0, 0], \"to\": [0, 0, 0]}}], \"max_samples\": 1}"},
    {"refused_unknown_segment", R"({"v_max": 0.1, "a_max": 1, "segments": [{"spiral": {}}]})"},
};

void write_requests(const RobotModel& cdr, const RobotModel& planar) {
  auto type = idl::request_type();
  const std::string t = "fuzz_request";
  uint64_t id = 1;
  auto put = [&](const std::string& name, contimo_msgs::Request r) { write_sample(type, t, name, r); };

  put("ping", base(contimo_msgs::OP_PING, "", id++));
  put("describe_list", base(contimo_msgs::OP_DESCRIBE, "", id++));
  put("describe_cdr", base(contimo_msgs::OP_DESCRIBE, "cdr", id++));

  contimo_msgs::Request r = base(contimo_msgs::OP_IK, "cdr", id++);
  wire::fill_ik(IkRequest{Vec3(0.0, 0.0, -0.2), std::nullopt}, r);
  r.deadline_ns(50'000'000);
  put("ik_cdr", r);
  r = base(contimo_msgs::OP_IK, "cdr", id++);
  wire::fill_ik(IkRequest{Vec3(0.01, -0.02, -0.21), Vec3(0.3, 0.3, 0.3)}, r);
  r.warm_start(true);
  put("ik_cdr_seed", r);
  r = base(contimo_msgs::OP_IK, "planar", id++);
  wire::fill_ik(IkRequest{Vec3(0.0, 0.0, 0.0), std::nullopt}, r);
  put("ik_planar", r);
  r = base(contimo_msgs::OP_FK, "cdr", id++);
  wire::fill_fk(FkRequest{Vec3(0.3, 0.3, 0.3), FkInput::actuation, std::nullopt}, r);
  put("fk_cdr_actuation", r);
  r = base(contimo_msgs::OP_FK, "planar", id++);
  wire::fill_fk(FkRequest{Vec3(1.0, 1.0, 1.0), FkInput::curvature, std::nullopt}, r);
  put("fk_planar_curvature", r);

  // Kinetostatic ik/fk with a load section.
  r = base(contimo_msgs::OP_IK, "cdr", id++);
  KinetostaticIkRequest kik;
  kik.target = Vec3(0.0, 0.0, -0.2);
  kik.load.force = Vec3(0.0, 0.0, -2.0);
  kik.load.gravity_direction = Vec3(0.0, 0.0, -1.0);
  kik.sample_shapes = true;
  wire::fill_kinetostatic_ik(kik, r);
  put("ik_kinetostatic_load", r);
  r = base(contimo_msgs::OP_FK, "cdr", id++);
  KinetostaticFkRequest kfk;
  kfk.actuation = Vec3(0.3, 0.3, 0.3);
  kfk.load.gravity = false;
  kfk.load.moment = Vec3(0.01, 0.0, 0.0);
  wire::fill_kinetostatic_fk(kfk, r);
  put("fk_kinetostatic", r);

  // Constrained ik (policies, options, a test fault).
  ConstrainedIkRequest c;
  c.target = Vec3(0.05, 0.0, -0.2);
  c.policy = ConstrainedPolicy::fallback;
  r = base(contimo_msgs::OP_IK, "cdr", id++);
  wire::fill_constrained(c, r);
  put("ik_constrained_fallback", r);
  c.policy = ConstrainedPolicy::always;
  c.options.min_singularity = 0.1;
  c.options.interference = false;
  c.target = Vec3(0.0, 0.0, 0.1);
  r = base(contimo_msgs::OP_IK, "planar", id++);
  wire::fill_constrained(c, r);
  put("ik_constrained_always", r);
  r.constrained()[0].fault("hang");
  put("ik_constrained_fault", r);

  // Plan: every motion spec, one under a request load.
  for (const auto& [name, text] : motion_specs) {
    r = base(contimo_msgs::OP_PLAN, name.find("planar") != std::string::npos ? "planar" : "cdr", id++);
    wire::fill_plan_request(r.robot(), text, r);
    put("plan_" + name, r);
  }
  r = base(contimo_msgs::OP_PLAN, "cdr", id++);
  wire::fill_plan_request("cdr", motion_specs[4].second, r);
  wire::fill_load(Load{true, Vec3(0.0, 0.0, -1.0), Vec3(0.0, 0.0, -1.0), Vec3::Zero()}, false, r);
  put("plan_request_load", r);

  // Jobs.
  r = base(contimo_msgs::OP_JOB_START, "cdr", id++);
  WorkspaceRequest w;
  w.resolution = 0.01;
  r.job({wire::workspace_goal(w)});
  put("job_start_cdr", r);
  r = base(contimo_msgs::OP_JOB_START, "planar", id++);
  w.resolution = 0.0;
  w.phi = 0.3;
  w.interference = false;
  r.job({wire::workspace_goal(w)});
  put("job_start_planar_default", r);
  r = base(contimo_msgs::OP_JOB_RESULT, "", id++);
  r.job_id(7);
  put("job_result", r);
  r = base(contimo_msgs::OP_JOB_CANCEL, "", id++);
  r.job_id(7);
  put("job_cancel", r);

  // Refused ones (each a branch of validate()).
  r = base(contimo_msgs::OP_IK, "cdr", id++);
  r.input({0.0, std::numeric_limits<double>::quiet_NaN(), -0.2});
  put("refused_nan", r);
  r = base(contimo_msgs::OP_IK, "cdr", id++);
  r.client_id("bad id/with slash");
  r.input({0.0, 0.0, -0.2});
  put("refused_client_id", r);
  r = base(contimo_msgs::OP_JOB_FEEDBACK, "cdr", id++);
  put("refused_op", r);
  r = base(contimo_msgs::OP_FK, "cdr", id++);
  r.input({0.3, 0.3, 0.3});
  r.load({contimo_msgs::LoadSpec{}});
  put("refused_load_cc", r);
  // Calibration (calibration_wire.hpp), last so the seeds above keep their request ids: the goals as JSON in motion_spec.
  const std::string csv = "split,dl1,dl2,dl3,m1x,m1y,m2x,m2y,m3x,m3y,x,y,phi\ntrain,0.001,0.002,0,,,,,,,0.01,0,0\n";
  r = base(contimo_msgs::OP_JOB_START, "planar", id++);
  contimo_msgs::JobGoal calibrate;
  calibrate.kind(contimo_msgs::JOB_CALIBRATE);
  r.job({calibrate});
  r.motion_spec(wire::calibrate_goal_json({csv, "m.csv", 5, 0.02}));
  put("job_start_calibrate", r);
  r = base(contimo_msgs::OP_JOB_START, "planar", id++);
  contimo_msgs::JobGoal backlash;
  backlash.kind(contimo_msgs::JOB_BACKLASH);
  r.job({backlash});
  r.motion_spec(wire::backlash_goal_json({0.1, 0.004, MotorParams{2048, {6, 8, 10}}}));
  put("job_start_backlash", r);
  r = base(contimo_msgs::OP_EVALUATE, "planar", id++);
  r.motion_spec(wire::evaluate_input_json({"target,x_cmd,y_cmd,phi_cmd,x,y,phi\na,0,0,0,0.001,0,0\n", "p.csv", ""}));
  put("evaluate", r);
  // The design job (design_wire.hpp), after evaluate so that every earlier seed keeps its request id.
  r = base(contimo_msgs::OP_JOB_START, "cdr", id++);
  contimo_msgs::JobGoal design;
  design.kind(contimo_msgs::JOB_DESIGN);
  r.job({design});
  wire::DesignGoal study;
  study.study.sweeps = {{"alpha", 1.0, 1.4, 0.2}, {"L", 0.05, 0.07, 0.01}};
  study.study.resolution = 0.02;
  study.study.slice_count = 2;
  r.motion_spec(wire::design_goal_json(study));
  put("job_start_design", r);
  (void)cdr;
  (void)planar;
}

void write_replies(const RobotModel& cdr, const RobotModel& planar) {
  auto type = idl::reply_type();
  const std::string t = "fuzz_reply";
  auto reply_for = [](contimo_msgs::Operation op, uint64_t id) {
    contimo_msgs::Reply r;
    r.client_id("fuzz-host-1234-1-abcd");
    r.request_id(id);
    r.op(op);
    r.sent_ns(123456789);
    return r;
  };
  auto put = [&](const std::string& name, contimo_msgs::Reply r) { write_sample(type, t, name, r); };

  contimo_msgs::Reply r = reply_for(contimo_msgs::OP_IK, 1);
  wire::fill_reply(cdr.ik(IkRequest{Vec3(0.0, 0.0, -0.2), std::nullopt}), r);
  put("ik_cdr", r);
  r = reply_for(contimo_msgs::OP_IK, 2);
  wire::fill_reply(planar.ik(IkRequest{Vec3(0.0, 0.0, 0.0), std::nullopt}), r);
  put("ik_planar", r);
  r = reply_for(contimo_msgs::OP_FK, 3);
  wire::fill_reply(cdr.fk(FkRequest{Vec3(0.3, 0.3, 0.3), FkInput::actuation, std::nullopt}), r);
  put("fk_cdr", r);
  r = reply_for(contimo_msgs::OP_IK, 4);
  wire::fill_reply(cdr.ik(IkRequest{Vec3(0.0, 0.0, 1.0), std::nullopt}), r);  // unreachable, with a message
  put("ik_unreachable", r);

  r = reply_for(contimo_msgs::OP_DESCRIBE, 5);
  r.status(0);
  r.description(describe_json(cdr.description()));
  r.message(cdr.description().source);
  put("describe_cdr", r);
  r = reply_for(contimo_msgs::OP_DESCRIBE, 6);
  r.status(0);
  r.description(describe_json(planar.description(), 0));
  put("describe_planar", r);
  r = reply_for(contimo_msgs::OP_DESCRIBE, 7);
  r.status(0);
  r.description(R"(["cdr","planar"])");
  put("describe_list", r);

  // Kinetostatic: the section's layout with small shapes (a real solve is not needed to reach the decoder).
  KinetostaticResult k;
  k.status = Status::ok;
  k.pose = Vec3(0.0, 0.0, -0.2);
  k.actuation = Vec3(0.3, 0.3, 0.3);
  k.jacobian = Mat3::Identity();
  k.compliance = 1e-3 * Mat3::Identity();
  for (auto& tr : k.translators) tr.shape = {Vec3(0.0, 0.0, 0.0), Vec3(0.0, 0.0, -0.1), Vec3(0.0, 0.0, -0.2)};
  k.load_steps = 2;
  r = reply_for(contimo_msgs::OP_IK, 8);
  wire::fill_reply(k, r);
  put("ik_kinetostatic", r);

  ConstrainedIkResult cr;
  cr.solution = cdr.ik(IkRequest{Vec3(0.05, 0.0, -0.2), std::nullopt});
  cr.distance = 0.001;
  cr.active = {{"actuation_upper_1", 0.4, 0.4}, {"interference_12", 0.006, 0.006}};
  cr.ipopt = IpoptDetails{0, "Solve_Succeeded", 12};
  r = reply_for(contimo_msgs::OP_IK, 9);
  wire::fill_reply(cr, r);
  put("ik_constrained", r);

  // Plans: a short real one, and a refusal with where it failed.
  MotionSpec spec = parse_motion_spec(motion_specs[4].second);
  r = reply_for(contimo_msgs::OP_PLAN, 10);
  wire::fill_plan_reply(plan_trajectory(cdr, spec), r);
  put("plan_ok", r);
  spec = parse_motion_spec(motion_specs[3].second);
  r = reply_for(contimo_msgs::OP_PLAN, 11);
  wire::fill_plan_reply(plan_trajectory(planar, spec), r);
  put("plan_refused", r);

  // Jobs: a start reply, feedback, and a completed workspace (a small grid, bits as the daemon packs them).
  contimo_msgs::JobReply j;
  j.job_id(7);
  j.kind(contimo_msgs::JOB_WORKSPACE);
  j.state(contimo_msgs::JOB_RUNNING);
  j.progress(0.25);
  r = reply_for(contimo_msgs::OP_JOB_START, 12);
  r.job({j});
  put("job_start", r);
  r = reply_for(contimo_msgs::OP_JOB_FEEDBACK, 12);
  r.job({j});
  put("job_feedback", r);
  WorkspaceResult ws;
  ws.status = Status::ok;
  ws.resolution = 0.01;
  ws.cells = {4, 3, 2};
  ws.inside.assign(24, 0);
  for (std::size_t i = 0; i < 24; i += 3) ws.inside[i] = 1;
  ws.count = 8;
  ws.measure = 8e-6;
  contimo_msgs::WorkspaceResultMsg m;
  wire::to_msg(ws, m);
  j.state(contimo_msgs::JOB_COMPLETED);
  j.progress(1.0);
  j.workspace({m});
  r = reply_for(contimo_msgs::OP_JOB_RESULT, 13);
  r.job({j});
  put("job_result_workspace", r);

  // A grid whose cell product wraps to 0 in 64 bits (from_msg once accepted it with no bits: see job_wire.cpp).
  m.cells({1 << 30, 1 << 30, 16});
  m.inside_bits({});
  m.count(0);
  j.workspace({m});
  r = reply_for(contimo_msgs::OP_JOB_RESULT, 15);
  r.job({j});
  put("job_result_cells_overflow", r);

  r = reply_for(contimo_msgs::OP_IK, 14);
  r.status(static_cast<int32_t>(wire::Code::overloaded));
  r.message("the queue is full");
  put("overloaded", r);
}

void write_specs() {
  for (const auto& [name, text] : motion_specs) write_file("fuzz_motion_spec", name + ".json", text.data(), text.size());
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: contimo_fuzz_make_corpus OUT_DIR\n";
    return 2;
  }
  out_dir = argv[1];
  try {
    // Named by their path in the repository, not on this machine: the output does not depend on the checkout.
    auto load = [](const std::string& file) {
      std::ifstream f(std::string(CONTIMO_SOURCE_ROBOT_DIR) + "/" + file);
      const std::string text((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
      return make_model(parse_robot_description(text, "deploy/robots/" + file));
    };
    const auto cdr = load("cdr.json");
    const auto planar = load("planar.json");
    write_requests(*cdr, *planar);
    write_replies(*cdr, *planar);
    write_specs();
  } catch (const std::exception& e) {
    std::cerr << "contimo_fuzz_make_corpus: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
