// Wire compatibility with a real contimod: the golden request bytes (tests/wire/golden/, the format as it was
// pinned) go to the daemon from a raw DataWriter, exactly as a client built before a change would send them, and
// every reply must decode with today's client decoders and say what today's typed calls get for the same
// request. The raw participant uses the loopback profile (wire::load_profile("")).
#include <gtest/gtest.h>

#include <condition_variable>
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <map>
#include <mutex>
#include <thread>

#include "contimo/robot_description.hpp"
#include "contimo_client/raw.hpp"
#include "contimo_idl/guarded_types.hpp"
#include "contimo_wire/constrained_wire.hpp"
#include "contimo_wire/kinetostatic_wire.hpp"
#include "contimo_wire/participant.hpp"
#include "contimo_wire/plan_wire.hpp"
#include "contimo_wire/profile.hpp"
#include "contimo_wire/qos.hpp"
#include "contimo_wire/wire.hpp"
#include "golden_io.hpp"
#include "golden_messages.hpp"
#include "hostile/raw_request_type.hpp"
#include "support/daemon.hpp"

namespace {

namespace fdds = eprosima::fastdds::dds;
using namespace contimo;
using client::Code;
using Clock = std::chrono::steady_clock;
using Ms = std::chrono::milliseconds;
using eprosima::fastrtps::types::ReturnCode_t;

//! A peer that knows nothing of today's client library: golden bytes out on the request topic, replies in on
//! the golden client id's reply topic (one participant for both, as the daemon requires of a client).
class GoldenPeer final : public fdds::DataReaderListener {
 public:
  explicit GoldenPeer(int domain) {
    const wire::AppliedProfile profile = wire::load_profile("");  // loopback only
    participant_ = wire::check_created(fdds::DomainParticipantFactory::get_instance()->create_participant(
                                           static_cast<fdds::DomainId_t>(domain), profile.qos),
                                       "golden participant");
    fdds::TypeSupport raw(new hostile::RawRequestType(64 * 1024));
    raw.register_type(participant_);
    fdds::TypeSupport reply = idl::reply_type();
    reply.register_type(participant_);
    auto* pub = wire::check_created(participant_->create_publisher(fdds::PUBLISHER_QOS_DEFAULT), "publisher");
    auto* sub = wire::check_created(participant_->create_subscriber(fdds::SUBSCRIBER_QOS_DEFAULT), "subscriber");
    auto* request_topic = wire::check_created(
        participant_->create_topic(wire::request_topic, raw.get_type_name(), fdds::TOPIC_QOS_DEFAULT), "topic");
    auto* reply_topic = wire::check_created(
        participant_->create_topic(wire::reply_topic_for(golden::client_id), reply.get_type_name(),
                                   fdds::TOPIC_QOS_DEFAULT),
        "topic");
    reader_ = wire::check_created(sub->create_datareader(reply_topic, wire::reply_reader_qos(), this), "reader");
    writer_ = wire::check_created(pub->create_datawriter(request_topic, wire::request_writer_qos()), "writer");
  }
  ~GoldenPeer() override {
    reader_->set_listener(nullptr);
    participant_->delete_contained_entities();
    fdds::DomainParticipantFactory::get_instance()->delete_participant(participant_);
  }

  bool send(std::vector<uint8_t> payload) { return writer_->write(&payload); }

  //! The first reply of operation `op` to request `id` (bounded wait).
  std::optional<contimo_msgs::Reply> wait_reply(contimo_msgs::Operation op, uint64_t id, Ms timeout) {
    std::unique_lock<std::mutex> lock(mutex_);
    const auto key = std::make_pair(static_cast<int>(op), id);
    cv_.wait_for(lock, timeout, [&] { return replies_.count(key) > 0; });
    const auto it = replies_.find(key);
    if (it == replies_.end()) return std::nullopt;
    return it->second.front();
  }
  //! Every reply of operation `op` to request `id` so far, in arrival order.
  std::vector<contimo_msgs::Reply> replies(contimo_msgs::Operation op, uint64_t id) {
    std::lock_guard<std::mutex> lock(mutex_);
    const auto it = replies_.find(std::make_pair(static_cast<int>(op), id));
    return it == replies_.end() ? std::vector<contimo_msgs::Reply>{} : it->second;
  }

  void on_data_available(fdds::DataReader* r) override {
    contimo_msgs::Reply reply;
    fdds::SampleInfo info;
    while (r->take_next_sample(&reply, &info) == ReturnCode_t::RETCODE_OK) {
      if (!info.valid_data) continue;
      std::lock_guard<std::mutex> lock(mutex_);
      replies_[std::make_pair(static_cast<int>(reply.op()), reply.request_id())].push_back(reply);
      cv_.notify_all();
    }
  }

 private:
  fdds::DomainParticipant* participant_ = nullptr;
  fdds::DataWriter* writer_ = nullptr;
  fdds::DataReader* reader_ = nullptr;
  std::mutex mutex_;
  std::condition_variable cv_;
  std::map<std::pair<int, uint64_t>, std::vector<contimo_msgs::Reply>> replies_;
};

std::vector<uint8_t> golden_bytes(const std::string& name) {
  return golden::read_hex(std::string(CONTIMO_WIRE_GOLDEN_DIR) + "/" + name + ".hex");
}

//! The golden request as today's type reads it (its op and id say which reply answers it).
contimo_msgs::Request decoded(const std::vector<uint8_t>& bytes) {
  fdds::TypeSupport type = idl::request_type();
  contimo_msgs::Request r;
  if (!golden::deserialize(type, bytes, r)) throw std::runtime_error("unreadable golden request");
  return r;
}

TEST(WireCompat, GoldenRequestBytesFromAnOlderClientAreAnsweredAsTodaysCallsAre) {
  const int domain = test_support::feature_domain();
  test_support::Daemon daemon(domain);
  client::Client today(test_support::client_options(domain));
  ASSERT_TRUE(today.wait_for_service(Ms(10000)));
  GoldenPeer peer(domain);

  // The daemon routes replies to the peer once it has discovered the peer's reply reader: ping until answered.
  const std::vector<uint8_t> ping = golden_bytes("request_ping");
  std::optional<contimo_msgs::Reply> pong;
  for (int i = 0; i < 50 && !pong; ++i) {
    ASSERT_TRUE(peer.send(ping));
    pong = peer.wait_reply(contimo_msgs::OP_PING, decoded(ping).request_id(), Ms(200));
  }
  ASSERT_TRUE(pong) << "the golden ping was never answered";
  EXPECT_EQ(pong->status(), contimo_msgs::STATUS_OK);
  EXPECT_EQ(pong->client_id(), golden::client_id);
  EXPECT_EQ(pong->sent_ns(), decoded(ping).sent_ns());

  std::map<std::string, contimo_msgs::Reply> got;
  for (const char* name : {"request_ik", "request_fk", "request_describe", "request_plan", "request_kinetostatic_ik",
                           "request_constrained_ik", "request_job_start"}) {
    const std::vector<uint8_t> bytes = golden_bytes(name);
    const contimo_msgs::Request r = decoded(bytes);
    ASSERT_TRUE(peer.send(bytes)) << name;
    const auto reply = peer.wait_reply(r.op(), r.request_id(), Ms(10000));
    ASSERT_TRUE(reply) << name << " was not answered";
    EXPECT_EQ(reply->client_id(), golden::client_id) << name;
    got[name] = *reply;
  }
  client::CallOptions call;
  call.timeout = Ms(10000);
  call.warm_start = false;  // as the golden requests

  const Solution ik = wire::to_solution(got["request_ik"]);
  const client::Result ik_today = today.ik("cdr", IkRequest{Vec3(0.075, 0.0, -0.175), Vec3(0.19, 0.49, 0.49)}, call);
  EXPECT_EQ(ik.status, Status::ok) << ik.message;
  ASSERT_EQ(ik_today.code, Code::ok) << ik_today.message;
  EXPECT_EQ(ik.actuation, ik_today.solution.actuation);
  EXPECT_EQ(ik.seed_source, SeedSource::request);

  const Solution fk = wire::to_solution(got["request_fk"]);
  const client::Result fk_today =
      today.fk("planar", FkRequest{Vec3(8.0, 3.5, 1.0), FkInput::curvature, Vec3(0.05, 0.0, 0.17)}, call);
  EXPECT_EQ(fk.status, Status::ok) << fk.message;
  ASSERT_EQ(fk_today.code, Code::ok) << fk_today.message;
  EXPECT_EQ(fk.pose, fk_today.solution.pose);

  ASSERT_EQ(got["request_describe"].status(), contimo_msgs::STATUS_OK) << got["request_describe"].message();
  EXPECT_EQ(parse_robot_description(got["request_describe"].description(), "golden").name, "cdr");

  const Trajectory plan = wire::to_trajectory(got["request_plan"]);
  EXPECT_EQ(plan.status, Status::ok) << plan.message;
  EXPECT_GT(plan.samples.size(), 10u);
  const std::string spec = decoded(golden_bytes("request_plan")).motion_spec();
  EXPECT_EQ(plan.samples.size(), client::trajectory_of(today.plan("planar", spec, call)).samples.size());

  const KinetostaticResult kin = wire::to_kinetostatic_result(got["request_kinetostatic_ik"]);
  EXPECT_EQ(kin.status, Status::ok) << kin.message;
  EXPECT_EQ(got["request_kinetostatic_ik"].model(), static_cast<int32_t>(contimo_msgs::MODEL_KINETOSTATIC));
  EXPECT_FALSE(kin.translators[0].shape.empty()) << "sample_shapes was not read";

  const ConstrainedIkResult con = wire::to_constrained_result(got["request_constrained_ik"]);
  EXPECT_EQ(con.solution.status, Status::nearest_feasible) << con.solution.message;
  EXPECT_TRUE(con.used_ipopt());
  EXPECT_GT(con.distance, 0.01);

  const contimo_msgs::Reply& start = got["request_job_start"];
  ASSERT_EQ(start.status(), contimo_msgs::STATUS_OK) << start.message();
  ASSERT_EQ(start.job().size(), 1u);
  const client::JobInfo job = client::raw::to_job_info(start.job()[0]);
  // The job's feedback goes to the start request's id; the last one says completed (a 2 cm grid takes well under
  // the 10 s allowed).
  const uint64_t start_id = decoded(golden_bytes("request_job_start")).request_id();
  std::optional<client::JobInfo> last;
  for (const auto end = Clock::now() + Ms(10000); Clock::now() < end;) {
    const auto fb = peer.replies(contimo_msgs::OP_JOB_FEEDBACK, start_id);
    if (!fb.empty()) last = client::raw::to_job_info(fb.back().job().at(0));
    if (last && !wire::is_active(last->state)) break;
    std::this_thread::sleep_for(Ms(20));
  }
  ASSERT_TRUE(last) << "no feedback for the golden job";
  EXPECT_EQ(last->job_id, job.job_id);
  EXPECT_EQ(last->state, client::JobState::completed);

  EXPECT_EQ(daemon.stop().status, 0) << "contimod did not exit 0 on SIGTERM";
}

}  // namespace
