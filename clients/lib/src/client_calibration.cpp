// Calibrate and backlash jobs and the evaluate request (contimo_client/calibration.hpp).
#include "contimo_client/calibration.hpp"
#include "contimo_client/raw.hpp"

#include <condition_variable>
#include <map>
#include <mutex>

namespace contimo::client {
namespace {

Result refused(std::string message) {
  Result r;
  r.code = Code::invalid_request;
  r.message = std::move(message);
  return r;
}

// The goal's JSON, or the refusal the daemon would give (too big), without a round trip.
std::optional<Result> too_big(const std::string& text, const char* what) {
  if (text.size() <= wire::max_goal_length) return std::nullopt;
  return refused(std::string(what) + ": the goal is " + std::to_string(text.size()) + " bytes, more than " +
                 std::to_string(wire::max_goal_length) +
                 " (the measurements travel inline: use a smaller file, or --local)");
}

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

Result start(Client& client, const std::string& robot, int32_t kind, const std::string& goal, const CallOptions& o) {
  if (auto r = too_big(goal, "job_start")) return *r;
  contimo_msgs::Request r;
  r.op(contimo_msgs::OP_JOB_START);
  r.robot(robot);
  contimo_msgs::JobGoal g;
  g.kind(kind);
  r.job({g});
  r.motion_spec(goal);
  return raw::send_async(client, std::move(r), o).get();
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
  // Feedback may arrive before the start reply (the job starts sending at once): keep it per job id.
  struct Seen {
    std::mutex mutex;
    std::condition_variable cv;
    std::map<uint64_t, JobInfo> latest;
    uint64_t received = 0;
  };
  auto seen = std::make_shared<Seen>();
  client.on_feedback([seen](const JobInfo& j) {
    {
      std::lock_guard<std::mutex> lock(seen->mutex);
      seen->latest[j.job_id] = j;
      ++seen->received;
    }
    seen->cv.notify_all();
  });
  struct Unhook {
    Client& c;
    ~Unhook() { c.on_feedback({}); }
  } unhook{client};

  JsonJobOutcome out;
  const Result started = start_job();
  out.code = started.code;
  out.message = started.message;
  const auto job = job_of(started);
  if (!started.ok() || !job) return out;
  out.job_id = job->job_id;
  out.state = job->state;
  bool cancel_sent = false;
  uint64_t reported = 0;
  auto last_poll = std::chrono::steady_clock::now();
  while (wire::is_active(*out.state)) {
    std::optional<JobInfo> fb;
    {
      std::unique_lock<std::mutex> lock(seen->mutex);
      seen->cv.wait_for(lock, std::chrono::milliseconds(20));
      auto it = seen->latest.find(out.job_id);
      if (it != seen->latest.end() && seen->received != reported) fb = it->second;
      reported = seen->received;
    }
    if (fb) {
      out.state = fb->state;
      if (progress) progress(fb->progress, fb->elapsed_s);
    }
    if (cancel && cancel->load() && !cancel_sent) {
      cancel_sent = true;
      const Result c = client.job_cancel(out.job_id, o);
      if (!c.ok()) {
        out.code = c.code;
        out.message = c.message;
        return out;
      }
    }
    // Feedback is reliable, but a poll every 2 s keeps a lost daemon from hanging the caller forever.
    if (std::chrono::steady_clock::now() - last_poll > std::chrono::seconds(2)) {
      last_poll = std::chrono::steady_clock::now();
      const Result p = client.job_result(out.job_id, o);
      if (!p.ok()) {
        out.code = p.code;
        out.message = p.message;
        return out;
      }
      if (const auto j = job_of(p); j && !wire::is_active(j->state)) out.state = j->state;
    }
  }
  const Result r = client.job_result(out.job_id, o);
  out.code = r.code;
  out.message = r.message;
  if (const auto j = job_of(r)) out.state = j->state;
  if (r.ok() && out.state == JobState::completed) {
    out.result = decode(r);
    if (!out.result) {
      out.code = Code::internal;
      out.message = "the job's result is malformed (not the JSON object its kind sends)";
    }
  }
  return out;
}

}  // namespace

Result job_start_calibrate(Client& client, const std::string& robot, const wire::CalibrateGoal& goal,
                           const CallOptions& o) {
  std::string error;
  const auto text = json_text([&] { return wire::calibrate_goal_json(goal); }, error);
  if (!text) return refused("job_start (calibrate): " + error);
  return start(client, robot, contimo_msgs::JOB_CALIBRATE, *text, o);
}

Result job_start_backlash(Client& client, const std::string& robot, const wire::BacklashGoal& goal,
                          const CallOptions& o) {
  return start(client, robot, contimo_msgs::JOB_BACKLASH, wire::backlash_goal_json(goal), o);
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
