// The `contimo` CLI against two contimod instances on one private domain: `status` lists both (`--json`:
// {"instances": [...]}, sorted by instance id), `--instance ID` sends calls to that daemon only (its own counts
// on the status topic say so), `--spread unaddressed` reaches the one that takes unaddressed requests, and bad
// values of the new options are usage errors (exit 2), an instance that is not there is unavailable (exit 4).

#include <gtest/gtest.h>

#include <chrono>
#include <deque>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>

#include "support/daemon.hpp"

namespace {

using namespace contimo::test_support;
using json = nlohmann::json;

//! The ik calls with status ok the instance's status object counts (0 when it has none).
int ik_ok(const json& status) {
  if (!status.contains("counts") || !status["counts"].contains("ik")) return 0;
  return status["counts"]["ik"].value("ok", 0);
}

class TwoInstancesCli : public ::testing::Test {
 protected:
  void SetUp() override {
    for (const std::string& id : {a, b})
      daemons.emplace_back(domain, std::vector<std::string>{"--instance-id", id, "--workers", "1", "--unaddressed",
                                                            id == a ? "yes" : "no", "--stats-s", "0"});
  }

  CommandOutput cli(const std::string& args) const {
    return run_command(std::string(CONTIMO_CLI_PATH) + " --domain " + std::to_string(domain) + " " + args);
  }

  //! `status --json` (with `filter`, e.g. "--instance x") until `done` holds for the parsed object; bounded
  //! (each try waits up to 1 s, the daemons publish once a second). Returns the last object read.
  template <class Done>
  json status_until(const std::string& filter, Done done) const {
    json s;
    for (int i = 0; i < 12; ++i) {
      const CommandOutput o = cli("--timeout 1 " + filter + " status --json");
      if (o.status == 0) {
        s = json::parse(o.out);
        if (done(s)) break;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(250));
    }
    return s;
  }

  const int domain = feature_domain();
  // Ids unique to this process, so another run's daemons cannot be taken for these; `a` sorts first.
  const std::string a = "t" + std::to_string(getpid()) + "-a";
  const std::string b = "t" + std::to_string(getpid()) + "-b";
  std::deque<Daemon> daemons;
};

TEST_F(TwoInstancesCli, StatusListsEveryInstanceAndInstanceAsksOne) {
  const json all = status_until("", [](const json& s) { return s.at("instances").size() == 2; });
  ASSERT_EQ(all.at("instances").size(), 2u) << all.dump();
  EXPECT_EQ(all["instances"][0].value("instance_id", ""), a);
  EXPECT_EQ(all["instances"][1].value("instance_id", ""), b);
  const CommandOutput text = cli("--timeout 2 status");
  ASSERT_EQ(text.status, 0);
  EXPECT_NE(text.out.find("contimod " + a + " "), std::string::npos) << text.out;
  EXPECT_NE(text.out.find("contimod " + b + " "), std::string::npos) << text.out;

  // Three calls to b only: b's own counts reach 3, a's stay 0.
  for (int i = 0; i < 3; ++i)
    ASSERT_EQ(cli("--timeout 5 --instance " + b + " --robot cdr ik --position 0.075,0,-0.175 >/dev/null").status, 0);
  const json only_b = status_until("--instance " + b, [](const json& s) { return ik_ok(s["instances"][0]) >= 3; });
  ASSERT_EQ(only_b.at("instances").size(), 1u) << only_b.dump();
  EXPECT_EQ(only_b["instances"][0].value("instance_id", ""), b);
  EXPECT_EQ(ik_ok(only_b["instances"][0]), 3) << only_b.dump();

  // An unaddressed call reaches a, the one daemon started with --unaddressed yes.
  ASSERT_EQ(cli("--timeout 5 --spread unaddressed --robot cdr ik --position 0.075,0,-0.175 >/dev/null").status, 0);
  const json only_a = status_until("--instance " + a, [](const json& s) { return ik_ok(s["instances"][0]) >= 1; });
  ASSERT_EQ(only_a.at("instances").size(), 1u) << only_a.dump();
  EXPECT_EQ(ik_ok(only_a["instances"][0]), 1) << only_a.dump();
  const json after = status_until("", [](const json& s) { return s.at("instances").size() == 2; });
  ASSERT_EQ(after.at("instances").size(), 2u);
  EXPECT_EQ(ik_ok(after["instances"][1]), 3) << "b answered a call it was not sent: " << after.dump();
}

TEST_F(TwoInstancesCli, BadOptionsAreUsageErrorsAndAMissingInstanceIsUnavailable) {
  EXPECT_EQ(cli("--spread sideways ping 2>/dev/null").status, 2);
  EXPECT_EQ(cli("--instance 'no spaces' ping 2>/dev/null").status, 2);
  EXPECT_EQ(cli("--instance t-nosuch --timeout 0.5 ping 2>/dev/null").status, 4);
  EXPECT_EQ(cli("--instance t-nosuch --timeout 0.5 status 2>/dev/null").status, 4);
  // Both policies that spread over what is there answer.
  EXPECT_EQ(cli("--spread round-robin --timeout 5 ping >/dev/null").status, 0);
  EXPECT_EQ(cli("--spread least-queued --timeout 5 ping >/dev/null").status, 0);
}

}  // namespace
