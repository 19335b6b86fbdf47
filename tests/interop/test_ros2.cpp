// contimod --ros2 from Cyclone DDS: contimo-cyclone --ros2 calls ik under ROS 2's DDS names and types
// (rq/contimo/ikRequest, rr/contimo/ikReply, contimo::srv::dds_::Ik_Request_/Ik_Response_, types idlc generated
// from idl/ros2/contimo_ros2.idl) and reads rt/contimo/status, against a real daemon. Every ROS 2 caller reads the
// one reply topic, so a reply must be matched to its request by the related sample identity, as rmw_fastrtps
// does: here a Fast DDS caller in the test process (the way rmw_fastrtps writes and reads) keeps the reply topic
// busy with replies that are not the Cyclone client's, and both sides must take only their own.
#include <atomic>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <regex>
#include <set>
#include <string>
#include <thread>
#include <unistd.h>

#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/rtps/common/WriteParams.h>

#include "contimo_ros2PubSubTypes.h"
#include "contimo_wire/participant.hpp"
#include "contimo_wire/qos.hpp"
#include "contimo_wire/ros2_wire.hpp"
#include "interop_support.hpp"

namespace {

namespace fdds = eprosima::fastdds::dds;
using namespace contimo::test_support::interop;
using contimo::test_support::CommandOutput;
using contimo::test_support::Daemon;
using contimo::test_support::run_command;
using eprosima::fastrtps::rtps::SampleIdentity;

class CycloneRos2 : public ::testing::Test {
 protected:
  void SetUp() override { ASSERT_TRUE(daemon_.answers()) << "contimod --ros2 did not answer a Fast DDS client"; }
  Daemon daemon_{contimo::test_support::feature_domain(), {"--ros2"}};
};

TEST_F(CycloneRos2, IkEqualsTheLocalSolver) {
  const int d = daemon_.domain();
  expect_equal_to_local(d, "--robot cdr ik --position 0.075,0,-0.175", 0, "--ros2 ");
  expect_equal_to_local(d, "--robot cdr ik --position 0.02,-0.03,-0.2", 0, "--ros2 ");
  expect_equal_to_local(d, "--robot planar ik --pose 0.05,0,0.17453292519943295", 0, "--ros2 ");
  expect_equal_to_local(d, "--robot cdr ik --position 1,0,0", 1, "--ros2 ");  // unreachable: status 1 both ways
  // The daemon's own names still serve beside the ROS 2 ones.
  expect_equal_to_local(d, "--robot cdr ik --position 0.075,0,-0.175", 0);
}

//! A ROS 2 caller as rmw_fastrtps makes one: requests written with their sample identity, replies taken from the
//! shared reply topic and kept only when their related sample identity is one of its requests.
class FastDdsCaller {
 public:
  explicit FastDdsCaller(int domain) {
    contimo::wire::ParticipantOptions o;
    o.domain = domain;
    o.name = "test ros2 caller";
    dds_ = contimo::wire::create_participant(o);
    fdds::TypeSupport req(new contimo::srv::dds_::Ik_Request_PubSubType());
    fdds::TypeSupport rep(new contimo::srv::dds_::Ik_Response_PubSubType());
    req.register_type(dds_.participant);
    rep.register_type(dds_.participant);
    auto* rq = dds_.participant->create_topic(contimo::wire::ros2::ik_request_topic, req.get_type_name(), fdds::TOPIC_QOS_DEFAULT);
    auto* rr = dds_.participant->create_topic(contimo::wire::ros2::ik_reply_topic, rep.get_type_name(), fdds::TOPIC_QOS_DEFAULT);
    writer_ = dds_.publisher->create_datawriter(rq, contimo::wire::request_writer_qos());
    reader_ = dds_.subscriber->create_datareader(rr, contimo::wire::reply_reader_qos());
  }
  ~FastDdsCaller() {
    dds_.participant->delete_contained_entities();
    fdds::DomainParticipantFactory::get_instance()->delete_participant(dds_.participant);
  }
  bool ready() const {
    fdds::PublicationMatchedStatus p;
    fdds::SubscriptionMatchedStatus s;
    writer_->get_publication_matched_status(p);
    reader_->get_subscription_matched_status(s);
    return p.current_count > 0 && s.current_count > 0;
  }
  //! A planar ik request; its sample identity is kept.
  void send() {
    contimo::srv::dds_::Ik_Request_ r;
    r.robot("planar");
    r.target({0.05, 0.0, 0.1});
    eprosima::fastrtps::rtps::WriteParams params;
    ASSERT_TRUE(writer_->write(&r, params));
    sent_.insert(params.sample_identity());
  }
  //! Takes what arrived: replies to its own requests (all planar) and those to other callers.
  void take() {
    contimo::srv::dds_::Ik_Response_ r;
    fdds::SampleInfo info;
    while (reader_->take_next_sample(&r, &info) == eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK) {
      if (!info.valid_data) continue;
      if (sent_.count(info.related_sample_identity)) {
        ++own;
        if (r.status() != 0 || r.robot_type() != 1) ++wrong;  // its own requests are planar, all reachable
      } else {
        ++others;
      }
    }
  }
  int own = 0, others = 0, wrong = 0;

 private:
  contimo::wire::ParticipantEntities dds_;
  fdds::DataWriter* writer_ = nullptr;
  fdds::DataReader* reader_ = nullptr;
  std::set<SampleIdentity> sent_;
};

TEST_F(CycloneRos2, EachCallerTakesOnlyTheRepliesToItsOwnRequests) {
  const int d = daemon_.domain();
  FastDdsCaller caller(d);
  for (int i = 0; i < 200 && !caller.ready(); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(10));
  ASSERT_TRUE(caller.ready()) << "the Fast DDS caller did not match the daemon's ROS 2 endpoints";
  std::atomic<bool> quit{false};
  // Bounded: at most 4000 requests, one every 0.5 ms, while the Cyclone calls run.
  std::thread flood([&] {
    for (int i = 0; i < 4000 && !quit.load(); ++i) {
      caller.send();
      std::this_thread::sleep_for(std::chrono::microseconds(500));
    }
  });
  const std::string err = ::testing::TempDir() + "cyclone_ros2_" + std::to_string(getpid()) + ".err";
  int skipped = 0;
  for (const char* args : {"--robot cdr ik --position 0.075,0,-0.175", "--robot cdr ik --position 0.02,-0.03,-0.2"}) {
    SCOPED_TRACE(args);
    const CommandOutput c = run_command(cyclone(d, std::string("--ros2 ") + args) + " 2>" + err);
    EXPECT_EQ(c.status, 0) << c.out;
    expect_same(parse(c), parse(run_command(local(args))));  // a cdr answer, not one of the planar flood's
    std::ifstream in(err);
    const std::string line((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    std::smatch m;
    ASSERT_TRUE(std::regex_search(line, m, std::regex("(\\d+) replies to other callers skipped"))) << line;
    skipped += std::stoi(m[1]);
  }
  quit = true;
  flood.join();
  std::remove(err.c_str());
  std::cout << "the Cyclone client skipped " << skipped << " replies to the other caller\n";
  EXPECT_GT(skipped, 0) << "no reply to another caller reached the Cyclone client: correlation was not exercised";
  for (int i = 0; i < 100 && caller.own == 0; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    caller.take();
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(100));
  caller.take();
  EXPECT_GT(caller.own, 0) << "no reply related to the Fast DDS caller's requests";
  EXPECT_EQ(caller.wrong, 0) << "a reply related to a planar request was not a planar answer";
  EXPECT_GT(caller.others, 0) << "the Cyclone client's replies did not reach the shared reply topic's other reader";
}

TEST_F(CycloneRos2, ReadsTheStatusTopic) {
  const int d = daemon_.domain();
  ASSERT_EQ(run_command(cyclone(d, "--ros2 --robot cdr ik --position 0.075,0,-0.175 2>/dev/null")).status, 0);
  json s = status_counting_ik(d, "--ros2 ");  // on rt/contimo/status
  EXPECT_EQ(s.value("version", ""), CONTIMO_VERSION);
  EXPECT_EQ(s.at("robots"), json::array({"cdr", "planar"}));
  EXPECT_GE(s["counts"]["ik"].value("ok", 0), 1) << s.dump();  // a resend may have been answered too
  EXPECT_EQ(s.value("malformed", -1), 0);
  const CommandOutput f = run_command(std::string(CONTIMO_CLI_PATH) + " --domain " + std::to_string(d) + " status --json");
  ASSERT_EQ(f.status, 0);
  const json fast = parse(f).at("instances");  // {"instances": [...]}, one daemon here
  ASSERT_EQ(fast.size(), 1u) << f.out;
  EXPECT_EQ(fast[0].value("instance_id", ""), s.value("instance_id", ""));  // the same daemon on both topics
}

TEST(CycloneRos2Usage, RosModeServesIkAndStatusOnly) {
  EXPECT_EQ(run_command(std::string(CYCLONE_CLIENT_PATH) + " --ros2 ping 2>/dev/null").status, 2);
  EXPECT_EQ(run_command(std::string(CYCLONE_CLIENT_PATH) + " --ros2 --robot cdr fk --actuation 0.3,0.3,0.3 2>/dev/null").status, 2);
  // No daemon on this domain (support/daemon.hpp): unavailable.
  const int d = contimo::test_support::empty_domain();
  EXPECT_EQ(run_command(std::string(CYCLONE_CLIENT_PATH) + " --domain " + std::to_string(d) +
                        " --timeout 0.3 --ros2 --robot cdr ik --position 0.075,0,-0.175 2>/dev/null").status, 4);
}

}  // namespace
