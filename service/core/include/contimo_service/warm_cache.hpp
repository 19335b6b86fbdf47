#pragma once
//! Warm-start state: the last solution per (client, robot, model), bounded in size and idle time.

#include <chrono>
#include <cstddef>
#include <list>
#include <mutex>
#include <optional>
#include <string>
#include <unordered_map>

#include "contimo/types.hpp"

namespace contimo::service {

class WarmCache {
 public:
  using Clock = std::chrono::steady_clock;
  struct Entry {
    Vec3 pose = Vec3::Zero();
    Vec3 actuation = Vec3::Zero();
    //! Kinetostatic model only: the rods' shooting unknowns (contimo::ShootingState::rods; with pose and
    //! actuation, the whole warm start). Kept here so that one bound and one expiry cover both models.
    std::optional<Eigen::Matrix<double, 12, 1>> rods;
  };

  WarmCache(std::size_t capacity, std::chrono::milliseconds idle_expiry)
      : capacity_(capacity), idle_expiry_(idle_expiry) {}

  //! The cached entry, if present and not idle for longer than the expiry (an expired entry is dropped).
  std::optional<Entry> find(const std::string& key, Clock::time_point now = Clock::now());
  //! Stores (or refreshes) an entry; evicts the least recently used one beyond capacity.
  void put(const std::string& key, const Entry& entry, Clock::time_point now = Clock::now());
  //! Drops every entry idle for longer than the expiry.
  void expire(Clock::time_point now = Clock::now());
  std::size_t size() const;

  static std::string key(const std::string& client, const std::string& robot, int model) {
    return client + '\x1f' + robot + '\x1f' + std::to_string(model);
  }

 private:
  struct Slot {
    Entry entry;
    Clock::time_point used;
    std::list<std::string>::iterator lru;
  };
  mutable std::mutex mutex_;
  std::size_t capacity_;
  std::chrono::milliseconds idle_expiry_;
  std::list<std::string> lru_;  // front: most recent
  std::unordered_map<std::string, Slot> map_;
};

}  // namespace contimo::service
