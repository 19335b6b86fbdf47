// The wire format against its golden bytes (golden/*.hex, written by contimo_make_wire_golden and committed): a
// client or daemon built before a change sends and expects exactly these bytes. Today's types must read each file
// as its golden message, field for field, and write that message as the same bytes; the client's decoders must
// read the replies' fields as the numbers they were sent as.
#include <gtest/gtest.h>

#include <filesystem>
#include <set>

#include "contimo_client/raw.hpp"
#include "contimo_idl/guarded_types.hpp"
#include "contimo_wire/constrained_wire.hpp"
#include "contimo_wire/job_wire.hpp"
#include "contimo_wire/kinetostatic_wire.hpp"
#include "contimo_wire/plan_wire.hpp"
#include "contimo_wire/wire.hpp"
#include "golden_io.hpp"
#include "golden_messages.hpp"

namespace {

using namespace contimo;

std::string golden_path(const std::string& name) {
  return std::string(CONTIMO_WIRE_GOLDEN_DIR) + "/" + name + ".hex";
}

//! Reads the golden file of each message with `type` (today's), compares, writes the message back.
template <class T>
void expect_golden(eprosima::fastdds::dds::TypeSupport type, std::vector<golden::Named<T>> samples) {
  for (auto& s : samples) {
    SCOPED_TRACE(s.name);
    const std::vector<uint8_t> bytes = golden::read_hex(golden_path(s.name));
    T read;
    ASSERT_TRUE(golden::deserialize(type, bytes, read)) << "today's type cannot read the golden bytes";
    EXPECT_TRUE(read == s.msg) << "the golden bytes read as another message";
    EXPECT_EQ(golden::to_hex(golden::serialize(type, s.msg)), golden::to_hex(bytes))
        << "the message is written as other bytes";
  }
}

template <class T>
const T& named(const std::vector<golden::Named<T>>& all, const std::string& name) {
  for (const auto& s : all)
    if (s.name == name) return s.msg;
  throw std::runtime_error("no golden message " + name);
}

template <class T>
T read_golden(eprosima::fastdds::dds::TypeSupport type, const std::string& name) {
  T out;
  if (!golden::deserialize(type, golden::read_hex(golden_path(name)), out))
    throw std::runtime_error("unreadable " + name);
  return out;
}

TEST(WireGolden, RequestsReadAsTheirMessagesAndWriteTheSameBytes) {
  expect_golden(idl::request_type(), golden::requests());
}

TEST(WireGolden, RepliesReadAsTheirMessagesAndWriteTheSameBytes) {
  expect_golden(idl::reply_type(), golden::replies());
}

TEST(WireGolden, TheStatusSampleReadsAsItsMessageAndWritesTheSameBytes) {
  expect_golden(idl::status_type(), golden::statuses());
}

// A golden file without its message would be checked by nobody; a message without its file fails above.
TEST(WireGolden, EveryGoldenFileHasItsMessage) {
  std::set<std::string> names;
  for (const auto& s : golden::requests()) names.insert(s.name);
  for (const auto& s : golden::replies()) names.insert(s.name);
  for (const auto& s : golden::statuses()) names.insert(s.name);
  std::set<std::string> files;
  for (const auto& e : std::filesystem::directory_iterator(CONTIMO_WIRE_GOLDEN_DIR))
    if (e.path().extension() == ".hex") files.insert(e.path().stem().string());
  EXPECT_EQ(files, names);
  EXPECT_EQ(names.size(), 19u);  // 8 requests, 10 replies, 1 status sample
}

// The golden requests are what the client's typed calls send today: a renumbered enum (Model, policy) or a moved
// field in the fill_* conversions would show here even where the bytes of the IDL types did not change.
TEST(WireGolden, TheClientsConversionsFillTheGoldenRequestFields) {
  const auto requests = golden::requests();
  contimo_msgs::Request ik;
  wire::fill_ik(IkRequest{Vec3(0.075, 0.0, -0.175), Vec3(0.19, 0.49, 0.49)}, ik);
  EXPECT_EQ(ik.op(), named(requests, "request_ik").op());
  EXPECT_EQ(ik.input(), named(requests, "request_ik").input());
  EXPECT_EQ(ik.seed(), named(requests, "request_ik").seed());

  contimo_msgs::Request fk;
  wire::fill_fk(FkRequest{Vec3(8.0, 3.5, 1.0), FkInput::curvature, Vec3(0.05, 0.0, 0.17)}, fk);
  EXPECT_EQ(fk.op(), named(requests, "request_fk").op());
  EXPECT_EQ(fk.input_kind(), named(requests, "request_fk").input_kind());
  EXPECT_EQ(fk.input(), named(requests, "request_fk").input());
  EXPECT_EQ(fk.seed(), named(requests, "request_fk").seed());

  ConstrainedIkRequest c;
  c.target = Vec3(0.4, 0.0, -0.175);
  c.policy = ConstrainedPolicy::always;
  contimo_msgs::Request con;
  wire::fill_constrained(c, con);
  EXPECT_EQ(con.constrained(), named(requests, "request_constrained_ik").constrained());

  WorkspaceRequest w;
  w.resolution = 0.02;
  w.interference = false;
  EXPECT_TRUE(wire::workspace_goal(w) == named(requests, "request_job_start").job()[0]);

  contimo_msgs::Request load;
  Load l;
  l.gravity_direction = Vec3(0.0, 0.0, -1.0);
  l.force = Vec3(0.0, 0.0, -9.81);
  l.moment = Vec3(0.0, 0.01, 0.0);
  wire::fill_load(l, true, load);
  EXPECT_EQ(load.model(), named(requests, "request_kinetostatic_ik").model());
  EXPECT_EQ(load.load(), named(requests, "request_kinetostatic_ik").load());
}

TEST(WireGolden, TheClientsDecodersReadTheGoldenReplies) {
  const auto reply = [](const std::string& name) { return read_golden<contimo_msgs::Reply>(idl::reply_type(), name); };
  const auto ik = wire::to_solution(reply("reply_ik"));
  EXPECT_EQ(ik.status, Status::limit_violation);
  EXPECT_EQ(ik.actuation, Vec3(0.2, 0.31, 0.32));
  EXPECT_EQ(ik.seed_source, SeedSource::client_cache);
  EXPECT_EQ(ik.roots_per_chain[2], 3);

  const auto con = wire::to_constrained_result(reply("reply_constrained_ik"));
  EXPECT_EQ(con.solution.status, Status::nearest_feasible);
  EXPECT_EQ(con.distance, 0.19);
  ASSERT_EQ(con.active.size(), 2u);
  EXPECT_EQ(con.active[1].name, "actuation_3_upper");

  const auto kin = wire::to_kinetostatic_result(reply("reply_kinetostatic_ik"));
  EXPECT_EQ(kin.status, Status::ok);
  EXPECT_EQ(kin.load_steps, 4);
  EXPECT_EQ(kin.translators[1].shape.size(), 2u);  // two centreline points

  const auto plan = wire::to_trajectory(reply("reply_plan"));
  EXPECT_EQ(plan.status, Status::ok);
  ASSERT_EQ(plan.samples.size(), 2u);
  EXPECT_EQ(plan.samples[1].segment, 1);

  const auto feedback = reply("reply_job_feedback");
  const client::JobInfo j = client::raw::to_job_info(feedback.job()[0]);
  EXPECT_EQ(j.job_id, 77u);
  EXPECT_EQ(j.state, client::JobState::running);
  EXPECT_EQ(j.progress, 0.5);
  EXPECT_EQ(j.elapsed_s, 1.25);

  const auto result = reply("reply_job_result");
  EXPECT_EQ(client::raw::to_job_info(result.job()[0]).state, client::JobState::completed);
  const auto w = wire::from_msg(result.job()[0].workspace()[0]);
  ASSERT_TRUE(w);
  EXPECT_EQ(w->count, 4u);

  EXPECT_EQ(static_cast<client::Code>(reply("reply_overloaded").status()),
            client::Code::overloaded);

  const client::ServiceStatus s =
      client::raw::to_service_status(read_golden<contimo_msgs::ServiceStatus>(idl::status_type(), "status"));
  EXPECT_EQ(s.instance_id, "host-1234-abcd");
  ASSERT_EQ(s.counts.size(), 2u);
  EXPECT_EQ(s.counts[1].status, client::Code::overloaded);
  EXPECT_EQ(s.latency[0].p99_us, 300.125);
  EXPECT_EQ(s.jobs_orphaned, 13u);
  EXPECT_EQ(s.malformed, 11u);
}

}  // namespace
