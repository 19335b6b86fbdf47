// End to end, the kinetostatic model: a real contimod on a private domain (loopback profile), the client library
// and the `contimo` CLI over the daemon, compared with the in-process model and `contimo --local`.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "contimo/kinetostatic.hpp"
#include "contimo/robot_registry.hpp"
#include "contimo_client/client.hpp"
#include "contimo_wire/kinetostatic_wire.hpp"
#include "support/daemon.hpp"

namespace {

using namespace contimo;
using client::Code;

using test_support::client_options;
using test_support::CommandOutput;
using test_support::Daemon;
using test_support::Process;

int test_domain() { return test_support::test_domain(160, 60); }  // 160..219: clear of test_e2e's 10..159

//! Runs the contimo CLI with these arguments; stdout and the exit status.
CommandOutput contimo_cli(const std::string& args) {
  return test_support::run_command(std::string(CONTIMO_CLI_PATH) + " " + args + " 2>/dev/null");
}

//! The JSON a CLI run printed, without the solve time (measured where it ran, so it differs).
nlohmann::json without_time(const std::string& text) {
  nlohmann::json j = nlohmann::json::parse(text);
  j.erase("solve_time_us");
  return j;
}

const Vec3 cdr_target(0.075, 0.0, -0.175);

TEST(KinetostaticE2E, TheDaemonAnswersAsTheInProcessModelAndWarmStartsPerClient) {
  const int domain = test_domain();
  Daemon daemon(domain);
  client::Client c(client_options(domain));
  ASSERT_TRUE(c.wait_for_service(client::Millis(10000)));
  const KinetostaticModel model(RobotRegistry::load_directory(default_robot_dir()).find("cdr")->description());
  KinetostaticIkRequest q;
  q.target = cdr_target;
  q.load.force = Vec3(0.0, 0.0, -9.81);
  client::CallOptions call;
  call.timeout = client::Millis(5000);
  call.warm_start = true;
  const client::Result first = c.kinetostatic_ik("cdr", q, call);
  ASSERT_EQ(first.code, Code::ok) << first.message;
  ASSERT_TRUE(first.reply);
  const KinetostaticResult got = client::kinetostatic_of(first);
  const KinetostaticResult want = model.ik(q);
  EXPECT_EQ(got.actuation, want.actuation);
  EXPECT_EQ(got.compliance, want.compliance);
  EXPECT_EQ(got.translators[1].tip_force, want.translators[1].tip_force);
  EXPECT_EQ(got.seed_source, SeedSource::default_seed);
  q.target += Vec3(0.003, -0.002, 0.001);
  const KinetostaticResult warm = client::kinetostatic_of(c.kinetostatic_ik("cdr", q, call));
  EXPECT_EQ(warm.status, Status::ok) << warm.message;
  EXPECT_EQ(warm.seed_source, SeedSource::client_cache);
  EXPECT_LT(warm.iterations, want.iterations);
  // FK of the loaded IK answer, over the daemon, lands on the target.
  KinetostaticFkRequest f;
  f.actuation = warm.actuation;
  f.load = q.load;
  const KinetostaticResult back = client::kinetostatic_of(c.kinetostatic_fk("cdr", f, call));
  ASSERT_EQ(back.status, Status::ok) << back.message;
  EXPECT_LT((back.pose - q.target).norm(), 1e-9);
  // A bad load is refused before solving, and the daemon keeps serving.
  q.load.gravity_direction = Vec3(0.0, 0.0, -2.0);
  const client::Result bad = c.kinetostatic_ik("cdr", q, call);
  EXPECT_EQ(bad.code, Code::invalid_request);
  EXPECT_NE(bad.message.find("unit vector"), std::string::npos) << bad.message;
  EXPECT_EQ(c.ping(call).code, Code::ok);
}

TEST(KinetostaticE2E, TheCliOverTheDaemonPrintsWhatLocalPrints) {
  const int domain = test_domain();
  Daemon daemon(domain);
  ASSERT_TRUE(daemon.answers());
  const std::string remote = "--domain " + std::to_string(domain) + " --timeout 10 ";
  const std::string cases[] = {
      "ik --robot cdr --position 0.075,0,-0.175 --model kinetostatic --load 0,0,-9.81 --moment 0,0.1,0 --json",
      "fk --robot cdr --actuation 0.25,0.4,0.33 --model kinetostatic --load 1,0,-5 --shapes --json",
      "ik --robot cdr --position 0.03,0.02,-0.2 --model kinetostatic --no-gravity --gravity-direction 0,0,-1 --json",
      "ik --robot planar --pose 0,0,0 --model kinetostatic --json",  // invalid_request, exit 1, both ways
      // plans under a payload: the spec's model and load travel in its JSON, the daemon plans them
      "plan --robot cdr --line 0.05,0,-0.2:0.08,0.02,-0.19 --model kinetostatic --load 0,0,-9.81 --json",
      "plan --robot planar --line 0,0,0:0.01,0,0 --model kinetostatic --json",  // refused: CDR only
  };
  for (const std::string& args : cases) {
    const CommandOutput local = contimo_cli("--local " + args);
    const CommandOutput dds = contimo_cli(remote + args);
    ASSERT_FALSE(local.out.empty()) << args;
    ASSERT_FALSE(dds.out.empty()) << args;
    EXPECT_EQ(dds.status, local.status) << args;
    EXPECT_EQ(without_time(dds.out), without_time(local.out)) << args << "\nlocal: " << local.out << "\ndds: " << dds.out;
  }
  // Text output too (the solve time line aside).
  const std::string text = "ik --robot cdr --position 0.075,0,-0.175 --model kinetostatic --load 0,0,-9.81";
  const CommandOutput local = contimo_cli("--local " + text), dds = contimo_cli(remote + text);
  EXPECT_EQ(local.status, 0);
  EXPECT_EQ(dds.out.substr(0, dds.out.find("  solver")), local.out.substr(0, local.out.find("  solver")));
  // An unknown robot is the same error, exit 3.
  EXPECT_EQ(contimo_cli(remote + "ik --robot nope --position 0,0,-0.2 --model kinetostatic").status, 3);
}

// contimo-load's `kinetostatic` mix (the solver-bound calls of tests/bench/multi_instance.sh): kinetostatic ik
// under a payload, answered on the CDR; refused on the planar robot, which plain ik would have answered.
TEST(KinetostaticE2E, TheLoadToolsKinetostaticMixSendsKinetostaticIk) {
  const int domain = test_domain();
  Daemon daemon(domain);
  ASSERT_TRUE(daemon.answers());
  auto run = [&](const std::string& robot) {
    const CommandOutput out = test_support::run_command(
        std::string(LOAD_PATH) + " --domain " + std::to_string(domain) + " --robot " + robot +
        " --clients 1 --mix kinetostatic=1 --warmup 2 --requests 20 --duration 30 --json 2>/dev/null");
    EXPECT_EQ(out.status, 0) << out.out;
    const nlohmann::json j = nlohmann::json::parse(out.out);
    EXPECT_EQ(j.value("lost", -1), 0) << out.out;
    return j.at("operations").at("kinetostatic").at("statuses");
  };
  const nlohmann::json cdr = run("cdr");
  EXPECT_GT(cdr.value("ok", 0), 10) << cdr.dump();  // some random poses may be out of reach under the payload
  const nlohmann::json planar = run("planar");
  EXPECT_EQ(planar.value("invalid_request", 0), 20) << planar.dump();
}

}  // namespace
