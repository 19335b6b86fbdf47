#include "contimo_wire/wire.hpp"

#include "contimo_wire/calibration_validate.hpp"
#include "contimo_wire/constrained_wire.hpp"
#include "contimo_wire/job_wire.hpp"
#include "contimo_wire/kinetostatic_wire.hpp"

#include <cctype>
#include <cmath>

#include "array_conversions.hpp"
#include "reply_fields.hpp"

namespace contimo::wire {
namespace {

bool all_finite(const std::vector<double>& v) {
  for (double x : v)
    if (!std::isfinite(x)) return false;
  return true;
}

using arrays::get;
using arrays::put;
using arrays::vec3;

}  // namespace


int code_index(int32_t code) {
  for (int i = 0; i < code_count; ++i)
    if (static_cast<int32_t>(all_codes[i]) == code) return i;
  return code_count - 1;
}

const char* to_string(contimo_msgs::Operation op) {
  switch (op) {
    case contimo_msgs::OP_PING: return "ping";
    case contimo_msgs::OP_IK: return "ik";
    case contimo_msgs::OP_FK: return "fk";
    case contimo_msgs::OP_DESCRIBE: return "describe";
    case contimo_msgs::OP_PLAN: return "plan";
    case contimo_msgs::OP_JOB_START: return "job_start";
    case contimo_msgs::OP_JOB_RESULT: return "job_result";
    case contimo_msgs::OP_JOB_CANCEL: return "job_cancel";
    case contimo_msgs::OP_JOB_FEEDBACK: return "job_feedback";
    case contimo_msgs::OP_EVALUATE: return "evaluate";
  }
  return "unknown";
}

std::optional<contimo_msgs::Operation> parse_operation(const std::string& name) {
  for (int i = 0; i < operation_count; ++i) {
    const auto op = static_cast<contimo_msgs::Operation>(i);
    if (name == to_string(op)) return op;
  }
  return std::nullopt;
}

bool valid_client_id(const std::string& id) {
  if (id.empty() || id.size() > max_id_length) return false;
  for (char c : id)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' || c == '.')) return false;
  return true;
}

namespace {

std::optional<std::string> validate_vectors(const char* name, const contimo_msgs::Request& r) {
  if (r.input().size() != vector_length)
    return std::string(name) + ": input has " + std::to_string(r.input().size()) + " values, expected 3";
  if (!r.seed().empty() && r.seed().size() != vector_length)
    return std::string(name) + ": seed has " + std::to_string(r.seed().size()) + " values, expected 0 or 3";
  if (!all_finite(r.input())) return std::string(name) + ": input has a NaN or infinite component";
  if (!all_finite(r.seed())) return std::string(name) + ": seed has a NaN or infinite component";
  if (r.op() == contimo_msgs::OP_IK && r.input_kind() != 0) return "ik: input_kind must be 0 (the target pose)";
  if (r.op() == contimo_msgs::OP_FK && r.input_kind() != 0 && r.input_kind() != 1)
    return "fk: input_kind " + std::to_string(r.input_kind()) + " is neither 0 (actuation) nor 1 (curvature)";
  return std::nullopt;
}

// The model and its load section (kinetostatic_wire.cpp). Whether the robot is a CDR is the engine's check.
std::optional<std::string> validate_model(const char* name, const contimo_msgs::Request& r) {
  if (r.model() != contimo_msgs::MODEL_CONSTANT_CURVATURE && r.model() != contimo_msgs::MODEL_KINETOSTATIC)
    return std::string(name) + ": unknown model " + std::to_string(static_cast<uint32_t>(r.model()));
  return validate_kinetostatic(name, r);
}

}  // namespace

std::optional<std::string> validate(const contimo_msgs::Request& r) {
  if (r.client_id().empty()) return "client_id is empty";
  if (r.client_id().size() > max_id_length)
    return "client_id is longer than " + std::to_string(max_id_length) + " characters";
  if (!valid_client_id(r.client_id())) return "client_id may hold only letters, digits, '.', '_' and '-'";
  // fastddsgen 2.x's deserialize (Fast CDR 1.x) does not check a sequence against its IDL bound: a remote
  // participant's longer sequence arrives here. Refused for every operation (a feature section used to be read at
  // [0] only, so load/constrained/job of 2 or more were accepted).
  if (r.input().size() > max_vector_values || r.seed().size() > max_vector_values)
    return "input or seed has more than " + std::to_string(max_vector_values) + " values (the IDL bound)";
  if (r.load().size() > 1 || r.constrained().size() > 1 || r.job().size() > 1)
    return "a load, constrained or job section has more than 1 element (the IDL bound)";
  if (!r.load().empty() && r.load()[0].gravity_direction().size() > vector_length)
    return "load gravity_direction has more than 3 values (the IDL bound)";
  const auto op = static_cast<uint32_t>(r.op());
  if (op >= static_cast<uint32_t>(operation_count)) return "unknown operation " + std::to_string(op);
  if (r.op() == contimo_msgs::OP_JOB_FEEDBACK) return "job_feedback is a reply's operation, never a request's";
  if (r.op() == contimo_msgs::OP_PING) return std::nullopt;
  if (r.robot().size() > max_robot_name_length)
    return "robot name is longer than " + std::to_string(max_robot_name_length) + " characters";
  if (r.op() == contimo_msgs::OP_DESCRIBE) return std::nullopt;
  const char* name = to_string(r.op());
  if (r.op() == contimo_msgs::OP_JOB_RESULT || r.op() == contimo_msgs::OP_JOB_CANCEL) {
    if (r.job_id() == 0) return std::string(name) + ": job_id is 0 (use the id the job_start reply gave)";
    return std::nullopt;
  }
  if (r.robot().empty()) return std::string(name) + ": robot is empty";
  if (auto m = validate_model(name, r)) return m;
  switch (r.op()) {
    case contimo_msgs::OP_IK:
    case contimo_msgs::OP_FK:
      if (auto v = validate_vectors(name, r)) return v;
      return validate_constrained(r);  // constrained_wire.cpp
    case contimo_msgs::OP_PLAN:
      if (r.motion_spec().empty()) return "plan: motion_spec is empty (a JSON motion spec, see the README)";
      if (r.motion_spec().size() > max_motion_spec_length)
        return "plan: motion_spec is " + std::to_string(r.motion_spec().size()) + " bytes, more than " +
               std::to_string(max_motion_spec_length);
      return std::nullopt;
    case contimo_msgs::OP_JOB_START:
      return validate_job_goal(r);  // job_wire.cpp
    case contimo_msgs::OP_EVALUATE:
      return validate_evaluate(r);  // calibration_wire.cpp
    default:
      return std::nullopt;
  }
}

IkRequest to_ik(const contimo_msgs::Request& r) {
  IkRequest q;
  q.target = vec3(r.input());
  if (r.seed().size() == vector_length) q.seed = vec3(r.seed());
  return q;
}

FkRequest to_fk(const contimo_msgs::Request& r) {
  FkRequest q;
  q.input = vec3(r.input());
  q.kind = r.input_kind() == 1 ? FkInput::curvature : FkInput::actuation;
  if (r.seed().size() == vector_length) q.seed = vec3(r.seed());
  return q;
}

void fill_ik(const IkRequest& in, contimo_msgs::Request& out) {
  out.op(contimo_msgs::OP_IK);
  out.input_kind(0);
  out.input({in.target(0), in.target(1), in.target(2)});
  if (in.seed) out.seed({(*in.seed)(0), (*in.seed)(1), (*in.seed)(2)});
  else out.seed().clear();
}

void fill_fk(const FkRequest& in, contimo_msgs::Request& out) {
  out.op(contimo_msgs::OP_FK);
  out.input_kind(static_cast<int32_t>(in.kind));
  out.input({in.input(0), in.input(1), in.input(2)});
  if (in.seed) out.seed({(*in.seed)(0), (*in.seed)(1), (*in.seed)(2)});
  else out.seed().clear();
}

void fill_reply(const Solution& s, contimo_msgs::Reply& out) {
  out.status(static_cast<int32_t>(s.status));
  out.message(s.message);
  out.robot_type(static_cast<int32_t>(s.robot));
  put(s.pose, out.pose());
  put(s.actuation, out.actuation());
  put(s.bending_angle, out.bending_angle());
  put(s.bending_plane, out.bending_plane());
  put(s.curvature, out.curvature());
  for (std::size_t i = 0; i < 6; ++i) out.passive_angles()[i] = s.passive_angles[i];
  put(s.jacobian, out.jacobian());
  put(s.a, out.a());
  put(s.b, out.b());
  out.inverse_condition_a(s.singularity.inverse_condition_a);
  out.min_b(s.singularity.min_b);
  out.det_a_sign(s.singularity.det_a_sign);
  out.det_b_sign(s.singularity.det_b_sign);
  out.near_singular(s.singularity.near_singular);
  for (std::size_t i = 0; i < 3; ++i) out.roots_per_chain()[i] = s.roots_per_chain[i];
  out.iterations(s.iterations);
  out.residual(s.residual);
  reply_fields::put_limit(s.limit, s.seed_source, out);
}

Solution to_solution(const contimo_msgs::Reply& r) {
  Solution s;
  const int32_t st = r.status();
  s.status = st >= 0 && st <= 6 ? static_cast<Status>(st) : Status::invalid_request;
  s.message = r.message();
  s.robot = r.robot_type() == 1 ? RobotType::planar : RobotType::cdr;
  s.pose = get(r.pose());
  s.actuation = get(r.actuation());
  s.bending_angle = get(r.bending_angle());
  s.bending_plane = get(r.bending_plane());
  s.curvature = get(r.curvature());
  for (std::size_t i = 0; i < 6; ++i) s.passive_angles[i] = r.passive_angles()[i];
  s.jacobian = get(r.jacobian());
  s.a = get(r.a());
  s.b = get(r.b());
  s.singularity.inverse_condition_a = r.inverse_condition_a();
  s.singularity.min_b = r.min_b();
  s.singularity.det_a_sign = r.det_a_sign();
  s.singularity.det_b_sign = r.det_b_sign();
  s.singularity.near_singular = r.near_singular();
  for (std::size_t i = 0; i < 3; ++i) s.roots_per_chain[i] = r.roots_per_chain()[i];
  s.iterations = r.iterations();
  s.residual = r.residual();
  s.limit = reply_fields::get_limit(r);
  s.seed_source = reply_fields::get_seed_source(r);
  return s;
}

}  // namespace contimo::wire
