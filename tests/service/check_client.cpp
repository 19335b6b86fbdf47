// A client process for the end-to-end tests: sends ik/fk for both robots and checks every reply against
// the in-process solver. Exit 0 only if every reply is its own, correct and on time.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <cstdio>
#include <random>

#include "contimo/robot_registry.hpp"
#include "contimo_client/client.hpp"

using namespace contimo;

int main(int argc, char** argv) {
  CLI::App app{"contimo service test client"};
  int domain = 0, count = 200, timeout_ms = 5000;
  uint64_t seed = 1;
  bool flood = false;
  std::string profile;  // empty: the default loopback profile
  app.add_option("--domain", domain);
  app.add_option("--count", count);
  app.add_option("--seed", seed);
  app.add_option("--profile", profile, "Fast DDS XML profile");
  app.add_option("--timeout-ms", timeout_ms, "Each call's deadline: no reply by then is a timeout");
  app.add_flag("--flood", flood, "Keep 64 asynchronous requests in flight without checking (to be killed)");
  CLI11_PARSE(app, argc, argv);

  const RobotRegistry reg = RobotRegistry::load_directory(default_robot_dir());
  client::Client c(client::ClientOptions{domain, profile, ""});
  if (!c.wait_for_service(client::Millis(10000))) {
    std::fprintf(stderr, "check_client: no service\n");
    return 2;
  }
  client::CallOptions call;
  call.warm_start = false;  // compare with unseeded in-process solves
  call.timeout = client::Millis(timeout_ms);
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  if (flood) {
    std::vector<std::future<client::Result>> inflight;
    for (int i = 0; i < count; ++i) {
      IkRequest r;
      r.target = Vec3(0.075, 0.0, -0.175);
      inflight.push_back(c.ik_async("cdr", r, call));
      if (inflight.size() >= 64) {
        inflight.front().wait();
        inflight.erase(inflight.begin());
      }
    }
    return 0;
  }
  // A timeout is reported apart from a wrong answer: under packet loss (loss_shim.sh) the first is a clear
  // failure to deliver in time, the second would be a corrupted or misrouted reply. Both fail the exit status.
  int wrong = 0, timeouts = 0, correct = 0;
  double max_round_trip_us = 0;
  auto judge = [&](const client::Result& got, bool right, const char* what, int i) {
    if (got.code == client::Code::timeout) {
      ++timeouts;
      return;
    }
    max_round_trip_us = std::max(max_round_trip_us, got.round_trip_us);
    if (right) {
      ++correct;
      return;
    }
    std::fprintf(stderr, "check_client: %s %d differs (%s)\n", what, i, wire::to_string(got.code));
    ++wrong;
  };
  for (int i = 0; i < count; ++i) {
    const bool cdr = i % 2 == 0;
    const RobotModel& m = *reg.find(cdr ? "cdr" : "planar");
    const double lo = cdr ? m.description().cdr().q_min : m.description().planar().actuator.min;
    const double hi = cdr ? m.description().cdr().q_max : m.description().planar().actuator.max;
    auto q = [&] { return lo + (0.2 + 0.6 * u(rng)) * (hi - lo); };
    FkRequest fk;
    fk.input = Vec3(q(), q(), q());
    const Solution want_fk = m.fk(fk);
    const client::Result got_fk = c.fk(m.name(), fk, call);
    judge(got_fk, got_fk.code == want_fk.status && got_fk.solution.pose == want_fk.pose, "fk", i);
    if (want_fk.status != Status::ok) continue;
    IkRequest ik;
    ik.target = want_fk.pose;
    const Solution want_ik = m.ik(ik);
    const client::Result got_ik = c.ik(m.name(), ik, call);
    judge(got_ik, got_ik.code == want_ik.status && got_ik.solution.actuation == want_ik.actuation &&
                      got_ik.solution.iterations == want_ik.iterations, "ik", i);
  }
  const client::Counters k = c.counters();
  std::printf("check_client %s: sent %llu, replies %llu, correct %d, timeout %d, wrong %d, lost %llu, misrouted %llu, "
              "max round trip %.0f us\n", c.client_id().c_str(), static_cast<unsigned long long>(k.sent),
              static_cast<unsigned long long>(k.replies), correct, timeouts, wrong,
              static_cast<unsigned long long>(k.lost), static_cast<unsigned long long>(k.misrouted), max_round_trip_us);
  return wrong == 0 && timeouts == 0 && k.lost == 0 && k.misrouted == 0 ? 0 : 1;
}
