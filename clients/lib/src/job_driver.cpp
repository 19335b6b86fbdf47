// drive_jobs (job_driver.hpp).
#include "job_driver.hpp"

#include <algorithm>
#include <condition_variable>
#include <map>
#include <mutex>

#include "contimo_client/raw.hpp"
#include "contimo_wire/job_state.hpp"

namespace contimo::client::detail {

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

Result start_json_job(Client& client, const std::string& robot, int32_t kind, const std::string& goal, const CallOptions& o) {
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


std::vector<JsonJobOutcome> drive_jobs(Client& client, const std::vector<DrivenJob>& jobs,
                                       const std::function<std::optional<nlohmann::json>(std::size_t job, const Result&)>& decode,
                                       const std::function<void(double, double)>& progress,
                                       const std::atomic<bool>* cancel, const CallOptions& o) {
  // Feedback may arrive before the start reply (a job starts sending at once): keep the latest per job id,
  // with a count so that each new sample is reported once.
  struct Seen {
    std::mutex mutex;
    std::condition_variable cv;
    std::map<uint64_t, std::pair<JobInfo, uint64_t>> latest;
  };
  auto seen = std::make_shared<Seen>();
  client.on_feedback([seen](const JobInfo& j) {
    {
      std::lock_guard<std::mutex> lock(seen->mutex);
      auto& [info, count] = seen->latest[j.job_id];
      info = j;
      ++count;
    }
    seen->cv.notify_all();
  });
  struct Unhook {
    Client& c;
    ~Unhook() { c.on_feedback({}); }
  } unhook{client};

  std::vector<JsonJobOutcome> out(jobs.size());
  auto active = [&](const JsonJobOutcome& j) { return j.state && wire::is_active(*j.state); };
  auto cancel_started = [&] {
    for (JsonJobOutcome& j : out)
      if (active(j)) client.job_cancel(j.job_id, o);
  };
  for (std::size_t i = 0; i < jobs.size(); ++i) {
    const Result started = jobs[i].start();
    out[i].code = started.code;
    out[i].message = started.message;
    const auto job = job_of(started);
    if (!started.ok() || !job) {
      cancel_started();
      return out;
    }
    out[i].job_id = job->job_id;
    out[i].state = job->state;
  }

  std::vector<double> fraction(jobs.size(), 0.0), elapsed(jobs.size(), 0.0);
  std::vector<uint64_t> reported(jobs.size(), 0);
  double total_weight = 0.0;
  for (const DrivenJob& j : jobs) total_weight += j.weight;
  bool cancel_sent = false;
  auto last_poll = std::chrono::steady_clock::now();
  while (std::any_of(out.begin(), out.end(), active)) {
    bool fresh = false;
    {
      std::unique_lock<std::mutex> lock(seen->mutex);
      seen->cv.wait_for(lock, std::chrono::milliseconds(20));
      for (std::size_t i = 0; i < out.size(); ++i) {
        const auto it = seen->latest.find(out[i].job_id);
        if (it == seen->latest.end() || it->second.second == reported[i]) continue;
        reported[i] = it->second.second;
        out[i].state = it->second.first.state;
        fraction[i] = it->second.first.progress;
        elapsed[i] = it->second.first.elapsed_s;
        fresh = true;
      }
    }
    if (fresh && progress) {
      double sum = 0.0;
      for (std::size_t i = 0; i < out.size(); ++i) sum += jobs[i].weight * fraction[i];
      progress(total_weight > 0.0 ? sum / total_weight : 1.0, *std::max_element(elapsed.begin(), elapsed.end()));
    }
    if (cancel && cancel->load() && !cancel_sent) {
      cancel_sent = true;
      for (JsonJobOutcome& j : out) {
        if (!active(j)) continue;
        const Result c = client.job_cancel(j.job_id, o);
        if (!c.ok()) {
          j.code = c.code;
          j.message = c.message;
          cancel_started();  // the others too: none is left running for nobody
          return out;
        }
      }
    }
    // Feedback is reliable, but a poll every 2 s keeps a lost daemon from hanging the caller forever.
    if (std::chrono::steady_clock::now() - last_poll > std::chrono::seconds(2)) {
      last_poll = std::chrono::steady_clock::now();
      for (JsonJobOutcome& j : out) {
        if (!active(j)) continue;
        const Result p = client.job_result(j.job_id, o);
        if (!p.ok()) {
          j.code = p.code;
          j.message = p.message;
          cancel_started();  // a lost daemon's job fails the lot: the others stop rather than run for nobody
          return out;
        }
        if (const auto info = job_of(p); info && !wire::is_active(info->state)) j.state = info->state;
      }
    }
  }
  for (JsonJobOutcome& j : out) {
    const Result r = client.job_result(j.job_id, o);
    j.code = r.code;
    j.message = r.message;
    if (const auto info = job_of(r)) j.state = info->state;
    if (r.ok() && j.state == JobState::completed) {
      j.result = decode(static_cast<std::size_t>(&j - out.data()), r);
      if (!j.result) {
        j.code = Code::internal;
        j.message = "the job's result is malformed (not the JSON object its kind sends)";
      }
    }
  }
  return out;
}

}  // namespace contimo::client::detail
