#include "contimo_service/jobs.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "contimo_service/caller.hpp"
#include "contimo_service/job_kind.hpp"
#include "contimo_service/robot_set.hpp"
#include "contimo_wire/job_wire.hpp"
#include "contimo_wire/wire.hpp"

namespace contimo::service {

struct JobManager::Job {
  std::uint64_t id = 0;
  contimo_msgs::Request start;  // ids, robot and goal of the start request (feedback goes to its route)
  Route route;
  std::string participant;  // participant_hex of the starter: only it may cancel; its leaving cancels the job
  std::unique_ptr<JobKind> work;  // the kind's goal, its work and, once completed, its result
  int32_t kind = contimo_msgs::JOB_WORKSPACE;
  Clock::time_point started = Clock::now();
  std::atomic<bool> cancel{false};
  std::atomic<bool> timed_out{false};
  std::atomic<bool> done{false};
  std::atomic<double> progress{0.0};
  // Under the manager's mutex:
  int32_t state = contimo_msgs::JOB_RUNNING;
  Clock::time_point finished{};
  double elapsed_s = 0.0;
  std::string message;
  std::thread thread;
};

namespace {

void set(contimo_msgs::Reply& r, wire::Code code, std::string message) {
  r.status(static_cast<int32_t>(code));
  r.message(std::move(message));
}

double seconds(Clock::duration d) { return std::chrono::duration<double>(d).count(); }

}  // namespace

JobManager::JobManager(JobConfig config, Send send)
    : config_(config), send_(std::move(send)), ids_(std::random_device{}()) {}

JobManager::~JobManager() { stop(); }

std::shared_ptr<JobManager::Job> JobManager::find(std::uint64_t id) {
  std::lock_guard<std::mutex> lock(mutex_);
  auto it = jobs_.find(id);
  return it == jobs_.end() ? nullptr : it->second;
}

void JobManager::describe(const Job& job, contimo_msgs::JobReply& out) const {  // the result: fill_result
  out.job_id(job.id);
  out.kind(job.kind);
  out.state(job.state);
  out.progress(job.progress.load());
  out.elapsed_s(job.state == contimo_msgs::JOB_RUNNING ? seconds(Clock::now() - job.started) : job.elapsed_s);
}

void JobManager::submit(const Work& work, contimo_msgs::Reply& r) {
  const contimo_msgs::Request& request = work.request;
  if (request.op() == contimo_msgs::OP_JOB_START) {
    start(work, r);
    return;
  }
  expire();
  std::shared_ptr<Job> job = find(request.job_id());
  const char* op = wire::to_string(request.op());
  if (!job) {
    set(r, wire::Code::invalid_request,
        std::string(op) + ": unknown or expired job id " + std::to_string(request.job_id()) +
               " (finished jobs are kept " + std::to_string(config_.ttl.count() / 1000) + " s)");
    return;
  }
  if (request.op() == contimo_msgs::OP_JOB_CANCEL) {
    if (job->participant != participant_hex(work.route.writer_guid().guidPrefix)) {
      set(r, wire::Code::invalid_request,
          "job_cancel: only the client that started job " + std::to_string(request.job_id()) + " may cancel it");
      return;
    }
    job->cancel.store(true);  // polled by the job every 10 ms
  }
  set(r, wire::Code::ok, "");
  contimo_msgs::JobReply jr;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    describe(*job, jr);
    // A completed job's kind is never touched again by its thread (done, under this mutex): read it here.
    if (request.op() == contimo_msgs::OP_JOB_RESULT && job->state == contimo_msgs::JOB_COMPLETED)
      job->work->fill_result(jr, r);
    if (request.op() == contimo_msgs::OP_JOB_CANCEL && job->state == contimo_msgs::JOB_RUNNING)
      r.message("cancel requested: the job's final feedback says when it stopped");
    else if (job->state != contimo_msgs::JOB_RUNNING)
      r.message(job->message);
  }
  r.job({jr});
}

void JobManager::start(const Work& work, contimo_msgs::Reply& r) {
  const contimo_msgs::Request& request = work.request;
  auto job = std::make_shared<Job>();
  job->start = request;
  job->route = work.route;
  job->participant = participant_hex(work.route.writer_guid().guidPrefix);
  job->kind = request.job()[0].kind();
  PreparedJob prepared = make_job(work, config_);  // the kind checks its goal against this daemon (robot, limits)
  if (!prepared.job) {
    set(r, wire::Code::invalid_request, std::move(prepared.refusal));
    return;
  }
  job->work = std::move(prepared.job);
  job->start.motion_spec({});  // the goal (up to 64 KiB of measurements) is the kind's now; keep only the ids
  expire();
  std::unique_lock<std::mutex> lock(mutex_);
  if (stopped_) {
    set(r, wire::Code::shutting_down, "job_start: the service is shutting down");
    return;
  }
  int running = 0;
  for (const auto& [id, j] : jobs_) running += j->state == contimo_msgs::JOB_RUNNING;
  if (running >= config_.max_running) {
    set(r, wire::Code::overloaded,
        "job_start: " + std::to_string(running) + " job(s) running, the most this daemon runs at once; retry later");
    return;
  }
  do job->id = ids_() >> 1;  // random, so ids are not guessable from one's own; 63 bits, never 0
  while (job->id == 0 || jobs_.count(job->id));
  jobs_.emplace(job->id, job);
  contimo_msgs::JobReply jr;
  describe(*job, jr);
  job->thread = std::thread([this, job] { run(job); });
  lock.unlock();
  set(r, wire::Code::ok, "");
  r.job({jr});
}

void JobManager::run(const std::shared_ptr<Job>& job) {
  auto feedback = [&](int32_t state, const std::string& message) {
    contimo_msgs::Reply r;
    set(r, wire::Code::ok, message);
    r.client_id(job->start.client_id());
    r.request_id(job->start.request_id());
    r.op(contimo_msgs::OP_JOB_FEEDBACK);
    r.sent_ns(job->start.sent_ns());
    contimo_msgs::JobReply jr;
    jr.job_id(job->id);
    jr.kind(job->kind);
    jr.state(state);
    jr.progress(job->progress.load());
    jr.elapsed_s(seconds(Clock::now() - job->started));
    r.job({jr});
    send_(job->route, r);
  };
  Clock::time_point last_sent{};
  // Every kind calls this from this thread: the time limit, and feedback at most every period.
  auto progress = [&](double fraction) {
    job->progress.store(std::clamp(fraction, 0.0, 1.0));
    const auto now = Clock::now();
    if (now - job->started > config_.max_duration && !job->cancel.load()) {
      job->timed_out.store(true);
      job->cancel.store(true);
    }
    if (now - last_sent >= config_.feedback_period) {
      last_sent = now;
      feedback(contimo_msgs::JOB_RUNNING, "");
    }
    return !job->cancel.load();
  };
  std::string message;
  Status status = Status::internal;
  try {
    status = job->work->run(progress, job->cancel, message);
  } catch (const std::exception& e) {  // kinds do not throw; if one did, the daemon must not go with it
    message = e.what();
  }
  int32_t state = contimo_msgs::JOB_FAILED;
  if (status == Status::ok) {
    state = contimo_msgs::JOB_COMPLETED;
    message.clear();
  } else if (status == Status::cancelled && job->timed_out.load()) {
    message = "the job ran longer than this daemon's limit of " +
              std::to_string(config_.max_duration.count() / 1000) + " s";
  } else if (status == Status::cancelled) {
    state = contimo_msgs::JOB_CANCELLED;
  }
  {
    std::lock_guard<std::mutex> lock(mutex_);
    job->message = message;
    job->elapsed_s = seconds(Clock::now() - job->started);
    job->finished = Clock::now();
    job->state = state;
  }
  job->done.store(true);
  feedback(state, message);  // the final one: completed (collect with job_result), cancelled or failed
}

void JobManager::expire(Clock::time_point now) {
  std::vector<std::shared_ptr<Job>> gone;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    std::vector<std::pair<Clock::time_point, std::uint64_t>> finished;
    for (auto it = jobs_.begin(); it != jobs_.end();) {
      Job& j = *it->second;
      if (j.state != contimo_msgs::JOB_RUNNING && now - j.finished > config_.ttl) {
        gone.push_back(it->second);
        it = jobs_.erase(it);
        continue;
      }
      if (j.state != contimo_msgs::JOB_RUNNING) finished.emplace_back(j.finished, it->first);
      ++it;
    }
    std::sort(finished.begin(), finished.end());
    for (std::size_t k = 0; finished.size() - k > config_.max_kept; ++k) {
      gone.push_back(jobs_[finished[k].second]);
      jobs_.erase(finished[k].second);
    }
  }
  // A finished job's thread has at most its last feedback left to send: joining is quick. Outside the lock.
  for (auto& j : gone)
    if (j->thread.joinable()) j->thread.join();
}

void JobManager::stop() {
  std::vector<std::shared_ptr<Job>> all;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stopped_ = true;
    for (auto& [id, j] : jobs_) {
      j->cancel.store(true);
      all.push_back(j);
    }
    jobs_.clear();  // taken out of the map, so a concurrent expire() cannot join the same threads
  }
  for (auto& j : all)
    if (j->thread.joinable()) j->thread.join();
}

void JobManager::cancel_owned_by(const std::string& participant) {
  std::lock_guard<std::mutex> lock(mutex_);
  for (auto& [id, j] : jobs_)
    if (j->participant == participant && j->state == contimo_msgs::JOB_RUNNING && !j->cancel.exchange(true))
      ++orphans_cancelled_;
}

std::uint64_t JobManager::orphans_cancelled() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return orphans_cancelled_;
}

int JobManager::running() const {
  std::lock_guard<std::mutex> lock(mutex_);
  int n = 0;
  for (const auto& [id, j] : jobs_) n += j->state == contimo_msgs::JOB_RUNNING;
  return n;
}

int JobManager::kept() const {
  std::lock_guard<std::mutex> lock(mutex_);
  int n = 0;
  for (const auto& [id, j] : jobs_) n += j->state != contimo_msgs::JOB_RUNNING;
  return n;
}

}  // namespace contimo::service
