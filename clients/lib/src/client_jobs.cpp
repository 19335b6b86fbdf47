// Job calls (start, result, cancel) and run_workspace_job, which drives one job from its feedback.
#include "contimo_client/client.hpp"
#include "contimo_client/raw.hpp"
#include "contimo_wire/job_wire.hpp"
#include "job_driver.hpp"

namespace contimo::client {

Result Client::job_start_workspace(const std::string& robot, const WorkspaceRequest& request, const CallOptions& o) {
  contimo_msgs::Request r;
  r.op(contimo_msgs::OP_JOB_START);
  r.robot(robot);
  r.job({wire::workspace_goal(request)});
  return raw::send_async(*this, std::move(r), o).get();
}

namespace {
contimo_msgs::Request job_request(contimo_msgs::Operation op, uint64_t id) {
  contimo_msgs::Request r;
  r.op(op);
  r.job_id(id);
  return r;
}
}  // namespace

Result Client::job_result(uint64_t job_id, const CallOptions& o) {
  return raw::send_async(*this, job_request(contimo_msgs::OP_JOB_RESULT, job_id), o).get();
}

Result Client::job_cancel(uint64_t job_id, const CallOptions& o) {
  return raw::send_async(*this, job_request(contimo_msgs::OP_JOB_CANCEL, job_id), o).get();
}

std::optional<JobInfo> job_of(const Result& r) {
  if (!r.reply || r.reply->msg.job().empty()) return std::nullopt;
  return raw::to_job_info(r.reply->msg.job()[0]);
}

std::optional<WorkspaceResult> workspace_of(const Result& r) {
  if (!r.reply || r.reply->msg.job().empty() || r.reply->msg.job()[0].workspace().empty()) return std::nullopt;
  return wire::from_msg(r.reply->msg.job()[0].workspace()[0]);
}

JobOutcome run_workspace_job(Client& client, const std::string& robot, const WorkspaceRequest& request,
                             const std::function<void(double, double)>& progress, const std::atomic<bool>* cancel,
                             const CallOptions& o) {
  // The one job driver (job_driver.hpp); the workspace is decoded once, as the driver collects the result, and
  // the driver's own JSON result is only the marker that it decoded.
  std::optional<WorkspaceResult> workspace;
  bool malformed = false;
  const JsonJobOutcome j = detail::drive_jobs(
      client, {{[&] { return client.job_start_workspace(robot, request, o); }, 1.0}},
      [&](std::size_t, const Result& r) -> std::optional<nlohmann::json> {
        workspace = workspace_of(r);
        malformed = !workspace;
        if (malformed) return std::nullopt;
        return nlohmann::json::object();
      },
      progress, cancel, o).front();
  JobOutcome out;
  out.code = j.code;
  out.message = malformed ? "the job's result is malformed (cell counts and bits disagree)" : j.message;
  out.job_id = j.job_id;
  out.state = j.state;
  if (j.result) out.workspace = std::move(workspace);
  return out;
}

}  // namespace contimo::client
