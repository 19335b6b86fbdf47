#pragma once
//! Long-running jobs (workspace analysis, calibration, backlash map, design study: one JobKind each, job_kind.hpp) with the
//! goal/feedback/result/cancel pattern. Each running job has
//! its own thread; at most `max_running` run at once (more: overloaded). Progress goes to the client as
//! OP_JOB_FEEDBACK replies on the start request's route; finished results are kept for `ttl`, at most
//! `max_kept` of them, for OP_JOB_RESULT. Thread-safe; start/result/cancel never block on a job.
//! A job belongs to the participant that started it: only it may cancel the job, and the job is cancelled when
//! that participant leaves. Its result may be collected by anyone holding the (random, 63-bit) job id, which
//! only the starter's private reply topic carries.

#include <atomic>
#include <chrono>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <random>
#include <string>
#include <thread>

#include "contimo/robot_registry.hpp"
#include "contimo/workspace.hpp"
#include "contimo_service/work.hpp"

namespace contimo::service {

struct JobConfig {
  int max_running = 1;                        //!< jobs computing at once (each uses `threads` cores)
  std::size_t max_kept = 32;                  //!< finished jobs kept for collection; the oldest go first
  std::chrono::milliseconds ttl{std::chrono::minutes(10)};  //!< a finished job's result is kept this long
  std::chrono::milliseconds feedback_period{std::chrono::milliseconds(250)};  //!< at most this often
  std::chrono::milliseconds max_duration{std::chrono::minutes(30)};  //!< a job running longer fails (--job-max-s)
  std::uint64_t max_cells = 20'000'000;       //!< grid cells of one workspace job (~1 byte each while running)
  int threads = 1;                            //!< threads per job: grid rows, or designs (the solver threads keep the rest)
};

class JobManager {
 public:
  //! Sends a feedback reply as it is (ids and op already set). Thread-safe.
  using Send = std::function<void(const Route&, contimo_msgs::Reply&)>;

  JobManager(JobConfig config, Send send);
  ~JobManager();  //!< stop()
  JobManager(const JobManager&) = delete;
  JobManager& operator=(const JobManager&) = delete;

  //! OP_JOB_START, OP_JOB_RESULT, OP_JOB_CANCEL (validated by wire::validate): fills the reply (status, message,
  //! job section) at once; a started job runs on its own thread and sends its feedback with Send.
  void submit(const Work& work, contimo_msgs::Reply& reply);
  //! Cancels every running job and joins their threads (each sends its final feedback). Idempotent.
  void stop();
  //! Drops results past their TTL and joins finished threads (the status loop calls it every second).
  void expire(Clock::time_point now = Clock::now());

  //! Cancels the running jobs started by this participant (participant_hex): their client has gone.
  void cancel_owned_by(const std::string& participant);
  std::uint64_t orphans_cancelled() const;  //!< jobs cancelled because their client went away

  int running() const;
  int kept() const;  //!< finished jobs still kept

 private:
  struct Job;
  void start(const Work& work, contimo_msgs::Reply& reply);
  void run(const std::shared_ptr<Job>& job);
  void describe(const Job& job, contimo_msgs::JobReply& out) const;
  std::shared_ptr<Job> find(std::uint64_t id);

  JobConfig config_;
  Send send_;
  mutable std::mutex mutex_;
  std::map<std::uint64_t, std::shared_ptr<Job>> jobs_;
  std::mt19937_64 ids_;
  bool stopped_ = false;
  std::uint64_t orphans_cancelled_ = 0;
};

}  // namespace contimo::service
