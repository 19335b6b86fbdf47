// Job calls (start, result, cancel) and run_workspace_job, which drives one job from its feedback.
#include <condition_variable>
#include <map>
#include <mutex>

#include "contimo_client/client.hpp"
#include "contimo_client/raw.hpp"
#include "contimo_wire/job_wire.hpp"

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
  // Feedback may arrive before the start reply (the job starts sending at once): keep it per job id.
  struct Seen {
    std::mutex mutex;
    std::condition_variable cv;
    std::map<uint64_t, JobInfo> latest;
    uint64_t received = 0;  // feedback samples seen: progress is reported once per new one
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

  JobOutcome out;
  Result start = client.job_start_workspace(robot, request, o);
  out.code = start.code;
  out.message = start.message;
  const auto job = job_of(start);
  if (!start.ok() || !job) return out;
  out.job_id = job->job_id;
  out.state = job->state;
  bool cancel_sent = false;
  uint64_t reported = 0;
  auto last_poll = std::chrono::steady_clock::now();
  for (;;) {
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
    if (!wire::is_active(*out.state)) break;
    if (cancel && cancel->load() && !cancel_sent) {
      cancel_sent = true;
      Result c = client.job_cancel(out.job_id, o);
      if (!c.ok()) {
        out.code = c.code;
        out.message = c.message;
        return out;
      }
    }
    // Feedback is reliable, but a poll every 2 s keeps a lost daemon from hanging the caller forever.
    if (std::chrono::steady_clock::now() - last_poll > std::chrono::seconds(2)) {
      last_poll = std::chrono::steady_clock::now();
      Result p = client.job_result(out.job_id, o);
      if (!p.ok()) {
        out.code = p.code;
        out.message = p.message;
        return out;
      }
      if (const auto j = job_of(p); j && j->state != JobState::running) out.state = j->state;
    }
  }
  Result r = client.job_result(out.job_id, o);
  out.code = r.code;
  out.message = r.message;
  if (const auto j = job_of(r)) out.state = j->state;
  if (r.ok() && out.state == JobState::completed) {
    out.workspace = workspace_of(r);
    if (!out.workspace) {
      out.code = Code::internal;
      out.message = "the job's result is malformed (cell counts and bits disagree)";
    }
  }
  return out;
}

}  // namespace contimo::client
