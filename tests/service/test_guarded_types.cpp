// The guarded type supports' pre-scan (idl/cdr_prescan.cpp): forged sequence lengths are refused before Fast CDR
// allocates for them, and every valid sample still decodes to what was sent.
//
// The peak-memory checks run in a fresh process (this binary re-executed with --measure-peak): its getrusage
// maxrss starts near the program's own size, so the growth is what one deserialize() allocated, not what an
// earlier test in this process (a 200,000-sample plan) left as the peak.
#include <gtest/gtest.h>
#include <sys/resource.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstring>
#include <fastcdr/Cdr.h>
#include <fastcdr/FastBuffer.h>
#include <string>
#include <vector>

#include "contimoPubSubTypes.h"
#include "contimo_idl/cdr_prescan.hpp"
#include "contimo_idl/guarded_types.hpp"

namespace {

using namespace contimo_msgs;
using eprosima::fastdds::dds::TypeSupport;
using eprosima::fastrtps::rtps::SerializedPayload_t;
using Bytes = std::vector<std::uint8_t>;

template <class T>
Bytes serialize(TypeSupport& ts, const T& sample) {
  SerializedPayload_t p(ts.get_serialized_size_provider(const_cast<T*>(&sample))());
  EXPECT_TRUE(ts.serialize(const_cast<T*>(&sample), &p));
  return Bytes(p.data, p.data + p.length);
}

//! The same sample in big-endian CDR (a peer on a big-endian host sends this; Fast DDS on x86 never does).
template <class T>
Bytes serialize_big_endian(TypeSupport& ts, const T& sample) {
  std::vector<char> buf(ts.get_serialized_size_provider(const_cast<T*>(&sample))());
  eprosima::fastcdr::FastBuffer fb(buf.data(), buf.size());
  eprosima::fastcdr::Cdr cdr(fb, eprosima::fastcdr::Cdr::BIG_ENDIANNESS, eprosima::fastcdr::Cdr::DDS_CDR);
  cdr.serialize_encapsulation();
  sample.serialize(cdr);
  return Bytes(buf.begin(), buf.begin() + static_cast<std::ptrdiff_t>(cdr.getSerializedDataLength()));
}

template <class T>
bool deserialize(TypeSupport& ts, const Bytes& bytes, T& out) {
  SerializedPayload_t p(static_cast<std::uint32_t>(bytes.size()));
  std::memcpy(p.data, bytes.data(), bytes.size());
  p.length = static_cast<std::uint32_t>(bytes.size());
  return ts.deserialize(&p, &out);
}

// --- representative samples, every sequence filled where the test says so --------------------------------------

Request ik_request() {
  Request r;
  r.client_id("client-1");
  r.request_id(42);
  r.op(OP_IK);
  r.robot("cdr");
  r.input({0.075, 0.0, -0.175});
  r.seed({0.3, 0.3, 0.3});
  r.warm_start(true);
  r.deadline_ns(1'000'000'000ULL);
  r.sent_ns(123456789ULL);
  return r;
}

//! Every section and sequence of a Request at once (no real request has all, the decoder must not care).
Request full_request(std::size_t spec_bytes) {
  Request r = ik_request();
  r.op(OP_PLAN);
  r.model(MODEL_KINETOSTATIC);
  LoadSpec load;
  load.gravity_off(true);
  load.gravity_direction({0.0, 0.0, -1.0});
  load.force({1, 2, 3});
  load.moment({0.1, 0.2, 0.3});
  load.sample_shapes(true);
  r.load({load});
  ConstrainedSpec c;
  c.policy(IK_CONSTRAINED_FALLBACK);
  c.min_singularity(0.05);
  c.interference_off(true);
  c.fault("hang");
  r.constrained({c});
  r.motion_spec(std::string(spec_bytes, 'x'));
  JobGoal g;
  g.kind(JOB_WORKSPACE);
  g.resolution(0.005);
  g.phi(0.1);
  g.interference_off(true);
  r.job({g});
  r.job_id(7);
  return r;
}

Reply ik_reply() {
  Reply r;
  r.client_id("client-1");
  r.request_id(42);
  r.op(OP_IK);
  r.status(STATUS_OK);
  r.message("");
  r.pose({0.075, 0, -0.175});
  r.actuation({0.19, 0.49, 0.49});
  r.jacobian({1, 2, 3, 4, 5, 6, 7, 8, 9});
  r.near_singular(true);
  r.roots_per_chain({2, 2, 2});
  r.description("{\"robot\": \"cdr\"}");
  r.sent_ns(99);
  return r;
}

TrajectorySampleMsg sample(int i) {
  TrajectorySampleMsg s;
  s.t(0.02 * i);
  s.segment(i % 3);
  s.s(0.001 * i);
  s.v(0.05);
  s.a(-0.25);
  s.pose({0.01 * i, 0, -0.2});
  s.actuation({0.3, 0.31, 0.32});
  s.bending_angle({0.1, 0.2, 0.3});
  s.singularity(0.5);
  s.det_a_sign(1);
  s.det_b_sign(-1);
  return s;
}

//! Every section of a Reply, `samples` plan samples, `grid_bytes` of workspace bits.
Reply full_reply(int samples, std::size_t grid_bytes) {
  Reply r = ik_reply();
  KinetostaticResultMsg k;
  k.compliance({1, 2, 3, 4, 5, 6, 7, 8, 9});
  for (int t = 0; t < 3; ++t) {
    k.translators()[static_cast<std::size_t>(t)].tip_force({1.0 * t, 2, 3});
    k.translators()[static_cast<std::size_t>(t)].shape(std::vector<double>(static_cast<std::size_t>(3 * (21 + t)), 0.5));
  }
  k.load_steps(4);
  r.kinetostatic({k});
  ConstrainedResultMsg c;
  c.distance(0.001);
  for (int i = 0; i < 32; ++i) {
    ActiveConstraintMsg a;
    a.name("limit " + std::to_string(i));
    a.value(i);
    a.bound(i + 1);
    c.active().push_back(a);
  }
  c.used_ipopt(true);
  c.ipopt_status("Solve_Succeeded");
  c.ipopt_iterations(17);
  r.constrained({c});
  PlanResult p;
  p.duration(0.02 * samples);
  p.length(0.1);
  for (int i = 0; i < samples; ++i) p.samples().push_back(sample(i));
  r.plan({p});
  JobReply j;
  j.job_id(3);
  j.state(JOB_COMPLETED);
  WorkspaceResultMsg w;
  w.cells({100, 100, static_cast<std::int32_t>(grid_bytes * 8 / 10000 + 1)});
  w.inside_bits(Bytes(grid_bytes, 0xA5));
  w.count(12345);
  j.workspace({w});
  r.job({j});
  return r;
}

ServiceStatus full_status() {
  ServiceStatus s;
  s.instance_id("contimod-1");
  s.version("0.1.0");
  s.uptime_s(12.5);
  s.robots({"cdr", "planar"});
  s.workers(2);
  for (int i = 0; i < 40; ++i) {
    OpCount c;
    c.op("ik");
    c.status(i);
    c.count(1000 + i);
    s.counts().push_back(c);
    OpLatency l;
    l.op("plan");
    l.samples(i);
    l.p50_us(100);
    l.max_us(900);
    s.latency().push_back(l);
  }
  s.shutting_down(true);
  s.malformed(3);
  s.jobs_orphaned(1);
  return s;
}

//! Decodes `sample` through the guarded type, little- and big-endian: the same sample comes back, and the
//! pre-scan ends exactly where the serializer ended (a field the schema walker forgot or misplaced shows here).
template <class T>
void expect_round_trip(TypeSupport ts, const T& sample,
                       std::optional<std::size_t> (*prescan)(const std::uint8_t*, std::size_t)) {
  for (const bool big : {false, true}) {
    SCOPED_TRACE(big ? "big-endian" : "little-endian");
    const Bytes bytes = big ? serialize_big_endian(ts, sample) : serialize(ts, sample);
    const auto scanned = prescan(bytes.data(), bytes.size());
    ASSERT_TRUE(scanned.has_value());
    EXPECT_EQ(*scanned + 4, bytes.size());
    T back;
    ASSERT_TRUE(deserialize(ts, bytes, back));
    EXPECT_TRUE(back == sample);
  }
}

TEST(GuardedTypes, ValidRequestsDecodeAsSent) {
  expect_round_trip(contimo::idl::request_type(), Request{}, contimo::idl::prescan::request);
  expect_round_trip(contimo::idl::request_type(), ik_request(), contimo::idl::prescan::request);
  expect_round_trip(contimo::idl::request_type(), full_request(100), contimo::idl::prescan::request);
  // The largest motion spec the daemon takes (64 KiB) with every section beside it.
  expect_round_trip(contimo::idl::request_type(), full_request(64 * 1024), contimo::idl::prescan::request);
}

TEST(GuardedTypes, ValidRepliesDecodeAsSent) {
  expect_round_trip(contimo::idl::reply_type(), Reply{}, contimo::idl::prescan::reply);
  expect_round_trip(contimo::idl::reply_type(), ik_reply(), contimo::idl::prescan::reply);
  expect_round_trip(contimo::idl::reply_type(), full_reply(3, 10), contimo::idl::prescan::reply);
  // The daemon's default plan cap (5000 samples), and contimod's --max-plan-samples ceiling (200,000: ~33 MB,
  // under the 48 MiB reply limit) with a 1 MB workspace grid.
  expect_round_trip(contimo::idl::reply_type(), full_reply(5000, 1000), contimo::idl::prescan::reply);
  expect_round_trip(contimo::idl::reply_type(), full_reply(200000, 1 << 20), contimo::idl::prescan::reply);
}

TEST(GuardedTypes, ValidStatusDecodesAsSent) {
  expect_round_trip(contimo::idl::status_type(), ServiceStatus{}, contimo::idl::prescan::status);
  expect_round_trip(contimo::idl::status_type(), full_status(), contimo::idl::prescan::status);
}

//! Every truncation of a valid sample: the pre-scan refuses exactly when Fast CDR itself fails (so it never
//! refuses what Fast CDR could decode, and its positions are Fast CDR's), and the guarded type refuses them all.
template <class Generated, class T>
void expect_truncations_agree(const T& sample, std::optional<std::size_t> (*prescan)(const std::uint8_t*, std::size_t),
                              TypeSupport guarded) {
  Generated plain;
  TypeSupport plain_ts(new Generated);
  const Bytes full = serialize(plain_ts, sample);
  for (std::size_t n = 0; n < full.size(); ++n) {
    const Bytes cut(full.begin(), full.begin() + static_cast<std::ptrdiff_t>(n));
    T out;
    bool generated_ok = false;
    try {
      generated_ok = deserialize(plain_ts, cut, out);
    } catch (...) {
    }
    EXPECT_EQ(prescan(cut.data(), cut.size()).has_value(), generated_ok) << "cut at " << n << " of " << full.size();
    EXPECT_FALSE(deserialize(guarded, cut, out)) << "cut at " << n;
  }
}

TEST(GuardedTypes, TruncatedSamplesAreRefusedWhereFastCdrFails) {
  expect_truncations_agree<RequestPubSubType>(full_request(20), contimo::idl::prescan::request,
                                              contimo::idl::request_type());
  expect_truncations_agree<ReplyPubSubType>(full_reply(2, 3), contimo::idl::prescan::reply,
                                            contimo::idl::reply_type());
  expect_truncations_agree<ServiceStatusPubSubType>(full_status(), contimo::idl::prescan::status,
                                                    contimo::idl::status_type());
}

// --- forged lengths ------------------------------------------------------------------------------------------

//! Zero bytes after `b` up to `total` bytes, or (total 0) one byte per claimed element after the count field
//! at `at`: just enough for Fast CDR's own check (no more elements than bytes left) to pass.
Bytes pad(Bytes b, std::size_t at, std::uint32_t count, std::size_t total) {
  b.resize(total != 0 ? std::max(total, b.size()) : std::max(b.size(), at + 4 + count), 0);
  return b;
}

//! A Reply with every section empty ends with the four sections' counts, in IDL order: kinetostatic,
//! constrained, plan, job. `section` (0..3) of them claims `count` elements; padded as pad() says.
Bytes forged_reply(int section, std::uint32_t count, std::size_t total = 0) {
  TypeSupport ts(new ReplyPubSubType);
  Bytes b = serialize(ts, ik_reply());
  const std::size_t at = b.size() - 16 + 4 * static_cast<std::size_t>(section);
  std::memcpy(b.data() + at, &count, 4);  // little-endian, as serialized on this host
  return pad(std::move(b), at, count, total);
}

//! A Reply with one plan section of no samples ends with the samples count, then the job count.
Bytes forged_plan_samples(std::uint32_t count, std::size_t total = 0) {
  TypeSupport ts(new ReplyPubSubType);
  Reply r = ik_reply();
  r.plan({PlanResult{}});
  Bytes b = serialize(ts, r);
  const std::size_t at = b.size() - 8;
  std::memcpy(b.data() + at, &count, 4);
  return pad(std::move(b), at, count, total);
}

TEST(GuardedTypes, AReplyClaimingTenToTheEightElementsInOneKilobyteIsRefusedAtOnce) {
  TypeSupport ts = contimo::idl::reply_type();
  const auto malformed0 = contimo::idl::decode_stats().malformed.load();
  for (int section = 0; section < 4; ++section) {
    const Bytes b = forged_reply(section, 100'000'000u, 1024);
    ASSERT_EQ(b.size(), 1024u);
    EXPECT_FALSE(contimo::idl::prescan::reply(b.data(), b.size()).has_value()) << "section " << section;
    Reply out;
    const auto t0 = std::chrono::steady_clock::now();
    EXPECT_FALSE(deserialize(ts, b, out)) << "section " << section;
    const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    EXPECT_LT(ms, 50.0) << "section " << section;
  }
  const Bytes s = forged_plan_samples(100'000'000u, 1024);
  EXPECT_FALSE(contimo::idl::prescan::reply(s.data(), s.size()).has_value());
  Reply out;
  EXPECT_FALSE(deserialize(ts, s, out));
  EXPECT_EQ(contimo::idl::decode_stats().malformed.load() - malformed0, 5u) << "refusals are counted as malformed";
}

TEST(GuardedTypes, OneByteAnElementPassesFastCdrsOwnCheckButNotThePrescan) {
  // What the README's 593 MB came from: a count Fast CDR accepts (no more than the bytes left), far more
  // elements than those bytes could hold. Every section, and a plan's samples, at 10^5 in 100 kB.
  for (int section = 0; section < 4; ++section) {
    const Bytes b = forged_reply(section, 100'000u);
    EXPECT_FALSE(contimo::idl::prescan::reply(b.data(), b.size()).has_value()) << "section " << section;
  }
  const Bytes s = forged_plan_samples(100'000u);
  EXPECT_FALSE(contimo::idl::prescan::reply(s.data(), s.size()).has_value());
  // A request's sections likewise (the 96 KiB limit bounded them to ~8.6 MB; now to about the payload's size):
  // the fields before `load` written one by one, then 50,000 loads claimed in 96 kB of zeros.
  std::vector<char> buf(96 * 1024);
  eprosima::fastcdr::FastBuffer fb(buf.data(), buf.size());
  eprosima::fastcdr::Cdr c(fb, eprosima::fastcdr::Cdr::DEFAULT_ENDIAN, eprosima::fastcdr::Cdr::DDS_CDR);
  c.serialize_encapsulation();
  c << std::string("client-1") << std::uint64_t{1} << std::uint32_t{OP_IK} << std::string("cdr")
    << std::uint32_t{MODEL_KINETOSTATIC} << std::int32_t{0} << std::vector<double>{} << std::vector<double>{}
    << false << std::uint64_t{0} << std::uint64_t{0} << std::uint32_t{50'000};
  const Bytes r(buf.begin(), buf.end());
  EXPECT_FALSE(contimo::idl::prescan::request(r.data(), r.size()).has_value());
  TypeSupport guarded = contimo::idl::request_type();
  Request out;
  EXPECT_FALSE(deserialize(guarded, r, out));
  // The same prefix with 10 loads claimed still walks past them into the zeros: not refused for its count
  // (10 loads fit), but for what follows (a zero motion_spec length is fine, the rest is zeros: it decodes).
  std::uint32_t ten = 10;
  std::memcpy(buf.data() + c.getSerializedDataLength() - 4, &ten, 4);
  const Bytes r10(buf.begin(), buf.end());
  EXPECT_TRUE(contimo::idl::prescan::request(r10.data(), r10.size()).has_value());
  EXPECT_TRUE(deserialize(guarded, r10, out));
  EXPECT_EQ(out.load().size(), 10u);
}

//! The fresh process's growth of maxrss [kB] while the guarded (or, for the before-figure, the generated) type
//! decodes a 1 MB reply claiming 10^6 kinetostatic sections: test_guarded_types --measure-peak guarded|generated
long measure_peak_in_child(const char* which) {
  char exe[4096];
  const ssize_t n = readlink("/proc/self/exe", exe, sizeof exe - 1);
  if (n <= 0) return -1;
  exe[n] = '\0';
  const std::string cmd = std::string(exe) + " --measure-peak " + which;
  FILE* f = popen(cmd.c_str(), "r");
  if (f == nullptr) return -1;
  long kb = -1;
  if (std::fscanf(f, "peak growth %ld kB", &kb) != 1) kb = -1;
  pclose(f);
  return kb;
}

TEST(GuardedTypes, AOneMegabyteForgedReplyCostsTheReaderLittleMemory) {
  const long kb = measure_peak_in_child("guarded");
  ASSERT_GE(kb, 0) << "the measuring child failed";
  std::printf("guarded Reply, 1 MB payload claiming 10^6 kinetostatic sections: peak RSS +%ld kB\n", kb);
  EXPECT_LT(kb, 4 * 1024) << "the reader allocated for the forged length";
}

// The before-figure on demand (allocates ~600 MB): --gtest_also_run_disabled_tests --gtest_filter='*Generated*'
TEST(GuardedTypes, DISABLED_TheGeneratedTypeAloneAmplifiesTheSameReply) {
  const long kb = measure_peak_in_child("generated");
  ASSERT_GE(kb, 0) << "the measuring child failed";
  std::printf("generated Reply (no pre-scan), same payload: peak RSS +%ld kB\n", kb);
  EXPECT_GT(kb, 100 * 1024);
}

int measure_peak(const std::string& which) {
  const Bytes b = forged_reply(0, 1'000'000u);
  SerializedPayload_t p(static_cast<std::uint32_t>(b.size()));
  std::memcpy(p.data, b.data(), b.size());
  p.length = static_cast<std::uint32_t>(b.size());
  TypeSupport ts = which == "generated" ? TypeSupport(new ReplyPubSubType) : contimo::idl::reply_type();
  Reply out;
  rusage before{}, after{};
  getrusage(RUSAGE_SELF, &before);
  bool ok = false;
  try {
    ok = ts.deserialize(&p, &out);
  } catch (...) {
  }
  getrusage(RUSAGE_SELF, &after);
  std::printf("peak growth %ld kB (decoded: %s)\n", after.ru_maxrss - before.ru_maxrss, ok ? "yes" : "no");
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc == 3 && std::string(argv[1]) == "--measure-peak") return measure_peak(argv[2]);
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
