#pragma once
//! The request path without DDS: validate, admit (the handler's lane: bounded queue, fair share, deadline),
//! hand to the operation's handler (handler.hpp), reply. The engine knows no operation: it routes by
//! handler_for() through a table. The DDS layer feeds it requests and gives it a ReplySink; tests give it a fake.

#include <array>
#include <atomic>
#include <cstdint>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "contimo_service/caller.hpp"
#include "contimo_service/engine_config.hpp"
#include "contimo_service/handler.hpp"
#include "contimo_service/jobs.hpp"
#include "contimo_service/lane.hpp"
#include "contimo_service/metrics.hpp"
#include "contimo_service/robot_set.hpp"
#include "contimo_service/robot_snapshots.hpp"
#include "contimo_service/warm_cache.hpp"

namespace contimo::service {

//! Sends a finished reply. Called from intake and worker threads concurrently: must be thread-safe.
class ReplySink {
 public:
  virtual ~ReplySink() = default;
  virtual void send(const Route& route, contimo_msgs::Reply& reply) = 0;
};

class ConstrainedHandler;  // handlers/handlers.hpp

class Engine {
 public:
  //! Loads the robots once (one immutable set for every thread) and starts the Ipopt worker processes.
  //! Throws RobotFileError, or std::runtime_error when an Ipopt worker cannot start.
  Engine(EngineConfig config, ReplySink& sink);
  ~Engine();
  Engine(const Engine&) = delete;
  Engine& operator=(const Engine&) = delete;

  void start();
  //! Takes one request from the transport. Refusals and intake handlers (describe, jobs) are answered at once
  //! on the calling thread; the rest is queued on its handler's lane or answered `overloaded`. Never throws,
  //! never blocks on a solve.
  void submit(contimo_msgs::Request&& request, const Route& route, Clock::time_point received = Clock::now());
  //! Stops admitting (new requests: shutting_down), drains the lanes within the drain budget, answers the
  //! rest shutting_down, joins the threads, cancels the jobs. Idempotent.
  void stop();

  //! What a reload did (SIGHUP): the new set's robots, or why the directory did not load.
  struct Reload {
    bool ok = false;
    std::string message;               //!< not ok: the RobotFileError (file and problem); ok: a note, if any
    std::vector<std::string> robots;   //!< the set served afterwards (the old one when not ok)
  };
  //! Loads the robot directory again and swaps the new set in for new requests; requests in flight keep the set
  //! they were admitted under. A directory that fails to load (any file) keeps the previous set served. The
  //! Ipopt workers restart one by one at their next use, so they load it too. Thread-safe; never throws.
  Reload reload_robots();
  std::uint64_t robot_reloads() const { return reloads_.load(); }          //!< successful reloads
  std::uint64_t robot_reload_failures() const { return reload_failures_.load(); }

  //! The robot set new requests are admitted under (requests in flight keep theirs).
  std::shared_ptr<const RobotSet> robot_set() const;
  std::vector<std::string> robots() const { return robot_set()->names(); }
  int workers() const { return static_cast<int>(solver_->threads()); }
  std::size_t queue_capacity() const { return config_.queue_capacity; }
  std::size_t queue_depth() const { return solver_->depth(); }
  int in_flight() const { return in_flight_.load(std::memory_order_relaxed); }
  bool stopping() const { return stopping_.load(); }
  const Metrics& metrics() const { return metrics_; }
  WarmCache& warm_cache() { return cache_; }
  int ipopt_workers() const;                //!< constrained-IK worker processes (0: off)
  std::uint64_t ipopt_restarts() const;     //!< workers replaced since start
  int jobs_running() const { return jobs_->running(); }
  int jobs_kept() const { return jobs_->kept(); }
  std::uint64_t jobs_orphaned() const { return jobs_->orphans_cancelled(); }
  //! Drops idle warm-start entries and expired job results (the status loop calls it every second).
  void expire_caches();
  //! A client's DDS participant left (or lost its liveliness): its running jobs are cancelled.
  void participant_gone(const eprosima::fastrtps::rtps::GuidPrefix_t& participant);

 private:
  Handler& handler(HandlerId id) const { return *handlers_[static_cast<std::size_t>(id)]; }
  Lane* lane_of(const Handler& h) const;
  //! Fills ids and op from the request, sends the reply, records the metrics.
  void finish(const Work& work, contimo_msgs::Reply& reply);
  void refuse(const Work& work, wire::Code code, std::string message);

  EngineConfig config_;
  ReplySink& sink_;
  mutable std::mutex robots_mutex_;  // guards the pointer only; the set itself is immutable
  std::shared_ptr<const RobotSet> robots_;
  std::mutex reload_mutex_;  // one reload at a time (a second SIGHUP while loading waits); guards snapshots_
  RobotSnapshots snapshots_;  // the served set's files, where the Ipopt workers load theirs
  std::atomic<std::uint64_t> reloads_{0}, reload_failures_{0};

  std::atomic<bool> stopping_{false};
  std::atomic<int> in_flight_{0};
  Metrics metrics_;
  WarmCache cache_;
  std::unique_ptr<JobManager> jobs_;
  std::array<std::unique_ptr<Handler>, handler_count> handlers_;
  ConstrainedHandler* constrained_ = nullptr;  // in handlers_
  std::unique_ptr<Lane> solver_;       // ik, fk, plan, ping: one thread per core
  std::unique_ptr<Lane> constrained_lane_;  // one thread per Ipopt worker process; null when they are off
};

}  // namespace contimo::service
