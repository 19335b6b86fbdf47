// A client process for the constrained end-to-end test: sends constrained IK requests (targets inside and
// beyond the workspace, both policies) and checks each reply against ConstrainedIk in this process (one solve at
// a time, so Ipopt runs in one thread here). Exit 0 only if every reply is on time and the same.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <cstdio>
#include <random>

#include "contimo/constrained_ik.hpp"
#include "contimo/robot_registry.hpp"
#include "contimo_client/client.hpp"

using namespace contimo;

int main(int argc, char** argv) {
  CLI::App app{"contimo constrained-IK test client"};
  int domain = 0, count = 20;
  uint64_t seed = 1;
  app.add_option("--domain", domain);
  app.add_option("--count", count);
  app.add_option("--seed", seed);
  CLI11_PARSE(app, argc, argv);

  const RobotRegistry reg = RobotRegistry::load_directory(default_robot_dir());
  client::Client c(client::ClientOptions{domain, "", ""});
  if (!c.wait_for_service(client::Millis(10000))) {
    std::fprintf(stderr, "constrained_client: no service\n");
    return 2;
  }
  client::CallOptions call;
  call.warm_start = false;  // compare with cold in-process solves
  call.timeout = client::Millis(10000);
  call.deadline = std::chrono::seconds(5);
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int wrong = 0;
  std::vector<double> rtt;  // round trips of the requests that used Ipopt [us]
  for (int i = 0; i < count; ++i) {
    const bool cdr = i % 2 == 0;
    ConstrainedIkRequest q;
    // CDR: around the workspace's rim at z = -0.175 (inside and beyond); planar: (x, y) up to 12 cm out.
    q.target = cdr ? Vec3(0.2 * u(rng), 0.2 * u(rng), -0.175) : Vec3(0.12 * u(rng), 0.12 * u(rng), 0.1 * u(rng));
    q.policy = i % 3 == 0 ? ConstrainedPolicy::fallback : ConstrainedPolicy::always;
    const std::string robot = cdr ? "cdr" : "planar";
    const client::Result r = c.constrained_ik(robot, q, call);
    const ConstrainedIkResult want = ConstrainedIk(*reg.find(robot)).solve(q);
    const ConstrainedIkResult got = client::constrained_of(r);
    if (got.used_ipopt()) rtt.push_back(r.round_trip_us);
    const bool service_ok = static_cast<int>(r.code) < 100;
    const bool same = service_ok && got.solution.status == want.solution.status &&
                      (got.solution.pose - want.solution.pose).norm() < 1e-12 &&
                      std::abs(got.distance - want.distance) < 1e-12 && got.used_ipopt() == want.used_ipopt();
    if (!same) {
      ++wrong;
      std::fprintf(stderr, "constrained_client: request %d (%s): got %s '%s' distance %g, want %s distance %g\n", i,
                   robot.c_str(), wire::to_string(r.code), r.message.c_str(), got.distance,
                   to_string(want.solution.status), want.distance);
    }
  }
  std::sort(rtt.begin(), rtt.end());
  std::printf("constrained_client: %d of %d replies differ; Ipopt round trips p50 %.0f us, max %.0f us (%zu)\n",
              wrong, count, rtt.empty() ? 0.0 : rtt[rtt.size() / 2], rtt.empty() ? 0.0 : rtt.back(), rtt.size());
  return wrong == 0 ? 0 : 1;
}
