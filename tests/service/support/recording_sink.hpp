#pragma once
//! The engine tests' stand-in for the DDS reply writer: the Engine answers through a ReplySink, and this one keeps
//! every reply (with the time it came) so that a test can wait for them and look at them, without DDS.

#include <chrono>
#include <condition_variable>
#include <cstddef>
#include <cstdint>
#include <mutex>
#include <optional>
#include <vector>

#include "contimo_service/engine.hpp"

namespace contimo::service::test_support {

class RecordingSink : public ReplySink {
 public:
  using Ms = std::chrono::milliseconds;
  struct Received {
    contimo_msgs::Reply reply;
    Clock::time_point at;
  };

  //! `wait_bound` bounds every wait: a test that is missing replies fails after it instead of hanging.
  explicit RecordingSink(Ms wait_bound = Ms(10000)) : wait_bound_(wait_bound) {}

  void send(const Route&, contimo_msgs::Reply& reply) override {
    std::lock_guard<std::mutex> lock(mutex_);
    got_.push_back({reply, Clock::now()});
    cv_.notify_all();
  }

  //! Waits (bounded) for n replies in total; every reply so far, in arrival order (fewer than n on timeout).
  std::vector<contimo_msgs::Reply> wait(std::size_t n) {
    std::unique_lock<std::mutex> lock(mutex_);
    cv_.wait_for(lock, wait_bound_, [&] { return got_.size() >= n; });
    std::vector<contimo_msgs::Reply> replies;
    replies.reserve(got_.size());
    for (const Received& r : got_) replies.push_back(r.reply);
    return replies;
  }

  //! Waits (bounded by `timeout`) for the first reply that satisfies `pred`.
  template <class Pred>
  std::optional<Received> wait_for(Pred pred, Ms timeout) {
    std::unique_lock<std::mutex> lock(mutex_);
    std::optional<Received> hit;
    cv_.wait_for(lock, timeout, [&] {
      for (const Received& r : got_)
        if (pred(r.reply)) {
          hit = r;
          return true;
        }
      return false;
    });
    return hit;
  }
  template <class Pred>
  std::optional<Received> wait_for(Pred pred) {
    return wait_for(pred, wait_bound_);
  }

  //! The final reply to request `id` (job feedback aside).
  std::optional<Received> reply_to(uint64_t id) { return reply_to(id, wait_bound_); }
  std::optional<Received> reply_to(uint64_t id, Ms timeout) {
    return wait_for(
        [&](const contimo_msgs::Reply& r) { return r.request_id() == id && r.op() != contimo_msgs::OP_JOB_FEEDBACK; },
        timeout);
  }

  std::vector<Received> all() {
    std::lock_guard<std::mutex> lock(mutex_);
    return got_;
  }

 private:
  const Ms wait_bound_;
  std::mutex mutex_;
  std::condition_variable cv_;
  std::vector<Received> got_;
};

}  // namespace contimo::service::test_support
