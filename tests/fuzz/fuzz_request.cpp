// libFuzzer target: everything contimod does with a Request's bytes before a solver runs.
// bytes -> guarded Request type support (what the daemon's DataReader calls) -> wire::validate -> for a valid
// request, the engine's conversions (ik/fk, kinetostatic, constrained, plan spec, job goal and its grid size);
// for a refused one, the refusal reply the engine builds, serialised and read back as the client would.
#include <cmath>
#include <stdexcept>
#include <string>

#include "contimo/trajectory.hpp"
#include "contimo/workspace.hpp"
#include "contimo_idl/guarded_types.hpp"
#include "contimo_wire/calibration_wire.hpp"
#include "contimo_wire/design_wire.hpp"
#include "contimo_wire/constrained_wire.hpp"
#include "contimo_wire/job_wire.hpp"
#include "contimo_wire/kinetostatic_wire.hpp"
#include "contimo_wire/wire.hpp"
#include "fuzz_support.hpp"

namespace {

using namespace contimo;
using eprosima::fastrtps::rtps::SerializedPayload_t;

bool finite3(const std::vector<double>& v) {
  return v.size() == 3 && std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2]);
}

// The engine's refusal (Engine::reply_now + finish): serialised by the reply type, read back by a client.
void refusal_round_trip(const contimo_msgs::Request& r, const std::string& message) {
  static eprosima::fastdds::dds::TypeSupport reply_type = idl::reply_type();
  contimo_msgs::Reply reply;
  reply.status(static_cast<int32_t>(wire::Code::invalid_request));
  reply.message(message);
  reply.client_id(r.client_id());
  reply.request_id(r.request_id());
  reply.op(r.op());
  reply.sent_ns(r.sent_ns());
  const uint32_t size = reply_type.get_serialized_size_provider(&reply)();
  CONTIMO_FUZZ_CHECK(size <= idl::max_reply_bytes);
  SerializedPayload_t out(size);
  CONTIMO_FUZZ_CHECK(reply_type.serialize(&reply, &out));
  contimo_msgs::Reply back;
  CONTIMO_FUZZ_CHECK(reply_type.deserialize(&out, &back));
  // Fast CDR 1.0 writes a std::string through c_str(): text after an embedded NUL is dropped (such a client id
  // is refused anyway; a client never sees its reply).
  const auto upto_nul = [](const std::string& s) { return s.substr(0, s.find('\0')); };
  CONTIMO_FUZZ_CHECK(back.message() == upto_nul(message) && back.client_id() == upto_nul(r.client_id()));
  CONTIMO_FUZZ_CHECK(back.op() == r.op() && back.request_id() == r.request_id());
}

void convert_valid(const contimo_msgs::Request& r) {
  // What validate() promises the engine (which then indexes input/seed and the sections without checks).
  CONTIMO_FUZZ_CHECK(wire::valid_client_id(r.client_id()));
  CONTIMO_FUZZ_CHECK(static_cast<uint32_t>(r.op()) < static_cast<uint32_t>(wire::operation_count) &&
                     r.op() != contimo_msgs::OP_JOB_FEEDBACK);
  const bool kinetostatic = r.model() == contimo_msgs::MODEL_KINETOSTATIC;
  switch (r.op()) {
    case contimo_msgs::OP_PING:
    case contimo_msgs::OP_DESCRIBE:
      return;
    case contimo_msgs::OP_JOB_RESULT:
    case contimo_msgs::OP_JOB_CANCEL:
      CONTIMO_FUZZ_CHECK(r.job_id() != 0);
      return;
    case contimo_msgs::OP_IK:
    case contimo_msgs::OP_FK: {
      CONTIMO_FUZZ_CHECK(!r.robot().empty() && r.robot().size() <= wire::max_robot_name_length);
      CONTIMO_FUZZ_CHECK(finite3(r.input()));
      CONTIMO_FUZZ_CHECK(r.seed().empty() || finite3(r.seed()));
      if (kinetostatic) {
        CONTIMO_FUZZ_CHECK(r.seed().empty());
        const Load load = wire::to_load(r);
        CONTIMO_FUZZ_CHECK(load.force.allFinite() && load.moment.allFinite());
        if (load.gravity_direction) CONTIMO_FUZZ_CHECK(std::abs(load.gravity_direction->norm() - 1.0) <= 1e-6);
        if (r.op() == contimo_msgs::OP_IK) (void)wire::to_kinetostatic_ik(r);
        else (void)wire::to_kinetostatic_fk(r);
        return;
      }
      CONTIMO_FUZZ_CHECK(r.load().empty());
      if (wire::wants_constrained(r)) {
        const ConstrainedIkRequest q = wire::to_constrained(r);
        CONTIMO_FUZZ_CHECK(q.options.min_singularity >= 0.0 && q.options.min_singularity < 1.0);
        (void)wire::constrained_fault(r);
        return;
      }
      if (r.op() == contimo_msgs::OP_IK) {
        (void)wire::to_ik(r);
      } else {
        CONTIMO_FUZZ_CHECK(r.input_kind() == 0 || r.input_kind() == 1);
        (void)wire::to_fk(r);
      }
      return;
    }
    case contimo_msgs::OP_PLAN: {
      CONTIMO_FUZZ_CHECK(!r.motion_spec().empty() && r.motion_spec().size() <= wire::max_motion_spec_length);
      MotionSpec spec;
      try {
        spec = parse_motion_spec(r.motion_spec());
      } catch (const std::exception&) {  // the engine's catch (handlers/plan.cpp): a refusal, not a crash
        return;
      }
      wire::apply_model(r, spec);  // planning itself: fuzz_motion_spec
      if (kinetostatic) CONTIMO_FUZZ_CHECK(spec.model == MotionModel::kinetostatic);
      return;
    }
    case contimo_msgs::OP_EVALUATE: {
      wire::EvaluateInput in;  // validate() parsed it: parsing again must agree
      CONTIMO_FUZZ_CHECK(!wire::parse_evaluate_input(r.motion_spec(), &in) && !in.measurements.empty());
      return;
    }
    case contimo_msgs::OP_JOB_START: {
      CONTIMO_FUZZ_CHECK(!r.job().empty());
      if (r.job()[0].kind() == contimo_msgs::JOB_CALIBRATE) {
        wire::CalibrateGoal g;
        CONTIMO_FUZZ_CHECK(!wire::parse_calibrate_goal(r.motion_spec(), &g));
        CONTIMO_FUZZ_CHECK(g.function >= 0 && g.function <= 13 && std::isfinite(g.orientation_weight));
        return;
      }
      if (r.job()[0].kind() == contimo_msgs::JOB_BACKLASH) {
        wire::BacklashGoal g;
        CONTIMO_FUZZ_CHECK(!wire::parse_backlash_goal(r.motion_spec(), &g));
        CONTIMO_FUZZ_CHECK(g.resolution >= wire::min_backlash_resolution && std::isfinite(g.phi));
        return;
      }
      if (r.job()[0].kind() == contimo_msgs::JOB_DESIGN) {
        wire::DesignGoal g;
        CONTIMO_FUZZ_CHECK(!wire::parse_design_goal(r.motion_spec(), &g));
        CONTIMO_FUZZ_CHECK(g.study.slice_index < g.study.slice_count && g.study.slice_count <= wire::max_slices);
        CONTIMO_FUZZ_CHECK(g.study.resolution == 0.0 || (g.study.resolution >= wire::min_design_resolution &&
                                                         g.study.resolution <= wire::max_design_resolution));
        // make_design_job's first robot check: the grid of designs for each robot, bounded by max_designs.
        for (const RobotModel* m : {fuzz::robots().cdr.get(), fuzz::robots().planar.get()}) {
          std::string problem;
          CONTIMO_FUZZ_CHECK(design_grid(m->description(), g.study, problem).size() <= wire::max_designs);
        }
        return;
      }
      // JobManager::start: the goal for the robot's type, then the grid size against the daemon's cell limit.
      for (const RobotModel* m : {fuzz::robots().cdr.get(), fuzz::robots().planar.get()}) {
        const WorkspaceRequest w = wire::to_workspace(r.job()[0], m->type());
        CONTIMO_FUZZ_CHECK(w.resolution >= wire::min_workspace_resolution && w.resolution <= wire::max_workspace_resolution);
        (void)workspace_cells(*m, w);
      }
      return;
    }
    default:
      CONTIMO_FUZZ_CHECK(false && "validate() passed an operation the engine does not handle");
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static eprosima::fastdds::dds::TypeSupport request_type = contimo::idl::request_type();
  (void)contimo::fuzz::robots();
  SerializedPayload_t payload;
  contimo::fuzz::fill_payload(data, size, payload);
  contimo_msgs::Request request;
  if (!request_type.deserialize(&payload, &request)) return 0;  // dropped and counted: what the daemon does
  if (auto problem = contimo::wire::validate(request)) {
    refusal_round_trip(request, *problem);
    return 0;
  }
  convert_valid(request);
  return 0;
}
