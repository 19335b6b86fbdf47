// Hostile peers against a real contimod (service/README.md, the hardening's promises): hand-made CDR, sequences
// past their bounds, oversized samples, a type announced with its type objects, a participant that claims another
// client's id, an eavesdropper, a foreign job cancel, idle reply routes, a plan flood, a frozen client and one
// killed while replies stream to it. After every attack the daemon still runs and answers a normal client, and
// the status counters moved as expected. contimo_attacker (tests/service/hostile/) is the hostile participant.
#include <gtest/gtest.h>

#include <algorithm>
#include <csignal>
#include <numeric>
#include <thread>

#include "contimoPubSubTypes.h"
#include "contimo_client/client.hpp"
#include "contimo_idl/guarded_types.hpp"
#include "hostile/cdr_builder.hpp"
#include "support/daemon.hpp"
#include "support/hostile.hpp"

namespace {

using namespace contimo;
using client::Code;
using Clock = std::chrono::steady_clock;
using Ms = std::chrono::milliseconds;
using test_support::client_options;
using test_support::Daemon;
using test_support::field;
using test_support::Process;
using test_support::run_command;
using test_support::status_count;
using test_support::wait_status;
using Status = client::ServiceStatus;

int test_domain() { return test_support::core_domain(); }  // shared with test_e2e

std::string attacker(int domain, const std::string& args) {
  return std::string(ATTACKER_PATH) + " --domain " + std::to_string(domain) + " " + args;
}

//! contimo_attacker in the background: `args` after a --ready-file of its own, its stdout to `output`.
class BackgroundAttacker : public Process {
 public:
  BackgroundAttacker(int domain, const std::string& name, const std::string& args,
                     const std::string& output = "/dev/null")
      : BackgroundAttacker(test_support::temp_path(name), domain, args, output) {}
  //! Waits (bounded) until it has made its endpoints: it writes the ready file then.
  bool ready(Ms timeout = Ms(15000)) const { return test_support::wait_file(ready_file_, timeout); }

 private:
  BackgroundAttacker(std::string ready_file, int domain, const std::string& args, const std::string& output)
      : Process({"/bin/sh", "-c",
                 "exec " + attacker(domain, "--ready-file " + ready_file + " " + args) + " >" + output}),
        ready_file_(std::move(ready_file)) {}
  std::string ready_file_;
};

const Vec3 cdr_target(0.075, 0.0, -0.175);

//! The daemon runs and answers an ik of a fresh client at once.
void expect_serving(Daemon& daemon) {
  EXPECT_TRUE(daemon.running()) << "the daemon died";
  client::Client fresh(client_options(daemon.domain()));
  ASSERT_TRUE(fresh.wait_for_service(Ms(10000))) << "a fresh client found no service";
  const client::Result r = fresh.ik("cdr", IkRequest{cdr_target, std::nullopt});
  EXPECT_EQ(r.code, Code::ok) << r.message;
}

// --- the CDR the attacker builds -------------------------------------------------------------------------------

contimo_msgs::Request full_request() {
  contimo_msgs::Request r;
  r.client_id("abc-1");
  r.request_id(0x1122334455667788ull);
  r.op(contimo_msgs::OP_IK);
  r.robot("cdr");
  r.model(contimo_msgs::MODEL_KINETOSTATIC);
  r.input_kind(0);
  r.input({0.075, 0.0, -0.175});
  r.seed({0.3, 0.31, 0.32});
  r.warm_start(true);
  r.deadline_ns(123456789);
  r.sent_ns(987654321);
  contimo_msgs::LoadSpec l;
  l.gravity_off(true);
  l.gravity_direction({0, 0, -1});
  l.force({1, 2, 3});
  l.moment({4, 5, 6});
  l.sample_shapes(true);
  r.load({l});
  contimo_msgs::ConstrainedSpec c;
  c.policy(1);
  c.min_singularity(0.25);
  c.interference_off(true);
  c.fault("hang");
  r.constrained({c});
  r.motion_spec("{\"x\": 1}");
  contimo_msgs::JobGoal g;
  g.kind(0);
  g.resolution(0.004);
  g.phi(0.5);
  g.interference_off(true);
  r.job({g});
  r.job_id(42);
  return r;
}

hostile::WireRequest full_wire() {
  hostile::WireRequest w;
  w.client_id = "abc-1";
  w.request_id = 0x1122334455667788ull;
  w.op = 1;
  w.robot = "cdr";
  w.model = 1;
  w.input = {0.075, 0.0, -0.175};
  w.seed = {0.3, 0.31, 0.32};
  w.warm_start = 1;
  w.deadline_ns = 123456789;
  w.sent_ns = 987654321;
  hostile::WireLoad l;
  l.gravity_off = 1;
  l.gravity_direction = {0, 0, -1};
  l.force[0] = 1, l.force[1] = 2, l.force[2] = 3;
  l.moment[0] = 4, l.moment[1] = 5, l.moment[2] = 6;
  l.sample_shapes = 1;
  w.load = {l};
  hostile::WireConstrained c;
  c.policy = 1;
  c.min_singularity = 0.25;
  c.interference_off = 1;
  c.fault = "hang";
  w.constrained = {c};
  w.motion_spec = "{\"x\": 1}";
  hostile::WireJob g;
  g.resolution = 0.004;
  g.phi = 0.5;
  g.interference_off = 1;
  w.job = {g};
  w.job_id = 42;
  return w;
}

// The attacker's bytes are what the generated serializer writes for the same request, so a refused attack is
// refused for the one defect it carries, not for a builder bug. The guarded type counts what the generated one
// throws on.
TEST(Hostile, HandMadeCdrIsTheGeneratedSerializersAndTheGuardedTypeCatchesWhatItThrows) {
  contimo_msgs::RequestPubSubType generated;
  contimo_msgs::Request request = full_request();
  eprosima::fastrtps::rtps::SerializedPayload_t payload(generated.getSerializedSizeProvider(&request)());
  ASSERT_TRUE(generated.serialize(&request, &payload));
  const std::vector<uint8_t> want(payload.data, payload.data + payload.length);
  const std::vector<uint8_t> got = hostile::encode(full_wire());
  // fastddsgen pads the payload to a multiple of 4; the body bytes must agree up to that.
  ASSERT_GE(want.size(), got.size());
  EXPECT_LE(want.size() - got.size(), 3u);
  EXPECT_TRUE(std::equal(got.begin(), got.end(), want.begin())) << "hand-made CDR differs from the generated";

  hostile::WireRequest bad = full_wire();
  bad.warm_start = 2;
  const std::vector<uint8_t> bytes = hostile::encode(bad);
  eprosima::fastrtps::rtps::SerializedPayload_t p2(static_cast<uint32_t>(bytes.size()));
  std::copy(bytes.begin(), bytes.end(), p2.data);
  p2.length = static_cast<uint32_t>(bytes.size());
  contimo_msgs::Request out;
  EXPECT_ANY_THROW(generated.deserialize(&p2, &out)) << "Fast CDR no longer throws on a boolean byte 2";
  p2.pos = 0;
  const uint64_t before = idl::decode_stats().malformed.load();
  EXPECT_FALSE(idl::request_type()->deserialize(&p2, &out));
  EXPECT_EQ(idl::decode_stats().malformed.load(), before + 1);
}

// --- promise 1: nothing a remote participant sends crashes the daemon -----------------------------------------

TEST(Hostile, MalformedRequestsAreDroppedAndCountedAndTheDaemonServesOn) {
  const int domain = test_domain();
  Daemon daemon(domain);
  client::Client c(client_options(domain));
  ASSERT_TRUE(c.wait_for_service(Ms(10000)));
  const auto s0 = test_support::daemon_status(c);
  ASSERT_TRUE(s0);
  uint64_t expected = 0;
  for (const char* where : {"warm_start", "gravity_off", "interference_off", "job"}) {
    const int n = std::string(where) == "warm_start" ? 5 : 1;
    const auto out = run_command(attacker(domain, "bad-bool --count " + std::to_string(n) + " --where " + where));
    ASSERT_EQ(out.status, 0) << out.out;
    EXPECT_EQ(field(out.out, "acknowledged"), 1) << out.out;
    EXPECT_EQ(field(out.out, "replies"), 0) << "a malformed request was answered: " << out.out;
    expected += static_cast<uint64_t>(n);
  }
  const auto lies = run_command(attacker(domain, "lies"));  // 5 payloads: lying lengths, truncated, empty
  ASSERT_EQ(lies.status, 0) << lies.out;
  EXPECT_EQ(field(lies.out, "replies"), 0) << lies.out;
  expected += 5;
  const auto st = wait_status(c, [&](const Status& s) { return s.malformed >= s0->malformed + expected; },
                              Ms(10000));
  ASSERT_TRUE(st);
  EXPECT_EQ(st->malformed - s0->malformed, expected);
  expect_serving(daemon);
}

TEST(Hostile, BadEnumValuesAreRefusedInvalidRequest) {
  const int domain = test_domain();
  Daemon daemon(domain);
  ASSERT_TRUE(daemon.answers());
  const auto out = run_command(attacker(domain, "bad-enum --count 8"));
  ASSERT_EQ(out.status, 0) << out.out;
  EXPECT_EQ(field(out.out, "replies"), 8) << out.out;
  EXPECT_EQ(status_count(out.out, "4"), 8) << "every bad enum must be invalid_request: " << out.out;
  expect_serving(daemon);
}

TEST(Hostile, SequencesPastTheirIdlBoundAreRefusedInvalidRequest) {
  const int domain = test_domain();
  Daemon daemon(domain);
  ASSERT_TRUE(daemon.answers());
  const auto out = run_command(attacker(domain, "seq-overflow"));
  ASSERT_EQ(out.status, 0) << out.out;
  for (const char* c : {"input=17", "seed=17", "ping-input=17", "load=2", "gravity_direction=4", "constrained=2",
                        "job=2"})
    EXPECT_NE(out.out.find(std::string("case ") + c + " status 4"), std::string::npos)
        << c << " was not refused invalid_request:\n" << out.out;
  expect_serving(daemon);
}

TEST(Hostile, OversizedRequestsAreDroppedBeforeTheyCostMemory) {
  const int domain = test_domain();
  Daemon daemon(domain);
  client::Client c(client_options(domain));
  ASSERT_TRUE(c.wait_for_service(Ms(10000)));
  // Under the 96 KiB slot: delivered and refused for its motion spec (over 64 KiB).
  const auto fits = run_command(attacker(domain, "--wait-ms 3000 oversize 90000"));
  ASSERT_EQ(fits.status, 0) << fits.out;
  EXPECT_EQ(status_count(fits.out, "4"), 1) << fits.out;
  // Over it: dropped inside Fast DDS, never answered.
  const auto over = run_command(attacker(domain, "--wait-ms 1500 oversize 200000"));
  EXPECT_EQ(field(over.out, "replies"), 0) << over.out;
  const long rss0 = test_support::rss_kb(daemon.pid());
  const auto huge = run_command(attacker(domain, "--wait-ms 2000 oversize 4000000 --count 10"));  // 40 MB offered
  EXPECT_EQ(field(huge.out, "replies"), 0) << huge.out;
  const long rss1 = test_support::rss_kb(daemon.pid());
  std::printf("daemon RSS %ld kB before 10 x 4 MB requests, %ld kB after (%+ld kB)\n", rss0, rss1, rss1 - rss0);
  EXPECT_LT(rss1 - rss0, 8 * 1024) << "the daemon allocated the oversized requests";
  const auto st = test_support::daemon_status(c);
  ASSERT_TRUE(st);
  std::printf("status: oversized %llu, malformed %llu\n", static_cast<unsigned long long>(st->oversized),
              static_cast<unsigned long long>(st->malformed));
  expect_serving(daemon);
}

// --- promise 2: type objects ----------------------------------------------------------------------------------

TEST(Hostile, ATypeAnnouncedWithItsTypeObjectsDoesNotCrashTheDaemon) {
  const int domain = test_domain();
  Daemon daemon(domain);
  client::Client c(client_options(domain));
  ASSERT_TRUE(c.wait_for_service(Ms(10000)));
  // Without the stranger: nothing on the domain carries type information (contimod and the client publish none).
  const auto quiet = run_command(attacker(domain, "plain --seconds 1.5"));
  ASSERT_EQ(quiet.status, 0) << quiet.out;
  EXPECT_EQ(field(quiet.out, "contimod"), 1) << quiet.out;
  EXPECT_GT(field(quiet.out, "writers"), 0) << quiet.out;
  EXPECT_EQ(field(quiet.out, "with_type_info"), 0) << "someone announces type objects: " << quiet.out;

  BackgroundAttacker stranger(domain, "stranger", "stranger-type --seconds 4");
  ASSERT_TRUE(stranger.ready(Ms(10000)));
  // A plain participant sees the stranger's endpoints with their type information: the attack is on the wire.
  const auto seen = run_command(attacker(domain, "plain --seconds 1.5"));
  EXPECT_GT(field(seen.out, "with_type_info"), 0) << "the stranger's type objects were not announced: " << seen.out;
  for (int i = 0; i < 20; ++i) EXPECT_EQ(c.ik("cdr", IkRequest{cdr_target, std::nullopt}).code, Code::ok);
  EXPECT_EQ(stranger.wait(Ms(15000)), 0);
  expect_serving(daemon);
}

// --- promise 3: isolation ---------------------------------------------------------------------------------------

std::string csv(const Vec3& v) {
  char b[128];
  std::snprintf(b, sizeof b, "%.17g,%.17g,%.17g", v(0), v(1), v(2));
  return b;
}

TEST(Hostile, ASpoofedRequestGetsNoReplyAndLeavesTheVictimsWarmStartAlone) {
  const int domain = test_domain();
  Daemon daemon(domain);
  client::Client victim(client_options(domain)), control(client_options(domain));
  ASSERT_TRUE(victim.wait_for_service(Ms(10000)));
  ASSERT_TRUE(control.wait_for_service(Ms(10000)));
  // The planar robot's actuation for this pose has (at least) two assembly modes.
  const client::Result ik = victim.ik("planar", IkRequest{Vec3(0.05, 0.0, 0.17453292519943295), std::nullopt});
  ASSERT_EQ(ik.code, Code::ok) << ik.message;
  const Vec3 q = ik.solution.actuation;
  const Vec3 seed_a(0.05, 0.0, 0.17), seed_b(-0.08, -0.08, -1.0);
  const client::Result a = victim.fk("planar", FkRequest{q, FkInput::actuation, seed_a});
  ASSERT_EQ(a.code, Code::ok) << a.message;
  // The control client shows what a cache seeded to the other mode answers: the other mode.
  const client::Result b = control.fk("planar", FkRequest{q, FkInput::actuation, seed_b});
  ASSERT_EQ(b.code, Code::ok) << b.message;
  ASSERT_GT((a.solution.pose - b.solution.pose).norm(), 0.01) << "not two assembly modes";
  const client::Result b_warm = control.fk("planar", FkRequest{q, FkInput::actuation, std::nullopt});
  ASSERT_EQ(b_warm.code, Code::ok);
  ASSERT_LT((b_warm.solution.pose - b.solution.pose).norm(), 1e-9) << "a warm fk does not follow its cache";

  client::Client status(client_options(domain));
  const auto s0 = test_support::daemon_status(status);
  ASSERT_TRUE(s0);
  const auto out = run_command(attacker(domain, "spoof --victim " + victim.client_id() + " --input " + csv(q) +
                                                    " --seed " + csv(seed_b) + " --count 3"));
  ASSERT_EQ(out.status, 0) << out.out;
  EXPECT_EQ(field(out.out, "acknowledged"), 1) << out.out;
  const auto st = wait_status(status, [&](const Status& s) { return s.spoofed >= s0->spoofed + 3; }, Ms(10000));
  ASSERT_TRUE(st);
  EXPECT_EQ(st->spoofed - s0->spoofed, 3u);

  const client::Result again = victim.fk("planar", FkRequest{q, FkInput::actuation, std::nullopt});
  ASSERT_EQ(again.code, Code::ok) << again.message;
  EXPECT_EQ(again.solution.seed_source, SeedSource::client_cache);
  EXPECT_LT((again.solution.pose - a.solution.pose).norm(), 1e-9)
      << "the attacker's fk moved the victim's warm start to the other assembly mode";
  const client::Counters k = victim.counters();
  EXPECT_EQ(k.misrouted, 0u) << "the victim received a reply it never asked for";
  EXPECT_EQ(k.late, 0u);
  expect_serving(daemon);
}

TEST(Hostile, AnEavesdropperOnAClientsReplyTopicReceivesNothing) {
  const int domain = test_domain();
  Daemon daemon(domain);
  client::Client victim(client_options(domain)), status(client_options(domain));
  ASSERT_TRUE(victim.wait_for_service(Ms(10000)));
  const auto s0 = test_support::daemon_status(status);
  ASSERT_TRUE(s0);
  const std::string report = test_support::temp_path("eavesdrop.out");
  BackgroundAttacker spy(domain, "eavesdrop", "eavesdrop --victim " + victim.client_id() + " --seconds 4", report);
  ASSERT_TRUE(spy.ready(Ms(10000)));
  // The daemon learns of the foreign reader by discovery; a reply written before that would reach the spy. Once it
  // knows, the victim's calls are withheld (time out): wait for the first withheld one, then count.
  client::CallOptions quick;
  quick.timeout = Ms(300);
  int timeouts = 0;
  for (int i = 0; i < 6; ++i) timeouts += victim.ping(quick).code == Code::timeout;
  EXPECT_GE(timeouts, 5) << "the victim was served while a foreign reader was on its topic";
  const auto st = wait_status(status, [&](const Status& s) { return s.withheld > s0->withheld; }, Ms(5000));
  ASSERT_TRUE(st);
  EXPECT_GT(st->withheld, s0->withheld);
  EXPECT_EQ(spy.wait(Ms(15000)), 0);
  const auto text = run_command("cat " + report).out;
  EXPECT_EQ(field(text, "samples"), 0) << "the eavesdropper received the victim's replies: " << text;
  // The spy is gone: served again.
  Code again = Code::timeout;
  for (int i = 0; i < 30 && again != Code::ok; ++i) again = victim.ping(quick).code;
  EXPECT_EQ(again, Code::ok);
  expect_serving(daemon);
}

TEST(Hostile, AJobCancelFromAnotherParticipantIsRefusedAndTheJobGoesOn) {
  const int domain = test_domain();
  Daemon daemon(domain, {"--max-jobs", "1"});
  client::Client owner(client_options(domain));
  ASSERT_TRUE(owner.wait_for_service(Ms(10000)));
  WorkspaceRequest w;
  w.resolution = 0.004;  // about 12 s of grid on this machine
  const client::Result started = owner.job_start_workspace("cdr", w);
  ASSERT_EQ(started.code, Code::ok) << started.message;
  const auto job = client::job_of(started);
  ASSERT_TRUE(job);
  const auto out = run_command(attacker(domain, "cancel --job " + std::to_string(job->job_id)));
  ASSERT_EQ(out.status, 0) << out.out;
  EXPECT_EQ(status_count(out.out, "4"), 1) << "a foreign cancel was not refused: " << out.out;
  const auto r1 = client::job_of(owner.job_result(job->job_id));
  ASSERT_TRUE(r1);
  EXPECT_EQ(r1->state, client::JobState::running);
  // Still running, and progressing, after the refused cancel's 10 ms poll.
  double p2 = r1->progress;
  for (int i = 0; i < 100 && p2 <= r1->progress; ++i) {
    std::this_thread::sleep_for(Ms(20));
    const auto r = client::job_of(owner.job_result(job->job_id));
    ASSERT_TRUE(r);
    ASSERT_EQ(r->state, client::JobState::running);
    p2 = r->progress;
  }
  EXPECT_GT(p2, r1->progress);
  EXPECT_EQ(owner.job_cancel(job->job_id).code, Code::ok);  // the owner may
  expect_serving(daemon);
}

// --- promise 4: per-client bounds -------------------------------------------------------------------------------

TEST(Hostile, IdleReplyReadersCannotLockClientsOut) {
  const int domain = test_domain();
  Daemon daemon(domain, {"--max-clients", "16"});
  client::Client c(client_options(domain));
  ASSERT_TRUE(c.wait_for_service(Ms(10000)));
  const auto s0 = test_support::daemon_status(c);
  ASSERT_TRUE(s0);
  // 40 idle readers over 10 participants (4 each: within the per-participant cap), then 8 on one participant.
  BackgroundAttacker idle(domain, "idle", "--tag a idle-readers 40 --participants 10 --seconds 20");
  ASSERT_TRUE(idle.ready());
  const auto full = wait_status(c, [&](const Status& s) { return s.evicted_clients >= s0->evicted_clients + 24; },
                                Ms(15000));
  ASSERT_TRUE(full);
  EXPECT_LE(full->clients, 16);
  EXPECT_GE(full->evicted_clients - s0->evicted_clients, 24u) << "40 + 1 routes into 16 evict at least 25";
  // The client that was answered before stays routed (never-used routes go first) and is served.
  EXPECT_EQ(c.ik("cdr", IkRequest{cdr_target, std::nullopt}).code, Code::ok);
  // New clients get routes, and answers.
  for (int i = 0; i < 3; ++i) expect_serving(daemon);
  const std::string ready2 = test_support::temp_path("idle2");
  const auto one = run_command(attacker(domain, "--tag b --ready-file " + ready2 + " idle-readers 8 --participants 1 "
                                                "--seconds 3"));
  EXPECT_EQ(one.status, 0) << one.out;
  const auto capped = wait_status(c, [&](const Status& s) { return s.refused_clients >= s0->refused_clients + 4; },
                                  Ms(10000));
  ASSERT_TRUE(capped);
  EXPECT_GE(capped->refused_clients - s0->refused_clients, 4u) << "one participant got more than 4 routes";
  EXPECT_LE(capped->clients, 16);
  expect_serving(daemon);
}

TEST(Hostile, APlanFloodFromOneClientDoesNotStarveAnother) {
  const int domain = test_domain();
  Daemon daemon(domain);
  client::Client normal(client_options(domain));
  ASSERT_TRUE(normal.wait_for_service(Ms(10000)));
  const std::string report = test_support::temp_path("flood.out");
  // 300 loaded plans of ~2000 samples (~0.2 s of CPU each), reported after 20 s.
  BackgroundAttacker flood(domain, "flood", "flood-plans 300 --length 0.04 --for-s 20", report);
  ASSERT_TRUE(flood.ready());
  client::CallOptions o;
  o.timeout = Ms(2000);
  std::vector<double> rtt;
  int not_ok = 0;
  const auto end = Clock::now() + std::chrono::seconds(8);
  while (Clock::now() < end && rtt.size() < 2000) {
    const client::Result r = normal.ik("cdr", IkRequest{cdr_target, std::nullopt}, o);
    not_ok += r.code != Code::ok;
    if (r.code == Code::ok) rtt.push_back(r.round_trip_us / 1000.0);
  }
  ASSERT_EQ(flood.wait(Ms(30000)), 0);
  const std::string text = run_command("cat " + report).out;
  std::sort(rtt.begin(), rtt.end());
  ASSERT_FALSE(rtt.empty());
  const double p50 = rtt[rtt.size() / 2], p99 = rtt[std::min(rtt.size() - 1, rtt.size() * 99 / 100)];
  std::printf("normal client beside a 300-plan flood: %zu ik calls, p50 %.2f ms, p99 %.2f ms, max %.2f ms; flooder: %s",
              rtt.size(), p50, p99, rtt.back(), text.c_str());
  EXPECT_EQ(not_ok, 0) << "the normal client was not answered ok within 2 s every time";
  EXPECT_GT(rtt.size(), 20u);
  // 300 sent at once beyond its queue share (128): the rest overloaded, to it alone. How many exactly depends on how
  // many plans the workers took off the queue while the 300 arrived (14 ok in one run, so 168 rather than 170
  // overloaded): the exact share is the engine test's (Engine.AFloodOfPlansFromOneClientDoesNotQueue...).
  EXPECT_GT(status_count(text, "overloaded"), 0) << text;
  EXPECT_EQ(status_count(text, "timeout"), 0) << text;
  expect_serving(daemon);
}

// --- promise 7: a frozen client -----------------------------------------------------------------------------------

TEST(Hostile, AFrozenClientCostsBoundedMemoryAndNothingAfterItsLease) {
  const int domain = test_domain();
  Daemon daemon(domain);
  client::Client c(client_options(domain));
  ASSERT_TRUE(c.wait_for_service(Ms(10000)));
  // The first status sample a new reader gets is the last one published (TRANSIENT_LOCAL), possibly from before
  // c's route existed: wait for the one that counts c (the only client so far).
  const auto s0 = wait_status(c, [](const Status& s) { return s.clients == 1; }, Ms(5000));
  ASSERT_TRUE(s0);
  ASSERT_EQ(s0->clients, 1);
  // Large replies (5000-sample plans, 0.7 MB) outstanding when it stops acknowledging.
  BackgroundAttacker frozen(domain, "frozen", "flood-plans 64 --big --for-s 60");
  ASSERT_TRUE(frozen.ready());
  ASSERT_TRUE(wait_status(c, [&](const Status& s) { return s.clients >= s0->clients + 1; }, Ms(5000)));
  std::this_thread::sleep_for(Ms(300));  // let replies stream to it (no condition: any number will do)
  frozen.signal(SIGSTOP);
  const long rss0 = test_support::rss_kb(daemon.pid());
  long peak = rss0;
  // It holds its route for the lease (5 s) at most; the daemon serves others meanwhile.
  int ok = 0, calls = 0;
  const auto end = Clock::now() + std::chrono::seconds(9);
  bool gone = false;
  while (Clock::now() < end && !gone) {
    ++calls;
    ok += c.ik("cdr", IkRequest{cdr_target, std::nullopt}).code == Code::ok;
    peak = std::max(peak, test_support::rss_kb(daemon.pid()));
    if (calls % 50 == 0) {
      const auto st = test_support::daemon_status(c, Ms(1200));
      gone = st && st->clients <= s0->clients;
    }
  }
  const auto st = wait_status(c, [&](const Status& s) { return s.clients <= s0->clients; }, Ms(8000));
  ASSERT_TRUE(st);
  EXPECT_LE(st->clients, s0->clients) << "the frozen client's route outlived its lease";
  std::printf("frozen client: daemon RSS %ld kB at the stop, peak %ld kB (%+ld kB); %d of %d calls of another client ok\n",
              rss0, peak, peak - rss0, ok, calls);
  EXPECT_EQ(ok, calls);
  // 64 replies of 0.7 MB at most in the frozen client's writer: 45 MB is the bound, far less is what it costs.
  EXPECT_LT(peak - rss0, 64 * 1024);
  const Daemon::Exit exit = daemon.stop();
  EXPECT_EQ(exit.status, 0);
  std::printf("SIGTERM to exit with a frozen client gone: %.0f ms\n", exit.after_ms);
  EXPECT_LT(exit.after_ms, 2000.0);
}

TEST(Hostile, SigtermWithAFrozenClientStillExitsWithinTwoSeconds) {
  const int domain = test_domain();
  Daemon daemon(domain);
  client::Client c(client_options(domain));
  ASSERT_TRUE(c.wait_for_service(Ms(10000)));
  const auto s0 = test_support::daemon_status(c);
  ASSERT_TRUE(s0);
  BackgroundAttacker frozen(domain, "frozen2", "flood-plans 64 --big --for-s 60");
  ASSERT_TRUE(frozen.ready());
  std::this_thread::sleep_for(Ms(300));  // replies stream to it
  frozen.signal(SIGSTOP);
  std::this_thread::sleep_for(Ms(500));  // its unacknowledged replies pile up (still inside its lease)
  const Daemon::Exit exit = daemon.stop();
  std::printf("SIGTERM to exit with a frozen client inside its lease: %.0f ms, status %d\n", exit.after_ms,
              exit.status);
  EXPECT_EQ(exit.status, 0);
  EXPECT_LT(exit.after_ms, 2000.0);
}

// --- promise 8: a client killed while replies stream to it -----------------------------------------------------

TEST(Hostile, AClientKilledWhileRepliesStreamToItDisturbsNobody) {
  const int domain = test_domain();
  Daemon daemon(domain);
  client::Client c(client_options(domain));
  ASSERT_TRUE(c.wait_for_service(Ms(10000)));
  for (int round = 0; round < 3; ++round) {
    BackgroundAttacker victim(domain, "killed" + std::to_string(round), "flood-plans 32 --big --for-s 60");
    ASSERT_TRUE(victim.ready());
    std::this_thread::sleep_for(Ms(200 + 150 * round));  // inside the stream of 0.7 MB replies
    victim.signal(SIGKILL);
    EXPECT_EQ(victim.wait(Ms(5000)), 128 + SIGKILL);
    client::CallOptions o;
    o.timeout = Ms(1000);
    const client::Result r = c.ik("cdr", IkRequest{cdr_target, std::nullopt}, o);
    EXPECT_EQ(r.code, Code::ok) << "round " << round << ": " << r.message;
    expect_serving(daemon);
  }
}

}  // namespace
