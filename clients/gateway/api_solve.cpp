// The solving part of the HTTP API: robots, ik, fk, plan. Each answer's body is what `contimo --json` prints for
// the same request (contimo_cli/json_output.hpp); a solver refusal (unreachable, limit_violation, singular, ...)
// is a 200 whose "status" says so, invalid input a 400, an unknown robot a 404.
#include "contimo/backlash.hpp"
#include "contimo_cli/json_output.hpp"
#include "gateway.hpp"
#include "requests.hpp"
// After every other header: <resolv.h>, which it includes, defines _res, a name Eigen uses.
#include <httplib.h>

namespace contimo::gateway {

using nlohmann::json;

namespace {
int http_status_of(Status s) { return s == Status::invalid_request ? 400 : 200; }
}  // namespace

Answer Gateway::robots(const httplib::Request&) {
  if (auto a = unavailable()) return *a;
  const client::Result r = daemon("robots", [&] { return client_.describe("", call_); });
  if (auto f = failure(r, "describe")) return *f;
  if (!r.ok()) return {502, json{{"error", "contimod: " + r.message}}};
  return {200, json{{"robots", json::parse(r.description)}}};
}

Answer Gateway::robot(const httplib::Request& req) {
  if (auto a = unavailable()) return *a;
  Answer err;
  const auto d = description(req.matches[1], err);
  if (!d) return err;
  return {200, json::parse(describe_json(*d, -1))};  // `contimo describe --json`
}

Answer Gateway::solution_answer(const std::string& robot, const char* command, const client::Result& r) {
  if (auto f = failure(r, command)) return *f;
  // `contimo --json` adds the backlash estimate (eq. 10) when the robot file has motors; so does this.
  std::optional<Vec3> backlash;
  if (r.solution.status == Status::ok) {
    Answer ignored;
    if (const auto d = description(robot, ignored)) backlash = backlash_error(*d, r.solution);
  }
  return {http_status_of(r.solution.status), cli::solution_object(robot, command, r.solution, r.solve_time_us, backlash)};
}

Answer Gateway::ik(const httplib::Request& req) {
  const json body = parse_body(req.body);
  const std::string robot = robot_of(body);
  const IkRequest request = ik_request(body);
  if (auto a = unavailable()) return *a;
  return solution_answer(robot, "ik", daemon("ik", [&] { return client_.ik(robot, request, call_); }));
}

Answer Gateway::fk(const httplib::Request& req) {
  const json body = parse_body(req.body);
  const std::string robot = robot_of(body);
  const FkRequest request = fk_request(body);
  if (auto a = unavailable()) return *a;
  return solution_answer(robot, "fk", daemon("fk", [&] { return client_.fk(robot, request, call_); }));
}

Answer Gateway::plan(const httplib::Request& req) {
  const json body = parse_body(req.body);
  const std::string robot = robot_of(body);
  const MotionSpec spec = plan_spec(body);
  std::string text;
  try {
    text = motion_spec_to_json(spec);  // as `contimo plan --spec` sends it: the daemon plans the same spec
  } catch (const std::invalid_argument& e) {
    throw BadRequest(std::string("spec: ") + e.what());
  }
  if (auto a = unavailable()) return *a;
  const client::Result r = daemon("plan", [&] { return client_.plan(robot, text, call_); });
  if (auto f = failure(r, "plan")) return *f;
  const Trajectory t = client::trajectory_of(r);
  return {http_status_of(t.status), cli::trajectory_object(robot, t)};
}

}  // namespace contimo::gateway
