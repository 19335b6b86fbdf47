#include "contimo_service/warm_cache.hpp"

namespace contimo::service {

std::optional<WarmCache::Entry> WarmCache::find(const std::string& key, Clock::time_point now) {
  std::lock_guard<std::mutex> lock(mutex_);
  auto it = map_.find(key);
  if (it == map_.end()) return std::nullopt;
  if (now - it->second.used > idle_expiry_) {
    lru_.erase(it->second.lru);
    map_.erase(it);
    return std::nullopt;
  }
  return it->second.entry;
}

void WarmCache::put(const std::string& key, const Entry& entry, Clock::time_point now) {
  if (capacity_ == 0) return;
  std::lock_guard<std::mutex> lock(mutex_);
  auto it = map_.find(key);
  if (it != map_.end()) {
    it->second.entry = entry;
    it->second.used = now;
    lru_.splice(lru_.begin(), lru_, it->second.lru);
    return;
  }
  lru_.push_front(key);
  map_.emplace(key, Slot{entry, now, lru_.begin()});
  while (map_.size() > capacity_) {
    map_.erase(lru_.back());
    lru_.pop_back();
  }
}

void WarmCache::expire(Clock::time_point now) {
  std::lock_guard<std::mutex> lock(mutex_);
  while (!lru_.empty()) {
    auto it = map_.find(lru_.back());
    if (now - it->second.used <= idle_expiry_) break;  // the LRU tail is the oldest
    map_.erase(it);
    lru_.pop_back();
  }
}

std::size_t WarmCache::size() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return map_.size();
}

}  // namespace contimo::service
