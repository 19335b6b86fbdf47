// Vendor interop: contimo-cyclone, a C client on Eclipse Cyclone DDS with types idlc generated from the shipped
// IDL, calls a real contimod over UDP on loopback. Its answers must equal `contimo --local --json` (the same
// solver in the CLI's process) field by field, and it must read the daemon's status topic.
#include <chrono>
#include <string>
#include <thread>

#include "interop_support.hpp"

namespace {

using namespace contimo::test_support::interop;
using contimo::test_support::CommandOutput;
using contimo::test_support::Daemon;
using contimo::test_support::run_command;

class CycloneInterop : public ::testing::Test {
 protected:
  void SetUp() override { ASSERT_TRUE(daemon_.answers()) << "contimod did not answer a Fast DDS client"; }
  Daemon daemon_{contimo::test_support::feature_domain()};
};

TEST_F(CycloneInterop, PingIkFkAndPlanEqualTheLocalSolver) {
  const int d = daemon_.domain();
  const CommandOutput ping = run_command(cyclone(d, "ping"));
  ASSERT_EQ(ping.status, 0) << "Cyclone DDS could not reach contimod";
  EXPECT_EQ(parse(ping).value("status", ""), "ok");

  expect_equal_to_local(d, "--robot cdr ik --position 0.075,0,-0.175", 0);
  expect_equal_to_local(d, "--robot cdr ik --position 0.02,-0.03,-0.2", 0);
  expect_equal_to_local(d, "--robot planar ik --pose 0.05,0,0.17453292519943295", 0);
  expect_equal_to_local(d, "--robot cdr ik --position 1,0,0", 1);  // unreachable: status 1 both ways
  expect_equal_to_local(d, "--robot cdr fk --actuation 0.3,0.32,0.31", 0);
  expect_equal_to_local(d, "--robot planar fk --actuation 0.01,0,-0.01", 1);  // not converged, same iterations
  expect_equal_to_local(d, std::string("--robot cdr plan --spec ") + INTEROP_SPEC, 0);
}

TEST_F(CycloneInterop, APlanSpecFromStandardInput) {
  const std::string spec = INTEROP_SPEC;
  const CommandOutput c = run_command("cat " + spec + " | " + cyclone(daemon_.domain(), "--robot cdr plan --spec -"));
  const CommandOutput l = run_command(local("--robot cdr plan --spec " + spec));
  ASSERT_EQ(c.status, 0);
  const json cj = parse(c);
  EXPECT_GT(cj.at("samples").size(), 10u);
  expect_same(cj, parse(l));
}

TEST_F(CycloneInterop, ReadsTheStatusTopic) {
  const int d = daemon_.domain();
  ASSERT_EQ(run_command(cyclone(d, "--robot cdr ik --position 0.075,0,-0.175")).status, 0);
  json s = status_counting_ik(d);  // one that counts the Cyclone client's ik
  EXPECT_EQ(s.value("version", ""), CONTIMO_VERSION);
  EXPECT_FALSE(s.value("instance_id", "").empty());
  EXPECT_EQ(s.at("robots"), json::array({"cdr", "planar"}));
  EXPECT_EQ(s["counts"]["ik"].value("ok", 0), 1) << s.dump();
  EXPECT_EQ(s.value("malformed", -1), 0) << "the daemon failed to decode a Cyclone DDS sample";
  // The same sample as the Fast DDS CLI reads.
  const CommandOutput f = run_command(std::string(CONTIMO_CLI_PATH) + " --domain " + std::to_string(d) + " status --json");
  ASSERT_EQ(f.status, 0);
  const json fast = parse(f).at("instances");  // {"instances": [...]}, one daemon here
  ASSERT_EQ(fast.size(), 1u) << f.out;
  EXPECT_EQ(fast[0].value("instance_id", ""), s.value("instance_id", ""));
}

TEST(CycloneInteropNoDaemon, ExitStatusesForAMissingDaemonAndBadUsage) {
  // No daemon on this domain (support/daemon.hpp: no test starts one there): unavailable is 4.
  const int d = contimo::test_support::empty_domain();
  const CommandOutput o = run_command(std::string(CYCLONE_CLIENT_PATH) + " --domain " + std::to_string(d) +
                                      " --timeout 0.3 ping 2>/dev/null");
  EXPECT_EQ(o.status, 4);
  EXPECT_EQ(run_command(std::string(CYCLONE_CLIENT_PATH) + " --robot cdr ik 2>/dev/null").status, 2);
  EXPECT_EQ(run_command(std::string(CYCLONE_CLIENT_PATH) + " --no-such-flag ping 2>/dev/null").status, 2);
  const CommandOutput v = run_command(std::string(CYCLONE_CLIENT_PATH) + " --version");
  EXPECT_EQ(v.status, 0);
  EXPECT_EQ(v.out, std::string("contimo-cyclone ") + CONTIMO_VERSION + "\n");
}

}  // namespace
