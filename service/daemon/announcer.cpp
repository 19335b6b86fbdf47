#include "announcer.hpp"

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>
#include <string>

namespace contimo::service {
namespace {

constexpr std::chrono::milliseconds first_delay{10}, second_delay{60};

}  // namespace

Announcer::Announcer(eprosima::fastdds::dds::DomainParticipant& participant)
    : participant_(participant), thread_([this] { loop(); }) {}

Announcer::~Announcer() { stop(); }

void Announcer::participant_discovered() {
  const auto now = Clock::now();
  {
    std::lock_guard<std::mutex> lock(mutex_);
    // Each step wants an announcement within +-5 ms of its time: one already scheduled there serves this
    // newcomer too, so a burst of discoveries costs one announcement per step, and none is ever postponed.
    for (const auto delay : {first_delay, second_delay}) {
      const auto at = now + delay;
      const auto near = due_.lower_bound(at - std::chrono::milliseconds(5));
      if (near == due_.end() || *near > at + std::chrono::milliseconds(5)) due_.insert(at);
    }
  }
  cv_.notify_one();
}

uint64_t Announcer::announcements() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return count_;
}

void Announcer::stop() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    quit_ = true;
  }
  cv_.notify_one();
  if (thread_.joinable()) thread_.join();
}

void Announcer::loop() {
  std::unique_lock<std::mutex> lock(mutex_);
  while (!quit_) {
    if (due_.empty()) {
      cv_.wait(lock);
      continue;
    }
    const auto next = *due_.begin();
    if (Clock::now() < next) {
      cv_.wait_until(lock, next);  // woken early by a new schedule or stop: look again
      continue;
    }
    const auto now = Clock::now();
    while (!due_.empty() && *due_.begin() <= now) due_.erase(due_.begin());
    ++count_;
    lock.unlock();
    announce();
    lock.lock();
  }
}

void Announcer::announce() {
  eprosima::fastdds::dds::DomainParticipantQos qos = participant_.get_qos();
  const std::string text = "contimod announcement " + std::to_string(announcements());  // only has to differ
  qos.user_data().data_vec(std::vector<eprosima::fastrtps::rtps::octet>(text.begin(), text.end()));
  participant_.set_qos(qos);  // a changed user data is announced at once (RTPSParticipantImpl::update_attributes)
}

}  // namespace contimo::service
