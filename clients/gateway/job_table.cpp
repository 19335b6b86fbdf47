#include "job_table.hpp"

#include <algorithm>
#include <vector>

namespace contimo::gateway {

namespace {
bool terminal(client::JobState s) {
  return s == client::JobState::completed || s == client::JobState::cancelled || s == client::JobState::failed;
}
}  // namespace

void JobTable::started(const Entry& e) {
  std::lock_guard<std::mutex> lock(mutex_);
  Entry& added = entries_[e.job_id] = e;
  added.order = ++next_order_;
  while (entries_.size() > kMaxEntries) {
    auto victim = entries_.end();  // the oldest finished job, else the oldest
    for (auto it = entries_.begin(); it != entries_.end(); ++it) {
      const bool older = victim == entries_.end() || it->second.order < victim->second.order;
      const bool better = victim == entries_.end() || terminal(it->second.info.state) > terminal(victim->second.info.state);
      if (better || (terminal(it->second.info.state) == terminal(victim->second.info.state) && older)) victim = it;
    }
    entries_.erase(victim);
  }
}

void JobTable::update(const client::JobInfo& info) {
  std::lock_guard<std::mutex> lock(mutex_);
  auto it = entries_.find(info.job_id);
  if (it == entries_.end()) return;
  // Feedback and results may cross: a terminal state is never replaced by an earlier running one.
  if (terminal(it->second.info.state) && !terminal(info.state)) return;
  it->second.info = info;
}

void JobTable::cancel_requested(uint64_t id) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (auto it = entries_.find(id); it != entries_.end()) it->second.cancel_requested = true;
}

std::optional<JobTable::Entry> JobTable::find(uint64_t id) const {
  std::lock_guard<std::mutex> lock(mutex_);
  auto it = entries_.find(id);
  if (it == entries_.end()) return std::nullopt;
  return it->second;
}

nlohmann::json JobTable::to_json(const Entry& e) {
  // The id as a decimal string: ids are 64-bit, past the integers JavaScript's numbers hold exactly.
  return {{"job_id", std::to_string(e.job_id)},
          {"kind", e.kind},
          {"robot", e.robot},
          {"state", wire::to_string(e.info.state)},
          {"progress", e.info.progress},
          {"elapsed_s", e.info.elapsed_s},
          {"cancel_requested", e.cancel_requested},
          {"started_unix_s", std::chrono::duration<double>(e.started.time_since_epoch()).count()}};
}

nlohmann::json JobTable::json() const {
  std::lock_guard<std::mutex> lock(mutex_);
  std::vector<const Entry*> sorted;
  for (const auto& [id, e] : entries_) sorted.push_back(&e);
  std::sort(sorted.begin(), sorted.end(), [](const Entry* a, const Entry* b) { return a->order > b->order; });
  nlohmann::json out = nlohmann::json::array();
  for (const Entry* e : sorted) out.push_back(to_json(*e));
  return out;
}

}  // namespace contimo::gateway
