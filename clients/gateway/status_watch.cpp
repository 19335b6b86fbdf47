#include "status_watch.hpp"

namespace contimo::gateway {

StatusWatch::StatusWatch(client::Client& client) : client_(client), thread_([this] { run(); }) {}

StatusWatch::~StatusWatch() { stop(); }

void StatusWatch::stop() {
  stop_.store(true);
  changed_.notify_all();
  if (thread_.joinable() && thread_.get_id() != std::this_thread::get_id()) thread_.join();
}

void StatusWatch::run() {
  while (!stop_.load()) {
    // Returns as soon as a sample is there, or after 250 ms: stop() is seen within that.
    std::vector<client::ServiceStatus> got = client_.status(client::Millis(250));
    if (got.empty()) continue;
    std::lock_guard<std::mutex> lock(mutex_);
    const auto now = Clock::now();
    for (auto& s : got) latest_[s.instance_id] = Entry{std::move(s), now};
    for (auto it = latest_.begin(); it != latest_.end();)
      it = now - it->second.at > std::chrono::minutes(1) ? latest_.erase(it) : std::next(it);
    last_at_ = now;
    ++sequence_;
    changed_.notify_all();
  }
}

std::vector<client::ServiceStatus> StatusWatch::fresh() const {
  std::lock_guard<std::mutex> lock(mutex_);
  std::vector<client::ServiceStatus> out;
  const auto now = Clock::now();
  for (const auto& [id, e] : latest_)
    if (now - e.at < kFresh) out.push_back(e.status);
  return out;
}

std::vector<std::pair<std::string, bool>> StatusWatch::seen() const {
  std::lock_guard<std::mutex> lock(mutex_);
  std::vector<std::pair<std::string, bool>> out;
  const auto now = Clock::now();
  for (const auto& [id, e] : latest_) out.emplace_back(id, now - e.at < kFresh);
  return out;
}

bool StatusWatch::ready() const {
  std::lock_guard<std::mutex> lock(mutex_);  // on every request: no copies
  const auto now = Clock::now();
  for (const auto& [id, e] : latest_)
    if (now - e.at < kFresh && !e.status.shutting_down) return true;
  return false;
}

double StatusWatch::last_status_age_s() const {
  std::lock_guard<std::mutex> lock(mutex_);
  if (sequence_ == 0) return -1.0;
  return std::chrono::duration<double>(Clock::now() - last_at_).count();
}

uint64_t StatusWatch::sequence() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return sequence_;
}

uint64_t StatusWatch::wait_newer(uint64_t after, std::chrono::milliseconds timeout) const {
  std::unique_lock<std::mutex> lock(mutex_);
  changed_.wait_for(lock, timeout, [&] { return sequence_ > after || stop_.load(); });
  return sequence_;
}

}  // namespace contimo::gateway
