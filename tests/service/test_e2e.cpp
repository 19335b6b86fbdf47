// End to end: real contimod and client processes on loopback (one DDS domain per test).
#include <gtest/gtest.h>

#include <csignal>
#include <dirent.h>
#include <set>
#include <thread>

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>

#include "contimoPubSubTypes.h"
#include "contimo_client/client.hpp"
#include "contimo_client/raw.hpp"
#include "contimo_idl/guarded_types.hpp"
#include "contimo_wire/profile.hpp"
#include "contimo_wire/qos.hpp"
#include "support/daemon.hpp"

namespace {

using namespace contimo;
using client::Code;
using Clock = std::chrono::steady_clock;

using test_support::client_options;
using test_support::Daemon;
using test_support::Process;

int test_domain() { return test_support::core_domain(); }  // shared with test_hostile

std::set<std::string> shm_files() {
  std::set<std::string> s;
  if (DIR* d = opendir("/dev/shm")) {
    while (dirent* e = readdir(d))
      if (std::string(e->d_name).rfind("fastrtps_", 0) == 0 || std::string(e->d_name).rfind("sem.fastrtps_", 0) == 0)
        s.insert(e->d_name);
    closedir(d);
  }
  return s;
}

const Vec3 cdr_target(0.075, 0.0, -0.175);

TEST(ServiceE2E, SeveralClientProcessesGetOnlyTheirOwnCorrectReplies) {
  const int domain = test_domain();
  Daemon daemon(domain);
  client::Client probe(client_options(domain));
  ASSERT_TRUE(probe.wait_for_service(client::Millis(10000)));
  std::vector<std::unique_ptr<Process>> clients;
  for (int i = 0; i < 3; ++i)
    clients.push_back(std::make_unique<Process>(std::vector<std::string>{
        CHECK_CLIENT_PATH, "--domain", std::to_string(domain), "--count", "150", "--seed", std::to_string(i + 1)}));
  for (auto& c : clients) EXPECT_EQ(c->wait(std::chrono::seconds(60)), 0);
}

//! A plain DDS reader (no filter, own participant) on one client's reply topic: counts what DDS delivers there.
class ReplyTopicSpy {
 public:
  ReplyTopicSpy(int domain, const std::string& client_id) {
    namespace fdds = eprosima::fastdds::dds;
    const wire::AppliedProfile profile = wire::load_profile("");
    auto* f = fdds::DomainParticipantFactory::get_instance();
    participant_ = f->create_participant(static_cast<fdds::DomainId_t>(domain), profile.qos);
    fdds::TypeSupport type = idl::reply_type();
    type.register_type(participant_);
    topic_ = participant_->create_topic(wire::reply_topic_for(client_id), type.get_type_name(), fdds::TOPIC_QOS_DEFAULT);
    subscriber_ = participant_->create_subscriber(fdds::SUBSCRIBER_QOS_DEFAULT);
    reader_ = subscriber_->create_datareader(topic_, wire::reply_reader_qos());
  }
  ~ReplyTopicSpy() {
    subscriber_->delete_datareader(reader_);
    participant_->delete_subscriber(subscriber_);
    participant_->delete_topic(topic_);
    eprosima::fastdds::dds::DomainParticipantFactory::get_instance()->delete_participant(participant_);
  }
  bool wait_matched(std::chrono::milliseconds timeout) {
    const auto end = Clock::now() + timeout;
    eprosima::fastdds::dds::SubscriptionMatchedStatus s;
    while (Clock::now() < end) {
      reader_->get_subscription_matched_status(s);
      if (s.current_count > 0) return true;
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    return false;
  }
  //! Takes everything delivered so far: (samples, samples whose client_id is not `client_id`).
  std::pair<int, int> take(const std::string& client_id) {
    contimo_msgs::Reply r;
    eprosima::fastdds::dds::SampleInfo info;
    while (reader_->take_next_sample(&r, &info) == eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK) {
      if (!info.valid_data) continue;
      ++samples_;
      foreign_ += r.client_id() != client_id;
    }
    return {samples_, foreign_};
  }

 private:
  eprosima::fastdds::dds::DomainParticipant* participant_ = nullptr;
  eprosima::fastdds::dds::Topic* topic_ = nullptr;
  eprosima::fastdds::dds::Subscriber* subscriber_ = nullptr;
  eprosima::fastdds::dds::DataReader* reader_ = nullptr;
  int samples_ = 0, foreign_ = 0;
};

// The routing proof at the DDS level: another client's replies never reach a client's reader (so it never
// deserialises them), and a participant that subscribes to another client's reply topic (an eavesdropper: nothing
// stops one on an unsecured domain) receives nothing: the daemon withholds that client's replies while the
// foreign reader exists (fail closed) and serves it again once the reader is gone.
TEST(ServiceE2E, AClientsReaderReceivesNoOtherClientsReplies) {
  const int domain = test_domain();
  Daemon daemon(domain);
  client::Client a(client_options(domain)), b(client_options(domain));
  ASSERT_TRUE(a.wait_for_service(client::Millis(10000)));
  ASSERT_TRUE(b.wait_for_service(client::Millis(10000)));
  {
    ReplyTopicSpy spy(domain, b.client_id());
    ASSERT_TRUE(spy.wait_matched(client::Millis(10000)));
    std::this_thread::sleep_for(std::chrono::milliseconds(500));  // late answers of retried handshakes are in
    const uint64_t b_before = b.counters().received;
    for (int batch = 0; batch < 3; ++batch) {  // 100 in flight: below the daemon's queue capacity
      std::vector<std::future<client::Result>> calls;
      for (int i = 0; i < 100; ++i) calls.push_back(a.ik_async("cdr", IkRequest{cdr_target, std::nullopt}));
      for (auto& f : calls) EXPECT_EQ(f.get().code, Code::ok);
    }
    client::CallOptions quick;
    quick.timeout = client::Millis(500);
    EXPECT_EQ(b.ping(quick).code, Code::timeout) << "B's reply went out although a foreign reader is on its topic";
    std::this_thread::sleep_for(std::chrono::milliseconds(200));  // anything misdelivered would have arrived
    EXPECT_EQ(b.counters().received - b_before, 0u) << "B's reader took samples that were not its replies";
    const client::Counters ka = a.counters();
    EXPECT_GE(ka.received, ka.replies + 1);  // + at least one handshake ping
    EXPECT_LE(ka.received, ka.replies + ka.probes);
    const auto [samples, foreign] = spy.take(b.client_id());
    EXPECT_EQ(foreign, 0) << "replies of client A were delivered on B's reply topic";
    EXPECT_EQ(samples, 0) << "the eavesdropper received B's reply";
    EXPECT_EQ(a.counters().misrouted + b.counters().misrouted, 0u);
  }
  // The spy's participant leaves: the daemon hears it at once (it announces its leaving).
  const auto until = Clock::now() + std::chrono::seconds(10);
  Code again = Code::timeout;
  while (again != Code::ok && Clock::now() < until) {
    client::CallOptions o;
    o.timeout = client::Millis(300);
    again = b.ping(o).code;
  }
  EXPECT_EQ(again, Code::ok) << "B was not served again after the foreign reader left";
}

TEST(ServiceE2E, BadRequestsGetInvalidRequestAndTheDaemonKeepsServing) {
  const int domain = test_domain();
  Daemon daemon(domain);
  client::Client c(client_options(domain));
  ASSERT_TRUE(c.wait_for_service(client::Millis(10000)));
  const double nan = std::numeric_limits<double>::quiet_NaN();
  std::vector<contimo_msgs::Request> bad(6);
  for (auto& r : bad) {
    r.op(contimo_msgs::OP_IK);
    r.robot("cdr");
    r.input({0.075, 0.0, -0.175});
  }
  bad[0].input({nan, 0, 0});
  bad[1].input({1, 2});
  bad[2].input(std::vector<double>(16, 0.0));  // the IDL bound, still the wrong size
  bad[3].robot("no-such-robot");
  bad[4].op(static_cast<contimo_msgs::Operation>(99));
  bad[5].seed({0.1, std::numeric_limits<double>::infinity(), 0.1});
  for (auto& r : bad) {
    const client::Result res = client::raw::send_async(c, r).get();
    EXPECT_EQ(res.code, Code::invalid_request) << res.message;
    EXPECT_FALSE(res.message.empty());
  }
  contimo_msgs::Request over = bad[0];
  over.input(std::vector<double>(1000, 0.0));  // beyond the IDL bound: refused before it leaves the client
  EXPECT_EQ(client::raw::send_async(c, over).get().code, Code::invalid_request);
  EXPECT_EQ(c.ik("cdr", IkRequest{cdr_target, std::nullopt}).code, Code::ok);
  EXPECT_EQ(c.counters().lost, 0u);
}

TEST(ServiceE2E, AClientKilledMidRequestDisturbsNobody) {
  const int domain = test_domain();
  Daemon daemon(domain);
  client::Client c(client_options(domain));
  ASSERT_TRUE(c.wait_for_service(client::Millis(10000)));
  {
    Process flood({CHECK_CLIENT_PATH, "--domain", std::to_string(domain), "--count", "1000000", "--flood"});
    // Kill it once it is sending: the daemon has received its requests.
    const auto end = Clock::now() + std::chrono::seconds(10);
    uint64_t before = 0;
    while (Clock::now() < end) {
      auto st = c.status(client::Millis(1500));
      if (!st.empty() && (before = st[0].received) > 500) break;
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    EXPECT_GT(before, 500u);
    flood.signal(SIGKILL);
    flood.wait(std::chrono::seconds(5));
  }
  client::CallOptions call;
  call.warm_start = false;
  for (int i = 0; i < 300; ++i) ASSERT_EQ(c.ik("cdr", IkRequest{cdr_target, std::nullopt}, call).code, Code::ok);
  EXPECT_EQ(c.counters().lost, 0u);
  EXPECT_EQ(c.counters().misrouted, 0u);
  EXPECT_EQ(daemon.wait(std::chrono::milliseconds(0)), -1) << "the daemon must still run";
}

TEST(ServiceE2E, SigtermShutsDownCleanlyWithinTwoSecondsAndLeavesNoSharedMemory) {
  const int domain = test_domain();
  const auto shm_before = shm_files();
  {
    Daemon daemon(domain);
    {
      client::Client c(client_options(domain));
      ASSERT_TRUE(c.wait_for_service(client::Millis(10000)));
      ASSERT_EQ(c.ik("cdr", IkRequest{cdr_target, std::nullopt}).code, Code::ok);
      // Requests in flight when the signal comes are answered (solved or shutting_down), not dropped.
      std::vector<std::future<client::Result>> inflight;
      for (int i = 0; i < 50; ++i) inflight.push_back(c.ik_async("cdr", IkRequest{cdr_target, std::nullopt}));
      const Daemon::Exit exit = daemon.stop(std::chrono::seconds(2));
      EXPECT_EQ(exit.status, 0);
      EXPECT_LT(exit.after_ms, 2000.0);
      for (auto& f : inflight) {
        const Code k = f.get().code;
        EXPECT_TRUE(k == Code::ok || k == Code::shutting_down || k == Code::timeout) << wire::to_string(k);
      }
    }
  }
  std::vector<std::string> leftovers;
  for (const auto& f : shm_files())
    if (!shm_before.count(f)) leftovers.push_back(f);
  EXPECT_TRUE(leftovers.empty()) << leftovers.size() << " new files in /dev/shm, e.g. " << leftovers.front();
}

TEST(ServiceE2E, ARunningClientSurvivesADaemonRestart) {
  const int domain = test_domain();
  client::Client c(client_options(domain));
  {
    Daemon daemon(domain);
    ASSERT_TRUE(c.wait_for_service(client::Millis(10000)));
    ASSERT_EQ(c.ik("cdr", IkRequest{cdr_target, std::nullopt}).code, Code::ok);
    ASSERT_EQ(daemon.stop(std::chrono::seconds(2)).status, 0);
  }
  Daemon daemon(domain);
  client::CallOptions call;
  call.timeout = client::Millis(10000);  // covers rediscovery
  EXPECT_EQ(c.ik("cdr", IkRequest{cdr_target, std::nullopt}, call).code, Code::ok);
  EXPECT_EQ(c.ik("cdr", IkRequest{cdr_target, std::nullopt}).code, Code::ok);
}

TEST(ServiceE2E, ABurstBeyondTheQueueGetsOverloadedNotTimeouts) {
  const int domain = test_domain();
  Daemon daemon(domain, {"--workers", "1", "--queue", "4", "--test-solve-delay-us", "20000"});
  client::Client c(client_options(domain));
  ASSERT_TRUE(c.wait_for_service(client::Millis(10000)));
  std::vector<std::future<client::Result>> burst;
  client::CallOptions call;
  call.timeout = client::Millis(5000);
  for (int i = 0; i < 40; ++i) burst.push_back(c.ik_async("cdr", IkRequest{cdr_target, std::nullopt}, call));
  int ok = 0, overloaded = 0, other = 0;
  for (auto& f : burst) {
    const Code k = f.get().code;
    ok += k == Code::ok;
    overloaded += k == Code::overloaded;
    other += k != Code::ok && k != Code::overloaded;
  }
  EXPECT_GE(overloaded, 20);
  EXPECT_GE(ok, 4);
  EXPECT_EQ(other, 0);
  EXPECT_EQ(c.counters().lost, 0u);
}

TEST(ServiceE2E, ALateJoiningReaderGetsTheStatusAtOnce) {
  const int domain = test_domain();
  Daemon daemon(domain);
  {
    client::Client c(client_options(domain));
    ASSERT_TRUE(c.wait_for_service(client::Millis(10000)));
  }
  client::Client late(client_options(domain));
  const auto t0 = Clock::now();
  auto st = late.status(client::Millis(5000));
  ASSERT_EQ(st.size(), 1u);
  EXPECT_LT(Clock::now() - t0, std::chrono::milliseconds(1000));  // not a wait for the next period
  EXPECT_EQ(st[0].robots.size(), 2u);
  EXPECT_GT(st[0].workers, 0);
}

}  // namespace
