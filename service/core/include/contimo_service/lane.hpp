#pragma once
//! One lane of the engine: a fair bounded queue (fair_queue.hpp), its own threads, admission, deadlines (never a
//! late success) and drain on stop. The engine runs two, the solver workers and the constrained-IK lane (whose
//! threads each drive one Ipopt worker process); a later kind of work gets a lane of its own, not a copy of this
//! loop. The lane answers what it refuses or drops itself (overloaded, deadline_exceeded, shutting_down); a
//! request it takes goes to the lane's handler on a lane thread.

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstddef>
#include <functional>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "contimo_service/fair_queue.hpp"
#include "contimo_service/work.hpp"
#include "contimo_wire/wire.hpp"

namespace contimo::service {

class Lane {
 public:
  struct Config {
    std::string queue_name;   //!< in messages: "request queue", "constrained-IK queue"
    std::string items;        //!< in messages: "requests", "constrained requests"
    std::size_t capacity = 256;
    std::size_t per_caller = 128;
    std::size_t heavy_per_caller = 1;
    std::size_t threads = 1;
    std::chrono::milliseconds drain_budget{500};  //!< at stop: queued work is still solved this long
  };
  //! Solves one request on lane thread `index` (0..threads-1) into `reply` (status and result fields). The lane
  //! has checked the deadline before and checks it again after.
  using Handle = std::function<void(std::size_t index, const Work& work, contimo_msgs::Reply& reply)>;
  //! Sends a reply for a request (fills ids and op, records metrics). Thread-safe.
  using Finish = std::function<void(const Work& work, contimo_msgs::Reply& reply)>;

  //! `in_flight` counts the requests on this lane's threads (shared by the engine's lanes).
  Lane(Config config, Handle handle, Finish finish, std::atomic<int>& in_flight);
  ~Lane();  //!< stop(true)
  Lane(const Lane&) = delete;
  Lane& operator=(const Lane&) = delete;

  void start();
  //! Queues the request (`heavy`: a plan, see FairQueue) or answers it at once: overloaded when the queue or the
  //! caller's share is full, shutting_down once stop() began. Never blocks on a solve.
  void submit(Work&& work, bool heavy);
  //! Stops admitting; queued work is solved within the drain budget, the rest answered shutting_down. With
  //! `join`, waits for the threads and answers whatever is still queued. Idempotent.
  void stop(bool join);

  std::size_t depth() const;
  std::size_t capacity() const { return config_.capacity; }
  std::size_t threads() const { return config_.threads; }

 private:
  void loop(std::size_t index);
  void answer(const Work& work, wire::Code code, const std::string& message);

  const Config config_;
  Handle handle_;
  Finish finish_;
  std::atomic<int>& in_flight_;

  mutable std::mutex mutex_;
  std::condition_variable cv_;
  FairQueue<Work> queue_;
  bool quit_ = false;
  Clock::time_point stop_time_{};
  std::vector<std::thread> threads_;
};

}  // namespace contimo::service
