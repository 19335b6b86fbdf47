// contimod announces itself again shortly after it discovers a new participant (service/daemon/announcer.hpp):
// the fallback for a newcomer that missed the daemon's first answer, which otherwise waits up to a second for the
// daemon's periodic announcement. A bare participant (no contimo client) watches the daemon's announcements.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/domain/DomainParticipantListener.hpp>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "contimo_wire/profile.hpp"
#include "support/daemon.hpp"

namespace {

using namespace contimo;
namespace fdds = eprosima::fastdds::dds;
using Info = eprosima::fastrtps::rtps::ParticipantDiscoveryInfo;
using Clock = std::chrono::steady_clock;
using Ms = std::chrono::milliseconds;

// Collects the daemon participant's announcements: its name starts with "contimod".
struct Watcher final : fdds::DomainParticipantListener {
  std::mutex mutex;
  std::vector<std::pair<Clock::time_point, std::string>> seen;  // (when, user data) of each discovery or change
  void on_participant_discovery(fdds::DomainParticipant*, Info&& info) override {
    if (info.info.m_participantName.to_string().rfind("contimod", 0) != 0) return;
    if (info.status != Info::DISCOVERED_PARTICIPANT && info.status != Info::CHANGED_QOS_PARTICIPANT) return;
    const std::vector<eprosima::fastrtps::rtps::octet> data = info.info.m_userData.data_vec();
    std::lock_guard<std::mutex> lock(mutex);
    seen.emplace_back(Clock::now(), std::string(data.begin(), data.end()));
  }
  std::size_t count() {
    std::lock_guard<std::mutex> lock(mutex);
    return seen.size();
  }
};

TEST(Announcer, TheDaemonAnnouncesAgainAfterDiscoveringANewParticipant) {
  const int domain = test_support::feature_domain();
  test_support::Process daemon(test_support::contimod_args(domain, "error", {"--ipopt-workers", "0"}));
  ASSERT_TRUE(test_support::service_answers(domain, Ms(10000)));
  // The daemon has seen the probe client come and go; now a participant of this test appears.
  Watcher watcher;
  auto* factory = fdds::DomainParticipantFactory::get_instance();
  const wire::AppliedProfile profile = wire::load_profile("");
  const auto created = Clock::now();
  fdds::DomainParticipant* p =
      factory->create_participant(static_cast<fdds::DomainId_t>(domain), profile.qos, &watcher, fdds::StatusMask::none());
  ASSERT_NE(p, nullptr);
  // Two steps (10 and 60 ms after the discovery) on top of the discovery itself; the periodic announcement
  // comes once a second, so within 0.5 s nothing but the announcer changes the user data twice.
  const auto end = created + Ms(500);
  while (watcher.count() < 3 && Clock::now() < end) std::this_thread::sleep_for(Ms(5));
  p->set_listener(nullptr);
  factory->delete_participant(p);
  std::lock_guard<std::mutex> lock(watcher.mutex);
  std::vector<std::string> announcements;
  for (const auto& [when, data] : watcher.seen)
    if (data.rfind("contimod announcement ", 0) == 0) announcements.push_back(data);
  ASSERT_GE(announcements.size(), 2u) << "the daemon's participant changed " << watcher.seen.size()
                                       << " time(s) within 0.5 s of this participant's start";
  EXPECT_NE(announcements[0], announcements[1]);  // each announcement is a change Fast DDS must send
}

}  // namespace
