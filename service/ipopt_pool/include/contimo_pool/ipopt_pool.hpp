#pragma once
//! A pool of pre-started `contimo-ipopt-worker` processes for constrained IK. Ipopt 3.11 with MUMPS is not
//! thread-safe and can crash (even exit 0): each worker process runs one Ipopt at a time, so solves run in
//! parallel across processes and a crash, hang or exit takes down only that worker, which is replaced.
//! Thread-safe: any number of threads may call solve(). No DDS, no logging.

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <mutex>
#include <string>
#include <vector>

#include "contimo/constrained_ik.hpp"

namespace contimo::pool {

using Clock = std::chrono::steady_clock;

struct PoolConfig {
  std::string worker_path;         //!< the worker executable; empty: default_worker_path()
  int workers = 2;                 //!< processes (each solves one request at a time)
  std::string robot_dir;           //!< passed to the workers (--robot-dir); empty: their default
  bool allow_fault_injection = false;  //!< tests only: workers obey a request's `fault`
  std::chrono::milliseconds start_timeout{10000};  //!< for a worker to load its robots and say ready
};

struct PoolReply {
  //! How the pool request ended: ok (the worker answered; see result.solution.status), deadline_exceeded (no
  //! answer, or no free worker, before the deadline; a hung worker was replaced), internal (the worker crashed,
  //! exited or sent garbage; it was replaced) or shutting_down (the pool is being destroyed).
  Status status = Status::internal;
  std::string message;            //!< empty when ok; what happened to the worker otherwise
  ConstrainedIkResult result;
  double solve_time_us = 0.0;     //!< measured in the worker
  double round_trip_us = 0.0;     //!< measured here, including waiting for a free worker
};

//! Counters for the status topic (monotonic since construction).
struct PoolCounters {
  std::uint64_t solved = 0;     //!< replies received
  std::uint64_t restarts = 0;   //!< workers replaced, for any reason
  std::uint64_t crashes = 0;    //!< killed by a signal (not by us)
  std::uint64_t exits = 0;      //!< exited on their own, with any status
  std::uint64_t hangs = 0;      //!< killed by us at a deadline
  std::uint64_t bad_replies = 0;
};

class IpoptPool {
 public:
  //! Starts every worker and waits until each is ready. Throws std::runtime_error if one cannot start.
  explicit IpoptPool(PoolConfig config);
  ~IpoptPool();  //!< closes the workers' pipes (they exit), kills any that linger
  IpoptPool(const IpoptPool&) = delete;
  IpoptPool& operator=(const IpoptPool&) = delete;

  //! Solves on the first free worker. Waits for one until `deadline`; never throws.
  //! `fault` ("crash", "hang", "exit0", "garbage") is for fault-injection tests and needs allow_fault_injection.
  PoolReply solve(const std::string& robot, const ConstrainedIkRequest& request, Clock::time_point deadline,
                  const std::string& fault = "");

  //! The robots changed (the daemon reloaded them on SIGHUP) and are now in `robot_dir`: every worker is
  //! restarted there, one at a time at its next use while idle (a busy one finishes its solve first). Requests in
  //! flight are not disturbed; the first request on each worker afterwards pays its start (tens of ms).
  void reload_robots(const std::string& robot_dir);
  //! Where workers started from now on load their robots (a replacement after a crash too); running ones stay.
  void set_robot_dir(const std::string& robot_dir);

  PoolCounters counters() const;
  std::uint64_t restarts() const { return restarts_.load(); }
  int size() const { return static_cast<int>(slots_.size()); }
  //! Worker process ids, for tests and diagnostics.
  std::vector<int> pids() const;

  //! $CONTIMO_IPOPT_WORKER, else `contimo-ipopt-worker` beside the running executable, else the build tree's.
  static std::string default_worker_path();

 private:
  struct Slot {
    int pid = -1, fd = -1;
    bool busy = false;
    std::uint64_t generation = 0;  // the robot directory's generation the worker loaded
  };
  void spawn(Slot& s);      // starts a worker and waits for its ready frame; throws on failure
  enum class Fault { died, hang, bad_reply };
  void retire(Slot& s, bool kill_first);               // closes, optionally kills, and reaps
  void replace(Slot& s, Fault fault, std::string& why);  // reaps (killing unless it died), counts, respawns

  PoolConfig config_;
  std::vector<Slot> slots_;
  mutable std::mutex mutex_;
  std::condition_variable idle_;
  bool stopping_ = false;
  std::uint64_t generation_ = 0;  // raised by reload_robots(); under mutex_
  std::string robot_dir_;         // what spawn() passes (--robot-dir); under mutex_
  std::atomic<std::uint64_t> solved_{0}, restarts_{0}, crashes_{0}, exits_{0}, hangs_{0}, bad_replies_{0};
};

}  // namespace contimo::pool
