// plan end to end: a real contimod, `contimo plan` and `contimo-pick-and-place` processes over loopback DDS,
// compared with their --local runs; the largest reply the daemon allows, and one sample more.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <csignal>
#include <filesystem>
#include <unistd.h>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

#include "contimo/robot_registry.hpp"
#include "contimo_client/client.hpp"
#include "contimo_client/raw.hpp"  // the plan reply's solve time
#include "contimo_wire/plan_wire.hpp"
#include "support/daemon.hpp"

namespace {

using namespace contimo;
using client::Code;
using Clock = std::chrono::steady_clock;

using test_support::client_options;
using test_support::CommandOutput;
using test_support::Process;

//! contimod without its periodic stats log line.
class PlanDaemon : public test_support::Daemon {
 public:
  explicit PlanDaemon(int domain, std::vector<std::string> extra = {}) : Daemon(domain, with_no_stats(std::move(extra))) {}

 private:
  static std::vector<std::string> with_no_stats(std::vector<std::string> extra) {
    extra.insert(extra.begin(), {"--stats-s", "0"});
    return extra;
  }
};

int test_domain() { return test_support::test_domain(160, 60); }  // 160..219: clear of test_e2e's 10..159

//! Runs a shell command line, its stdout captured (stderr goes to the test log).
CommandOutput run(const std::string& command) { return test_support::run_command(command); }

std::string cli(int domain) { return std::string(CONTIMO_CLI_PATH) + " --domain " + std::to_string(domain) + " --timeout 20"; }
std::string pnp(int domain) {
  return std::string(PNP_PATH) + " --jobs " + PNP_JOBS + " --domain " + std::to_string(domain) + " --timeout 20";
}

//! The schedule JSON without its wall-clock field (how long each answer took differs between runs).
nlohmann::json without_timing(const std::string& text) {
  nlohmann::json j = nlohmann::json::parse(text);
  for (auto& job : j["jobs"]) job.erase("planning_ms");
  return j;
}

TEST(PlanE2E, ContimoPlanOverTheDaemonPrintsWhatLocalPrints) {
  const int domain = test_domain();
  PlanDaemon daemon(domain);
  ASSERT_TRUE(daemon.answers(client::Millis(15000)));
  const std::string svg_dds = "plan_e2e_dds.svg", svg_local = "plan_e2e_local.svg";
  const std::vector<std::string> commands = {
      "plan --robot planar --circle 0,0,0.05 --v-max 0.05 --a-max 0.25 --json",
      "plan --robot cdr --pick-and-place -0.1,0,-0.225:0.1,0.05,-0.225 --lift 0.04 --v-max 0.4 --a-max 4 --json",
      "plan --robot cdr --pick-and-place -0.1,0,-0.225:0.1,0.05,-0.225 --lift 0.04 --v-max 0.4 --a-max 4 --csv",
      "plan --robot planar --line 0,0,-0.5:-0.09,0,-0.5 --json",  // refused: singular
      "plan --robot planar --line 0,0,-0.5:-0.09,0,-0.5",
      "plan --robot cdr --line 0,0,-0.2:0,0,-0.6 --v-max 0.4 --a-max 4 --json",  // refused: out of the workspace
      "plan --robot cdr --line 0,0,-0.2:0.01,0,-0.2 --v-max -1 --json",          // refused: invalid spec
  };
  for (const std::string& c : commands) {
    const CommandOutput local = run(std::string(CONTIMO_CLI_PATH) + " --local " + c);
    const CommandOutput dds = run(cli(domain) + " " + c);
    EXPECT_EQ(dds.status, local.status) << c;
    EXPECT_EQ(dds.out, local.out) << c;
    EXPECT_FALSE(local.out.empty()) << c;
  }
  const std::string plot = " plan --robot planar --circle 0,0,0.05 --v-max 0.05 --a-max 0.25 --plot ";
  ASSERT_EQ(run(std::string(CONTIMO_CLI_PATH) + " --local" + plot + svg_local).status, 0);
  ASSERT_EQ(run(cli(domain) + plot + svg_dds).status, 0);
  std::ifstream a(svg_local), b(svg_dds);
  std::stringstream sa, sb;
  sa << a.rdbuf();
  sb << b.rdbuf();
  EXPECT_GT(sa.str().size(), 1000u);
  EXPECT_EQ(sa.str(), sb.str());
  // An unknown robot is the same error as --local gives (exit 3).
  const CommandOutput unknown = run(cli(domain) + " plan --robot scara --line 0,0,0:0,0,0.01 2>&1");
  EXPECT_EQ(unknown.status, 3);
  EXPECT_THAT(unknown.out, ::testing::HasSubstr("unknown robot 'scara'"));
  EXPECT_TRUE(daemon.running());
}

TEST(PlanE2E, ThePickAndPlaceSchedulerOverTheDaemonReportsTheLocalSchedule) {
  const int domain = test_domain();
  PlanDaemon daemon(domain);
  ASSERT_TRUE(daemon.answers(client::Millis(15000)));
  const CommandOutput local = run(std::string(PNP_PATH) + " --local --json --jobs " + PNP_JOBS);
  const CommandOutput dds = run(pnp(domain) + " --json");
  ASSERT_EQ(local.status, 0) << local.out;
  ASSERT_EQ(dds.status, 0) << dds.out;
  const nlohmann::json want = without_timing(local.out), got = without_timing(dds.out);
  EXPECT_EQ(got, want);
  EXPECT_EQ(got["refused"], 1);  // the example's deliberately unreachable job
  EXPECT_GT(got["cycle_time"].get<double>(), 1.0);
  // The text report says the same, apart from the "answered [ms]" column.
  const CommandOutput text = run(pnp(domain));
  EXPECT_THAT(text.out, ::testing::HasSubstr("1 refused"));
  EXPECT_THAT(text.out, ::testing::HasSubstr("refused: actuation_limit at sample"));
}

TEST(PlanE2E, TwoSchedulersAndAnIkClientAtOnceAgainstOneDaemon) {
  const int domain = test_domain();
  PlanDaemon daemon(domain);
  ASSERT_TRUE(daemon.answers(client::Millis(15000)));
  const nlohmann::json want = without_timing(run(std::string(PNP_PATH) + " --local --json --jobs " + PNP_JOBS).out);
  // Both schedulers with every job in flight at once, while a checking ik/fk client runs beside them.
  const std::string check = std::string(CHECK_CLIENT_PATH) + " --domain " + std::to_string(domain) + " --count 300";
  CommandOutput checked;
  std::vector<CommandOutput> schedules(2);
  std::vector<std::thread> threads;
  threads.emplace_back([&] { checked = run(check + " 2>&1"); });
  for (auto& s : schedules) threads.emplace_back([&s, domain] { s = run(pnp(domain) + " --json --in-flight 6"); });
  for (auto& t : threads) t.join();
  for (const CommandOutput& s : schedules) {
    ASSERT_EQ(s.status, 0) << s.out;
    EXPECT_EQ(without_timing(s.out), want);
  }
  EXPECT_EQ(checked.status, 0) << checked.out;
  EXPECT_THAT(checked.out, ::testing::HasSubstr("wrong 0, lost 0, misrouted 0"));
  EXPECT_TRUE(daemon.running());
}

// A motion of `samples` samples at 20 ms: a zero-length move that dwells (same pose, full-size reply).
std::string dwell_spec(double dwell_s) {
  std::ostringstream s;
  s.precision(17);
  s << R"({"v_max": 0.1, "a_max": 1, "cycle_time": 0.02, "segments": [{"line": {"from": [0, 0, -0.2], "to": [0, 0, -0.2]}, "dwell": )"
    << dwell_s << "}]}";
  return s.str();
}

TEST(PlanE2E, TheLargestReplyIsDeliveredAndALargerPlanIsRefusedCleanly) {
  const int domain = test_domain();
  PlanDaemon daemon(domain);
  client::Client c(client_options(domain));
  ASSERT_TRUE(c.wait_for_service(client::Millis(15000)));
  client::CallOptions o;
  o.timeout = client::Millis(20000);
  const RobotRegistry reg = RobotRegistry::load_directory(default_robot_dir());

  // 99.97 s of dwell at 20 ms: 5000 samples, the daemon's default cap (about 0.7 MB).
  const std::string biggest = dwell_spec(99.97);
  const client::Result big = c.plan("cdr", biggest, o);
  ASSERT_EQ(big.code, Code::ok) << big.message;
  const Trajectory got = client::trajectory_of(big);
  const Trajectory want = plan_trajectory(*reg.find("cdr"), parse_motion_spec(biggest));
  ASSERT_EQ(got.samples.size(), 5000u);
  ASSERT_EQ(want.samples.size(), 5000u);
  EXPECT_EQ(got.samples.back().actuation, want.samples.back().actuation);
  EXPECT_EQ(got.duration, want.duration);
  std::printf("plan reply of 5000 samples: %zu bytes, round trip %.2f ms (planning in the daemon %.2f ms)\n",
              wire::plan_reply_size(5000), big.round_trip_us / 1000.0, big.reply->msg.solve_time_us() / 1000.0);

  // One sample more (and the planner's own 200000 default, and a million asked for): refused at once.
  for (const std::string& spec : {dwell_spec(99.99), dwell_spec(3600.0)}) {
    const auto t0 = Clock::now();
    const client::Result r = c.plan("cdr", spec, o);
    EXPECT_EQ(r.code, Code::invalid_request);
    EXPECT_THAT(r.message, ::testing::HasSubstr("more than the limit of 5000"));
    EXPECT_LT(Clock::now() - t0, std::chrono::seconds(2));
  }
  // Several large replies in flight at once, then the daemon still serves small requests.
  std::vector<std::future<client::Result>> many;
  for (int i = 0; i < 8; ++i) many.push_back(c.plan_async("cdr", biggest, o));
  for (auto& f : many) {
    const client::Result r = f.get();
    ASSERT_EQ(r.code, Code::ok) << r.message;
    EXPECT_EQ(client::trajectory_of(r).samples.size(), 5000u);
  }
  EXPECT_EQ(c.ping(o).code, Code::ok);
  EXPECT_EQ(c.ik("cdr", IkRequest{Vec3(0.075, 0.0, -0.175), std::nullopt}, o).code, Code::ok);
  // A 500-sample reply's round trip (the README's figure).
  const std::string ten_s = dwell_spec(9.99);
  const client::Result r500 = c.plan("cdr", ten_s, o);
  ASSERT_EQ(r500.code, Code::ok);
  std::printf("plan reply of %zu samples: %zu bytes, round trip %.2f ms (planning in the daemon %.2f ms)\n",
              client::trajectory_of(r500).samples.size(), wire::plan_reply_size(client::trajectory_of(r500).samples.size()),
              r500.round_trip_us / 1000.0, r500.reply->msg.solve_time_us() / 1000.0);
  EXPECT_TRUE(daemon.running());
}

TEST(PlanE2E, TheSampleCapIsADaemonFlag) {
  const int domain = test_domain();
  PlanDaemon daemon(domain, {"--max-plan-samples", "80"});
  ASSERT_TRUE(daemon.answers(client::Millis(15000)));
  const std::string pnp_args = " plan --robot cdr --pick-and-place -0.1,0,-0.225:0.1,0.05,-0.225 --lift 0.04 --v-max 0.4 --a-max 4 --json";
  const CommandOutput fits = run(cli(domain) + pnp_args);  // 72 samples
  EXPECT_EQ(fits.status, 0) << fits.out;
  const CommandOutput over = run(cli(domain) + pnp_args + " --cycle 0.01");  // 143 samples
  EXPECT_EQ(over.status, 1);
  const nlohmann::json j = nlohmann::json::parse(over.out);
  EXPECT_EQ(j["status"], "invalid_request");
  EXPECT_THAT(j["message"].get<std::string>(), ::testing::HasSubstr("more than the limit of 80"));
  EXPECT_EQ(run(std::string(CONTIMO_CLI_PATH) + " --local" + pnp_args + " --cycle 0.01").status, 0);  // no cap in process
}

// A robot file with the CDR's structural interferences on: a slider move that swings translator 1 over
// guideway 3 is refused by the daemon as by --local, naming the interference and the sample; the same move on
// the shipped file (switch off) passes.
TEST(PlanE2E, APlanThroughAStructuralInterferenceIsRefusedOverTheDaemonAsLocally) {
  namespace fs = std::filesystem;
  const int domain = test_domain();
  const fs::path dir = fs::temp_directory_path() / ("contimo_plan_interference_" + std::to_string(::getpid()));
  fs::create_directories(dir / "robots");
  std::ifstream in(fs::path(CONTIMO_SOURCE_ROBOT_DIR) / "cdr.json");
  nlohmann::json cdr = nlohmann::json::parse(in, nullptr, true, true);  // the shipped file has comments
  cdr["name"] = "cdr_structural";
  cdr["interference"]["structural"] = true;
  std::ofstream(dir / "robots" / "cdr_structural.json") << cdr.dump(2);
  for (const char* shipped : {"cdr.json", "planar.json"})
    fs::copy_file(fs::path(CONTIMO_SOURCE_ROBOT_DIR) / shipped, dir / "robots" / shipped, fs::copy_options::overwrite_existing);
  const fs::path spec = dir / "move.json";
  std::ofstream(spec) << R"({"segments": [{"actuator": {"from": [0.30, 0.30, 0.30], "to": [0.29, 0.37, 0.47]}}],)"
                      << R"( "v_max": 0.1, "a_max": 1.0})";
  PlanDaemon daemon(domain, {"--robot-dir", (dir / "robots").string()});
  ASSERT_TRUE(daemon.answers(client::Millis(15000)));
  const std::string args = " plan --robot cdr_structural --spec " + spec.string() + " --json";
  const CommandOutput dds = run(cli(domain) + args);
  const CommandOutput local = run(std::string(CONTIMO_CLI_PATH) + " --local --robot-dir " + (dir / "robots").string() + args);
  EXPECT_EQ(dds.status, 1) << dds.out;
  EXPECT_EQ(dds.out, local.out);
  const nlohmann::json j = nlohmann::json::parse(dds.out);
  EXPECT_EQ(j["status"], "limit_violation");
  EXPECT_EQ(j["failure"]["kind"], "interference");
  EXPECT_GT(j["failure"]["sample"].get<int>(), 0);
  EXPECT_THAT(j["message"].get<std::string>(), ::testing::HasSubstr("interference at sample"));
  EXPECT_THAT(j["message"].get<std::string>(),
              ::testing::HasSubstr("translator 1 comes"));
  EXPECT_THAT(j["message"].get<std::string>(), ::testing::HasSubstr("guideway 3 (translator-guideway interference)"));
  const CommandOutput off = run(cli(domain) + " plan --robot cdr --spec " + spec.string() + " --json");
  EXPECT_EQ(off.status, 0) << off.out;
  fs::remove_all(dir);
}

// A measurement, not part of the suite (run with --gtest_also_run_disabled_tests): the daemon's memory as one
// client collects N largest plans one after another (its reply writer keeps up to 512 of them).
TEST(PlanE2E, DISABLED_DaemonMemoryUnderManyLargestPlans) {
  const int domain = test_domain();
  PlanDaemon daemon(domain);
  client::Client c(client_options(domain));
  ASSERT_TRUE(c.wait_for_service(client::Millis(15000)));
  client::CallOptions o;
  o.timeout = client::Millis(20000);
  const std::string biggest = dwell_spec(99.97);
  const char* env = std::getenv("CONTIMO_PLAN_COUNT");
  const int n = env ? std::atoi(env) : 600;
  std::printf("daemon RSS before: %.1f MB\n", daemon.rss_mb());
  const auto t0 = Clock::now();
  for (int i = 1; i <= n; ++i) {
    ASSERT_EQ(c.plan("cdr", biggest, o).code, Code::ok) << i;
    if (i % 100 == 0) std::printf("after %d plans: daemon RSS %.1f MB\n", i, daemon.rss_mb());
  }
  std::printf("%d plans of 5000 samples in %.2f s\n", n, std::chrono::duration<double>(Clock::now() - t0).count());
  EXPECT_EQ(c.ping(o).code, Code::ok);
}

// Over the default loopback profile the 0.76 MB reply is cut into UDP fragments (64 KB datagrams) and reassembled
// (the other tests); over the opt-in shared-memory profile a same-host reply takes shared memory: both paths must
// deliver it whole.
TEST(PlanE2E, TheLargestReplyCrossesSharedMemoryToo) {
  const std::string profile = std::string(CONTIMO_PROFILE_DIR) + "/loopback-shm.xml", spec = "plan_e2e_5000.json";
  std::ofstream(spec) << dwell_spec(99.97);
  const int domain = test_domain();
  PlanDaemon daemon(domain, {"--profile", profile});
  const std::string args = " plan --robot cdr --spec " + spec + " --json";
  const CommandOutput local = run(std::string(CONTIMO_CLI_PATH) + " --local" + args);
  const CommandOutput dds = run(cli(domain) + " --profile " + profile + args);
  ASSERT_EQ(local.status, 0);
  EXPECT_EQ(dds.status, 0);
  EXPECT_EQ(nlohmann::json::parse(local.out)["samples"].size(), 5000u);
  EXPECT_TRUE(dds.out == local.out) << "the shared-memory reply differs (" << dds.out.size() << " vs " << local.out.size() << " bytes)";
  EXPECT_TRUE(daemon.running());
}

}  // namespace
