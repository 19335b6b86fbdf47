// Calibrate and backlash jobs and the evaluate request (contimo_client/calibration.hpp).
#include "contimo_client/calibration.hpp"
#include "contimo_client/raw.hpp"
#include "job_driver.hpp"


namespace contimo::client {
namespace {

using detail::refused;
using detail::too_big;
using detail::start_json_job;

// nlohmann's dump() throws for text that is not UTF-8 (a CSV in Latin-1, a binary file).
template <class F>
std::optional<std::string> json_text(F&& make, std::string& error) {
  try {
    return make();
  } catch (const nlohmann::json::exception&) {
    error = "the measurements are not UTF-8 text";
    return std::nullopt;
  }
}

std::optional<nlohmann::json> object_in(const std::string& text) {
  nlohmann::json j = nlohmann::json::parse(text, nullptr, false);
  if (j.is_discarded() || !j.is_object()) return std::nullopt;
  return j;
}

JsonJobOutcome run_job(Client& client, const std::function<Result()>& start_job,
                       const std::function<std::optional<nlohmann::json>(const Result&)>& decode,
                       const std::function<void(double, double)>& progress, const std::atomic<bool>* cancel,
                       const CallOptions& o) {
  return detail::drive_jobs(client, {{start_job, 1.0}}, [&](std::size_t, const Result& r) { return decode(r); },
                            progress, cancel, o)
      .front();
}

}  // namespace

Result job_start_calibrate(Client& client, const std::string& robot, const wire::CalibrateGoal& goal,
                           const CallOptions& o) {
  std::string error;
  const auto text = json_text([&] { return wire::calibrate_goal_json(goal); }, error);
  if (!text) return refused("job_start (calibrate): " + error);
  return start_json_job(client, robot, contimo_msgs::JOB_CALIBRATE, *text, o);
}

Result job_start_backlash(Client& client, const std::string& robot, const wire::BacklashGoal& goal,
                          const CallOptions& o) {
  return start_json_job(client, robot, contimo_msgs::JOB_BACKLASH, wire::backlash_goal_json(goal), o);
}

Result evaluate(Client& client, const std::string& robot, const wire::EvaluateInput& input, const CallOptions& o) {
  std::string error;
  const auto text = json_text([&] { return wire::evaluate_input_json(input); }, error);
  if (!text) return refused("evaluate: " + error);
  if (auto r = too_big(*text, "evaluate")) return *r;
  contimo_msgs::Request r;
  r.op(contimo_msgs::OP_EVALUATE);
  r.robot(robot);
  r.motion_spec(*text);
  return raw::send_async(client, std::move(r), o).get();
}

namespace {
// A completed job of `kind` (JobInfo has no kind: the raw reply's job section does).
bool completed_job_of_kind(const Result& r, int32_t kind) {
  const contimo_msgs::Reply* reply = raw::reply_of(r);
  if (!r.ok() || !reply || reply->job().empty()) return false;
  return reply->job()[0].kind() == kind && reply->job()[0].state() == contimo_msgs::JOB_COMPLETED;
}
}  // namespace

std::optional<nlohmann::json> calibration_of(const Result& r) {
  if (!completed_job_of_kind(r, contimo_msgs::JOB_CALIBRATE)) return std::nullopt;
  auto out = object_in(r.description);
  if (!out || !out->contains("report") || !(*out)["report"].is_object()) return std::nullopt;
  return out;
}

std::optional<nlohmann::json> backlash_of(const Result& r) {
  if (!completed_job_of_kind(r, contimo_msgs::JOB_BACKLASH)) return std::nullopt;
  auto out = object_in(r.description);
  if (!out || !out->contains("cells")) return std::nullopt;
  return out;
}

std::optional<nlohmann::json> evaluation_of(const Result& r) {
  if (!r.ok()) return std::nullopt;
  auto out = object_in(r.description);
  if (!out || !out->contains("report") || !(*out)["report"].is_object()) return std::nullopt;
  return out;
}

JsonJobOutcome run_calibrate_job(Client& client, const std::string& robot, const wire::CalibrateGoal& goal,
                                 const std::function<void(double, double)>& progress, const std::atomic<bool>* cancel,
                                 const CallOptions& o) {
  return run_job(client, [&] { return job_start_calibrate(client, robot, goal, o); }, calibration_of, progress, cancel, o);
}

JsonJobOutcome run_backlash_job(Client& client, const std::string& robot, const wire::BacklashGoal& goal,
                                const std::function<void(double, double)>& progress, const std::atomic<bool>* cancel,
                                const CallOptions& o) {
  return run_job(client, [&] { return job_start_backlash(client, robot, goal, o); }, backlash_of, progress, cancel, o);
}

}  // namespace contimo::client
