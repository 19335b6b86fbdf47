#pragma once
//! Announces contimod's participant again shortly after a new participant is discovered.
//!
//! A new participant sends its first announcement before it listens (Fast DDS 2.9.1), so it can miss contimod's
//! answer; contimod answers a few milliseconds late for that reason (dds_service.cpp, on_participant_discovery),
//! and this is the fallback for a newcomer slower than that (a loaded machine). Without a second answer it waits
//! for contimod's periodic announcement, up to a second. Fast DDS has no call to announce now, but it announces
//! at once when the participant's user data changes, so this class bumps a counter in the user data 10 ms and
//! again 60 ms after each discovery, one announcement serving every discovery within 5 ms of its time (so scheduled
//! announcements are more than 5 ms apart: a flood of made-up participants costs at most 200 a second).

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <mutex>
#include <set>
#include <thread>

namespace eprosima::fastdds::dds {
class DomainParticipant;
}

namespace contimo::service {

class Announcer {
 public:
  explicit Announcer(eprosima::fastdds::dds::DomainParticipant& participant);
  ~Announcer();
  Announcer(const Announcer&) = delete;
  Announcer& operator=(const Announcer&) = delete;

  //! From the discovery thread: never blocks on Fast DDS.
  void participant_discovered();

  //! Announcements made so far (for the status topic and tests).
  uint64_t announcements() const;

  void stop();

 private:
  using Clock = std::chrono::steady_clock;
  void loop();
  void announce();

  eprosima::fastdds::dds::DomainParticipant& participant_;
  mutable std::mutex mutex_;
  std::condition_variable cv_;
  std::set<Clock::time_point> due_;  // the announcements scheduled
  bool quit_ = false;
  uint64_t count_ = 0;
  std::thread thread_;
};

}  // namespace contimo::service
