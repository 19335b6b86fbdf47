#pragma once
//! One bounded, thread-safe cache for warm starts: string keys, least-recently-used eviction beyond a capacity,
//! and an idle expiry. WarmCache (Newton/kinetostatic) and WarmStartCache (constrained IK) hold different
//! entries under the same bounds; keeping a single implementation keeps their eviction rules from drifting apart.

#include <chrono>
#include <cstddef>
#include <list>
#include <mutex>
#include <optional>
#include <string>
#include <unordered_map>
#include <utility>

namespace contimo::service {

template <typename Value>
class BoundedCache {
 public:
  using Clock = std::chrono::steady_clock;

  //! capacity 0 disables the cache (put stores nothing).
  BoundedCache(std::size_t capacity, std::chrono::milliseconds idle_expiry)
      : capacity_(capacity), idle_expiry_(idle_expiry) {}

  //! The cached value, if present and not idle for longer than the expiry (an expired entry is dropped).
  //! Finding an entry does not refresh it: only put counts as use.
  std::optional<Value> find(const std::string& key, Clock::time_point now = Clock::now()) {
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

  //! Stores (or refreshes) a value; evicts the least recently used one beyond capacity.
  void put(const std::string& key, Value value, Clock::time_point now = Clock::now()) {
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

  //! Drops every entry idle for longer than the expiry.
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

 private:
  struct Slot {
    Value value;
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
