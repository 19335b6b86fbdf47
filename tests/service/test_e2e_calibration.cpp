// End to end, real processes on loopback (one DDS domain per test, 220..229): calibration over contimod.
// calibrate and backlash as jobs, evaluate as a request, each answering as `contimo --local` does; a calibrate job
// cancelled by its owner only; a malformed CSV refused with file:line:column; SIGHUP reloading the robot
// directory while a client keeps sending ik, and a broken file keeping the previous robots served.
#include <gtest/gtest.h>

#include <atomic>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

#include "contimo_client/calibration.hpp"
#include "contimo_client/client.hpp"
#include "contimo_client/raw.hpp"
#include "support/daemon.hpp"

extern "C" const char* __asan_default_options() { return "new_delete_type_mismatch=0"; }

namespace {

using namespace contimo;
using client::Code;
using nlohmann::json;
using Clock = std::chrono::steady_clock;
using Ms = std::chrono::milliseconds;
namespace fs = std::filesystem;

using test_support::client_options;
using test_support::Process;
using test_support::run_command;

// 220..229. The brief asked for 233..250, but Fast DDS's default port mapping (7400 + 250 d) ends at domain 232
// (contimod refuses more); 220..229 is shared only with test_e2e_constrained and test_churn (RUN_SERIAL).
int test_domain() { return test_support::test_domain(220, 10); }

std::string read_file(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// A scratch directory of this test, removed at the end.
struct Scratch {
  fs::path dir;
  explicit Scratch(const std::string& name)
      : dir(fs::temp_directory_path() / ("contimo_e2e_calib_" + name + "_" + std::to_string(getpid()))) {
    fs::remove_all(dir);
    fs::create_directories(dir);
  }
  ~Scratch() { fs::remove_all(dir); }
  std::string operator/(const std::string& f) const { return (dir / f).string(); }
};

std::string cli(int domain) {
  return std::string(CONTIMO_CLI_PATH) + " --domain " + std::to_string(domain) + " --timeout 30 ";
}

json parse(const std::string& out) {
  json j = json::parse(out, nullptr, false);
  return j.is_discarded() ? json() : j;
}

// The daemon's answer and this process's differ only in what names the run (the output paths, the date).
json without(json j, std::initializer_list<const char*> keys) {
  for (const char* k : keys) j.erase(k);
  return j;
}

// A generated planar data set (the paper's protocol: 126 train, 63 test rows), a seeded truth.
std::string sample(const Scratch& s, const std::string& kind = "calibration") {
  const std::string path = s / (kind + ".csv");
  const auto r = run_command(std::string(CONTIMO_CLI_PATH) + " calibrate-sample --robot planar --seed 7 --kind " + kind +
                             " --repeats 3 --out " + path + " >/dev/null");
  EXPECT_EQ(r.status, 0);
  return path;
}

TEST(CalibrationE2E, ACalibrateJobGivesTheParametersOfTheLocalRun) {
  const int domain = test_domain();
  Scratch s("calibrate");
  const std::string data = sample(s);
  Process daemon(test_support::contimod_args(domain, "error", {"--ipopt-workers", "0"}));
  ASSERT_TRUE(test_support::service_answers(domain, Ms(10000)));
  const std::string args = "calibrate --robot planar --measurements " + data + " --json --out ";
  const auto remote = run_command(cli(domain) + args + (s / "remote.json"));
  const auto local = run_command(cli(domain) + "--local " + args + (s / "local.json"));
  ASSERT_EQ(remote.status, 0) << remote.out;
  ASSERT_EQ(local.status, 0) << local.out;
  const json r = parse(remote.out), l = parse(local.out);
  ASSERT_EQ(r.value("status", ""), "ok") << remote.out;
  ASSERT_GT(r["parameters"].size(), 20u);
  // Same library, same data, one thread each: the same numbers, so the whole report is equal.
  EXPECT_EQ(without(r, {"out"}), without(l, {"out"}));
  // The calibrated robot files differ only in their date.
  json rf = json::parse(read_file(s.dir / "remote.json")), lf = json::parse(read_file(s.dir / "local.json"));
  rf["calibration"].erase("date");
  lf["calibration"].erase("date");
  EXPECT_EQ(rf, lf);
}

TEST(CalibrationE2E, OnlyTheOwnerMayCancelACalibrateJob) {
  const int domain = test_domain();
  Scratch s("cancel");
  const std::string data = sample(s);
  Process daemon(test_support::contimod_args(domain, "error", {"--ipopt-workers", "0"}));
  client::Client owner(client_options(domain)), other(client_options(domain));
  ASSERT_TRUE(owner.wait_for_service(Ms(10000)));
  ASSERT_TRUE(other.wait_for_service(Ms(10000)));
  std::atomic<int32_t> final_state{-1};
  owner.on_feedback([&](const client::JobInfo& j) {
    if (!wire::is_active(j.state)) final_state = static_cast<int32_t>(j.state);
  });
  wire::CalibrateGoal goal{read_file(data), "calibration.csv", 0, 0.0};
  client::CallOptions o;
  o.timeout = Ms(5000);
  const client::Result started = client::job_start_calibrate(owner, "planar", goal, o);
  ASSERT_TRUE(started.ok()) << started.message;
  const auto job = client::job_of(started);
  ASSERT_TRUE(job);
  ASSERT_TRUE(client::raw::reply_of(started));
  EXPECT_EQ(client::raw::reply_of(started)->job()[0].kind(), contimo_msgs::JOB_CALIBRATE);
  // A fit of all 13 families takes ~0.2 s; both cancels take a round trip each (~1 ms).
  const client::Result foreign = other.job_cancel(job->job_id, o);
  EXPECT_EQ(foreign.code, Code::invalid_request);
  EXPECT_NE(foreign.message.find("only the client that started"), std::string::npos) << foreign.message;
  const client::Result own = owner.job_cancel(job->job_id, o);
  ASSERT_TRUE(own.ok()) << own.message;
  const auto end = Clock::now() + Ms(5000);
  while (final_state.load() < 0 && Clock::now() < end) std::this_thread::sleep_for(Ms(10));
  EXPECT_EQ(final_state.load(), static_cast<int32_t>(client::JobState::cancelled));
  const client::Result result = owner.job_result(job->job_id, o);
  ASSERT_TRUE(result.ok());
  EXPECT_EQ(client::job_of(result)->state, client::JobState::cancelled);
  EXPECT_FALSE(client::calibration_of(result));  // a cancelled job has no result
  owner.on_feedback({});
}

TEST(CalibrationE2E, BacklashJobAndEvaluateAnswerAsTheLocalRun) {
  const int domain = test_domain();
  Scratch s("backlash");
  const std::string poses = sample(s, "poses");
  Process daemon(test_support::contimod_args(domain, "error", {"--ipopt-workers", "0"}));
  ASSERT_TRUE(test_support::service_answers(domain, Ms(10000)));
  const std::string backlash = "backlash --robot planar --steps-per-rev 2048 --min-steps 6,8,10 --resolution 0.004 --json --out ";
  const auto rb = run_command(cli(domain) + backlash + (s / "remote.csv"));
  const auto lb = run_command(cli(domain) + "--local " + backlash + (s / "local.csv"));
  ASSERT_EQ(rb.status, 0) << rb.out;
  ASSERT_EQ(lb.status, 0) << lb.out;
  EXPECT_EQ(without(parse(rb.out), {"out", "svg"}), without(parse(lb.out), {"out", "svg"}));
  EXPECT_GT(parse(rb.out).value("cells", 0), 100);
  EXPECT_EQ(read_file(s.dir / "remote.csv"), read_file(s.dir / "local.csv"));
  EXPECT_EQ(read_file(s.dir / "remote.svg"), read_file(s.dir / "local.svg"));

  const std::string evaluate = "evaluate --robot planar --measurements " + poses;
  const auto re = run_command(cli(domain) + evaluate + " --json"), le = run_command(cli(domain) + "--local " + evaluate + " --json");
  ASSERT_EQ(re.status, 0) << re.out;
  EXPECT_EQ(parse(re.out), parse(le.out));
  EXPECT_GT(parse(re.out).value("measurements", 0), 100);
  // The text report too, line for line.
  EXPECT_EQ(run_command(cli(domain) + evaluate).out, run_command(cli(domain) + "--local " + evaluate).out);
}

TEST(CalibrationE2E, IkJsonCarriesTheBacklashEstimateThroughTheDaemonAsLocally) {
  const int domain = test_domain();
  Scratch s("backlash_ik");
  const fs::path robots = s.dir / "robots";
  fs::create_directories(robots);
  // The shipped file has comments: parsed as the robot loader does.
  json motor = json::parse(read_file(fs::path(CONTIMO_SOURCE_ROBOT_DIR) / "planar.json"), nullptr, true, true);
  motor["name"] = "planar_motor";
  motor["actuation"]["motor"] = {{"steps_per_revolution", 2048}, {"min_detectable_steps", {6, 8, 10}}};
  std::ofstream(robots / "planar_motor.json") << motor.dump(2);
  fs::copy_file(fs::path(CONTIMO_SOURCE_ROBOT_DIR) / "cdr.json", robots / "cdr.json");
  Process daemon(test_support::contimod_args(domain, "error", {"--ipopt-workers", "0", "--robot-dir", robots.string()}));
  ASSERT_TRUE(test_support::service_answers(domain, Ms(10000)));
  const std::string ik = "ik --robot planar_motor --pose 0.02,-0.01,0.05 --json";
  const auto remote = run_command(cli(domain) + ik);
  const auto local = run_command(cli(domain) + "--local --robot-dir " + robots.string() + " " + ik);
  ASSERT_EQ(remote.status, 0) << remote.out;
  ASSERT_EQ(local.status, 0) << local.out;
  const json r = parse(remote.out), l = parse(local.out);
  ASSERT_TRUE(r.contains("backlash_error")) << remote.out;
  EXPECT_GT(r["backlash_error"].get<double>(), 0.0);
  EXPECT_EQ(r["backlash_error"], l["backlash_error"]);
  EXPECT_EQ(r["backlash_error_pose"], l["backlash_error_pose"]);
  // A robot without motors: no estimate, either way.
  const auto cdr = run_command(cli(domain) + "ik --robot cdr --position 0.075,0,-0.175 --json");
  ASSERT_EQ(cdr.status, 0) << cdr.out;
  EXPECT_FALSE(parse(cdr.out).contains("backlash_error")) << cdr.out;
}

TEST(CalibrationE2E, AMalformedCsvIsRefusedWithFileLineColumnAndNothingWritten) {
  const int domain = test_domain();
  Scratch s("malformed");
  const std::string bad = s / "bad.csv";
  std::ofstream(bad) << "split,dl1,dl2,dl3,m1x,m1y,m2x,m2y,m3x,m3y,x,y,phi\ntrain,0.001,oops,0,,,,,,,0,0,0\n";
  Process daemon(test_support::contimod_args(domain, "error", {"--ipopt-workers", "0"}));
  ASSERT_TRUE(test_support::service_answers(domain, Ms(10000)));
  const auto r = run_command(cli(domain) + "calibrate --robot planar --measurements " + bad + " --out " + (s / "out.json") + " 2>&1");
  EXPECT_EQ(r.status, 3) << r.out;
  EXPECT_NE(r.out.find(bad + ":2:13: column 'dl2': 'oops' is not a number"), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(s.dir / "out.json"));
  // A goal over the 64 KiB of a request's motion_spec is refused with what to do instead.
  std::string big = "split,dl1,dl2,dl3,m1x,m1y,m2x,m2y,m3x,m3y,x,y,phi\n";
  while (big.size() < 70000) big += "train,0.001,0.002,0.003,,,,,,,0.01,0.02,0.03\n";
  std::ofstream(s / "big.csv") << big;
  const auto b = run_command(cli(domain) + "calibrate --robot planar --measurements " + (s / "big.csv") + " --out " + (s / "o.json") + " 2>&1");
  EXPECT_EQ(b.status, 3) << b.out;
  EXPECT_NE(b.out.find("more than 65536"), std::string::npos) << b.out;
  EXPECT_NE(b.out.find("--local"), std::string::npos) << b.out;
}

// Sends ik (planar, constant curvature) until stopped; counts what did not come back ok.
struct IkLoad {
  client::Client c;
  std::atomic<bool> stop{false};
  std::atomic<int> sent{0}, failed{0};
  std::string first_failure;
  std::thread t;
  explicit IkLoad(int domain) : c(client_options(domain)) {}
  void start() {
    t = std::thread([this] {
      client::CallOptions o;
      o.timeout = Ms(3000);
      while (!stop.load()) {
        const client::Result r = c.ik("planar", IkRequest{Vec3(0.02, -0.01, 0.05), std::nullopt}, o);
        ++sent;
        if (!r.ok() && failed++ == 0) first_failure = std::string(wire::to_string(r.code)) + ": " + r.message;
      }
    });
  }
  void finish() {
    stop = true;
    if (t.joinable()) t.join();
  }
  ~IkLoad() { finish(); }
};

std::vector<std::string> robots_listed(client::Client& c) {
  const client::Result r = c.describe("");
  if (!r.ok()) return {};
  return json::parse(r.description).get<std::vector<std::string>>();
}

TEST(CalibrationE2E, SighupServesACalibratedFileUnderItsNameWhileIkGoesOn) {
  const int domain = test_domain();
  Scratch s("sighup");
  const fs::path robots = s.dir / "robots";
  fs::create_directories(robots);
  for (const char* f : {"planar.json", "cdr.json"}) fs::copy_file(fs::path(CONTIMO_SOURCE_ROBOT_DIR) / f, robots / f);
  const std::string data = sample(s);
  const auto cal = run_command(std::string(CONTIMO_CLI_PATH) + " --local calibrate --robot planar --measurements " + data +
                               " --name planar_cal --out " + (s / "planar_cal.json") + " >/dev/null");
  ASSERT_EQ(cal.status, 0);
  Process daemon(test_support::contimod_args(domain, "error", {"--ipopt-workers", "1", "--robot-dir", robots.string()}));
  client::Client c(client_options(domain));
  ASSERT_TRUE(c.wait_for_service(Ms(10000)));
  EXPECT_EQ(robots_listed(c), (std::vector<std::string>{"cdr", "planar"}));
  IkLoad load(domain);
  ASSERT_TRUE(load.c.wait_for_service(Ms(10000)));
  load.start();
  std::this_thread::sleep_for(Ms(300));
  // Written beside, then renamed in: the daemon never reads half a file.
  fs::copy_file(s.dir / "planar_cal.json", robots / "planar_cal.json.tmp");
  fs::rename(robots / "planar_cal.json.tmp", robots / "planar_cal.json");
  daemon.signal(SIGHUP);
  const auto end = Clock::now() + Ms(5000);
  while (robots_listed(c).size() != 3 && Clock::now() < end) std::this_thread::sleep_for(Ms(20));
  EXPECT_EQ(robots_listed(c), (std::vector<std::string>{"cdr", "planar", "planar_cal"}));
  std::this_thread::sleep_for(Ms(300));
  load.finish();
  EXPECT_GT(load.sent.load(), 100);
  EXPECT_EQ(load.failed.load(), 0) << load.first_failure;
  EXPECT_EQ(load.c.counters().lost, 0u);
  // Describable and solvable under its name, by Newton and by the (restarted) Ipopt worker.
  const client::Result d = c.describe("planar_cal");
  ASSERT_TRUE(d.ok()) << d.message;
  EXPECT_EQ(d.message, "planar_cal.json");
  EXPECT_NE(d.description.find("\"calibration\""), std::string::npos);
  const client::Result ik = c.ik("planar_cal", IkRequest{Vec3(0.02, -0.01, 0.05), std::nullopt});
  EXPECT_TRUE(ik.ok()) << ik.message;
  ConstrainedIkRequest q;
  q.target = Vec3(0.02, -0.01, 0.05);
  q.policy = ConstrainedPolicy::always;
  client::CallOptions o;
  o.timeout = Ms(10000);
  o.deadline = std::chrono::microseconds(5'000'000);  // the worker restarts for it: it loads the directory again
  const client::Result con = c.constrained_ik("planar_cal", q, o);
  EXPECT_TRUE(con.ok()) << wire::to_string(con.code) << ": " << con.message;
}

TEST(CalibrationE2E, ABrokenFileOnSighupKeepsThePreviousRobotsServed) {
  const int domain = test_domain();
  Scratch s("broken");
  const fs::path robots = s.dir / "robots";
  fs::create_directories(robots);
  fs::copy_file(fs::path(CONTIMO_SOURCE_ROBOT_DIR) / "planar.json", robots / "planar.json");
  const std::string log = s / "contimod.log";
  std::string command = "exec";
  for (const auto& a : test_support::contimod_args(domain, "info", {"--ipopt-workers", "1", "--robot-dir", robots.string()}))
    command += " '" + a + "'";
  Process daemon({"/bin/sh", "-c", command + " 2>" + log});
  client::Client c(client_options(domain));
  ASSERT_TRUE(c.wait_for_service(Ms(10000)));
  auto wait_for_log = [&](const std::string& text) {
    const auto end = Clock::now() + Ms(5000);
    while (read_file(log).find(text) == std::string::npos && Clock::now() < end) std::this_thread::sleep_for(Ms(20));
    return read_file(log);
  };
  // A good reload first: the Ipopt worker is then due to restart at its next use.
  fs::copy_file(fs::path(CONTIMO_SOURCE_ROBOT_DIR) / "cdr.json", robots / "cdr.json");
  daemon.signal(SIGHUP);
  EXPECT_NE(wait_for_log("robots reloaded").find("robots=[cdr,planar] (reload 1)"), std::string::npos) << read_file(log);
  std::ofstream(robots / "broken.json") << "{\"name\": \"broken\", \"type\": ";
  daemon.signal(SIGHUP);
  const std::string text = wait_for_log("robot reload failed");
  EXPECT_NE(text.find("robot reload failed, still serving the previous robots=[cdr,planar]"), std::string::npos) << text;
  EXPECT_NE(text.find("broken.json"), std::string::npos) << text;  // the file that failed is named
  EXPECT_EQ(robots_listed(c), (std::vector<std::string>{"cdr", "planar"}));
  const client::Result ik = c.ik("planar", IkRequest{Vec3(0.02, -0.01, 0.05), std::nullopt});
  EXPECT_TRUE(ik.ok()) << ik.message;
  // The restarting worker loads the served set's files, not the directory with the broken one.
  ConstrainedIkRequest q;
  q.target = Vec3(0.02, -0.01, 0.05);
  q.policy = ConstrainedPolicy::always;
  client::CallOptions o;
  o.timeout = Ms(10000);
  o.deadline = std::chrono::microseconds(5'000'000);
  const client::Result con = c.constrained_ik("planar", q, o);
  EXPECT_TRUE(con.ok()) << wire::to_string(con.code) << ": " << con.message;
  EXPECT_TRUE(daemon.running());  // a SIGHUP never ends the daemon
}

}  // namespace
