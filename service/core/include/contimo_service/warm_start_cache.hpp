#pragma once
//! Constrained-IK warm starts: the last Ipopt primal-dual point per (client, robot), bounded in size and idle
//! time like WarmCache (which holds Newton's last pose/actuation). A WarmStart is a few hundred bytes.

#include <chrono>
#include <cstddef>
#include <list>
#include <mutex>
#include <optional>
#include <string>
#include <unordered_map>

#include "contimo/constrained_ik.hpp"

namespace contimo::service {

class WarmStartCache {
 public:
  using Clock = std::chrono::steady_clock;
  WarmStartCache(std::size_t capacity, std::chrono::milliseconds idle_expiry)
      : capacity_(capacity), idle_expiry_(idle_expiry) {}

  std::optional<WarmStart> find(const std::string& key, Clock::time_point now = Clock::now()) {
    std::lock_guard<std::mutex> lock(mutex_);
    auto it = map_.find(key);
    if (it == map_.end()) return std::nullopt;
    if (now - it->second.used > idle_expiry_) {
      lru_.erase(it->second.lru);
      map_.erase(it);
      return std::nullopt;
    }
    return it->second.value;
  }

  void put(const std::string& key, WarmStart value, Clock::time_point now = Clock::now()) {
    if (capacity_ == 0) return;
    std::lock_guard<std::mutex> lock(mutex_);
    auto it = map_.find(key);
    if (it != map_.end()) {
      it->second.value = std::move(value);
      it->second.used = now;
      lru_.splice(lru_.begin(), lru_, it->second.lru);
      return;
    }
    lru_.push_front(key);
    map_.emplace(key, Slot{std::move(value), now, lru_.begin()});
    while (map_.size() > capacity_) {
      map_.erase(lru_.back());
      lru_.pop_back();
    }
  }

  void expire(Clock::time_point now = Clock::now()) {
    std::lock_guard<std::mutex> lock(mutex_);
    while (!lru_.empty()) {
      auto it = map_.find(lru_.back());
      if (now - it->second.used <= idle_expiry_) break;  // the LRU tail is the oldest
      map_.erase(it);
      lru_.pop_back();
    }
  }

  std::size_t size() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return map_.size();
  }

  static std::string key(const std::string& client, const std::string& robot) { return client + '\x1f' + robot; }

 private:
  struct Slot {
    WarmStart value;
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
