// Jobs over HTTP: POST /v1/jobs starts a workspace, calibrate, backlash or design job on the daemon (202 and its id),
// GET /v1/jobs lists this gateway's jobs, GET /v1/jobs/{id} says where one stands and, once completed, carries
// its result (the JSON `contimo workspace/calibrate/backlash/design --json` prints; ?svg=1 adds a workspace picture),
// DELETE /v1/jobs/{id} cancels it.
#include "contimo_cli/json_output.hpp"
#include "contimo_cli/dds_errors.hpp"
#include "contimo_client/calibration.hpp"
#include "contimo_client/design.hpp"
#include "gateway.hpp"
#include "requests.hpp"
// After every other header: <resolv.h>, which it includes, defines _res, a name Eigen uses.
#include <httplib.h>

namespace contimo::gateway {

using nlohmann::json;

namespace {

uint64_t job_id_of(const httplib::Request& req) {
  try {
    return std::stoull(req.matches[1]);
  } catch (const std::exception&) {
    throw BadRequest("job id: not a number");
  }
}

//! The job's JSON: its table entry when this gateway started it, else what the reply says.
json job_json(const std::optional<JobTable::Entry>& entry, const client::JobInfo& info) {
  if (!entry) return {{"job_id", std::to_string(info.job_id)}, {"state", wire::to_string(info.state)}, {"progress", info.progress},
                      {"elapsed_s", info.elapsed_s}};
  JobTable::Entry e = *entry;
  e.info = info;
  return JobTable::to_json(e);
}

//! A job call the daemon refused: an unknown (or expired) id is 404, other refusals (another client's job to
//! cancel, a bad goal) 400.
Answer refused(const client::Result& r, const char* op) {
  const std::string message = cli::strip_op(r.message, op);
  const bool unknown = message.find("unknown or expired job id") != std::string::npos;
  return {unknown ? 404 : 400, json{{"error", message}, {"status", wire::to_string(r.code)}}};
}

}  // namespace

Answer Gateway::job_start(const httplib::Request& req) {
  const json body = parse_body(req.body);
  const std::string robot = robot_of(body);
  if (auto a = unavailable()) return *a;
  Answer err;
  const auto d = description(robot, err);
  if (!d) return err;
  const JobStart start = gateway::job_start(body, d->type == RobotType::cdr ? 0.005 : 0.001);  // the CLI's defaults
  const client::Result r = daemon("job_start", [&] {
    switch (start.kind) {
      case JobStart::Kind::calibrate: return client::job_start_calibrate(client_, robot, start.calibrate, call_);
      case JobStart::Kind::backlash: return client::job_start_backlash(client_, robot, start.backlash, call_);
      case JobStart::Kind::design: return client::job_start_design(client_, robot, start.design, call_);
      case JobStart::Kind::workspace: break;
    }
    return client_.job_start_workspace(robot, start.workspace, call_);
  });
  if (auto f = failure(r, "job_start")) return *f;
  const auto info = client::job_of(r);
  if (!r.ok() || !info) return refused(r, "job_start");
  JobTable::Entry e;
  e.job_id = info->job_id;
  e.kind = to_string(start.kind);
  e.robot = robot;
  e.info = *info;
  e.resolution = start.workspace.resolution;
  e.started = std::chrono::system_clock::now();
  jobs_.started(e);
  return {202, JobTable::to_json(e)};
}

Answer Gateway::job_list(const httplib::Request&) { return {200, json{{"jobs", jobs_.json()}}}; }

Answer Gateway::job_get(const httplib::Request& req) {
  const uint64_t id = job_id_of(req);
  if (auto a = unavailable()) return *a;
  const client::Result r = daemon("job_result", [&] { return client_.job_result(id, call_); });
  if (auto f = failure(r, "job_result")) return *f;
  const auto info = client::job_of(r);
  if (!info) return refused(r, "job_result");
  jobs_.update(*info);
  const auto entry = jobs_.find(id);
  json j = job_json(entry, *info);
  if (info->state == client::JobState::completed) {
    if (const auto w = client::workspace_of(r)) {
      j["result"] = cli::workspace_object(entry ? entry->robot : "", w->robot == RobotType::cdr, w->resolution, {*w});
      if (req.get_param_value("svg") == "1") j["svg"] = workspace_svg(*w);
    } else if (auto c = client::calibration_of(r)) {
      j["result"] = std::move(*c);
    } else if (auto b = client::backlash_of(r)) {
      j["result"] = std::move(*b);
    } else if (auto d = client::design_of(r)) {
      j["result"] = cli::design_object(*d);  // `contimo design --json`'s designs and optimum
    }
  }
  if (!r.message.empty()) j["message"] = r.message;
  return {200, j};
}

Answer Gateway::job_cancel(const httplib::Request& req) {
  const uint64_t id = job_id_of(req);
  if (auto a = unavailable()) return *a;
  const client::Result r = daemon("job_cancel", [&] { return client_.job_cancel(id, call_); });
  if (auto f = failure(r, "job_cancel")) return *f;
  const auto info = client::job_of(r);
  if (!r.ok() || !info) return refused(r, "job_cancel");
  jobs_.cancel_requested(id);
  jobs_.update(*info);
  return {200, job_json(jobs_.find(id), *info)};
}

}  // namespace contimo::gateway
